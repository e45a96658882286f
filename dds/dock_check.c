/* The checks of received samples (docs/hardening.md). */
#include "dock_check.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>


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

int dock_chk_refuse(const dock_chk *c, const char *fmt, ...)
{
  char what[256];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  return dock_fail(c->err, DOCK_ERR_BAD_INPUT, "%s step %lld refused: %s", c->topic, c->step, what);
}

/* A real number: finite and within [lo, hi]. */
int dock_chk_real_in(const dock_chk *c, const char *field, const char *unit, double v, double lo, double hi)
{
  if (!isfinite(v)) return dock_chk_refuse(c, "%s = %g: not a finite number [%s]", field, v, unit);
  if (!(v >= lo && v <= hi)) return dock_chk_refuse(c, "%s = %.17g: out of range [%g, %g] [%s]", field, v, lo, hi, unit);
  return DOCK_OK;
}
int dock_chk_real_abs(const dock_chk *c, const char *field, const char *unit, double v)
{
  return dock_chk_real_in(c, field, unit, v, -c->l->max_abs, c->l->max_abs);
}

/* The key, the step and the time of the regular sample at step k (t = k dt). */
int dock_chk_header(const dock_chk *c, uint32_t docking_id, int64_t step, double t, bool t_is_k_dt)
{
  const dock_sample_limits *l = c->l;
  if (docking_id != l->docking_id)
    return dock_chk_refuse(c, "docking_id = %u: not this docking (%u)", (unsigned)docking_id, (unsigned)l->docking_id);
  if (step < 0 || step > l->max_step) return dock_chk_refuse(c, "step out of range [0, %lld]", (long long)l->max_step);
  int rc = dock_chk_real_in(c, "t", "s", t, 0.0, l->dt > 0 ? ((double)l->max_step + 1.0) * l->dt : l->max_abs);
  if (rc != DOCK_OK) return rc;
  if (t_is_k_dt && l->dt > 0) {
    double want = (double)step * l->dt;
    if (fabs(t - want) > 1e-9 * fmax(1.0, want))
      return dock_chk_refuse(c, "t = %.17g s: the sample of step %lld is at %.17g s", t, (long long)step, want);
  }
  return DOCK_OK;
}

/* A bounded string of the IDL: NUL-terminated inside its array. */
int dock_chk_string_in(const dock_chk *c, const char *field, const char *s, size_t cap)
{
  if (memchr(s, '\0', cap) == NULL) return dock_chk_refuse(c, "%s: not terminated within %zu bytes", field, cap);
  return DOCK_OK;
}

/* A bounded sequence: length within its bound and within the buffer, a buffer when not empty. */
int dock_chk_seq_in(const dock_chk *c, const char *field, uint32_t length, uint32_t maximum, const void *buffer, uint32_t bound)
{
  if (length > bound) return dock_chk_refuse(c, "%s: %u elements, at most %u", field, (unsigned)length, (unsigned)bound);
  if (length > 0 && (buffer == NULL || length > maximum))
    return dock_chk_refuse(c, "%s: %u elements but a buffer of %u", field, (unsigned)length, (unsigned)maximum);
  return DOCK_OK;
}

#define TRY(x)                      \
  do {                              \
    int rc_ = (x);                  \
    if (rc_ != DOCK_OK) return rc_; \
  } while (0)

