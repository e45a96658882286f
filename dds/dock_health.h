/**
 * @file dock_health.h
 * @brief A node's life as its peers see it: ComponentHealth from STARTING to DONE or FAILED, and
 *        the exit status of its end.
 */
#ifndef DOCK_HEALTH_H
#define DOCK_HEALTH_H

#include "dock_participant.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Choose the Cyclone configuration (flag, else CYCLONEDDS_URI, else the built-in loopback
 * one), create the participant, the health writer, the waitset.
 * @return DOCK_OK or a negative status (message logged): DOCK_ERR_BAD_PARAM for DDS Security
 *         credentials whose validity has not begun by this host's clock (bad input: exit 2).
 */
int dock_node_init(dock_node *n, const char *name, Docking_ComponentId component, const dock_node_opts *opt);

/** Publish the health state (logged when it changes). */
void dock_node_health(dock_node *n, Docking_HealthState state, int64_t step, double t, const char *detail);

/**
 * End the process's life cycle: DONE (rc == DOCK_OK, with @p done_detail), stopped by a signal,
 * or FAILED; deletes the participant. @return the exit status (see the top of this file).
 */
int dock_node_finish(dock_node *n, int rc, int64_t step, double t, const char *done_detail);

#ifdef __cplusplus
}
#endif
#endif
