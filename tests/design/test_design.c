/* The planner's design quantities against the numbers the paper prints (docs/model.md, section 9). */
#include <CUnit/Basic.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_design.h"
#include "dock_params.h"
#include "dock_exit.h"

/* The value as the paper prints it: rounded to @p decimals. */
static double printed(double x, int decimals)
{
  double s = pow(10.0, decimals);
  return round(x * s) / s;
}

#define ASSERT_PRINTED(x, decimals, expected) CU_ASSERT_DOUBLE_EQUAL(printed((x), (decimals)), (expected), 1e-12)

/* Case F defaults with the four masses replaced, finalized. */
static dock_params with_masses(double m1, double m2, double m3, double m4)
{
  dock_params p;
  dock_error err = {{0}};
  dock_params_defaults(&p);
  p.m1 = m1;
  p.m2 = m2;
  p.m3 = m3;
  p.m4 = m4;
  CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &err), DOCK_OK);
  return p;
}

static dock_design design_of(const dock_params *p)
{
  dock_design d;
  dock_error err = {{0}};
  memset(&d, 0, sizeof d);
  CU_ASSERT_EQUAL_FATAL(dock_design_compute(p, &d, &err), DOCK_OK);
  return d;
}

static dock_design case_F(void)
{
  dock_params p;
  dock_error err = {{0}};
  dock_params_defaults(&p);
  CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &err), DOCK_OK);
  return design_of(&p);
}

static void test_case_A_e_I_is_0_9809(void)
{
  dock_params p = with_masses(40, 1500, 2000, 20);
  dock_design d = design_of(&p);
  ASSERT_PRINTED(d.e_I, 4, 0.9809);
  CU_ASSERT_DOUBLE_EQUAL(d.e_I, dock_design_e_I(40, 1500, 2000, 20), 1e-15);
  CU_ASSERT_FALSE(d.req1_ok); /* e_I > 1/2: the systems separate */
  CU_ASSERT_TRUE(d.U_post_ratio < 0);
}

static void test_case_F_effective_masses_and_e_I(void)
{
  dock_design d = case_F();
  CU_ASSERT_DOUBLE_EQUAL(d.mu_i, 40.0 * 20 / 60, 1e-12);
  CU_ASSERT_DOUBLE_EQUAL(d.mu_c, 1500.0 * 40 / 1540, 1e-12);
  CU_ASSERT_DOUBLE_EQUAL(d.mu_t, 20.0 * 2000 / 2020, 1e-12);
  CU_ASSERT_DOUBLE_EQUAL(d.m_c, 1540, 0);
  CU_ASSERT_DOUBLE_EQUAL(d.m_t, 2020, 0);
  CU_ASSERT_DOUBLE_EQUAL(d.m_i_ef, 1540.0 * 2020 / 3560, 1e-12);
  CU_ASSERT_TRUE(d.e_I < 0.02); /* the paper: m4/m3 = 100, e_I < 0.02 */
  ASSERT_PRINTED(d.e_I, 4, 0.0153);
  CU_ASSERT_TRUE(d.req1_ok);
  CU_ASSERT_DOUBLE_EQUAL(d.U_post_ratio, 1 - 2 * d.e_I, 1e-15);
}

static void test_case_F_gains_k_p_500_k_d_279(void)
{
  dock_design d = case_F();
  CU_ASSERT_DOUBLE_EQUAL(d.m_f, 40, 0); /* m_f = m2, 1st requirement */
  CU_ASSERT_DOUBLE_EQUAL(d.k_f, 513.3, 0);
  ASSERT_PRINTED(d.b_f, 1, 286.6); /* eq. 29 with k_f = 513.3, not the printed 282.8 */
  ASSERT_PRINTED(d.k_p, 1, 500.0);
  ASSERT_PRINTED(d.k_d, 0, 279);
  CU_ASSERT_DOUBLE_EQUAL(d.k_p, d.k_f * d.mu_c / d.m_f, 1e-12);
  CU_ASSERT_DOUBLE_EQUAL(d.k_d, d.b_f * d.mu_c / d.m_f, 1e-12);
}

