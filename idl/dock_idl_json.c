/* Samples as JSON by the field table (dock_idl_json.h). */
#include "dock_idl_json.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* idlc's bounded sequence: the layout of dds_sequence_t */
typedef struct any_seq {
  uint32_t _maximum, _length;
  void *_buffer;
  bool _release;
} any_seq;

cJSON *dock_json_int64(long long v)
{
  char b[24];
  snprintf(b, sizeof b, "%lld", v);
  return cJSON_CreateRaw(b);
}

static cJSON *f64_json(double v)
{
  if (!isfinite(v)) return cJSON_CreateNull();
  char b[32];
  snprintf(b, sizeof b, "%.17g", v);
  return cJSON_CreateRaw(b);
}

/* Element @p i of a scalar (or array) field at @p p. */
static cJSON *scalar_json(const dock_idl_field *f, const unsigned char *p, int i)
{
  size_t each = f->size / (size_t)f->count;
  const unsigned char *q = p + (size_t)i * each;
  uint32_t u32;
  int32_t i32;
  int64_t i64;
  uint64_t u64;
  double d;
  bool b;
  int e;
  switch (f->kind) {
    case DOCK_F_U32: memcpy(&u32, q, sizeof u32); return dock_json_int64((long long)u32);
    case DOCK_F_I32: memcpy(&i32, q, sizeof i32); return dock_json_int64((long long)i32);
    case DOCK_F_I64: memcpy(&i64, q, sizeof i64); return dock_json_int64((long long)i64);
    case DOCK_F_U64: {
      memcpy(&u64, q, sizeof u64);
      char s[24];
      snprintf(s, sizeof s, "%llu", (unsigned long long)u64);
      return cJSON_CreateRaw(s);
    }
    case DOCK_F_F64: memcpy(&d, q, sizeof d); return f64_json(d);
    case DOCK_F_BOOL: memcpy(&b, q, sizeof b); return cJSON_CreateBool(b);
    case DOCK_F_ENUM: memcpy(&e, q, sizeof e); return dock_json_int64((long long)e);
    default: return cJSON_CreateNull();
  }
}

static cJSON *field_json(const dock_idl_field *f, const unsigned char *base)
{
  const unsigned char *p = base + f->offset;
  if (f->kind == DOCK_F_STRING) {
    char *s = malloc(f->size + 1);
    if (s == NULL) return NULL;
    memcpy(s, p, f->size);
    s[f->size] = '\0'; /* a hostile string may lack its terminator */
    cJSON *j = cJSON_CreateString(s);
    free(s);
    return j;
  }
  if (f->kind == DOCK_F_SEQ) {
    any_seq q;
    memcpy(&q, p, sizeof q);
    cJSON *a = cJSON_CreateArray();
    uint32_t n = q._length <= (uint32_t)f->count ? q._length : (uint32_t)f->count; /* as far as its bound */
    for (uint32_t i = 0; a != NULL && q._buffer != NULL && i < n; i++)
      cJSON_AddItemToArray(a, dock_idl_to_json(f->elem, (const unsigned char *)q._buffer + (size_t)i * f->elem->size));
    return a;
  }
  if (f->count == 1) return scalar_json(f, p, 0);
  cJSON *a = cJSON_CreateArray();
  for (int i = 0; a != NULL && i < f->count; i++) cJSON_AddItemToArray(a, scalar_json(f, p, i));
  return a;
}

cJSON *dock_idl_to_json(const dock_idl_struct *st, const void *sample)
{
  cJSON *o = cJSON_CreateObject();
  for (int i = 0; o != NULL && i < st->n_fields; i++)
    cJSON_AddItemToObject(o, st->fields[i].name, field_json(&st->fields[i], sample));
  return o;
}
