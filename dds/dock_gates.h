/**
 * @file dock_gates.h
 * @brief The start gates: the scenario, the plan, the matches and the peers heard from before a
 *        node's loop starts.
 */
#ifndef DOCK_GATES_H
#define DOCK_GATES_H

#include "dock_participant.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Wait for the scenario on ScenarioParams; parse it. If @p local is not NULL (the process
 * was given scenario flags), the two must have the same values.
 * @return DOCK_OK, or a negative status (message logged). @p hash receives its hash.
 */
int dock_node_wait_scenario(dock_node *n, dds_entity_t reader, const dock_params *local, dock_params *p, uint64_t *hash);

/**
 * Wait for the ApproachPlan of the scenario with @p hash (a late joiner gets it: TRANSIENT_LOCAL).
 * @return DOCK_OK with @p plan filled, or DOCK_ERR_STATE (stopped, or none within the start-up
 *         timeout; logged).
 */
int dock_node_wait_plan(dock_node *n, dds_entity_t reader, uint64_t hash, Docking_ApproachPlan *plan);

/**
 * Wait until each of @p ents (readers or writers) has at least one match; then, with a
 * @p health_reader (0: none), until every writer matched with a RELIABLE VOLATILE reader of
 * @p ents is heard from on ComponentHealth (dock_heard: it has matched that reader too; the
 * health reader must be created after those readers), and each component in @p peers reports
 * RUNNING there. The health samples are read, not taken; or, with the node's health_ledger
 * set, taken into it, and its entries judged (each writer's newest sample: no one can push a
 * writer's RUNNING out of the reader's history).
 * @return DOCK_OK, or a negative status naming what never appeared.
 */
/** [-] ComponentHealth samples read at once: 8 kept per component, and a few components more than ours */
#define DOCK_HEALTH_READ_MAX 64
struct dock_health_ledger;
/** Take every sample of @p health_reader (KEEP_ALL) into @p ledger: the valid ones of our docking
 * (@p docking_id), each the newest of its writer. @return how many were noted, or < 0 on a DDS
 * error. */
int dock_node_pull_health(dds_entity_t health_reader, uint32_t docking_id, struct dock_health_ledger *ledger);
/** Read (never take) up to DOCK_HEALTH_READ_MAX samples of @p health_reader into @p samples, our
 * own copies (not a loan). @return how many, or < 0 on a DDS error. */
int dock_node_read_health(dds_entity_t health_reader, Docking_ComponentHealth samples[DOCK_HEALTH_READ_MAX],
                          dds_sample_info_t info[DOCK_HEALTH_READ_MAX]);
int dock_node_wait_matched(dock_node *n, const dds_entity_t *ents, int n_ents, dds_entity_t health_reader,
                           const Docking_ComponentId *peers, int n_peers);


/** [s] after how long dock_node_wait_matched warns (once) about an endpoint that has not matched:
 * min(5, startup_timeout / 2). */
double dock_node_match_warn_after(const dock_node *n);

#ifdef __cplusplus
}
#endif
#endif
