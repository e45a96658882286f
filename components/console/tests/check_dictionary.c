/*
 * The console's dictionary (as it served it, the JSON file given) against the generated IDL field
 * table (dock_idl_fields.h, from the .idl files at build time) and the QoS table: every topic of the
 * table is there, and every numeric member of its struct (each element of an array) is a point with
 * the IDL's unit and the console's docking id. Nothing here lists a field by hand.
 * usage: check_dictionary DICTIONARY.json DOCKING_ID. Exit 0 all there, 1 not (each miss printed).
 */
#include <cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_idl_fields.h"
#include "dock_qos.h"
#include "dock_exit.h"

static bool numeric(dock_field_kind k) { return k != DOCK_F_STRING && k != DOCK_F_SEQ; }

static const cJSON *topic_named(const cJSON *dict, const char *name)
{
  const cJSON *t;
  cJSON_ArrayForEach(t, cJSON_GetObjectItem(dict, "topics")) if (strcmp(cJSON_GetStringValue(cJSON_GetObjectItem(t, "name")),
                                                                        name) == 0) return t;
  return NULL;
}

/* @return the misses of point @p key (0 or 1), printed */
static int check_point(const cJSON *topic, const char *key, const char *unit)
{
  const cJSON *f;
  cJSON_ArrayForEach(f, cJSON_GetObjectItem(topic, "fields"))
  {
    if (strcmp(cJSON_GetStringValue(cJSON_GetObjectItem(f, "key")), key) != 0) continue;
    const char *u = cJSON_GetStringValue(cJSON_GetObjectItem(f, "unit"));
    if (u != NULL && strcmp(u, unit) == 0) return 0;
    printf("MISS %s: unit '%s', the IDL says '%s'\n", key, u ? u : "(none)", unit);
    return 1;
  }
  printf("MISS %s [%s]: not in the dictionary\n", key, unit);
  return 1;
}

static int check_topic(const cJSON *dict, dock_topic_id id, int *points)
{
  const dock_topic_info *q = dock_topic_info_of(id);
  const dock_idl_struct *st = dock_idl_struct_of(q->type_name);
  const cJSON *t = topic_named(dict, q->name);
  if (st == NULL || t == NULL) {
    printf("MISS topic %s (%s): %s\n", q->name, q->type_name, st ? "not in the dictionary" : "no IDL struct");
    return 1;
  }
  int miss = 0;
  for (int k = 0; k < st->n_fields; k++) {
    const dock_idl_field *f = &st->fields[k];
    if (!numeric(f->kind)) continue;
    for (int i = 0; i < f->count; i++) {
      char key[160];
      if (f->count > 1)
        snprintf(key, sizeof key, "%s.%s[%d]", q->name, f->name, i);
      else
        snprintf(key, sizeof key, "%s.%s", q->name, f->name);
      miss += check_point(t, key, f->unit);
      (*points)++;
    }
  }
  return miss;
}

int main(int argc, char **argv)
{
  if (argc != 3) {
    fprintf(stderr, "usage: check_dictionary DICTIONARY.json DOCKING_ID\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  FILE *in = fopen(argv[1], "rb");
  static char text[1 << 22];
  size_t n = in ? fread(text, 1, sizeof text - 1, in) : 0;
  if (in) fclose(in);
  text[n] = '\0';
  cJSON *dict = cJSON_Parse(text);
  if (dict == NULL) {
    printf("FAIL: %s is no JSON\n", argv[1]);
    return DOCK_EXIT_FAILURE;
  }
  int miss = 0, points = 0;
  const cJSON *id = cJSON_GetObjectItem(dict, "docking_id");
  if (!cJSON_IsNumber(id) || id->valuedouble != atof(argv[2])) {
    printf("MISS docking_id: %s, expected %s\n", cJSON_IsNumber(id) ? "another" : "none", argv[2]);
    miss++;
  }
  for (int t = 0; t < DOCK_T_COUNT; t++) miss += check_topic(dict, (dock_topic_id)t, &points);
  cJSON_Delete(dict);
  if (miss > 0) {
    printf("FAIL: %d of the IDL's %d numeric points missing or with another unit\n", miss, points);
    return DOCK_EXIT_FAILURE;
  }
  printf("ok: all %d numeric points of the %d topics, each with the IDL's unit\n", points, (int)DOCK_T_COUNT);
  return DOCK_EXIT_OK;
}
