/* The impedance controller, the latch monitor and the scenario parser: behaviour and error paths. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "dock_guidance.h"
#include "dock_impedance.h"
#include "dock_latch_monitor.h"
#include "test_util.h"

/* ---- impedance ---- */

static void test_gains_follow_eq_7(void)
{
  dock_params p = scenario_with(NULL, NULL);
  dock_impedance_config c;
  dock_error err;
  CU_ASSERT_FATAL(dock_impedance_config_from_params(&p, &c, &err) == DOCK_OK);
  double mu_c = 1500.0 * 40.0 / 1540.0;
  CU_ASSERT_DOUBLE_EQUAL(c.k_p, 513.3 * mu_c / 40.0, 1e-12);
  CU_ASSERT_DOUBLE_EQUAL(c.k_d, 2.0 * sqrt(40.0 * 513.3) * mu_c / 40.0, 1e-12);
  CU_ASSERT_EQUAL(c.k_force, 0.0); /* m_f = m2: no force sensor needed (eq. 6) */
}

/* No load cell, no force term: m_f other than m2 cannot be realised, and is refused by name. */
static void test_m_f_without_load_cell_is_refused(void)
{
  dock_params p = scenario_with("m_f=60", NULL);
  dock_impedance_config c;
  dock_error err = {{0}};
  CU_ASSERT_EQUAL(dock_impedance_config_from_params(&p, &c, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_PTR_NOT_NULL(strstr(err.msg, "load_cell=ideal"));
}

static void test_control_law_signs_and_force_term(void)
{
  dock_params p = scenario_with("m_f=60", "load_cell=ideal", NULL);
  dock_impedance_config c;
  dock_impedance ctl;
  dock_error err;
  CU_ASSERT_FATAL(dock_impedance_config_from_params(&p, &c, &err) == DOCK_OK);
  CU_ASSERT_FATAL(dock_impedance_init(&ctl, &c, &err) == DOCK_OK);
  double issued, applied;
  /* probe pushed in by 1 cm, closing at 0.1 m/s, 50 N on the load cell */
  dock_impedance_input in = {p.L0 - 0.01, -0.1, 50.0};
  CU_ASSERT_FATAL(dock_impedance_step(&ctl, &in, &issued, &applied) == DOCK_OK);
  double mu_c = dock_mu_c(&p);
  double expect = c.k_p * 0.01 + c.k_d * 0.1 + mu_c * (1.0 / 40.0 - 1.0 / 60.0) * 50.0;
  CU_ASSERT_DOUBLE_EQUAL(issued, expect, 1e-12);
  CU_ASSERT_EQUAL(applied, issued);
  CU_ASSERT(issued > 0.0); /* pushed in: the actuator pushes the probe back out */
}

static void test_delay_applies_commands_late_and_zero_before(void)
{
  dock_params p = scenario_with("control_delay_steps=3", NULL);
  dock_impedance_config c;
  dock_impedance ctl;
  dock_error err;
  CU_ASSERT_FATAL(dock_impedance_config_from_params(&p, &c, &err) == DOCK_OK);
  CU_ASSERT_FATAL(dock_impedance_init(&ctl, &c, &err) == DOCK_OK);
  double issued[8], applied[8];
  for (int k = 0; k < 8; k++) {
    dock_impedance_input in = {p.L0 + 0.001 * k, 0.0, 0.0};
    CU_ASSERT_FATAL(dock_impedance_step(&ctl, &in, &issued[k], &applied[k]) == DOCK_OK);
  }
  for (int k = 0; k < 3; k++) CU_ASSERT_EQUAL(applied[k], 0.0);
  for (int k = 3; k < 8; k++) CU_ASSERT_EQUAL(applied[k], issued[k - 3]);
}

static void test_command_is_limited_to_F_c_max(void)
{
  dock_params p = scenario_with("F_c_max=20", NULL);
  dock_impedance_config c;
  dock_impedance ctl;
  dock_error err;
  CU_ASSERT_FATAL(dock_impedance_config_from_params(&p, &c, &err) == DOCK_OK);
  CU_ASSERT_FATAL(dock_impedance_init(&ctl, &c, &err) == DOCK_OK);
  double issued, applied;
  dock_impedance_input far = {p.L0 + 1.0, 0.0, 0.0}, near = {p.L0 - 1.0, 0.0, 0.0};
  CU_ASSERT_FATAL(dock_impedance_step(&ctl, &far, &issued, &applied) == DOCK_OK);
  CU_ASSERT_EQUAL(issued, -20.0);
  CU_ASSERT_FATAL(dock_impedance_step(&ctl, &near, &issued, &applied) == DOCK_OK);
  CU_ASSERT_EQUAL(issued, 20.0);
}

static void test_impedance_rejects_nan_sample_and_bad_config(void)
{
  dock_params p = scenario_with(NULL, NULL);
  dock_impedance_config c;
  dock_impedance ctl;
  dock_error err;
  CU_ASSERT_FATAL(dock_impedance_config_from_params(&p, &c, &err) == DOCK_OK);
  CU_ASSERT_FATAL(dock_impedance_init(&ctl, &c, &err) == DOCK_OK);
  double issued = 7, applied = 7;
  dock_impedance_input bad = {NAN, 0.0, 0.0};
  CU_ASSERT_EQUAL(dock_impedance_step(&ctl, &bad, &issued, &applied), DOCK_ERR_BAD_INPUT);
  CU_ASSERT_EQUAL(ctl.step, 0);
  dock_impedance_config neg = c;
  neg.delay_steps = -1;
  CU_ASSERT_EQUAL(dock_impedance_init(&ctl, &neg, &err), DOCK_ERR_BAD_PARAM);
  dock_params raw;
  dock_params_defaults(&raw);
  CU_ASSERT_EQUAL(dock_impedance_config_from_params(&raw, &c, &err), DOCK_ERR_BAD_PARAM);
}

/* ---- latch monitor ---- */

static dock_latch_monitor lm_run(const dock_latch_obs *obs, int n)
{
  dock_latch_monitor m;
  dock_error err;
  CU_ASSERT_FATAL(dock_latch_monitor_init(&m, 3.0, &err) == DOCK_OK);
  for (int i = 0; i < n; i++) CU_ASSERT_FATAL(dock_latch_monitor_observe(&m, &obs[i]) == DOCK_OK);
  dock_latch_monitor_finish(&m, obs[n - 1].t);
  return m;
}

static void test_capture_after_first_impact_is_first_impact_latch(void)
{
  dock_latch_obs o[] = {{DOCK_LATCH_OBS_SAMPLE, 0.0, -0.6, -0.3, 0.7},   {DOCK_LATCH_OBS_CONTACT_BEGIN, 0.8, 0.0, -0.3, 0.7},
                        {DOCK_LATCH_OBS_P_MAX, 0.85, 0.03, -0.29, 0.69}, {DOCK_LATCH_OBS_CONTACT_END, 0.9, 0.0, -0.2, 0.68},
                        {DOCK_LATCH_OBS_Y3_MAX, 1.5, -0.1, 0.12, 0.68},  {DOCK_LATCH_OBS_CAPTURE, 1.2, 0.0, 0.05, 0.68}};
  /* the capture observation is out of order on purpose: the monitor refuses it */
  dock_latch_monitor m;
  dock_error err;
  CU_ASSERT_FATAL(dock_latch_monitor_init(&m, 3.0, &err) == DOCK_OK);
  for (int i = 0; i < 5; i++) CU_ASSERT_FATAL(dock_latch_monitor_observe(&m, &o[i]) == DOCK_OK);
  CU_ASSERT_EQUAL(dock_latch_monitor_observe(&m, &o[5]), DOCK_ERR_BAD_INPUT);
  o[5].t = 1.6;
  CU_ASSERT_FATAL(dock_latch_monitor_observe(&m, &o[5]) == DOCK_OK);
  dock_latch_monitor_finish(&m, 4.6);
  const dock_latch_summary *s = dock_latch_monitor_summary(&m);
  CU_ASSERT_EQUAL(s->verdict, DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT);
  CU_ASSERT_EQUAL(s->contacts_before_latch, 1);
  CU_ASSERT_EQUAL(s->t_first_contact, 0.8);
  CU_ASSERT_EQUAL(s->t_latch, 1.6);
  CU_ASSERT_EQUAL(s->U_rel_pre, 0.7);
  CU_ASSERT_EQUAL(s->U_rel_post_first, 0.68);
  CU_ASSERT_EQUAL(s->max_penetration, 0.03);
  CU_ASSERT_EQUAL(s->y3_peak_after_first_impact, 0.12);
}

static void test_capture_after_second_impact_is_multiple(void)
{
  dock_latch_obs o[] = {{DOCK_LATCH_OBS_CONTACT_BEGIN, 1.0, 0.0, -0.3, 0.3}, {DOCK_LATCH_OBS_CONTACT_END, 1.1, 0.0, -0.25, 0.29},
                        {DOCK_LATCH_OBS_Y3_MAX, 1.5, -0.05, -0.16, 0.29},    {DOCK_LATCH_OBS_CONTACT_BEGIN, 2.0, 0.0, -0.2, 0.29},
                        {DOCK_LATCH_OBS_Y3_MAX, 2.5, 0.01, 0.1, 0.28},       {DOCK_LATCH_OBS_CAPTURE, 2.6, 0.01, 0.0, 0.28}};
  dock_latch_monitor m = lm_run(o, 6);
  const dock_latch_summary *s = dock_latch_monitor_summary(&m);
  CU_ASSERT_EQUAL(s->verdict, DOCK_LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS);
  CU_ASSERT_EQUAL(s->contacts_before_latch, 2);
  /* the pawl peak window closes when impact 2 begins */
  CU_ASSERT_EQUAL(s->y3_peak_after_first_impact, -0.16);
}

static void test_reversed_chaser_is_rebound_else_no_capture(void)
{
  dock_latch_obs back[] = {{DOCK_LATCH_OBS_CONTACT_BEGIN, 1.0, 0.0, -0.3, 0.05},
                           {DOCK_LATCH_OBS_CONTACT_END, 1.1, 0.0, -0.29, -0.04}};
  dock_latch_monitor m = lm_run(back, 2);
  CU_ASSERT_EQUAL(dock_latch_monitor_summary(&m)->verdict, DOCK_LATCH_VERDICT_REBOUND);
  dock_latch_obs on[] = {{DOCK_LATCH_OBS_CONTACT_BEGIN, 1.0, 0.0, -0.3, 0.05},
                         {DOCK_LATCH_OBS_CONTACT_END, 1.1, 0.0, -0.29, 0.04}};
  m = lm_run(on, 2);
  CU_ASSERT_EQUAL(dock_latch_monitor_summary(&m)->verdict, DOCK_LATCH_VERDICT_NO_CAPTURE);
  dock_latch_obs lim[] = {{DOCK_LATCH_OBS_CONTACT_BEGIN, 1.0, 0.0, -0.3, 1.0}, {DOCK_LATCH_OBS_MODEL_LIMIT, 1.1, 0.1, -0.1, 0.9}};
  m = lm_run(lim, 2);
  CU_ASSERT_EQUAL(dock_latch_monitor_summary(&m)->verdict, DOCK_LATCH_VERDICT_MODEL_LIMIT);
  CU_ASSERT(dock_latch_monitor_run_complete(&m, 1100, 1e-3));
}

static void test_run_completes_at_last_sample_before_settle(void)
{
  dock_latch_obs o[] = {{DOCK_LATCH_OBS_CONTACT_BEGIN, 1.0, 0.0, -0.3, 0.7}, {DOCK_LATCH_OBS_CAPTURE, 1.0505, 0.01, 0.0, 0.7}};
  dock_latch_monitor m;
  dock_error err;
  CU_ASSERT_FATAL(dock_latch_monitor_init(&m, 3.0, &err) == DOCK_OK);
  for (int i = 0; i < 2; i++) CU_ASSERT_FATAL(dock_latch_monitor_observe(&m, &o[i]) == DOCK_OK);
  CU_ASSERT(!dock_latch_monitor_run_complete(&m, 4049, 1e-3));
  CU_ASSERT(dock_latch_monitor_run_complete(&m, 4050, 1e-3)); /* 4.050 <= 4.0505 < 4.051 */
}

static void test_monitor_rejects_nan_and_bad_settle_time(void)
{
  dock_latch_monitor m;
  dock_error err;
  CU_ASSERT_EQUAL(dock_latch_monitor_init(&m, -1.0, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_EQUAL(dock_latch_monitor_init(&m, NAN, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_FATAL(dock_latch_monitor_init(&m, 1.0, &err) == DOCK_OK);
  dock_latch_obs bad = {DOCK_LATCH_OBS_SAMPLE, 0.1, NAN, -0.3, 0.0};
  CU_ASSERT_EQUAL(dock_latch_monitor_observe(&m, &bad), DOCK_ERR_BAD_INPUT);
  dock_latch_monitor_finish(&m, 0.1);
  dock_latch_obs late = {DOCK_LATCH_OBS_SAMPLE, 0.2, -0.1, -0.3, 0.0};
  CU_ASSERT_EQUAL(dock_latch_monitor_observe(&m, &late), DOCK_ERR_STATE);
}

/* ---- guidance ---- */

static void test_guidance_modes_follow_gap_and_latch_state(void)
{
  dock_params p = scenario_with("approach=guided", "thrust_max=100", NULL);
  dock_guidance_config c;
  dock_guidance g;
  dock_error err;
  CU_ASSERT_FATAL(dock_guidance_config_from_params(&p, 0.5, &c, &err) == DOCK_OK);
  CU_ASSERT_FATAL(dock_guidance_init(&g, &c, &err) == DOCK_OK);
  dock_guidance_reset(&g);
  double f;
  dock_guidance_input far = {1.0, 0.0, DOCK_GUIDANCE_LATCH_PENDING};
  CU_ASSERT_FATAL(dock_guidance_step(&g, &far, &f) == DOCK_OK);
  CU_ASSERT_EQUAL(f, 100.0); /* limited */
  dock_guidance_input close = {0.04, 0.45, DOCK_GUIDANCE_LATCH_PENDING};
  CU_ASSERT_FATAL(dock_guidance_step(&g, &close, &f) == DOCK_OK);
  CU_ASSERT_EQUAL(g.mode, DOCK_GUIDANCE_COAST);
  CU_ASSERT_EQUAL(f, 0.0);
  dock_guidance_input failed = {-0.01, -0.1, DOCK_GUIDANCE_LATCH_FAILED};
  CU_ASSERT_FATAL(dock_guidance_step(&g, &failed, &f) == DOCK_OK);
  CU_ASSERT_EQUAL(g.mode, DOCK_GUIDANCE_BACK_AWAY);
  CU_ASSERT(f < 0.0); /* retreating slower than U_cmd / 2: thrust away */
  dock_guidance_input back = {2.0, -0.25, DOCK_GUIDANCE_LATCH_FAILED};
  CU_ASSERT_FATAL(dock_guidance_step(&g, &back, &f) == DOCK_OK);
  CU_ASSERT_EQUAL(g.mode, DOCK_GUIDANCE_STATION_KEEP);
  CU_ASSERT(f > 0.0); /* nulls the retreat velocity */
  dock_guidance_input nan = {NAN, 0.0, DOCK_GUIDANCE_LATCH_PENDING};
  CU_ASSERT_EQUAL(dock_guidance_step(&g, &nan, &f), DOCK_ERR_BAD_INPUT);
  dock_guidance_reset(&g);
  dock_guidance_input latched = {0.0, 0.0, DOCK_GUIDANCE_LATCH_LATCHED};
  CU_ASSERT_FATAL(dock_guidance_step(&g, &latched, &f) == DOCK_OK);
  CU_ASSERT_EQUAL(g.mode, DOCK_GUIDANCE_HOLD);
  CU_ASSERT_EQUAL(f, 0.0);
  dock_guidance_config bad = c;
  bad.U_cmd = 0.0;
  CU_ASSERT_EQUAL(dock_guidance_init(&g, &bad, &err), DOCK_ERR_BAD_PARAM);
}

/* ---- scenario parser ---- */

static int parse_text(const char *text, dock_params *p, dock_error *err)
{
  char path[] = "/tmp/dock_test_scenario_XXXXXX";
  int fd = mkstemp(path);
  CU_ASSERT_FATAL(fd >= 0);
  CU_ASSERT_FATAL(write(fd, text, strlen(text)) == (ssize_t)strlen(text));
  close(fd);
  dock_params_defaults(p);
  int rc = dock_params_load_file(p, path, err);
  char *where = strstr(err->msg, path);
  if (rc != DOCK_OK && where != NULL) memmove(err->msg, where + strlen(path), strlen(where + strlen(path)) + 1);
  unlink(path);
  return rc;
}

static void expect_parse_error(const char *text, const char *message_part)
{
  dock_params p;
  dock_error err = {{0}};
  int rc = parse_text(text, &p, &err);
  CU_ASSERT_EQUAL(rc, DOCK_ERR_BAD_PARAM);
  if (strstr(err.msg, message_part) == NULL) {
    fprintf(stderr, "\n  expected '%s' in '%s'\n", message_part, err.msg);
    CU_FAIL("error message does not name the problem");
  }
}

static void test_file_sets_values_in_their_sections(void)
{
  dock_params p;
  dock_error err = {{0}};
  CU_ASSERT_EQUAL_FATAL(parse_text("; comment\n[chaser]\nm1 = 40\n[contact]\ncontact = hc ; inline\n", &p, &err), DOCK_OK);
  CU_ASSERT_EQUAL(p.m1, 40.0);
  CU_ASSERT_EQUAL(p.contact, DOCK_CONTACT_HC);
  CU_ASSERT(p.given[DOCK_DP_m1] && !p.given[DOCK_DP_m2]);
}

static void test_file_errors_name_line_and_parameter(void)
{
  expect_parse_error("[chaser]\nm1 = 40\nm9 = 1\n", ":3: unknown parameter 'm9'");
  expect_parse_error("[target]\nm1 = 40\n", ":2: 'm1' belongs in [chaser], not [target]");
  expect_parse_error("m1 = 40\n", ":1: 'm1' is outside any section");
  expect_parse_error("[chaser]\nm1 = 40\nm1 = 41\n", ":3: 'm1' is given twice");
  expect_parse_error("[chaser]\nm1 = heavy\n", ":2: m1 = 'heavy': not a number");
  expect_parse_error("[chaser]\nm1 = nan\n", ":2: m1 = 'nan': must be a finite number");
  expect_parse_error("[chaser]\nm2 = inf\n", ":2: m2 = 'inf': must be a finite number");
  expect_parse_error("[chaser]\nm1 = 0\n", ":2: m1 = 0: out of range (0, inf)");
  expect_parse_error("[target]\nk_t = -360\n", ":2: k_t = -360: out of range");
  expect_parse_error("[target]\ntheta_deg = 90\n", ":2: theta_deg = 90: out of range (0, 90)");
  expect_parse_error("[contact]\ne_star = 0\n", ":2: e_star = 0: out of range (0, 1]");
  expect_parse_error("[contact]\ne_star = 1.5\n", ":2: e_star = 1.5: out of range (0, 1]");
  expect_parse_error("[contact]\ncontact = soft\n", ":2: contact = 'soft': must be one of kv, hc");
  expect_parse_error("[impedance]\ncontrol_delay_steps = 1.5\n", ":2: control_delay_steps = 1.5: must be an integer");
  expect_parse_error("[chaser]\nthis line is not ini\n", ":2: malformed line");
  char long_line[400];
  memset(long_line, ' ', sizeof long_line);
  memcpy(long_line, "[chaser]\nm1 = 4", 15);
  long_line[sizeof long_line - 2] = '\n';
  long_line[sizeof long_line - 1] = '\0';
  expect_parse_error(long_line, ":2: line longer than");
}

static void test_missing_file_is_an_io_error(void)
{
  dock_params p;
  dock_error err = {{0}};
  dock_params_defaults(&p);
  CU_ASSERT_EQUAL(dock_params_load_file(&p, "/nonexistent/x.ini", &err), DOCK_ERR_IO);
  CU_ASSERT(strstr(err.msg, "/nonexistent/x.ini: cannot open") != NULL);
}

static void test_finalize_derives_and_cross_checks(void)
{
  dock_params p;
  dock_error err = {{0}};
  dock_params_defaults(&p);
  CU_ASSERT_FATAL(dock_params_set_assignment(&p, "t_imp=0.01", &err) == DOCK_OK);
  CU_ASSERT_FATAL(dock_params_finalize(&p, &err) == DOCK_OK);
  CU_ASSERT_DOUBLE_EQUAL(p.K_i, dock_mu_i(&p) * M_PI * M_PI / 1e-4, 1e-6);
  CU_ASSERT_EQUAL(p.m_f, p.m2);
  CU_ASSERT_DOUBLE_EQUAL(p.b_f, 2.0 * sqrt(40.0 * 513.3), 1e-12);
  CU_ASSERT_FATAL(dock_params_set_assignment(&p, "K_i=5000", &err) == DOCK_OK);
  CU_ASSERT_EQUAL(dock_params_finalize(&p, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT(strstr(err.msg, "K_i and t_imp both given") != NULL);
  dock_params_defaults(&p);
  CU_ASSERT_FATAL(dock_params_set_assignment(&p, "x3_0=-0.5", &err) == DOCK_OK);
  CU_ASSERT_EQUAL(dock_params_finalize(&p, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_EQUAL(dock_params_set_assignment(&p, "m1", &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT(strstr(err.msg, "expected NAME=VALUE") != NULL);
}

int main(void)
{
  static const test_entry tests[] = {
      {"test_gains_follow_eq_7", test_gains_follow_eq_7},
      {"test_control_law_signs_and_force_term", test_control_law_signs_and_force_term},
      {"test_m_f_without_load_cell_is_refused", test_m_f_without_load_cell_is_refused},
      {"test_delay_applies_commands_late_and_zero_before", test_delay_applies_commands_late_and_zero_before},
      {"test_command_is_limited_to_F_c_max", test_command_is_limited_to_F_c_max},
      {"test_impedance_rejects_nan_sample_and_bad_config", test_impedance_rejects_nan_sample_and_bad_config},
      {"test_capture_after_first_impact_is_first_impact_latch", test_capture_after_first_impact_is_first_impact_latch},
      {"test_capture_after_second_impact_is_multiple", test_capture_after_second_impact_is_multiple},
      {"test_reversed_chaser_is_rebound_else_no_capture", test_reversed_chaser_is_rebound_else_no_capture},
      {"test_run_completes_at_last_sample_before_settle", test_run_completes_at_last_sample_before_settle},
      {"test_monitor_rejects_nan_and_bad_settle_time", test_monitor_rejects_nan_and_bad_settle_time},
      {"test_guidance_modes_follow_gap_and_latch_state", test_guidance_modes_follow_gap_and_latch_state},
      {"test_file_sets_values_in_their_sections", test_file_sets_values_in_their_sections},
      {"test_file_errors_name_line_and_parameter", test_file_errors_name_line_and_parameter},
      {"test_missing_file_is_an_io_error", test_missing_file_is_an_io_error},
      {"test_finalize_derives_and_cross_checks", test_finalize_derives_and_cross_checks},
      {NULL, NULL}};
  return run_suite("components", tests);
}
