/**
 * @file dock_options.h
 * @brief The flags every process of the stack takes and their defaults (their table and parser:
 *        dock_node_flags.h).
 */
#ifndef DOCK_OPTIONS_H
#define DOCK_OPTIONS_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_cli.h"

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
  dock_cli_scenario scenario; /**< --scenario FILE and every --set, as given (they point into argv) */
  int rt_priority;            /**< --rt-priority N: SCHED_FIFO priority 1-99 (0: the default scheduler) */
  const char *cpu_list;       /**< --cpu LIST: CPU affinity, e.g. "1" or "0,1" (NULL: any) */
  int lease_ms;               /**< [ms] --lease-ms N: liveliness lease of the short-lease topics (default DOCK_QOS_LEASE_MS) */
  int deadline_ms;            /**< [ms] --deadline-ms N: deadline of the periodic topics (default DOCK_QOS_DEADLINE_MS) */
} dock_node_opts;

void dock_node_opts_defaults(dock_node_opts *o);

#ifdef __cplusplus
}
#endif
#endif