int dock_check_scenario_params(const Docking_ScenarioParams *s, const dock_sample_limits *l, dock_error *err)
{
  dock_chk c = {"ScenarioParams", (long long)s->step, l, err};
  if (s->docking_id != l->docking_id)
    return dock_chk_refuse(&c, "docking_id = %u: not this docking (%u)", (unsigned)s->docking_id, (unsigned)l->docking_id);
  if (s->step != 0) return dock_chk_refuse(&c, "step must be 0 (the scenario precedes the run)");
  if (!(s->t == 0.0)) return dock_chk_refuse(&c, "t = %g s: must be 0", s->t);
  TRY(dock_chk_string_in(&c, "ini", s->ini, sizeof s->ini));
  /* The text is read by dock_params_load_file; it is text, not binary: no control characters
   * but tab, CR and LF. */
  for (const unsigned char *p = (const unsigned char *)s->ini; *p; p++)
    if (*p < 0x20 && *p != '\t' && *p != '\n' && *p != '\r')
      return dock_chk_refuse(&c, "ini: control character 0x%02x at byte %td", *p, (const char *)p - s->ini);
  return DOCK_OK;
}

int dock_check_approach_plan(const Docking_ApproachPlan *s, const dock_sample_limits *l, dock_error *err)
{
  dock_chk c = {"ApproachPlan", (long long)s->step, l, err};
  TRY(dock_chk_header(&c, s->docking_id, s->step, s->t, false));
  /* design quantities: finite, with the sign physics gives them; stiffnesses and gains may be
   * large (a short t_imp makes K_i ~ 1e10 N/m), so only finiteness bounds them */
  const double big = DBL_MAX;
  const struct {
    const char *name, *unit;
    double v, lo, hi;
  } f[] = {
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
  for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) TRY(dock_chk_real_in(&c, f[i].name, f[i].unit, f[i].v, f[i].lo, f[i].hi));
  if (!(s->U_planned > 0)) return dock_chk_refuse(&c, "U_planned = %g m/s: must be positive", s->U_planned);
  /* m2_for_e_I is NaN when no probe mass gives the wanted e_I (the IDL says so) */
  if (!isnan(s->m2_for_e_I)) TRY(dock_chk_real_in(&c, "m2_for_e_I", "kg", s->m2_for_e_I, 0, big));
  return DOCK_OK;
}

int dock_check_thrust_command(const Docking_ThrustCommand *s, const dock_sample_limits *l, dock_error *err)
{
  dock_chk c = {"ThrustCommand", (long long)s->step, l, err};
  TRY(dock_chk_header(&c, s->docking_id, s->step, s->t, true));
  double lim = fmin(l->thrust_max, l->max_abs);
  return dock_chk_real_in(&c, "F_thr", "N", s->F_thr, -lim, lim);
}

int dock_check_actuator_command(const Docking_ActuatorCommand *s, const dock_sample_limits *l, dock_error *err)
{
  dock_chk c = {"ActuatorCommand", (long long)s->step, l, err};
  TRY(dock_chk_header(&c, s->docking_id, s->step, s->t, true));
  double lim = fmin(l->F_c_max, l->max_abs);
  TRY(dock_chk_real_in(&c, "F_c_issued", "N", s->F_c_issued, -lim, lim));
  return dock_chk_real_in(&c, "F_c_applied", "N", s->F_c_applied, -lim, lim);
}

int dock_check_probe_sensor(const Docking_ProbeSensor *s, const dock_sample_limits *l, dock_error *err)
{
  dock_chk c = {"ProbeSensor", (long long)s->step, l, err};
  TRY(dock_chk_header(&c, s->docking_id, s->step, s->t, true));
  TRY(dock_chk_real_abs(&c, "extension", "m", s->extension));
  TRY(dock_chk_real_abs(&c, "extension_rate", "m/s", s->extension_rate));
  /* the load cell reads a push in contact and, once captured, a pull as well: bounded, either sign */
  return dock_chk_real_abs(&c, "F_ix", "N", s->F_ix);
}

