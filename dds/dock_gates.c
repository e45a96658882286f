/* The start gates (dock_gates.h). */
#include "dock_gates.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>
#include <unistd.h>

#include "dock_answer_gate.h"
#include "dock_endpoints.h"
#include "dock_fault.h"
#include "dock_health.h"
#include "dock_health_ledger.h"
#include "dock_scenario_text.h"
#include "dock_sd.h"

/* seconds 0: no bound (--startup-timeout 0, as the installed units wait for hosts that boot later) */
static bool deadline_passed(int64_t t0, double seconds) { return seconds > 0 && (double)(dock_now_ns() - t0) * 1e-9 > seconds; }

/* "up to 30 s", or "for as long as it takes" without a bound */
static const char *wait_bound(const dock_node *n, char *buf, size_t len)
{
  if (n->opt.startup_timeout <= 0) return "for as long as it takes";
  snprintf(buf, len, "up to %g s", n->opt.startup_timeout);
  return buf;
}

/* A start-up wait between two looks: the node's writers already exist (declared before the
 * scenario, matched during the gate), so their liveliness is asserted as the loop will: a peer
 * must not see a lease lapse in a node that only waits (a monitor took one for a lost controller
 * at step 0 when the controller had started first). */
static void start_wait_pause(dock_node *n, int ms)
{
  dock_live_assert(n);
  dock_sd_watchdog(dock_now_ns()); /* READY came before this wait: a unit's watchdog covers it */
  dds_sleepfor(DDS_MSECS(ms));
}

int dock_node_wait_plan(dock_node *n, dds_entity_t reader, uint64_t hash, Docking_ApproachPlan *plan)
{
  int64_t t0 = dock_now_ns();
  for (;;) {
    void *buf[1] = {NULL};
    dds_sample_info_t info;
    int got = dds_take(reader, buf, &info, 1, 1);
    if (got > 0) {
      const Docking_ApproachPlan *p = buf[0];
      bool ok = info.valid_data && dock_node_mine(n, p->docking_id) && p->scenario_hash == hash;
      if (ok) *plan = *p;
      dds_return_loan(reader, buf, got);
      if (ok) return DOCK_OK;
      continue;
    }
    if (dock_node_stopping(n)) return DOCK_ERR_STATE;
    if (deadline_passed(t0, n->opt.startup_timeout)) {
      dock_node_log_at(n, DOCK_LOG_ERR, "no ApproachPlan for scenario %016llx within %g s (dock-gnc)", (unsigned long long)hash,
                       n->opt.startup_timeout);
      return DOCK_ERR_STATE;
    }
    start_wait_pause(n, 10);
  }
}

