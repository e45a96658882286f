/* The checks of received samples (docs/hardening.md). */
#include "dock_check.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "dock_latch_monitor.h"
#include "dock_plant.h"

/* ---- Checks of received samples ------------------------------------------------------------ */

void dock_sample_limits_default(uint32_t docking_id, dock_sample_limits *l)
{
  l->docking_id = docking_id;
  l->max_step = INT64_MAX / 2;
  l->dt = 0.0; /* unknown: no check of t against the step */
  l->F_c_max = HUGE_VAL;
  l->thrust_max = HUGE_VAL;
  l->max_abs = DOCK_SAMPLE_MAX_ABS;
}

void dock_sample_limits_from_params(const dock_params *p, uint32_t docking_id, dock_sample_limits *l)
{
  dock_sample_limits_default(docking_id, l);
  l->dt = p->dt_control;
  l->max_step = dock_params_last_sample(p) + 1;
  l->F_c_max = p->F_c_max;
  l->thrust_max = p->thrust_max;
}

/* The header of a check: which topic and step the message is about. */
typedef struct chk {
  const char *topic;
  long long step;
  const dock_sample_limits *l;
  dock_error *err;
} chk;

static int refuse(const chk *c, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static int refuse(const chk *c, const char *fmt, ...)
{
  char what[256];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  return dock_fail(c->err, DOCK_ERR_BAD_INPUT, "%s step %lld refused: %s", c->topic, c->step, what);
}

/* A real number: finite and within [lo, hi]. */
static int real_in(const chk *c, const char *field, const char *unit, double v, double lo, double hi)
{
  if (!isfinite(v)) return refuse(c, "%s = %g: not a finite number [%s]", field, v, unit);
  if (!(v >= lo && v <= hi)) return refuse(c, "%s = %.17g: out of range [%g, %g] [%s]", field, v, lo, hi, unit);
  return DOCK_OK;
}
static int real_abs(const chk *c, const char *field, const char *unit, double v)
{
  return real_in(c, field, unit, v, -c->l->max_abs, c->l->max_abs);
}

/* The key, the step and the time of the regular sample at step k (t = k dt). */
static int header(const chk *c, uint32_t docking_id, int64_t step, double t, bool t_is_k_dt)
{
  const dock_sample_limits *l = c->l;
  if (docking_id != l->docking_id) return refuse(c, "docking_id = %u: not this docking (%u)", (unsigned)docking_id, (unsigned)l->docking_id);
  if (step < 0 || step > l->max_step) return refuse(c, "step out of range [0, %lld]", (long long)l->max_step);
  int rc = real_in(c, "t", "s", t, 0.0, l->dt > 0 ? ((double)l->max_step + 1.0) * l->dt : l->max_abs);
  if (rc != DOCK_OK) return rc;
  if (t_is_k_dt && l->dt > 0) {
    double want = (double)step * l->dt;
    if (fabs(t - want) > 1e-9 * fmax(1.0, want))
      return refuse(c, "t = %.17g s: the sample of step %lld is at %.17g s", t, (long long)step, want);
  }
  return DOCK_OK;
}

/* A bounded string of the IDL: NUL-terminated inside its array. */
static int string_in(const chk *c, const char *field, const char *s, size_t cap)
{
  if (memchr(s, '\0', cap) == NULL) return refuse(c, "%s: not terminated within %zu bytes", field, cap);
  return DOCK_OK;
}

/* A bounded sequence: length within its bound and within the buffer, a buffer when not empty. */
static int seq_in(const chk *c, const char *field, uint32_t length, uint32_t maximum, const void *buffer, uint32_t bound)
{
  if (length > bound) return refuse(c, "%s: %u elements, at most %u", field, (unsigned)length, (unsigned)bound);
  if (length > 0 && (buffer == NULL || length > maximum))
    return refuse(c, "%s: %u elements but a buffer of %u", field, (unsigned)length, (unsigned)maximum);
  return DOCK_OK;
}

#define TRY(x)                     \
  do {                             \
    int rc_ = (x);                 \
    if (rc_ != DOCK_OK) return rc_; \
  } while (0)

int dock_check_scenario_params(const Docking_ScenarioParams *s, const dock_sample_limits *l, dock_error *err)
{
  chk c = {"ScenarioParams", (long long)s->step, l, err};
  if (s->docking_id != l->docking_id) return refuse(&c, "docking_id = %u: not this docking (%u)", (unsigned)s->docking_id, (unsigned)l->docking_id);
  if (s->step != 0) return refuse(&c, "step must be 0 (the scenario precedes the run)");
  if (!(s->t == 0.0)) return refuse(&c, "t = %g s: must be 0", s->t);
  TRY(string_in(&c, "ini", s->ini, sizeof s->ini));
  /* The text is read by dock_params_load_file; it is text, not binary: no control characters
   * but tab, CR and LF. */
  for (const unsigned char *p = (const unsigned char *)s->ini; *p; p++)
    if (*p < 0x20 && *p != '\t' && *p != '\n' && *p != '\r')
      return refuse(&c, "ini: control character 0x%02x at byte %td", *p, (const char *)p - s->ini);
  return DOCK_OK;
}

int dock_check_approach_plan(const Docking_ApproachPlan *s, const dock_sample_limits *l, dock_error *err)
{
  chk c = {"ApproachPlan", (long long)s->step, l, err};
  TRY(header(&c, s->docking_id, s->step, s->t, false));
  /* design quantities: finite, with the sign physics gives them; stiffnesses and gains may be
   * large (a short t_imp makes K_i ~ 1e10 N/m), so only finiteness bounds them */
  const double big = DBL_MAX;
  const struct { const char *name, *unit; double v, lo, hi; } f[] = {
    {"mu_i", "kg", s->mu_i, 0, big},
    {"mu_c", "kg", s->mu_c, 0, big},
    {"mu_t", "kg", s->mu_t, 0, big},
    {"m_i_ef", "kg", s->m_i_ef, 0, big},
    {"e_I", "-", s->e_I, 0, big},
    {"U_post_ratio", "-", s->U_post_ratio, -big, big},
    {"t_imp", "s", s->t_imp, 0, big},
    {"K_i", "N/m", s->K_i, 0, big},
    {"U_min", "m/s", s->U_min, 0, big},
    {"U_min_anchored", "m/s", s->U_min_anchored, 0, big},
    {"U_cmd", "m/s", s->U_cmd, 0, big},
    {"U_planned", "m/s", s->U_planned, 0, 100}, /* the parameter U's range, (0, 100] */
    {"k_p", "N/m", s->k_p, -big, big},
    {"k_d", "N s/m", s->k_d, -big, big},
    {"omega_cl", "rad/s", s->omega_cl, 0, big},
    {"t_settle", "s", s->t_settle, 0, big},
  };
  for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) TRY(real_in(&c, f[i].name, f[i].unit, f[i].v, f[i].lo, f[i].hi));
  if (!(s->U_planned > 0)) return refuse(&c, "U_planned = %g m/s: must be positive", s->U_planned);
  /* m2_for_e_I is NaN when no probe mass gives the wanted e_I (the IDL says so) */
  if (!isnan(s->m2_for_e_I)) TRY(real_in(&c, "m2_for_e_I", "kg", s->m2_for_e_I, 0, big));
  return DOCK_OK;
}