int dock_check_latch_sensor(const Docking_LatchSensor *s, const dock_sample_limits *l, dock_error *err)
{
  dock_chk c = {"LatchSensor", (long long)s->step, l, err};
  TRY(dock_chk_header(&c, s->docking_id, s->step, s->t, true));
  TRY(dock_chk_real_abs(&c, "y3", "m", s->y3));
  TRY(dock_chk_real_abs(&c, "p", "m", s->p));
  TRY(dock_chk_seq_in(&c, "edges", s->edges._length, s->edges._maximum, s->edges._buffer, Docking_MAX_OBS));
  /* the edges of period [k-1, k] in time order, then (unless the run ended) the sample at k */
  double t_lo = l->dt > 0 ? ((double)s->step - 1.0) * l->dt : -l->max_abs;
  double prev = -HUGE_VAL;
  for (uint32_t i = 0; i < s->edges._length; i++) {
    const Docking_LatchEdge *e = &s->edges._buffer[i];
    char name[32];
    if ((int)e->kind < (int)Docking_SAMPLE || (int)e->kind > (int)Docking_Y3_MAX)
      return dock_chk_refuse(&c, "edges[%u].kind = %d: not a LatchEdgeKind", (unsigned)i, (int)e->kind);
    if (e->kind == Docking_SAMPLE && i + 1 != s->edges._length)
      return dock_chk_refuse(&c, "edges[%u]: the regular sample must be the last observation", (unsigned)i);
    snprintf(name, sizeof name, "edges[%u].t", (unsigned)i);
    TRY(dock_chk_real_in(&c, name, "s", e->t, fmax(t_lo, 0.0) - 1e-9, s->t + 1e-9 * fmax(1.0, s->t)));
    if (e->t < prev)
      return dock_chk_refuse(&c, "edges[%u].t = %.17g s: before the previous edge (%.17g s)", (unsigned)i, e->t, prev);
    prev = e->t;
    snprintf(name, sizeof name, "edges[%u].p", (unsigned)i);
    TRY(dock_chk_real_abs(&c, name, "m", e->p));
    snprintf(name, sizeof name, "edges[%u].y3", (unsigned)i);
    TRY(dock_chk_real_abs(&c, name, "m", e->y3));
    snprintf(name, sizeof name, "edges[%u].u_rel", (unsigned)i);
    TRY(dock_chk_real_abs(&c, name, "m/s", e->u_rel));
  }
  return DOCK_OK;
}

int dock_check_relnav_sensor(const Docking_RelNavSensor *s, const dock_sample_limits *l, dock_error *err)
{
  dock_chk c = {"RelNavSensor", (long long)s->step, l, err};
  TRY(dock_chk_header(&c, s->docking_id, s->step, s->t, true));
  TRY(dock_chk_real_abs(&c, "gap", "m", s->gap));
  TRY(dock_chk_real_abs(&c, "u_rel", "m/s", s->u_rel));
  return dock_chk_real_abs(&c, "v_chaser", "m/s", s->v_chaser);
}

/* PlantTruth: the row, its numbers and its events; the plant's modes and event kinds are its own
 * (dock_plant_check_truth, plant/dock_plant_msg.h). */
