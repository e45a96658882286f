/*
 * dock-sample-audit: a listener that checks every sample of a real run with the sample checks
 * of dds/dock_check.h (dock_check_<topic>), to show that they refuse nothing a correct stack
 * sends (no false alarm), while the unit tests and the fuzz targets show what they refuse.
 *
 *   dock-sample-audit --dds-config FILE --domain N --duration S
 *
 * It reads ScenarioParams first (the limits come from the scenario), then every topic until the
 * plant's last PlantTruth (plus a moment) or S seconds. One line per topic on stdout:
 *   TOPIC accepted=A refused=R
 * and each refusal's message on stderr. Exit 0 when nothing was refused and the run was seen to
 * its end, 1 otherwise, 2 on bad flags.
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <dds/dds.h>

#include "dock_exit.h"
#include "dock_gnc_msg.h"
#include "dock_latch_msg.h"
#include "dock_opt.h"
#include "dock_plant_msg.h"
#include "dock_qos.h"
#include "dock_scenario_text.h"

#define NAME "dock-sample-audit"

typedef int (*check_fn)(const void *s, const dock_sample_limits *l, dock_error *err);
#define WRAP(fn, T) \
  static int w_##fn(const void *s, const dock_sample_limits *l, dock_error *err) { return fn((const T *)s, l, err); }
WRAP(dock_check_scenario_params, Docking_ScenarioParams)
WRAP(dock_check_approach_plan, Docking_ApproachPlan)
WRAP(dock_check_thrust_command, Docking_ThrustCommand)
WRAP(dock_check_actuator_command, Docking_ActuatorCommand)
WRAP(dock_check_probe_sensor, Docking_ProbeSensor)
WRAP(dock_check_latch_sensor, Docking_LatchSensor)
WRAP(dock_check_relnav_sensor, Docking_RelNavSensor)
WRAP(dock_plant_check_truth, Docking_PlantTruth)
WRAP(dock_latch_check_status, Docking_LatchStatus)
WRAP(dock_check_component_health, Docking_ComponentHealth)
WRAP(dock_check_fault_report, Docking_FaultReport)

/* By topic: a topic of the QoS table without its check here makes the audit refuse to run. */
static const struct {
  dock_topic_id id;
  check_fn check;
} audited[DOCK_T_COUNT] = {
    [DOCK_T_SCENARIO_PARAMS] = {DOCK_T_SCENARIO_PARAMS, w_dock_check_scenario_params},
    [DOCK_T_APPROACH_PLAN] = {DOCK_T_APPROACH_PLAN, w_dock_check_approach_plan},
    [DOCK_T_THRUST_COMMAND] = {DOCK_T_THRUST_COMMAND, w_dock_check_thrust_command},
    [DOCK_T_ACTUATOR_COMMAND] = {DOCK_T_ACTUATOR_COMMAND, w_dock_check_actuator_command},
    [DOCK_T_PROBE_SENSOR] = {DOCK_T_PROBE_SENSOR, w_dock_check_probe_sensor},
    [DOCK_T_LATCH_SENSOR] = {DOCK_T_LATCH_SENSOR, w_dock_check_latch_sensor},
    [DOCK_T_RELNAV_SENSOR] = {DOCK_T_RELNAV_SENSOR, w_dock_check_relnav_sensor},
    [DOCK_T_PLANT_TRUTH] = {DOCK_T_PLANT_TRUTH, w_dock_plant_check_truth},
    [DOCK_T_LATCH_STATUS] = {DOCK_T_LATCH_STATUS, w_dock_latch_check_status},
    [DOCK_T_COMPONENT_HEALTH] = {DOCK_T_COMPONENT_HEALTH, w_dock_check_component_health},
    [DOCK_T_FAULT_REPORT] = {DOCK_T_FAULT_REPORT, w_dock_check_fault_report},
};
#define N_AUDITED (sizeof audited / sizeof audited[0])

typedef struct audit_opts {
  const char *config; /* --dds-config FILE (required) */
  int domain;         /* --domain N (required) */
  double duration;    /* [s] --duration S (required) */
} audit_opts;

static const dock_opt audit_flag_opts[] = {{.name = "dds-config",
                                            .kind = DOCK_OPT_FILE,
                                            .arg = "FILE",
                                            .offset = offsetof(audit_opts, config),
                                            .help = "the loopback-only Cyclone config"},
                                           {.name = "domain",
                                            .kind = DOCK_OPT_INT,
                                            .arg = "N",
                                            .offset = offsetof(audit_opts, domain),
                                            .min = 0,
                                            .max = 232,
                                            .help = "DDS domain id"},
                                           {.name = "duration",
                                            .kind = DOCK_OPT_REAL,
                                            .arg = "S",
                                            .offset = offsetof(audit_opts, duration),
                                            .min = 0,
                                            .max = 600,
                                            .flags = DOCK_OPT_MIN_OPEN,
                                            .what = "seconds",
                                            .help = "[s] how long it audits"},
                                           {0}};