static void test_paper_b_f_282_8_is_2_sqrt_40_times_500_and_misses_k_d_279(void)
{
  /* The paper's printed b_f = 282.8 does not give its printed k_d = 279 (docs/model.md, last section).
   * The planner itself, given the k_f = 500 that 282.8 implies, must print b_f = 282.8 (eq. 29)
   * and a k_d (eq. 7) that is not 279: the paper's two numbers come from different k_f. */
  dock_params p;
  dock_error err = {{0}};
  dock_params_defaults(&p);
  p.k_f = 500.0;
  CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &err), DOCK_OK);
  dock_design d = design_of(&p);
  CU_ASSERT_DOUBLE_EQUAL(d.m_f, 40, 0);
  ASSERT_PRINTED(d.b_f, 1, 282.8);
  CU_ASSERT_DOUBLE_EQUAL(d.k_d, d.b_f * d.mu_c / d.m_f, 1e-12);
  CU_ASSERT_NOT_EQUAL(printed(d.k_d, 0), 279);
  ASSERT_PRINTED(d.k_d, 1, 275.5); /* 282.8 x 38.96 / 40: 3.5 N s/m short of the paper's 279 */
}

static void test_case_F_omega_and_settling(void)
{
  dock_design d = case_F();
  ASSERT_PRINTED(d.omega_cl, 2, 3.58);
  ASSERT_PRINTED(d.t_settle, 1, 1.6);
  double s = dock_design_settling_constant();
  ASSERT_PRINTED(s, 3, 5.834);
  CU_ASSERT_DOUBLE_EQUAL((1 + s) * exp(-s), 0.02, 1e-15);
  CU_ASSERT_DOUBLE_EQUAL(d.t_settle * d.omega_cl, s, 1e-12);
}

static void test_case_F_U_min_printed_and_anchored(void)
{
  dock_design d = case_F();
  ASSERT_PRINTED(d.U_min_anchored, 4, 0.5031); /* the paper's printed value */
  ASSERT_PRINTED(d.U_min, 4, 0.5056);          /* eq. 28 as printed, with mu_t */
  CU_ASSERT_DOUBLE_EQUAL(dock_design_U_required(&d), d.U_min, 0);
}

static void test_case_F_t_imp_from_K_i_and_K_i_from_t_imp(void)
{
  dock_design d = case_F();
  CU_ASSERT_DOUBLE_EQUAL(d.K_i, 1e4, 0);
  CU_ASSERT_DOUBLE_EQUAL(d.t_imp, M_PI * sqrt((40.0 * 20 / 60) / 1e4), 1e-15);

  dock_params p;
  dock_error err = {{0}};
  dock_params_defaults(&p);
  CU_ASSERT_EQUAL(dock_params_set_text(&p, "t_imp", "0.01", "test", &err), DOCK_OK);
  CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &err), DOCK_OK);
  dock_design g = design_of(&p);
  CU_ASSERT_DOUBLE_EQUAL(g.t_imp, 0.01, 1e-15);
  CU_ASSERT_DOUBLE_EQUAL(g.K_i, (40.0 * 20 / 60) * M_PI * M_PI / 1e-4, 1e-6);
}

static void test_table2_eq21_B_to_E(void)
{
  const struct {
    const char *name;
    double m1, m2, m3, m4, decimals, U_plus;
  } c[] = {
      {"B", 150, 40, 30, 2500, 4, 0.0403},
      {"C", 1500, 1500, 2000, 2000, 4, 0.0},
      {"D", 200, 50, 400, 500, 5, 0.02728},
      {"E", 80, 1500, 30, 400, 4, 0.0413},
  };
  for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
    dock_params p = with_masses(c[i].m1, c[i].m2, c[i].m3, c[i].m4);
    dock_design d = design_of(&p);
    double U_plus = d.U_post_ratio * 0.05;
    if (printed(U_plus, (int)c[i].decimals) != c[i].U_plus + 0.0)
      fprintf(stderr, "case %s: U+ = %.6g, paper %.6g\n", c[i].name, U_plus, c[i].U_plus);
    ASSERT_PRINTED(U_plus, (int)c[i].decimals, c[i].U_plus);
  }
  /* Case C is the boundary e_I = 1/2 exactly. */
  CU_ASSERT_DOUBLE_EQUAL(dock_design_e_I(1500, 1500, 2000, 2000), 0.5, 1e-15);
}