int dock_check_plant_truth_fields(const Docking_PlantTruth *s, const dock_sample_limits *l, dock_error *err)
{
  dock_chk c = {"PlantTruth", (long long)s->step, l, err};
  TRY(dock_chk_header(&c, s->docking_id, s->step, s->t, true));
  char name[40];
  const int nx = (int)(sizeof s->x / sizeof s->x[0]);
  for (int i = 0; i < nx; i++) {
    snprintf(name, sizeof name, "x[%d]", i);
    TRY(dock_chk_real_abs(&c, name, "SI", s->x[i]));
  }
  TRY(dock_chk_real_abs(&c, "F_ix", "N", s->F_ix));
  TRY(dock_chk_real_abs(&c, "F_iy", "N", s->F_iy));
  TRY(dock_chk_real_abs(&c, "F_c", "N", s->F_c));
  TRY(dock_chk_real_abs(&c, "F_thr", "N", s->F_thr));
  TRY(dock_chk_real_abs(&c, "F_c_applied", "N", s->F_c_applied));
  if (s->cmd_step < -1 || s->cmd_step > s->step)
    return dock_chk_refuse(&c, "cmd_step = %lld: out of range [-1, step]", (long long)s->cmd_step);
  /* not bounded by the step: hostile peers can send many commands per period, all refused */
  if (s->rejected_commands < 0) return dock_chk_refuse(&c, "rejected_commands = %lld: negative", (long long)s->rejected_commands);
  TRY(dock_chk_seq_in(&c, "events", s->events._length, s->events._maximum, s->events._buffer, Docking_MAX_EDGES));
  /* the events located in the period [t, t + dt] that starts at the row, in time order */
  double t_hi = l->dt > 0 ? s->t + l->dt * (1.0 + 1e-9) : l->max_abs;
  double prev = s->t - 1e-9 * fmax(1.0, s->t);
  for (uint32_t i = 0; i < s->events._length; i++) {
    const Docking_PlantEvent *e = &s->events._buffer[i];
    snprintf(name, sizeof name, "events[%u].t", (unsigned)i);
    TRY(dock_chk_real_in(&c, name, "s", e->t, prev, t_hi));
    prev = e->t;
    for (int j = 0; j < nx; j++) {
      snprintf(name, sizeof name, "events[%u].x[%d]", (unsigned)i, j);
      TRY(dock_chk_real_abs(&c, name, "SI", e->x[j]));
    }
  }
  return DOCK_OK;
}

/* LatchStatus: its numbers, times and counts; the verdicts are the latch monitor's own
 * (dock_latch_check_status, components/latch-monitor/dock_latch_msg.h). */
int dock_check_latch_status_fields(const Docking_LatchStatus *s, const dock_sample_limits *l, dock_error *err)
{
  dock_chk c = {"LatchStatus", (long long)s->step, l, err};
  TRY(dock_chk_header(&c, s->docking_id, s->step, s->t, true));
  TRY(dock_chk_string_in(&c, "verdict_name", s->verdict_name, sizeof s->verdict_name));
  if (s->contacts < 0 || s->contacts > s->step + 1) return dock_chk_refuse(&c, "contacts = %d: out of range", (int)s->contacts);
  if (s->contacts_before_latch < 0 || s->contacts_before_latch > s->contacts)
    return dock_chk_refuse(&c, "contacts_before_latch = %d: out of range [0, contacts = %d]", (int)s->contacts_before_latch,
                           (int)s->contacts);
  if (s->latched && !s->has_t_latch) return dock_chk_refuse(&c, "latched but no t_latch");
  const struct {
    const char *name;
    bool has;
    double v;
  } times[] = {
      {"t_latch", s->has_t_latch, s->t_latch},
      {"t_first_contact", s->has_t_first_contact, s->t_first_contact},
      {"t_first_end", s->has_t_first_end, s->t_first_end},
      {"t_model_limit", s->has_t_model_limit, s->t_model_limit},
  };
  for (size_t i = 0; i < sizeof times / sizeof times[0]; i++)
    if (times[i].has) TRY(dock_chk_real_in(&c, times[i].name, "s", times[i].v, 0.0, s->t + 1e-9 * fmax(1.0, s->t)));
  if (s->has_y3_peak) TRY(dock_chk_real_abs(&c, "y3_peak_after_first_impact", "m", s->y3_peak_after_first_impact));
  if (s->has_u_rel_pre) TRY(dock_chk_real_abs(&c, "U_rel_pre", "m/s", s->U_rel_pre));
  if (s->has_u_rel_post) TRY(dock_chk_real_abs(&c, "U_rel_post_first", "m/s", s->U_rel_post_first));
  return dock_chk_real_abs(&c, "max_penetration", "m", s->max_penetration);
}

