/*
 * dock-gnc: the approach planner (dock_design_compute) on DDS. It owns the scenario: it
 * publishes the canonical ScenarioParams and the ApproachPlan (both TRANSIENT_LOCAL, so a
 * late joiner gets them), reads RelNavSensor and the latch monitor's status, and in a guided
 * approach commands the thrust on body 1 with the guidance law (dock_guidance_step): one
 * ThrustCommand for sample k once it has RelNavSensor k and LatchStatus k, the inputs
 * dock_run gives dock_guidance_step at that sample.
 *
 * Faults (docs/fault-tolerance.md): on the latch monitor's FaultReport COMMAND_LOST (the
 * impedance controller is gone, the plant commands zero force) before contact has begun,
 * GNC aborts the approach: the guidance law backs away (thrust away from the Target) and then
 * keeps station. After contact has begun it does not abort (the probe is already in the drogue).
 */
#include "dock_gnc_node.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dock_gnc_msg.h"
#include "dock_latch_msg.h"
#include "dock_design.h"
#include "dock_guidance.h"
#include "dock_refine.h"
#include "dock_scenario_text.h"

typedef struct gnc_node {
  dock_design d;
  Docking_ScenarioParams scn; /* the canonical scenario it publishes (8 kB of text: not on the stack) */
  bool abort_approach;        /* a fault before contact: back away */
  bool guided;
  dock_guidance gd;
  dock_guidance_mode mode_logged;
  bool have_nav, have_status;
  Docking_RelNavSensor nav;   /* newest navigation sample */
  Docking_LatchStatus status; /* newest latch status */
  int64_t thrust_step;        /* last step a thrust was commanded for */
  int verdict_logged;
} gnc_node;

int dock_gnc_scenario_and_plan(const dock_params *prm, uint32_t docking_id, Docking_ScenarioParams *scn,
                               Docking_ApproachPlan *plan, dock_design *d, bool *refined, dock_error *err)
{
  memset(scn, 0, sizeof *scn);
  scn->docking_id = docking_id;
  int rc = dock_scenario_to_text(prm, scn->ini, sizeof scn->ini, err);
  if (rc != DOCK_OK) return rc;
  /* the canonical scenario text must read back to the very doubles every component will use */
  dock_params back;
  if ((rc = dock_scenario_from_text(scn->ini, "canonical scenario", &back, err)) != DOCK_OK) return rc;
  if (!dock_scenario_same_values(prm, &back))
    return dock_fail(err, DOCK_ERR_STATE, "the canonical scenario text does not read back bit-exact");
  scn->hash = dock_scenario_hash(scn->ini);
  *refined = false;
  if ((rc = dock_design_compute(prm, d, err)) != DOCK_OK || (rc = dock_refine_plan(prm, &d->U_planned, refined, err)) != DOCK_OK)
    return rc;
  memset(plan, 0, sizeof *plan);
  plan->docking_id = docking_id;
  plan->scenario_hash = scn->hash;
  dock_conv_plan(d, plan);
  return DOCK_OK;
}

static int publish_scenario(gnc_node *g, dock_exec *x)
{
  dock_error err = {{0}};
  bool refined = false;
  Docking_ApproachPlan p;
  int rc = dock_gnc_scenario_and_plan(dock_exec_params(x), dock_exec_options(x)->docking_id, &g->scn, &p, &g->d, &refined, &err);
  if (rc != DOCK_OK) {
    dock_exec_log(x, "%s", err.msg);
    return rc;
  }
  dock_exec_set_scenario_hash(x, g->scn.hash);
  if ((rc = dock_exec_write(x, DOCK_T_SCENARIO_PARAMS, &g->scn, 0)) != DOCK_OK ||
      (rc = dock_exec_write(x, DOCK_T_APPROACH_PLAN, &p, 0)) != DOCK_OK)
    return rc;
  dock_exec_log(x, "scenario %016llx published; plan: e_I = %.4g, U_cmd = %.6g m/s, U = %.17g m/s (%s)",
                (unsigned long long)dock_exec_scenario_hash(x), g->d.e_I, g->d.U_cmd, g->d.U_planned,
                dock_exec_params(x)->given[DOCK_DP_U] ? "scenario"
                : refined                             ? "planner, refined by simulation"
                                                      : "planner");
  return DOCK_OK;
}

