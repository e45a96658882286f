/* The executor every DDS node runs in (dock_exec.h). */
#include "dock_exec.h"

#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dock_cli.h"
#include "dock_version.h"
#include "dock_rt.h"
#include "dock_sd.h"
#include "dock_scenario_text.h"

#define MAX_REFUSAL_LOGS 10
/* [ns] a timer wake-up closer than this is slept with clock_nanosleep, not the waitset's wait */
#define PRECISE_SLEEP_NS 200000
/* [ns] how long the pacing writer may vanish and come back (re-discovery: the configs announce
 * every 1 s, DOCK_SPDP_INTERVAL) before the run counts as lost */
#define PACER_REJOIN_NS 3000000000LL
/* [ns] how often a held pacing sample looks again at the matches (dock_answer_gate.h) */
#define HOLD_POLL_NS 1000000LL
/* [ns] a round's time for taking samples, shared equally by the inputs (each gets one batch at
 * least; the first ones must not take it all: a sanitized recorder drained PlantTruth and fell
 * 1320 LatchSensor samples behind, lost when the plant left): past its share an input waits for
 * the next round, and the round goes on (its liveliness, watchdog and step keep their beat; a reader's condition wakes
 * the next round at once for what is left). A node far behind (a recorder after a stall, a
 * sanitized build) would otherwise drain its whole backlog in one round. */
#define DISPATCH_BUDGET_NS 20000000LL

/* ---- Signals: one thread per process takes SIGINT and SIGTERM and stops every executor ---- */

#define MAX_EXECS 16
static pthread_mutex_t registry_lock = PTHREAD_MUTEX_INITIALIZER;
static dock_exec *registry[MAX_EXECS];
static pthread_once_t signals_once = PTHREAD_ONCE_INIT;

void dock_exec_request_stop(dock_exec *x)
{
  x->stop_requested = 1;
  if (x->n.stop_gc > 0) (void)dds_set_guardcondition(x->n.stop_gc, true);
}

void dock_exec_stop_all(int sig)
{
  if (sig != 0) dock_node_set_stop_signal(sig);
  pthread_mutex_lock(&registry_lock);
  for (int i = 0; i < MAX_EXECS; i++)
    if (registry[i] != NULL) dock_exec_request_stop(registry[i]);
  pthread_mutex_unlock(&registry_lock);
}

static void *signal_thread(void *arg)
{
  (void)arg;
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  for (;;) {
    int sig = 0;
    if (sigwait(&set, &sig) == 0) dock_exec_stop_all(sig);
  }
  return NULL;
}

static void start_signal_thread(void)
{
  pthread_t t;
  if (pthread_create(&t, NULL, signal_thread, NULL) == 0) pthread_detach(t);
}

/* Called before any other thread exists in this thread's lineage: Cyclone's threads inherit the
 * mask, so a signal reaches only the signal thread, never a thread inside DDS. */
void dock_exec_take_signals(void)
{
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, NULL);
  pthread_once(&signals_once, start_signal_thread);
}

static void registry_set(dock_exec *x, bool add)
{
  pthread_mutex_lock(&registry_lock);
  for (int i = 0; i < MAX_EXECS; i++) {
    if (add && registry[i] == NULL) {
      registry[i] = x;
      break;
    }
    if (!add && registry[i] == x) registry[i] = NULL;
  }
  pthread_mutex_unlock(&registry_lock);
  /* a stop that came before the registration is not lost */
  if (add && dock_node_stop_signal()) dock_exec_request_stop(x);
}

/* ---- Declarations ---- */

static dock_exec_input *input_of(const dock_exec *x, dock_topic_id topic)
{
  for (int i = 0; i < x->n_in; i++)
    if (x->in[i].decl.topic == topic) return (dock_exec_input *)&x->in[i];
  return NULL;
}

int dock_exec_input_add(dock_exec *x, const dock_input *in)
{
  if (x->n_in >= DOCK_EXEC_MAX_INPUTS || input_of(x, in->topic) != NULL) {
    dock_node_log(&x->n, "input %s declared twice, or more than %d inputs", dock_topic_info_of(in->topic)->name,
                  DOCK_EXEC_MAX_INPUTS);
    return DOCK_ERR_STATE;
  }
  dock_exec_input *e = &x->in[x->n_in];
  memset(e, 0, sizeof *e);
  e->decl = *in;
  e->rd = (in->flags & DOCK_IN_LIVELINESS_ONLY) ? dock_node_reader_liveliness(&x->n, in->topic)
         : (in->flags & DOCK_IN_KEEP_ALL)        ? dock_node_reader_keep_all(&x->n, in->topic)
                                                 : dock_node_reader(&x->n, in->topic);
  if (e->rd < 0) return DOCK_ERR_IO; /* logged */
  if (in->flags & (DOCK_IN_WATCH | DOCK_IN_LIVELINESS_ONLY)) {
    const dock_topic_info *t = dock_topic_info_of(in->topic);
    dock_watch_init(&e->watch, &x->n, e->rd, t->name, Docking_PLANT);
  }
  x->n_in++;
  return DOCK_OK;
}

