/**
 * @file dock_run_result.h
 * @brief What a docking run produces, whoever ran it (dock-sim's in-process run, or the DDS stack
 *        that dock-recorder records): its rows and events as they come, and its result. The run
 *        files' writers (dock_output.h) write these; the in-process run (sim/dock_run.h) makes them.
 */
#ifndef DOCK_RUN_RESULT_H
#define DOCK_RUN_RESULT_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_latch_monitor.h"
#include "dock_loads.h"
#include "dock_plant.h"
#include "dock_sensors.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Receives rows and events as the run produces them; any callback may be NULL. */
typedef struct dock_run_sink {
  void *user;
  int (*on_row)(void *user, const dock_row *row);
  int (*on_event)(void *user, const dock_plant_event *ev);
} dock_run_sink;

typedef struct dock_run_result {
  dock_latch_summary summary;
  double U;                  /**< [m/s] approach velocity used */
  bool U_planned;            /**< U came from the planner, not the scenario */
  int64_t samples;           /**< [-] rows emitted */
  double t_end;              /**< [s] time of the last row */
  int64_t rejected_commands; /**< [-] commands the plant refused */
  dock_loads loads;          /**< [-] peak loads and strokes over the rows emitted */
} dock_run_result;

#ifdef __cplusplus
}
#endif
#endif
