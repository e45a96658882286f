/**
 * @file study_runs.h
 * @brief One Monte Carlo run again, in full (issue 15, item 3): `--rerun I` and `--keep-runs`.
 *
 * Run i of a study is a function of (nominal scenario, dispersions, seed, i) alone. Kept, it is a
 * folder: `scenario.ini`, the truth the plant ran (every dispersed and held value, bit-exact);
 * `design.ini`, the nominal values the controller held (m_f, k_f, b_f and the nominal masses);
 * and the run's `trajectory.csv` and `summary.json`. `dock-sim --scenario scenario.ini --design
 * design.ini` runs it again outside the study.
 */
#ifndef STUDY_RUNS_H
#define STUDY_RUNS_H

#include <stddef.h>
#include <stdint.h>

#include "dock_explore.h"
#include "dock_run.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct dock_study_draws {
  const dock_params *nominal; /**< finalized, the design held (dock_explore_hold_design) */
  const dock_dispersion *disp;
  int n_disp;
  uint64_t seed;
} dock_study_draws;

/**
 * Run @p i of the study into @p dir (created; an existing folder's files are replaced only by
 * complete ones). @p cmd gets the dock-sim command line that runs it again. @p res may be NULL.
 * @return DOCK_OK, or the failing status with @p err set.
 */
int dock_study_keep_run(const dock_study_draws *d, long i, const char *dir, dock_plant *pl, dock_run_result *res, char *cmd,
                        size_t cmd_len, dock_error *err);

#ifdef __cplusplus
}
#endif
#endif
