/* The checks of received samples (dds/dock_check.h): what a correct sample passes and what
 * each kind of bad one is refused for, with a message naming the topic and the field. */
#include <CUnit/Basic.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dock_gnc_msg.h"
#include "dock_latch_msg.h"
#include "dock_plant_msg.h"
#include "dock_design.h"
#include "dock_exit.h"

static dock_sample_limits lim;
static dock_error err;

#define REFUSED(call, field)                                                       \
  do {                                                                             \
    memset(&err, 0, sizeof err);                                                   \
    CU_ASSERT_EQUAL(call, DOCK_ERR_BAD_INPUT);                                     \
    if (strstr(err.msg, field) == NULL) fprintf(stderr, "message: %s\n", err.msg); \
    CU_ASSERT_PTR_NOT_NULL(strstr(err.msg, field));                                \
  } while (0)
#define ACCEPTED(call)                                             \
  do {                                                             \
    memset(&err, 0, sizeof err);                                   \
    int rc_ = (call);                                              \
    if (rc_ != DOCK_OK) fprintf(stderr, "refused: %s\n", err.msg); \
    CU_ASSERT_EQUAL(rc_, DOCK_OK);                                 \
  } while (0)

static void setup_limits(void)
{
  dock_params p;
  dock_error e;
  dock_params_defaults(&p);
  dock_params_set_assignment(&p, "F_c_max=100", &e);
  CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &e), DOCK_OK);
  dock_sample_limits_from_params(&p, 1, &lim);
  CU_ASSERT_EQUAL(lim.max_step, dock_params_last_sample(&p) + 1);
}

static void test_probe_sensor(void)
{
  setup_limits();
  Docking_ProbeSensor s = {.docking_id = 1, .step = 12, .t = 12 * 1e-3, .extension = 0.5, .extension_rate = 0, .F_ix = 3};
  ACCEPTED(dock_check_probe_sensor(&s, &lim, &err));
  Docking_ProbeSensor b = s;
  b.extension = NAN;
  REFUSED(dock_check_probe_sensor(&b, &lim, &err), "extension = nan");
  CU_ASSERT_PTR_NOT_NULL(strstr(err.msg, "ProbeSensor step 12"));
  b = s;
  b.extension_rate = INFINITY;
  REFUSED(dock_check_probe_sensor(&b, &lim, &err), "extension_rate = inf");
  b = s;
  b.F_ix = -1; /* a captured link's load cell reads a pull */
  ACCEPTED(dock_check_probe_sensor(&b, &lim, &err));
  b.F_ix = -1e300;
  REFUSED(dock_check_probe_sensor(&b, &lim, &err), "F_ix");
  b = s;
  b.extension = 1e300;
  REFUSED(dock_check_probe_sensor(&b, &lim, &err), "out of range");
  b = s;
  b.docking_id = 7;
  REFUSED(dock_check_probe_sensor(&b, &lim, &err), "docking_id = 7: not this docking (1)");
  b = s;
  b.step = -1;
  REFUSED(dock_check_probe_sensor(&b, &lim, &err), "step out of range");
  b = s;
  b.step = lim.max_step + 1;
  b.t = (double)b.step * 1e-3;
  REFUSED(dock_check_probe_sensor(&b, &lim, &err), "step out of range");
  b = s;
  b.t = 0.5;
  REFUSED(dock_check_probe_sensor(&b, &lim, &err), "t = 0.5");
}

