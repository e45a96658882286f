/* A node's readers and writers (dock_endpoints.h). */
#include "dock_endpoints.h"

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

/* ---- QoS events: reported, never silently ignored ----
 * Listeners run on Cyclone's threads; they only format one line to stderr (a single fprintf). */

typedef dock_qos_event_ctx qos_event_ctx;

const char *dock_qos_policy_name(dds_qos_policy_id_t id)
{
  switch (id) {
    case DDS_USERDATA_QOS_POLICY_ID: return "USER_DATA";
    case DDS_DURABILITY_QOS_POLICY_ID: return "DURABILITY";
    case DDS_PRESENTATION_QOS_POLICY_ID: return "PRESENTATION";
    case DDS_DEADLINE_QOS_POLICY_ID: return "DEADLINE";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID: return "LATENCY_BUDGET";
    case DDS_OWNERSHIP_QOS_POLICY_ID: return "OWNERSHIP";
    case DDS_OWNERSHIPSTRENGTH_QOS_POLICY_ID: return "OWNERSHIP_STRENGTH";
    case DDS_LIVELINESS_QOS_POLICY_ID: return "LIVELINESS";
    case DDS_TIMEBASEDFILTER_QOS_POLICY_ID: return "TIME_BASED_FILTER";
    case DDS_PARTITION_QOS_POLICY_ID: return "PARTITION";
    case DDS_RELIABILITY_QOS_POLICY_ID: return "RELIABILITY";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID: return "DESTINATION_ORDER";
    case DDS_HISTORY_QOS_POLICY_ID: return "HISTORY";
    case DDS_RESOURCELIMITS_QOS_POLICY_ID: return "RESOURCE_LIMITS";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: return "DATA_REPRESENTATION";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID: return "TYPE_CONSISTENCY_ENFORCEMENT";
    default: return "another policy";
  }
}

/* What this endpoint asks or offers for the policy: the QoS the one table builds. */
static void own_policy_text(dock_topic_id id, uint32_t docking_id, dds_qos_policy_id_t pol, char *buf, size_t len)
{
  dds_qos_t *q = dock_qos_create(id, docking_id);
  dds_reliability_kind_t rk;
  dds_durability_kind_t dk;
  dds_liveliness_kind_t lk;
  dds_duration_t d = 0;
  snprintf(buf, len, "the table's value (dds/dock_qos.c)");
  switch (pol) {
    case DDS_RELIABILITY_QOS_POLICY_ID:
      if (dds_qget_reliability(q, &rk, &d)) snprintf(buf, len, "%s", rk == DDS_RELIABILITY_RELIABLE ? "RELIABLE" : "BEST_EFFORT");
      break;
    case DDS_DURABILITY_QOS_POLICY_ID:
      if (dds_qget_durability(q, &dk))
        snprintf(buf, len, "%s",
                 dk == DDS_DURABILITY_VOLATILE          ? "VOLATILE"
                 : dk == DDS_DURABILITY_TRANSIENT_LOCAL ? "TRANSIENT_LOCAL"
                                                        : "TRANSIENT or PERSISTENT");
      break;
    case DDS_DEADLINE_QOS_POLICY_ID:
      if (dds_qget_deadline(q, &d)) {
        if (d == DDS_INFINITY)
          snprintf(buf, len, "infinite");
        else
          snprintf(buf, len, "%lld ms", (long long)(d / DDS_MSECS(1)));
      }
      break;
    case DDS_LIVELINESS_QOS_POLICY_ID:
      if (dds_qget_liveliness(q, &lk, &d)) {
        const char *k = lk == DDS_LIVELINESS_AUTOMATIC               ? "AUTOMATIC"
                        : lk == DDS_LIVELINESS_MANUAL_BY_PARTICIPANT ? "MANUAL_BY_PARTICIPANT"
                                                                     : "MANUAL_BY_TOPIC";
        if (d == DDS_INFINITY)
          snprintf(buf, len, "%s, infinite lease", k);
        else
          snprintf(buf, len, "%s, %lld ms lease", k, (long long)(d / DDS_MSECS(1)));
      }
      break;
    case DDS_PARTITION_QOS_POLICY_ID: {
      char **ps = NULL;
      uint32_t n_ps = 0;
      if (dds_qget_partition(q, &n_ps, &ps) && n_ps == 1) snprintf(buf, len, "partition %s", ps[0]);
      for (uint32_t i = 0; i < n_ps; i++) dds_free(ps[i]);
      dds_free(ps);
      break;
    }
    case DDS_OWNERSHIP_QOS_POLICY_ID: snprintf(buf, len, "SHARED"); break;
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: snprintf(buf, len, "XCDR1 (@final)"); break;
    default: break;
  }
  dds_delete_qos(q);
}

