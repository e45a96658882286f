/**
 * @file dock_run.h
 * @brief One docking run in one process: plant + impedance controller + latch monitor
 *        (+ the planner's U when U is not given), sample by sample.
 *
 * The order of one control period k is the contract the DDS processes reproduce in
 * lockstep, so that both give byte-identical trajectories:
 *   1. sample the state at t_k; the controller issues F_c(k) from the Chaser's sensors;
 *   2. the row for t_k is emitted (state, contact forces at t_k, F_c issued at t_k);
 *   3. if t_k is the last sample of the run, stop;
 *   4. the plant integrates [t_k, t_k+1] with the applied command held;
 *   5. the latch monitor reads the step's located events, then the sample at t_k+1.
 */
#ifndef DOCK_RUN_H
#define DOCK_RUN_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_params.h"
#include "dock_plant.h"
#include "dock_run_result.h" /* the run's rows, events and result: what the run files hold (runfiles/) */

#ifdef __cplusplus
extern "C" {
#endif

/** The approach velocity of a scenario: U if given, else the planner's U_cmd. */
int dock_run_approach_velocity(const dock_params *prm, double *U, bool *planned, dock_error *err);


/**
 * Run @p prm (finalized) to its end. The scratch memory is the caller's (@p pl, about 20 kB).
 * @return DOCK_OK or the first failing status, with @p err set.
 */
int dock_run(const dock_params *prm, dock_plant *pl, const dock_run_sink *sink, dock_run_result *res, dock_error *err);
/**
 * The same run, its controllers (impedance, guidance) configured from @p design, the values the
 * flight software holds, while the plant runs the truth @p prm (a study's dispersed draw). Both
 * finalized; dock_run is this with design = prm.
 */
int dock_run_designed(const dock_params *prm, const dock_params *design, dock_plant *pl, const dock_run_sink *sink,
                      dock_run_result *res, dock_error *err);

#ifdef __cplusplus
}
#endif
#endif