static void test_commands(void)
{
  setup_limits();
  Docking_ActuatorCommand a = {.docking_id = 1, .step = 3, .t = 3e-3, .F_c_issued = -99, .F_c_applied = 50};
  ACCEPTED(dock_check_actuator_command(&a, &lim, &err));
  Docking_ActuatorCommand b = a;
  b.F_c_applied = NAN;
  REFUSED(dock_check_actuator_command(&b, &lim, &err), "F_c_applied = nan");
  b = a;
  b.F_c_issued = 101; /* beyond F_c_max = 100 */
  REFUSED(dock_check_actuator_command(&b, &lim, &err), "F_c_issued = 101: out of range [-100, 100]");
  b = a;
  b.F_c_applied = -INFINITY;
  REFUSED(dock_check_actuator_command(&b, &lim, &err), "F_c_applied = -inf");
  Docking_ThrustCommand t = {.docking_id = 1, .step = 0, .t = 0, .F_thr = 300};
  ACCEPTED(dock_check_thrust_command(&t, &lim, &err));
  t.F_thr = 301; /* thrust_max = 300 */
  REFUSED(dock_check_thrust_command(&t, &lim, &err), "F_thr = 301");
  t.F_thr = NAN;
  REFUSED(dock_check_thrust_command(&t, &lim, &err), "F_thr = nan");
}

static void test_latch_sensor(void)
{
  setup_limits();
  Docking_LatchEdge edges[Docking_MAX_OBS + 1];
  memset(edges, 0, sizeof edges);
  edges[0] = (Docking_LatchEdge){Docking_CONTACT_BEGIN, 0.0995, 0, -0.3, 0.5};
  edges[1] = (Docking_LatchEdge){Docking_P_MAX, 0.0998, 0.01, -0.2, 0.1};
  edges[2] = (Docking_LatchEdge){Docking_SAMPLE, 0.1, 0.005, -0.25, 0.2};
  Docking_LatchSensor s = {.docking_id = 1, .step = 100, .t = 0.1, .y3 = -0.25, .p = 0.005};
  s.edges._buffer = edges;
  s.edges._length = 3;
  s.edges._maximum = Docking_MAX_OBS + 1;
  ACCEPTED(dock_check_latch_sensor(&s, &lim, &err));
  Docking_LatchSensor b = s;
  edges[1].kind = (Docking_LatchEdgeKind)42;
  REFUSED(dock_check_latch_sensor(&b, &lim, &err), "edges[1].kind = 42");
  edges[1].kind = Docking_P_MAX;
  edges[1].t = 0.0990; /* before edges[0] */
  REFUSED(dock_check_latch_sensor(&b, &lim, &err), "edges[1].t");
  edges[1].t = 0.0998;
  edges[1].y3 = NAN;
  REFUSED(dock_check_latch_sensor(&b, &lim, &err), "edges[1].y3 = nan");
  edges[1].y3 = -0.2;
  edges[0].t = 0.05; /* not in the period [k-1, k] */
  REFUSED(dock_check_latch_sensor(&b, &lim, &err), "edges[0].t");
  edges[0].t = 0.0995;
  b.edges._length = Docking_MAX_OBS + 1;
  REFUSED(dock_check_latch_sensor(&b, &lim, &err), "edges: 41 elements, at most 40");
  b.edges._length = 3;
  b.edges._buffer = NULL;
  REFUSED(dock_check_latch_sensor(&b, &lim, &err), "edges: 3 elements but a buffer");
  b = s;
  edges[0].kind = Docking_SAMPLE; /* the sample must come last */
  REFUSED(dock_check_latch_sensor(&b, &lim, &err), "edges[0]: the regular sample must be the last");
  edges[0].kind = Docking_CONTACT_BEGIN;
  ACCEPTED(dock_check_latch_sensor(&s, &lim, &err));
}

