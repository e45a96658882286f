/* The common flags (dock_options.h). */
#include "dock_options.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>
#include <unistd.h>

#include "dock_cli.h"
#include "dock_exit.h"
#include "dock_qos.h"
#include "dock_rt.h"
#include "dock_version.h"

void dock_node_opts_defaults(dock_node_opts *o)
{
  memset(o, 0, sizeof *o);
  o->domain = 0;
  o->time_mode = DOCK_TIME_LOCKSTEP;
  o->docking_id = 1;
  o->startup_timeout = 30;
  o->step_timeout = 10;
  o->lease_ms = DOCK_QOS_LEASE_MS;
  o->deadline_ms = DOCK_QOS_DEADLINE_MS;
}

static int parse_long(const char *prog, const char *flag, const char *s, long lo, long hi, long *v)
{
  char *end = NULL;
  errno = 0;
  long x = strtol(s, &end, 10);
  if (end == s || *end != '\0' || errno != 0 || x < lo || x > hi) {
    fprintf(stderr, "%s: %s '%s': expected an integer in [%ld, %ld]\n", prog, flag, s, lo, hi);
    return -1;
  }
  *v = x;
  return 0;
}

static int parse_seconds(const char *prog, const char *flag, const char *s, double *v)
{
  char *end = NULL;
  double x = strtod(s, &end);
  if (end == s || *end != '\0' || !(x > 0) || x > 1e6) {
    fprintf(stderr, "%s: %s '%s': expected a positive number of seconds\n", prog, flag, s);
    return -1;
  }
  *v = x;
  return 0;
}

int dock_node_parse_common(const char *prog, int argc, char **argv, int i, dock_node_opts *o)
{
  int w = dock_cli_scenario_flag_width(argc, argv, i);
  if (w == 1) {
    fprintf(stderr, "%s: %s: missing its value\n", prog, argv[i]);
    return -1;
  }
  if (w == 2) {
    o->scenario_given = true;
    return 2;
  }
  const char *f = argv[i];
  static const char *const valued[] = {"--domain", "--dds-config", "--security-dir", "--time", "--docking-id", "--startup-timeout",
                                       "--step-timeout", "--rt-priority", "--cpu", "--lease-ms",
                                       "--deadline-ms", NULL};
  int is_common = 0;
  for (int k = 0; valued[k]; k++)
    if (strcmp(f, valued[k]) == 0) is_common = 1;
  if (!is_common) return 0;
  if (i + 1 >= argc) {
    fprintf(stderr, "%s: %s: missing its value\n", prog, f);
    return -1;
  }
  const char *v = argv[i + 1];
  long x;
  if (strcmp(f, "--domain") == 0) {
    /* 232 is the largest domain id the default port mapping allows. */
    if (parse_long(prog, f, v, 0, 232, &x) != 0) return -1;
    o->domain = (int)x;
  } else if (strcmp(f, "--dds-config") == 0) {
    o->dds_config = v;
  } else if (strcmp(f, "--security-dir") == 0) {
    o->security_dir = v;
  } else if (strcmp(f, "--time") == 0) {
    if (strcmp(v, "lockstep") == 0)
      o->time_mode = DOCK_TIME_LOCKSTEP;
    else if (strcmp(v, "realtime") == 0)
      o->time_mode = DOCK_TIME_REALTIME;
    else {
      fprintf(stderr, "%s: --time '%s': expected lockstep or realtime\n", prog, v);
      return -1;
    }
  } else if (strcmp(f, "--docking-id") == 0) {
    if (parse_long(prog, f, v, 0, 4294967295L, &x) != 0) return -1;
    o->docking_id = (uint32_t)x;
  } else if (strcmp(f, "--startup-timeout") == 0) {
    if (parse_seconds(prog, f, v, &o->startup_timeout) != 0) return -1;
  } else if (strcmp(f, "--step-timeout") == 0) {
    if (parse_seconds(prog, f, v, &o->step_timeout) != 0) return -1;
  } else if (strcmp(f, "--rt-priority") == 0) {
    if (parse_long(prog, f, v, 1, 99, &x) != 0) return -1;
    o->rt_priority = (int)x;
  } else if (strcmp(f, "--lease-ms") == 0) {
    /* at least 10 ms: the loop asserts every lease / 5 and wakes every lease / 10 */
    if (parse_long(prog, f, v, DOCK_QOS_LEASE_MIN_MS, DOCK_QOS_LEASE_MAX_MS, &x) != 0) return -1;
    o->lease_ms = (int)x;
  } else if (strcmp(f, "--deadline-ms") == 0) {
    if (parse_long(prog, f, v, 1, DOCK_QOS_LEASE_MAX_MS, &x) != 0) return -1;
    o->deadline_ms = (int)x;
  } else if (strcmp(f, "--cpu") == 0) {
    if (dock_rt_parse_cpus(v, NULL) != 0) {
      fprintf(stderr, "%s: --cpu '%s': expected a list of CPU numbers such as 1 or 0,1 or 0-1\n", prog, v);
      return -1;
    }
    o->cpu_list = v;
  }
  return 2;
}

