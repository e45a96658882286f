/*
 * dock-gnc: the approach planner (dock_design_compute) on DDS. It owns the scenario: it
 * publishes the canonical ScenarioParams and the ApproachPlan (both TRANSIENT_LOCAL, so a
 * late joiner gets them), reads RelNavSensor and the latch monitor's status, and in a guided
 * approach commands the thrust on body 1 with the guidance law (guidance_step): one
 * ThrustCommand for sample k once it has RelNavSensor k and LatchStatus k, the inputs
 * dock_run gives guidance_step at that sample.
 *
 * Faults (docs/fault-tolerance.md): on the latch monitor's FaultReport COMMAND_LOST (the
 * impedance controller is gone, the plant commands zero force) before contact has begun,
 * GNC aborts the approach: the guidance law backs away (thrust away from the Target) and then
 * keeps station. After contact has begun it does not abort (the probe is already in the drogue).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dock_cli.h"
#include "dock_convert.h"
#include "dock_fault.h"
#include "approach_guidance.h"
#include "dock_design.h"
#include "dock_run.h"
#include "dock_node.h"
#include "dock_refine.h"
#include "dock_scenario_text.h"

#define NAME "dock-gnc"

typedef struct gnc_node {
  dock_node n;
  dock_params prm;
  dock_design d;
  uint64_t hash;
  dds_entity_t wr_scn, wr_plan, wr_thrust, rd_relnav, rd_status, rd_fault;
  bool abort_approach;          /* a fault before contact: back away */
  bool guided;
  guidance gd;
  guidance_mode mode_logged;
  bool have_nav, have_status;
  Docking_RelNavSensor nav;     /* newest navigation sample */
  Docking_LatchStatus status;   /* newest latch status */
  int64_t thrust_step;          /* last step a thrust was commanded for */
  int64_t last_step;
  int verdict_logged;
} gnc_node;

static int publish_scenario(gnc_node *g, int argc, char **argv)
{
  dock_node *n = &g->n;
  dock_error err = {{0}};
  int rc = dock_cli_load_scenario(argc, argv, &g->prm, &err);
  if (rc != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return DOCK_ERR_BAD_PARAM;
  }
  static Docking_ScenarioParams s;
  memset(&s, 0, sizeof s);
  s.docking_id = n->opt.docking_id;
  if ((rc = dock_scenario_to_text(&g->prm, s.ini, sizeof s.ini, &err)) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return rc;
  }
  /* What every component will read must give back these very doubles. */
  dock_params back;
  if ((rc = dock_scenario_from_text(s.ini, "canonical scenario", &back, &err)) != DOCK_OK ||
      !dock_scenario_same_values(&g->prm, &back)) {
    dock_node_log(n, "the canonical scenario text does not read back bit-exact: %s", rc ? err.msg : "values differ");
    return DOCK_ERR_STATE;
  }
  s.hash = g->hash = dock_scenario_hash(s.ini);
  if ((rc = dock_design_compute(&g->prm, &g->d, &err)) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return rc;
  }
  bool refined;
  if ((rc = dock_refine_plan(&g->prm, &g->d.U_planned, &refined, &err)) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return rc;
  }
  Docking_ApproachPlan p;
  memset(&p, 0, sizeof p);
  p.docking_id = n->opt.docking_id;
  p.scenario_hash = g->hash;
  dock_conv_plan(&g->d, &p);
  if ((rc = dds_write(g->wr_scn, &s)) != DDS_RETCODE_OK || (rc = dds_write(g->wr_plan, &p)) != DDS_RETCODE_OK) {
    dock_node_log(n, "publishing the scenario failed: %s", dds_strretcode(rc));
    return DOCK_ERR_IO;
  }
  dock_node_log(n, "scenario %016llx published; plan: e_I = %.4g, U_cmd = %.6g m/s, U = %.17g m/s (%s)",
                (unsigned long long)g->hash, g->d.e_I, g->d.U_cmd, g->d.U_planned,
                g->prm.given[DP_U] ? "scenario" : refined ? "planner, refined by simulation" : "planner");
  return DOCK_OK;
}

