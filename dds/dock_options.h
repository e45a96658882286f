/**
 * @file dock_options.h
 * @brief The flags every process of the stack takes: their defaults, parser and usage text.
 */
#ifndef DOCK_OPTIONS_H
#define DOCK_OPTIONS_H

#include <getopt.h>
#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum dock_time_mode { DOCK_TIME_LOCKSTEP = 0, DOCK_TIME_REALTIME = 1 } dock_time_mode;

/** The flags every process takes (besides --scenario / --set). */
typedef struct dock_node_opts {
  int domain;                 /**< --domain N (default 0) */
  const char *dds_config;     /**< --dds-config FILE */
  const char *security_dir;   /**< --security-dir DIR: DIR/<role>/cyclonedds.xml added last */
  const char *security_role;  /**< the role whose identity --security-dir gives (NULL: the program's own) */
  dock_time_mode time_mode;   /**< --time lockstep|realtime */
  uint32_t docking_id;        /**< --docking-id N (default 1) */
  double startup_timeout;     /**< [s] --startup-timeout S: discovery, scenario, matches (default 30) */
  double step_timeout;        /**< [s] --step-timeout S: silence during the run (default 10) */
  bool scenario_given;        /**< a --scenario or --set was given */
  int rt_priority;            /**< --rt-priority N: SCHED_FIFO priority 1-99 (0: the default scheduler) */
  const char *cpu_list;       /**< --cpu LIST: CPU affinity, e.g. "1" or "0,1" (NULL: any) */
  int lease_ms;               /**< [ms] --lease-ms N: liveliness lease of the short-lease topics (default DOCK_QOS_LEASE_MS) */
  int deadline_ms;            /**< [ms] --deadline-ms N: deadline of the periodic topics (default DOCK_QOS_DEADLINE_MS) */
} dock_node_opts;

void dock_node_opts_defaults(dock_node_opts *o);

/**
 * Parse argv[i] if it is a common or scenario flag.
 * @return slots consumed (1 or 2), 0 if not one, -1 on a bad value (message printed).
 */
int dock_node_parse_common(const char *prog, int argc, char **argv, int i, dock_node_opts *o);

/**
 * A program's common argument at argv[i]: a common flag (dock_node_parse_common), --version, or
 * --help / -h (@p usage(@p ctx) prints the text).
 * @return the slots taken (1 or 2); 0 if argv[i] is none of those; -1 to exit now with
 *         *exit_status (0 after --version or --help; 2 after a bad value, its message printed).
 */
int dock_node_parse_program_arg(const char *prog, int argc, char **argv, int i, dock_node_opts *o,
                                void (*usage)(void *ctx), void *ctx, int *exit_status);

/** Usage text of the common flags. */
const char *dock_node_common_usage(void);

/** Parse argv with the common flags only (no options of its own besides --help, which prints
 * @p usage_text). @return -1 to go on, else the exit status. */
int dock_node_parse_simple(const char *prog, int argc, char **argv, const char *usage_text, dock_node_opts *o);

/** The options dock_node_parse_common() takes, for dock_cli_getopt(). */
extern const struct option dock_node_common_options[];

#ifdef __cplusplus
}
#endif
#endif
