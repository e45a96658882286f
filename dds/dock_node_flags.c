/* The node flags as a dock_opt table, and the one parse of a node's command line (dock_node_flags.h). */
#include "dock_node_flags.h"

#include <stddef.h>
#include <stdio.h>

#include "dock_qos.h"
#include "dock_rt.h"

/* DOCK_OPT_ENUM stores an int */
_Static_assert(sizeof(dock_time_mode) == sizeof(int), "dock_time_mode is stored as an int");

static const char *const time_words[] = {"lockstep", "realtime", NULL}; /* DOCK_TIME_LOCKSTEP, _REALTIME */

static int check_cpus(const char *value, void *dest, char *why, size_t len)
{
  if (dock_rt_parse_cpus(value, NULL) != 0) {
    snprintf(why, len, "expected a list of CPU numbers such as 1 or 0,1 or 0-1");
    return -1;
  }
  *(const char **)dest = value;
  return 0;
}

#define NODE(field) .offset = offsetof(dock_node_opts, field)

const dock_opt dock_node_flag_opts[] = {
    /* 232 is the largest domain id the default port mapping allows */
    {.name = "domain", .kind = DOCK_OPT_INT, .arg = "N", NODE(domain), .min = 0, .max = 232, .help = "DDS domain id (default 0)"},
    {.name = "dds-config",
     .kind = DOCK_OPT_FILE,
     .arg = "FILE",
     NODE(dds_config),
     .help = "Cyclone DDS XML config, added after $CYCLONEDDS_URI (Cyclone merges the list:\n"
             "FILE wins where both set a value); neither: a built-in loopback-only one"},
    {.name = "security-dir",
     .kind = DOCK_OPT_STRING,
     .arg = "DIR",
     NODE(security_dir),
     .help = "DDS Security: add DIR/<program>/cyclonedds.xml, this role's whole config (identity,\n"
             "permissions, governance, network; dock-keystore host lays one out)"},
    {.name = "time",
     .kind = DOCK_OPT_ENUM,
     .arg = "MODE",
     NODE(time_mode),
     .words = time_words,
     .help = "lockstep (default) or realtime"},
    {.name = "docking-id",
     .kind = DOCK_OPT_UINT32,
     .arg = "N",
     NODE(docking_id),
     .min = 0,
     .max = 4294967295.0,
     .help = "docking instance key (default 1)"},
    {.name = "startup-timeout",
     .kind = DOCK_OPT_REAL,
     .arg = "S",
     NODE(startup_timeout),
     .min = 0,
     .max = 1e6,
     .what = "seconds",
     .help = "give up if peers do not appear within S seconds (default 30;\n"
             "0: wait for as long as it takes, as the installed units do)"},
    {.name = "step-timeout",
     .kind = DOCK_OPT_REAL,
     .arg = "S",
     NODE(step_timeout),
     .min = 0,
     .max = 1e6,
     .flags = DOCK_OPT_MIN_OPEN,
     .what = "seconds",
     .help = "give up after S seconds without an expected sample (default 10)"},
    {.name = "rt-priority",
     .kind = DOCK_OPT_INT,
     .arg = "N",
     NODE(rt_priority),
     .min = 1,
     .max = 99,
     .help = "run at SCHED_FIFO priority N (1-99), memory locked (default: normal scheduling)"},
    {.name = "cpu",
     .kind = DOCK_OPT_CALL,
     .arg = "LIST",
     NODE(cpu_list),
     .check = check_cpus,
     .help = "run on these CPUs only, e.g. 1 or 0,1 (default: any)"},
    /* at least 10 ms: the loop asserts every lease / 5 and wakes every lease / 10 */
    {.name = "lease-ms",
     .kind = DOCK_OPT_INT,
     .arg = "N",
     NODE(lease_ms),
     .min = DOCK_QOS_LEASE_MIN_MS,
     .max = DOCK_QOS_LEASE_MAX_MS,
     .help = "liveliness lease of the command, sensor and status topics (default 100; every\n"
             "node of a docking must have the same: a reader asking a shorter one than its\n"
             "writer offers does not match, and says so)"},
    {.name = "deadline-ms",
     .kind = DOCK_OPT_INT,
     .arg = "N",
     NODE(deadline_ms),
     .min = 1,
     .max = DOCK_QOS_LEASE_MAX_MS,
     .help = "deadline of the periodic topics, a diagnostic (default 10; the same on every node)"},
    {0}};

int dock_node_parse_flags(const dock_opt_program *prog, const dock_opt *own, void *own_base, int argc, char **argv,
                          dock_node_opts *o, dock_opt_result *res)
{
  dock_node_opts_defaults(o);
  const dock_opt_table t[] = {{own ? own : dock_opt_none, own_base},
                              {dock_cli_scenario_opts, &o->scenario},
                              {dock_node_flag_opts, o},
                              {dock_opt_standard, NULL}};
  int st = dock_opt_parse(prog, t, 4, argc, argv, res);
  o->scenario_given = dock_cli_scenario_given(&o->scenario);
  return st;
}