static void test_inverse_eq23_round_trips(void)
{
  dock_error err = {{0}};
  double m2 = 0;
  /* Case F: the e_I of m2 = 40 gives back the lighter of its two probe masses, 40 kg. */
  double e_F = dock_design_e_I(1500, 40, 20, 2000);
  CU_ASSERT_EQUAL_FATAL(dock_design_m2_for_e_I(1500, 20, 2000, e_F, &m2, &err), DOCK_OK);
  CU_ASSERT_DOUBLE_EQUAL(m2, 40, 1e-9);

  /* Below m3/m_t there is exactly one root (case A's masses, e_I = 0.3 and 0.9). */
  const double wanted[] = {0.3, 0.9};
  for (size_t i = 0; i < 2; i++) {
    CU_ASSERT_EQUAL_FATAL(dock_design_m2_for_e_I(40, 2000, 20, wanted[i], &m2, &err), DOCK_OK);
    CU_ASSERT_TRUE(m2 > 0);
    CU_ASSERT_DOUBLE_EQUAL(dock_design_e_I(40, m2, 2000, 20), wanted[i], 1e-12);
  }

  /* A sweep over all six cases' m1, m3, m4 and a range of probes: e_I(m2_for_e_I(e_I(m2))) = e_I(m2). */
  const double cases[][3] = {{40, 2000, 20},  {150, 30, 2500}, {1500, 2000, 2000},
                             {200, 400, 500}, {80, 30, 400},   {1500, 20, 2000}};
  for (size_t c = 0; c < 6; c++) {
    for (double probe = 0.5; probe < 1e5; probe *= 3.7) {
      double e = dock_design_e_I(cases[c][0], probe, cases[c][1], cases[c][2]);
      CU_ASSERT_EQUAL_FATAL(dock_design_m2_for_e_I(cases[c][0], cases[c][1], cases[c][2], e, &m2, &err), DOCK_OK);
      CU_ASSERT_DOUBLE_EQUAL(dock_design_e_I(cases[c][0], m2, cases[c][1], cases[c][2]), e, 1e-12 * e);
      CU_ASSERT_TRUE(m2 <= probe * (1 + 1e-9)); /* the lighter root */
    }
  }
}

static void test_case_F_e_I_below_0_02_holds_for_m2_40_and_for_every_m2(void)
{
  /* Figure 6 reading: m4/m3 = 100 and e_I < 0.02 gives m1/m2 = 1500/40. For these m1, m3, m4
   * e_I(m2) peaks near 0.01975 (m2 about 245 kg), so e_I = 0.02 is never reached: the
   * inverse has no solution and any probe, 40 kg included, meets e_I < 0.02. */
  dock_error err = {{0}};
  double m2 = 0;
  CU_ASSERT_TRUE(dock_design_e_I(1500, 40, 20, 2000) < 0.02);
  for (double probe = 0.01; probe < 1e7; probe *= 1.1) CU_ASSERT_TRUE(dock_design_e_I(1500, probe, 20, 2000) < 0.02);
  CU_ASSERT_EQUAL(dock_design_m2_for_e_I(1500, 20, 2000, 0.02, &m2, &err), DOCK_ERR_NUMERIC);
  CU_ASSERT_TRUE(isnan(m2));
  CU_ASSERT_PTR_NOT_NULL(strstr(err.msg, "0.0197501"));
  dock_design d = case_F(); /* default e_I_wanted = 0.02 */
  CU_ASSERT_TRUE(isnan(d.m2_for_e_I));

  /* A wanted e_I a little under F's own gives a probe a little lighter than 40 kg. */
  CU_ASSERT_EQUAL_FATAL(dock_design_m2_for_e_I(1500, 20, 2000, 0.015, &m2, &err), DOCK_OK);
  CU_ASSERT_TRUE(m2 > 35 && m2 < 40);
}

