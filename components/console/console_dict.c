/* dock-console's telemetry dictionary (console_dict.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "console_derived.h"
#include "console_dict.h"

const char *console_topic_name(int topic)
{
  return topic == CONSOLE_TOPIC ? "Console" : dock_topic_info_of((dock_topic_id)topic)->name;
}

static const dock_idl_struct *struct_of(int topic)
{
  if (topic == CONSOLE_TOPIC) return &console_derived_struct;
  return dock_idl_struct_of(dock_topic_info_of((dock_topic_id)topic)->type_name);
}

/* A telemetry point: a number, a boolean, an enum, or a text short enough to show. */
static bool is_point(const dock_idl_field *f)
{
  if (f->kind == DOCK_F_SEQ) return false;
  return f->kind != DOCK_F_STRING || f->size <= CONSOLE_MAX_TEXT;
}

/* Word @p i of the field's comment if its words count its elements ("x1 v1 x2 ..."), else NULL. */
static bool element_name(const dock_idl_field *f, int i, char *out, size_t len)
{
  const char *p = f->doc;
  int n = 0;
  const char *word[64];
  size_t wlen[64];
  while (*p != '\0' && n < 64) {
    while (*p == ' ') p++;
    if (*p == '\0') break;
    word[n] = p;
    while (*p != '\0' && *p != ' ') p++;
    wlen[n] = (size_t)(p - word[n]);
    n++;
  }
  if (n != f->count || *p != '\0') return false;
  snprintf(out, len, "%.*s", (int)wlen[i], word[i]);
  return true;
}

static void add_point(console_dict *d, int topic, const dock_idl_field *f, int i)
{
  console_field *c = &d->fields[d->n++];
  c->topic = topic;
  c->f = f;
  c->index = i;
  c->text = f->kind == DOCK_F_STRING;
  if (f->count > 1 && f->kind != DOCK_F_STRING) {
    snprintf(c->key, sizeof c->key, "%s.%s[%d]", console_topic_name(topic), f->name, i);
    if (!element_name(f, i, c->name, sizeof c->name)) snprintf(c->name, sizeof c->name, "%s[%d]", f->name, i);
  } else {
    snprintf(c->key, sizeof c->key, "%s.%s", console_topic_name(topic), f->name);
    snprintf(c->name, sizeof c->name, "%s", f->name);
  }
}