int dock_check_component_health(const Docking_ComponentHealth *s, const dock_sample_limits *l, dock_error *err)
{
  dock_chk c = {"ComponentHealth", (long long)s->step, l, err};
  if (s->docking_id != l->docking_id)
    return dock_chk_refuse(&c, "docking_id = %u: not this docking (%u)", (unsigned)s->docking_id, (unsigned)l->docking_id);
  if ((int)s->component < (int)Docking_PLANT || (int)s->component > (int)Docking_RECORDER)
    return dock_chk_refuse(&c, "component = %d: not a ComponentId", (int)s->component);
  if ((int)s->state < (int)Docking_STARTING || (int)s->state > (int)Docking_FAILED)
    return dock_chk_refuse(&c, "state = %d: not a HealthState", (int)s->state);
  if (s->step < -1 || s->step > l->max_step) return dock_chk_refuse(&c, "step out of range [-1, %lld]", (long long)l->max_step);
  TRY(dock_chk_real_in(&c, "t", "s", s->t, 0.0, l->max_abs));
  if (s->rejected_inputs < 0) return dock_chk_refuse(&c, "rejected_inputs = %lld: negative", (long long)s->rejected_inputs);
  return dock_chk_string_in(&c, "detail", s->detail, sizeof s->detail);
}

int dock_check_fault_report(const Docking_FaultReport *s, const dock_sample_limits *l, dock_error *err)
{
  dock_chk c = {"FaultReport", (long long)s->step, l, err};
  if (s->docking_id != l->docking_id)
    return dock_chk_refuse(&c, "docking_id = %u: not this docking (%u)", (unsigned)s->docking_id, (unsigned)l->docking_id);
  if ((int)s->kind < (int)Docking_COMMAND_LOST || (int)s->kind > (int)Docking_INPUT_FLOOD)
    return dock_chk_refuse(&c, "kind = %d: not a FaultKind", (int)s->kind);
  if (s->component < (int32_t)Docking_PLANT || s->component > (int32_t)Docking_RECORDER)
    return dock_chk_refuse(&c, "component = %d: not a ComponentId", (int)s->component);
  if (s->reporter < (int32_t)Docking_PLANT || s->reporter > (int32_t)Docking_RECORDER)
    return dock_chk_refuse(&c, "reporter = %d: not a ComponentId", (int)s->reporter);
  if (s->step < -1 || s->step > l->max_step) return dock_chk_refuse(&c, "step out of range [-1, %lld]", (long long)l->max_step);
  TRY(dock_chk_real_in(&c, "t", "s", s->t, 0.0, l->max_abs));
  TRY(dock_chk_real_in(&c, "detect_ms", "ms", s->detect_ms, 0.0, l->max_abs));
  return dock_chk_string_in(&c, "detail", s->detail, sizeof s->detail);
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
GENERIC(dock_check_plant_truth_fields, Docking_PlantTruth)
GENERIC(dock_check_latch_status_fields, Docking_LatchStatus)
GENERIC(dock_check_component_health, Docking_ComponentHealth)
GENERIC(dock_check_fault_report, Docking_FaultReport)

const dock_sample_check_fn dock_sample_checks[DOCK_T_COUNT] = {
    [DOCK_T_SCENARIO_PARAMS] = dock_check_scenario_params_any,  [DOCK_T_APPROACH_PLAN] = dock_check_approach_plan_any,
    [DOCK_T_THRUST_COMMAND] = dock_check_thrust_command_any,    [DOCK_T_ACTUATOR_COMMAND] = dock_check_actuator_command_any,
    [DOCK_T_PROBE_SENSOR] = dock_check_probe_sensor_any,        [DOCK_T_LATCH_SENSOR] = dock_check_latch_sensor_any,
    [DOCK_T_RELNAV_SENSOR] = dock_check_relnav_sensor_any,      [DOCK_T_PLANT_TRUTH] = dock_check_plant_truth_fields_any,
    [DOCK_T_LATCH_STATUS] = dock_check_latch_status_fields_any, [DOCK_T_COMPONENT_HEALTH] = dock_check_component_health_any,
    [DOCK_T_FAULT_REPORT] = dock_check_fault_report_any,
};
