/* The executor's inputs (dock_exec_impl.h): take, check, obey one writer, floods, health, scenario. */
#include "dock_exec_impl.h"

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

/* ---- The inputs: take, check, dispatch ---- */

/* Every sample type of the IDL starts with its key docking_id; the sensors and commands with
 * docking_id, step. */
typedef struct sample_head {
  uint32_t docking_id;
  int64_t step;
} sample_head;

/* A pacing sample is left in the reader's cache while the participant that sent it cannot hear
 * the answer yet; after PACER_REJOIN_NS it is answered anyway (the asker then times out, named). */
static bool hold_pacer(dock_exec *x, const dock_exec_input *e)
{
  if (!(e->decl.flags & DOCK_IN_PACER) || !x->gate_on) return false;
  const dock_topic_info *t = dock_topic_info_of(e->decl.topic);
  int64_t since = x->held_since_ns;
  switch (dock_hold_judge(&x->held_since_ns, dock_answer_gate_open(&x->gate), x->now_ns, PACER_REJOIN_NS)) {
    case DOCK_HOLD_ANSWER: return false;
    case DOCK_HOLD_RELEASED:
      dock_node_log_at(&x->n, DOCK_LOG_NOTICE, "%s can hear our answers again after %.1f ms: answering its %s", t->writers,
                       (double)(x->now_ns - since) * 1e-6, t->name);
      return false;
    case DOCK_HOLD_BEGINS:
      x->pacer_held++;
      dock_node_log_at(&x->n, DOCK_LOG_NOTICE, "holding %s: %s does not read our answers yet (starting or rejoining)", t->name,
                       t->writers);
      return true;
    case DOCK_HOLD_GOES_ON: return true;
    case DOCK_HOLD_GIVES_UP:
      dock_node_log(&x->n, "%s still does not read our answers after %.0f s: answering its %s anyway", t->writers,
                    PACER_REJOIN_NS * 1e-9, t->name);
      x->gate_on = false;
      return false;
  }
  return false;
}

/* ---- Floods (dock_exec_core.h): logged, put in the health and, where the node writes
 * FaultReport, reported as INPUT_FLOOD; once per episode. */

/* A newly matched writer's history is no flood (dock_history_spare, dock_exec_core.h). */
static int64_t history_free(dock_exec *x, dock_exec_input *e, int64_t got)
{
  dds_subscription_matched_status_t m;
  int64_t matched = e->history.writers_matched;
  if (dds_get_subscription_matched_status(e->rd, &m) == DDS_RETCODE_OK) matched = (int64_t)m.total_count;
  return dock_history_spare(&e->history, matched, x->clock_step, x->taken_ns, got);
}

/* @p level: an own-docking flood is logged at info (a recorder catching up after a stall drains a
 * burst that looks like one: its FaultReport, where the node writes one, is the signal); another
 * docking's at warning (legitimate traffic of another docking never enters our partition). */
static void report_flood(dock_exec *x, dock_log_level level, const char *d)
{
  dock_node_log_at(&x->n, level, "%s", d);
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
    report_flood(x, DOCK_LOG_INFO, d);
  } else if (v == DOCK_FLOOD_ENDS) {
    dock_node_log(&x->n, "flood on %s over", t->name);
  }
}

/* Another docking's samples, left out by the topics' docking filter before any reader's history
 * (dock_node.h): the first is named once, a flood of them is reported as one of our own. */
