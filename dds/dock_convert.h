/**
 * @file dock_convert.h
 * @brief Field-by-field copies between the library structs and the IDL samples. No arithmetic:
 *        every double crosses DDS with its bits unchanged.
 *
 * And the checks of received samples (issue 5, item 5): dock_check_<topic>() refuses a sample
 * whose key is not this docking's, whose numbers are NaN, infinite or outside their physical
 * range, whose enumerations are unknown or whose strings and sequences are malformed, with one
 * line naming the topic, the step, the field and the value (docs/hardening.md). A node calls the
 * check before the conversion and the library call, and on a refusal counts the sample
 * (ComponentHealth.rejected_inputs), logs the line and goes on as it does for a refused value.
 * The checks are pure functions of the sample and the limits: no DDS call, no allocation.
 */
#ifndef DOCK_CONVERT_H
#define DOCK_CONVERT_H

#include "dock_design.h"
#include "dock_run.h"
#include "docking.h"
#include "latch_monitor.h"

void dock_conv_plan(const dock_design *d, Docking_ApproachPlan *s);
void dock_conv_status_from_summary(const latch_summary *sum, Docking_LatchStatus *s);
void dock_conv_summary_from_status(const Docking_LatchStatus *s, latch_summary *sum);
void dock_conv_edge_from_obs(const latch_obs *o, Docking_LatchEdge *e);
void dock_conv_obs_from_edge(const Docking_LatchEdge *e, latch_obs *o);
void dock_conv_truth_from_row(const dock_row *row, Docking_PlantTruth *s);
void dock_conv_row_from_truth(const Docking_PlantTruth *s, dock_row *row);
void dock_conv_event_to_sample(const plant_event *ev, Docking_PlantEvent *s);
void dock_conv_event_from_sample(const Docking_PlantEvent *s, plant_event *ev);

/** What a received sample is checked against: its key and the run's bounds. */
typedef struct dock_sample_limits {
  uint32_t docking_id; /**< the key every sample must carry */
  int64_t max_step;    /**< [-] largest valid step: k_last + 1 (the plant's final LatchSensor) */
  double dt;           /**< [s] control period: the regular sample of step k is at t = k dt */
  double F_c_max;      /**< [N] bound on |F_c| (infinite: any finite value) */
  double thrust_max;   /**< [N] bound on |F_thr| */
  double max_abs;      /**< [SI] bound on any position, velocity or force: beyond it nothing is physical */
} dock_sample_limits;

/** Bound on any state, sensor value or force [SI]: 1e9 (U <= 100 m/s for T <= 1e6 s stays below 1e8 m). */
#define DOCK_SAMPLE_MAX_ABS 1e9

/** Limits of a finalized scenario (dt, k_last, F_c_max, thrust_max) for @p docking_id. */
void dock_sample_limits_from_params(const dock_params *p, uint32_t docking_id, dock_sample_limits *l);
/** Limits before the scenario is known (ScenarioParams, ComponentHealth): the key and generic bounds. */
void dock_sample_limits_default(uint32_t docking_id, dock_sample_limits *l);

/* Each returns DOCK_OK, or DOCK_ERR_BAD_INPUT with @p err (may be NULL) naming what is wrong. */
int dock_check_scenario_params(const Docking_ScenarioParams *s, const dock_sample_limits *l, dock_error *err);
int dock_check_approach_plan(const Docking_ApproachPlan *s, const dock_sample_limits *l, dock_error *err);
int dock_check_thrust_command(const Docking_ThrustCommand *s, const dock_sample_limits *l, dock_error *err);
int dock_check_actuator_command(const Docking_ActuatorCommand *s, const dock_sample_limits *l, dock_error *err);
int dock_check_probe_sensor(const Docking_ProbeSensor *s, const dock_sample_limits *l, dock_error *err);
int dock_check_latch_sensor(const Docking_LatchSensor *s, const dock_sample_limits *l, dock_error *err);
int dock_check_relnav_sensor(const Docking_RelNavSensor *s, const dock_sample_limits *l, dock_error *err);
int dock_check_plant_truth(const Docking_PlantTruth *s, const dock_sample_limits *l, dock_error *err);
int dock_check_latch_status(const Docking_LatchStatus *s, const dock_sample_limits *l, dock_error *err);
int dock_check_component_health(const Docking_ComponentHealth *s, const dock_sample_limits *l, dock_error *err);

#endif
