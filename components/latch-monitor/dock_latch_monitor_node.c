/*
 * dock-latch-monitor: the latch monitor library (dock_latch_monitor_observe) as a component.
 * LatchSensor (time-tagged edges, then the sample) in; LatchStatus (verdict, summary, and
 * whether the sample is the run's last) out, one per sample.
 *
 * It is also the stack's fault reporter (docs/fault-tolerance.md): it watches the liveliness
 * of the impedance controller's ActuatorCommand and publishes FaultReport COMMAND_LOST when
 * it stops. LatchSensor is TRANSIENT_LOCAL with the whole history kept, so a restarted monitor
 * replays every sample since step 0 and resumes in the very state it had.
 */
#include "dock_latch_monitor_node.h"

#include <stdio.h>
#include <string.h>

#include "dock_latch_msg.h"
#include "dock_latch_monitor.h"

typedef struct mon_node {
  dock_latch_monitor lm;
  int64_t k_last;
  double t_last_sample; /* [s] the last regular sample observed: the run's end time */
  int64_t last_step;
  bool complete;
  int contacts_logged;
  bool latch_logged;
  int pending_change; /* a watch change before the run's first sample or command: judged once both came */
  int64_t replayed;   /* LatchSensor samples of steps already observed, in the current replay */
} mon_node;

static void report_controller(mon_node *m, dock_exec *x, int change, double silence_ms);

static void log_changes(mon_node *m, dock_exec *x)
{
  const dock_latch_summary *s = dock_latch_monitor_summary(&m->lm);
  if (s->contacts > m->contacts_logged) {
    m->contacts_logged = s->contacts;
    dock_exec_log(x, "impact %d begins", s->contacts);
  }
  if (s->latched && !m->latch_logged) {
    m->latch_logged = true;
    dock_exec_log(x, "captured at t = %.9f s after %d impact(s)", s->t_latch, s->contacts_before_latch);
  }
}

static int observe_edges(mon_node *m, dock_exec *x, const Docking_LatchSensor *s)
{
  for (uint32_t i = 0; i < s->edges._length; i++) {
    dock_latch_obs o;
    dock_conv_obs_from_edge(&s->edges._buffer[i], &o);
    int rc = dock_latch_monitor_observe(&m->lm, &o);
    if (rc != DOCK_OK) {
      dock_exec_count_rejected(x);
      dock_exec_log(x, "step %lld: refused latch observation %u (kind %d, t = %.9f s): %s", (long long)s->step, i, (int)o.kind,
                    o.t, dock_status_name(rc));
      return rc;
    }
    if (o.kind == DOCK_LATCH_OBS_SAMPLE) m->t_last_sample = o.t;
  }
  return DOCK_OK;
}

/* The monitor's answer to the LatchSensor sample of a step: the summary so far. */
static int write_status(mon_node *m, dock_exec *x, const Docking_LatchSensor *s)
{
  Docking_LatchStatus st;
  memset(&st, 0, sizeof st);
  st.docking_id = dock_exec_options(x)->docking_id;
  st.step = s->step;
  st.t = s->t;
  dock_conv_status_from_summary(dock_latch_monitor_summary(&m->lm), &st);
  st.run_complete = m->complete;
  return dock_exec_write(x, DOCK_T_LATCH_STATUS, &st, s->step);
}

/* The controller has commanded: a sample of ActuatorCommand reached the liveliness reader. */
static bool commanded(dock_exec *x)
{
  const dock_watch *w = dock_exec_watch(x, DOCK_T_ACTUATOR_COMMAND);
  return w != NULL && w->last_sample_ns != 0;
}

static int on_latch(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  mon_node *m = self;
  const Docking_LatchSensor *s = sample;
  if (m->complete) return DOCK_OK;                /* real time: the plant may run a few periods past the end */
  if (refused != NULL) return DOCK_ERR_BAD_INPUT; /* its edges are one period's: a malformed observation */
  /* A step already observed: the durable history replayed after the plant's proxy was rebuilt (a
   * lease lapsed on a loaded host, a forged participant message). Observed once only; the newest
   * one's status is written again, in case the answer was lost with the match. */
  if (m->last_step >= 0 && s->step <= m->last_step) {
    if (m->replayed++ == 0)
      dock_exec_log_at(x, DOCK_LOG_NOTICE,
                       "LatchSensor of step %lld again (the plant's history replayed after a rematch): "
                       "already observed, skipped",
                       (long long)s->step);
    return s->step == m->last_step ? write_status(m, x, s) : DOCK_OK;
  }
  m->replayed = 0;
  int rc = observe_edges(m, x, s);
  if (rc != DOCK_OK) return rc;
  log_changes(m, x);
  m->last_step = s->step;
  dock_watch *w = dock_exec_watch(x, DOCK_T_ACTUATOR_COMMAND);
  if (m->pending_change > 0 && commanded(x)) {
    m->pending_change = 0;
    if (w->lost) report_controller(m, x, 1, dock_watch_silence_ms(w));
  }
  /* dock_run's end test, on the monitor's own state after the sample */
  m->complete = s->step >= m->k_last || dock_latch_monitor_run_complete(&m->lm, s->step, dock_exec_params(x)->dt_control);
  if (m->complete) {
    dock_latch_monitor_finish(&m->lm, m->t_last_sample);
    dock_exec_log(x, "verdict %s at step %lld", dock_latch_verdict_name(dock_latch_monitor_summary(&m->lm)->verdict),
                  (long long)s->step);
  }
  return write_status(m, x, s);
}