void dock_x_foreign_check(dock_exec *x)
{
  for (int id = 0; id < DOCK_T_COUNT; id++) {
    if (x->n.topics[id] <= 0) continue;
    uint32_t last_id;
    uint64_t total = dock_node_foreign_samples(&x->n, (dock_topic_id)id, &last_id);
    int64_t fresh = (int64_t)(total - x->foreign_seen[id]);
    if (fresh == 0 && x->foreign_flood[id].samples == 0 && !x->foreign_flood[id].flooding) continue;
    const char *name = dock_topic_info_of((dock_topic_id)id)->name;
    if (x->foreign_seen[id] == 0 && fresh > 0)
      dock_node_log_at(&x->n, DOCK_LOG_WARNING,
                       "%s samples of another docking (newest: docking %u) in docking %u's partition: left out", name,
                       (unsigned)last_id, (unsigned)x->n.opt.docking_id);
    x->foreign_seen[id] = total;
    int64_t start_ns = x->foreign_flood[id].start_ns ? x->foreign_flood[id].start_ns : x->now_ns;
    int64_t in_window = x->foreign_flood[id].samples + fresh;
    dock_flood_verdict v = dock_flood_judge(&x->foreign_flood[id], fresh, x->now_ns, x->clock_step, 0, NULL);
    if (v == DOCK_FLOOD_BEGINS) {
      char d[220];
      snprintf(d, sizeof d, "flood on %s of other dockings: %lld samples in %lld ms (newest: docking %u), none expected", name,
               (long long)in_window, (long long)((x->now_ns - start_ns) / 1000000), (unsigned)last_id);
      report_flood(x, DOCK_LOG_WARNING, d);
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


/* The pacing topic, and every topic of its writer's role (the plant's sensors), comes from one
 * participant for a run. A sample of another participant (a restarted plant, which begins again at
 * step 0) belongs to a new run: this one is over, interrupted, never spliced with it (the new run
 * is for a restarted node to join). The same participant rediscovered (a forged dispose, a lapsed
 * lease) keeps its GUID and goes on. Looked up only when an input's writer changes: the hot path
 * compares a handle. */
static int check_run_writer(dock_exec *x, dock_exec_input *e, const sample_head *h, dds_instance_handle_t from)
{
  if (from == e->run_writer) return DOCK_OK;
  dock_participant_id p;
  if (!dock_x_participant_of(e->rd, from, &p)) return DOCK_OK; /* gone again: nothing to tell by */
  if (!x->run_participant_known || memcmp(&p, &x->run_participant, sizeof p) == 0) {
    x->run_participant_known = true;
    x->run_participant = p;
    e->run_writer = from;
    return DOCK_OK;
  }
  const dock_topic_info *t = dock_topic_info_of(e->decl.topic);
  char who[96];
  dock_node_writer_name(e->rd, from, who, sizeof who);
  dock_node_log_at(&x->n, DOCK_LOG_ERR,
                   "%s of step %lld from %s, another participant than this run's %s (restarted): a new run; this "
                   "one is over, interrupted after step %lld",
                   t->name, (long long)h->step, who, t->writers, (long long)x->pacer_step);
  x->end = DOCK_END_NEW_RUN;
  return DOCK_ERR_STATE;
}

static int dispatch_one(dock_exec *x, dock_exec_input *e, const void *sample, const dds_sample_info_t *info)
{
  const unsigned flags = e->decl.flags;
  const sample_head *h = sample;                             /* an invalid sample (a dispose) still carries its key */
  if (!dock_node_mine(&x->n, h->docking_id)) return DOCK_OK; /* another docking on the same bus */
  /* the instance's state, not the sample's: every sample still unread says DISPOSED once the
   * dispose has arrived; the run is over when the last of them is taken (dispatch_input) */
  if ((flags & DOCK_IN_PACER) && info->instance_state == DDS_IST_NOT_ALIVE_DISPOSED) x->pacer_disposed = true;
  if (!info->valid_data) return DOCK_OK;
  if (flags & (DOCK_IN_WATCH | DOCK_IN_LIVELINESS_ONLY)) e->watch.last_sample_ns = x->taken_ns;
  x->source_ns = info->source_timestamp;
  x->publication = info->publication_handle;
  if (flags & DOCK_IN_LIVELINESS_ONLY) return DOCK_OK;
  if (e->pacer_role && check_run_writer(x, e, h, info->publication_handle) != DOCK_OK) return DOCK_ERR_STATE;
  if ((flags & DOCK_IN_ONE_WRITER) && !dock_x_from_bound_writer(x, e, sample, info->publication_handle)) return DOCK_OK;
  return dock_x_deliver(x, e, sample);
}

int dock_x_deliver(dock_exec *x, dock_exec_input *e, const void *sample)
{
  const unsigned flags = e->decl.flags;
  const sample_head *h = sample;
  dock_error why = {{0}};
  dock_sample_check_fn check = e->decl.check ? e->decl.check : dock_sample_checks[e->decl.topic];
  bool refused = check(sample, &x->lim, &why) != DOCK_OK;
  if (refused) log_refusal(x, e, &why);
  if (flags & DOCK_IN_PACER) {
    /* a first sample past step 0: this process joined a run under way (a restart); the pacing
     * topic's durable history brought it (docs/fault-tolerance.md, "Restarts") */
    int64_t joined = x->n.opt.time_mode == DOCK_TIME_LOCKSTEP ? 0 : 10; /* real time may miss the first few */
    if (!x->pacer.started && h->step > joined)
      dock_node_log(&x->n, "joined a run under way: first %s of step %lld (a restart)", dock_topic_info_of(e->decl.topic)->name,
                    (long long)h->step);
    x->pacer.started = true;
    x->pacer.last_ns = x->taken_ns;
    if (!refused) x->pacer_step = x->clock_step = h->step;
  }
  return e->decl.on_sample ? e->decl.on_sample(x->self, x, sample, refused ? &why : NULL) : DOCK_OK;
}

int dock_x_dispatch_input(dock_exec *x, dock_exec_input *e)
{
  void *buf[16];
  dds_sample_info_t info[16];
  if (hold_pacer(x, e)) return DOCK_OK;
  if (e->replay) {
    int rc = dock_x_replay_pending(x, e);
    if (rc != DOCK_OK) return rc;
  }
  const int64_t t0 = dock_now_ns();
  for (;;) {
    buf[0] = NULL;
    int got = dds_take(e->rd, buf, info, 16, 16);
    if (got <= 0) {
      if ((e->decl.flags & DOCK_IN_PACER) && x->pacer_disposed) x->pacer.ended = true; /* all taken */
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

/* The health heard since the last round, each writer's newest (dock_health_ledger.h): a peer that
 * reports FAILED ends the run at once (watch_peer_health); a RUNNING in a role may bind it. */
int dock_x_take_health(dock_exec *x)
{
  dock_health_ledger *l = &x->health_ledger;
  if (dock_node_pull_health(x->rd_health, x->n.opt.docking_id, l) < 0) return DOCK_ERR_IO;
  int rc = DOCK_OK;
  for (size_t i = 0; i < l->n && l->n_fresh > 0; i++) {
    if (!l->e[i].fresh) continue;
    dock_health_ledger_judged(l, i);
    const Docking_ComponentHealth *h = &l->e[i].last;
    if (h->component == x->c->id || dock_check_component_health(h, &x->lim, NULL) != DOCK_OK) continue;
    if (!dock_x_health_sender_ok(x, h, l->e[i].writer, true)) continue;
    if (h->state == Docking_FAILED && x->c->watch_peer_health && rc == DOCK_OK) {
      dock_node_log_at(&x->n, DOCK_LOG_ERR, "%s reports FAILED: %s", dock_component_name(h->component), h->detail);
      rc = DOCK_ERR_STATE;
    }
  }
  return rc;
}

/* A restarted dock-gnc publishes ScenarioParams again. With the run's hash (the same flags give
 * the same canonical text) it is the same scenario: counted and logged once. With another hash
 * it is ignored: a run never changes its scenario midway (logged, in the health). Cheap: a take
 * of a reader that holds nothing. */
void dock_x_watch_scenario(dock_exec *x)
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
