/*
 * dock-plant: the plant library (dock_plant_step) as a component. It publishes what the sensors
 * measure (ProbeSensor, LatchSensor, RelNavSensor) and the truth for the recorder (PlantTruth),
 * and integrates each control period with what the command guard (plant/command-guard)
 * lets the actuator apply. The node only drains, selects, steps and publishes.
 *
 * Lockstep: the order of a period is dock_run.h's, so the trajectory is dock-sim's bit for bit:
 *   sensors(k) -> [impedance: F_c(k)], [monitor: status(k)] -> end test -> dock_plant_step -> truth(k)
 * Real time, like the hardware it stands for: at each period boundary t_k (wall clock) the
 * plant publishes the sensors of x(t_k), and integrates [t_k, t_k+1] with the command the
 * actuator holds at that instant (zero-order hold): the newest one the guard accepts, which
 * answers sample k-1 when the controller kept its deadline. It never waits for a component.
 * docs/lockstep.md explains the choices.
 */
#include "dock_plant_node.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "command_guard.h"
#include "dock_check.h"
#include "dock_latch_msg.h"
#include "dock_plant_msg.h"
#include "dock_rt_stats.h"

#define MAX_LOGS 10
/* [ns] the plant sleeps the last stretch before a period boundary itself (clock_nanosleep) */
#define PRECISE_START_NS 300000

typedef struct plant_node {
  bool need_recorder;    /* wait for dock-recorder before step 0 */
  int max_age;           /* [periods] a command older than this is never applied */
  double actuator_limit; /* [N] --actuator-limit (NAN: not given): this host's actuator limit */
  bool guided, realtime;
  dock_plant pl;
  int64_t k, k_last;      /* [-] the period to integrate next; the run's last sample */
  int64_t k_pub;          /* [-] the newest sample whose sensors are out (-1: none) */
  command_guard act, thr; /* the actuator's and the thrusters' command guards */
  bool act_lost, thr_lost;
  bool have_status;
  double t_capture;           /* [s] the plant's own capture event (NAN: none yet) */
  bool model_limit;           /* the plant reached the model limit */
  int status_refusals;        /* [-] statuses its own history contradicts */
  Docking_LatchStatus status; /* the monitor's newest */
  int64_t dt_ns;              /* [ns] control period */
  int64_t t0_ns;              /* [ns] real time: the wall-clock start of period 0 */
  int64_t wait_since_ns;      /* [ns] lockstep: since when period k waits for its inputs */
  dock_plant_step_report rep; /* the period that ended at sample k */
  bool have_rep;
  /* what the report gives (real time), and the safe state's timing */
  dock_rt_stats latency;   /* [ns] sensor publication -> command arrival, per accepted command */
  dock_rt_stats jitter;    /* [ns] period boundary -> the plant awake for it */
  int64_t deadline_misses; /* [-] periods that began without the answer to the previous sample */
  int64_t overruns;        /* [-] periods that began more than a period late: the schedule slips, it does not burst */
  int64_t slip_ns;         /* [ns] total slip of the schedule */
  int64_t late_applied;    /* [-] real time: periods that applied a command older than the previous sample's */
  int64_t zero_held;       /* [-] periods at zero although a command was held: older than the bound */
  int64_t last_act_ns;     /* [ns] arrival of the newest accepted ActuatorCommand */
  bool zeroing;
  int64_t zero_logs, refusal_logs;
  int64_t safe_step;
  double safe_after_ms; /* [ms] from the last command to the first zero-force period */
} plant_node;

/* ---- The inputs: every command goes to its guard; the guard validates its step ---- */

static int64_t total_refused(const plant_node *pn)
{
  const command_guard_counts *a = command_guard_counts_of(&pn->act), *t = command_guard_counts_of(&pn->thr);
  return a->refused_value + a->refused_future + a->refused_duplicate + a->refused_stale + t->refused_value + t->refused_future +
         t->refused_duplicate + t->refused_stale;
}

/* A command the guard refused; one its check refused was counted already by the executor. */
static void log_refused(plant_node *pn, dock_exec *x, const char *topic, int64_t step, command_guard_verdict v,
                        const dock_error *why, const command_guard *g)
{
  if (why == NULL) dock_exec_count_rejected(x);
  if (pn->refusal_logs++ >= MAX_LOGS) return;
  double held = 0.0;
  (void)command_guard_held(g, NULL, &held);
  dock_exec_log(x, "step %lld: %s of step %lld rejected (%s%s%s); holding the last valid command, %g N%s", (long long)pn->k,
                topic, (long long)step, command_guard_verdict_name(v), why ? ": " : "", why ? why->msg : "", held,
                pn->refusal_logs == MAX_LOGS ? " (further ones only counted)" : "");
}