int dock_check_thrust_command(const Docking_ThrustCommand *s, const dock_sample_limits *l, dock_error *err)
{
  chk c = {"ThrustCommand", (long long)s->step, l, err};
  TRY(header(&c, s->docking_id, s->step, s->t, true));
  double lim = fmin(l->thrust_max, l->max_abs);
  return real_in(&c, "F_thr", "N", s->F_thr, -lim, lim);
}

int dock_check_actuator_command(const Docking_ActuatorCommand *s, const dock_sample_limits *l, dock_error *err)
{
  chk c = {"ActuatorCommand", (long long)s->step, l, err};
  TRY(header(&c, s->docking_id, s->step, s->t, true));
  double lim = fmin(l->F_c_max, l->max_abs);
  TRY(real_in(&c, "F_c_issued", "N", s->F_c_issued, -lim, lim));
  return real_in(&c, "F_c_applied", "N", s->F_c_applied, -lim, lim);
}

int dock_check_probe_sensor(const Docking_ProbeSensor *s, const dock_sample_limits *l, dock_error *err)
{
  chk c = {"ProbeSensor", (long long)s->step, l, err};
  TRY(header(&c, s->docking_id, s->step, s->t, true));
  TRY(real_abs(&c, "extension", "m", s->extension));
  TRY(real_abs(&c, "extension_rate", "m/s", s->extension_rate));
  /* the load cell reads a push in contact and, once captured, a pull as well: bounded, either sign */
  return real_abs(&c, "F_ix", "N", s->F_ix);
}

