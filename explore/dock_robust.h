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
 * draws at every velocity: common random numbers) is at least o->P; same scan-then-bisect search.
 * P is estimated, so see P_first and the Wilson interval in the caller's report. The draws are
 * those of seed dock_robust_draws_seed(o->seed), not of o->seed: a Monte Carlo check with the
 * same --seed is independent of the search, and one with the derived seed repeats its draws.
 * A U dispersion is checked against its range at both ends of the velocity scan.
 */
int dock_refine_robust(const dock_params *prm, const dock_refine_opts *o, dock_refine_result *r, dock_error *err);

/** The first-impact latch fraction @p P at @p p's U over o->runs draws (the search's, as above);
 *  @p errors counts the runs the core refused mid-way (counted as not latched). */
int dock_robust_probability(const dock_params *p, const dock_refine_opts *o, double *P, long *errors, dock_error *err);

#endif