static void test_plant_truth_and_status(void)
{
  setup_limits();
  Docking_PlantEvent ev[2];
  memset(ev, 0, sizeof ev);
  ev[0].kind = DOCK_PLANT_EV_CONTACT_BEGIN;
  ev[0].t = 0.1004;
  Docking_PlantTruth s;
  memset(&s, 0, sizeof s);
  s.docking_id = 1;
  s.step = 100;
  s.t = 0.1;
  s.mode = DOCK_PLANT_FREE;
  s.events._buffer = ev;
  s.events._length = 1;
  s.events._maximum = 2;
  ACCEPTED(dock_plant_check_truth(&s, &lim, &err));
  Docking_PlantTruth b = s;
  b.x[DOCK_PY3] = NAN;
  REFUSED(dock_plant_check_truth(&b, &lim, &err), "x[8] = nan");
  b = s;
  b.mode = 5;
  REFUSED(dock_plant_check_truth(&b, &lim, &err), "mode = 5");
  b = s;
  ev[0].kind = DOCK_PLANT_EV_KIND_COUNT;
  REFUSED(dock_plant_check_truth(&b, &lim, &err), "events[0].kind");
  ev[0].kind = DOCK_PLANT_EV_CONTACT_BEGIN;
  ev[0].t = 0.2;
  REFUSED(dock_plant_check_truth(&b, &lim, &err), "events[0].t");
  ev[0].t = 0.1004;
  b.rejected_commands = -1;
  REFUSED(dock_plant_check_truth(&b, &lim, &err), "rejected_commands");

  Docking_LatchStatus st;
  memset(&st, 0, sizeof st);
  st.docking_id = 1;
  st.step = 1559;
  st.t = 1.559;
  dock_latch_summary sum;
  memset(&sum, 0, sizeof sum);
  sum.verdict = DOCK_LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS;
  sum.latched = true;
  sum.contacts = 2;
  sum.contacts_before_latch = 2;
  sum.has_t_latch = true;
  sum.t_latch = 1.5583;
  dock_conv_status_from_summary(&sum, &st);
  ACCEPTED(dock_latch_check_status(&st, &lim, &err));
  Docking_LatchStatus c = st;
  c.verdict = 9;
  REFUSED(dock_latch_check_status(&c, &lim, &err), "verdict = 9");
  c = st;
  snprintf(c.verdict_name, sizeof c.verdict_name, "REBOUND");
  REFUSED(dock_latch_check_status(&c, &lim, &err), "verdict_name 'REBOUND'");
  c = st;
  memset(c.verdict_name, 'A', sizeof c.verdict_name);
  REFUSED(dock_latch_check_status(&c, &lim, &err), "verdict_name: not terminated");
  c = st;
  c.t_latch = INFINITY;
  REFUSED(dock_latch_check_status(&c, &lim, &err), "t_latch = inf");
  c = st;
  c.latched = false;
  REFUSED(dock_latch_check_status(&c, &lim, &err), "latched is false");
  c = st;
  c.contacts_before_latch = 3;
  REFUSED(dock_latch_check_status(&c, &lim, &err), "contacts_before_latch");
}

static void test_scenario_health_plan(void)
{
  dock_sample_limits d;
  dock_sample_limits_default(1, &d);
  static Docking_ScenarioParams sp;
  memset(&sp, 0, sizeof sp);
  sp.docking_id = 1;
  snprintf(sp.ini, sizeof sp.ini, "[chaser]\nm1 = 1500\n");
  ACCEPTED(dock_check_scenario_params(&sp, &d, &err));
  sp.ini[3] = '\x01';
  REFUSED(dock_check_scenario_params(&sp, &d, &err), "control character 0x01");
  memset(sp.ini, 'x', sizeof sp.ini);
  REFUSED(dock_check_scenario_params(&sp, &d, &err), "ini: not terminated");
  sp.ini[0] = '\0';
  sp.docking_id = 2;
  REFUSED(dock_check_scenario_params(&sp, &d, &err), "docking_id = 2");

  Docking_ComponentHealth h;
  memset(&h, 0, sizeof h);
  h.docking_id = 1;
  h.component = Docking_RECORDER;
  h.state = Docking_RUNNING;
  ACCEPTED(dock_check_component_health(&h, &d, &err));
  h.component = (Docking_ComponentId)17;
  REFUSED(dock_check_component_health(&h, &d, &err), "component = 17");
  h.component = Docking_PLANT;
  h.state = (Docking_HealthState)-3;
  REFUSED(dock_check_component_health(&h, &d, &err), "state = -3");

  /* the planner's plan of every reference case passes */
  const char *cases[] = {"A", "B", "C", "D", "E", "F"};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char path[512];
    snprintf(path, sizeof path, "%s/scenarios/case_%s.ini", DOCK_SOURCE_DIR, cases[i]);
    dock_params p;
    dock_error e;
    dock_params_defaults(&p);
    CU_ASSERT_EQUAL_FATAL(dock_params_load_file(&p, path, &e), DOCK_OK);
    CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &e), DOCK_OK);
    dock_design des;
    CU_ASSERT_EQUAL_FATAL(dock_design_compute(&p, &des, &e), DOCK_OK);
    Docking_ApproachPlan plan;
    memset(&plan, 0, sizeof plan);
    plan.docking_id = 1;
    dock_conv_plan(&des, &plan);
    dock_sample_limits_from_params(&p, 1, &d);
    ACCEPTED(dock_check_approach_plan(&plan, &d, &err));
    plan.U_planned = NAN;
    REFUSED(dock_check_approach_plan(&plan, &d, &err), "U_planned = nan");
    plan.U_planned = 0;
    REFUSED(dock_check_approach_plan(&plan, &d, &err), "U_planned");
  }
}

