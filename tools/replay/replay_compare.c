/* Field-by-field comparison of two samples (replay_compare.h). */
#include "replay_compare.h"

#include <inttypes.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* Cyclone's C mapping of every bounded sequence (as components/recorder/h5_record.c reads it) */
typedef struct any_seq {
  uint32_t _maximum, _length;
  void *_buffer;
  bool _release;
} any_seq;

/* A field's dotted name; one too long for the buffer is cut (only its text, never a comparison). */
static void name_of(char *out, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void name_of(char *out, size_t len, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  (void)vsnprintf(out, len, fmt, ap);
  va_end(ap);
}

const char *replay_short_name(const dock_idl_struct *st)
{
  const char *c = strrchr(st->type_name, ':');
  return c ? c + 1 : st->type_name;
}

/* One element of field @p f at @p p as text. */
static void value_text(const dock_idl_field *f, const unsigned char *p, char *buf, size_t len)
{
  union {
    uint32_t u32;
    int32_t i32;
    int64_t i64;
    uint64_t u64;
    double f64;
    int e;
  } v;
  switch (f->kind) {
    case DOCK_F_U32:
      memcpy(&v.u32, p, sizeof v.u32);
      snprintf(buf, len, "%" PRIu32, v.u32);
      break;
    case DOCK_F_I32:
      memcpy(&v.i32, p, sizeof v.i32);
      snprintf(buf, len, "%" PRId32, v.i32);
      break;
    case DOCK_F_I64:
      memcpy(&v.i64, p, sizeof v.i64);
      snprintf(buf, len, "%" PRId64, v.i64);
      break;
    case DOCK_F_U64:
      memcpy(&v.u64, p, sizeof v.u64);
      snprintf(buf, len, "%" PRIu64, v.u64);
      break;
    case DOCK_F_F64:
      memcpy(&v.f64, p, sizeof v.f64);
      snprintf(buf, len, "%.17g", v.f64);
      break;
    case DOCK_F_BOOL: snprintf(buf, len, "%s", *p ? "true" : "false"); break;
    case DOCK_F_ENUM:
      memcpy(&v.e, p, sizeof v.e);
      snprintf(buf, len, "%d", v.e);
      break;
    case DOCK_F_STRING: snprintf(buf, len, "\"%.*s\"", (int)(len > 4 ? len - 4 : 0), (const char *)p); break;
    case DOCK_F_SEQ: snprintf(buf, len, "?"); break;
  }
}

/* [bytes] of one element of a non-sequence field */
static size_t elem_size(const dock_idl_field *f) { return f->kind == DOCK_F_STRING ? f->size : f->size / (size_t)f->count; }

static bool same(const dock_idl_field *f, const unsigned char *a, const unsigned char *b)
{
  if (f->kind == DOCK_F_STRING) return strncmp((const char *)a, (const char *)b, f->size) == 0;
  if (f->kind == DOCK_F_BOOL) return (*a != 0) == (*b != 0);
  return memcmp(a, b, elem_size(f)) == 0; /* a double bit for bit: -0.0 is not 0.0, NaN's payload counts */
}

static int note(int n, replay_diff *first, const char *name, const dock_idl_field *f, const unsigned char *a,
                const unsigned char *b)
{
  if (n == 0 && first != NULL) {
    name_of(first->field, sizeof first->field, "%s", name);
    value_text(f, a, first->recorded, sizeof first->recorded);
    value_text(f, b, first->replayed, sizeof first->replayed);
    first->unit = f->unit;
  }
  return n + 1;
}

static int compare_struct(const dock_idl_struct *st, const char *prefix, const unsigned char *a, const unsigned char *b, int n,
                          replay_diff *first);

static int compare_seq(const dock_idl_field *f, const char *name, const unsigned char *a, const unsigned char *b, int n,
                       replay_diff *first)
{
  any_seq sa, sb;
  memcpy(&sa, a, sizeof sa);
  memcpy(&sb, b, sizeof sb);
  if (sa._length != sb._length) {
    if (n == 0 && first != NULL) {
      name_of(first->field, sizeof first->field, "%s._length", name);
      snprintf(first->recorded, sizeof first->recorded, "%" PRIu32, sa._length);
      snprintf(first->replayed, sizeof first->replayed, "%" PRIu32, sb._length);
      first->unit = "-";
    }
    return n + 1;
  }
  for (uint32_t i = 0; i < sa._length && i < (uint32_t)f->count; i++) {
    char at[128];
    name_of(at, sizeof at, "%s[%" PRIu32 "]", name, i);
    n = compare_struct(f->elem, at, (const unsigned char *)sa._buffer + (size_t)i * f->elem->size,
                       (const unsigned char *)sb._buffer + (size_t)i * f->elem->size, n, first);
  }
  return n;
}

static int compare_struct(const dock_idl_struct *st, const char *prefix, const unsigned char *a, const unsigned char *b, int n,
                          replay_diff *first)
{
  for (int k = 0; k < st->n_fields; k++) {
    const dock_idl_field *f = &st->fields[k];
    char name[128];
    name_of(name, sizeof name, "%s.%s", prefix, f->name);
    if (f->kind == DOCK_F_SEQ) {
      n = compare_seq(f, name, a + f->offset, b + f->offset, n, first);
      continue;
    }
    int count = f->kind == DOCK_F_STRING ? 1 : f->count;
    for (int i = 0; i < count; i++) {
      const unsigned char *pa = a + f->offset + (size_t)i * elem_size(f), *pb = b + f->offset + (size_t)i * elem_size(f);
      if (same(f, pa, pb)) continue;
      char at[140];
      if (count > 1)
        name_of(at, sizeof at, "%s[%d]", name, i);
      else
        name_of(at, sizeof at, "%s", name);
      n = note(n, first, at, f, pa, pb);
    }
  }
  return n;
}

int replay_compare(const dock_idl_struct *st, const void *rec, const void *live, replay_diff *first)
{
  return compare_struct(st, replay_short_name(st), rec, live, 0, first);
}
