/*
 * dock-latch-monitor: the latch monitor library (latch_monitor_observe) on DDS.
 * LatchSensor (time-tagged edges, then the sample) in; LatchStatus (verdict, summary, and
 * whether the sample is the run's last) out, one per sample.
 *
 * It is also the stack's fault reporter (docs/fault-tolerance.md): it watches the liveliness
 * of the impedance controller's ActuatorCommand and publishes FaultReport COMMAND_LOST when
 * it stops. LatchSensor is TRANSIENT_LOCAL with the whole history kept, so a restarted monitor
 * replays every sample since step 0 and resumes in the very state it had.
 */
#include <stdio.h>
#include <string.h>

#include "dock_cli.h"
#include "dock_convert.h"
#include "dock_fault.h"
#include "dock_node.h"
#include "dock_run.h"
#include "latch_monitor.h"

#define NAME "dock-latch-monitor"

typedef struct mon_node {
  dock_node n;
  dock_params prm;
  uint64_t hash;
  latch_monitor lm;
  int64_t k_last;
  double t_last_sample;   /* [s] the last regular sample observed: the run's end time */
  dds_entity_t rd_scn, rd_latch, wr_status, rd_act, wr_fault;
  dock_watch act;           /* the impedance controller's commands */
  int64_t last_step;
  bool complete, ended, gone;
  int contacts_logged;
  bool latch_logged;
} mon_node;

/* A reader that only watches its writer's liveliness: BEST_EFFORT, so that a killed monitor
 * never holds back the controller's reliable writer (Cyclone throttles a reliable writer on a
 * reader that acknowledges nothing until that reader's participant lease expires). */
static dds_entity_t liveliness_reader(dock_node *n, dock_topic_id id)
{
  const dock_topic_info *t = dock_topic_info_of(id);
  dds_entity_t tp = dds_create_topic(n->participant, t->desc, t->name, NULL, NULL);
  if (tp < 0) {
    dock_node_log(n, "cannot create topic %s: %s", t->name, dds_strretcode(tp));
    return tp;
  }
  dds_qos_t *q = dock_qos_create(id);
  dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  dds_entity_t rd = dds_create_reader(n->participant, tp, q, NULL);
  dds_delete_qos(q);
  if (rd < 0) dock_node_log(n, "cannot create a reader of %s: %s", t->name, dds_strretcode(rd));
  return rd;
}

static int setup(mon_node *m, int argc, char **argv)
{
  dock_node *n = &m->n;
  dock_error err = {{0}};
  m->rd_scn = dock_node_reader(n, DOCK_T_SCENARIO_PARAMS);
  m->rd_latch = dock_node_reader(n, DOCK_T_LATCH_SENSOR);
  m->wr_status = dock_node_writer(n, DOCK_T_LATCH_STATUS);
  m->rd_act = liveliness_reader(n, DOCK_T_ACTUATOR_COMMAND);
  m->wr_fault = dock_node_writer(n, DOCK_T_FAULT_REPORT);
  if (m->rd_scn < 0 || m->rd_latch < 0 || m->wr_status < 0 || m->rd_act < 0 || m->wr_fault < 0) return DOCK_ERR_IO;
  dock_watch_init(&m->act, n, m->rd_act, "ActuatorCommand", Docking_IMPEDANCE);
  dock_params local;
  if (n->opt.scenario_given && dock_cli_load_scenario(argc, argv, &local, &err) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return DOCK_ERR_BAD_PARAM;
  }
  dock_node_health(n, Docking_WAITING, 0, 0.0, "waiting for ScenarioParams");
  int rc = dock_node_wait_scenario(n, m->rd_scn, n->opt.scenario_given ? &local : NULL, &m->prm, &m->hash);
  if (rc != DOCK_OK) return rc;
  if ((rc = latch_monitor_init(&m->lm, m->prm.settle_time, &err)) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return rc;
  }
  m->k_last = dock_run_last_sample(&m->prm);
  dds_entity_t ents[] = {m->rd_latch, m->wr_status};
  return dock_node_wait_matched(n, ents, 2, 0, NULL, 0);
}