/* "offers less RELIABILITY than it requests (RELIABLE)", or the policy's own wording. */
static void mismatch_clause(const qos_event_ctx *c, dds_qos_policy_id_t pol, char *buf, size_t len)
{
  const dock_topic_info *t = dock_topic_info_of(c->id);
  char own[64];
  own_policy_text(c->id, c->n->opt.docking_id, pol, own, sizeof own);
  if (pol == DDS_PARTITION_QOS_POLICY_ID)
    snprintf(buf, len,
             "a %s in another partition (this one is in %s): another docking on this domain, or a "
             "misconfigured peer",
             c->is_reader ? "writer" : "reader", own);
  else if (pol == DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID || pol == DDS_DATA_REPRESENTATION_QOS_POLICY_ID)
    snprintf(buf, len, "a %s of another type or data representation (this one: %s, XCDR1)", c->is_reader ? "writer" : "reader",
             t->type_name);
  else if (c->is_reader)
    snprintf(buf, len, "a writer that offers less %s than it requests (%s)", dock_qos_policy_name(pol), own);
  else
    snprintf(buf, len, "a reader that requests more %s than it offers (it offers %s)", dock_qos_policy_name(pol), own);
}

/* Another docking on the domain is in another partition by design: say so once per node, not at
 * every endpoint it meets (an operator must tell noise from a fault). */
static bool partition_said(qos_event_ctx *c, dds_qos_policy_id_t pol)
{
  if (pol != DDS_PARTITION_QOS_POLICY_ID) return false;
  bool said = c->n->partition_said;
  c->n->partition_said = true;
  return said;
}

static void on_requested_incompatible(dds_entity_t rd, const dds_requested_incompatible_qos_status_t st, void *arg)
{
  (void)rd;
  qos_event_ctx *c = arg;
  if (partition_said(c, st.last_policy_id)) return;
  const dock_topic_info *t = dock_topic_info_of(c->id);
  char why[192];
  mismatch_clause(c, st.last_policy_id, why, sizeof why);
  dock_node_log_at(c->n, DOCK_LOG_WARNING,
                   "QoS mismatch: the reader of %s ignores %s; %u such writer%s so far (expected writer: %s; see dock-doctor)",
                   t->name, why, (unsigned)st.total_count, st.total_count == 1 ? "" : "s", t->writers);
}

static void on_offered_incompatible(dds_entity_t wr, const dds_offered_incompatible_qos_status_t st, void *arg)
{
  (void)wr;
  qos_event_ctx *c = arg;
  if (partition_said(c, st.last_policy_id)) return;
  const dock_topic_info *t = dock_topic_info_of(c->id);
  char why[192];
  mismatch_clause(c, st.last_policy_id, why, sizeof why);
  dock_node_log_at(c->n, DOCK_LOG_WARNING,
                   "QoS mismatch: the writer of %s does not serve %s; %u such reader%s so far (expected readers: %s; "
                   "see dock-doctor)",
                   t->name, why, (unsigned)st.total_count, st.total_count == 1 ? "" : "s", t->readers);
}

/* The first miss, then the 10th, 100th, ...: a stalled loop is reported, a long stall does not flood. */
#define LOCKSTEP_DEADLINE_SAID 10 /* [-] misses in a row before lockstep says one */

static bool log_this_count(qos_event_ctx *c, uint32_t total)
{
  if (total == 0) return false;
  if (c->logged_deadline == 0 || (uint32_t)c->logged_deadline * 10 <= total) {
    c->logged_deadline = (int)total;
    return true;
  }
  return false;
}

