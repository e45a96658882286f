/**
 * @file console_dict.h
 * @brief dock-console's telemetry dictionary: every numeric (and short text) field of every topic
 *        of the QoS table, taken from the generated IDL field table (idl/dock_idl_fields.h) with
 *        its unit, plus the console's own derived points (CONSOLE_TOPIC). Nothing here is typed
 *        twice: a topic's fields and units are the IDL's, its QoS is the table's.
 */
#ifndef CONSOLE_DICT_H
#define CONSOLE_DICT_H

#include <stdbool.h>
#include <stdint.h>

#include <cJSON.h>

#include "dock_idl_fields.h"
#include "dock_qos.h"
#include "dock_status.h"

/** The console's derived points are a topic of their own, after the QoS table's. */
#define CONSOLE_TOPIC DOCK_T_COUNT
#define CONSOLE_N_TOPICS (DOCK_T_COUNT + 1)
/** [bytes] a text field longer than this (ScenarioParams.ini) is no telemetry point */
#define CONSOLE_MAX_TEXT 257

/** One telemetry point: a field of a topic, or one element of an array field. */
typedef struct console_field {
  int topic; /**< dock_topic_id, or CONSOLE_TOPIC */
  const dock_idl_field *f;
  int index;     /**< [-] the array element (0 for a scalar) */
  char key[96];  /**< "LatchSensor.p", "PlantTruth.x[2]": the point's id in every request */
  char name[64]; /**< "p", "x2" (an array's element is named by its comment's words if they count its elements) */
  bool text;     /**< a string (formatted as text), else a number */
} console_field;

typedef struct console_dict {
  console_field *fields;
  int n;
  const dock_idl_struct *st[CONSOLE_N_TOPICS]; /**< each topic's struct (NULL: the IDL has none) */
  uint32_t docking_id;
} console_dict;

/** Build the dictionary of docking @p docking_id. @return DOCK_OK or DOCK_ERR_STATE (a topic of the table has no IDL struct). */
int console_dict_build(console_dict *d, uint32_t docking_id, dock_error *err);
void console_dict_free(console_dict *d);

/** The topic's name ("LatchSensor", "Console"). */
const char *console_topic_name(int topic);

/** The point with @p key, or NULL. */
const console_field *console_dict_find(const console_dict *d, const char *key);

/** The point's value in @p sample (its topic's C struct) as JSON (a number, a bool as 0/1, or a string). */
cJSON *console_field_json(const console_field *f, const void *sample);

/** The dictionary as JSON (the format is docs/console.md's): @p source says "live" or the recording. */
cJSON *console_dict_json(const console_dict *d, const char *source);

#endif