static void log_changes(mon_node *m)
{
  const latch_summary *s = latch_monitor_summary(&m->lm);
  if (s->contacts > m->contacts_logged) {
    m->contacts_logged = s->contacts;
    dock_node_log(&m->n, "impact %d begins", s->contacts);
  }
  if (s->latched && !m->latch_logged) {
    m->latch_logged = true;
    dock_node_log(&m->n, "captured at t = %.9f s after %d impact(s)", s->t_latch, s->contacts_before_latch);
  }
}

static int on_latch(mon_node *m, const Docking_LatchSensor *s)
{
  if (m->complete) return DOCK_OK; /* real time: the plant may run a few periods past the end */
  dock_sample_limits lim;
  dock_sample_limits_from_params(&m->prm, m->n.opt.docking_id, &lim);
  dock_error why;
  if (dock_check_latch_sensor(s, &lim, &why) != DOCK_OK) {
    /* its edges are one period's: refuse it whole, as a malformed observation */
    m->n.rejected_inputs++;
    dock_node_log(&m->n, "%s", why.msg);
    return DOCK_ERR_BAD_INPUT;
  }
  for (uint32_t i = 0; i < s->edges._length; i++) {
    latch_obs o;
    dock_conv_obs_from_edge(&s->edges._buffer[i], &o);
    int rc = latch_monitor_observe(&m->lm, &o);
    if (rc != DOCK_OK) {
      m->n.rejected_inputs++;
      dock_node_log(&m->n, "step %lld: refused latch observation %u (kind %d, t = %.9f s): %s", (long long)s->step, i,
                    (int)o.kind, o.t, dock_status_name(rc));
      return rc;
    }
    if (o.kind == LATCH_OBS_SAMPLE) m->t_last_sample = o.t;
  }
  log_changes(m);
  m->last_step = s->step;
  /* dock_run's end test, on the monitor's own state after the sample */
  m->complete = s->step >= m->k_last || latch_monitor_run_complete(&m->lm, s->step, m->prm.dt_control);
  if (m->complete) {
    latch_monitor_finish(&m->lm, m->t_last_sample);
    dock_node_log(&m->n, "verdict %s at step %lld", latch_verdict_name(latch_monitor_summary(&m->lm)->verdict),
                  (long long)s->step);
  }
  Docking_LatchStatus st;
  memset(&st, 0, sizeof st);
  st.docking_id = m->n.opt.docking_id;
  st.step = s->step;
  st.t = s->t;
  dock_conv_status_from_summary(latch_monitor_summary(&m->lm), &st);
  st.run_complete = m->complete;
  int rc = dds_write(m->wr_status, &st);
  if (rc != DDS_RETCODE_OK) {
    dock_node_log(&m->n, "publishing LatchStatus of step %lld failed: %s", (long long)s->step, dds_strretcode(rc));
    return DOCK_ERR_IO;
  }
  return DOCK_OK;
}

/* The controller's commands: taken only to time them; their writer's liveliness is the fault. */
static int watch_controller(mon_node *m)
{
  void *buf[16] = {NULL};
  dds_sample_info_t info[16];
  int got;
  while ((got = dds_take(m->rd_act, buf, info, 16, 16)) > 0) {
    for (int i = 0; i < got; i++)
      if (info[i].valid_data) m->act.last_sample_ns = dock_now_ns();
    dds_return_loan(m->rd_act, buf, got);
    buf[0] = NULL;
  }
  int ch = dock_watch_poll(&m->act, dock_watch_grace_ns(&m->n));
  if (ch == 0) return DOCK_OK;
  const latch_summary *s = latch_monitor_summary(&m->lm);
  char d[200];
  if (ch > 0)
    snprintf(d, sizeof d, "no live ActuatorCommand writer: the plant commands zero force; %s",
             s->contacts > 0 ? "contact has begun: GNC holds" : "no contact yet: GNC aborts the approach");
  else
    snprintf(d, sizeof d, "ActuatorCommand writer alive again (real time: the plant obeys its fresh commands again; lockstep: it stays safe for this run)");
  return dock_fault_publish(&m->n, m->wr_fault, Docking_COMMAND_LOST, Docking_IMPEDANCE, m->last_step,
                            m->last_step >= 0 ? (double)m->last_step * m->prm.dt_control : 0.0, ch > 0, s->contacts > 0,
                            dock_watch_silence_ms(&m->act), d);
}