int dock_check_latch_sensor(const Docking_LatchSensor *s, const dock_sample_limits *l, dock_error *err)
{
  chk c = {"LatchSensor", (long long)s->step, l, err};
  TRY(header(&c, s->docking_id, s->step, s->t, true));
  TRY(real_abs(&c, "y3", "m", s->y3));
  TRY(real_abs(&c, "p", "m", s->p));
  TRY(seq_in(&c, "edges", s->edges._length, s->edges._maximum, s->edges._buffer, Docking_MAX_OBS));
  /* the edges of period [k-1, k] in time order, then (unless the run ended) the sample at k */
  double t_lo = l->dt > 0 ? ((double)s->step - 1.0) * l->dt : -l->max_abs;
  double prev = -HUGE_VAL;
  for (uint32_t i = 0; i < s->edges._length; i++) {
    const Docking_LatchEdge *e = &s->edges._buffer[i];
    char name[32];
    if ((int)e->kind < (int)Docking_SAMPLE || (int)e->kind > (int)Docking_Y3_MAX)
      return refuse(&c, "edges[%u].kind = %d: not a LatchEdgeKind", (unsigned)i, (int)e->kind);
    if (e->kind == Docking_SAMPLE && i + 1 != s->edges._length)
      return refuse(&c, "edges[%u]: the regular sample must be the last observation", (unsigned)i);
    snprintf(name, sizeof name, "edges[%u].t", (unsigned)i);
    TRY(real_in(&c, name, "s", e->t, fmax(t_lo, 0.0) - 1e-9, s->t + 1e-9 * fmax(1.0, s->t)));
    if (e->t < prev) return refuse(&c, "edges[%u].t = %.17g s: before the previous edge (%.17g s)", (unsigned)i, e->t, prev);
    prev = e->t;
    snprintf(name, sizeof name, "edges[%u].p", (unsigned)i);
    TRY(real_abs(&c, name, "m", e->p));
    snprintf(name, sizeof name, "edges[%u].y3", (unsigned)i);
    TRY(real_abs(&c, name, "m", e->y3));
    snprintf(name, sizeof name, "edges[%u].u_rel", (unsigned)i);
    TRY(real_abs(&c, name, "m/s", e->u_rel));
  }
  return DOCK_OK;
}

int dock_check_relnav_sensor(const Docking_RelNavSensor *s, const dock_sample_limits *l, dock_error *err)
{
  chk c = {"RelNavSensor", (long long)s->step, l, err};
  TRY(header(&c, s->docking_id, s->step, s->t, true));
  TRY(real_abs(&c, "gap", "m", s->gap));
  TRY(real_abs(&c, "u_rel", "m/s", s->u_rel));
  return real_abs(&c, "v_chaser", "m/s", s->v_chaser);
}

static const char *const state_names[DOCK_PLANT_NX] = {"x1", "v1", "x2", "v2", "x3", "v3", "x4", "v4", "y3", "vy3"};

int dock_check_plant_truth(const Docking_PlantTruth *s, const dock_sample_limits *l, dock_error *err)
{
  chk c = {"PlantTruth", (long long)s->step, l, err};
  TRY(header(&c, s->docking_id, s->step, s->t, true));
  char name[40];
  for (int i = 0; i < DOCK_PLANT_NX; i++) {
    snprintf(name, sizeof name, "x[%d] (%s)", i, state_names[i]);
    TRY(real_abs(&c, name, "SI", s->x[i]));
  }
  TRY(real_abs(&c, "F_ix", "N", s->F_ix));
  TRY(real_abs(&c, "F_iy", "N", s->F_iy));
  TRY(real_abs(&c, "F_c", "N", s->F_c));
  TRY(real_abs(&c, "F_thr", "N", s->F_thr));
  TRY(real_abs(&c, "F_c_applied", "N", s->F_c_applied));
  if (s->mode != (int32_t)DOCK_PLANT_FREE && s->mode != (int32_t)DOCK_PLANT_CAPTURED)
    return refuse(&c, "mode = %d: not a dock_plant_mode", (int)s->mode);
  if (s->cmd_step < -1 || s->cmd_step > s->step)
    return refuse(&c, "cmd_step = %lld: out of range [-1, step]", (long long)s->cmd_step);
  /* not bounded by the step: hostile peers can send many commands per period, all refused */
  if (s->rejected_commands < 0) return refuse(&c, "rejected_commands = %lld: negative", (long long)s->rejected_commands);
  TRY(seq_in(&c, "events", s->events._length, s->events._maximum, s->events._buffer, Docking_MAX_EDGES));
  /* the events located in the period [t, t + dt] that starts at the row, in time order */
  double t_hi = l->dt > 0 ? s->t + l->dt * (1.0 + 1e-9) : l->max_abs;
  double prev = s->t - 1e-9 * fmax(1.0, s->t);
  for (uint32_t i = 0; i < s->events._length; i++) {
    const Docking_PlantEvent *e = &s->events._buffer[i];
    if (e->kind < 0 || e->kind >= (int32_t)DOCK_PLANT_EV_KIND_COUNT)
      return refuse(&c, "events[%u].kind = %d: not a dock_plant_event_kind", (unsigned)i, (int)e->kind);
    snprintf(name, sizeof name, "events[%u].t", (unsigned)i);
    TRY(real_in(&c, name, "s", e->t, prev, t_hi));
    prev = e->t;
    for (int j = 0; j < DOCK_PLANT_NX; j++) {
      snprintf(name, sizeof name, "events[%u].x[%d] (%s)", (unsigned)i, j, state_names[j]);
      TRY(real_abs(&c, name, "SI", e->x[j]));
    }
  }
  return DOCK_OK;
}

