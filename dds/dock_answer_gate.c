/* The answer gate (dock_answer_gate.h). */
#include "dock_answer_gate.h"

#include <string.h>

#include "dock_endpoints.h"

#define MAX_PEERS 16

bool dock_has_match_in(dds_entity_t e, bool e_is_reader, const dds_guid_t *participant)
{
  dds_instance_handle_t ih[MAX_PEERS];
  dds_return_t k = e_is_reader ? dds_get_matched_publications(e, ih, MAX_PEERS) : dds_get_matched_subscriptions(e, ih, MAX_PEERS);
  bool found = false;
  for (int i = 0; i < k && i < MAX_PEERS && !found; i++) {
    dds_builtintopic_endpoint_t *ep =
        e_is_reader ? dds_get_matched_publication_data(e, ih[i]) : dds_get_matched_subscription_data(e, ih[i]);
    if (ep == NULL) continue;
    found = memcmp(&ep->participant_key, participant, sizeof *participant) == 0;
    dds_builtintopic_free_endpoint(ep);
  }
  return found;
}

bool dock_sender_in_role(dds_entity_t rd, dds_instance_handle_t writer, dds_entity_t witness, bool witness_is_reader)
{
  dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(rd, writer);
  bool ok = ep != NULL && dock_has_match_in(witness, witness_is_reader, &ep->participant_key);
  if (ep) dds_builtintopic_free_endpoint(ep);
  return ok;
}

/* The participants of @p rd's matched writers, and those writers (@p wr, may be NULL); returns
 * how many. */
static int writer_participants(dds_entity_t rd, dds_guid_t *pp, dds_instance_handle_t *wr)
{
  dds_instance_handle_t ih[MAX_PEERS];
  dds_return_t k = dds_get_matched_publications(rd, ih, MAX_PEERS);
  int n = 0;
  for (int i = 0; i < k && i < MAX_PEERS; i++) {
    dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(rd, ih[i]);
    if (ep == NULL) continue;
    if (wr != NULL) wr[n] = ih[i];
    pp[n++] = ep->participant_key;
    dds_builtintopic_free_endpoint(ep);
  }
  return n;
}

/* Every match count that the gate depends on, folded into one number: any rematch changes it. */
static uint64_t match_counts(const dock_answer_gate *g)
{
  dds_subscription_matched_status_t s = {0};
  (void)dds_get_subscription_matched_status(g->pacer_rd, &s);
  uint64_t sig = ((uint64_t)s.total_count << 32) ^ (uint64_t)(uint32_t)s.current_count;
  for (int i = 0; i < g->n_answers; i++) {
    dds_publication_matched_status_t p = {0};
    (void)dds_get_publication_matched_status(g->answers[i], &p);
    sig = sig * 1000003u + (((uint64_t)p.total_count << 32) ^ (uint64_t)(uint32_t)p.current_count);
  }
  return sig;
}

/* Whether some pacer writer's participant hears every answer now. */
static bool compute_open(const dock_answer_gate *g)
{
  dds_guid_t pp[MAX_PEERS];
  int npp = writer_participants(g->pacer_rd, pp, NULL);
  /* no pacing writer matched: nothing is in flight to answer (or it is already in the cache) */
  bool open = npp == 0;
  for (int j = 0; j < npp && !open; j++) {
    bool all = true;
    for (int i = 0; i < g->n_answers && all; i++) all = dock_has_match_in(g->answers[i], false, &pp[j]);
    open = all;
  }
  return open;
}

int dock_answer_gate_init(dock_answer_gate *g, dds_entity_t pacer_rd, const dds_entity_t *outs, const bool *expected, int n)
{
  memset(g, 0, sizeof *g);
  g->pacer_rd = pacer_rd;
  dds_guid_t pp[MAX_PEERS];
  int npp = writer_participants(pacer_rd, pp, NULL);
  for (int i = 0; i < n && g->n_answers < DOCK_T_COUNT; i++) {
    if (outs[i] <= 0) continue;
    bool heard = expected != NULL && expected[i];
    for (int j = 0; j < npp && !heard; j++) heard = dock_has_match_in(outs[i], false, &pp[j]);
    if (heard) g->answers[g->n_answers++] = outs[i];
  }
  g->seen_matches = match_counts(g);
  g->open = g->n_answers == 0 || compute_open(g);
  return g->n_answers;
}

bool dock_answer_gate_open(dock_answer_gate *g)
{
  if (g->n_answers == 0) return true;
  uint64_t now = match_counts(g);
  if (now == g->seen_matches) return g->open;
  g->seen_matches = now;
  g->open = compute_open(g);
  return g->open;
}

/* ---- Who has been heard from (dock_answer_gate.h) ---- */

static bool heard_from(const dock_heard *h, const dds_guid_t *participant)
{
  for (int i = 0; i < h->n; i++)
    if (memcmp(&h->participant[i], participant, sizeof *participant) == 0) return true;
  return false;
}

void dock_heard_note(dock_heard *h, dds_entity_t rd, dds_instance_handle_t writer)
{
  dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(rd, writer);
  if (ep == NULL) return;
  if (!heard_from(h, &ep->participant_key) && h->n < (int)(sizeof h->participant / sizeof h->participant[0]))
    h->participant[h->n++] = ep->participant_key;
  dds_builtintopic_free_endpoint(ep);
}

bool dock_reader_loses_before_match(dds_entity_t rd)
{
  dds_subscription_matched_status_t st;
  if (dds_get_subscription_matched_status(rd, &st) != DDS_RETCODE_OK) return false; /* not a reader */
  dds_qos_t *q = dds_create_qos();
  dds_reliability_kind_t rel = DDS_RELIABILITY_BEST_EFFORT;
  dds_durability_kind_t dur = DDS_DURABILITY_TRANSIENT_LOCAL;
  bool ok = dds_get_qos(rd, q) == DDS_RETCODE_OK && dds_qget_reliability(q, &rel, NULL) && dds_qget_durability(q, &dur);
  dds_delete_qos(q);
  return ok && rel == DDS_RELIABILITY_RELIABLE && dur == DDS_DURABILITY_VOLATILE;
}

bool dock_heard_vouches(const dock_heard *h, dds_entity_t e, char *who, size_t len)
{
  if (!dock_reader_loses_before_match(e)) return true;
  dds_guid_t pp[MAX_PEERS];
  dds_instance_handle_t wr[MAX_PEERS];
  int n = writer_participants(e, pp, wr);
  for (int i = 0; i < n; i++)
    if (!heard_from(h, &pp[i])) {
      dock_node_writer_name(e, wr[i], who, len);
      return false;
    }
  return true;
}
