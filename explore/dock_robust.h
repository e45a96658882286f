/**
 * @file dock_robust.h
 * @brief dock-design --robust P: the lowest velocity whose first-impact latch probability under
 *        dispersions is at least P, by gnc/dock_refine.h's search with a Monte Carlo judge.
 */
#ifndef DOCK_ROBUST_H
#define DOCK_ROBUST_H

#include "dock_explore.h"
#include "dock_refine.h"

/**
 * Lowest velocity whose first-impact latch probability over o->runs dispersed runs (the same
 * seeds at every velocity: common random numbers) is at least o->P; same scan-then-bisect search.
 * P is estimated, so see P_first and the Wilson interval in the caller's report.
 */
int dock_refine_robust(const dock_params *prm, const dock_refine_opts *o, dock_refine_result *r, dock_error *err);

#endif