void dock_exec_require_input(dock_exec *x, dock_topic_id topic)
{
  dock_exec_input *e = input_of(x, topic);
  if (e != NULL) e->decl.flags |= DOCK_IN_REQUIRED;
}

dds_entity_t dock_exec_output(dock_exec *x, dock_topic_id topic, bool required)
{
  if (x->out[topic] <= 0) x->out[topic] = dock_node_writer(&x->n, topic);
  if (required) x->out_required[topic] = true;
  return x->out[topic];
}

dds_entity_t dock_exec_reader(const dock_exec *x, dock_topic_id topic)
{
  const dock_exec_input *e = input_of(x, topic);
  return e ? e->rd : 0;
}

dock_watch *dock_exec_watch(dock_exec *x, dock_topic_id topic)
{
  dock_exec_input *e = input_of(x, topic);
  return e && (e->decl.flags & (DOCK_IN_WATCH | DOCK_IN_LIVELINESS_ONLY)) ? &e->watch : NULL;
}

int dock_exec_write(dock_exec *x, dock_topic_id topic, const void *sample, int64_t step)
{
  int rc = dds_write(x->out[topic], sample);
  if (rc != DDS_RETCODE_OK) {
    dock_node_log(&x->n, "publishing %s of step %lld failed: %s", dock_topic_info_of(topic)->name, (long long)step,
                  dds_strretcode(rc));
    return DOCK_ERR_IO;
  }
  return DOCK_OK;
}

/* ---- Start-up: scenario, plan, configure, start gate ---- */

static bool health_sender_ok(void *ctx, const Docking_ComponentHealth *h, dds_instance_handle_t writer, bool say);

static int load_local(dock_exec *x, dock_params *p)
{
  dock_error err = {{0}};
  if (dock_cli_load_scenario(x->argc, x->argv, p, &err) != DOCK_OK) {
    dock_node_log(&x->n, "%s", err.msg);
    return DOCK_ERR_BAD_PARAM;
  }
  return DOCK_OK;
}

/* The scenario: from the flags for its owner; from ScenarioParams (and the plan) for the others,
 * which must then agree with their own flags if they were given any. */
static int get_scenario(dock_exec *x)
{
  dock_node *n = &x->n;
  if (x->c->owns_scenario) return load_local(x, &x->prm);
  dock_params local;
  if (n->opt.scenario_given && load_local(x, &local) != DOCK_OK) return DOCK_ERR_BAD_PARAM;
  dds_entity_t rd_scn = dock_node_reader_unattached(n, DOCK_T_SCENARIO_PARAMS);
  dds_entity_t rd_plan = x->c->needs_plan ? dock_node_reader_unattached(n, DOCK_T_APPROACH_PLAN) : 0;
  if (rd_scn < 0 || rd_plan < 0) return DOCK_ERR_IO;
  dock_node_health(n, Docking_WAITING, 0, 0.0,
                   x->c->needs_plan ? "waiting for ScenarioParams and ApproachPlan from dock-gnc"
                                    : "waiting for ScenarioParams");
  int rc = dock_node_wait_scenario(n, rd_scn, n->opt.scenario_given ? &local : NULL, &x->prm, &x->hash);
  if (rc == DOCK_OK && rd_plan > 0) rc = dock_node_wait_plan(n, rd_plan, x->hash, &x->plan);
  x->rd_plan = rd_plan;
  x->rd_scn = rd_scn;
  /* Both are TRANSIENT_LOCAL and read once, here; their readers stay (discovery shows every
   * reader the table names) but never wake the loop. */
  return rc;
}

/* The ComponentHealth reader that the start reads: the peers' states (watch_peer_health), and who
 * has been heard from (dock_heard), which a required reader of a VOLATILE topic waits for. Every
 * process publishes its health, and every reader is created before this one (declare, configure):
 * the recorder's input, the watcher's, or one made here. */
static dds_entity_t start_health_reader(dock_exec *x)
{
  if (x->rd_health > 0) return x->rd_health;
  dds_entity_t rd = dock_exec_reader(x, DOCK_T_COMPONENT_HEALTH);
  if (rd > 0) return rd;
  for (int i = 0; i < x->n_in; i++)
    if ((x->in[i].decl.flags & DOCK_IN_REQUIRED) && dock_reader_loses_before_match(x->in[i].rd))
      return dock_node_reader_unattached(&x->n, DOCK_T_COMPONENT_HEALTH);
  return 0;
}

static int start_gate(dock_exec *x)
{
  dds_entity_t ents[DOCK_EXEC_MAX_INPUTS + DOCK_T_COUNT];
  int ne = 0;
  for (int i = 0; i < x->n_in; i++)
    if (x->in[i].decl.flags & DOCK_IN_REQUIRED) ents[ne++] = x->in[i].rd;
  for (int t = 0; t < DOCK_T_COUNT; t++)
    if (x->out_required[t] && x->out[t] > 0) ents[ne++] = x->out[t];
  dds_entity_t health = start_health_reader(x);
  if (health < 0) return DOCK_ERR_IO;
  return dock_node_wait_matched(&x->n, ents, ne, health, x->start_peers, x->n_start_peers);
}

static dock_exec_input *pacer_of(dock_exec *x);

