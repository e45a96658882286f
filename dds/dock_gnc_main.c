/*
 * dock-gnc: the approach planner (dock_design_compute) on DDS. It owns the scenario: it
 * publishes the canonical ScenarioParams and the ApproachPlan (both TRANSIENT_LOCAL, so a
 * late joiner gets them), reads RelNavSensor and the latch monitor's verdict, and in a guided
 * approach would command the thrust on body 1 (the guidance law is not in this build yet).
 */
#include <stdio.h>
#include <string.h>

#include "dock_cli.h"
#include "dock_convert.h"
#include "dock_design.h"
#include "dock_node.h"
#include "dock_scenario_text.h"

#define NAME "dock-gnc"

typedef struct gnc_node {
  dock_node n;
  dock_params prm;
  dock_design d;
  uint64_t hash;
  dds_entity_t wr_scn, wr_plan, rd_relnav, rd_status;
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
                g->prm.given[DP_U] ? "scenario" : "planner");
  return DOCK_OK;
}

static int setup(gnc_node *g, int argc, char **argv)
{
  dock_node *n = &g->n;
  g->wr_scn = dock_node_writer(n, DOCK_T_SCENARIO_PARAMS);
  g->wr_plan = dock_node_writer(n, DOCK_T_APPROACH_PLAN);
  g->rd_relnav = dock_node_reader(n, DOCK_T_RELNAV_SENSOR);
  g->rd_status = dock_node_reader(n, DOCK_T_LATCH_STATUS);
  if (g->wr_scn < 0 || g->wr_plan < 0 || g->rd_relnav < 0 || g->rd_status < 0) return DOCK_ERR_IO;
  int rc = publish_scenario(g, argc, argv);
  if (rc != DOCK_OK) return rc;
  if (g->prm.approach == DOCK_APPROACH_GUIDED) {
    dock_node_log(n, "approach = guided: the guidance law (gnc/approach_guidance.h) is not in this build yet");
    return DOCK_ERR_BAD_PARAM;
  }
  dock_node_health(n, Docking_WAITING, 0, 0.0, "waiting for dock-plant");
  dds_entity_t ents[] = {g->rd_relnav, g->rd_status};
  return dock_node_wait_matched(n, ents, 2, 0, NULL, 0);
}

/* Coast approach: nothing to command; the verdict decides what GNC would do next. */
static void on_status(gnc_node *g, const Docking_LatchStatus *s)
{
  if (!s->run_complete || g->verdict_logged) return;
  g->verdict_logged = 1;
  const char *action = "hold";
  if (s->verdict == LATCH_VERDICT_REBOUND || s->verdict == LATCH_VERDICT_NO_CAPTURE) action = "back away";
  if (s->verdict == LATCH_VERDICT_MODEL_LIMIT) action = "abort";
  dock_node_log(&g->n, "verdict %s at step %lld: %s (coast approach: no thrust to command)", s->verdict_name,
                (long long)s->step, action);
}

static int run(gnc_node *g)
{
  int64_t last_ns = dock_now_ns();
  bool started = false;
  for (;;) {
    void *buf[8] = {NULL};
    dds_sample_info_t info[8];
    int got = dds_take(g->rd_status, buf, info, 8, 8);
    for (int i = 0; i < got; i++)
      if (info[i].valid_data && dock_node_mine(&g->n, ((Docking_LatchStatus *)buf[i])->docking_id))
        on_status(g, buf[i]);
    if (got > 0) dds_return_loan(g->rd_status, buf, got);
    buf[0] = NULL;
    int gotn = dds_take(g->rd_relnav, buf, info, 8, 8);
    bool ended = false, gone = false;
    for (int i = 0; i < gotn; i++) {
      const Docking_RelNavSensor *s = buf[i];
      if (info[i].valid_data && dock_node_mine(&g->n, s->docking_id)) {
        g->last_step = s->step;
        started = true;
        last_ns = dock_now_ns();
      }
      if (info[i].instance_state == DDS_IST_NOT_ALIVE_DISPOSED) ended = true;
      if (info[i].instance_state == DDS_IST_NOT_ALIVE_NO_WRITERS) gone = true;
    }
    if (gotn > 0) dds_return_loan(g->rd_relnav, buf, gotn);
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
    if (got <= 0 && gotn <= 0) dock_node_wait(&g->n, DDS_MSECS(100));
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
  int rc = setup(&g, argc, argv);
  if (rc == DOCK_OK) {
    dock_node_health(&g.n, Docking_RUNNING, 0, 0.0, "plan published");
    rc = run(&g);
  }
  return dock_node_finish(&g.n, rc, g.last_step, 0.0, "run over");
}
