/* The executor's round (dock_exec_impl.h): wait, dispatch, watches, pacer, step. */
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

/* The bound participant's writer lapsed: every other participant with a writer of the topic
 * now is written off (it was there beside the bound one, so it is no restart of it). */
static void lapse_binding(dock_exec_input *e)
{
  dds_instance_handle_t ih[64];
  dock_participant_id in_role[64];
  dds_return_t k = dds_get_matched_publications(e->rd, ih, 64);
  int n = 0;
  for (int i = 0; i < k && i < 64; i++) {
    dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(e->rd, ih[i]);
    if (ep == NULL) continue;
    memcpy(in_role[n++].v, ep->participant_key.v, sizeof in_role[0].v);
    dds_builtintopic_free_endpoint(ep);
  }
  /* unmatched (its proxy removed: a forged dispose, its host gone), not only not alive: the topic
   * counts lost even while another writer is alive beside it, which is never obeyed */
  dds_builtintopic_endpoint_t *still = dds_get_matched_publication_data(e->rd, e->pin.obeyed);
  if (still != NULL) dds_builtintopic_free_endpoint(still);
  dock_pin_lapsed(&e->pin, in_role, n);
  e->pin.gone = still == NULL;
}

static void poll_watches(dock_exec *x)
{
  int64_t grace = dock_watch_grace_ns(&x->n);
  for (int i = 0; i < x->n_in; i++) {
    dock_exec_input *e = &x->in[i];
    if (!(e->decl.flags & (DOCK_IN_WATCH | DOCK_IN_LIVELINESS_ONLY))) continue;
    e->watch.held_lost = (e->decl.flags & DOCK_IN_ONE_WRITER) && e->pin.gone;
    int ch = dock_watch_poll(&e->watch, grace);
    /* the writer obeyed is not alive any more: a participant proven in its role after this (a
     * restarted controller, before the old one's participant lease has run out) may be bound */
    if ((e->decl.flags & DOCK_IN_ONE_WRITER) && e->pin.obeyed != 0 && e->watch.last_changed == e->pin.obeyed &&
        e->watch.last_changed_died)
      lapse_binding(e);
    if (ch != 0 && x->c->on_watch) x->c->on_watch(x->self, x, e->decl.topic, ch, dock_watch_silence_ms(&e->watch));
  }
}

dock_exec_input *dock_x_pacer_of(dock_exec *x)
{
  for (int i = 0; i < x->n_in; i++)
    if (x->in[i].decl.flags & DOCK_IN_PACER) return &x->in[i];
  return NULL;
}

/* The pacing input's writer left, or fell silent: the run is lost. */
static int check_pacer(dock_exec *x)
{
  dock_exec_input *p = dock_x_pacer_of(x);
  if (p == NULL) return DOCK_OK;
  const dock_topic_info *t = dock_topic_info_of(p->decl.topic);
  int64_t gone_since = 0, away_since = x->pacer.gone_ns;
  /* Once the run is over the writer may leave. Before, a writer that vanishes may come back (its
   * proxy deleted by a forged participant message is rebuilt by its next SPDP announcement). */
  bool gone = x->pacer.started && !x->pacer.ended && dock_writer_gone(p->rd, &gone_since);
  const double up_s = x->n.opt.startup_timeout, step_s = x->n.opt.step_timeout;
  dock_pacer_verdict v = dock_pacer_judge(&x->pacer, gone, x->now_ns, up_s, step_s, PACER_REJOIN_NS);
  if (v == DOCK_PACER_BACK) {
    dock_node_log(&x->n, "%s is back after %.2f s", t->writers, (double)(x->now_ns - away_since) * 1e-9);
    v = dock_pacer_judge(&x->pacer, gone, x->now_ns, up_s, step_s, PACER_REJOIN_NS); /* and not silent */
  }
  if (v == DOCK_PACER_VANISHED) {
    dock_node_log_at(&x->n, DOCK_LOG_WARNING, "%s vanished after step %lld; waiting up to %.0f s for it to come back", t->writers,
                     (long long)x->pacer_step, PACER_REJOIN_NS * 1e-9);
  } else if (v == DOCK_PACER_LEFT) {
    dock_node_log_at(&x->n, DOCK_LOG_ERR, "%s left before the end of the run (after step %lld)", t->writers,
                     (long long)x->pacer_step);
    x->end = DOCK_END_PACER_GONE;
    return DOCK_ERR_STATE;
  } else if (v == DOCK_PACER_SILENT) {
    char who[256];
    bool matched = dock_node_describe_matches(p->rd, who, sizeof who) > 0;
    /* a writer still matched but silent to us may have dropped this participant: a forged
     * participant message deletes proxies on Cyclone 0.10.2 (docs/security.md) */
    dock_node_log_at(&x->n, DOCK_LOG_ERR, "no %s sample for %g s: %s %s", t->name, x->pacer.started ? step_s : up_s, t->writers,
                     matched && x->pacer.started
                         ? "is still matched but sends nothing to us (it may have dropped this participant)"
                         : "stopped publishing");
    x->end = DOCK_END_PACER_SILENT;
    return DOCK_ERR_STATE;
  }
  return DOCK_OK;
}