static int on_act(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  plant_node *pn = self;
  const Docking_ActuatorCommand *c = sample;
  /* a sample its check refused is offered as invalid: the guard still judges its step */
  double applied = refused ? NAN : c->F_c_applied, issued = refused ? NAN : c->F_c_issued;
  command_guard_verdict v = command_guard_offer(&pn->act, pn->k_pub, c->step, applied, issued);
  if (v != COMMAND_GUARD_ACCEPTED) {
    log_refused(pn, x, "ActuatorCommand", c->step, v, refused, &pn->act);
    return DOCK_OK;
  }
  pn->last_act_ns = dock_exec_taken_ns(x);
  int64_t pub = 0;
  if (pn->realtime && command_guard_published_at(&pn->act, c->step, &pub))
    dock_rt_stats_add_age(&pn->latency, pn->last_act_ns - pub);
  return DOCK_OK;
}

static int on_thr(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  plant_node *pn = self;
  const Docking_ThrustCommand *c = sample;
  double f = refused ? NAN : c->F_thr;
  command_guard_verdict v = command_guard_offer(&pn->thr, pn->k_pub, c->step, f, f);
  if (v != COMMAND_GUARD_ACCEPTED) log_refused(pn, x, "ThrustCommand", c->step, v, refused, &pn->thr);
  return DOCK_OK;
}

/* A status the plant's own history contradicts: latched without a capture, a model limit the plant
 * never reached, or a run complete before its end (the last sample, the model limit, or the
 * capture's settle time over). The monitor judges what the plant's sensors told it, so a true
 * status never contradicts the plant. @return why not, or NULL. */
static const char *status_contradicts_plant(const plant_node *pn, const dock_exec *x, const Docking_LatchStatus *s)
{
  const bool captured = !isnan(pn->t_capture);
  if (s->latched && !captured) return "latched, but the plant has no capture";
  if (s->has_t_model_limit && !pn->model_limit) return "a model limit the plant never reached";
  if (!s->run_complete || s->step >= pn->k_last || pn->model_limit) return NULL;
  const dock_params *prm = dock_exec_params(x);
  const double dt = prm->dt_control, tol = 1e-9 * fmax(1.0, (double)s->step * dt);
  if (captured && (double)(s->step + 1) * dt > pn->t_capture + prm->settle_time - tol) return NULL;
  return "the run complete before its end";
}

static int on_status(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  plant_node *pn = self;
  const Docking_LatchStatus *s = sample;
  if (refused != NULL || s->step > pn->k_pub) return DOCK_OK; /* a status can only follow its sample */
  const char *why = status_contradicts_plant(pn, x, s);
  if (why != NULL) {
    dock_exec_count_rejected(x);
    if (pn->status_refusals++ < MAX_LOGS)
      dock_exec_log_at(x, DOCK_LOG_WARNING, "LatchStatus of step %lld refused: %s (%s)", (long long)s->step, why,
                       s->verdict_name);
    return DOCK_OK;
  }
  if (!pn->have_status || s->step >= pn->status.step) {
    pn->status = *s;
    pn->have_status = true;
  }
  return DOCK_OK;
}

/* The safe state: a lost controller means zero actuator force, a lost GNC zero thrust. In real
 * time a writer that is alive again is obeyed again with fresh commands only (the guard drops
 * what it held). In lockstep no period runs without its answer: simulated time stops while the
 * writer is gone (nothing is applied, so nothing unsafe can be), and the period waits, up to
 * --step-timeout, for a restarted controller or GNC to answer it; a restarted one gets the
 * sample from the sensor's durable history (TRANSIENT_LOCAL, the newest one), so the run goes on
 * as if nothing had happened (docs/fault-tolerance.md, "Restarts"). */
