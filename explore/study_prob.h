/**
 * @file study_prob.h
 * @brief The first-impact latch probability over a grid of velocities (and optionally a second
 *        parameter): prob-u and prob-map share it.
 *
 * Cell (ix, iy) is the scenario with U = x[ix] (and y's parameter = y[iy]) set as `--set` would,
 * the controller's design then held (dock_explore_hold_design: b_f critical for the cell's own k_f),
 * and its run r draws what `montecarlo --set U=.. --set Y=.. --seed S` draws in run r: the same draws
 * in every cell (common random numbers), so that cells differ by their velocity and parameter only.
 * Each run stops as soon as impact 2 begins (dock_refine_latches_first: exactly the full run's
 * verdict == LATCHED_FIRST_IMPACT); a run the core refuses mid-way counts as not latched, and is
 * counted. Pure: no I/O.
 */
#ifndef STUDY_PROB_H
#define STUDY_PROB_H

#include <stdint.h>

#include "dock_explore.h"
#include "study.h"

/** [-] the normal quantile of a two-sided 95 % interval */
#define STUDY_Z95 1.959963984540054

typedef struct study_prob_slot {
  unsigned char first, error;
} study_prob_slot;

typedef struct study_prob {
  /* inputs */
  dock_params base; /**< the scenario (finalized) */
  dock_range x, y;  /**< x: U; y: another parameter, or none (id DOCK_DP_COUNT, n 1) */
  dock_dispersion disp[DOCK_MAX_DISPERSIONS];
  int n_disp;
  uint64_t seed;
  long runs; /**< [-] runs per cell */
  /* results */
  long cells, n; /**< x.n y.n cells (x fastest); cells x runs items (the run fastest) */
  study_prob_slot *slots;
  unsigned char *done;
  long *count, *errors, *runs_done; /**< per cell: first-impact latches, refused runs, runs finished */
} study_prob;

/** The nominal scenario of @p cell (its U and parameter set, the design held). */
int study_prob_cell(const study_prob *p, long cell, dock_params *out, dock_error *err);
/** Check every dispersion at the grid's corners, then run every cell: DOCK_OK, DOCK_STOPPED or a failure. */
int study_prob_run(study_prob *p, const study_run_env *env, const char *label, dock_error *err);
/** Whether anything is dispersed: if not, every run of a cell is its nominal run (P is 0 or 1). */
bool study_prob_dispersed(const study_prob *p);
/** [-] P of @p cell, and its Wilson 95 % interval. */
double study_prob_p(const study_prob *p, long cell, double *lo, double *hi);
void study_prob_release(study_prob *p);

#endif
