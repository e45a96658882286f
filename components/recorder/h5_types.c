/* The one IDL-to-HDF5 type map (h5_types.h): built from the generated IDL field table, so a field
 * added to the IDL is written, read and checked with its unit without a line changed here. */
#include "h5_types.h"

#include <stdio.h>
#include <string.h>


static hid_t scalar_type(const dock_idl_field *f)
{
  switch (f->kind) {
    case DOCK_F_U32: return H5Tcopy(H5T_NATIVE_UINT32);
    case DOCK_F_I32: return H5Tcopy(H5T_NATIVE_INT32);
    case DOCK_F_I64: return H5Tcopy(H5T_NATIVE_INT64);
    case DOCK_F_U64: return H5Tcopy(H5T_NATIVE_UINT64);
    case DOCK_F_F64: return H5Tcopy(H5T_NATIVE_DOUBLE);
    case DOCK_F_BOOL: return sizeof(bool) == 1 ? H5Tcopy(H5T_NATIVE_UINT8) : -1;
    case DOCK_F_ENUM: return f->size == sizeof(int) ? H5Tcopy(H5T_NATIVE_INT) : -1;
    case DOCK_F_STRING: {
      hid_t s = H5Tcopy(H5T_C_S1);
      H5Tset_size(s, f->size);
      H5Tset_strpad(s, H5T_STR_NULLTERM);
      return s;
    }
    case DOCK_F_SEQ: return h5_types_struct(f->elem); /* an array of its bound, after the struct */
  }
  return -1;
}

hid_t h5_types_field(const dock_idl_field *f)
{
  hid_t s = scalar_type(f);
  if (s < 0 || f->count == 1) return s;
  hsize_t n = (hsize_t)f->count;
  hid_t a = H5Tarray_create2(s, 1, &n);
  H5Tclose(s);
  return a;
}

/* The chunks' deflate takes a sequence's unused elements; h5py and MATLAB read fixed arrays simply. */
size_t h5_types_seq_area(const dock_idl_struct *st, size_t base, int k)
{
  size_t off = base + (st->size + 7) / 8 * 8;
  for (int i = 0; i < k; i++)
    if (st->fields[i].kind == DOCK_F_SEQ) off += (size_t)st->fields[i].count * st->fields[i].elem->size;
  return off;
}

int h5_types_insert_fields(hid_t ct, const dock_idl_struct *st, size_t base)
{
  for (int i = 0; i < st->n_fields; i++) {
    const dock_idl_field *f = &st->fields[i];
    size_t at = base + f->offset;
    if (f->kind == DOCK_F_SEQ) {
      char len_name[80];
      snprintf(len_name, sizeof len_name, "%s_length", f->name);
      if (H5Tinsert(ct, len_name, at + offsetof(h5_seq, _length), H5T_NATIVE_UINT32) < 0) return -1;
      at = h5_types_seq_area(st, base, i);
    }
    hid_t ft = h5_types_field(f);
    if (ft < 0) return -1;
    herr_t e = H5Tinsert(ct, f->name, at, ft);
    H5Tclose(ft);
    if (e < 0) return -1;
  }
  return 0;
}

hid_t h5_types_struct(const dock_idl_struct *st)
{
  hid_t ct = H5Tcreate(H5T_COMPOUND, st->size);
  if (ct >= 0 && h5_types_insert_fields(ct, st, 0) < 0) {
    H5Tclose(ct);
    return -1;
  }
  return ct;
}

int h5_types_attr_strings(hid_t obj, const char *name, const char *const *v, size_t n)
{
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  hsize_t dims = n;
  hid_t sp = H5Screate_simple(1, &dims, NULL);
  hid_t a = H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
  int rc = a >= 0 && H5Awrite(a, t, v) >= 0 ? 0 : -1;
  if (a >= 0) H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
  return rc;
}

#define MAX_COLUMNS 96

int h5_types_attr_columns(hid_t ds, const dock_idl_struct *st, const char *const *pre_names, const char *const *pre_units,
                          const char *const *pre_docs, size_t n_pre)
{
  const char *names[MAX_COLUMNS], *units[MAX_COLUMNS], *docs[MAX_COLUMNS];
  char owned[MAX_COLUMNS][64];
  size_t n = 0;
  for (size_t i = 0; i < n_pre && n < MAX_COLUMNS; i++, n++) {
    names[n] = pre_names[i];
    units[n] = pre_units[i];
    docs[n] = pre_docs[i];
  }
  for (int i = 0; i < st->n_fields && n < MAX_COLUMNS; i++) {
    const dock_idl_field *f = &st->fields[i];
    if (f->kind == DOCK_F_SEQ && n < MAX_COLUMNS - 1) {
      snprintf(owned[n], sizeof owned[n], "%s_length", f->name);
      names[n] = owned[n];
      units[n] = "-";
      docs[n++] = "elements used";
    }
    names[n] = f->name;
    units[n] = f->unit;
    docs[n++] = f->doc;
    for (int j = 0; f->kind == DOCK_F_SEQ && j < f->elem->n_fields && n < MAX_COLUMNS; j++, n++) {
      snprintf(owned[n], sizeof owned[n], "%s.%s", f->name, f->elem->fields[j].name);
      names[n] = owned[n];
      units[n] = f->elem->fields[j].unit;
      docs[n] = f->elem->fields[j].doc;
    }
  }
  return h5_types_attr_strings(ds, "field_names", names, n) | h5_types_attr_strings(ds, "field_units", units, n) |
         h5_types_attr_strings(ds, "field_docs", docs, n);
}

/* ---- Checking a table before it is read: rank 1, and the columns the map says */