static void on_watch(void *self, dock_exec *x, dock_topic_id topic, int change, double silence_ms)
{
  plant_node *pn = self;
  bool act = topic == DOCK_T_ACTUATOR_COMMAND, thr = topic == DOCK_T_THRUST_COMMAND;
  if (thr && !pn->guided) return;
  const dock_topic_info *t = dock_topic_info_of(topic);
  if (!pn->realtime && (act || thr)) {
    if (change > 0)
      dock_exec_log_at(x, DOCK_LOG_WARNING,
                       "%s lost at step %lld (%s not alive, %.1f ms after its last sample); lockstep: step %lld "
                       "waits for a restarted %s to answer it",
                       t->name, (long long)pn->k, t->writers, silence_ms, (long long)pn->k, t->writers);
    else
      dock_exec_log(x, "%s from %s alive again at step %lld", t->name, t->writers, (long long)pn->k);
    return;
  }
  if (change < 0) {
    bool resume = pn->realtime && ((act && pn->act_lost) || (thr && pn->thr_lost));
    dock_exec_log(x, "%s from %s alive again at step %lld%s", t->name, t->writers, (long long)pn->k,
                  resume ? ": fresh commands are applied again" : "");
    if (act) command_guard_writer_alive(&pn->act);
    if (thr) command_guard_writer_alive(&pn->thr);
    if (resume && act) pn->act_lost = false;
    if (resume && thr) pn->thr_lost = false;
    return;
  }
  if (act && !pn->act_lost) {
    pn->act_lost = true;
    command_guard_writer_lost(&pn->act);
    if (!pn->zeroing) {
      pn->safe_step = pn->k;
      pn->safe_after_ms = silence_ms;
    }
    char d[200];
    snprintf(d, sizeof d, "SAFE: %s lost (%s not alive); zero actuator force from step %lld", t->name, t->writers,
             (long long)pn->safe_step);
    dock_exec_log_at(x, DOCK_LOG_WARNING, "%s; zero force %.1f ms after the last command, loss detected after %.1f ms", d,
                     pn->safe_after_ms, silence_ms);
    dock_exec_health(x, Docking_RUNNING, pn->k, dock_plant_time(&pn->pl), d);
  } else if (thr && !pn->thr_lost) {
    pn->thr_lost = true;
    command_guard_writer_lost(&pn->thr);
    dock_exec_log_at(x, DOCK_LOG_WARNING,
                     "SAFE: %s lost (%s not alive, %.1f ms after its last sample); zero thrust from step %lld", t->name,
                     t->writers, silence_ms, (long long)pn->k);
  } else if (topic == DOCK_T_LATCH_STATUS) {
    dock_exec_log(x, "%s lost at step %lld (%s not alive, %.1f ms after its last sample); %s", t->name, (long long)pn->k,
                  t->writers, silence_ms, pn->realtime ? "running on" : "waiting for it to rejoin");
  }
}

/* ---- Publishing ---- */

/* Sensors of the current sample k; pn->rep is the period that ended at it (none at k = 0);
 * @p with_sample false when the plant stopped at the model limit inside that period. */
static int publish_sensors(plant_node *pn, dock_exec *x, bool with_sample)
{
  const dock_plant *pl = &pn->pl;
  const int64_t k = pn->k;
  uint32_t id = dock_exec_options(x)->docking_id;
  double t = dock_plant_time(pl);
  Docking_LatchEdge edges[Docking_MAX_OBS];
  uint32_t ne = 0;
  dock_latch_obs obs;
  for (int i = 0; pn->have_rep && i < pn->rep.n_events && ne < Docking_MAX_OBS - 1; i++)
    if (dock_sensor_latch_edge(pl, &pn->rep.events[i], &obs)) dock_conv_edge_from_obs(&obs, &edges[ne++]);
  if (with_sample) {
    dock_sensor_latch_sample(pl, &obs);
    dock_conv_edge_from_obs(&obs, &edges[ne++]);
  }
  Docking_LatchSensor ls = {.docking_id = id, .step = k, .t = t, .y3 = pl->x[DOCK_PY3], .p = pl->x[DOCK_PX2] - pl->x[DOCK_PX3]};
  ls.edges = (dds_sequence_Docking_LatchEdge){._maximum = Docking_MAX_OBS, ._length = ne, ._buffer = edges, ._release = false};
  /* the guards time every command from the publication of the sample it answers */
  int64_t now = pn->realtime ? dock_now_ns() : k * pn->dt_ns;
  command_guard_sensed(&pn->act, k, now);
  command_guard_sensed(&pn->thr, k, now);
  pn->k_pub = k;
  int rc = DOCK_OK;
  if (with_sample) { /* the controller's sample first: it is the one the loop waits for */
    Docking_ProbeSensor ps = {.docking_id = id, .step = k, .t = t};
    dock_sensor_probe(pl, &ps.extension, &ps.extension_rate, &ps.F_ix);
    rc = dock_exec_write(x, DOCK_T_PROBE_SENSOR, &ps, k);
  }
  if (rc == DOCK_OK) rc = dock_exec_write(x, DOCK_T_LATCH_SENSOR, &ls, k);
  if (rc == DOCK_OK && with_sample) { /* relative navigation: gap, CoM relative velocity, Chaser CoM velocity */
    Docking_RelNavSensor rn = {.docking_id = id, .step = k, .t = t};
    rn.gap = pl->x[DOCK_PX3] - pl->x[DOCK_PX2];
    rn.u_rel = dock_plant_u_rel(pl, pl->x);
    const dock_params *prm = dock_exec_params(x);
    rn.v_chaser = (prm->m1 * pl->x[DOCK_PV1] + prm->m2 * pl->x[DOCK_PV2]) / (prm->m1 + prm->m2);
    rc = dock_exec_write(x, DOCK_T_RELNAV_SENSOR, &rn, k);
  }
  return rc;
}