static void sleep_until_ns(int64_t t_ns)
{
  struct timespec ts = {.tv_sec = t_ns / 1000000000, .tv_nsec = t_ns % 1000000000};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {}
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

/* The run's clock (a node without a pacing input: the plant) was stopped (SIGSTOP: its
 * participant fell silent too) and did not run for longer than its peers wait for a vanished pacer
 * (PACER_REJOIN_NS after its participant's lease): they may have ended the run, so it ends too,
 * named, instead of going on alone; a shorter stop is ridden through. A loop that only waited (a
 * write held back by a slow KEEP_ALL reader) kept its participant alive: its peers wait for it up
 * to their step timeout, and so it goes on. A paced node's stop is its peers' business. */
static int check_own_stall(dock_exec *x, int64_t prev_round_ns)
{
  if (prev_round_ns == 0 || dock_x_pacer_of(x) != NULL || x->now_ns - prev_round_ns <= PACER_REJOIN_NS) return DOCK_OK;
  /* the signal thread notes the SIGCONT as this loop wakes: a moment for it (after long rounds only) */
  for (int i = 0; i < 50 && dock_x_continued_ns() < prev_round_ns; i++) dds_sleepfor(DDS_MSECS(1));
  if (dock_x_continued_ns() < prev_round_ns) return DOCK_OK; /* not stopped in between */
  dock_node_log_at(&x->n, DOCK_LOG_ERR,
                   "stalled: this node was stopped and did not run for %.2f s, longer than the %.0f s its peers "
                   "wait for it: the run is lost",
                   (double)(x->now_ns - prev_round_ns) * 1e-9, PACER_REJOIN_NS * 1e-9);
  x->end = DOCK_END_STALLED;
  return DOCK_ERR_STATE;
}

int dock_x_run_loop(dock_exec *x)
{
  x->pacer.last_ns = dock_now_ns();
  for (int64_t prev_round_ns = 0;; prev_round_ns = x->now_ns) {
    x->now_ns = dock_now_ns();
    if (check_own_stall(x, prev_round_ns) != DOCK_OK) return DOCK_ERR_STATE;
    dock_live_assert(&x->n);
    dock_sd_watchdog(x->now_ns); /* a hung loop stops both: peers lose its writers, systemd restarts it */
    if (dock_node_stopping(&x->n)) {
      x->end = DOCK_END_STOPPED;
      return DOCK_ERR_STATE;
    }
    int rc = DOCK_OK;
    x->inputs_left = false;
    for (int i = 0; i < x->n_in && rc == DOCK_OK; i++) rc = dock_x_dispatch_input(x, &x->in[i]);
    if (rc == DOCK_OK && x->rd_health > 0) rc = dock_x_take_health(x);
    if (rc != DOCK_OK) return rc;
    poll_watches(x);
    dock_x_watch_scenario(x);
    dock_x_foreign_check(x);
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
