/* recording.h5's tables (h5_record.h): their types are built from the generated IDL field table,
 * so a field added to the IDL is recorded, with its unit, without a line changed here. */
#include "h5_record.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5_hl.h>

#include "dock_version.h"
#include "h5_types.h"


static const char *const rx_names[] = {"src_ns", "rx_ns", "rx_mono_ns", "writer_guid", "refused"};
static const char *const rx_units[] = {"ns", "ns", "ns", "-", "-"};
static const char *const rx_docs[] = {"source timestamp (the writer's CLOCK_REALTIME)", "CLOCK_REALTIME when taken here",
                                      "CLOCK_MONOTONIC when taken here", "GUID of the writer",
                                      "1: the topic's sample check refused it"};


/* The memory type of a row: h5_rx's columns, then the sample at @p head. */
static hid_t row_type(const dock_idl_struct *st, size_t head, size_t row_size)
{
  hid_t ct = H5Tcreate(H5T_COMPOUND, row_size);
  hid_t guid = H5Tcopy(H5T_C_S1);
  H5Tset_size(guid, sizeof((h5_rx *)0)->writer_guid);
  bool ok = H5Tinsert(ct, "src_ns", offsetof(h5_rx, src_ns), H5T_NATIVE_INT64) >= 0 &&
            H5Tinsert(ct, "rx_ns", offsetof(h5_rx, rx_ns), H5T_NATIVE_INT64) >= 0 &&
            H5Tinsert(ct, "rx_mono_ns", offsetof(h5_rx, rx_mono_ns), H5T_NATIVE_INT64) >= 0 &&
            H5Tinsert(ct, "writer_guid", offsetof(h5_rx, writer_guid), guid) >= 0 &&
            H5Tinsert(ct, "refused", offsetof(h5_rx, refused), H5T_NATIVE_UINT8) >= 0 &&
            h5_types_insert_fields(ct, st, head) >= 0;
  H5Tclose(guid);
  if (!ok) {
    H5Tclose(ct);
    return -1;
  }
  return ct;
}

/* The topic's row of the QoS table, in the words of docs/dds-topics.md. */
static void qos_text(const dock_topic_info *q, char *buf, size_t len)
{
  char hist[32];
  if (q->history_depth > 0)
    snprintf(hist, sizeof hist, "KEEP_LAST %d", q->history_depth);
  else
    snprintf(hist, sizeof hist, "KEEP_ALL");
  snprintf(buf, len, "%s, %s, writer history %s, deadline %d ms, lease %d ms (%s; 0: infinite); written by %s; read by %s",
           q->reliable ? "RELIABLE" : "BEST_EFFORT", q->transient_local ? "TRANSIENT_LOCAL" : "VOLATILE", hist, q->deadline_ms,
           q->lease_ms, q->lease_manual ? "MANUAL_BY_TOPIC" : "AUTOMATIC", q->writers, q->readers);
}

static int table_init(h5_table *t, dock_topic_id id, dock_error *err)
{
  const dock_topic_info *q = dock_topic_info_of(id);
  t->st = dock_idl_struct_of(q->type_name);
  if (t->st == NULL) return dock_fail(err, DOCK_ERR_STATE, "recording.h5: no field table for %s", q->type_name);
  t->head = (sizeof(h5_rx) + 7) / 8 * 8;
  t->row_size = h5_types_seq_area(t->st, t->head, t->st->n_fields);
  t->mtype = row_type(t->st, t->head, t->row_size);
  t->cap = H5_RECORD_CHUNK_ROWS;
  t->rows = calloc((size_t)t->cap, t->row_size);
  t->last_step = -1;
  t->skip_replayed = id != DOCK_T_COMPONENT_HEALTH && id != DOCK_T_FAULT_REPORT;
  for (int i = 0; i < t->st->n_fields; i++)
    if (strcmp(t->st->fields[i].name, "step") == 0) t->step_off = t->head + t->st->fields[i].offset;
  if (t->mtype < 0 || t->rows == NULL || t->step_off == 0)
    return dock_fail(err, DOCK_ERR_IO, "recording.h5: cannot build the type of %s", q->name);
  return DOCK_OK;
}