static int publish_truth(plant_node *pn, dock_exec *x, const dock_row *row, const dock_plant_step_report *rep, bool last)
{
  Docking_PlantTruth tr;
  memset(&tr, 0, sizeof tr);
  Docking_PlantEvent evs[Docking_MAX_EDGES];
  tr.docking_id = dock_exec_options(x)->docking_id;
  dock_conv_truth_from_row(row, &tr);
  uint32_t ne = 0;
  for (int i = 0; rep != NULL && i < rep->n_events && ne < Docking_MAX_EDGES; i++)
    dock_conv_event_to_sample(&rep->events[i], &evs[ne++]);
  tr.events = (dds_sequence_Docking_PlantEvent){._maximum = Docking_MAX_EDGES, ._length = ne, ._buffer = evs, ._release = false};
  tr.rejected_commands = dock_exec_rejected_inputs(x) + pn->pl.rejected_inputs; /* every input the plant refused */
  tr.last = last;
  return dock_exec_write(x, DOCK_T_PLANT_TRUTH, &tr, row->k);
}

/* ---- One period ---- */

/* What the actuator and the thrusters apply over period k (real time: logged when it turns to zero). */
static void select_commands(plant_node *pn, dock_exec *x, int64_t now, command_guard_output *a, command_guard_output *t)
{
  command_guard_select(&pn->act, pn->k, now, a);
  command_guard_select(&pn->thr, pn->k, now, t);
  if (!pn->guided) *t = (command_guard_output){0};
  if (!pn->realtime) return;
  /* sample k-1 unanswered, whatever the reason (a lost controller too): the rows count the same */
  if (pn->k > 0 && !command_guard_answered(&pn->act, pn->k - 1)) pn->deadline_misses++;
  if (a->source != COMMAND_GUARD_ZERO) {
    if (a->age_periods >= 2) pn->late_applied++;
    pn->zeroing = false;
    return;
  }
  int64_t held_step = -1;
  const bool held = command_guard_held(&pn->act, &held_step, NULL);
  if (!pn->act_lost && held) pn->zero_held++;
  if (pn->zeroing || pn->act_lost || !held) return;
  pn->zeroing = true;
  pn->safe_step = pn->k;
  pn->safe_after_ms = (double)(now - pn->last_act_ns) * 1e-6;
  if (pn->zero_logs++ < MAX_LOGS)
    dock_exec_log_at(x, DOCK_LOG_NOTICE,
                     "step %lld: newest ActuatorCommand is of step %lld (%.1f ms old), beyond the bound of %d "
                     "periods: refused, zero force (%.1f ms after it arrived)%s",
                     (long long)pn->k, (long long)held_step, (double)a->age_ns * 1e-6, pn->max_age, pn->safe_after_ms,
                     pn->zero_logs == MAX_LOGS ? " (further ones only counted)" : "");
}

static bool is_last(const plant_node *pn) { return pn->k == pn->k_last || (pn->have_status && pn->status.run_complete); }

#define PERIOD_MODEL_LIMIT 2 /* run_period: the plant stopped at the model limit inside the period */

/* Row k, the end test, dock_plant_step over period k, truth(k); then k is k + 1.
 * @return DOCK_OK, DOCK_EXEC_DONE (row k was the last), PERIOD_MODEL_LIMIT, or a failure. */
static int run_period(plant_node *pn, dock_exec *x, int64_t now)
{
  command_guard_output a, t;
  select_commands(pn, x, now, &a, &t);
  dock_row row;
  dock_row_from_plant(&pn->pl, pn->k, a.issued, a.applied, t.applied, &row);
  int64_t held_step = -1;
  (void)command_guard_held(&pn->act, &held_step, NULL);
  row.cmd_step = a.source == COMMAND_GUARD_ZERO ? -1 : held_step;
  if (is_last(pn)) return publish_truth(pn, x, &row, NULL, true) == DOCK_OK ? DOCK_EXEC_DONE : DOCK_ERR_IO;
  dock_plant_input in = {a.applied, t.applied};
  dock_error err = {{0}};
  int rc = dock_plant_step(&pn->pl, &in, &pn->rep, &err);
  if (rc != DOCK_OK) {
    dock_exec_log(x, "dock_plant_step at step %lld failed: %s", (long long)pn->k, err.msg);
    return rc;
  }
  pn->have_rep = true;
  for (int i = 0; i < pn->rep.n_events; i++)
    if (pn->rep.events[i].kind == DOCK_PLANT_EV_CAPTURE && isnan(pn->t_capture)) pn->t_capture = pn->rep.events[i].t;
  if (pn->rep.ended) pn->model_limit = true;
  if ((rc = publish_truth(pn, x, &row, &pn->rep, pn->rep.ended)) != DOCK_OK) return rc;
  pn->k++;
  return pn->rep.ended ? PERIOD_MODEL_LIMIT : DOCK_OK;
}