int dock_node_wait_scenario(dock_node *n, dds_entity_t reader, const dock_params *local, dock_params *p, uint64_t *hash)
{
  int64_t t0 = dock_now_ns();
  bool warned = false;
  for (;;) {
    if (dock_node_stopping(n)) return DOCK_ERR_STATE;
    void *buf[1] = {NULL};
    dds_sample_info_t info;
    int got = dds_take(reader, buf, &info, 1, 1);
    if (got > 0) {
      const Docking_ScenarioParams *s = buf[0];
      int rc = DOCK_OK;
      if (info.valid_data && dock_node_mine(n, s->docking_id)) {
        dock_error err;
        uint64_t h = dock_scenario_hash(s->ini);
        if (h != s->hash) {
          dock_node_log(n, "ScenarioParams: hash %016llx does not match its text (%016llx)", (unsigned long long)s->hash,
                        (unsigned long long)h);
          rc = DOCK_ERR_BAD_INPUT;
        } else if ((rc = dock_scenario_from_text(s->ini, "ScenarioParams", p, &err)) != DOCK_OK) {
          dock_node_log(n, "%s", err.msg);
        } else if (local != NULL && !dock_scenario_same_values(local, p)) {
          dock_node_log(n, "ScenarioParams %016llx from dock-gnc differs from this process's --scenario/--set",
                        (unsigned long long)h);
          rc = DOCK_ERR_BAD_PARAM;
        } else {
          *hash = h;
          dds_return_loan(reader, buf, got);
          return DOCK_OK;
        }
        dds_return_loan(reader, buf, got);
        return rc;
      }
      dds_return_loan(reader, buf, got);
      continue;
    }
    if (!warned && deadline_passed(t0, dock_node_match_warn_after(n))) {
      char who[256], bound[32];
      warned = true;
      (void)dock_node_describe_matches(reader, who, sizeof who);
      dock_node_log_at(n, DOCK_LOG_WARNING,
                       "warning: after %g s no ScenarioParams yet (expected from dock-gnc; matched writers: %s); still "
                       "waiting %s (dock-doctor --domain %d explains why)",
                       dock_node_match_warn_after(n), who, wait_bound(n, bound, sizeof bound), n->opt.domain);
    }
    if (deadline_passed(t0, n->opt.startup_timeout)) {
      dds_requested_incompatible_qos_status_t iq;
      if (dds_get_requested_incompatible_qos_status(reader, &iq) == DDS_RETCODE_OK && iq.total_count > 0)
        dock_node_log_at(n, DOCK_LOG_ERR,
                         "no ScenarioParams within %g s on domain %d: a writer appeared but its %s QoS does not match "
                         "(see the QoS mismatch above)",
                         n->opt.startup_timeout, n->opt.domain, dock_qos_policy_name(iq.last_policy_id));
      else
        dock_node_log_at(n, DOCK_LOG_ERR, "no ScenarioParams within %g s: dock-gnc never appeared on domain %d",
                         n->opt.startup_timeout, n->opt.domain);
      return DOCK_ERR_STATE;
    }
    /* Not the waitset: other readers' untaken samples would make it spin. */
    start_wait_pause(n, 20);
  }
}

/* The component(s) the table expects at the other end of an endpoint of ours. */
static const char *expected_peer(dds_entity_t e, bool is_reader)
{
  char tn[64];
  dock_node_topic_name(e, tn, sizeof tn);
  for (int i = 0; i < DOCK_T_COUNT; i++) {
    const dock_topic_info *t = dock_topic_info_of((dock_topic_id)i);
    if (strcmp(t->name, tn) == 0) return is_reader ? t->writers : t->readers;
  }
  return "?";
}

double dock_node_match_warn_after(const dock_node *n)
{
  double w = n->opt.startup_timeout / 2;
  return w > 5.0 || w <= 0 ? 5.0 : w;
}

int dock_node_read_health(dds_entity_t health_reader, Docking_ComponentHealth samples[DOCK_HEALTH_READ_MAX],
                          dds_sample_info_t info[DOCK_HEALTH_READ_MAX])
{
  /* Into our own samples (flat: no strings to free), not a loan: Cyclone 0.10.2 keeps one loan per
   * reader, sized by its largest read, and a later loaned read fills that many pointers into the
   * caller's smaller array (dds_read.c, m_loan_size): the executor takes this reader 8 at a time. */
  void *buf[DOCK_HEALTH_READ_MAX];
  memset(samples, 0, DOCK_HEALTH_READ_MAX * sizeof *samples);
  for (int i = 0; i < DOCK_HEALTH_READ_MAX; i++) buf[i] = &samples[i];
  return dds_read(health_reader, buf, info, DOCK_HEALTH_READ_MAX, DOCK_HEALTH_READ_MAX);
}

int dock_node_pull_health(dds_entity_t health_reader, uint32_t docking_id, dock_health_ledger *ledger)
{
  enum { BATCH = 16 };
  Docking_ComponentHealth samples[BATCH];
  dds_sample_info_t info[BATCH];
  void *buf[BATCH];
  int noted = 0, got;
  do {
    /* our own copies, not a loan (see dock_node_read_health) */
    memset(samples, 0, sizeof samples);
    for (int i = 0; i < BATCH; i++) buf[i] = &samples[i];
    if ((got = dds_take(health_reader, buf, info, BATCH, BATCH)) < 0) return got;
    for (int i = 0; i < got; i++)
      if (info[i].valid_data && samples[i].docking_id == docking_id &&
          dock_health_ledger_note(ledger, info[i].publication_handle, &samples[i]) == DOCK_OK)
        noted++;
  } while (got == BATCH);
  return noted;
}