/* The controller's commands are read only for their writer's liveliness: that is the fault.
 * Before the run's first sample, and before the controller's first command, a lapse (a slow start
 * on a loaded host: its loop starved for a lease while it had nothing to say) is no fault yet: it
 * is judged once both have come, so a start-up lapse that is over by then raises nothing. */
static void on_watch(void *self, dock_exec *x, dock_topic_id topic, int change, double silence_ms)
{
  mon_node *m = self;
  (void)topic;
  if (m->last_step < 0 || !commanded(x)) {
    m->pending_change = change > 0 ? 1 : 0;
    return;
  }
  report_controller(m, x, change, silence_ms);
}

static void report_controller(mon_node *m, dock_exec *x, int change, double silence_ms)
{
  const dock_latch_summary *s = dock_latch_monitor_summary(&m->lm);
  char d[200];
  bool lockstep = dock_exec_options(x)->time_mode == DOCK_TIME_LOCKSTEP;
  if (change > 0 && lockstep)
    snprintf(d, sizeof d,
             "no live ActuatorCommand writer: lockstep, the plant waits for a restarted controller to "
             "answer its step (simulated time stands still); GNC does not abort");
  else if (change > 0)
    snprintf(d, sizeof d, "no live ActuatorCommand writer: the plant commands zero force; %s",
             s->contacts > 0 ? "contact has begun: GNC holds" : "no contact yet: GNC aborts the approach");
  else
    snprintf(d, sizeof d, "ActuatorCommand writer alive again (%s)",
             lockstep ? "lockstep: it answers the step the plant waits for"
                      : "real time: the plant obeys its fresh commands again");
  (void)dock_exec_publish_fault(x, Docking_COMMAND_LOST, Docking_IMPEDANCE, m->last_step,
                                m->last_step >= 0 ? (double)m->last_step * dock_exec_params(x)->dt_control : 0.0, change > 0,
                                s->contacts > 0, silence_ms, d);
}

static int declare(void *self, dock_exec *x)
{
  (void)self;
  const dock_input latch = {DOCK_T_LATCH_SENSOR, DOCK_IN_PACER | DOCK_IN_REQUIRED, on_latch, NULL};
  const dock_input act = {DOCK_T_ACTUATOR_COMMAND, DOCK_IN_LIVELINESS_ONLY, NULL, NULL};
  int rc;
  if ((rc = dock_exec_input_add(x, &latch)) != DOCK_OK || (rc = dock_exec_input_add(x, &act)) != DOCK_OK) return rc;
  (void)dock_exec_output(x, DOCK_T_LATCH_STATUS, true);
  (void)dock_exec_output(x, DOCK_T_FAULT_REPORT, false);
  return DOCK_OK;
}

static int configure(void *self, dock_exec *x)
{
  mon_node *m = self;
  dock_error err = {{0}};
  int rc = dock_latch_monitor_init(&m->lm, dock_exec_params(x)->settle_time, &err);
  if (rc != DOCK_OK) {
    dock_exec_log(x, "%s", err.msg);
    return rc;
  }
  m->last_step = -1;
  m->k_last = dock_params_last_sample(dock_exec_params(x));
  dock_exec_set_running_detail(x, "observing LatchSensor");
  return DOCK_OK;
}

static int step(void *self, dock_exec *x)
{
  mon_node *m = self;
  if (!dock_exec_run_over(x)) return DOCK_OK;
  if (!m->complete) {
    dock_exec_log(x, "dock-plant ended the run at step %lld before the monitor's end", (long long)m->last_step);
    return DOCK_ERR_STATE;
  }
  return DOCK_EXEC_DONE;
}

static int finish(void *self, dock_exec *x, int rc, char *detail, size_t len)
{
  mon_node *m = self;
  if (rc == DOCK_OK) (void)dds_wait_for_acks(dock_exec_writer(x, DOCK_T_LATCH_STATUS), DDS_SECS(2));
  snprintf(detail, len, "verdict %s", dock_latch_verdict_name(dock_latch_monitor_summary(&m->lm)->verdict));
  return rc;
}

const dock_component dock_latch_monitor_component = {
    .name = "dock-latch-monitor",
    .id = Docking_LATCH_MONITOR,
    .summary = "The latch monitor on DDS: LatchSensor in, LatchStatus out.",
    .size = sizeof(mon_node),
    .declare = declare,
    .configure = configure,
    .step = step,
    .on_watch = on_watch,
    .finish = finish,
};
