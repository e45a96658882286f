/**
 * @file dock_node_flags.h
 * @brief The flags every DDS process takes (--domain, --dds-config, ...), as one dock_opt table
 *        whose base is a dock_node_opts.
 *
 * The executor parses a component's flags with it (dock_node_parse_flags: the component's own
 * table, the scenario flags, these, --help and --version), and so do the tools (dock-launch,
 * dock-doctor, dock-echo) and the test programs, each with its own table beside it.
 */
#ifndef DOCK_NODE_FLAGS_H
#define DOCK_NODE_FLAGS_H

#include "dock_opt.h"
#include "dock_options.h"

/** --domain, --dds-config, --security-dir, --time, --docking-id, --startup-timeout, --step-timeout,
 *  --rt-priority, --cpu, --lease-ms, --deadline-ms; base: a dock_node_opts (dock_node_opts_defaults first). */
extern const dock_opt dock_node_flag_opts[];

/**
 * Parse argv with a program's own table @p own (its base @p own_base; NULL: none), then the
 * scenario flags (into o->scenario; o->scenario_given), the node flags and --help / --version,
 * after dock_node_opts_defaults(@p o); @p res (may be NULL) as dock_opt_parse's. Not thread-safe (dock_opt_parse): threads serialize calls.
 * @return DOCK_OPT_GO to go on, else the exit status (dock_opt_parse).
 */
int dock_node_parse_flags(const dock_opt_program *prog, const dock_opt *own, void *own_base, int argc, char **argv,
                          dock_node_opts *o, dock_opt_result *res);

#endif
