/**
 * @file dock_doctor.h
 * @brief dock-doctor's rules (private to the program): what the one QoS table (dds/dock_qos.c)
 *        expects of each topic, and why a writer and a reader that were discovered do not match.
 */
#ifndef DOCK_DOCTOR_H
#define DOCK_DOCTOR_H

#include <stdbool.h>
#include <stdio.h>

#include <dds/dds.h>

#include "dock_qos.h"

/** The QoS policies dock-doctor compares, decoded from a discovered (or local) QoS object. */
typedef struct doctor_qos {
  dds_reliability_kind_t reliability;
  dds_durability_kind_t durability;
  dds_history_kind_t history;
  int32_t depth;
  dds_duration_t deadline;
  dds_liveliness_kind_t liveliness;
  dds_duration_t lease;
  dds_ownership_kind_t ownership;
  dds_destination_order_kind_t dest_order;
  uint32_t n_partitions;
  char **partitions; /**< NULL if none (the default partition "") */
  uint32_t n_repr;
  dds_data_representation_id_t repr[4];
} doctor_qos;

/** Decode @p q (the DDS defaults for what it does not carry; @p is_writer: a writer's default
 * reliability is RELIABLE, a reader's BEST_EFFORT). Free with doctor_qos_fini. */
void doctor_qos_from(doctor_qos *d, const dds_qos_t *q, bool is_writer);
void doctor_qos_fini(doctor_qos *d);

/** "RELIABLE TRANSIENT_LOCAL KEEP_LAST 1 deadline 50 ms lease 2000 ms" */
void doctor_qos_text(const doctor_qos *d, bool with_history, char *buf, size_t len);

/**
 * Why writer @p w and reader @p r of one topic do not match, in one sentence (the first reason
 * found, with the policy and both values), or NULL-length text when they are compatible.
 * @return true if they match.
 */
bool doctor_explain_match(const char *w_name, const char *w_type, const doctor_qos *w, const char *r_name, const char *r_type,
                          const doctor_qos *r, char *why, size_t len);

/**
 * Where an endpoint's QoS differs from the table's row for its topic, in one sentence.
 * @return true if it is as documented.
 */
bool doctor_check_documented(dock_topic_id id, const doctor_qos *d, bool is_writer, char *why, size_t len);

/** The components named in a table cell ("dock-plant, dock-gnc", "all", "every process"). */
int doctor_components_in(const char *cell, const char *exclude, const char **out, int max);

/** Extensibility of a descriptor: "final", "appendable" or "mutable". */
const char *doctor_extensibility(const dds_topic_descriptor_t *d);
/** The key fields of a descriptor, comma-separated. */
void doctor_keys_text(const dds_topic_descriptor_t *d, char *buf, size_t len);

/** docs/conformance.md's generated block: each topic with type, keys, extensibility, QoS, writers, readers. */
void doctor_write_conformance_markdown(FILE *out);

#endif
