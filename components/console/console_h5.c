/* recording.h5 into the console's store (console_h5.h). */
#include <hdf5.h>
#include <stdlib.h>
#include <string.h>

#include "console_h5.h"

static hid_t open_file(const char *dir, dock_error *err)
{
  char path[4200];
  snprintf(path, sizeof path, "%s/recording.h5", dir);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* one line of ours, not HDF5's stack */
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) dock_fail(err, DOCK_ERR_IO, "--recording: cannot open %s as HDF5 (is it dock-recorder's recording.h5?)", path);
  return f;
}

static int64_t table_rows(hid_t f, int t)
{
  const char *name = console_topic_name(t);
  if (t == CONSOLE_TOPIC || H5Lexists(f, name, H5P_DEFAULT) <= 0) return 0;
  hid_t ds = H5Dopen2(f, name, H5P_DEFAULT);
  hid_t sp = ds >= 0 ? H5Dget_space(ds) : -1;
  hsize_t n = 0;
  if (sp >= 0) H5Sget_simple_extent_dims(sp, &n, NULL);
  if (sp >= 0) H5Sclose(sp);
  if (ds >= 0) H5Dclose(ds);
  return (int64_t)n;
}

int console_h5_count(const char *dir, int64_t rows[CONSOLE_N_TOPICS], dock_error *err)
{
  hid_t f = open_file(dir, err);
  if (f < 0) return DOCK_ERR_IO;
  for (int t = 0; t < CONSOLE_N_TOPICS; t++) rows[t] = table_rows(f, t);
  H5Fclose(f);
  return DOCK_OK;
}

static hid_t native_of(const dock_idl_field *f)
{
  switch (f->kind) {
    case DOCK_F_U32: return H5Tcopy(H5T_NATIVE_UINT32);
    case DOCK_F_I32: return H5Tcopy(H5T_NATIVE_INT32);
    case DOCK_F_I64: return H5Tcopy(H5T_NATIVE_INT64);
    case DOCK_F_U64: return H5Tcopy(H5T_NATIVE_UINT64);
    case DOCK_F_F64: return H5Tcopy(H5T_NATIVE_DOUBLE);
    case DOCK_F_BOOL: return H5Tcopy(H5T_NATIVE_UINT8);
    case DOCK_F_ENUM: return H5Tcopy(H5T_NATIVE_INT);
    default: { hid_t s = H5Tcopy(H5T_C_S1); H5Tset_size(s, f->size); H5Tset_strpad(s, H5T_STR_NULLTERM); return s; }
  }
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
    hid_t ft = native_of(c->f);
    if (c->f->count > 1 && c->f->kind != DOCK_F_STRING) {
      hsize_t n = (hsize_t)c->f->count;
      hid_t a = H5Tarray_create2(ft, 1, &n);
      H5Tclose(ft);
      ft = a;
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

static int load_table(hid_t f, const console_dict *d, console_store *s, int t, int64_t n, dock_error *err)
{
  size_t row = sizeof(int64_t) + d->st[t]->size;
  unsigned char *buf = calloc((size_t)n, row);
  hid_t mt = row_type(d, t, row);
  hid_t ds = H5Dopen2(f, console_topic_name(t), H5P_DEFAULT);
  bool ok = buf != NULL && mt >= 0 && ds >= 0 && H5Dread(ds, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0;
  for (int64_t i = 0; ok && i < n; i++) {
    int64_t ns;
    memcpy(&ns, buf + (size_t)i * row, sizeof ns);
    console_store_add(s, t, ns, buf + (size_t)i * row + sizeof(int64_t));
  }
  if (ds >= 0) H5Dclose(ds);
  if (mt >= 0) H5Tclose(mt);
  free(buf);
  return ok ? DOCK_OK : dock_fail(err, DOCK_ERR_IO, "--recording: cannot read the table %s", console_topic_name(t));
}

int console_h5_load(const char *dir, const console_dict *d, console_store *s, dock_error *err)
{
  hid_t f = open_file(dir, err);
  if (f < 0) return DOCK_ERR_IO;
  int rc = DOCK_OK;
  for (int t = 0; t < DOCK_T_COUNT && rc == DOCK_OK; t++) {
    int64_t n = table_rows(f, t);
    if (n > 0) rc = load_table(f, d, s, t, n, err);
  }
  H5Fclose(f);
  return rc;
}