/* The final verdict, and what GNC does about it (in a guided approach the guidance law acts on it). */
static void log_verdict(gnc_node *g, dock_exec *x, const Docking_LatchStatus *s)
{
  if (!s->run_complete || g->verdict_logged) return;
  g->verdict_logged = 1;
  const char *action = "hold";
  if (s->verdict == DOCK_LATCH_VERDICT_REBOUND || s->verdict == DOCK_LATCH_VERDICT_NO_CAPTURE) action = "back away";
  if (s->verdict == DOCK_LATCH_VERDICT_MODEL_LIMIT) action = "abort";
  dock_exec_log(x, "verdict %s at step %lld: %s%s", s->verdict_name, (long long)s->step, action,
                g->guided ? "" : " (coast approach: no thrust to command)");
}

static int on_status(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  gnc_node *g = self;
  const Docking_LatchStatus *st = sample;
  if (refused != NULL) return DOCK_OK; /* the newest valid status stands */
  if (!g->have_status || st->step >= g->status.step) {
    g->status = *st;
    g->have_status = true;
    log_verdict(g, x, st);
  }
  return DOCK_OK;
}

static int on_nav(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  gnc_node *g = self;
  g->nav = *(const Docking_RelNavSensor *)sample;
  /* out of range or wrong step: navigation is lost for this period; dock_guidance_step refuses a
   * NaN gap and commands zero thrust */
  if (refused != NULL) g->nav.gap = NAN;
  g->have_nav = true;
  (void)x;
  return DOCK_OK;
}

/* FaultReport from the latch monitor: abort before contact, hold after. */
static int on_fault(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  gnc_node *g = self;
  const Docking_FaultReport *f = sample;
  if (refused != NULL || !f->active) return DOCK_OK;
  if (f->kind != Docking_COMMAND_LOST && f->kind != Docking_SENSOR_LOST) return DOCK_OK;
  bool contact = f->contact_begun || (g->have_status && g->status.contacts > 0);
  if (dock_exec_options(x)->time_mode == DOCK_TIME_LOCKSTEP) {
    /* lockstep: no period runs without its command, so simulated time stands still while the
     * controller is gone; there is nothing to abort from (a restarted one resumes the run) */
    dock_exec_log_at(x, DOCK_LOG_WARNING, "fault %s at step %lld in lockstep: the plant waits for its answer; no abort",
                     dock_fault_kind_name(f->kind), (long long)f->step);
  } else if (contact) {
    dock_exec_log_at(x, DOCK_LOG_WARNING, "fault %s at step %lld after contact began: no abort (%s)",
                     dock_fault_kind_name(f->kind), (long long)f->step, g->guided ? "guidance goes on" : "coast approach");
  } else if (!g->abort_approach) {
    g->abort_approach = true;
    dock_exec_log_at(x, DOCK_LOG_WARNING, "ABORT at step %lld: %s before contact; %s",
                     (long long)(g->have_nav ? g->nav.step : f->step), dock_fault_kind_name(f->kind),
                     g->guided ? "guidance backs away (thrust away from the Target), then keeps station"
                               : "coast approach: no thrust to command, the Chaser drifts on with the probe unpowered");
  }
  return DOCK_OK;
}

/* The thrust of sample k: from RelNavSensor k and the latch state after sample k (LatchStatus
 * k; after the monitor's final status, that one). */