/* After run_period: the run's end at the model limit still gives the monitor its last edges. */
static int after_period(plant_node *pn, dock_exec *x, int rc)
{
  if (rc != PERIOD_MODEL_LIMIT) return rc;
  return publish_sensors(pn, x, false) == DOCK_OK ? DOCK_EXEC_DONE : DOCK_ERR_IO;
}

/* ---- Lockstep: period k runs once its commands and the monitor's status of sample k are in ---- */

static const char *missing_input(const plant_node *pn, dock_topic_id *topic)
{
  if (!pn->act_lost && !command_guard_answered(&pn->act, pn->k)) return *topic = DOCK_T_ACTUATOR_COMMAND, "ActuatorCommand";
  if (pn->guided && !pn->thr_lost && !command_guard_answered(&pn->thr, pn->k))
    return *topic = DOCK_T_THRUST_COMMAND, "ThrustCommand";
  if (!pn->have_status || pn->status.step < pn->k) return *topic = DOCK_T_LATCH_STATUS, "LatchStatus";
  return NULL;
}

static int step_lockstep(plant_node *pn, dock_exec *x)
{
  dock_topic_id topic;
  const char *missing = missing_input(pn, &topic);
  if (missing == NULL) {
    pn->wait_since_ns = dock_exec_now_ns(x);
    if (dock_exec_stopping(x)) return DOCK_ERR_STATE;
    int rc = after_period(pn, x, run_period(pn, x, pn->k * pn->dt_ns));
    return rc == DOCK_OK ? publish_sensors(pn, x, true) : rc;
  }
  const dock_topic_info *t = dock_topic_info_of(topic);
  dock_watch *w = dock_exec_watch(x, topic);
  int64_t since = 0;
  /* a controller or GNC lost while running is waited for (on_watch: a restarted one answers); one that never came is a failure */
  if (topic != DOCK_T_LATCH_STATUS && w && !w->seen_alive && dock_writer_gone(dock_exec_reader(x, topic), &since)) {
    dock_exec_log(x, "%s left before step %lld (no %s writer any more)", t->writers, (long long)pn->k, missing);
    return DOCK_ERR_STATE;
  }
  if ((double)(dock_exec_now_ns(x) - pn->wait_since_ns) * 1e-9 > dock_exec_options(x)->step_timeout) {
    dock_exec_log(x, "no %s for step %lld within %g s: %s stopped answering", missing, (long long)pn->k,
                  dock_exec_options(x)->step_timeout, t->writers);
    return DOCK_ERR_STATE;
  }
  return DOCK_OK;
}

/* ---- Real time: period k begins at t0 + k dt by the wall clock ---- */

static int step_realtime(plant_node *pn, dock_exec *x)
{
  int64_t start = pn->t0_ns + pn->k * pn->dt_ns;
  int64_t now = dock_now_ns();
  /* the last stretch is slept here, not in another dispatch round: the period starts on time */
  if (now < start && start - now <= PRECISE_START_NS) {
    struct timespec ts = {.tv_sec = start / 1000000000, .tv_nsec = start % 1000000000};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) != 0) {}
    now = dock_now_ns();
  }
  if (now < start) {
    dock_exec_wake_at_ns(x, start - PRECISE_START_NS / 2);
    return DOCK_OK;
  }
  /* More than a period late (the machine stalled us): the schedule slips instead of running the
   * missed periods back to back, which no controller could answer. Counted and reported. */
  if (now - start > pn->dt_ns) {
    pn->overruns++;
    pn->slip_ns += now - start;
    pn->t0_ns += now - start;
    start = now;
  }
  /* x(t_k) was integrated at the previous boundary: its sensors go out first, on time */
  dock_rt_stats_add_age(&pn->jitter, now - start); /* the wake-up's lateness: the period's start */
  int rc = publish_sensors(pn, x, true);
  if (rc != DOCK_OK) return rc;
  rc = after_period(pn, x, run_period(pn, x, dock_now_ns()));
  dock_exec_wake_at_ns(x, pn->t0_ns + pn->k * pn->dt_ns);
  return rc;
}