/* The answers to the pacing input are the required outputs that its writer's participant reads
 * (dock_answer_gate.h): those the start gate has matched with it, and the VOLATILE ones whose
 * readers in the QoS table include the pacing topic's writer, matched or not yet. */
static void init_answer_gate(dock_exec *x)
{
  dock_exec_input *p = pacer_of(x);
  dds_entity_t outs[DOCK_T_COUNT];
  bool expected[DOCK_T_COUNT];
  int n = 0;
  if (p == NULL) {
    x->gate_on = false;
    return;
  }
  const char *asker = dock_topic_info_of(p->decl.topic)->writers;
  for (int t = 0; t < DOCK_T_COUNT; t++) {
    if (!x->out_required[t] || x->out[t] <= 0) continue;
    const dock_topic_info *o = dock_topic_info_of((dock_topic_id)t);
    expected[n] = !o->transient_local && strstr(o->readers, asker) != NULL;
    outs[n++] = x->out[t];
  }
  x->gate_on = dock_answer_gate_init(&x->gate, p->rd, outs, expected, n) > 0;
}

/* A pacing sample is left in the reader's cache while the participant that sent it cannot hear
 * the answer yet; after PACER_REJOIN_NS it is answered anyway (the asker then times out, named). */
static bool hold_pacer(dock_exec *x, const dock_exec_input *e)
{
  if (!(e->decl.flags & DOCK_IN_PACER) || !x->gate_on) return false;
  const dock_topic_info *t = dock_topic_info_of(e->decl.topic);
  if (dock_answer_gate_open(&x->gate)) {
    if (x->held_since_ns != 0)
      dock_node_log_at(&x->n, DOCK_LOG_NOTICE, "%s can hear our answers again after %.1f ms: answering its %s",
                       t->writers, (double)(x->now_ns - x->held_since_ns) * 1e-6, t->name);
    x->held_since_ns = 0;
    return false;
  }
  if (x->held_since_ns == 0) {
    x->held_since_ns = x->now_ns;
    x->pacer_held++;
    dock_node_log_at(&x->n, DOCK_LOG_NOTICE, "holding %s: %s does not read our answers yet (starting or rejoining)",
                     t->name, t->writers);
  } else if (x->now_ns - x->held_since_ns > PACER_REJOIN_NS) {
    dock_node_log(&x->n, "%s still does not read our answers after %.0f s: answering its %s anyway", t->writers,
                  PACER_REJOIN_NS * 1e-9, t->name);
    x->gate_on = false;
    return false;
  }
  return true;
}

static int setup(dock_exec *x)
{
  int rc = x->c->owns_scenario ? get_scenario(x) : DOCK_OK;
  if (rc == DOCK_OK && x->c->declare) rc = x->c->declare(x->self, x);
  if (rc == DOCK_OK && !x->c->owns_scenario) rc = get_scenario(x);
  if (rc != DOCK_OK) return rc;
  dock_sample_limits_from_params(&x->prm, x->n.opt.docking_id, &x->lim);
  if (x->c->watch_peer_health) {
    x->rd_health = dock_node_reader(&x->n, DOCK_T_COMPONENT_HEALTH);
    if (x->rd_health < 0) return DOCK_ERR_IO;
    x->n.health_sender_ok = health_sender_ok;
    x->n.health_ctx = x;
  }
  if ((rc = x->c->configure(x->self, x)) != DOCK_OK) return rc;
  for (int t = 0; t < DOCK_T_COUNT; t++)
    if (x->out[t] < 0) return DOCK_ERR_IO;
  if ((rc = start_gate(x)) != DOCK_OK) return rc;
  init_answer_gate(x);
  return x->c->start ? x->c->start(x->self, x) : DOCK_OK;
}

/* ---- The loop ---- */

/* Every sample type of the IDL starts with its key docking_id; the sensors and commands with
 * docking_id, step. */
typedef struct sample_head {
  uint32_t docking_id;
  int64_t step;
} sample_head;

/* ---- Floods (dock_exec_core.h): logged, put in the health and, where the node writes
 * FaultReport, reported as INPUT_FLOOD; once per episode. */

/* A writer matched anew (a restarted peer, a rebuilt proxy) may bring its durable history, or
 * answers recomputed from ours, at most a sample per step so far and the newest again: those
 * samples are no flood. They are taken off the count as they come, for HISTORY_GRACE_NS after
 * the match (a sanitized build took 150 ms over the 1150 of a restarted monitor). */
#define HISTORY_GRACE_NS 3000000000LL
static int64_t history_free(dock_exec *x, dock_exec_input *e, int64_t got)
{
  dds_subscription_matched_status_t m;
  if (dds_get_subscription_matched_status(e->rd, &m) == DDS_RETCODE_OK && m.total_count > (uint32_t)e->writers_matched) {
    e->history_allowance += (int64_t)(m.total_count - (uint32_t)e->writers_matched) * (x->clock_step + 2);
    e->history_until_ns = x->taken_ns + HISTORY_GRACE_NS;
    e->writers_matched = (int32_t)m.total_count;
  }
  if (x->taken_ns > e->history_until_ns) e->history_allowance = 0;
  int64_t spared = got < e->history_allowance ? got : e->history_allowance;
  e->history_allowance -= spared;
  return spared;
}

