/* dock-doctor's rules: the request/offered (RxO) matching of DDS 1.4 section 2.2.3 for the
 * policies the stack sets, the type name and the partition, each explained in one sentence;
 * and the conformance document generated from the one QoS table. */
#include "dock_doctor.h"

#include <inttypes.h>
#include <string.h>

#include <dds/ddsc/dds_opcodes.h>

void doctor_qos_from(doctor_qos *d, const dds_qos_t *q, bool is_writer)
{
  memset(d, 0, sizeof *d);
  d->reliability = is_writer ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT;
  d->durability = DDS_DURABILITY_VOLATILE;
  d->history = DDS_HISTORY_KEEP_LAST;
  d->depth = 1;
  d->deadline = DDS_INFINITY;
  d->liveliness = DDS_LIVELINESS_AUTOMATIC;
  d->lease = DDS_INFINITY;
  d->ownership = DDS_OWNERSHIP_SHARED;
  d->dest_order = DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP;
  d->n_repr = 1;
  d->repr[0] = DDS_DATA_REPRESENTATION_XCDR1;
  if (q == NULL) return;
  dds_duration_t mb;
  (void)dds_qget_reliability(q, &d->reliability, &mb);
  (void)dds_qget_durability(q, &d->durability);
  (void)dds_qget_history(q, &d->history, &d->depth);
  (void)dds_qget_deadline(q, &d->deadline);
  (void)dds_qget_liveliness(q, &d->liveliness, &d->lease);
  (void)dds_qget_ownership(q, &d->ownership);
  (void)dds_qget_destination_order(q, &d->dest_order);
  if (!dds_qget_partition(q, &d->n_partitions, &d->partitions)) {
    d->n_partitions = 0;
    d->partitions = NULL;
  }
  uint32_t n = 0;
  dds_data_representation_id_t *v = NULL;
  if (dds_qget_data_representation(q, &n, &v) && n > 0) {
    d->n_repr = n > 4 ? 4 : n;
    for (uint32_t i = 0; i < d->n_repr; i++) d->repr[i] = v[i];
  }
  dds_free(v);
}

void doctor_qos_fini(doctor_qos *d)
{
  for (uint32_t i = 0; i < d->n_partitions; i++) dds_free(d->partitions[i]);
  dds_free(d->partitions);
  d->partitions = NULL;
  d->n_partitions = 0;
}

static const char *rel_name(dds_reliability_kind_t k) { return k == DDS_RELIABILITY_RELIABLE ? "RELIABLE" : "BEST_EFFORT"; }

static const char *dur_name(dds_durability_kind_t k)
{
  switch (k) {
    case DDS_DURABILITY_VOLATILE: return "VOLATILE";
    case DDS_DURABILITY_TRANSIENT_LOCAL: return "TRANSIENT_LOCAL";
    case DDS_DURABILITY_TRANSIENT: return "TRANSIENT";
    case DDS_DURABILITY_PERSISTENT: return "PERSISTENT";
  }
  return "?";
}

static const char *live_name(dds_liveliness_kind_t k)
{
  switch (k) {
    case DDS_LIVELINESS_AUTOMATIC: return "AUTOMATIC";
    case DDS_LIVELINESS_MANUAL_BY_PARTICIPANT: return "MANUAL_BY_PARTICIPANT";
    case DDS_LIVELINESS_MANUAL_BY_TOPIC: return "MANUAL_BY_TOPIC";
  }
  return "?";
}

static const char *repr_name(dds_data_representation_id_t r)
{
  return r == DDS_DATA_REPRESENTATION_XCDR1 ? "XCDR1" : r == DDS_DATA_REPRESENTATION_XCDR2 ? "XCDR2" : "XML";
}

static void dur_text(dds_duration_t d, char *buf, size_t len)
{
  if (d == DDS_INFINITY)
    snprintf(buf, len, "infinite");
  else if (d % DDS_MSECS(1) == 0)
    snprintf(buf, len, "%" PRId64 " ms", d / DDS_MSECS(1));
  else
    snprintf(buf, len, "%g ms", (double)d / 1e6);
}

void doctor_qos_text(const doctor_qos *d, bool with_history, char *buf, size_t len)
{
  char dl[32], ls[32], hist[32] = "";
  dur_text(d->deadline, dl, sizeof dl);
  dur_text(d->lease, ls, sizeof ls);
  if (with_history) {
    if (d->history == DDS_HISTORY_KEEP_ALL)
      snprintf(hist, sizeof hist, " KEEP_ALL");
    else
      snprintf(hist, sizeof hist, " KEEP_LAST %d", (int)d->depth);
  }
  snprintf(buf, len, "%s %s%s, deadline %s, liveliness %s %s", rel_name(d->reliability), dur_name(d->durability), hist, dl,
           live_name(d->liveliness), ls);
}