int dock_check_latch_status(const Docking_LatchStatus *s, const dock_sample_limits *l, dock_error *err)
{
  chk c = {"LatchStatus", (long long)s->step, l, err};
  TRY(header(&c, s->docking_id, s->step, s->t, true));
  if (s->verdict < (int32_t)DOCK_LATCH_VERDICT_PENDING || s->verdict > (int32_t)DOCK_LATCH_VERDICT_MODEL_LIMIT)
    return refuse(&c, "verdict = %d: not a dock_latch_verdict", (int)s->verdict);
  TRY(string_in(&c, "verdict_name", s->verdict_name, sizeof s->verdict_name));
  if (strcmp(s->verdict_name, dock_latch_verdict_name((dock_latch_verdict)s->verdict)) != 0)
    return refuse(&c, "verdict_name '%s' is not the name of verdict %d (%s)", s->verdict_name, (int)s->verdict,
                  dock_latch_verdict_name((dock_latch_verdict)s->verdict));
  if (s->contacts < 0 || s->contacts > s->step + 1) return refuse(&c, "contacts = %d: out of range", (int)s->contacts);
  if (s->contacts_before_latch < 0 || s->contacts_before_latch > s->contacts)
    return refuse(&c, "contacts_before_latch = %d: out of range [0, contacts = %d]", (int)s->contacts_before_latch,
                  (int)s->contacts);
  bool latched_verdict = s->verdict == (int32_t)DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT ||
                         s->verdict == (int32_t)DOCK_LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS;
  if (latched_verdict && !s->latched) return refuse(&c, "verdict %s but latched is false", s->verdict_name);
  if (s->latched && !s->has_t_latch) return refuse(&c, "latched but no t_latch");
  const struct { const char *name; bool has; double v; } times[] = {
    {"t_latch", s->has_t_latch, s->t_latch},
    {"t_first_contact", s->has_t_first_contact, s->t_first_contact},
    {"t_first_end", s->has_t_first_end, s->t_first_end},
    {"t_model_limit", s->has_t_model_limit, s->t_model_limit},
  };
  for (size_t i = 0; i < sizeof times / sizeof times[0]; i++)
    if (times[i].has) TRY(real_in(&c, times[i].name, "s", times[i].v, 0.0, s->t + 1e-9 * fmax(1.0, s->t)));
  if (s->has_y3_peak) TRY(real_abs(&c, "y3_peak_after_first_impact", "m", s->y3_peak_after_first_impact));
  if (s->has_u_rel_pre) TRY(real_abs(&c, "U_rel_pre", "m/s", s->U_rel_pre));
  if (s->has_u_rel_post) TRY(real_abs(&c, "U_rel_post_first", "m/s", s->U_rel_post_first));
  return real_abs(&c, "max_penetration", "m", s->max_penetration);
}

