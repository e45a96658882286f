/**
 * @file dock_node_flags.h
 * @brief The flags every DDS process takes (--domain, --dds-config, ...), as one dock_opt table
 *        whose base is a dock_node_opts.
 *
 * The tools (dock-launch, dock-doctor, dock-echo) declare them through this table; dds/dock_node.c
 * still parses them for the components with dock_node_parse_common(), until it moves onto this
 * table (docs/framework.md, "Options"): then this file moves into dds/ and that parser goes.
 */
#ifndef DOCK_NODE_FLAGS_H
#define DOCK_NODE_FLAGS_H

#include "dock_node.h"
#include "dock_opt.h"

/** --domain, --dds-config, --security-dir, --time, --docking-id, --startup-timeout, --step-timeout,
 *  --rt-priority, --cpu, --lease-ms, --deadline-ms; base: a dock_node_opts (dock_node_opts_defaults first). */
extern const dock_opt dock_node_flag_opts[];

#endif