static void partitions_text(const doctor_qos *d, char *buf, size_t len)
{
  if (d->n_partitions == 0 || (d->n_partitions == 1 && d->partitions[0][0] == '\0')) {
    snprintf(buf, len, "the default partition");
    return;
  }
  size_t used = 0;
  buf[0] = '\0';
  for (uint32_t i = 0; i < d->n_partitions; i++) {
    int w = snprintf(buf + used, len - used, "%s\"%s\"", i ? ", " : "partition ", d->partitions[i]);
    if (w < 0 || (size_t)w >= len - used) break;
    used += (size_t)w;
  }
}

/* Partitions match when they share a name (no wildcards here: the stack uses none). */
static bool partitions_meet(const doctor_qos *a, const doctor_qos *b)
{
  const char *def[1] = {""};
  char **pa = a->n_partitions ? a->partitions : (char **)def;
  char **pb = b->n_partitions ? b->partitions : (char **)def;
  uint32_t na = a->n_partitions ? a->n_partitions : 1, nb = b->n_partitions ? b->n_partitions : 1;
  for (uint32_t i = 0; i < na; i++)
    for (uint32_t j = 0; j < nb; j++)
      if (strcmp(pa[i], pb[j]) == 0) return true;
  return false;
}

bool doctor_explain_match(const char *w_name, const char *w_type, const doctor_qos *w, const char *r_name, const char *r_type,
                          const doctor_qos *r, char *why, size_t len)
{
  char a[64], b[64];
  why[0] = '\0';
  if (strcmp(w_type, r_type) != 0) {
    snprintf(why, len, "type name: the writer (%s) has type %s and the reader (%s) %s; endpoints match only on equal type names",
             w_name, w_type, r_name, r_type);
    return false;
  }
  if (!partitions_meet(w, r)) {
    partitions_text(w, a, sizeof a);
    partitions_text(r, b, sizeof b);
    snprintf(why, len, "PARTITION: the writer (%s) is in %s and the reader (%s) in %s; they share none", w_name, a, r_name, b);
    return false;
  }
  if (r->reliability == DDS_RELIABILITY_RELIABLE && w->reliability != DDS_RELIABILITY_RELIABLE) {
    snprintf(why, len, "RELIABILITY: the reader (%s) requests RELIABLE but the writer (%s) offers only BEST_EFFORT", r_name,
             w_name);
    return false;
  }
  if (w->durability < r->durability) {
    snprintf(why, len, "DURABILITY: the reader (%s) requests %s but the writer (%s) offers only %s", r_name,
             dur_name(r->durability), w_name, dur_name(w->durability));
    return false;
  }
  if (w->deadline > r->deadline) {
    dur_text(r->deadline, a, sizeof a);
    dur_text(w->deadline, b, sizeof b);
    snprintf(why, len, "DEADLINE: the reader (%s) requests a sample every %s but the writer (%s) promises only every %s", r_name,
             a, w_name, b);
    return false;
  }
  if (w->liveliness < r->liveliness) {
    snprintf(why, len, "LIVELINESS: the reader (%s) requests %s but the writer (%s) offers %s", r_name, live_name(r->liveliness),
             w_name, live_name(w->liveliness));
    return false;
  }
  if (w->lease > r->lease) {
    dur_text(r->lease, a, sizeof a);
    dur_text(w->lease, b, sizeof b);
    snprintf(why, len, "LIVELINESS: the reader (%s) requests a lease of at most %s but the writer (%s) offers %s", r_name, a,
             w_name, b);
    return false;
  }
  if (w->ownership != r->ownership) {
    snprintf(why, len, "OWNERSHIP: the writer (%s) is %s and the reader (%s) %s; they must be equal", w_name,
             w->ownership == DDS_OWNERSHIP_SHARED ? "SHARED" : "EXCLUSIVE", r_name,
             r->ownership == DDS_OWNERSHIP_SHARED ? "SHARED" : "EXCLUSIVE");
    return false;
  }
  if (w->dest_order < r->dest_order) {
    snprintf(why, len,
             "DESTINATION_ORDER: the reader (%s) requests BY_SOURCE_TIMESTAMP but the writer (%s) offers "
             "BY_RECEPTION_TIMESTAMP",
             r_name, w_name);
    return false;
  }
  bool repr_ok = false;
  for (uint32_t i = 0; i < r->n_repr; i++)
    if (r->repr[i] == w->repr[0]) repr_ok = true;
  if (!repr_ok) {
    snprintf(why, len, "DATA_REPRESENTATION: the writer (%s) writes %s, which the reader (%s) does not accept (it takes %s)",
             w_name, repr_name(w->repr[0]), r_name, repr_name(r->repr[0]));
    return false;
  }
  return true;
}

