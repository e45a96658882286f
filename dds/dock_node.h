/**
 * @file dock_node.h
 * @brief What every DDS process of the stack shares: the common flags, the Cyclone
 *        configuration (loopback-only unless told otherwise), the participant, readers and
 *        writers with the table's QoS, one waitset, the stop flag, the log and the health topic.
 *
 * A node maps topics to library calls; it holds no physics.
 *
 * Exit statuses: dock_exit.h.
 */
#ifndef DOCK_NODE_H
#define DOCK_NODE_H

/* What a node or a tool of the stack includes: the framework's phases, each its own header
 * (dds/ itself includes the one it needs, never this). */
#include "dock_endpoints.h"
#include "dock_gates.h"
#include "dock_health.h"
#include "dock_log.h"
#include "dock_node_flags.h"
#include "dock_options.h"
#include "dock_participant.h"

#endif