const struct option dock_node_common_options[] = {
    {"domain", required_argument, NULL, 0},          {"dds-config", required_argument, NULL, 0},
    {"security-dir", required_argument, NULL, 0},
    {"time", required_argument, NULL, 0},            {"docking-id", required_argument, NULL, 0},
    {"startup-timeout", required_argument, NULL, 0}, {"step-timeout", required_argument, NULL, 0},
    {"rt-priority", required_argument, NULL, 0},     {"cpu", required_argument, NULL, 0},
    {"lease-ms", required_argument, NULL, 0},        {"deadline-ms", required_argument, NULL, 0},
    {NULL, 0, NULL, 0}};

const char *dock_node_common_usage(void)
{
  return "  --domain N            DDS domain id (default 0)\n"
         "  --dds-config FILE     Cyclone DDS XML config, added after $CYCLONEDDS_URI (Cyclone merges the list:\n"
         "                        FILE wins where both set a value); neither: a built-in loopback-only one\n"
         "  --security-dir DIR    DDS Security: add DIR/<program>/cyclonedds.xml, this role's whole config (identity,\n"
         "                        permissions, governance, network; dock-keystore host lays one out)\n"
         "  --time MODE           lockstep (default) or realtime\n"
         "  --docking-id N        docking instance key (default 1)\n"
         "  --startup-timeout S   give up if peers do not appear within S seconds (default 30)\n"
         "  --step-timeout S      give up after S seconds without an expected sample (default 10)\n"
         "  --rt-priority N       run at SCHED_FIFO priority N (1-99), memory locked (default: normal scheduling)\n"
         "  --cpu LIST            run on these CPUs only, e.g. 1 or 0,1 (default: any)\n"
         "  --lease-ms N          liveliness lease of the command, sensor and status topics (default 100; every\n"
         "                        node of a docking must have the same: a reader asking a shorter one than its\n"
         "                        writer offers does not match, and says so)\n"
         "  --deadline-ms N       deadline of the periodic topics, a diagnostic (default 10; the same on every node)\n"
         "  --version             print the version and the git revision, and exit\n";
}

int dock_node_parse_program_arg(const char *prog, int argc, char **argv, int i, dock_node_opts *o,
                                void (*usage)(void *ctx), void *ctx, int *exit_status)
{
  int w = dock_node_parse_common(prog, argc, argv, i, o);
  if (w < 0) {
    *exit_status = DOCK_EXIT_BAD_INPUT;
    return -1;
  }
  if (w > 0) return w;
  if (strcmp(argv[i], "--version") == 0) {
    dock_version_print(prog);
    *exit_status = DOCK_EXIT_OK;
    return -1;
  }
  if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
    usage(ctx);
    *exit_status = DOCK_EXIT_OK;
    return -1;
  }
  return 0;
}

static void simple_usage(void *ctx)
{
  printf("%s%s%s", (const char *)ctx, dock_cli_scenario_usage(), dock_node_common_usage());
}

static int parse_simple_spelled(const char *prog, int argc, char **argv, const char *usage_text, dock_node_opts *o)
{
  for (int i = 1; i < argc; i++) {
    int st, w = dock_node_parse_program_arg(prog, argc, argv, i, o, simple_usage, (void *)usage_text, &st);
    if (w < 0) return st;
    if (w > 0) {
      i += w - 1;
      continue;
    }
    if (strcmp(argv[i], "--help-params") == 0) {
      dock_params_write_markdown(stdout);
      return 0;
    }
    fprintf(stderr, "%s: unknown option '%s' (see --help)\n", prog, argv[i]);
    return DOCK_EXIT_BAD_INPUT;
  }
  return -1;
}

/* The spelled-out argv of dock_node_parse_simple: the options' values point into it for the life of
 * the process, and it is freed at its exit (a store into a static that is never read again is
 * optimised away, and LeakSanitizer then reports the argv as lost: seen in the sanitizer build). */
static char **simple_spelled;

static void free_simple_spelled(void)
{
  dock_cli_getopt_free(simple_spelled);
  simple_spelled = NULL;
}

int dock_node_parse_simple(const char *prog, int argc, char **argv, const char *usage_text, dock_node_opts *o)
{
  dock_node_opts_defaults(o);
  const struct option *tables[] = {dock_node_common_options, dock_cli_scenario_options, NULL};
  char **spelled = NULL;
  int n = dock_cli_getopt(argc, argv, tables, &spelled);
  if (n < 0) {
    fprintf(stderr, "%s: out of memory\n", prog);
    return DOCK_EXIT_FAILURE;
  }
  if (simple_spelled == NULL) atexit(free_simple_spelled);
  else dock_cli_getopt_free(simple_spelled);
  simple_spelled = spelled;
  return parse_simple_spelled(prog, n, simple_spelled, usage_text, o);
}