int dock_check_component_health(const Docking_ComponentHealth *s, const dock_sample_limits *l, dock_error *err)
{
  chk c = {"ComponentHealth", (long long)s->step, l, err};
  if (s->docking_id != l->docking_id) return refuse(&c, "docking_id = %u: not this docking (%u)", (unsigned)s->docking_id, (unsigned)l->docking_id);
  if ((int)s->component < (int)Docking_PLANT || (int)s->component > (int)Docking_RECORDER)
    return refuse(&c, "component = %d: not a ComponentId", (int)s->component);
  if ((int)s->state < (int)Docking_STARTING || (int)s->state > (int)Docking_FAILED)
    return refuse(&c, "state = %d: not a HealthState", (int)s->state);
  if (s->step < -1 || s->step > l->max_step) return refuse(&c, "step out of range [-1, %lld]", (long long)l->max_step);
  TRY(real_in(&c, "t", "s", s->t, 0.0, l->max_abs));
  if (s->rejected_inputs < 0) return refuse(&c, "rejected_inputs = %lld: negative", (long long)s->rejected_inputs);
  return string_in(&c, "detail", s->detail, sizeof s->detail);
}

int dock_check_fault_report(const Docking_FaultReport *s, const dock_sample_limits *l, dock_error *err)
{
  chk c = {"FaultReport", (long long)s->step, l, err};
  if (s->docking_id != l->docking_id) return refuse(&c, "docking_id = %u: not this docking (%u)", (unsigned)s->docking_id, (unsigned)l->docking_id);
  if ((int)s->kind < (int)Docking_COMMAND_LOST || (int)s->kind > (int)Docking_INPUT_FLOOD)
    return refuse(&c, "kind = %d: not a FaultKind", (int)s->kind);
  if (s->component < (int32_t)Docking_PLANT || s->component > (int32_t)Docking_RECORDER)
    return refuse(&c, "component = %d: not a ComponentId", (int)s->component);
  if (s->reporter < (int32_t)Docking_PLANT || s->reporter > (int32_t)Docking_RECORDER)
    return refuse(&c, "reporter = %d: not a ComponentId", (int)s->reporter);
  if (s->step < -1 || s->step > l->max_step) return refuse(&c, "step out of range [-1, %lld]", (long long)l->max_step);
  TRY(real_in(&c, "t", "s", s->t, 0.0, l->max_abs));
  TRY(real_in(&c, "detect_ms", "ms", s->detect_ms, 0.0, l->max_abs));
  return string_in(&c, "detail", s->detail, sizeof s->detail);
}

/* The generic form the QoS table names (dock_topic_info.check): one cast, to the topic's type. */
#define GENERIC(fn, type) \
  static int fn##_any(const void *s, const dock_sample_limits *l, dock_error *err) { return fn((const type *)s, l, err); }
GENERIC(dock_check_scenario_params, Docking_ScenarioParams)
GENERIC(dock_check_approach_plan, Docking_ApproachPlan)
GENERIC(dock_check_thrust_command, Docking_ThrustCommand)
GENERIC(dock_check_actuator_command, Docking_ActuatorCommand)
GENERIC(dock_check_probe_sensor, Docking_ProbeSensor)
GENERIC(dock_check_latch_sensor, Docking_LatchSensor)
GENERIC(dock_check_relnav_sensor, Docking_RelNavSensor)
GENERIC(dock_check_plant_truth, Docking_PlantTruth)
GENERIC(dock_check_latch_status, Docking_LatchStatus)
GENERIC(dock_check_component_health, Docking_ComponentHealth)
GENERIC(dock_check_fault_report, Docking_FaultReport)

const dock_sample_check_fn dock_sample_checks[DOCK_T_COUNT] = {
  [DOCK_T_SCENARIO_PARAMS] = dock_check_scenario_params_any,
  [DOCK_T_APPROACH_PLAN] = dock_check_approach_plan_any,
  [DOCK_T_THRUST_COMMAND] = dock_check_thrust_command_any,
  [DOCK_T_ACTUATOR_COMMAND] = dock_check_actuator_command_any,
  [DOCK_T_PROBE_SENSOR] = dock_check_probe_sensor_any,
  [DOCK_T_LATCH_SENSOR] = dock_check_latch_sensor_any,
  [DOCK_T_RELNAV_SENSOR] = dock_check_relnav_sensor_any,
  [DOCK_T_PLANT_TRUTH] = dock_check_plant_truth_any,
  [DOCK_T_LATCH_STATUS] = dock_check_latch_status_any,
  [DOCK_T_COMPONENT_HEALTH] = dock_check_component_health_any,
  [DOCK_T_FAULT_REPORT] = dock_check_fault_report_any,
};
