/* The paper's results reproduced by whole in-process runs (dock_run): Table 2, cases A and F. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dock_design.h"
#include "dock_output.h"
#include "dock_run.h"
#include "test_util.h"

static dock_plant pl;

static dock_run_result run(const dock_params *p)
{
  dock_run_result r;
  dock_error err = {{0}};
  int rc = dock_run(p, &pl, NULL, &r, &err);
  if (rc != DOCK_OK) fprintf(stderr, "\n  dock_run: %s\n", err.msg);
  CU_ASSERT_FATAL(rc == DOCK_OK);
  return r;
}

typedef struct mass_case {
  const char *name, *m1, *m2, *m3, *m4;
} mass_case;

static void test_table2_post_impact_velocity_converges_to_eq_21(void)
{
  static const mass_case cases[] = {{"B", "m1=150", "m2=40", "m3=30", "m4=2500"},
                                    {"C", "m1=1500", "m2=1500", "m3=2000", "m4=2000"},
                                    {"D", "m1=200", "m2=50", "m3=400", "m4=500"},
                                    {"E", "m1=80", "m2=1500", "m3=30", "m4=400"}};
  static const char *t_imps[] = {"t_imp=0.01", "t_imp=0.003", "t_imp=0.001"};
  for (int c = 0; c < 4; c++) {
    double prev = INFINITY;
    for (int i = 0; i < 3; i++) {
      dock_params p = scenario_with(cases[c].m1, cases[c].m2, cases[c].m3, cases[c].m4, "U=0.05", t_imps[i], NULL);
      dock_design d;
      dock_error err;
      CU_ASSERT_FATAL(dock_design_compute(&p, &d, &err) == DOCK_OK);
      dock_run_result r = run(&p);
      CU_ASSERT_FATAL(r.summary.has_u_rel_post);
      CU_ASSERT_DOUBLE_EQUAL(r.summary.U_rel_pre, 0.05, 1e-12);
      double e = fabs(r.summary.U_rel_post_first - d.U_post_ratio * 0.05);
      printf("\n    case %s %s: U+ = %.6f, eq. 21 %.6f, error %.3g", cases[c].name, t_imps[i], r.summary.U_rel_post_first,
             d.U_post_ratio * 0.05, e);
      CU_ASSERT(e < 5e-4);
      CU_ASSERT(e < prev); /* shrinks as the contact gets more impulsive */
      prev = e;
    }
  }
}

static void test_case_A_rebounds(void)
{
  dock_params p = scenario_with("m1=40", "m2=1500", "m3=2000", "m4=20", "U=0.05", NULL);
  dock_run_result r = run(&p);
  CU_ASSERT_EQUAL(r.summary.verdict, DOCK_LATCH_VERDICT_REBOUND);
  CU_ASSERT(r.summary.U_rel_post_first < 0.0);
  CU_ASSERT(!r.summary.latched);
}

static void test_case_F_at_0_303_is_not_latched_by_impact_1(void)
{
  dock_params p = scenario_with("U=0.303", NULL);
  dock_run_result r = run(&p);
  CU_ASSERT(r.summary.verdict != DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT);
  CU_ASSERT(r.summary.contacts >= 2);
  CU_ASSERT_FATAL(r.summary.has_y3_peak);
  CU_ASSERT(r.summary.y3_peak_after_first_impact < 0.0);
  /* the paper's figure 7b: with further impacts allowed, it latches all the same */
  CU_ASSERT_EQUAL(r.summary.verdict, DOCK_LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS);
}

static void test_case_F_at_0_7_latches_at_first_impact(void)
{
  dock_params p = scenario_with("U=0.7", NULL);
  dock_run_result r = run(&p);
  CU_ASSERT_EQUAL(r.summary.verdict, DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT);
  CU_ASSERT_EQUAL(r.summary.contacts_before_latch, 1);
  CU_ASSERT(r.summary.t_latch > r.summary.t_first_contact);
  CU_ASSERT_DOUBLE_EQUAL(r.summary.t_first_contact, 0.6 / 0.7, 1e-12);
  /* the run ends at the last sample at or before capture + settle_time */
  CU_ASSERT(r.t_end <= r.summary.t_latch + p.settle_time);
  CU_ASSERT(r.t_end + p.dt_control > r.summary.t_latch + p.settle_time);
}

static void test_case_F_at_paper_U_min_latches_at_impact_2(void)
{
  /* docs/model.md, section 8: eq. 28 is necessary, not sufficient */
  dock_params p = scenario_with("U=0.5031", NULL);
  dock_run_result r = run(&p);
  CU_ASSERT_EQUAL(r.summary.verdict, DOCK_LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS);
  CU_ASSERT_EQUAL(r.summary.contacts_before_latch, 2);
}

static void test_planner_velocity_is_used_when_U_not_given(void)
{
  dock_params p = scenario_with(NULL, NULL);
  dock_run_result r = run(&p);
  CU_ASSERT(r.U_planned);
  CU_ASSERT_DOUBLE_EQUAL(r.U, 1.1 * 0.505624613720495, 1e-9);
}

static void test_run_ends_at_T_and_rows_include_both_ends(void)
{
  dock_params p = scenario_with("U=0.01", "T=2", NULL);
  dock_run_result r = run(&p);
  CU_ASSERT_EQUAL(r.samples, 2001);
  CU_ASSERT_DOUBLE_EQUAL(r.t_end, 2.0, 1e-12);
  CU_ASSERT_EQUAL(r.summary.verdict, DOCK_LATCH_VERDICT_NO_CAPTURE);
  CU_ASSERT(!r.summary.has_u_rel_post);
}