static void on_requested_deadline_missed(dds_entity_t rd, const dds_requested_deadline_missed_status_t st, void *arg)
{
  (void)rd;
  qos_event_ctx *c = arg;
  const dock_topic_info *t = dock_topic_info_of(c->id);
  /* in lockstep a missed deadline is no fault (the plant waits for every answer, and a slow machine
   * stretches steps past it): said only for a stall, ten deadlines in a row without a sample (a
   * stopped process), never for late samples that keep coming (a sanitized build's run) */
  int64_t now = dock_now_ns(), period_ns = (int64_t)c->n->opt.deadline_ms * 1000000;
  c->miss_run = c->last_miss_ns != 0 && now - c->last_miss_ns <= period_ns * 3 / 2 ? c->miss_run + 1 : 1;
  c->last_miss_ns = now;
  if (c->n->opt.time_mode == DOCK_TIME_LOCKSTEP && c->miss_run < LOCKSTEP_DEADLINE_SAID) return;
  if (log_this_count(c, st.total_count))
    dock_node_log_at(c->n, DOCK_LOG_NOTICE, "deadline missed: no %s sample from %s within %d ms (%u miss%s so far)", t->name,
                     t->writers, c->n->opt.deadline_ms, (unsigned)st.total_count, st.total_count == 1 ? "" : "es");
}

static dds_listener_t *qos_event_listener(dock_node *n, dock_topic_id id, bool is_reader)
{
  if (n->n_qos_ctx >= DOCK_NODE_MAX_ENDPOINTS) return NULL;
  qos_event_ctx *c = &n->qos_ctx[n->n_qos_ctx++];
  *c = (qos_event_ctx){.n = n, .id = id, .is_reader = is_reader};
  dds_listener_t *l = dds_create_listener(c);
  if (is_reader) {
    dds_lset_requested_incompatible_qos(l, on_requested_incompatible);
    /* Readers only: a writer's offered deadline always "misses" once the run is over and it
     * has nothing left to say; a reader that stops hearing its writer is the real symptom. */
    /* In lockstep the plant paces the loop: its readers fall silent whenever it stops asking
     * (at the end, while it waits for acknowledgements), and a component that stops answering
     * is named by its step timeout. Every other reader, and the plant in real time, reports. */
    bool pacer = n->component == Docking_PLANT && n->opt.time_mode == DOCK_TIME_LOCKSTEP;
    if (dock_topic_info_of(id)->deadline_ms > 0 && !pacer) dds_lset_requested_deadline_missed(l, on_requested_deadline_missed);
  } else {
    dds_lset_offered_incompatible_qos(l, on_offered_incompatible);
  }
  return l;
}

/* Runs in Cyclone's receive thread (and on our own writes): no lock, no log, two relaxed stores. */
static bool docking_filter_accepts(const void *sample, void *arg)
{
  dock_docking_filter *f = arg;
  uint32_t docking_id;
  memcpy(&docking_id, sample, sizeof docking_id); /* every type's first member: @key uint32 docking_id */
  if (docking_id == f->docking_id) return true;
  __atomic_fetch_add(&f->foreign, 1, __ATOMIC_RELAXED);
  __atomic_store_n(&f->last_foreign_id, docking_id, __ATOMIC_RELAXED);
  return false;
}

uint64_t dock_node_foreign_samples(const dock_node *n, dock_topic_id id, uint32_t *last_id)
{
  const dock_docking_filter *f = &n->filters[id];
  if (last_id) *last_id = __atomic_load_n(&f->last_foreign_id, __ATOMIC_RELAXED);
  return __atomic_load_n(&f->foreign, __ATOMIC_RELAXED);
}