/* The executor checks every sample with its topic's row: no topic may lack one. */
static void test_every_topic_has_a_check(void)
{
  for (int t = 0; t < DOCK_T_COUNT; t++) {
    CU_ASSERT_PTR_NOT_NULL(dock_sample_checks[t]);
    CU_ASSERT_PTR_NOT_NULL(dock_topic_info_of((dock_topic_id)t));
  }
}

static void test_fault_report(void)
{
  dock_sample_limits_default(1, &lim);
  Docking_FaultReport f;
  memset(&f, 0, sizeof f);
  f.docking_id = 1;
  f.kind = Docking_COMMAND_LOST;
  f.step = 12;
  f.t = 0.012;
  f.component = Docking_IMPEDANCE;
  f.reporter = Docking_LATCH_MONITOR;
  f.detect_ms = 101.5;
  snprintf(f.detail, sizeof f.detail, "lost");
  ACCEPTED(dock_check_fault_report(&f, &lim, &err));
  ACCEPTED(dock_sample_checks[DOCK_T_FAULT_REPORT](&f, &lim, &err));
  Docking_FaultReport b = f;
  b.kind = (Docking_FaultKind)9;
  REFUSED(dock_check_fault_report(&b, &lim, &err), "kind = 9");
  b = f;
  b.component = 17;
  REFUSED(dock_check_fault_report(&b, &lim, &err), "component = 17");
  b = f;
  b.detect_ms = NAN;
  REFUSED(dock_check_fault_report(&b, &lim, &err), "detect_ms");
  b = f;
  memset(b.detail, 'x', sizeof b.detail);
  REFUSED(dock_check_fault_report(&b, &lim, &err), "not terminated");
  b = f;
  b.docking_id = 2;
  REFUSED(dock_check_fault_report(&b, &lim, &err), "not this docking");
}

int main(void)
{
  if (CU_initialize_registry() != CUE_SUCCESS) return DOCK_EXIT_FAILURE;
  CU_pSuite s = CU_add_suite("sample_checks", NULL, NULL);
  CU_add_test(s, "probe sensor: NaN, inf, range, key, step, time", test_probe_sensor);
  CU_add_test(s, "every topic of the QoS table has its check", test_every_topic_has_a_check);
  CU_add_test(s, "fault report: kind, ids, detection time, detail, key", test_fault_report);
  CU_add_test(s, "commands: NaN, inf, beyond F_c_max and thrust_max", test_commands);
  CU_add_test(s, "latch sensor: edge kinds, order, period, sequence bounds", test_latch_sensor);
  CU_add_test(s, "plant truth and latch status: state, enums, strings, consistency", test_plant_truth_and_status);
  CU_add_test(s, "scenario text, health, and the plans of cases A-F", test_scenario_health_plan);
  CU_basic_set_mode(CU_BRM_VERBOSE);
  CU_basic_run_tests();
  unsigned failed = CU_get_number_of_failures();
  CU_cleanup_registry();
  return failed == 0 ? DOCK_EXIT_OK : DOCK_EXIT_FAILURE;
}