static int setup(gnc_node *g, int argc, char **argv)
{
  dock_node *n = &g->n;
  g->wr_scn = dock_node_writer(n, DOCK_T_SCENARIO_PARAMS);
  g->wr_plan = dock_node_writer(n, DOCK_T_APPROACH_PLAN);
  g->rd_relnav = dock_node_reader(n, DOCK_T_RELNAV_SENSOR);
  g->rd_status = dock_node_reader(n, DOCK_T_LATCH_STATUS);
  g->rd_fault = dock_node_reader(n, DOCK_T_FAULT_REPORT);
  if (g->wr_scn < 0 || g->wr_plan < 0 || g->rd_relnav < 0 || g->rd_status < 0 || g->rd_fault < 0) return DOCK_ERR_IO;
  int rc = publish_scenario(g, argc, argv);
  if (rc != DOCK_OK) return rc;
  g->guided = g->prm.approach == DOCK_APPROACH_GUIDED;
  if (g->guided) {
    dock_error err = {{0}};
    guidance_config cfg;
    g->wr_thrust = dock_node_writer(n, DOCK_T_THRUST_COMMAND);
    if (g->wr_thrust < 0) return DOCK_ERR_IO;
    if ((rc = guidance_config_from_params(&g->prm, g->d.U_planned, &cfg, &err)) != DOCK_OK ||
        (rc = guidance_init(&g->gd, &cfg, &err)) != DOCK_OK) {
      dock_node_log(n, "%s", err.msg);
      return rc;
    }
    guidance_reset(&g->gd);
    g->mode_logged = g->gd.mode;
  }
  dock_node_health(n, Docking_WAITING, 0, 0.0, "waiting for dock-plant");
  dds_entity_t ents[] = {g->rd_relnav, g->rd_status, g->wr_thrust};
  return dock_node_wait_matched(n, ents, g->guided ? 3 : 2, 0, NULL, 0);
}

/* The final verdict, and what GNC does about it (in a guided approach the guidance law acts on it). */
static void on_status(gnc_node *g, const Docking_LatchStatus *s)
{
  if (!s->run_complete || g->verdict_logged) return;
  g->verdict_logged = 1;
  const char *action = "hold";
  if (s->verdict == LATCH_VERDICT_REBOUND || s->verdict == LATCH_VERDICT_NO_CAPTURE) action = "back away";
  if (s->verdict == LATCH_VERDICT_MODEL_LIMIT) action = "abort";
  dock_node_log(&g->n, "verdict %s at step %lld: %s%s", s->verdict_name, (long long)s->step, action,
                g->guided ? "" : " (coast approach: no thrust to command)");
}

/* The thrust of sample k: from RelNavSensor k and the latch state after sample k (LatchStatus
 * k; after the monitor's final status, that one). */
static int command_thrust(gnc_node *g)
{
  if (!g->guided || !g->have_nav || g->nav.step <= g->thrust_step) return DOCK_OK;
  if (!g->have_status || (g->status.step < g->nav.step && !g->status.run_complete)) return DOCK_OK;
  latch_summary seen;
  memset(&seen, 0, sizeof seen);
  dock_conv_summary_from_status(&g->status, &seen);
  guidance_input in = {g->nav.gap, g->nav.u_rel, (guidance_latch_state)dock_run_latch_state(&seen)};
  if (g->abort_approach && in.latch == GUIDANCE_LATCH_PENDING) in.latch = GUIDANCE_LATCH_FAILED; /* back away */
  double F_thr = 0.0;
  if (guidance_step(&g->gd, &in, &F_thr) != DOCK_OK) {
    g->n.rejected_inputs++;
    dock_node_log(&g->n, "step %lld: refused a RelNavSensor sample (NaN or infinite); thrust cut", (long long)g->nav.step);
    F_thr = 0.0;
  }
  if (g->gd.mode != g->mode_logged) {
    dock_node_log(&g->n, "guidance %s -> %s at step %lld (gap %.4f m, u_rel %.4f m/s)", guidance_mode_name(g->mode_logged),
                  guidance_mode_name(g->gd.mode), (long long)g->nav.step, g->nav.gap, g->nav.u_rel);
    g->mode_logged = g->gd.mode;
  }
  Docking_ThrustCommand c = {.docking_id = g->n.opt.docking_id, .step = g->nav.step, .t = g->nav.t, .F_thr = F_thr};
  g->thrust_step = g->nav.step;
  int rc = dds_write(g->wr_thrust, &c);
  if (rc != DDS_RETCODE_OK) {
    dock_node_log(&g->n, "publishing ThrustCommand of step %lld failed: %s", (long long)c.step, dds_strretcode(rc));
    return DOCK_ERR_IO;
  }
  return DOCK_OK;
}

/* FaultReport from the latch monitor: abort before contact, hold after. */
static void take_faults(gnc_node *g)
{
  void *buf[8] = {NULL};
  dds_sample_info_t info[8];
  int got = dds_take(g->rd_fault, buf, info, 8, 8);
  for (int i = 0; i < got; i++) {
    const Docking_FaultReport *f = buf[i];
    if (!info[i].valid_data || !dock_node_mine(&g->n, f->docking_id) || !f->active) continue;
    if (f->kind != Docking_COMMAND_LOST && f->kind != Docking_SENSOR_LOST) continue;
    bool contact = f->contact_begun || (g->have_status && g->status.contacts > 0);
    if (contact) {
      dock_node_log(&g->n, "fault %s at step %lld after contact began: no abort (%s)", dock_fault_kind_name(f->kind),
                    (long long)f->step, g->guided ? "guidance goes on" : "coast approach");
    } else if (!g->abort_approach) {
      g->abort_approach = true;
      dock_node_log(&g->n, "ABORT at step %lld: %s before contact; %s", (long long)(g->have_nav ? g->nav.step : f->step),
                    dock_fault_kind_name(f->kind),
                    g->guided ? "guidance backs away (thrust away from the Target), then keeps station"
                              : "coast approach: no thrust to command, the Chaser drifts on with the probe unpowered");
    }
  }
  if (got > 0) dds_return_loan(g->rd_fault, buf, got);
}

