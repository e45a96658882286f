/**
 * @file dock_idl_fields.h
 * @brief Every member of every IDL struct with its C offset and its unit, generated at build time
 *        from the .idl files by idl/idl_fields.py (the unit is the "[unit]" its comment starts with).
 *        dock-recorder builds its HDF5 tables from it, so the files carry the IDL's units.
 */
#ifndef DOCK_IDL_FIELDS_H
#define DOCK_IDL_FIELDS_H

#include <stddef.h>

typedef enum dock_field_kind {
  DOCK_F_U32,
  DOCK_F_I32,
  DOCK_F_I64,
  DOCK_F_U64,
  DOCK_F_F64,
  DOCK_F_BOOL,   /**< C bool, one byte */
  DOCK_F_ENUM,   /**< a C enum (int) */
  DOCK_F_STRING, /**< a bounded string: char[N + 1] in the struct */
  DOCK_F_SEQ     /**< a bounded sequence of structs (elem) */
} dock_field_kind;

typedef struct dock_idl_struct dock_idl_struct;

typedef struct dock_idl_field {
  const char *name; /**< the member's name */
  dock_field_kind kind;
  size_t offset, size;         /**< [bytes] in the C struct */
  int count;                   /**< [-] array length (1: a scalar); a sequence's bound */
  const char *unit;            /**< "N", "m/s", "-", "SI" ... as the IDL says */
  const char *doc;             /**< the rest of its comment ("" if none) */
  const dock_idl_struct *elem; /**< DOCK_F_SEQ: the element's struct */
} dock_idl_field;

struct dock_idl_struct {
  const char *type_name; /**< "Docking::PlantTruth", as the QoS table's type_name */
  size_t size;           /**< [bytes] sizeof the C struct */
  int n_fields;
  const dock_idl_field *fields;
};

/** Every struct of the IDL tree, NULL-terminated. */
extern const dock_idl_struct *const dock_idl_structs[];

/** The struct of @p type_name ("Docking::PlantTruth"), NULL if the IDL has none. */
const dock_idl_struct *dock_idl_struct_of(const char *type_name);

#endif