static void report_flood(dock_exec *x, const char *d)
{
  dock_node_log_at(&x->n, DOCK_LOG_WARNING, "%s", d);
  dock_node_health(&x->n, x->n.state, x->clock_step, 0.0, d);
  if (x->out[DOCK_T_FAULT_REPORT] > 0)
    (void)dock_fault_publish(&x->n, x->out[DOCK_T_FAULT_REPORT], Docking_INPUT_FLOOD, x->c->id, x->clock_step,
                             (double)x->clock_step * x->prm.dt_control, true, false, 0.0, d);
}

static void flood_check(dock_exec *x, dock_exec_input *e, int64_t samples)
{
  const dock_topic_info *t = dock_topic_info_of(e->decl.topic);
  /* the window judged: a zeroed one opens now (dock_flood_judge) */
  int64_t start_ns = e->flood.start_ns ? e->flood.start_ns : x->now_ns;
  int64_t allowed, start_clock = e->flood.start_ns ? e->flood.start_clock : x->clock_step;
  int64_t in_window = e->flood.samples + samples;
  dock_flood_verdict v = dock_flood_judge(&e->flood, samples, x->now_ns, x->clock_step, DOCK_FLOOD_PER_PERIOD, &allowed);
  if (v == DOCK_FLOOD_BEGINS) {
    char d[220];
    snprintf(d, sizeof d, "flood on %s: %lld samples in %lld ms for %lld control periods (at most %lld expected)", t->name,
             (long long)in_window, (long long)((x->now_ns - start_ns) / 1000000), (long long)(x->clock_step - start_clock + 1),
             (long long)allowed);
    report_flood(x, d);
  } else if (v == DOCK_FLOOD_ENDS) {
    dock_node_log(&x->n, "flood on %s over", t->name);
  }
}

/* Another docking's samples, left out by the topics' docking filter before any reader's history
 * (dock_node.h): the first is named once, a flood of them is reported as one of our own. */
static void foreign_check(dock_exec *x)
{
  for (int id = 0; id < DOCK_T_COUNT; id++) {
    if (x->n.topics[id] <= 0) continue;
    uint32_t last_id;
    uint64_t total = dock_node_foreign_samples(&x->n, (dock_topic_id)id, &last_id);
    int64_t fresh = (int64_t)(total - x->foreign_seen[id]);
    if (fresh == 0 && x->foreign_flood[id].samples == 0 && !x->foreign_flood[id].flooding) continue;
    const char *name = dock_topic_info_of((dock_topic_id)id)->name;
    if (x->foreign_seen[id] == 0 && fresh > 0)
      dock_node_log_at(&x->n, DOCK_LOG_WARNING, "%s samples of another docking (newest: docking %u) in docking %u's partition: left out",
                       name, (unsigned)last_id, (unsigned)x->n.opt.docking_id);
    x->foreign_seen[id] = total;
    int64_t start_ns = x->foreign_flood[id].start_ns ? x->foreign_flood[id].start_ns : x->now_ns;
    int64_t in_window = x->foreign_flood[id].samples + fresh;
    dock_flood_verdict v = dock_flood_judge(&x->foreign_flood[id], fresh, x->now_ns, x->clock_step, 0, NULL);
    if (v == DOCK_FLOOD_BEGINS) {
      char d[220];
      snprintf(d, sizeof d, "flood on %s of other dockings: %lld samples in %lld ms (newest: docking %u), none expected", name,
               (long long)in_window, (long long)((x->now_ns - start_ns) / 1000000), (unsigned)last_id);
      report_flood(x, d);
    } else if (v == DOCK_FLOOD_ENDS) {
      dock_node_log(&x->n, "flood on %s of other dockings over", name);
    }
  }
}

static void log_refusal(dock_exec *x, dock_exec_input *e, const dock_error *why)
{
  x->n.rejected_inputs++;
  e->refused++;
  if (e->refused <= MAX_REFUSAL_LOGS)
    dock_node_log(&x->n, "%s%s", why->msg, e->refused == MAX_REFUSAL_LOGS ? " (further refusals only counted)" : "");
}

static bool refused_before(const dock_exec_input *e, dds_instance_handle_t w)
{
  for (int i = 0; i < e->n_refused_writers && i < 8; i++)
    if (e->refused_writers[i] == w) return true;
  return false;
}

/* DOCK_IN_ONE_WRITER: is this sample from the writer obeyed? The first writer heard is pinned
 * until it is no longer matched or not alive (a restarted controller is a new writer); a writer
 * refused once is never obeyed later, so a second writer cannot take over when the real one's
 * lease lapses on a loaded machine. */