/* @return DOCK_OPT_GO to go on, else the exit status */
static int parse_args(int argc, char **argv, audit_opts *o)
{
  const dock_opt_program prog = {.name = NAME, .synopsis = "--dds-config FILE --domain N --duration S"};
  const dock_opt_table tables[] = {{audit_flag_opts, o}, {dock_opt_standard, NULL}};
  int st = dock_opt_parse(&prog, tables, 2, argc, argv, NULL);
  if (st == DOCK_OPT_GO && (o->config == NULL || o->domain < 0 || !(o->duration > 0))) {
    fprintf(stderr, NAME ": --dds-config, --domain and --duration are all needed (see --help)\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  return st;
}

/* A reader of each audited topic, with the QoS table's QoS. @return 0, or -1 (printed). */
static int make_readers(dds_entity_t pp, dds_entity_t *rd)
{
  for (size_t i = 0; i < N_AUDITED; i++) {
    const dock_topic_info *t = dock_topic_info_of(audited[i].id);
    dds_entity_t tp = dds_create_topic(pp, t->desc, t->name, NULL, NULL);
    dds_qos_t *q = dock_qos_create(audited[i].id, 1);
    rd[i] = tp < 0 ? tp : dds_create_reader(pp, tp, q, NULL);
    dds_delete_qos(q);
    if (rd[i] < 0) {
      fprintf(stderr, NAME ": cannot read %s: %s\n", t->name, dds_strretcode(rd[i]));
      return -1;
    }
  }
  return 0;
}

int main(int argc, char **argv)
{
  audit_opts o = {.domain = -1};
  int st = parse_args(argc, argv, &o);
  if (st != DOCK_OPT_GO) return st;
  const char *config = o.config;
  long domain = o.domain;
  double duration = o.duration;
  for (int t = 0; t < DOCK_T_COUNT; t++)
    if (audited[t].check == NULL) {
      fprintf(stderr, NAME ": topic %s has no check in the audit\n", dock_topic_info_of((dock_topic_id)t)->name);
      return DOCK_EXIT_FAILURE;
    }
  char abs[PATH_MAX], uri[PATH_MAX + 16];
  if (realpath(config, abs) == NULL) {
    fprintf(stderr, NAME ": --dds-config %s: cannot read it\n", config);
    return DOCK_EXIT_BAD_INPUT;
  }
  snprintf(uri, sizeof uri, "file://%s", abs); /* the loopback-only file the test gives */
  setenv("CYCLONEDDS_URI", uri, 1);
  dds_entity_t pp = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (pp < 0) {
    fprintf(stderr, NAME ": cannot create the participant with %s: %s\n", uri, dds_strretcode(pp));
    return DOCK_EXIT_FAILURE;
  }
  dds_entity_t rd[N_AUDITED];
  long accepted[N_AUDITED] = {0}, refused[N_AUDITED] = {0};
  if (make_readers(pp, rd) != 0) return DOCK_EXIT_FAILURE;
  dock_sample_limits lim;
  dock_sample_limits_default(1, &lim);
  bool have_scenario = false, saw_last = false;
  int64_t end = dds_time() + (int64_t)(duration * 1e9), last_at = 0;
  while (dds_time() < end && !(saw_last && dds_time() - last_at > DDS_MSECS(500))) {
    bool any = false;
    for (size_t i = 0; i < N_AUDITED; i++) {
      if (!have_scenario && audited[i].id != DOCK_T_SCENARIO_PARAMS) continue;
      void *buf[32] = {NULL};
      dds_sample_info_t info[32];
      int got = dds_take(rd[i], buf, info, 32, 32);
      for (int k = 0; k < got; k++) {
        if (!info[k].valid_data) continue;
        any = true;
        dock_error err = {{0}};
        if (audited[i].check(buf[k], &lim, &err) == DOCK_OK) {
          accepted[i]++;
        } else {
          if (refused[i]++ < 5) fprintf(stderr, NAME ": %s\n", err.msg);
          continue;
        }
        if (audited[i].id == DOCK_T_SCENARIO_PARAMS && !have_scenario) {
          dock_params prm;
          if (dock_scenario_from_text(((const Docking_ScenarioParams *)buf[k])->ini, "ScenarioParams", &prm, &err) != DOCK_OK) {
            fprintf(stderr, NAME ": %s\n", err.msg);
            return DOCK_EXIT_FAILURE;
          }
          dock_sample_limits_from_params(&prm, 1, &lim);
          have_scenario = true;
        }
        if (audited[i].id == DOCK_T_PLANT_TRUTH && ((const Docking_PlantTruth *)buf[k])->last) {
          saw_last = true;
          last_at = dds_time();
        }
      }
      if (got > 0) dds_return_loan(rd[i], buf, got);
    }
    if (!any) dds_sleepfor(DDS_MSECS(2));
  }
  long total_refused = 0;
  for (size_t i = 0; i < N_AUDITED; i++) {
    printf("%s accepted=%ld refused=%ld\n", dock_topic_info_of(audited[i].id)->name, accepted[i], refused[i]);
    total_refused += refused[i];
  }
  dds_delete(pp);
  if (!saw_last) fprintf(stderr, NAME ": the run's last PlantTruth was not seen within %g s\n", duration);
  return total_refused == 0 && saw_last ? DOCK_EXIT_OK : DOCK_EXIT_FAILURE;
}
