/**
 * @file dock_check.h
 * @brief The checks of received samples (docs/hardening.md): dock_check_<topic>() refuses a
 *        sample whose key is not this docking's, whose numbers are NaN, infinite or outside their
 *        physical range, whose enumerations are unknown or whose strings and sequences are
 *        malformed, with one line naming the topic, the step, the field and the value.
 *
 * The executor (dock_exec.h) calls the check of the topic's row in the QoS table on every
 * sample it takes, before any handler sees it; dock_sample_checks[] has one for every topic,
 * and a unit test fails if a row has none. Pure functions of the sample and the limits: no DDS
 * call, no allocation.
 */
#ifndef DOCK_CHECK_H
#define DOCK_CHECK_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "dock_fault_topic.h"
#include "dock_params.h"
#include "dock_qos.h"
#include "dock_status.h"
#include "docking.h"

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
/* PlantTruth and LatchStatus: every field the IDL defines; what their numbers mean to the plant
 * (modes, event kinds) and to the latch monitor (verdicts) its owner checks: dock_plant_check_truth
 * (plant/dock_plant_msg.h), dock_latch_check_status (components/latch-monitor/dock_latch_msg.h). */
int dock_check_plant_truth_fields(const Docking_PlantTruth *s, const dock_sample_limits *l, dock_error *err);
int dock_check_latch_status_fields(const Docking_LatchStatus *s, const dock_sample_limits *l, dock_error *err);
int dock_check_component_health(const Docking_ComponentHealth *s, const dock_sample_limits *l, dock_error *err);

int dock_check_fault_report(const Docking_FaultReport *s, const dock_sample_limits *l, dock_error *err);

/** A check in the generic form: @p sample is of the topic's type. */
typedef int (*dock_sample_check_fn)(const void *sample, const dock_sample_limits *l, dock_error *err);

/** The framework's check of every topic, by dock_topic_id: every field the IDL defines. A component
 * that knows more of a topic (its owner's domain check) names its own with the input
 * (dock_input.check), which then replaces this one. */
extern const dock_sample_check_fn dock_sample_checks[DOCK_T_COUNT];

/* ---- The kit a domain check is written with: each refuses with one line naming the topic, the
 * step, the field and the value, and returns DOCK_ERR_BAD_INPUT; DOCK_OK when it holds. */
typedef struct dock_chk {
  const char *topic; /**< "PlantTruth" */
  long long step;    /**< [-] the sample's */
  const dock_sample_limits *l;
  dock_error *err; /**< may be NULL */
} dock_chk;

int dock_chk_refuse(const dock_chk *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/** A real number: finite and within [lo, hi] [unit]. */
int dock_chk_real_in(const dock_chk *c, const char *field, const char *unit, double v, double lo, double hi);
/** A real number within the limits' max_abs. */
int dock_chk_real_abs(const dock_chk *c, const char *field, const char *unit, double v);
/** The key, the step and the time of the sample (t = k dt when @p t_is_k_dt). */
int dock_chk_header(const dock_chk *c, uint32_t docking_id, int64_t step, double t, bool t_is_k_dt);
/** A bounded IDL string: NUL-terminated within @p cap bytes. */
int dock_chk_string_in(const dock_chk *c, const char *field, const char *s, size_t cap);
/** A bounded sequence: length within its bound and its buffer. */
int dock_chk_seq_in(const dock_chk *c, const char *field, uint32_t length, uint32_t maximum, const void *buffer, uint32_t bound);

#define DOCK_CHK_TRY(x)             \
  do {                              \
    int rc_ = (x);                  \
    if (rc_ != DOCK_OK) return rc_; \
  } while (0)

#endif