static bool from_pinned_writer(dock_exec *x, dock_exec_input *e, dds_instance_handle_t from)
{
  const dock_topic_info *t = dock_topic_info_of(e->decl.topic);
  char who[96];
  if (e->writer == from) return true;
  dds_builtintopic_endpoint_t *old = e->writer ? dds_get_matched_publication_data(e->rd, e->writer) : NULL;
  if (old == NULL && !refused_before(e, from)) {
    e->writer = from;
    dock_node_writer_name(e->rd, from, who, sizeof who);
    dock_node_log(&x->n, "%s: obeying the writer of %s", t->name, who);
    return true;
  }
  if (old != NULL) dds_builtintopic_free_endpoint(old);
  if (!refused_before(e, from)) e->refused_writers[e->n_refused_writers++ % 8] = from;
  x->n.rejected_inputs++;
  if (e->foreign++ == 0) {
    char d[200];
    dock_node_writer_name(e->rd, from, who, sizeof who);
    snprintf(d, sizeof d, "a second writer of %s (%s) is refused: only one writer is obeyed", t->name, who);
    dock_node_log(&x->n, "%s (further samples only counted)", d);
    dock_node_health(&x->n, x->n.state, x->pacer_step, 0.0, d);
  }
  return false;
}

static int dispatch_one(dock_exec *x, dock_exec_input *e, const void *sample, const dds_sample_info_t *info)
{
  const unsigned flags = e->decl.flags;
  const sample_head *h = sample; /* an invalid sample (a dispose) still carries its key */
  if (!dock_node_mine(&x->n, h->docking_id)) return DOCK_OK; /* another docking on the same bus */
  /* the instance's state, not the sample's: every sample still unread says DISPOSED once the
   * dispose has arrived; the run is over when the last of them is taken (dispatch_input) */
  if ((flags & DOCK_IN_PACER) && info->instance_state == DDS_IST_NOT_ALIVE_DISPOSED) x->pacer_disposed = true;
  if (!info->valid_data) return DOCK_OK;
  if (flags & (DOCK_IN_WATCH | DOCK_IN_LIVELINESS_ONLY)) e->watch.last_sample_ns = x->taken_ns;
  x->source_ns = info->source_timestamp;
  x->publication = info->publication_handle;
  if (flags & DOCK_IN_LIVELINESS_ONLY) return DOCK_OK;
  if ((flags & DOCK_IN_ONE_WRITER) && !from_pinned_writer(x, e, info->publication_handle)) return DOCK_OK;
  dock_error why = {{0}};
  dock_sample_check_fn check = e->decl.check ? e->decl.check : dock_sample_checks[e->decl.topic];
  bool refused = check(sample, &x->lim, &why) != DOCK_OK;
  if (refused) log_refusal(x, e, &why);
  if (flags & DOCK_IN_PACER) {
    /* a first sample past step 0: this process joined a run under way (a restart); the pacing
     * topic's durable history brought it (docs/fault-tolerance.md, "Restarts") */
    int64_t joined = x->n.opt.time_mode == DOCK_TIME_LOCKSTEP ? 0 : 10; /* real time may miss the first few */
    if (!x->pacer_started && h->step > joined)
      dock_node_log(&x->n, "joined a run under way: first %s of step %lld (a restart)", dock_topic_info_of(e->decl.topic)->name,
                    (long long)h->step);
    x->pacer_started = true;
    x->pacer_last_ns = x->taken_ns;
    if (!refused) x->pacer_step = x->clock_step = h->step;
  }
  return e->decl.on_sample ? e->decl.on_sample(x->self, x, sample, refused ? &why : NULL) : DOCK_OK;
}

static int dispatch_input(dock_exec *x, dock_exec_input *e)
{
  void *buf[16];
  dds_sample_info_t info[16];
  if (hold_pacer(x, e)) return DOCK_OK;
  const int64_t t0 = dock_now_ns();
  for (;;) {
    buf[0] = NULL;
    int got = dds_take(e->rd, buf, info, 16, 16);
    if (got <= 0) {
      if ((e->decl.flags & DOCK_IN_PACER) && x->pacer_disposed) x->pacer_ended = true; /* all taken */
      return DOCK_OK;
    }
    x->taken_ns = dock_now_ns();
    int64_t counted = got - history_free(x, e, got);
    int rc = DOCK_OK;
    for (int i = 0; i < got && rc == DOCK_OK; i++) rc = dispatch_one(x, e, buf[i], &info[i]);
    dds_return_loan(e->rd, buf, got);
    if (rc != DOCK_OK) return rc;
    flood_check(x, e, counted);
    if (dock_now_ns() - t0 > DISPATCH_BUDGET_NS / x->n_in) { /* its share of the round */
      x->inputs_left = true;
      return DOCK_OK;
    }
  }
}

/* ---- Who may speak for a component on ComponentHealth ----
 * Any participant granted ComponentHealth can fill in any `component`. A sample counts only if its
 * writer's participant is the one this node sees in that component's role: the writer of the
 * commands it reads (dock-impedance: ActuatorCommand), of the status (dock-latch-monitor:
 * LatchStatus), of the plan (dock-gnc: ApproachPlan), or the reader of its truth (dock-recorder:
 * PlantTruth). Under DDS Security those endpoints are granted to one identity each. */