static int command_thrust(gnc_node *g, dock_exec *x)
{
  if (!g->guided || !g->have_nav || g->nav.step <= g->thrust_step) return DOCK_OK;
  if (!g->have_status || (g->status.step < g->nav.step && !g->status.run_complete)) return DOCK_OK;
  dock_latch_summary seen;
  memset(&seen, 0, sizeof seen);
  dock_conv_summary_from_status(&g->status, &seen);
  dock_guidance_input in = {g->nav.gap, g->nav.u_rel,
                            dock_guidance_latch_from_summary(seen.latched, seen.has_u_rel_post, seen.U_rel_post_first)};
  if (g->abort_approach && in.latch == DOCK_GUIDANCE_LATCH_PENDING) in.latch = DOCK_GUIDANCE_LATCH_FAILED; /* back away */
  double F_thr = 0.0;
  if (dock_guidance_step(&g->gd, &in, &F_thr) != DOCK_OK) {
    dock_exec_count_rejected(x);
    dock_exec_log(x, "step %lld: refused a RelNavSensor sample (NaN or infinite); thrust cut", (long long)g->nav.step);
    F_thr = 0.0;
  }
  if (g->gd.mode != g->mode_logged) {
    dock_exec_log(x, "guidance %s -> %s at step %lld (gap %.4f m, u_rel %.4f m/s)", dock_guidance_mode_name(g->mode_logged),
                  dock_guidance_mode_name(g->gd.mode), (long long)g->nav.step, g->nav.gap, g->nav.u_rel);
    g->mode_logged = g->gd.mode;
  }
  Docking_ThrustCommand c = {.docking_id = dock_exec_options(x)->docking_id, .step = g->nav.step, .t = g->nav.t, .F_thr = F_thr};
  g->thrust_step = g->nav.step;
  return dock_exec_write(x, DOCK_T_THRUST_COMMAND, &c, c.step);
}

static int configure(void *self, dock_exec *x)
{
  gnc_node *g = self;
  g->thrust_step = -1;
  g->guided = dock_exec_params(x)->approach == DOCK_APPROACH_GUIDED;
  (void)dock_exec_output(x, DOCK_T_SCENARIO_PARAMS, false);
  (void)dock_exec_output(x, DOCK_T_APPROACH_PLAN, false);
  if (g->guided) (void)dock_exec_output(x, DOCK_T_THRUST_COMMAND, true);
  const dock_input nav = {DOCK_T_RELNAV_SENSOR, DOCK_IN_PACER | DOCK_IN_REQUIRED, on_nav, NULL};
  /* the monitor's status: only the participant proven as the monitor is obeyed, and no other
   * writer's copies push its samples out; watched, so that a restarted monitor is bound once the
   * old one's writer lapsed */
  const unsigned status_flags = DOCK_IN_REQUIRED | DOCK_IN_KEEP_ALL | DOCK_IN_ONE_WRITER | DOCK_IN_WATCH;
  const dock_input status = {DOCK_T_LATCH_STATUS, status_flags, on_status, dock_latch_check_status_any};
  const dock_input fault = {DOCK_T_FAULT_REPORT, 0, on_fault, NULL};
  int rc;
  if ((rc = dock_exec_input_add(x, &nav)) != DOCK_OK || (rc = dock_exec_input_add(x, &status)) != DOCK_OK ||
      (rc = dock_exec_input_add(x, &fault)) != DOCK_OK)
    return rc;
  for (int t = 0; t < DOCK_T_COUNT; t++)
    if (dock_exec_writer(x, t) < 0) return DOCK_ERR_IO;
  if ((rc = publish_scenario(g, x)) != DOCK_OK) return rc;
  if (g->guided) {
    dock_error err = {{0}};
    dock_guidance_config cfg;
    if ((rc = dock_guidance_config_from_params(dock_exec_params(x), g->d.U_planned, &cfg, &err)) != DOCK_OK ||
        (rc = dock_guidance_init(&g->gd, &cfg, &err)) != DOCK_OK) {
      dock_exec_log(x, "%s", err.msg);
      return rc;
    }
    dock_guidance_reset(&g->gd);
    g->mode_logged = g->gd.mode;
  }
  dock_exec_health(x, Docking_WAITING, 0, 0.0, "waiting for dock-plant");
  dock_exec_set_running_detail(x, "plan published");
  return DOCK_OK;
}

static int step(void *self, dock_exec *x)
{
  int rc = command_thrust(self, x);
  if (rc != DOCK_OK) return rc;
  return dock_exec_run_over(x) ? DOCK_EXEC_DONE : DOCK_OK;
}

static int finish(void *self, dock_exec *x, int rc, char *detail, size_t len)
{
  (void)self;
  (void)x;
  snprintf(detail, len, "run over");
  return rc;
}

const dock_component dock_gnc_component = {
    .name = "dock-gnc",
    .id = Docking_GNC,
    .summary = "The approach planner on DDS: publishes ScenarioParams and ApproachPlan, reads RelNavSensor and LatchStatus.",
    .size = sizeof(gnc_node),
    .owns_scenario = true,
    .configure = configure,
    .step = step,
    .finish = finish,
};
