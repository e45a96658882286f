/**
 * @file h5_types.h
 * @brief The one IDL-to-HDF5 type map: the HDF5 type of every IDL field (idl/dock_idl_fields.h),
 *        the compound of a struct, the columns' names, units and comments, and the check a table
 *        of a file must pass before it is read with such a type. dock-recorder writes with it,
 *        dock-replay and dock-console read with it (docs/recording.md, "One type map").
 *
 *        A field maps to its C type: u32/i32/i64/u64/f64 to the native integers and double, a
 *        bool to a one-byte unsigned integer, an enum to the native int, a bounded string to a
 *        NUL-terminated fixed string of its C size, an array (count > 1) to an HDF5 array of its
 *        count, a sequence to the compound of its element as an array of its bound (its elements
 *        kept after the struct, h5_types_seq_area) with a NAME_length column before it.
 */
#ifndef H5_TYPES_H
#define H5_TYPES_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <hdf5.h>

#include "dock_idl_fields.h"
#include "dock_status.h"

/** Cyclone's C mapping of every bounded sequence (idlc's dds_sequence_*): one layout for all. */
typedef struct h5_seq {
  uint32_t _maximum, _length;
  void *_buffer;
  bool _release;
} h5_seq;

/** The HDF5 memory type of field @p f (caller closes it); -1 if its C type has no twin here. */
hid_t h5_types_field(const dock_idl_field *f);
/** The compound of struct @p st at its C offsets (caller closes it); -1 on failure. */
hid_t h5_types_struct(const dock_idl_struct *st);
/** [bytes] where a row keeps the elements of sequence field @p k of @p st (sample at @p base): after
 *  the struct, each sequence as an array of its bound; k = st->n_fields gives the row's end. */
size_t h5_types_seq_area(const dock_idl_struct *st, size_t base, int k);
/** Insert the members of @p st into compound @p ct at @p base (a sequence as NAME_length and NAME,
 *  the array of its bound at h5_types_seq_area). @return 0, or -1 on failure. */
int h5_types_insert_fields(hid_t ct, const dock_idl_struct *st, size_t base);
/** Attribute @p name of @p obj: @p n variable-length strings. @return 0, or -1 on failure. */
int h5_types_attr_strings(hid_t obj, const char *name, const char *const *v, size_t n);
/** The attributes field_names, field_units and field_docs of @p ds: the @p n_pre columns given
 *  first (how a row arrived), then every column of @p st in the order of the compound (a
 *  sequence's element fields follow it as "edges.t"). @return 0, or -1 on failure. */
int h5_types_attr_columns(hid_t ds, const dock_idl_struct *st, const char *const *pre_names, const char *const *pre_units,
                          const char *const *pre_docs, size_t n_pre);

/** [-] the rows of table @p ds (named @p table in the file @p path), which must have rank 1:
 *  DOCK_OK, or DOCK_ERR_BAD_INPUT with one line naming the file, the table and its rank. */
int h5_types_rows(hid_t ds, const char *path, const char *table, int64_t *rows, dock_error *err);
/** Whether table @p ds can be read (or appended to) with memory type @p mtype: rank 1, a compound
 *  that has every member of @p mtype with the same class (integer, float, string, array,
 *  compound), integers and floats of the same size and sign, arrays of the same dimensions, strings
 *  no longer than the memory's. DOCK_OK, or DOCK_ERR_BAD_INPUT with one line naming the file
 *  @p path, the table and the first column that differs. */
int h5_types_check(hid_t ds, hid_t mtype, const char *path, const char *table, dock_error *err);

#endif