/* The endpoint of ours matched with component @p c's role (0 if we have none: then unbound). */
static dds_entity_t role_witness(const dock_exec *x, Docking_ComponentId c, bool *is_reader)
{
  *is_reader = true;
  switch (c) {
    case Docking_IMPEDANCE: return dock_exec_reader(x, DOCK_T_ACTUATOR_COMMAND);
    case Docking_LATCH_MONITOR: return dock_exec_reader(x, DOCK_T_LATCH_STATUS);
    case Docking_GNC: return x->rd_plan;
    case Docking_RECORDER: *is_reader = false; return x->out[DOCK_T_PLANT_TRUTH];
    default: return 0;
  }
}

static bool health_sender_ok(void *ctx, const Docking_ComponentHealth *h, dds_instance_handle_t writer, bool say)
{
  dock_exec *x = ctx;
  bool is_reader;
  dds_entity_t witness = role_witness(x, h->component, &is_reader);
  if (witness <= 0) return true;
  bool ok = dock_sender_in_role(x->rd_health, writer, witness, is_reader);
  if (!ok && say) {
    char who[96];
    dock_node_writer_name(x->rd_health, writer, who, sizeof who);
    /* not one of the run's rejected inputs: a restarted component's health may come before its
     * role's endpoint has matched here, and a run must not depend on that order */
    if (x->spoofed_health++ < MAX_REFUSAL_LOGS) {
      char d[240];
      snprintf(d, sizeof d, "ignored ComponentHealth naming %s (%s) from %s: not (or not yet) the participant in %s's role",
               dock_component_name(h->component), h->state == Docking_FAILED ? "FAILED" : "a state",
               who, dock_component_name(h->component));
      dock_node_log(&x->n, "%s", d);
      dock_node_health(&x->n, x->n.state, x->pacer_step, 0.0, d);
    }
  }
  return ok;
}

/* A peer that reports FAILED ends the run at once (watch_peer_health). */
static int take_health(dock_exec *x)
{
  void *buf[8];
  dds_sample_info_t info[8];
  int rc = DOCK_OK, got;
  do {
    buf[0] = NULL;
    got = dds_take(x->rd_health, buf, info, 8, 8);
    for (int i = 0; i < got; i++) {
      const Docking_ComponentHealth *h = buf[i];
      if (!info[i].valid_data || !dock_node_mine(&x->n, h->docking_id) || h->component == x->c->id) continue;
      if (dock_check_component_health(h, &x->lim, NULL) != DOCK_OK) continue;
      if (!health_sender_ok(x, h, info[i].publication_handle, true)) continue;
      if (h->state == Docking_FAILED && x->c->watch_peer_health && rc == DOCK_OK) {
        dock_node_log(&x->n, "%s reports FAILED: %s", dock_component_name(h->component), h->detail);
        rc = DOCK_ERR_STATE;
      }
    }
    if (got > 0) dds_return_loan(x->rd_health, buf, got);
  } while (got == 8);
  return rc;
}

/* A restarted dock-gnc publishes ScenarioParams again. With the run's hash (the same flags give
 * the same canonical text) it is the same scenario: counted and logged once. With another hash
 * it is ignored: a run never changes its scenario midway (logged, in the health). Cheap: a take
 * of a reader that holds nothing. */
static void watch_scenario(dock_exec *x)
{
  if (x->rd_scn <= 0) return;
  void *buf[1];
  dds_sample_info_t info;
  for (;;) {
    buf[0] = NULL;
    int got = dds_take(x->rd_scn, buf, &info, 1, 1);
    if (got <= 0) return;
    const Docking_ScenarioParams *s = buf[0];
    if (info.valid_data && dock_node_mine(&x->n, s->docking_id)) {
      uint64_t h = dock_scenario_hash(s->ini);
      if (h == x->hash && s->hash == h) {
        if (x->scenario_republished++ == 0)
          dock_node_log(&x->n, "ScenarioParams %016llx published again (a restarted dock-gnc): the run's scenario, going on",
                        (unsigned long long)h);
      } else if (x->scenario_foreign++ < MAX_REFUSAL_LOGS) {
        char d[200];
        snprintf(d, sizeof d, "ignored ScenarioParams %016llx published during the run: the run keeps its scenario %016llx",
                 (unsigned long long)h, (unsigned long long)x->hash);
        dock_node_log(&x->n, "%s", d);
        x->n.rejected_inputs++;
        dock_node_health(&x->n, x->n.state, x->pacer_step, 0.0, d);
      }
    }
    dds_return_loan(x->rd_scn, buf, got);
  }
}

/* The obeyed writer's liveliness lapsed: the next writer heard is obeyed, but only one matched
 * from now on (a restarted controller) or the old one again. A writer already matched, which was
 * not the controller while the real one was alive, can never take over: it had joined next to the
 * real one (a second writer) and would otherwise win the race with it after a lapse of a loaded
 * host (seen in the sanitized build: the plant then obeyed the hostile writer and waited for it). */
static void unpin_writer(dock_exec_input *e)
{
  dds_instance_handle_t ih[16];
  dds_return_t k = dds_get_matched_publications(e->rd, ih, 16);
  for (int i = 0; i < k && i < 16; i++)
    if (ih[i] != e->writer && !refused_before(e, ih[i])) e->refused_writers[e->n_refused_writers++ % 8] = ih[i];
  e->writer = 0;
}