static dds_entity_t topic_of(dock_node *n, dock_topic_id id)
{
  if (n->topics[id] <= 0) {
    const dock_topic_info *t = dock_topic_info_of(id);
    n->topics[id] = dds_create_topic(n->participant, t->desc, t->name, NULL, NULL);
    if (n->topics[id] < 0) {
      dock_node_log(n, "cannot create topic %s: %s", t->name, dds_strretcode(n->topics[id]));
      return n->topics[id];
    }
    dock_docking_filter *f = &n->filters[id];
    f->docking_id = n->opt.docking_id;
    f->foreign = 0;
    f->last_foreign_id = 0;
    struct dds_topic_filter filter = {.mode = DDS_TOPIC_FILTER_SAMPLE_ARG, .f = {.sample_arg = docking_filter_accepts}, .arg = f};
    dds_return_t rc = dds_set_topic_filter_extended(n->topics[id], &filter);
    if (rc != DDS_RETCODE_OK) {
      dock_node_log(n, "cannot set the docking filter of topic %s: %s", t->name, dds_strretcode(rc));
      return rc;
    }
  }
  return n->topics[id];
}

typedef enum reader_kind {
  READER_DATA,       /* the table's QoS, in the waitset for data */
  READER_UNATTACHED, /* the table's QoS, read by polling */
  READER_KEEP_ALL,   /* the table's QoS but KEEP_ALL, in the waitset (the recorder's) */
  READER_LIVELINESS  /* BEST_EFFORT, VOLATILE, no listener, not in the waitset: only its writers' liveliness */
} reader_kind;