static int run(gnc_node *g)
{
  int64_t last_ns = dock_now_ns(), gone_since = 0;
  bool started = false;
  for (;;) {
    dock_live_assert(&g->n);
    take_faults(g);
    void *buf[8] = {NULL};
    dds_sample_info_t info[8];
    int got = dds_take(g->rd_status, buf, info, 8, 8);
    for (int i = 0; i < got; i++) {
      const Docking_LatchStatus *st = buf[i];
      if (info[i].valid_data && dock_node_mine(&g->n, st->docking_id) && (!g->have_status || st->step >= g->status.step)) {
        g->status = *st;
        g->have_status = true;
        on_status(g, st);
      }
    }
    if (got > 0) dds_return_loan(g->rd_status, buf, got);
    buf[0] = NULL;
    int gotn = dds_take(g->rd_relnav, buf, info, 8, 8);
    bool ended = false, gone = false;
    for (int i = 0; i < gotn; i++) {
      const Docking_RelNavSensor *s = buf[i];
      if (info[i].valid_data && dock_node_mine(&g->n, s->docking_id)) {
        dock_sample_limits lim;
        dock_sample_limits_from_params(&g->prm, g->n.opt.docking_id, &lim);
        dock_error why;
        if (dock_check_relnav_sensor(s, &lim, &why) != DOCK_OK) {
          /* out of range or wrong step: navigation is lost for this period, cut thrust */
          g->n.rejected_inputs++;
          dock_node_log(&g->n, "%s; thrust cut", why.msg);
          Docking_RelNavSensor cut = *s;
          cut.gap = NAN; /* guidance_step refuses it and commands zero thrust */
          g->nav = cut;
        } else {
          g->nav = *s;
        }
        g->have_nav = true;
        g->last_step = s->step;
        started = true;
        last_ns = dock_now_ns();
      }
      if (info[i].instance_state == DDS_IST_NOT_ALIVE_DISPOSED) ended = true;
      if (info[i].instance_state == DDS_IST_NOT_ALIVE_NO_WRITERS) gone = true;
    }
    if (gotn > 0) dds_return_loan(g->rd_relnav, buf, gotn);
    /* NO_WRITERS also follows a short lapse of the plant's lease: only a departure counts */
    if (gone || (started && gotn <= 0)) gone = dock_writer_gone(g->rd_relnav, &gone_since);
    int rc = command_thrust(g);
    if (rc != DOCK_OK) return rc;
    if (ended) return DOCK_OK;
    if (gone) {
      dock_node_log(&g->n, "dock-plant left before the end of the run (after step %lld)", (long long)g->last_step);
      return DOCK_ERR_STATE;
    }
    if (dock_node_stop_signal()) return DOCK_ERR_STATE;
    double quiet = (double)(dock_now_ns() - last_ns) * 1e-9;
    double limit = started ? g->n.opt.step_timeout : g->n.opt.startup_timeout;
    if (quiet > limit) {
      dock_node_log(&g->n, "no RelNavSensor sample for %g s: dock-plant stopped publishing", limit);
      return DOCK_ERR_STATE;
    }
    if (got <= 0 && gotn <= 0) dock_node_wait(&g->n, DDS_MSECS(DOCK_LIVE_ASSERT_MS));
  }
}

int main(int argc, char **argv)
{
  static gnc_node g;
  dock_node_opts opt;
  int st = dock_node_parse_simple(NAME, argc, argv,
                                  "usage: " NAME " [flags]\nThe approach planner on DDS: publishes ScenarioParams and "
                                  "ApproachPlan, reads RelNavSensor and LatchStatus.\n",
                                  &opt);
  if (st >= 0) return st;
  dock_node_install_signals();
  if (dock_node_init(&g.n, NAME, Docking_GNC, &opt) != DOCK_OK) return DOCK_EXIT_FAILURE;
  g.last_step = -1;
  g.thrust_step = -1;
  int rc = setup(&g, argc, argv);
  if (rc == DOCK_OK) {
    dock_node_health(&g.n, Docking_RUNNING, 0, 0.0, "plan published");
    rc = run(&g);
  }
  return dock_node_finish(&g.n, rc, g.last_step, 0.0, "run over");
}