static void poll_watches(dock_exec *x)
{
  int64_t grace = dock_watch_grace_ns(&x->n);
  for (int i = 0; i < x->n_in; i++) {
    dock_exec_input *e = &x->in[i];
    if (!(e->decl.flags & (DOCK_IN_WATCH | DOCK_IN_LIVELINESS_ONLY))) continue;
    int ch = dock_watch_poll(&e->watch, grace);
    /* the writer obeyed is not alive any more: the next one heard is obeyed (a restarted
     * controller, before the old one's participant lease has run out) */
    if ((e->decl.flags & DOCK_IN_ONE_WRITER) && e->writer != 0 && e->watch.last_changed == e->writer &&
        e->watch.last_changed_died)
      unpin_writer(e);
    if (ch != 0 && x->c->on_watch) x->c->on_watch(x->self, x, e->decl.topic, ch, dock_watch_silence_ms(&e->watch));
  }
}

static dock_exec_input *pacer_of(dock_exec *x)
{
  for (int i = 0; i < x->n_in; i++)
    if (x->in[i].decl.flags & DOCK_IN_PACER) return &x->in[i];
  return NULL;
}

/* The pacing input's writer left, or fell silent: the run is lost. */
static int check_pacer(dock_exec *x)
{
  dock_exec_input *p = pacer_of(x);
  if (p == NULL) return DOCK_OK;
  const dock_topic_info *t = dock_topic_info_of(p->decl.topic);
  int64_t gone_since = 0;
  /* Once the run is over (the instance disposed) the writer may leave. Before, a writer that
   * vanishes may come back (its proxy deleted by a forged participant message is rebuilt by its
   * next SPDP announcement): it has PACER_REJOIN_NS to do so. */
  bool gone = x->pacer_started && !x->pacer_ended && dock_writer_gone(p->rd, &gone_since);
  if (!gone && x->pacer_gone_ns != 0) {
    dock_node_log(&x->n, "%s is back after %.2f s", t->writers, (double)(x->now_ns - x->pacer_gone_ns) * 1e-9);
    x->pacer_gone_ns = 0;
  } else if (gone && x->pacer_gone_ns == 0) {
    x->pacer_gone_ns = x->now_ns;
    dock_node_log(&x->n, "%s vanished after step %lld; waiting up to %.0f s for it to come back", t->writers,
                  (long long)x->pacer_step, PACER_REJOIN_NS * 1e-9);
  } else if (gone && x->now_ns - x->pacer_gone_ns > PACER_REJOIN_NS) {
    dock_node_log(&x->n, "%s left before the end of the run (after step %lld)", t->writers, (long long)x->pacer_step);
    x->end = DOCK_END_PACER_GONE;
    return DOCK_ERR_STATE;
  }
  if (x->pacer_gone_ns != 0) return DOCK_OK; /* silence while it is away is the absence, not a stall */
  double quiet = (double)(x->now_ns - x->pacer_last_ns) * 1e-9;
  double limit = x->pacer_started ? x->n.opt.step_timeout : x->n.opt.startup_timeout;
  if (quiet > limit) {
    char who[256];
    bool matched = dock_node_describe_matches(p->rd, who, sizeof who) > 0;
    /* a writer still matched but silent to us may have dropped this participant: a forged
     * participant message deletes proxies on Cyclone 0.10.2 (docs/security.md) */
    dock_node_log(&x->n, "no %s sample for %g s: %s %s", t->name, limit, t->writers,
                  matched && x->pacer_started ? "is still matched but sends nothing to us (it may have dropped this participant)"
                                              : "stopped publishing");
    x->end = DOCK_END_PACER_SILENT;
    return DOCK_ERR_STATE;
  }
  return DOCK_OK;
}

static void sleep_until_ns(int64_t t_ns)
{
  struct timespec ts = {.tv_sec = t_ns / 1000000000, .tv_nsec = t_ns % 1000000000};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
  }
}

/* Until a sample, a watch change, the stop guard, the component's wake time or the next
 * liveliness tick, whichever comes first; the last stretch before a wake time is slept
 * precisely, so a period starts on time. */
static void wait_round(dock_exec *x)
{
  if (x->held_since_ns != 0) { /* a held sample keeps the waitset triggered: poll the matches */
    sleep_until_ns(dock_now_ns() + HOLD_POLL_NS);
    return;
  }
  int64_t now = dock_now_ns();
  int64_t until = now + dock_live_tick_ns(&x->n);
  bool timer = x->wake_ns > 0 && x->wake_ns < until;
  if (timer) until = x->wake_ns;
  int64_t left = until - now;
  if (left <= 0) return;
  if (timer && left <= PRECISE_SLEEP_NS) {
    sleep_until_ns(until);
    return;
  }
  (void)dds_waitset_wait(x->n.waitset, NULL, 0, timer ? left - PRECISE_SLEEP_NS : left);
}

