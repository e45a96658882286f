/*
 * dock-impedance: the impedance controller library (impedance_step) on DDS.
 * ProbeSensor (joint encoder, load cell) in, ActuatorCommand out, one per sample.
 */
#include <stdio.h>
#include <string.h>

#include "dock_cli.h"
#include "dock_fault.h"
#include "dock_convert.h"
#include "dock_node.h"
#include "impedance.h"

#define NAME "dock-impedance"

typedef struct imp_node {
  dock_node n;
  dock_params prm;
  uint64_t hash;
  impedance ctl;
  dds_entity_t rd_scn, rd_probe, wr_act;
  int64_t last_step;
  double last_issued, last_applied; /* held when a sensor sample is refused */
} imp_node;

static int setup(imp_node *in, int argc, char **argv)
{
  dock_node *n = &in->n;
  dock_error err = {{0}};
  in->rd_scn = dock_node_reader(n, DOCK_T_SCENARIO_PARAMS);
  in->rd_probe = dock_node_reader(n, DOCK_T_PROBE_SENSOR);
  in->wr_act = dock_node_writer(n, DOCK_T_ACTUATOR_COMMAND);
  if (in->rd_scn < 0 || in->rd_probe < 0 || in->wr_act < 0) return DOCK_ERR_IO;
  dock_params local;
  if (n->opt.scenario_given && dock_cli_load_scenario(argc, argv, &local, &err) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return DOCK_ERR_BAD_PARAM;
  }
  dock_node_health(n, Docking_WAITING, 0, 0.0, "waiting for ScenarioParams");
  int rc = dock_node_wait_scenario(n, in->rd_scn, n->opt.scenario_given ? &local : NULL, &in->prm, &in->hash);
  if (rc != DOCK_OK) return rc;
  impedance_config cfg;
  if ((rc = impedance_config_from_params(&in->prm, &cfg, &err)) != DOCK_OK ||
      (rc = impedance_init(&in->ctl, &cfg, &err)) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return rc;
  }
  dds_entity_t ents[] = {in->rd_probe, in->wr_act};
  return dock_node_wait_matched(n, ents, 2, 0, NULL, 0);
}

/* One sample: one command. A refused sample (NaN) issues no new command: the last one is
 * sent again for this step, so the plant keeps its actuator where it was. */
static int on_probe(imp_node *in, const Docking_ProbeSensor *s)
{
  impedance_input x = {s->extension, s->extension_rate, s->F_ix};
  double issued, applied;
  dock_sample_limits lim;
  dock_sample_limits_from_params(&in->prm, in->n.opt.docking_id, &lim);
  dock_error why;
  if (dock_check_probe_sensor(s, &lim, &why) != DOCK_OK) {
    /* out of range, wrong key or step: the same answer as for NaN, with the reason */
    in->n.rejected_inputs++;
    dock_node_log(&in->n, "%s; repeating the last command", why.msg);
    issued = in->last_issued;
    applied = in->last_applied;
  } else if (impedance_step(&in->ctl, &x, &issued, &applied) != DOCK_OK) {
    in->n.rejected_inputs++;
    dock_node_log(&in->n, "step %lld: refused a ProbeSensor sample (NaN or infinite); repeating the last command",
                  (long long)s->step);
    issued = in->last_issued;
    applied = in->last_applied;
  }
  in->last_issued = issued;
  in->last_applied = applied;
  in->last_step = s->step;
  Docking_ActuatorCommand c = {.docking_id = in->n.opt.docking_id, .step = s->step, .t = s->t,
                               .F_c_issued = issued, .F_c_applied = applied};
  int rc = dds_write(in->wr_act, &c);
  if (rc != DDS_RETCODE_OK) {
    dock_node_log(&in->n, "publishing ActuatorCommand of step %lld failed: %s", (long long)s->step, dds_strretcode(rc));
    return DOCK_ERR_IO;
  }
  return DOCK_OK;
}

/* @return DOCK_OK when the plant ended the run, else a failure status. */
static int run(imp_node *in)
{
  int64_t last_ns = dock_now_ns(), gone_since = 0;
  bool started = false;
  for (;;) {
    dock_live_assert(&in->n);
    void *buf[8] = {NULL};
    dds_sample_info_t info[8];
    int got = dds_take(in->rd_probe, buf, info, 8, 8);
    int rc = DOCK_OK;
    bool ended = false, gone = false;
    for (int i = 0; i < got && rc == DOCK_OK; i++) {
      const Docking_ProbeSensor *s = buf[i];
      if (info[i].valid_data && dock_node_mine(&in->n, s->docking_id)) {
        rc = on_probe(in, s);
        started = true;
        last_ns = dock_now_ns();
      }
      if (info[i].instance_state == DDS_IST_NOT_ALIVE_DISPOSED) ended = true;
      if (info[i].instance_state == DDS_IST_NOT_ALIVE_NO_WRITERS) gone = true;
    }
    if (got > 0) dds_return_loan(in->rd_probe, buf, got);
    /* NO_WRITERS also follows a short lapse of the plant's lease: only a departure counts */
    if (gone || (started && got <= 0)) gone = dock_writer_gone(in->rd_probe, &gone_since);
    if (rc != DOCK_OK) return rc;
    if (ended) return DOCK_OK;
    if (gone) {
      dock_node_log(&in->n, "dock-plant left before the end of the run (after step %lld)", (long long)in->last_step);
      return DOCK_ERR_STATE;
    }
    if (dock_node_stop_signal()) return DOCK_ERR_STATE;
    double quiet = (double)(dock_now_ns() - last_ns) * 1e-9;
    double limit = started ? in->n.opt.step_timeout : in->n.opt.startup_timeout;
    if (quiet > limit) {
      dock_node_log(&in->n, "no ProbeSensor sample for %g s: dock-plant stopped publishing", limit);
      return DOCK_ERR_STATE;
    }
    if (got <= 0) dock_node_wait(&in->n, DDS_MSECS(DOCK_LIVE_ASSERT_MS));
  }
}

int main(int argc, char **argv)
{
  static imp_node in;
  dock_node_opts opt;
  int st = dock_node_parse_simple(NAME, argc, argv,
                                  "usage: " NAME " [flags]\nThe impedance controller on DDS: ProbeSensor in, "
                                  "ActuatorCommand out.\n",
                                  &opt);
  if (st >= 0) return st;
  dock_node_install_signals();
  if (dock_node_init(&in.n, NAME, Docking_IMPEDANCE, &opt) != DOCK_OK) return DOCK_EXIT_FAILURE;
  in.last_step = -1;
  int rc = setup(&in, argc, argv);
  if (rc == DOCK_OK) {
    dock_node_health(&in.n, Docking_RUNNING, 0, 0.0, "answering ProbeSensor with ActuatorCommand");
    rc = run(&in);
  }
  if (rc == DOCK_OK) (void)dds_wait_for_acks(in.wr_act, DDS_SECS(2));
  char detail[96];
  snprintf(detail, sizeof detail, "run over after step %lld, %lld refused sensor samples", (long long)in.last_step,
           (long long)in.n.rejected_inputs);
  return dock_node_finish(&in.n, rc, in.last_step, 0.0, detail);
}
