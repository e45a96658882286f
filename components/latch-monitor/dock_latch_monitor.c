/* Latch monitor: episodes, capture, verdict and summary (docs/model.md, section 6). */
#include "dock_latch_monitor.h"

#include <math.h>
#include <string.h>

const char *dock_latch_verdict_name(dock_latch_verdict v)
{
  switch (v) {
    case DOCK_LATCH_VERDICT_PENDING: return "PENDING";
    case DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT: return "LATCHED_FIRST_IMPACT";
    case DOCK_LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS: return "LATCHED_MULTIPLE_IMPACTS";
    case DOCK_LATCH_VERDICT_REBOUND: return "REBOUND";
    case DOCK_LATCH_VERDICT_NO_CAPTURE: return "NO_CAPTURE";
    case DOCK_LATCH_VERDICT_MODEL_LIMIT: return "MODEL_LIMIT";
    default: return "UNKNOWN";
  }
}

int dock_latch_monitor_init(dock_latch_monitor *m, double settle_time, dock_error *err)
{
  if (!(settle_time >= 0.0) || !isfinite(settle_time))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "latch monitor: settle_time = %g must be finite and >= 0", settle_time);
  memset(m, 0, sizeof *m);
  m->settle_time = settle_time;
  dock_latch_monitor_reset(m);
  return DOCK_OK;
}

void dock_latch_monitor_reset(dock_latch_monitor *m)
{
  double settle = m->settle_time;
  memset(m, 0, sizeof *m);
  m->settle_time = settle;
  m->t_last = -INFINITY;
}

/* The pawl-peak window: from the end of impact 1 to the start of impact 2 (or the run end). */
static void pawl_window(dock_latch_monitor *m, double y3)
{
  dock_latch_summary *s = &m->s;
  if (!s->has_t_first_end || s->contacts != 1) return;
  if (!s->has_y3_peak || y3 > s->y3_peak_after_first_impact) {
    s->y3_peak_after_first_impact = y3;
    s->has_y3_peak = true;
  }
}

static void end_first_impact(dock_latch_monitor *m, const dock_latch_obs *o)
{
  dock_latch_summary *s = &m->s;
  if (s->contacts != 1 || s->has_t_first_end) return;
  s->has_t_first_end = true;
  s->t_first_end = o->t;
  s->has_u_rel_post = true;
  s->U_rel_post_first = o->u_rel;
}

int dock_latch_monitor_observe(dock_latch_monitor *m, const dock_latch_obs *o)
{
  if (m->ended) return DOCK_ERR_STATE;
  if (!isfinite(o->t) || !isfinite(o->p) || !isfinite(o->y3) || !isfinite(o->u_rel)) return DOCK_ERR_BAD_INPUT;
  if (o->t < m->t_last) return DOCK_ERR_BAD_INPUT;
  m->t_last = o->t;
  dock_latch_summary *s = &m->s;
  if (o->p > s->max_penetration) s->max_penetration = o->p;
  pawl_window(m, o->y3);
  switch (o->kind) {
    case DOCK_LATCH_OBS_CONTACT_BEGIN:
      if (s->latched) return DOCK_ERR_BAD_INPUT; /* no impacts once captured */
      s->contacts++;
      m->in_contact = true;
      if (s->contacts == 1) {
        s->has_t_first_contact = true;
        s->t_first_contact = o->t;
        s->has_u_rel_pre = true;
        s->U_rel_pre = o->u_rel;
      }
      break;
    case DOCK_LATCH_OBS_CONTACT_END:
      m->in_contact = false;
      end_first_impact(m, o);
      pawl_window(m, o->y3);
      break;
    case DOCK_LATCH_OBS_CAPTURE:
      if (s->latched) return DOCK_ERR_BAD_INPUT;
      s->latched = true;
      s->has_t_latch = true;
      s->t_latch = o->t;
      s->contacts_before_latch = s->contacts;
      if (m->in_contact) {
        end_first_impact(m, o); /* capture ends the impact */
        pawl_window(m, o->y3);
      }
      m->in_contact = false;
      break;
    case DOCK_LATCH_OBS_MODEL_LIMIT:
      s->has_t_model_limit = true;
      s->t_model_limit = o->t;
      break;
    default: break;
  }
  return DOCK_OK;
}

bool dock_latch_monitor_run_complete(const dock_latch_monitor *m, int64_t k, double dt)
{
  if (m->s.has_t_model_limit) return true;
  if (!m->s.latched) return false;
  return (double)(k + 1) * dt > m->s.t_latch + m->settle_time;
}

void dock_latch_monitor_finish(dock_latch_monitor *m, double t_end)
{
  (void)t_end;
  dock_latch_summary *s = &m->s;
  if (s->has_t_model_limit)
    s->verdict = DOCK_LATCH_VERDICT_MODEL_LIMIT;
  else if (s->latched)
    s->verdict =
        s->contacts_before_latch <= 1 ? DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT : DOCK_LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS;
  else if (s->has_u_rel_post && s->U_rel_post_first < 0.0)
    s->verdict = DOCK_LATCH_VERDICT_REBOUND;
  else
    s->verdict = DOCK_LATCH_VERDICT_NO_CAPTURE;
  m->ended = true;
}

const dock_latch_summary *dock_latch_monitor_summary(const dock_latch_monitor *m) { return &m->s; }