static int run(mon_node *m)
{
  int64_t last_ns = dock_now_ns(), gone_since = 0;
  bool started = false;
  for (;;) {
    dock_live_assert(&m->n);
    if (watch_controller(m) != DOCK_OK) return DOCK_ERR_IO;
    void *buf[8] = {NULL};
    dds_sample_info_t info[8];
    int got = dds_take(m->rd_latch, buf, info, 8, 8);
    int rc = DOCK_OK;
    for (int i = 0; i < got && rc == DOCK_OK; i++) {
      const Docking_LatchSensor *s = buf[i];
      if (info[i].valid_data && dock_node_mine(&m->n, s->docking_id)) {
        rc = on_latch(m, s);
        started = true;
        last_ns = dock_now_ns();
      }
      if (info[i].instance_state == DDS_IST_NOT_ALIVE_DISPOSED) m->ended = true;
      if (info[i].instance_state == DDS_IST_NOT_ALIVE_NO_WRITERS) m->gone = true;
    }
    if (got > 0) dds_return_loan(m->rd_latch, buf, got);
    if (rc != DOCK_OK) return rc;
    /* the instance state shows on every sample still queued: the end counts once they are taken */
    if (got > 0) continue;
    if (m->ended) {
      if (!m->complete) {
        dock_node_log(&m->n, "dock-plant ended the run at step %lld before the monitor's end", (long long)m->last_step);
        return DOCK_ERR_STATE;
      }
      return DOCK_OK;
    }
    /* NO_WRITERS also follows a short lapse of the plant's lease: only a departure counts */
    if (m->gone || started) m->gone = dock_writer_gone(m->rd_latch, &gone_since);
    if (m->gone) {
      dock_node_log(&m->n, "dock-plant left before the end of the run (after step %lld)", (long long)m->last_step);
      return DOCK_ERR_STATE;
    }
    if (dock_node_stop_signal()) return DOCK_ERR_STATE;
    double quiet = (double)(dock_now_ns() - last_ns) * 1e-9;
    double limit = started ? m->n.opt.step_timeout : m->n.opt.startup_timeout;
    if (quiet > limit) {
      dock_node_log(&m->n, "no LatchSensor sample for %g s: dock-plant stopped publishing", limit);
      return DOCK_ERR_STATE;
    }
    dock_node_wait(&m->n, DDS_MSECS(DOCK_LIVE_ASSERT_MS));
  }
}

int main(int argc, char **argv)
{
  static mon_node m;
  dock_node_opts opt;
  int st = dock_node_parse_simple(NAME, argc, argv,
                                  "usage: " NAME " [flags]\nThe latch monitor on DDS: LatchSensor in, LatchStatus out.\n",
                                  &opt);
  if (st >= 0) return st;
  dock_node_install_signals();
  if (dock_node_init(&m.n, NAME, Docking_LATCH_MONITOR, &opt) != DOCK_OK) return DOCK_EXIT_FAILURE;
  m.last_step = -1;
  int rc = setup(&m, argc, argv);
  if (rc == DOCK_OK) {
    dock_node_health(&m.n, Docking_RUNNING, 0, 0.0, "observing LatchSensor");
    rc = run(&m);
  }
  if (rc == DOCK_OK) (void)dds_wait_for_acks(m.wr_status, DDS_SECS(2));
  char detail[96];
  snprintf(detail, sizeof detail, "verdict %s", latch_verdict_name(latch_monitor_summary(&m.lm)->verdict));
  return dock_node_finish(&m.n, rc, m.last_step, m.t_last_sample, detail);
}