static dds_entity_t create_reader(dock_node *n, dock_topic_id id, reader_kind kind)
{
  dds_entity_t tp = topic_of(n, id);
  if (tp < 0) return tp;
  dds_qos_t *q = dock_qos_create(id, n->opt.docking_id);
  dock_qos_set_timing(q, id, n->opt.lease_ms, n->opt.deadline_ms);
  dds_qset_userdata(q, n->name, strlen(n->name));
  if (kind == READER_LIVELINESS) {
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  }
  if (kind == READER_KEEP_ALL) dds_qset_history(q, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  dds_listener_t *l = kind == READER_LIVELINESS ? NULL : qos_event_listener(n, id, true);
  dds_entity_t rd = dds_create_reader(n->participant, tp, q, l);
  if (l) dds_delete_listener(l);
  dds_delete_qos(q);
  if (rd < 0) {
    dock_node_log(n, "cannot create a reader of %s: %s", dock_topic_info_of(id)->name, dds_strretcode(rd));
    return rd;
  }
  if (kind == READER_DATA || kind == READER_KEEP_ALL) {
    dds_entity_t cond = dds_create_readcondition(rd, DDS_ANY_STATE);
    dds_waitset_attach(n->waitset, cond, rd);
  }
  return rd;
}

dds_entity_t dock_node_reader(dock_node *n, dock_topic_id id) { return create_reader(n, id, READER_DATA); }

dds_entity_t dock_node_reader_unattached(dock_node *n, dock_topic_id id) { return create_reader(n, id, READER_UNATTACHED); }

dds_entity_t dock_node_reader_liveliness(dock_node *n, dock_topic_id id) { return create_reader(n, id, READER_LIVELINESS); }

dds_entity_t dock_node_reader_keep_all(dock_node *n, dock_topic_id id) { return create_reader(n, id, READER_KEEP_ALL); }

dds_entity_t dock_node_writer(dock_node *n, dock_topic_id id)
{
  dds_entity_t tp = topic_of(n, id);
  if (tp < 0) return tp;
  dds_qos_t *q = dock_qos_create(id, n->opt.docking_id);
  dock_qos_set_timing(q, id, n->opt.lease_ms, n->opt.deadline_ms);
  /* A clean end disposes the instance explicitly; a vanished writer only unregisters it,
   * so readers can tell "run over" from "writer gone". */
  dds_qset_writer_data_lifecycle(q, false);
  dds_qset_userdata(q, n->name, strlen(n->name));
  dds_listener_t *l = qos_event_listener(n, id, false);
  dds_entity_t wr = dds_create_writer(n->participant, tp, q, l);
  if (l) dds_delete_listener(l);
  dds_delete_qos(q);
  if (wr < 0)
    dock_node_log(n, "cannot create a writer of %s: %s", dock_topic_info_of(id)->name, dds_strretcode(wr));
  else if (dock_topic_info_of(id)->lease_manual && n->n_manual_writers < DOCK_T_COUNT)
    n->manual_writers[n->n_manual_writers++] = wr;
  return wr;
}

void dock_node_wait(dock_node *n, dds_duration_t timeout)
{
  if (timeout < 0) timeout = 0;
  (void)dds_waitset_wait(n->waitset, NULL, 0, timeout);
}

int dock_node_match_count(dds_entity_t e, bool *is_reader)
{
  dds_subscription_matched_status_t rs;
  dds_publication_matched_status_t ws;
  if (dds_get_subscription_matched_status(e, &rs) == DDS_RETCODE_OK) {
    *is_reader = true;
    return (int)rs.current_count;
  }
  if (dds_get_publication_matched_status(e, &ws) == DDS_RETCODE_OK) {
    *is_reader = false;
    return (int)ws.current_count;
  }
  return -1;
}

const char *dock_node_topic_name(dds_entity_t e, char *buf, size_t len)
{
  dds_entity_t tp = dds_get_topic(e);
  if (tp < 0 || dds_get_name(tp, buf, len) < 0) snprintf(buf, len, "?");
  return buf;
}

/* The peer's name: the user data every node puts on its endpoints, else its GUID prefix. */
static void peer_name(const dds_builtintopic_endpoint_t *ep, char *buf, size_t len)
{
  void *ud = NULL;
  size_t sz = 0;
  if (ep->qos && dds_qget_userdata(ep->qos, &ud, &sz) && sz > 0 && sz < 64) {
    snprintf(buf, len, "%.*s", (int)sz, (const char *)ud);
  } else {
    const unsigned char *g = ep->participant_key.v;
    snprintf(buf, len, "participant %02x%02x%02x%02x:%02x%02x%02x%02x", g[0], g[1], g[2], g[3], g[4], g[5], g[6], g[7]);
  }
  dds_free(ud);
}

void dock_node_writer_name(dds_entity_t rd, dds_instance_handle_t wr, char *buf, size_t len)
{
  dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(rd, wr);
  if (ep == NULL) {
    snprintf(buf, len, "a writer no longer matched");
    return;
  }
  peer_name(ep, buf, len);
  dds_builtintopic_free_endpoint(ep);
}

int dock_node_describe_matches(dds_entity_t e, char *buf, size_t len)
{
  dds_instance_handle_t ih[16];
  bool is_reader = false;
  if (dock_node_match_count(e, &is_reader) < 0) {
    snprintf(buf, len, "?");
    return -1;
  }
  dds_return_t k = is_reader ? dds_get_matched_publications(e, ih, 16) : dds_get_matched_subscriptions(e, ih, 16);
  if (k < 0) k = 0;
  if (k > 16) k = 16;
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; i < k; i++) {
    dds_builtintopic_endpoint_t *ep =
        is_reader ? dds_get_matched_publication_data(e, ih[i]) : dds_get_matched_subscription_data(e, ih[i]);
    char nm[80];
    if (ep) {
      peer_name(ep, nm, sizeof nm);
      dds_builtintopic_free_endpoint(ep);
    } else {
      snprintf(nm, sizeof nm, "(gone)");
    }
    int w = snprintf(buf + used, len - used, "%s%s", i ? ", " : "", nm);
    if (w < 0 || (size_t)w >= len - used) break;
    used += (size_t)w;
  }
  if (k == 0) snprintf(buf, len, "nobody");
  return (int)k;
}

void dock_node_log_matched(const dock_node *n, const dds_entity_t *ents, int n_ents)
{
  for (int i = 0; i < n_ents; i++) {
    bool is_reader = false;
    if (dock_node_match_count(ents[i], &is_reader) < 0) continue;
    char tn[64], who[512];
    int k = dock_node_describe_matches(ents[i], who, sizeof who);
    dock_node_log(n, "matched: %s %s <-> %d %s%s: %s", dock_node_topic_name(ents[i], tn, sizeof tn),
                  is_reader ? "reader" : "writer", k, is_reader ? "writer" : "reader", k == 1 ? "" : "s", who);
  }
}