int h5_types_rows(hid_t ds, const char *path, const char *table, int64_t *rows, dock_error *err)
{
  hid_t sp = H5Dget_space(ds);
  int rank = sp < 0 ? -1 : H5Sget_simple_extent_ndims(sp);
  hsize_t n = 0;
  /* the rank first: the extent of a rank-2 table has two numbers, never read into one */
  int rc = rank == 1 && H5Sget_simple_extent_dims(sp, &n, NULL) == 1 ? DOCK_OK : DOCK_ERR_BAD_INPUT;
  if (sp >= 0) H5Sclose(sp);
  if (rc != DOCK_OK)
    return dock_fail(err, rc, "%s: the table %s has rank %d, not 1 (one row per sample): not a recording's table", path, table,
                     rank);
  *rows = (int64_t)n;
  return DOCK_OK;
}

static const char *class_name(H5T_class_t c)
{
  switch (c) {
    case H5T_INTEGER: return "an integer";
    case H5T_FLOAT: return "a float";
    case H5T_STRING: return "a string";
    case H5T_ARRAY: return "an array";
    case H5T_COMPOUND: return "a compound";
    default: return "another type";
  }
}

static int compound_check(hid_t want, hid_t have, const char *prefix, char *why, size_t n);

static int array_check(hid_t want, hid_t have, const char *col, char *why, size_t n)
{
  hsize_t dw[4] = {0}, dh[4] = {0};
  int rw = H5Tget_array_ndims(want), rh = H5Tget_array_ndims(have);
  if (rw < 1 || rw > 4 || rw != rh) {
    snprintf(why, n, "column %s is an array of rank %d, the map says %d", col, rh, rw);
    return -1;
  }
  H5Tget_array_dims2(want, dw);
  H5Tget_array_dims2(have, dh);
  for (int i = 0; i < rw; i++)
    if (dw[i] != dh[i]) {
      snprintf(why, n, "column %s is an array of %llu, the map says %llu", col, (unsigned long long)dh[i],
               (unsigned long long)dw[i]);
      return -1;
    }
  return 0;
}

static int member_check(hid_t want, hid_t have, const char *col, char *why, size_t n)
{
  H5T_class_t cw = H5Tget_class(want), ch = H5Tget_class(have);
  size_t sw = H5Tget_size(want), sh = H5Tget_size(have);
  if (cw != ch) return snprintf(why, n, "column %s is %s, the map says %s", col, class_name(ch), class_name(cw)), -1;
  if ((cw == H5T_INTEGER && (sw != sh || H5Tget_sign(want) != H5Tget_sign(have))) || (cw == H5T_FLOAT && sw != sh))
    return snprintf(why, n, "column %s is %s of %zu bytes%s, the map says %zu bytes%s", col, class_name(ch), sh,
                    cw == H5T_INTEGER && H5Tget_sign(have) == H5T_SGN_NONE ? " unsigned" : "", sw,
                    cw == H5T_INTEGER && H5Tget_sign(want) == H5T_SGN_NONE ? " unsigned" : ""),
           -1;
  if (cw == H5T_STRING && (H5Tis_variable_str(have) > 0 || sh > sw))
    return snprintf(why, n, "column %s is a string of %s bytes, the map says at most %zu", col,
                    H5Tis_variable_str(have) > 0 ? "any number of" : "more", sw),
           -1;
  if (cw == H5T_COMPOUND) return compound_check(want, have, col, why, n);
  if (cw != H5T_ARRAY) return 0;
  if (array_check(want, have, col, why, n) != 0) return -1;
  hid_t bw = H5Tget_super(want), bh = H5Tget_super(have);
  int rc = member_check(bw, bh, col, why, n);
  H5Tclose(bw);
  H5Tclose(bh);
  return rc;
}

/* Every member of @p want must be in @p have, of the same kind (HDF5 converts by name). */
static int compound_check(hid_t want, hid_t have, const char *prefix, char *why, size_t n)
{
  int rc = 0;
  for (int i = 0; rc == 0 && i < H5Tget_nmembers(want); i++) {
    char *name = H5Tget_member_name(want, (unsigned)i), col[160];
    snprintf(col, sizeof col, "%s%s%s", prefix ? prefix : "", prefix ? "." : "", name);
    int k = H5Tget_member_index(have, name);
    if (k < 0) {
      snprintf(why, n, "it has no column %s", col);
      rc = -1;
    } else {
      hid_t w = H5Tget_member_type(want, (unsigned)i), h = H5Tget_member_type(have, (unsigned)k);
      rc = member_check(w, h, col, why, n);
      H5Tclose(w);
      H5Tclose(h);
    }
    H5free_memory(name);
  }
  return rc;
}

int h5_types_check(hid_t ds, hid_t mtype, const char *path, const char *table, dock_error *err)
{
  int64_t rows;
  int rc = h5_types_rows(ds, path, table, &rows, err);
  if (rc != DOCK_OK) return rc;
  hid_t ft = H5Dget_type(ds);
  char why[200] = "";
  if (ft < 0 || H5Tget_class(ft) != H5T_COMPOUND)
    snprintf(why, sizeof why, "its rows are %s, the map says a compound of the IDL fields",
             ft < 0 ? "unreadable" : class_name(H5Tget_class(ft)));
  else
    compound_check(mtype, ft, NULL, why, sizeof why);
  if (ft >= 0) H5Tclose(ft);
  if (why[0] != '\0') return dock_fail(err, DOCK_ERR_BAD_INPUT, "%s: the table %s is not the type map's: %s", path, table, why);
  return DOCK_OK;
}