/* One health sample at the start: who was heard from, and which peers are RUNNING; a FAILED one
 * ends the wait. @p say: its first judgement (said once; judged again quietly while the matches
 * grow). */
static int judge_start_health(dock_node *n, dds_entity_t health_reader, const Docking_ComponentHealth *h,
                              dds_instance_handle_t writer, bool say, bool judge, bool running[8], dock_heard *heard)
{
  if (!dock_node_mine(n, h->docking_id)) return DOCK_OK;
  dock_heard_note(heard, health_reader, writer);
  if (!judge || (int)h->component >= 8) return DOCK_OK;
  if (n->health_sender_ok != NULL && !n->health_sender_ok(n->health_ctx, h, writer, say)) return DOCK_OK;
  if (h->state == Docking_RUNNING) running[h->component] = true;
  if (h->state == Docking_FAILED) {
    dock_node_log_at(n, DOCK_LOG_ERR, "%s failed before the start: %s", dock_component_name(h->component), h->detail);
    return DOCK_ERR_STATE;
  }
  return DOCK_OK;
}

/* The start's reading of ComponentHealth, so that a sample judged before its sender's role
 * endpoint had matched is judged again once it has (a console matched by the plant's PlantTruth
 * writer before the recorder was: the recorder's RUNNING was refused once and never sent again).
 * With the node's ledger: the reader emptied into it, every entry judged; without: read, never
 * taken (the loop or the recorder takes them later). */
static int read_start_health(dock_node *n, dds_entity_t health_reader, bool judge, bool running[8], dock_heard *heard)
{
  int rc = DOCK_OK;
  dock_health_ledger *l = n->health_ledger;
  if (l != NULL) {
    if (dock_node_pull_health(health_reader, n->opt.docking_id, l) < 0) return DOCK_ERR_IO;
    for (size_t i = 0; i < l->n && rc == DOCK_OK; i++) {
      rc = judge_start_health(n, health_reader, &l->e[i].last, l->e[i].writer, l->e[i].fresh, judge, running, heard);
      if (judge) dock_health_ledger_judged(l, i);
    }
    return rc;
  }
  Docking_ComponentHealth samples[DOCK_HEALTH_READ_MAX];
  dds_sample_info_t info[DOCK_HEALTH_READ_MAX];
  int got = dock_node_read_health(health_reader, samples, info);
  for (int i = 0; i < got && rc == DOCK_OK; i++)
    if (info[i].valid_data)
      rc = judge_start_health(n, health_reader, &samples[i], info[i].publication_handle, info[i].sample_state == DDS_SST_NOT_READ,
                              judge, running, heard);
  return rc;
}

/* The first of @p ents that has no match yet (-1: none). */
static int first_unmatched(const dds_entity_t *ents, int n_ents, bool *is_reader)
{
  for (int i = 0; i < n_ents; i++)
    if (dock_node_match_count(ents[i], is_reader) < 1) return i;
  return -1;
}

/* Whether every writer matched with a RELIABLE VOLATILE reader of @p ents has been heard from
 * (dock_heard). One that stays unheard for the warning time (since @p *since_ns, its first sight)
 * publishes no health, which every role does (docs/roles.md): a stranger or a hostile peer must not
 * hold the start, so the start goes on without the proof, said once (@p *waived). */