static void test_m2_for_e_I_rejects_bad_arguments(void)
{
  dock_error err = {{0}};
  double m2 = 0;
  CU_ASSERT_EQUAL(dock_design_m2_for_e_I(1500, 20, 2000, 0, &m2, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_PTR_NOT_NULL(strstr(err.msg, "e_I_wanted"));
  CU_ASSERT_EQUAL(dock_design_m2_for_e_I(1500, 20, 2000, 1, &m2, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_EQUAL(dock_design_m2_for_e_I(-1, 20, 2000, 0.1, &m2, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_PTR_NOT_NULL(strstr(err.msg, "m1"));
  CU_ASSERT_EQUAL(dock_design_m2_for_e_I(1500, 20, 2000, 0.1, NULL, &err), DOCK_ERR_BAD_PARAM);
  /* Above the peak of e_I for case A's masses (m3/m_t = 0.99): no root. */
  CU_ASSERT_EQUAL(dock_design_m2_for_e_I(40, 2000, 20, 0.999, &m2, &err), DOCK_ERR_NUMERIC);
}

static void test_rejects_unfinalized_params(void)
{
  dock_params p;
  dock_design d;
  dock_error err = {{0}};
  dock_params_defaults(&p);
  CU_ASSERT_EQUAL(dock_design_compute(&p, &d, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_PTR_NOT_NULL(strstr(err.msg, "finalize"));

  /* A change after finalize un-finalizes. */
  CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &err), DOCK_OK);
  CU_ASSERT_EQUAL(dock_design_compute(&p, &d, &err), DOCK_OK);
  CU_ASSERT_EQUAL(dock_params_set_text(&p, "m2", "30", "test", &err), DOCK_OK);
  err.msg[0] = '\0';
  CU_ASSERT_EQUAL(dock_design_compute(&p, &d, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_NOT_EQUAL(err.msg[0], '\0');

  CU_ASSERT_EQUAL(dock_design_compute(NULL, &d, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_EQUAL(dock_design_compute(&p, NULL, &err), DOCK_ERR_BAD_PARAM);
}

static void test_U_cmd_uses_margin_and_larger_U_min(void)
{
  dock_design d = case_F();
  /* mu_t < m3 always, so the printed eq. 28 is always the larger of the two. */
  CU_ASSERT_TRUE(d.U_min > d.U_min_anchored);
  CU_ASSERT_DOUBLE_EQUAL(d.U_cmd, d.U_min * 1.1, 1e-15);
  CU_ASSERT_DOUBLE_EQUAL(d.U_planned, d.U_cmd, 0); /* U not given */
  CU_ASSERT_TRUE(d.req2_ok);

  dock_params p;
  dock_error err = {{0}};
  dock_params_defaults(&p);
  CU_ASSERT_EQUAL(dock_params_set_text(&p, "U_margin", "1.5", "test", &err), DOCK_OK);
  CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &err), DOCK_OK);
  d = design_of(&p);
  CU_ASSERT_DOUBLE_EQUAL(d.U_cmd, d.U_min * 1.5, 1e-15);

  /* The paper's 0.303 m/s, and 0.504 (above the anchored 0.5031, below the printed 0.5056), fail. */
  const char *fails[] = {"0.303", "0.504"};
  for (size_t i = 0; i < 2; i++) {
    dock_params_defaults(&p);
    CU_ASSERT_EQUAL(dock_params_set_text(&p, "U", fails[i], "test", &err), DOCK_OK);
    CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &err), DOCK_OK);
    d = design_of(&p);
    CU_ASSERT_DOUBLE_EQUAL(d.U_planned, atof(fails[i]), 0);
    CU_ASSERT_FALSE(d.req2_ok);
  }
  dock_params_defaults(&p);
  CU_ASSERT_EQUAL(dock_params_set_text(&p, "U", "0.5057", "test", &err), DOCK_OK);
  CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &err), DOCK_OK);
  d = design_of(&p);
  CU_ASSERT_TRUE(d.req2_ok);

  /* Margin 1 plans at exactly the requirement, which passes. */
  dock_params_defaults(&p);
  CU_ASSERT_EQUAL(dock_params_set_text(&p, "U_margin", "1", "test", &err), DOCK_OK);
  CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &err), DOCK_OK);
  d = design_of(&p);
  CU_ASSERT_TRUE(d.req2_ok);
}

static void test_restitution_below_one_scales_U_post_and_U_min(void)
{
  dock_params p;
  dock_error err = {{0}};
  dock_params_defaults(&p);
  CU_ASSERT_EQUAL(dock_params_set_text(&p, "e_star", "0.5", "test", &err), DOCK_OK);
  CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &err), DOCK_OK);
  dock_design d = design_of(&p), f = case_F();
  CU_ASSERT_DOUBLE_EQUAL(d.U_post_ratio, 1 - 1.5 * d.e_I, 1e-15);
  CU_ASSERT_DOUBLE_EQUAL(d.U_min, f.U_min * 2 / 1.5, 1e-12);
  CU_ASSERT_DOUBLE_EQUAL(d.U_min_anchored, f.U_min_anchored * 2 / 1.5, 1e-12);
}