static void test_heavy_case_A_fast_ends_model_limit(void)
{
  dock_params p = scenario_with("m1=40", "m2=1500", "m3=2000", "m4=20", "U=1", NULL);
  dock_run_result r = run(&p);
  CU_ASSERT_EQUAL(r.summary.verdict, DOCK_LATCH_VERDICT_MODEL_LIMIT);
  CU_ASSERT_DOUBLE_EQUAL(r.summary.max_penetration, p.r3x, 1e-12);
}

typedef struct thrust_probe {
  double F_thr_last_free; /* [N] thrust at the last sample before contact */
  int rows_thrusting;
  const dock_plant *pl;
} thrust_probe;

static int watch_thrust(void *user, const dock_row *row)
{
  thrust_probe *t = user;
  if (row->F_thr != 0.0) t->rows_thrusting++;
  if (row->x[DOCK_PX3] - row->x[DOCK_PX2] > 0.0) t->F_thr_last_free = row->F_thr;
  return DOCK_OK;
}

static void test_guided_approach_cuts_thrust_before_contact_and_latches(void)
{
  dock_params p = scenario_with("approach=guided", "U=0.7", NULL);
  thrust_probe t = {NAN, 0, &pl};
  dock_run_sink sink = {&t, watch_thrust, NULL};
  dock_run_result r;
  dock_error err;
  CU_ASSERT_FATAL(dock_run(&p, &pl, &sink, &r, &err) == DOCK_OK);
  CU_ASSERT(t.rows_thrusting > 1000);      /* it did accelerate from rest */
  CU_ASSERT_EQUAL(t.F_thr_last_free, 0.0); /* and the impact is free-floating */
  CU_ASSERT_EQUAL(r.summary.verdict, DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT);
  CU_ASSERT_DOUBLE_EQUAL(r.summary.U_rel_pre, 0.7, 0.05);
}

typedef struct order_probe {
  double t_last_row, t_last_event;
  int late;
} order_probe;

static int order_row(void *user, const dock_row *row)
{
  order_probe *o = user;
  if (row->t < o->t_last_event) o->late++;
  o->t_last_row = row->t;
  return DOCK_OK;
}

static int order_event(void *user, const dock_plant_event *ev)
{
  order_probe *o = user;
  if (ev->t < o->t_last_row) o->late++;
  o->t_last_event = ev->t;
  return DOCK_OK;
}

static void test_event_at_period_end_is_not_later_than_the_next_sample(void)
{
  /* a pawl maximum located at a period's end rounded one ulp past it (5.385000000000001 s) and
   * the monitor then saw the next sample as time going back: found by a Monte Carlo study */
  dock_params p = scenario_with("U=0.05", "k_t=394.61660153810732", "m3=19.675153916964788", NULL);
  order_probe o = {0, 0, 0};
  dock_run_sink sink = {&o, order_row, order_event};
  dock_run_result r;
  dock_error err;
  CU_ASSERT_EQUAL_FATAL(dock_run(&p, &pl, &sink, &r, &err), DOCK_OK);
  CU_ASSERT_EQUAL(o.late, 0);
}

static int check_row_round_trip(void *user, const dock_row *row)
{
  int *bad = user;
  char line[512];
  dock_trajectory_format_row(row, line, sizeof line);
  const double want[] = {row->t,    row->x[0], row->x[1], row->x[2], row->x[3], row->x[4], row->x[5],
                         row->x[6], row->x[7], row->x[8], row->x[9], row->F_ix, row->F_iy, row->F_c};
  char *p = line;
  for (int i = 0; i < 14; i++) {
    char *end;
    double v = strtod(p, &end);
    if (memcmp(&v, &want[i], sizeof v) != 0 || *end != ',') (*bad)++;
    p = end + 1;
  }
  return DOCK_OK;
}

static void test_trajectory_numbers_read_back_bit_exact(void)
{
  dock_params p = scenario_with("U=0.7", "T=3", NULL);
  int bad = 0;
  dock_run_sink sink = {&bad, check_row_round_trip, NULL};
  dock_run_result r;
  dock_error err;
  CU_ASSERT_FATAL(dock_run(&p, &pl, &sink, &r, &err) == DOCK_OK);
  CU_ASSERT(r.samples > 2000);
  CU_ASSERT_EQUAL(bad, 0);
}

int main(void)
{
  static const test_entry tests[] = {
      {"test_table2_post_impact_velocity_converges_to_eq_21", test_table2_post_impact_velocity_converges_to_eq_21},
      {"test_case_A_rebounds", test_case_A_rebounds},
      {"test_case_F_at_0_303_is_not_latched_by_impact_1", test_case_F_at_0_303_is_not_latched_by_impact_1},
      {"test_case_F_at_0_7_latches_at_first_impact", test_case_F_at_0_7_latches_at_first_impact},
      {"test_case_F_at_paper_U_min_latches_at_impact_2", test_case_F_at_paper_U_min_latches_at_impact_2},
      {"test_planner_velocity_is_used_when_U_not_given", test_planner_velocity_is_used_when_U_not_given},
      {"test_run_ends_at_T_and_rows_include_both_ends", test_run_ends_at_T_and_rows_include_both_ends},
      {"test_heavy_case_A_fast_ends_model_limit", test_heavy_case_A_fast_ends_model_limit},
      {"test_guided_approach_cuts_thrust_before_contact_and_latches",
       test_guided_approach_cuts_thrust_before_contact_and_latches},
      {"test_event_at_period_end_is_not_later_than_the_next_sample", test_event_at_period_end_is_not_later_than_the_next_sample},
      {"test_trajectory_numbers_read_back_bit_exact", test_trajectory_numbers_read_back_bit_exact},
      {NULL, NULL}};
  return run_suite("paper", tests);
}