static int table_create(h5_record *h, dock_topic_id id, dock_error *err)
{
  h5_table *t = &h->t[id];
  const dock_topic_info *q = dock_topic_info_of(id);
  hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = H5_RECORD_CHUNK_ROWS;
  hid_t sp = H5Screate_simple(1, &zero, &unlimited);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 1, &chunk);
  H5Pset_deflate(dcpl, 1);
  hid_t ft = H5Tcopy(t->mtype);
  H5Tpack(ft);
  t->ds = H5Dcreate2(h->file, q->name, ft, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Tclose(ft);
  H5Pclose(dcpl);
  H5Sclose(sp);
  if (t->ds < 0) return dock_fail(err, DOCK_ERR_IO, "%s: cannot create the table %s", h->tmp_path, q->name);
  char qos[600];
  qos_text(q, qos, sizeof qos);
  const char *one[1] = {qos};
  if (h5_types_attr_columns(t->ds, t->st, rx_names, rx_units, rx_docs, sizeof rx_names / sizeof rx_names[0]) != 0 ||
      h5_types_attr_strings(t->ds, "qos", one, 1) != 0 || H5LTset_attribute_string(h->file, q->name, "type", q->type_name) < 0)
    return dock_fail(err, DOCK_ERR_IO, "%s: cannot write the attributes of %s", h->tmp_path, q->name);
  return DOCK_OK;
}

