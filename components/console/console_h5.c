/* recording.h5 into the console's store (console_h5.h). */
#include <hdf5.h>
#include <stdlib.h>
#include <string.h>

#include "console_h5.h"
#include "h5_types.h"

static hid_t open_file(const char *dir, dock_error *err)
{
  char path[4200];
  snprintf(path, sizeof path, "%s/recording.h5", dir);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* one line of ours, not HDF5's stack */
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) dock_fail(err, DOCK_ERR_IO, "--recording: cannot open %s as HDF5 (is it dock-recorder's recording.h5?)", path);
  return f;
}

/* The rows of topic @p t (0 for a table the file lacks); a table of another rank is refused
 * before its extent is read (h5_types_rows). */
static int table_rows(hid_t f, const char *dir, int t, int64_t *n, dock_error *err)
{
  const char *name = console_topic_name(t);
  *n = 0;
  if (t == CONSOLE_TOPIC || H5Lexists(f, name, H5P_DEFAULT) <= 0) return DOCK_OK;
  char path[4200];
  snprintf(path, sizeof path, "--recording: %s/recording.h5", dir);
  hid_t ds = H5Dopen2(f, name, H5P_DEFAULT);
  int rc =
      ds >= 0 ? h5_types_rows(ds, path, name, n, err) : dock_fail(err, DOCK_ERR_IO, "%s: cannot open the table %s", path, name);
  if (ds >= 0) H5Dclose(ds);
  return rc;
}

int console_h5_count(const char *dir, int64_t rows[CONSOLE_N_TOPICS], dock_error *err)
{
  hid_t f = open_file(dir, err);
  if (f < 0) return DOCK_ERR_IO;
  int rc = DOCK_OK;
  for (int t = 0; t < CONSOLE_N_TOPICS && rc == DOCK_OK; t++) rc = table_rows(f, dir, t, &rows[t], err);
  H5Fclose(f);
  return rc;
}

/* The memory type of a row as the store keeps it: the source stamp, then the sample's points at
 * their C offsets (HDF5 converts by member name; the columns not asked for are skipped). */
static hid_t row_type(const console_dict *d, int t, size_t row_size)
{
  hid_t ct = H5Tcreate(H5T_COMPOUND, row_size);
  H5Tinsert(ct, "src_ns", 0, H5T_NATIVE_INT64);
  for (int i = 0; i < d->n; i++) {
    const console_field *c = &d->fields[i];
    if (c->topic != t || c->index != 0) continue; /* an array once, whole */
    hid_t ft = h5_types_field(c->f);              /* the recorder's map: the very type it wrote */
    if (ft < 0) {
      H5Tclose(ct);
      return -1;
    }
    herr_t e = H5Tinsert(ct, c->f->name, sizeof(int64_t) + c->f->offset, ft);
    H5Tclose(ft);
    if (e < 0) {
      H5Tclose(ct);
      return -1;
    }
  }
  return ct;
}

static int load_table(hid_t f, const char *dir, const console_dict *d, console_store *s, int t, int64_t n, dock_error *err)
{
  size_t row = sizeof(int64_t) + d->st[t]->size;
  char path[4200];
  snprintf(path, sizeof path, "--recording: %s/recording.h5", dir);
  hid_t mt = row_type(d, t, row);
  hid_t ds = H5Dopen2(f, console_topic_name(t), H5P_DEFAULT);
  /* rank, extent and columns checked before the read: a table that is not the map's is refused */
  int64_t rows = 0;
  int rc = mt >= 0 && ds >= 0 ? h5_types_check(ds, mt, path, console_topic_name(t), err) : DOCK_ERR_IO;
  if (rc == DOCK_OK) rc = h5_types_rows(ds, path, console_topic_name(t), &rows, err);
  if (rc == DOCK_OK && rows != n)
    rc = dock_fail(err, DOCK_ERR_BAD_INPUT, "%s: the table %s changed while read", path, console_topic_name(t));
  unsigned char *buf = rc == DOCK_OK ? calloc((size_t)n, row) : NULL;
  bool ok = buf != NULL && H5Dread(ds, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0;
  for (int64_t i = 0; ok && i < n; i++) {
    int64_t ns;
    memcpy(&ns, buf + (size_t)i * row, sizeof ns);
    console_store_add(s, t, ns, buf + (size_t)i * row + sizeof(int64_t));
  }
  if (ds >= 0) H5Dclose(ds);
  if (mt >= 0) H5Tclose(mt);
  free(buf);
  if (rc != DOCK_OK && rc != DOCK_ERR_IO) return rc;
  return ok ? DOCK_OK : dock_fail(err, DOCK_ERR_IO, "--recording: cannot read the table %s", console_topic_name(t));
}

int console_h5_load(const char *dir, const console_dict *d, console_store *s, dock_error *err)
{
  hid_t f = open_file(dir, err);
  if (f < 0) return DOCK_ERR_IO;
  int rc = DOCK_OK;
  for (int t = 0; t < DOCK_T_COUNT && rc == DOCK_OK; t++) {
    int64_t n = 0;
    rc = table_rows(f, dir, t, &n, err);
    if (rc == DOCK_OK && n > 0) rc = load_table(f, dir, d, s, t, n, err);
  }
  H5Fclose(f);
  return rc;
}