static bool heard_enough(dock_node *n, const dds_entity_t *ents, int n_ents, const dock_heard *heard, int64_t *since_ns,
                         bool *waived)
{
  char who[96] = "", tn[64];
  int i = -1;
  for (int k = 0; k < n_ents && i < 0 && !*waived; k++)
    if (!dock_heard_vouches(heard, ents[k], who, sizeof who)) i = k;
  if (i < 0) {
    *since_ns = 0;
    return true;
  }
  if (*since_ns == 0) *since_ns = dock_now_ns();
  if (!deadline_passed(*since_ns, dock_node_match_warn_after(n))) return false;
  dock_node_log_at(n, DOCK_LOG_WARNING,
                   "warning: after %g s %s, the writer of %s, has sent no ComponentHealth here: starting "
                   "without knowing that it has matched our reader (what it writes before then is lost to us; every role "
                   "publishes its health, docs/roles.md)",
                   dock_node_match_warn_after(n), who, dock_node_topic_name(ents[i], tn, sizeof tn));
  *waived = true;
  return true;
}

int dock_node_wait_matched(dock_node *n, const dds_entity_t *ents, int n_ents, dds_entity_t health_reader,
                           const Docking_ComponentId *peers, int n_peers)
{
  int64_t t0 = dock_now_ns(), unheard_since_ns = 0;
  bool running[8] = {false};
  bool warned = false, waived = false;
  for (;;) {
    if (dock_node_stopping(n)) return DOCK_ERR_STATE;
    bool missing_is_reader = false;
    int missing = first_unmatched(ents, n_ents, &missing_is_reader);
    bool heard = true;
    /* health only once every endpoint is matched: a RUNNING sample counts only from a sender
     * already seen in its role (health_sender_ok) */
    if (health_reader > 0 && missing < 0) {
      dock_heard h = {.n = 0};
      if (read_start_health(n, health_reader, n_peers > 0, running, &h) != DOCK_OK) return DOCK_ERR_STATE;
      heard = heard_enough(n, ents, n_ents, &h, &unheard_since_ns, &waived);
    }
    int missing_peer = -1;
    for (int i = 0; i < n_peers && missing < 0 && heard && missing_peer < 0; i++)
      if (!running[peers[i]]) missing_peer = i;
    if (missing < 0 && heard && missing_peer < 0) {
      dock_node_log_matched(n, ents, n_ents);
      return DOCK_OK;
    }
    char tn[64], bound[32];
    const bool warn_now = !warned && deadline_passed(t0, dock_node_match_warn_after(n));
    if (warn_now && missing_peer >= 0) {
      warned = true;
      dock_node_log_at(n, DOCK_LOG_WARNING, "warning: after %g s %s has not reported RUNNING; still waiting %s",
                       dock_node_match_warn_after(n), dock_component_name(peers[missing_peer]),
                       wait_bound(n, bound, sizeof bound));
    } else if (warn_now && missing >= 0) {
      /* Once: the usual cause of silent non-communication is a peer that exists but does not
       * match (QoS, type, partition, security, domain): say so long before the timeout. */
      warned = true;
      dock_node_log_at(n, DOCK_LOG_WARNING,
                       "warning: after %g s the %s of %s has matched no %s (expected: %s); still waiting %s "
                       "(dock-doctor --domain %d explains why)",
                       dock_node_match_warn_after(n), missing_is_reader ? "reader" : "writer",
                       dock_node_topic_name(ents[missing], tn, sizeof tn), missing_is_reader ? "writer" : "reader",
                       expected_peer(ents[missing], missing_is_reader), wait_bound(n, bound, sizeof bound), n->opt.domain);
    }
    if (deadline_passed(t0, n->opt.startup_timeout)) {
      if (missing >= 0)
        dock_node_log_at(n, DOCK_LOG_ERR, "no %s of %s appeared within %g s on domain %d",
                         missing_is_reader ? "writer" : "reader", dock_node_topic_name(ents[missing], tn, sizeof tn),
                         n->opt.startup_timeout, n->opt.domain);
      else if (missing_peer >= 0)
        dock_node_log_at(n, DOCK_LOG_ERR, "%s never became ready within %g s on domain %d",
                         dock_component_name(peers[missing_peer]), n->opt.startup_timeout, n->opt.domain);
      else
        dock_node_log_at(n, DOCK_LOG_ERR, "the writers of our readers were not heard from within %g s on domain %d",
                         n->opt.startup_timeout, n->opt.domain);
      return DOCK_ERR_STATE;
    }
    start_wait_pause(n, 20);
  }
}