static void test_given_m_f_and_b_f_drive_the_gains(void)
{
  dock_params p;
  dock_error err = {{0}};
  dock_params_defaults(&p);
  CU_ASSERT_EQUAL(dock_params_set_text(&p, "m_f", "80", "test", &err), DOCK_OK);
  CU_ASSERT_EQUAL(dock_params_set_text(&p, "b_f", "100", "test", &err), DOCK_OK);
  CU_ASSERT_EQUAL_FATAL(dock_params_finalize(&p, &err), DOCK_OK);
  dock_design d = design_of(&p);
  CU_ASSERT_DOUBLE_EQUAL(d.m_f, 80, 0);
  CU_ASSERT_DOUBLE_EQUAL(d.b_f, 100, 0);
  CU_ASSERT_DOUBLE_EQUAL(d.k_d, 100 * d.mu_c / 80, 1e-12);
  CU_ASSERT_DOUBLE_EQUAL(d.omega_cl, sqrt(513.3 / 80), 1e-12);
}

int main(void)
{
  if (CU_initialize_registry() != CUE_SUCCESS) return CU_get_error();
  CU_pSuite s = CU_add_suite("design", NULL, NULL);
  if (s == NULL) {
    CU_cleanup_registry();
    return CU_get_error();
  }
#define ADD(t) CU_add_test(s, #t, t)
  ADD(test_case_A_e_I_is_0_9809);
  ADD(test_case_F_effective_masses_and_e_I);
  ADD(test_case_F_gains_k_p_500_k_d_279);
  ADD(test_paper_b_f_282_8_is_2_sqrt_40_times_500_and_misses_k_d_279);
  ADD(test_case_F_omega_and_settling);
  ADD(test_case_F_U_min_printed_and_anchored);
  ADD(test_case_F_t_imp_from_K_i_and_K_i_from_t_imp);
  ADD(test_table2_eq21_B_to_E);
  ADD(test_inverse_eq23_round_trips);
  ADD(test_case_F_e_I_below_0_02_holds_for_m2_40_and_for_every_m2);
  ADD(test_m2_for_e_I_rejects_bad_arguments);
  ADD(test_rejects_unfinalized_params);
  ADD(test_U_cmd_uses_margin_and_larger_U_min);
  ADD(test_restitution_below_one_scales_U_post_and_U_min);
  ADD(test_given_m_f_and_b_f_drive_the_gains);
#undef ADD
  CU_basic_set_mode(CU_BRM_VERBOSE);
  CU_basic_run_tests();
  unsigned failed = CU_get_number_of_failures() + CU_get_number_of_tests_failed();
  CU_cleanup_registry();
  return failed ? DOCK_EXIT_FAILURE : DOCK_EXIT_OK;
}