bool doctor_check_documented(dock_topic_id id, const doctor_qos *d, bool is_writer, char *why, size_t len)
{
  /* what the table documents is what dock_qos_create builds from it */
  dds_qos_t *q = dock_qos_create(id, 1); /* the table, whatever the docking */
  doctor_qos e;
  doctor_qos_from(&e, q, is_writer);
  dds_delete_qos(q);
  const char *role = is_writer ? "offers" : "requests";
  char a[32], b[32];
  why[0] = '\0';
  if (d->reliability != e.reliability)
    snprintf(why, len, "%s RELIABILITY %s; the table (docs/dds-topics.md) says %s", role, rel_name(d->reliability),
             rel_name(e.reliability));
  else if (d->durability != e.durability)
    snprintf(why, len, "%s DURABILITY %s; the table says %s", role, dur_name(d->durability), dur_name(e.durability));
  else if (d->deadline != e.deadline) {
    dur_text(d->deadline, a, sizeof a);
    dur_text(e.deadline, b, sizeof b);
    snprintf(why, len, "%s DEADLINE %s; the table says %s", role, a, b);
  } else if (d->liveliness != e.liveliness || d->lease != e.lease) {
    dur_text(d->lease, a, sizeof a);
    dur_text(e.lease, b, sizeof b);
    snprintf(why, len, "%s LIVELINESS %s %s; the table says %s %s", role, live_name(d->liveliness), a, live_name(e.liveliness),
             b);
  } else if (is_writer && (d->history != e.history || (e.history == DDS_HISTORY_KEEP_LAST && d->depth != e.depth))) {
    /* History is not matched between endpoints, but a writer's history is what a late joiner
     * gets and what a slow reader may lose: it is part of the contract. */
    if (e.history == DDS_HISTORY_KEEP_ALL)
      snprintf(a, sizeof a, "KEEP_ALL");
    else
      snprintf(a, sizeof a, "KEEP_LAST %d", (int)e.depth);
    if (d->history == DDS_HISTORY_KEEP_ALL)
      snprintf(b, sizeof b, "KEEP_ALL");
    else
      snprintf(b, sizeof b, "KEEP_LAST %d", (int)d->depth);
    snprintf(why, len, "keeps HISTORY %s; the table says %s", b, a);
  }
  doctor_qos_fini(&e);
  return why[0] == '\0';
}

static const char *const all_components[] = {"dock-gnc", "dock-impedance", "dock-latch-monitor", "dock-plant", "dock-recorder"};
#define N_COMPONENTS 5

int doctor_components_in(const char *cell, const char *exclude, const char **out, int max)
{
  int n = 0;
  bool everyone = strcmp(cell, "all") == 0 || strcmp(cell, "every process") == 0;
  for (int i = 0; i < N_COMPONENTS && n < max; i++) {
    const char *c = all_components[i];
    if (exclude && strcmp(c, exclude) == 0) continue;
    bool named = everyone;
    /* a cell names components separated by ", ", each possibly followed by a remark */
    for (const char *p = strstr(cell, c); p && !named; p = strstr(p + 1, c)) {
      char after = p[strlen(c)];
      bool starts = p == cell || p[-1] == ' ' || p[-1] == ',';
      if (starts && (after == '\0' || after == ',' || after == ' ')) named = true;
    }
    if (named) out[n++] = c;
  }
  return n;
}

const char *doctor_extensibility(const dds_topic_descriptor_t *d)
{
  uint32_t op = d->m_ops[0] & 0xff000000u;
  if (op == DDS_OP_DLC) return "appendable";
  if (op == DDS_OP_PLC) return "mutable";
  return "final";
}

void doctor_keys_text(const dds_topic_descriptor_t *d, char *buf, size_t len)
{
  size_t used = 0;
  buf[0] = '\0';
  for (uint32_t i = 0; i < d->m_nkeys; i++) {
    int w = snprintf(buf + used, len - used, "%s%s", i ? ", " : "", d->m_keys[i].m_name);
    if (w < 0 || (size_t)w >= len - used) break;
    used += (size_t)w;
  }
  if (d->m_nkeys == 0) snprintf(buf, len, "(none)");
}

void doctor_write_conformance_markdown(FILE *out)
{
  fprintf(out, "| topic | type | keys | extensibility | reliability | durability | history | deadline | liveliness | "
               "written by | read by |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int i = 0; i < DOCK_T_COUNT; i++) {
    const dock_topic_info *t = dock_topic_info_of((dock_topic_id)i);
    dds_qos_t *q = dock_qos_create((dock_topic_id)i, 1);
    doctor_qos d;
    doctor_qos_from(&d, q, true);
    dds_delete_qos(q);
    char keys[128], hist[32], dl[32], ls[32];
    doctor_keys_text(t->desc, keys, sizeof keys);
    if (d.history == DDS_HISTORY_KEEP_ALL)
      snprintf(hist, sizeof hist, "KEEP_ALL");
    else
      snprintf(hist, sizeof hist, "KEEP_LAST %d", (int)d.depth);
    dur_text(d.deadline, dl, sizeof dl);
    dur_text(d.lease, ls, sizeof ls);
    fprintf(out, "| `%s` | `%s` | `%s` | %s | %s | %s | %s | %s | %s, %s | %s | %s |\n", t->name, t->type_name, keys,
            doctor_extensibility(t->desc), rel_name(d.reliability), dur_name(d.durability), hist, dl, live_name(d.liveliness), ls,
            t->writers, t->readers);
    doctor_qos_fini(&d);
  }
}