static int run_loop(dock_exec *x)
{
  x->pacer_last_ns = dock_now_ns();
  for (;;) {
    x->now_ns = dock_now_ns();
    dock_live_assert(&x->n);
    dock_sd_watchdog(x->now_ns); /* a hung loop stops both: peers lose its writers, systemd restarts it */
    if (dock_node_stopping(&x->n)) {
      x->end = DOCK_END_STOPPED;
      return DOCK_ERR_STATE;
    }
    int rc = DOCK_OK;
    x->inputs_left = false;
    for (int i = 0; i < x->n_in && rc == DOCK_OK; i++) rc = dispatch_input(x, &x->in[i]);
    if (rc == DOCK_OK && x->rd_health > 0) rc = take_health(x);
    if (rc != DOCK_OK) return rc;
    poll_watches(x);
    watch_scenario(x);
    foreign_check(x);
    x->now_ns = dock_now_ns();
    rc = x->c->step(x->self, x);
    if (rc == DOCK_EXEC_DONE) {
      x->end = DOCK_END_DONE;
      return DOCK_OK;
    }
    if (rc != DOCK_OK || (rc = check_pacer(x)) != DOCK_OK) return rc;
    wait_round(x);
  }
}

/* ---- The program ---- */

static void component_usage(void *ctx)
{
  const dock_component *c = ctx;
  printf("usage: %s [flags]\n%s\n%s%s%s", c->name, c->summary, c->usage ? c->usage : "", dock_cli_scenario_usage(),
         dock_node_common_usage());
}

static int parse_args(dock_exec *x, dock_node_opts *o)
{
  const dock_component *c = x->c;
  dock_node_opts_defaults(o);
  for (int i = 1; i < x->argc; i++) {
    int st, w = dock_node_parse_program_arg(c->name, x->argc, x->argv, i, o, component_usage, (void *)c, &st);
    if (w < 0) return st;
    if (w == 0 && c->parse) w = c->parse(x->self, x->argc, x->argv, i);
    if (w < 0) return DOCK_EXIT_BAD_INPUT;
    if (w > 0) {
      i += w - 1;
      continue;
    }
    if (strcmp(x->argv[i], "--help-params") == 0) {
      dock_params_write_markdown(stdout);
      return DOCK_EXIT_OK;
    }
    fprintf(stderr, "%s: unknown option '%s' (see --help)\n", c->name, x->argv[i]);
    return DOCK_EXIT_BAD_INPUT;
  }
  return -1;
}

static int run_exec(dock_exec *x, const dock_node_opts *opt)
{
  char why[256];
  if (dock_rt_apply(opt->rt_priority, opt->cpu_list, why, sizeof why) != 0) {
    fprintf(stderr, "%s: %s\n", x->c->name, why);
    return DOCK_EXIT_FAILURE;
  }
  int init = dock_node_init(&x->n, x->c->name, x->c->id, opt);
  if (init != DOCK_OK) return init == DOCK_ERR_BAD_PARAM ? DOCK_EXIT_BAD_INPUT : DOCK_EXIT_FAILURE;
  x->n.stop_requested = &x->stop_requested;
  x->pacer_step = -1;
  registry_set(x, true);
  int rc = setup(x);
  if (rc == DOCK_OK) {
    dock_node_health(&x->n, Docking_RUNNING, 0, 0.0, x->running_detail);
    dock_sd_ready(x->running_detail[0] ? x->running_detail : "RUNNING");
    rc = run_loop(x);
  }
  dock_sd_stopping(rc == DOCK_OK ? "run over, finishing" : "stopping");
  if (x->end == DOCK_END_NONE) x->end = rc == DOCK_OK ? DOCK_END_DONE : dock_node_stopping(&x->n) ? DOCK_END_STOPPED : DOCK_END_FAILED;
  char detail[256];
  snprintf(detail, sizeof detail, "run over");
  if (x->c->finish) rc = x->c->finish(x->self, x, rc, detail, sizeof detail);
  registry_set(x, false);
  return dock_node_finish(&x->n, rc, x->pacer_step, 0.0, detail);
}

int dock_exec_main(const dock_component *c, int argc, char **argv)
{
  dock_exec_take_signals();
  dock_exec *x = calloc(1, sizeof *x);
  void *self = calloc(1, c->size > 0 ? c->size : 1);
  if (x == NULL || self == NULL) {
    fprintf(stderr, "%s: out of memory\n", c->name);
    free(x);
    free(self);
    return DOCK_EXIT_FAILURE;
  }
  x->c = c;
  x->self = self;
  /* getopt_long: --opt=value as --opt value (a component's own --name=value is split at '=');
   * the composed process parses in several threads, one at a time */
  static pthread_mutex_t getopt_lock = PTHREAD_MUTEX_INITIALIZER;
  const struct option *tables[] = {dock_node_common_options, dock_cli_scenario_options, NULL};
  pthread_mutex_lock(&getopt_lock);
  char **spelled = NULL;
  x->argc = dock_cli_getopt(argc, argv, tables, &spelled);
  pthread_mutex_unlock(&getopt_lock);
  x->argv = spelled;
  int status = DOCK_EXIT_FAILURE;
  if (x->argc < 0) fprintf(stderr, "%s: out of memory\n", c->name);
  if (x->argc >= 0 && c->defaults) c->defaults(self);
  dock_node_opts opt;
  if (x->argc >= 0 && (status = parse_args(x, &opt)) < 0) status = run_exec(x, &opt);
  dock_cli_getopt_free(spelled);
  free(self);
  free(x);
  return status;
}
