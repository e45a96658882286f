/**
 * @file dock_endpoints.h
 * @brief A node's readers and writers with the QoS table's settings and the docking filter, their
 *        QoS-event listeners (incompatible QoS, missed deadlines), and the names of their matches.
 */
#ifndef DOCK_ENDPOINTS_H
#define DOCK_ENDPOINTS_H

#include "dock_participant.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A reader / writer of topic @p id with the table's QoS; readers join the node's waitset. */
dds_entity_t dock_node_reader(dock_node *n, dock_topic_id id);
dds_entity_t dock_node_writer(dock_node *n, dock_topic_id id);
/** A reader that is not in the waitset (it is polled, or read once). */
dds_entity_t dock_node_reader_unattached(dock_node *n, dock_topic_id id);
/** A reader that only watches its writers' liveliness: BEST_EFFORT, so that a killed reader never
 * holds back the writer (Cyclone throttles a reliable writer on a reader that acknowledges nothing
 * until that reader's lease expires); not in the waitset for data (its status wakes it). */
dds_entity_t dock_node_reader_liveliness(dock_node *n, dock_topic_id id);
/** A reader as dock_node_reader, but KEEP_ALL whatever the table's depth (the recorder's). */
dds_entity_t dock_node_reader_keep_all(dock_node *n, dock_topic_id id);

/** Wait on the node's waitset for at most @p timeout (its stop guard condition wakes it). */
void dock_node_wait(dock_node *n, dds_duration_t timeout);

/** The name of a QoS policy id ("RELIABILITY", ...). */
const char *dock_qos_policy_name(dds_qos_policy_id_t id);

/** Comma-separated names of the endpoints matched with @p e ("nobody" if none).
 * @return how many are matched, -1 if @p e is not a reader or writer. */
int dock_node_describe_matches(dds_entity_t e, char *buf, size_t len);

/** The current matches of reader or writer @p e (@p is_reader says which it is), -1 if neither. */
int dock_node_match_count(dds_entity_t e, bool *is_reader);

/** The name of the topic of reader or writer @p e, in @p buf. @return @p buf. */
const char *dock_node_topic_name(dds_entity_t e, char *buf, size_t len);

/** The name of the writer @p wr matched with reader @p rd (its user data, else its GUID prefix). */
void dock_node_writer_name(dds_entity_t rd, dds_instance_handle_t wr, char *buf, size_t len);

/** Log one line per endpoint: its topic and the peers it is matched with (dock_node_wait_matched
 * does this when the matches are complete). */
void dock_node_log_matched(const dock_node *n, const dds_entity_t *ents, int n_ents);

#ifdef __cplusplus
}
#endif
#endif
