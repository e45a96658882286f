/**
 * @file dock_qos.h
 * @brief The QoS of every docking topic, in one table.
 *
 * Every reader and writer of the stack takes its QoS from here; docs/dds-topics.md is the
 * Markdown that dock_qos_write_markdown() prints (a CTest fails if the two drift).
 */
#ifndef DOCK_QOS_H
#define DOCK_QOS_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include <dds/dds.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum dock_topic_id {
  DOCK_T_SCENARIO_PARAMS,
  DOCK_T_APPROACH_PLAN,
  DOCK_T_THRUST_COMMAND,
  DOCK_T_ACTUATOR_COMMAND,
  DOCK_T_PROBE_SENSOR,
  DOCK_T_LATCH_SENSOR,
  DOCK_T_RELNAV_SENSOR,
  DOCK_T_PLANT_TRUTH,
  DOCK_T_LATCH_STATUS,
  DOCK_T_COMPONENT_HEALTH,
  DOCK_T_FAULT_REPORT,
  DOCK_T_COUNT
} dock_topic_id;

/** One row of the table. Durations in milliseconds; 0 means infinite. */
typedef struct dock_topic_info {
  const char *name; /**< topic name on the wire */
  const dds_topic_descriptor_t *desc;
  const char *type_name; /**< IDL type, for the docs */
  bool reliable;         /**< RELIABLE, else BEST_EFFORT */
  bool transient_local;  /**< TRANSIENT_LOCAL, else VOLATILE */
  int history_depth;     /**< KEEP_LAST depth; 0 = KEEP_ALL */
  int deadline_ms;       /**< [ms] 0: none */
  int lease_ms;          /**< [ms] AUTOMATIC liveliness lease, 0: infinite */
  const char *writers;   /**< who publishes it */
  const char *readers;   /**< who reads it */
  const char *why;       /**< reason for the QoS, one line */
  bool lease_manual;     /**< liveliness MANUAL_BY_TOPIC (each write, and the node's loop when idle, assert it), else AUTOMATIC */
} dock_topic_info;

/** [ms] how long a KEEP_ALL writer may block on a slow reader before write() fails. */
#define DOCK_QOS_MAX_BLOCKING_MS 10000

/* The periodic topics' deadline and liveliness lease are counted in control periods of the
 * nominal dt_control (1 ms, the default; docs/fault-tolerance.md). */
#define DOCK_QOS_CONTROL_PERIOD_MS 1
/** [periods] a periodic topic that misses this many periods is late (a diagnostic). */
#define DOCK_QOS_DEADLINE_PERIODS 10
/** [periods] AUTOMATIC liveliness lease of the command, sensor and status topics: a writer
 * that is gone (process killed, link cut) is declared not alive within this. */
#define DOCK_QOS_LEASE_PERIODS 100
#define DOCK_QOS_DEADLINE_MS (DOCK_QOS_DEADLINE_PERIODS * DOCK_QOS_CONTROL_PERIOD_MS)
#define DOCK_QOS_LEASE_MS (DOCK_QOS_LEASE_PERIODS * DOCK_QOS_CONTROL_PERIOD_MS)
/** [ms] the range a deployment may set the lease in (--lease-ms) */
#define DOCK_QOS_LEASE_MIN_MS 10
#define DOCK_QOS_LEASE_MAX_MS 60000

const dock_topic_info *dock_topic_info_of(dock_topic_id id);

/** A new QoS object for readers and writers of topic @p id of docking @p docking_id: the table's
 * row and the docking's partition (caller deletes it). */
dds_qos_t *dock_qos_create(dock_topic_id id, uint32_t docking_id);

/** Every endpoint of docking N is in the partition "docking-N" (PARTITION QoS, which Cyclone
 * gives the endpoint's implicit publisher or subscriber): dockings that share a domain never match
 * each other's readers and writers, so each one's liveliness, matches and deadlines are its own
 * (issue 10). */
#define DOCK_QOS_PARTITION_FORMAT "docking-%u"

/** The partition name of docking @p docking_id into @p buf. */
void dock_qos_partition(uint32_t docking_id, char *buf, size_t len);

/** A deployment's timing (--lease-ms, --deadline-ms) on QoS @p q of topic @p id: the lease of
 * the short-lease rows, the deadline of the rows with one; the other rows keep the table's. */
void dock_qos_set_timing(dds_qos_t *q, dock_topic_id id, int lease_ms, int deadline_ms);

/** The table as Markdown (docs/dds-topics.md). */
void dock_qos_write_markdown(FILE *out);

#ifdef __cplusplus
}
#endif
#endif