static int step(void *self, dock_exec *x)
{
  plant_node *pn = self;
  dock_exec_set_clock_step(x, pn->k);
  return pn->realtime ? step_realtime(pn, x) : step_lockstep(pn, x);
}

/* ---- Life cycle ---- */

/* --no-recorder: a flag that clears need_recorder (a CALL of no value: the value is NULL) */
static int clear_bool(const char *value, void *dest, char *why, size_t len)
{
  (void)value, (void)why, (void)len;
  *(bool *)dest = false;
  return 0;
}

#define PLANT(field) .offset = offsetof(plant_node, field)
static const dock_opt plant_opts[] = {{.name = "no-recorder",
                                       .kind = DOCK_OPT_CALL,
                                       PLANT(need_recorder),
                                       .check = clear_bool,
                                       .help = "do not wait for dock-recorder before step 0"},
                                      {.name = "actuator-limit",
                                       .kind = DOCK_OPT_REAL,
                                       .arg = "N",
                                       PLANT(actuator_limit),
                                       .min = 0,
                                       .max = DOCK_SAMPLE_MAX_ABS,
                                       .flags = DOCK_OPT_MIN_OPEN,
                                       .what = "newtons",
                                       .help = "[N] this host's actuator limit (default: F_c_max of its own --scenario/--set,\n"
                                               "else 10000); a scenario may lower it for the run, never raise it"},
                                      {.name = "max-command-age",
                                       .kind = DOCK_OPT_INT,
                                       .arg = "N",
                                       PLANT(max_age),
                                       .min = 0,
                                       .max = COMMAND_GUARD_RING - 2,
                                       .help = "[periods] never apply a command older than N control periods (default 5):\n"
                                               "zero force instead (docs/fault-tolerance.md)"},
                                      {0}};

/* The actuator's limit is this host's (issue 28, item 7): --actuator-limit, else the F_c_max of
 * this process's own --scenario/--set, else the parameter table's default (10 kN). Never the
 * network's: ScenarioParams comes from dock-gnc's identity, which must not be able to raise it. */
static int own_limit(const plant_node *pn, dock_exec *x, double *lim, const char **from)
{
  dock_params p;
  dock_error err = {{0}};
  if (isfinite(pn->actuator_limit)) {
    *lim = pn->actuator_limit;
    *from = "--actuator-limit";
    return DOCK_OK;
  }
  if (!dock_exec_options(x)->scenario_given) {
    dock_params_defaults(&p);
    *lim = p.F_c_max;
    *from = "the parameter table's default";
    return DOCK_OK;
  }
  if (dock_exec_own_scenario(x, &p, &err) != DOCK_OK) {
    dock_exec_log(x, "%s", err.msg);
    return DOCK_ERR_BAD_PARAM;
  }
  *lim = p.F_c_max;
  *from = "its own --scenario/--set";
  return DOCK_OK;
}

/* The run's F_c_max: the scenario's when it is this host's limit or lower (it may lower it for the
 * run), this host's limit when the scenario asks more. Before the plant and the guards are made
 * from the run's parameters, and the sample checks' bound follows. */
static int limit_actuator(plant_node *pn, dock_exec *x)
{
  double own = 0.0;
  const char *from = NULL;
  int rc = own_limit(pn, x, &own, &from);
  if (rc != DOCK_OK) return rc;
  const double asked = dock_exec_params(x)->F_c_max;
  if (!(asked > own)) {
    if (asked < own)
      dock_exec_log(x, "actuator limit %.17g N for this run (ScenarioParams lowers this plant's %.17g N, from %s)", asked, own,
                    from);
    return DOCK_OK;
  }
  dock_exec_log_at(x, DOCK_LOG_WARNING,
                   "warning: ScenarioParams asks F_c_max = %.17g N, above this plant's actuator limit "
                   "%.17g N (from %s): the plant keeps its own, and refuses every command beyond it",
                   asked, own, from);
  dock_exec_lower_actuator_limit(x, own);
  return DOCK_OK;
}

static int init_guards(plant_node *pn, dock_exec *x)
{
  dock_error err = {{0}};
  /* the sample checks already bound every command by the scenario's limits; the guard's own
   * bound is the same, finite even when the scenario leaves F_c_max unlimited */
  const dock_params *prm = dock_exec_params(x);
  double f_lim = isfinite(prm->F_c_max) ? prm->F_c_max : DOCK_SAMPLE_MAX_ABS;
  double t_lim = isfinite(prm->thrust_max) ? prm->thrust_max : DOCK_SAMPLE_MAX_ABS;
  command_guard_config a = {pn->max_age, pn->dt_ns, f_lim, pn->realtime};
  command_guard_config t = {pn->max_age, pn->dt_ns, t_lim, pn->realtime};
  int rc;
  if ((rc = command_guard_init(&pn->act, &a, &err)) != DOCK_OK || (rc = command_guard_init(&pn->thr, &t, &err)) != DOCK_OK)
    dock_exec_log(x, "command guard: %s", err.msg);
  return rc;
}

