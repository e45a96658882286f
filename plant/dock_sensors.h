/**
 * @file dock_sensors.h
 * @brief What the plant's sensors measure, and the trajectory row: the one definition that the
 *        in-process run (sim/dock_run.c) and the plant node (dock_plant_node.c) both use, so the
 *        two cannot drift apart.
 *
 * - the Chaser's joint encoder and load cell (ProbeSensor);
 * - the Target's latch sensor: the located events of a period and the sample, as latch
 *   observations (LatchSensor);
 * - the trajectory row of sample k (PlantTruth, trajectory.csv).
 * Pure functions of the plant's state: no I/O, no globals.
 */
#ifndef DOCK_SENSORS_H
#define DOCK_SENSORS_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_latch_monitor.h"
#include "dock_plant.h"

#ifdef __cplusplus
extern "C" {
#endif

/** One trajectory row: the sample at t = k dt. */
typedef struct dock_row {
  int64_t k;               /**< [-] sample index */
  double t;                /**< [s] k dt */
  double x[DOCK_PLANT_NX]; /**< [SI] state */
  double F_ix, F_iy;       /**< [N] contact forces acting at t */
  double F_c;              /**< [N] command issued at t (held over the next period) */
  double F_thr;            /**< [N] GNC thrust commanded at t */
  double F_c_applied;      /**< [N] actuator force applied over the period from t (F_c delayed, or zero: the guard) */
  dock_plant_mode mode;
  int64_t cmd_step; /**< [-] step of the command the actuator applies over the period from t (-1: none, zero force) */
} dock_row;

/** The row of the plant's current sample @p k, with the commands issued at it and the force applied
 *  over its period (cmd_step = k: set it otherwise where the actuator applies an older command, or none). */
void dock_row_from_plant(const dock_plant *pl, int64_t k, double F_c_issued, double F_c_applied, double F_thr, dock_row *row);

/** Observation for the latch monitor from a located plant event (false: not one it reads). */
bool dock_sensor_latch_edge(const dock_plant *pl, const dock_plant_event *ev, dock_latch_obs *obs);
/** Observation for the latch monitor from the plant's current sample. */
void dock_sensor_latch_sample(const dock_plant *pl, dock_latch_obs *obs);
/** Joint-encoder and load-cell reading of the plant's current state. */
void dock_sensor_probe(const dock_plant *pl, double *extension, double *extension_rate, double *F_ix);

#ifdef __cplusplus
}
#endif
#endif