static int file_attrs(h5_record *h, const h5_run_info *info, dock_error *err)
{
  char hash[20], *table = NULL;
  size_t len = 0;
  snprintf(hash, sizeof hash, "%016llx", (unsigned long long)info->scenario_hash);
  FILE *m = open_memstream(&table, &len);
  if (m == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  dock_qos_write_markdown(m);
  fclose(m);
  unsigned id = info->docking_id;
  int bad = H5LTset_attribute_string(h->file, "/", "scenario_ini", info->scenario_ini) < 0 ||
            H5LTset_attribute_string(h->file, "/", "scenario_hash", hash) < 0 ||
            H5LTset_attribute_string(h->file, "/", "version", dock_version()) < 0 ||
            H5LTset_attribute_string(h->file, "/", "git_revision", dock_git_revision()) < 0 ||
            H5LTset_attribute_string(h->file, "/", "qos_table", table) < 0 ||
            H5LTset_attribute_uint(h->file, "/", "docking_id", &id, 1) < 0;
  free(table);
  return bad ? dock_fail(err, DOCK_ERR_IO, "%s: cannot write its attributes", h->tmp_path) : DOCK_OK;
}

static void paths(h5_record *h, const char *dir)
{
  snprintf(h->path, sizeof h->path, "%s/recording.h5", dir);
  snprintf(h->tmp_path, sizeof h->tmp_path, "%s.tmp", h->path);
}

int h5_record_init(h5_record *h, const bool on[DOCK_T_COUNT], dock_error *err)
{
  memset(h, 0, sizeof *h);
  memcpy(h->on, on, sizeof h->on);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* failures are returned and named here, not printed by the library */
  int rc = DOCK_OK;
  for (int i = 0; i < DOCK_T_COUNT && rc == DOCK_OK; i++)
    if (on[i]) rc = table_init(&h->t[i], (dock_topic_id)i, err);
  return rc;
}

int h5_record_create(h5_record *h, const char *dir, const h5_run_info *info, dock_error *err)
{
  paths(h, dir);
  h->file = H5Fcreate(h->tmp_path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (h->file < 0) return dock_fail(err, DOCK_ERR_IO, "%s: cannot create it", h->tmp_path);
  int rc = file_attrs(h, info, err);
  for (int i = 0; i < DOCK_T_COUNT && rc == DOCK_OK; i++)
    if (h->on[i]) rc = table_create(h, (dock_topic_id)i, err);
  return rc;
}

/* The step of the newest row of a reopened table. */
static int64_t last_step_of(const h5_table *t)
{
  if (t->written == 0) return -1;
  hid_t mt = H5Tcreate(H5T_COMPOUND, sizeof(int64_t));
  H5Tinsert(mt, "step", 0, H5T_NATIVE_INT64);
  hsize_t start = (hsize_t)t->written - 1, one = 1;
  hid_t fs = H5Dget_space(t->ds), ms = H5Screate_simple(1, &one, NULL);
  H5Sselect_hyperslab(fs, H5S_SELECT_SET, &start, NULL, &one, NULL);
  int64_t step = -1;
  if (H5Dread(t->ds, mt, ms, fs, H5P_DEFAULT, &step) < 0) step = -1;
  H5Sclose(ms);
  H5Sclose(fs);
  H5Tclose(mt);
  return step;
}

/* A failed reopen: the file closed, the rows buffered kept for a new one. */
static int detach(h5_record *h, int rc)
{
  for (int i = 0; i < DOCK_T_COUNT; i++) {
    if (h->t[i].ds > 0) H5Dclose(h->t[i].ds);
    h->t[i].ds = 0;
    h->t[i].written = 0;
    h->t[i].last_step = -1;
  }
  if (h->file > 0) H5Fclose(h->file);
  h->file = 0;
  return rc;
}

int h5_record_reopen(h5_record *h, const char *dir, dock_error *err)
{
  paths(h, dir);
  /* a clean stop renamed it into place: it becomes the file being written again */
  if (access(h->tmp_path, F_OK) != 0 && rename(h->path, h->tmp_path) != 0)
    return dock_fail(err, DOCK_ERR_IO, "%s: none to resume: %s", h->path, strerror(errno));
  h->file = H5Fopen(h->tmp_path, H5F_ACC_RDWR, H5P_DEFAULT);
  if (h->file < 0) return detach(h, dock_fail(err, DOCK_ERR_IO, "%s: cannot open it (damaged by the kill?)", h->tmp_path));
  for (int i = 0; i < DOCK_T_COUNT; i++) {
    if (!h->on[i]) continue;
    h5_table *t = &h->t[i];
    const char *name = dock_topic_info_of((dock_topic_id)i)->name;
    t->ds = H5Lexists(h->file, name, H5P_DEFAULT) > 0 ? H5Dopen2(h->file, name, H5P_DEFAULT) : -1;
    if (t->ds < 0) return detach(h, dock_fail(err, DOCK_ERR_IO, "%s: no table %s to append to", h->tmp_path, name));
    /* a table that is not the map's is no damage a kill leaves: refused, the file left as it is */
    int rc = h5_types_check(t->ds, t->mtype, h->tmp_path, name, err);
    if (rc == DOCK_OK) rc = h5_types_rows(t->ds, h->tmp_path, name, &t->written, err);
    if (rc != DOCK_OK) return detach(h, rc);
    t->last_step = last_step_of(t);
  }
  return DOCK_OK;
}

/* The tables of @p on in file @p f (named @p path) checked against the map. */
static int check_tables(hid_t f, const char *path, const bool on[DOCK_T_COUNT], dock_error *err)
{
  int rc = DOCK_OK;
  for (int i = 0; i < DOCK_T_COUNT && rc == DOCK_OK; i++) {
    const char *name = dock_topic_info_of((dock_topic_id)i)->name;
    if (!on[i] || H5Lexists(f, name, H5P_DEFAULT) <= 0) continue;
    h5_table t;
    memset(&t, 0, sizeof t);
    rc = table_init(&t, (dock_topic_id)i, err);
    free(t.rows);
    hid_t ds = rc == DOCK_OK ? H5Dopen2(f, name, H5P_DEFAULT) : -1;
    if (ds >= 0) rc = h5_types_check(ds, t.mtype, path, name, err);
    if (ds >= 0) H5Dclose(ds);
    if (t.mtype > 0) H5Tclose(t.mtype);
  }
  return rc;
}

int h5_record_check(const char *dir, const bool on[DOCK_T_COUNT], dock_error *err)
{
  char path[1100], tmp[1110];
  snprintf(path, sizeof path, "%s/recording.h5", dir);
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  const char *p = access(tmp, F_OK) == 0 ? tmp : path;
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = access(p, F_OK) == 0 ? H5Fopen(p, H5F_ACC_RDONLY, H5P_DEFAULT) : -1;
  if (f < 0) return DOCK_OK; /* none, or one a kill damaged: h5_record_reopen decides */
  int rc = check_tables(f, p, on, err);
  H5Fclose(f);
  return rc;
}

/* A resumed file: the rows of steps it has were the predecessor's (the history replayed). */
static void skip_replayed(h5_table *t)
{
  int kept = 0;
  for (int r = 0; r < t->n_buf; r++) {
    unsigned char *row = t->rows + (size_t)r * t->row_size;
    int64_t step;
    memcpy(&step, row + t->step_off, sizeof step);
    if (step <= t->last_step) continue;
    if (kept != r) memcpy(t->rows + (size_t)kept * t->row_size, row, t->row_size);
    kept++;
  }
  t->n_buf = kept;
}

static int table_append(h5_record *h, h5_table *t, dock_error *err)
{
  if (t->skip_replayed && t->last_step >= 0) skip_replayed(t);
  if (t->n_buf == 0) return DOCK_OK;
  hsize_t start = (hsize_t)t->written, n = (hsize_t)t->n_buf, total = start + n;
  herr_t e = H5Dset_extent(t->ds, &total);
  hid_t fs = H5Dget_space(t->ds), ms = H5Screate_simple(1, &n, NULL);
  if (e >= 0) e = H5Sselect_hyperslab(fs, H5S_SELECT_SET, &start, NULL, &n, NULL);
  if (e >= 0) e = H5Dwrite(t->ds, t->mtype, ms, fs, H5P_DEFAULT, t->rows);
  H5Sclose(ms);
  H5Sclose(fs);
  t->n_buf = 0;
  /* flushed: a recorder killed later leaves a file that holds these rows */
  if (e < 0 || H5Fflush(h->file, H5F_SCOPE_LOCAL) < 0) return dock_fail(err, DOCK_ERR_IO, "%s: append failed", h->tmp_path);
  t->written = (int64_t)total;
  return DOCK_OK;
}

int h5_record_add(h5_record *h, dock_topic_id topic, const void *sample, const h5_rx *rx, dock_error *err)
{
  h5_table *t = &h->t[topic];
  if (!h->on[topic]) return DOCK_OK;
  if (t->n_buf == t->cap) {
    /* no file yet (before the first PlantTruth says which run this is): the buffer grows */
    unsigned char *b = realloc(t->rows, (size_t)t->cap * 2 * t->row_size);
    if (b == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
    t->rows = b;
    t->cap *= 2;
  }
  unsigned char *row = t->rows + (size_t)t->n_buf * t->row_size;
  memset(row, 0, t->row_size);
  memcpy(row, rx, sizeof *rx);
  memcpy(row + t->head, sample, t->st->size);
  for (int i = 0; i < t->st->n_fields; i++) {
    const dock_idl_field *f = &t->st->fields[i];
    if (f->kind != DOCK_F_SEQ) continue;
    h5_seq s;
    memcpy(&s, (const unsigned char *)sample + f->offset, sizeof s);
    if (s._length > (uint32_t)f->count) /* the sample check refuses it, but it is recorded: as much as fits */
      s._length = (uint32_t)f->count;
    memcpy(row + t->head + f->offset, &s, sizeof s);
    if (s._length > 0) memcpy(row + h5_types_seq_area(t->st, t->head, i), s._buffer, s._length * f->elem->size);
  }
  t->n_buf++;
  return h->file > 0 && t->n_buf >= H5_RECORD_CHUNK_ROWS ? table_append(h, t, err) : DOCK_OK;
}

static void close_all(h5_record *h)
{
  for (int i = 0; i < DOCK_T_COUNT; i++) {
    h5_table *t = &h->t[i];
    free(t->rows);
    t->rows = NULL;
    if (t->ds > 0) H5Dclose(t->ds);
    if (t->mtype > 0) H5Tclose(t->mtype);
    t->ds = t->mtype = 0;
  }
  if (h->file > 0) H5Fclose(h->file);
  h->file = 0;
}

int h5_record_close(h5_record *h, dock_error *err)
{
  int rc = DOCK_OK;
  for (int i = 0; i < DOCK_T_COUNT && rc == DOCK_OK; i++)
    if (h->on[i]) rc = table_append(h, &h->t[i], err);
  close_all(h);
  if (rc != DOCK_OK) return rc;
  if (rename(h->tmp_path, h->path) != 0)
    return dock_fail(err, DOCK_ERR_IO, "%s: cannot rename: %s", h->tmp_path, strerror(errno));
  return DOCK_OK;
}

void h5_record_abandon(h5_record *h) { close_all(h); }

int64_t h5_record_rows(const h5_record *h, dock_topic_id topic) { return h->t[topic].written; }

/* ---- Reading a table back (dock-replay): the recorder's own row type, so nothing is typed twice */

int h5_record_read(const char *dir, dock_topic_id topic, h5_rows *r, dock_error *err)
{
  memset(r, 0, sizeof *r);
  const char *name = dock_topic_info_of(topic)->name;
  char path[1100];
  snprintf(path, sizeof path, "%s/recording.h5", dir);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* one line of ours, not HDF5's stack */
  h5_table t;
  memset(&t, 0, sizeof t);
  int rc = table_init(&t, topic, err);
  free(t.rows);
  if (rc != DOCK_OK) {
    if (t.mtype > 0) H5Tclose(t.mtype);
    return rc;
  }
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t ds = f < 0 || H5Lexists(f, name, H5P_DEFAULT) <= 0 ? -1 : H5Dopen2(f, name, H5P_DEFAULT);
  r->st = t.st;
  r->head = t.head;
  r->row_size = t.row_size;
  if (f < 0 && access(path, R_OK) != 0)
    rc = dock_fail(err, DOCK_ERR_IO, "%s: cannot read it: %s", path, strerror(errno));
  else if (f < 0)
    rc = dock_fail(err, DOCK_ERR_IO, "%s: cannot open it as HDF5 (is it dock-recorder's recording.h5?)", path);
  else if (ds < 0)
    rc = dock_fail(err, DOCK_ERR_IO, "%s: no table %s", path, name);
  else if ((rc = h5_types_check(ds, t.mtype, path, name, err)) == DOCK_OK) /* rank and columns before a read */
    rc = h5_types_rows(ds, path, name, &r->n, err);
  if (rc == DOCK_OK &&
      (r->rows = calloc(r->n > 0 ? (size_t)r->n : 1, t.row_size)) == NULL) /* zeroed: bytes no column fills stay 0 */
    rc = dock_fail(err, DOCK_ERR_IO, "out of memory for the table %s", name);
  else if (rc == DOCK_OK && r->n > 0 && H5Dread(ds, t.mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, r->rows) < 0)
    rc = dock_fail(err, DOCK_ERR_IO, "%s: cannot read the table %s (not the columns dock-recorder writes?)", path, name);
  if (ds >= 0) H5Dclose(ds);
  if (f >= 0) H5Fclose(f);
  H5Tclose(t.mtype);
  if (rc != DOCK_OK) h5_rows_free(r);
  return rc;
}

const h5_rx *h5_rows_rx(const h5_rows *r, int64_t i) { return (const h5_rx *)(const void *)(r->rows + (size_t)i * r->row_size); }

void *h5_rows_sample(h5_rows *r, int64_t i)
{
  unsigned char *row = r->rows + (size_t)i * r->row_size;
  for (int k = 0; k < r->st->n_fields; k++) {
    const dock_idl_field *f = &r->st->fields[k];
    if (f->kind != DOCK_F_SEQ) continue;
    h5_seq s;
    memcpy(&s, row + r->head + f->offset, sizeof s);
    s._maximum = (uint32_t)f->count;
    if (s._length > s._maximum) s._length = s._maximum; /* a hand-edited file: never past the bound */
    s._buffer = row + h5_types_seq_area(r->st, r->head, k);
    s._release = false;
    memcpy(row + r->head + f->offset, &s, sizeof s);
  }
  return row + r->head;
}

void h5_rows_free(h5_rows *r)
{
  free(r->rows);
  memset(r, 0, sizeof *r);
}