static int init_plant(plant_node *pn, dock_exec *x)
{
  dock_error err = {{0}};
  const dock_params *prm = dock_exec_params(x);
  int rc = dock_plant_init(&pn->pl, prm, &err);
  double x0[DOCK_PLANT_NX];
  if (pn->guided)
    dock_plant_initial_state_guided(prm, x0);
  else
    dock_plant_initial_state_coast(prm, dock_exec_plan(x)->U_planned, x0);
  if (rc == DOCK_OK) rc = dock_plant_reset(&pn->pl, x0, &err);
  if (rc != DOCK_OK) dock_exec_log(x, "%s", err.msg);
  return rc;
}

static int declare(void *self, dock_exec *x)
{
  plant_node *pn = self;
  /* One writer obeyed per topic, and a history with no depth: a refused writer's copies can never
   * push the obeyed writer's sample out before it is taken (a KEEP_LAST 8 reader lost the genuine
   * answer to nine copies a step; every sample is taken each round, so memory stays bounded). The
   * writers obeyed are those of the participant proven in the role (its RUNNING at the start gate);
   * a restarted monitor or controller is bound once the old one's writer lapsed and it proved itself. */
  const unsigned one = DOCK_IN_WATCH | DOCK_IN_ONE_WRITER | DOCK_IN_KEEP_ALL;
  const dock_input act = {DOCK_T_ACTUATOR_COMMAND, DOCK_IN_REQUIRED | one, on_act, NULL};
  const dock_input thr = {DOCK_T_THRUST_COMMAND, one, on_thr, NULL};
  const dock_input st = {DOCK_T_LATCH_STATUS, DOCK_IN_REQUIRED | one, on_status, dock_latch_check_status_any};
  int rc;
  if ((rc = dock_exec_input_add(x, &act)) != DOCK_OK || (rc = dock_exec_input_add(x, &thr)) != DOCK_OK ||
      (rc = dock_exec_input_add(x, &st)) != DOCK_OK)
    return rc;
  (void)dock_exec_output(x, DOCK_T_PROBE_SENSOR, true);
  (void)dock_exec_output(x, DOCK_T_LATCH_SENSOR, true);
  (void)dock_exec_output(x, DOCK_T_RELNAV_SENSOR, false);
  (void)dock_exec_output(x, DOCK_T_PLANT_TRUTH, pn->need_recorder);
  (void)dock_exec_output(x, DOCK_T_FAULT_REPORT, false); /* INPUT_FLOOD */
  /* the start gate: every component RUNNING before step 0 */
  const Docking_ComponentId peers[] = {Docking_IMPEDANCE, Docking_LATCH_MONITOR, Docking_GNC, Docking_RECORDER};
  return dock_exec_set_start_peers(x, peers, pn->need_recorder ? 4 : 3);
}

static int configure(void *self, dock_exec *x)
{
  plant_node *pn = self;
  const dock_params *prm = dock_exec_params(x);
  pn->guided = prm->approach == DOCK_APPROACH_GUIDED;
  pn->realtime = dock_exec_options(x)->time_mode == DOCK_TIME_REALTIME;
  pn->dt_ns = (int64_t)llround(prm->dt_control * 1e9);
  pn->k_last = dock_params_last_sample(prm);
  pn->k_pub = -1;
  int rc;
  if ((rc = limit_actuator(pn, x)) != DOCK_OK || (rc = init_plant(pn, x)) != DOCK_OK || (rc = init_guards(pn, x)) != DOCK_OK)
    return rc;
  if (pn->guided) { /* a guided approach needs GNC's thrust and gives it navigation */
    dock_exec_require_input(x, DOCK_T_THRUST_COMMAND);
    (void)dock_exec_output(x, DOCK_T_RELNAV_SENSOR, true);
  }
  if (dock_rt_stats_init(&pn->latency, pn->k_last + 2) != 0 || dock_rt_stats_init(&pn->jitter, pn->k_last + 2) != 0) {
    dock_exec_log(x, "out of memory");
    return DOCK_ERR_IO;
  }
  dock_exec_set_running_detail(x, "%s, U = %.17g m/s, up to %lld steps of %g s", pn->realtime ? "realtime" : "lockstep",
                               dock_exec_plan(x)->U_planned, (long long)pn->k_last, prm->dt_control);
  return DOCK_OK;
}