int console_dict_build(console_dict *d, uint32_t docking_id, dock_error *err)
{
  memset(d, 0, sizeof *d);
  d->docking_id = docking_id;
  int cap = 0;
  for (int t = 0; t < CONSOLE_N_TOPICS; t++) {
    d->st[t] = struct_of(t);
    if (d->st[t] == NULL)
      return dock_fail(err, DOCK_ERR_STATE, "topic %s: the IDL has no struct %s", console_topic_name(t),
                       dock_topic_info_of((dock_topic_id)t)->type_name);
    for (int k = 0; k < d->st[t]->n_fields; k++) cap += d->st[t]->fields[k].count;
  }
  d->fields = calloc((size_t)cap, sizeof *d->fields);
  if (d->fields == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  for (int t = 0; t < CONSOLE_N_TOPICS; t++)
    for (int k = 0; k < d->st[t]->n_fields; k++) {
      const dock_idl_field *f = &d->st[t]->fields[k];
      if (!is_point(f)) continue;
      for (int i = 0; i < (f->kind == DOCK_F_STRING ? 1 : f->count); i++) add_point(d, t, f, i);
    }
  return DOCK_OK;
}

void console_dict_free(console_dict *d)
{
  free(d->fields);
  d->fields = NULL;
  d->n = 0;
}

const console_field *console_dict_find(const console_dict *d, const char *key)
{
  for (int i = 0; i < d->n; i++)
    if (strcmp(d->fields[i].key, key) == 0) return &d->fields[i];
  return NULL;
}

/* A double as the shortest text that reads back to it bit for bit (%.17g): cJSON's own printing
 * rounds to 15 digits when they compare equal within an epsilon, and a plot would differ from the
 * recording in the last bits. Not finite: null (JSON has no NaN). */
static cJSON *double_json(const unsigned char *p)
{
  double v;
  memcpy(&v, p, sizeof v);
  if (!isfinite(v)) return cJSON_CreateNull();
  char text[32];
  snprintf(text, sizeof text, "%.17g", v);
  return cJSON_CreateRaw(text);
}

cJSON *console_field_json(const console_field *c, const void *sample)
{
  const unsigned char *p = (const unsigned char *)sample + c->f->offset + (size_t)c->index * (c->f->size / (size_t)c->f->count);
  switch (c->f->kind) {
    case DOCK_F_U32: {
      uint32_t v;
      memcpy(&v, p, sizeof v);
      return cJSON_CreateNumber(v);
    }
    case DOCK_F_I32: {
      int32_t v;
      memcpy(&v, p, sizeof v);
      return cJSON_CreateNumber(v);
    }
    case DOCK_F_I64: {
      int64_t v;
      memcpy(&v, p, sizeof v);
      return cJSON_CreateNumber((double)v);
    }
    case DOCK_F_U64: {
      uint64_t v;
      memcpy(&v, p, sizeof v);
      return cJSON_CreateNumber((double)v);
    }
    case DOCK_F_F64: return double_json(p);
    case DOCK_F_BOOL: return cJSON_CreateNumber(*p ? 1 : 0);
    case DOCK_F_ENUM: {
      int v;
      memcpy(&v, p, sizeof v);
      return cJSON_CreateNumber(v);
    }
    case DOCK_F_STRING: {
      char s[CONSOLE_MAX_TEXT + 1];
      snprintf(s, sizeof s, "%.*s", (int)c->f->size, (const char *)p);
      return cJSON_CreateString(s);
    }
    default: return cJSON_CreateNull();
  }
}

static const char *format_of(const console_field *c)
{
  if (c->text) return "string";
  if (c->f->kind == DOCK_F_F64) return "float";
  return c->f->kind == DOCK_F_BOOL ? "boolean" : "integer";
}

static cJSON *qos_json(int topic)
{
  cJSON *q = cJSON_CreateObject();
  if (topic == CONSOLE_TOPIC) {
    cJSON_AddStringToObject(q, "derived", "by dock-console from the topics it reads");
    return q;
  }
  const dock_topic_info *t = dock_topic_info_of((dock_topic_id)topic);
  cJSON_AddStringToObject(q, "reliability", t->reliable ? "RELIABLE" : "BEST_EFFORT");
  cJSON_AddStringToObject(q, "durability", t->transient_local ? "TRANSIENT_LOCAL" : "VOLATILE");
  cJSON_AddNumberToObject(q, "history_depth", t->history_depth);
  cJSON_AddNumberToObject(q, "deadline_ms", t->deadline_ms);
  cJSON_AddNumberToObject(q, "lease_ms", t->lease_ms);
  cJSON_AddStringToObject(q, "writers", t->writers);
  cJSON_AddStringToObject(q, "readers", t->readers);
  return q;
}

static cJSON *topic_json(const console_dict *d, int topic)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "name", console_topic_name(topic));
  cJSON_AddStringToObject(o, "type", d->st[topic]->type_name);
  cJSON_AddItemToObject(o, "qos", qos_json(topic));
  cJSON *fs = cJSON_AddArrayToObject(o, "fields");
  for (int i = 0; i < d->n; i++) {
    const console_field *c = &d->fields[i];
    if (c->topic != topic) continue;
    cJSON *f = cJSON_CreateObject();
    cJSON_AddStringToObject(f, "key", c->key);
    cJSON_AddStringToObject(f, "name", c->name);
    cJSON_AddStringToObject(f, "field", c->f->name);
    cJSON_AddStringToObject(f, "unit", c->f->unit);
    cJSON_AddStringToObject(f, "format", format_of(c));
    cJSON_AddStringToObject(f, "doc", c->f->doc);
    cJSON_AddItemToArray(fs, f);
  }
  return o;
}

cJSON *console_dict_json(const console_dict *d, const char *source)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "docking_id", d->docking_id);
  cJSON_AddStringToObject(o, "source", source);
  cJSON *ts = cJSON_AddArrayToObject(o, "topics");
  for (int t = 0; t < CONSOLE_N_TOPICS; t++) cJSON_AddItemToArray(ts, topic_json(d, t));
  return o;
}