static int start(void *self, dock_exec *x)
{
  plant_node *pn = self;
  pn->wait_since_ns = dock_now_ns();
  if (pn->realtime) {
    pn->t0_ns = dock_now_ns() + DDS_MSECS(20);
    dock_exec_wake_at_ns(x, pn->t0_ns);
    return DOCK_OK;
  }
  return publish_sensors(pn, x, true);
}

/* The end of the run: dispose the sensor instances (readers see "run over", not "plant gone"),
 * and wait until the readers have acknowledged everything. */
static void end_run(dock_exec *x)
{
  Docking_ProbeSensor key = {.docking_id = dock_exec_options(x)->docking_id};
  const dock_topic_id ts[] = {DOCK_T_PLANT_TRUTH, DOCK_T_LATCH_SENSOR, DOCK_T_PROBE_SENSOR, DOCK_T_RELNAV_SENSOR};
  for (size_t i = 0; i < sizeof ts / sizeof ts[0]; i++) (void)dds_dispose(dock_exec_writer(x, ts[i]), &key);
  for (size_t i = 0; i < sizeof ts / sizeof ts[0]; i++) (void)dds_wait_for_acks(dock_exec_writer(x, ts[i]), DDS_SECS(5));
}

static double q_us(const dock_rt_stats *s, double q) { return (double)dock_rt_stats_age_quantile(s, q) * 1e-3; }

static void report_realtime(const plant_node *pn, dock_exec *x)
{
  const command_guard_counts *a = command_guard_counts_of(&pn->act);
  dock_exec_log(x,
                "realtime: %lld periods of %g ms; latency sensor-to-command p50 %.1f us p99 %.1f us p99.9 %.1f us "
                "max %.1f us; deadline misses %lld; period-start jitter p50 %.1f us p99 %.1f us max %.1f us; "
                "overruns %lld (schedule slipped %.1f ms)",
                (long long)pn->k, dock_exec_params(x)->dt_control * 1e3, q_us(&pn->latency, 0.5), q_us(&pn->latency, 0.99),
                q_us(&pn->latency, 0.999), q_us(&pn->latency, 1.0), (long long)pn->deadline_misses, q_us(&pn->jitter, 0.5),
                q_us(&pn->jitter, 0.99), q_us(&pn->jitter, 1.0), (long long)pn->overruns, (double)pn->slip_ns * 1e-6);
  dock_exec_log(x,
                "commands: bound %d periods; %lld applied late within the bound, %lld refused as older than the "
                "bound, %lld periods at zero force for want of a fresh command, oldest applied %lld periods (%.3f ms, "
                "bound %.3f ms); %lld refused on arrival (%lld value, %lld future, %lld duplicate, %lld stale)",
                pn->max_age, (long long)pn->late_applied, (long long)pn->zero_held, (long long)a->periods_zero,
                (long long)a->max_age_applied_periods, (double)a->max_age_applied_ns * 1e-6,
                (pn->max_age + 1) * dock_exec_params(x)->dt_control * 1e3, (long long)total_refused(pn),
                (long long)a->refused_value, (long long)a->refused_future, (long long)a->refused_duplicate,
                (long long)a->refused_stale);
}

static int finish(void *self, dock_exec *x, int rc, char *detail, size_t len)
{
  plant_node *pn = self;
  if (rc == DOCK_OK) {
    end_run(x);
    if (pn->realtime) report_realtime(pn, x);
  }
  snprintf(detail, len, "run over at step %lld (t = %.6f s), %lld rejected commands%s", (long long)pn->k,
           (double)pn->k * dock_exec_params(x)->dt_control, (long long)(dock_exec_rejected_inputs(x) + pn->pl.rejected_inputs),
           pn->act_lost ? ", SAFE (zero force) since the controller was lost" : "");
  dock_rt_stats_fini(&pn->latency);
  dock_rt_stats_fini(&pn->jitter);
  dock_exec_set_clock_step(x, pn->k); /* the plant is its own clock: the step it ended at */
  return rc;
}

static void defaults(void *self)
{
  plant_node *pn = self;
  pn->need_recorder = true;
  pn->max_age = 5;
  pn->actuator_limit = NAN;
  pn->t_capture = NAN;
}

const dock_component dock_plant_component = {
    .name = "dock-plant",
    .id = Docking_PLANT,
    .summary = "The docking plant on DDS: publishes the sensors, integrates each control period with the commands.",
    .opts = plant_opts,
    .size = sizeof(plant_node),
    .needs_plan = true,
    .watch_peer_health = true,
    .defaults = defaults,
    .declare = declare,
    .configure = configure,
    .start = start,
    .step = step,
    .on_watch = on_watch,
    .finish = finish,
};
