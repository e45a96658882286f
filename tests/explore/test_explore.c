/* dock-explore: the search library and the studies against independent references (issue 4). */
#include <CUnit/Basic.h>
#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_design.h"
#include "dock_explore.h"
#include "dock_refine.h"
#include "dock_run.h"
#include "dock_exit.h"

#ifndef EXPLORE_PROG
#error "EXPLORE_PROG (path of dock-explore) must be defined"
#endif
#ifndef SIM_PROG
#error "SIM_PROG (path of dock-sim) must be defined"
#endif
#ifndef WORK_DIR
#error "WORK_DIR must be defined"
#endif

static dock_params scenario(const char *const *sets)
{
  dock_params p;
  dock_error e = {{0}};
  dock_params_defaults(&p);
  for (; sets && *sets; sets++)
    if (dock_params_set_assignment(&p, *sets, &e) != DOCK_OK) CU_FAIL_FATAL(e.msg);
  if (dock_params_finalize(&p, &e) != DOCK_OK) CU_FAIL_FATAL(e.msg);
  return p;
}

static dock_latch_verdict verdict_at(const dock_params *base, double U)
{
  dock_params p = *base;
  dock_error e = {{0}};
  CU_ASSERT_EQUAL_FATAL(dock_params_set_number(&p, DOCK_DP_U, U, &e), DOCK_OK);
  dock_plant *pl = malloc(sizeof *pl);
  dock_run_result r;
  CU_ASSERT_EQUAL_FATAL(dock_run(&p, pl, NULL, &r, &e), DOCK_OK);
  free(pl);
  return r.summary.verdict;
}

/* Every row's command against the impedance law written out here with the given gains. */
typedef struct gain_check {
  double k_p, k_d, L0;       /* [N/m], [N s/m], [m] the gains the commands must follow */
  double k_p_true, k_d_true; /* [N/m], [N s/m] the gains the truth's masses would give */
  long rows, off;            /* [-] rows seen, rows whose command is not the law's */
  double max_dev_true;       /* [N] largest distance of a command from the truth's law */
} gain_check;

static int check_row_gains(void *user, const dock_row *r)
{
  gain_check *g = user;
  double d = r->x[DOCK_PX2] - r->x[DOCK_PX1] - g->L0, rate = r->x[DOCK_PV2] - r->x[DOCK_PV1];
  double nominal = -g->k_p * d - g->k_d * rate, truth = -g->k_p_true * d - g->k_d_true * rate;
  g->rows++;
  if (fabs(r->F_c - nominal) > 1e-12 * (1.0 + fabs(nominal))) g->off++;
  if (fabs(r->F_c - truth) > g->max_dev_true) g->max_dev_true = fabs(r->F_c - truth);
  return DOCK_OK;
}

/* Issue 15: a study's controller holds the design values. With m2 dispersed by +20 %, every
 * command still follows the nominal k_p, k_d (mu_c of the nominal masses) and has no force
 * term, and it measurably differs from what the true masses would give. */
static void test_dispersed_m2_leaves_the_controller_at_nominal_gains(void)
{
  dock_params design = scenario((const char *const[]){"U=0.6", NULL});
  dock_explore_hold_design(&design);
  dock_params truth = design;
  dock_error e = {{0}};
  CU_ASSERT_EQUAL_FATAL(dock_params_set_number(&truth, DOCK_DP_m2, 1.2 * design.m2, &e), DOCK_OK);
  CU_ASSERT_EQUAL(truth.m_f, design.m_f); /* held at the design value, not following m2 */
  gain_check g = {0};
  dock_impedance_gains(&design, &g.k_p, &g.k_d);
  dock_impedance_gains(&truth, &g.k_p_true, &g.k_d_true);
  g.L0 = design.L0;
  dock_plant *pl = malloc(sizeof *pl);
  dock_run_sink sink = {&g, check_row_gains, NULL};
  dock_run_result r;
  CU_ASSERT_EQUAL_FATAL(dock_run_designed(&truth, &design, pl, &sink, &r, &e), DOCK_OK);
  CU_ASSERT(g.rows > 1000);
  CU_ASSERT_EQUAL(g.off, 0);
  CU_ASSERT(g.max_dev_true > 1e-3);
  /* the truth as its own design is refused: m_f (held) != m2 needs a load cell it does not have */
  CU_ASSERT_EQUAL(dock_run(&truth, pl, NULL, &r, &e), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_PTR_NOT_NULL(strstr(e.msg, "load_cell"));
  free(pl);
}

/* Eq. 23 written out independently of gnc/: e_I = mu_i / m_i_ef. */
static double eq23(double m1, double m2, double m3, double m4)
{
  double mu_i = m2 * m3 / (m2 + m3), mc = m1 + m2, mt = m3 + m4;
  return mu_i / (mc * mt / (mc + mt));
}

/* Read a whole file (caller frees). */
static char *slurp(const char *path)
{
  FILE *fp = fopen(path, "rb");
  if (fp == NULL) return NULL;
  fseek(fp, 0, SEEK_END);
  long n = ftell(fp);
  fseek(fp, 0, SEEK_SET);
  char *s = malloc((size_t)n + 1);
  size_t got = fread(s, 1, (size_t)n, fp);
  s[got] = '\0';
  fclose(fp);
  return s;
}

static void test_fig6_values_match_eq_23(void)
{
  /* Library at chosen points, including the paper's case F (m4/m3 = 100, m1/m2 = 1500/40). */
  const double pts[][4] = {{1500, 40, 20, 2000}, {40, 1500, 2000, 20}, {150, 40, 30, 2500}, {1500, 1500, 2000, 2000}};
  for (int i = 0; i < 4; i++)
    CU_ASSERT_DOUBLE_EQUAL(dock_design_e_I(pts[i][0], pts[i][1], pts[i][2], pts[i][3]),
                           eq23(pts[i][0], pts[i][1], pts[i][2], pts[i][3]), 1e-14);
  CU_ASSERT_DOUBLE_EQUAL(eq23(40, 1500, 2000, 20), 0.9809, 5e-5); /* the paper's case A */
  CU_ASSERT(eq23(1500, 40, 20, 2000) < 0.02);                     /* the paper's case F */

  /* The program's fig6.csv: m4/m3 = 1, 10, 100, 1000 for m1/m2 = 37.5 and 2 (m1 = 1500, m3 = 20). */
  char cmd[2048];
  snprintf(cmd, sizeof cmd, "'%s' fig6 --ratio 1:1000:4 --chaser-ratios 37.5,2 --quiet --out '%s/fig6' >/dev/null", EXPLORE_PROG,
           WORK_DIR);
  CU_ASSERT_EQUAL_FATAL(system(cmd), 0);
  char path[1024];
  snprintf(path, sizeof path, "%s/fig6/fig6.csv", WORK_DIR);
  FILE *fp = fopen(path, "r");
  CU_ASSERT_PTR_NOT_NULL_FATAL(fp);
  char line[512];
  CU_ASSERT_PTR_NOT_NULL(fgets(line, sizeof line, fp));
  CU_ASSERT_STRING_EQUAL(line, "m4_over_m3,e_I_m1_over_m2_37.5,e_I_m1_over_m2_2\n");
  const double want_ratio[] = {1, 10, 100, 1000};
  int rows = 0;
  while (fgets(line, sizeof line, fp)) {
    double r, a, b;
    CU_ASSERT_EQUAL_FATAL(sscanf(line, "%lf,%lf,%lf", &r, &a, &b), 3);
    CU_ASSERT_DOUBLE_EQUAL(r, want_ratio[rows], 1e-9 * want_ratio[rows]);
    CU_ASSERT_DOUBLE_EQUAL(a, eq23(1500, 1500 / 37.5, 20, 20 * r), 1e-15);
    CU_ASSERT_DOUBLE_EQUAL(b, eq23(1500, 1500 / 2.0, 20, 20 * r), 1e-15);
    rows++;
  }
  fclose(fp);
  CU_ASSERT_EQUAL(rows, 4);
}

static double json_num(const cJSON *o, const char *k)
{
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

/* dock-sim's summary.json is printed by cJSON, which prints 15 digits when they read back within an
 * epsilon (not always bit-exact): allow 2 ulp. map.csv itself is %.17g. */
static bool same_or_both_nan(double a, double b)
{
  return (isnan(a) && isnan(b)) || fabs(a - b) <= 2.0 * 2.220446049250313e-16 * fmax(fabs(a), fabs(b));
}

/* Every cell of a small map around the latch boundary equals `dock-sim --json` with the same parameters. */
static void test_map_cell_equals_dock_sim_run(void)
{
  char cmd[2048], path[1024];
  snprintf(cmd, sizeof cmd, "'%s' map --x U=0.6:0.7:3 --y k_f=300:700:3 --threads 2 --quiet --out '%s/map' >/dev/null",
           EXPLORE_PROG, WORK_DIR);
  CU_ASSERT_EQUAL_FATAL(system(cmd), 0);
  snprintf(path, sizeof path, "%s/map/map.csv", WORK_DIR);
  FILE *fp = fopen(path, "r");
  CU_ASSERT_PTR_NOT_NULL_FATAL(fp);
  char line[1024];
  CU_ASSERT_PTR_NOT_NULL(fgets(line, sizeof line, fp));
  int cells = 0, kinds_first = 0, kinds_multi = 0;
  while (fgets(line, sizeof line, fp)) {
    int ix, iy, code, contacts, cbl;
    double U, kf;
    char verdict[64];
    char post[64] = "", y3[64] = "", tl[64] = "";
    /* ix,iy,U,k_f,verdict,code,contacts,contacts_before_latch,U,U_rel_post_first,y3_peak,t_latch,max_pen */
    char *f[13] = {0};
    int nf = 0;
    for (char *p = line; nf < 13; nf++) {
      f[nf] = p;
      char *c = strpbrk(p, ",\n");
      if (c == NULL) break;
      *c = '\0';
      p = c + 1;
    }
    CU_ASSERT_EQUAL_FATAL(nf, 13);
    ix = atoi(f[0]);
    iy = atoi(f[1]);
    U = strtod(f[2], NULL);
    kf = strtod(f[3], NULL);
    snprintf(verdict, sizeof verdict, "%s", f[4]);
    code = atoi(f[5]);
    contacts = atoi(f[6]);
    cbl = atoi(f[7]);
    snprintf(post, sizeof post, "%s", f[9]);
    snprintf(y3, sizeof y3, "%s", f[10]);
    snprintf(tl, sizeof tl, "%s", f[11]);
    (void)ix;
    (void)iy;
    (void)code;
    char out[1024];
    snprintf(out, sizeof out, "%s/map/sim.json", WORK_DIR);
    snprintf(cmd, sizeof cmd, "'%s' --json --set U=%s --set k_f=%s > '%s'", SIM_PROG, f[2], f[3], out);
    CU_ASSERT_EQUAL_FATAL(system(cmd), 0);
    char *text = slurp(out);
    cJSON *j = cJSON_Parse(text);
    free(text);
    CU_ASSERT_PTR_NOT_NULL_FATAL(j);
    CU_ASSERT_STRING_EQUAL(cJSON_GetObjectItemCaseSensitive(j, "verdict")->valuestring, verdict);
    CU_ASSERT_EQUAL(json_num(j, "contacts"), contacts);
    CU_ASSERT_EQUAL(json_num(j, "contacts_before_latch"), cbl);
    CU_ASSERT(same_or_both_nan(json_num(j, "U"), U));
    CU_ASSERT(same_or_both_nan(json_num(j, "U_rel_post_first"), post[0] ? strtod(post, NULL) : NAN));
    CU_ASSERT(same_or_both_nan(json_num(j, "y3_peak_after_first_impact"), y3[0] ? strtod(y3, NULL) : NAN));
    CU_ASSERT(same_or_both_nan(json_num(j, "t_latch"), tl[0] ? strtod(tl, NULL) : NAN));
    kinds_first += strcmp(verdict, "LATCHED_FIRST_IMPACT") == 0;
    kinds_multi += strcmp(verdict, "LATCHED_MULTIPLE_IMPACTS") == 0;
    (void)kf;
    cJSON_Delete(j);
    cells++;
  }
  fclose(fp);
  CU_ASSERT_EQUAL(cells, 9);
  /* The grid straddles the boundary: both verdicts appear, so the comparison means something. */
  CU_ASSERT(kinds_first > 0);
  CU_ASSERT(kinds_multi > 0);
}

static void test_refined_velocity_brackets_the_first_impact_latch(void)
{
  dock_params p = scenario(NULL); /* case F */
  dock_refine_opts o;
  dock_refine_opts_defaults(&o);
  dock_refine_result r;
  dock_error e = {{0}};
  dock_plant *pl = malloc(sizeof *pl);
  CU_ASSERT_EQUAL_FATAL(dock_refine_first_latch(&p, &o, pl, &r, &e), DOCK_OK);
  free(pl);
  dock_design d;
  dock_design_compute(&p, &d, &e);
  CU_ASSERT_TRUE(r.found);
  CU_ASSERT_FALSE(r.at_floor);
  CU_ASSERT(r.U_first >= d.U_min);
  CU_ASSERT(r.U_first >= d.U_min_anchored);
  CU_ASSERT(r.U_first - r.U_below <= o.tol);
  CU_ASSERT(r.U_first > r.U_below);
  CU_ASSERT_EQUAL(verdict_at(&p, r.U_first), DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT);
  CU_ASSERT_NOT_EQUAL(verdict_at(&p, r.U_below), DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT);
  /* Just above (by the bracket) still latches at impact 1. */
  CU_ASSERT_EQUAL(verdict_at(&p, r.U_first + o.tol), DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT);
  CU_ASSERT_DOUBLE_EQUAL(r.U_cmd, r.U_first * p.U_margin, 1e-15);
  printf("\n  case F: lowest first-impact latch U = %.6f m/s (eq. 28 %.6f), %ld runs\n", r.U_first, d.U_min, r.runs);
}

static void test_early_stop_agrees_with_the_full_run(void)
{
  const double Us[] = {0.3, 0.5031, 0.6, 0.663, 0.7, 1.0, 1.5};
  const double kfs[] = {100, 513.3, 2000};
  dock_plant *pl = malloc(sizeof *pl);
  for (int i = 0; i < 7; i++)
    for (int k = 0; k < 3; k++) {
      dock_params p = scenario(NULL);
      dock_error e = {{0}};
      CU_ASSERT_EQUAL_FATAL(dock_params_set_number(&p, DOCK_DP_U, Us[i], &e), DOCK_OK);
      CU_ASSERT_EQUAL_FATAL(dock_params_set_number(&p, DOCK_DP_k_f, kfs[k], &e), DOCK_OK);
      bool early, full;
      CU_ASSERT_EQUAL(dock_refine_latches_first(&p, NULL, pl, true, &early, &e), DOCK_OK);
      CU_ASSERT_EQUAL(dock_refine_latches_first(&p, NULL, pl, false, &full, &e), DOCK_OK);
      CU_ASSERT_EQUAL(early, full);
      CU_ASSERT_EQUAL(full, verdict_at(&p, Us[i]) == DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT);
    }
  free(pl);
}

/* The generators against their authors' published outputs (the reference C code, as the tests of
 * the rand_xoshiro crate carry them): xoshiro256** from the state {1, 2, 3, 4}; splitmix64 from 0
 * and from 1477776061723855037. */
static void test_rng_matches_published_vectors(void)
{
  static const uint64_t xoshiro[10] = {11520u,
                                       0u,
                                       1509978240u,
                                       1215971899390074240u,
                                       1216172134540287360u,
                                       607988272756665600u,
                                       16172922978634559625u,
                                       8476171486693032832u,
                                       10595114339597558777u,
                                       2904607092377533576u};
  dock_rng g = {{1, 2, 3, 4}};
  for (int i = 0; i < 10; i++) CU_ASSERT_EQUAL(dock_rng_next(&g), xoshiro[i]);
  uint64_t x = 0;
  CU_ASSERT_EQUAL(dock_splitmix64(&x), 0xE220A8397B1DCDAFu);
  static const uint64_t splitmix[5] = {1985237415132408290u, 2979275885539914483u, 13511426838097143398u, 8488337342461049707u,
                                       15141737807933549159u};
  x = 1477776061723855037u;
  for (int i = 0; i < 5; i++) CU_ASSERT_EQUAL(dock_splitmix64(&x), splitmix[i]);
}

static void test_rng_is_reproducible_per_stream(void)
{
  dock_rng a, b, c;
  dock_rng_seed(&a, 42, 7);
  dock_rng_seed(&b, 42, 7);
  dock_rng_seed(&c, 42, 8);
  int differ = 0;
  for (int i = 0; i < 1000; i++) {
    uint64_t x = dock_rng_next(&a), y = dock_rng_next(&b), z = dock_rng_next(&c);
    CU_ASSERT_EQUAL(x, y);
    differ += x != z;
  }
  CU_ASSERT(differ > 990);
  double sum = 0, sum2 = 0, zmax = 0;
  dock_rng_seed(&a, 1, 0);
  for (int i = 0; i < 100000; i++) {
    double u = dock_rng_uniform(&a);
    CU_ASSERT(u >= 0 && u < 1);
    double z = dock_rng_normal(&a);
    sum += z;
    sum2 += z * z;
    if (fabs(z) > zmax) zmax = fabs(z);
  }
  CU_ASSERT(fabs(sum / 1e5) < 0.02);
  CU_ASSERT(fabs(sum2 / 1e5 - 0.973) < 0.02); /* variance of a normal truncated at 3 sigma */
  CU_ASSERT(zmax <= 3.0);
}

static void test_wilson_interval_known_values(void)
{
  double lo, hi;
  dock_wilson(5, 10, 1.959963984540054, &lo, &hi);
  CU_ASSERT_DOUBLE_EQUAL(lo, 0.2365931, 1e-6);
  CU_ASSERT_DOUBLE_EQUAL(hi, 0.7634069, 1e-6);
  dock_wilson(0, 1000, 1.959963984540054, &lo, &hi);
  CU_ASSERT_EQUAL(lo, 0.0);
  CU_ASSERT_DOUBLE_EQUAL(hi, 0.0038267, 1e-6);
  dock_wilson(1000, 1000, 1.959963984540054, &lo, &hi);
  CU_ASSERT_DOUBLE_EQUAL(lo, 1 - 0.0038267, 1e-6);
  CU_ASSERT_EQUAL(hi, 1.0);
}

static void test_ranges_and_dispersions_parse_and_reject(void)
{
  dock_range r;
  dock_dispersion d;
  dock_error e;
  CU_ASSERT_EQUAL(dock_range_parse("k_f=100:2000:39", NULL, &r, &e), DOCK_OK);
  CU_ASSERT_EQUAL(r.id, DOCK_DP_k_f);
  CU_ASSERT_EQUAL(dock_range_value(&r, 0), 100);
  CU_ASSERT_EQUAL(dock_range_value(&r, 38), 2000);
  CU_ASSERT_EQUAL(dock_range_value(&r, 1), 150);
  CU_ASSERT_EQUAL(dock_range_parse("k_z=1:2:3", NULL, &r, &e), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_PTR_NOT_NULL(strstr(e.msg, "unknown parameter 'k_z'"));
  CU_ASSERT_EQUAL(dock_range_parse("U=1:2:0", NULL, &r, &e), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_EQUAL(dock_range_parse("U=2:1:5", NULL, &r, &e), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_EQUAL(dock_range_parse("U=1:1:5", NULL, &r, &e), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_EQUAL(dock_range_parse("contact=1:2:2", NULL, &r, &e), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_EQUAL(dock_dispersion_parse("k_t=10%", &d, &e), DOCK_OK);
  CU_ASSERT(d.relative && d.kind == DOCK_DISP_UNIFORM && fabs(d.amount - 0.1) < 1e-15);
  CU_ASSERT_EQUAL(dock_dispersion_parse("U=0.01", &d, &e), DOCK_OK);
  CU_ASSERT(!d.relative && d.amount == 0.01);
  CU_ASSERT_EQUAL(dock_dispersion_parse("m3=normal:5%", &d, &e), DOCK_OK);
  CU_ASSERT(d.relative && d.kind == DOCK_DISP_NORMAL);
  CU_ASSERT_EQUAL(dock_dispersion_parse("m3=-5%", &d, &e), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_EQUAL(dock_dispersion_parse("m3=normal:50%", &d, &e), DOCK_OK);
  dock_params p = scenario(NULL);
  CU_ASSERT_EQUAL(dock_dispersion_check(&p, &d, &e), DOCK_ERR_BAD_PARAM); /* 3 sigma = 150 %: negative mass */
}

typedef struct slot {
  double v[3];
  int verdict;
} slot;

typedef struct ctx {
  dock_params nominal;
  dock_dispersion d[3];
} ctx;

static int work(void *c, long i, void *s, dock_plant *pl, dock_error *err)
{
  ctx *x = c;
  slot *o = s;
  dock_params p;
  int rc = dock_disperse(&x->nominal, x->d, 3, 99, (uint64_t)i, &p, o->v, err);
  if (rc != DOCK_OK) return rc;
  dock_run_result r;
  rc = dock_run(&p, pl, NULL, &r, err);
  o->verdict = r.summary.verdict;
  return rc;
}

static void test_parallel_results_do_not_depend_on_thread_count(void)
{
  ctx c;
  const char *sets[] = {"U=0.663", NULL};
  c.nominal = scenario(sets);
  dock_explore_hold_design(&c.nominal);
  dock_error e;
  dock_dispersion_parse("k_t=10%", &c.d[0], &e);
  dock_dispersion_parse("m3=normal:5%", &c.d[1], &e);
  dock_dispersion_parse("U=0.01", &c.d[2], &e);
  enum { N = 64 };
  slot *ref = calloc(N, sizeof *ref);
  unsigned char done[N];
  for (int t = 1; t <= 3; t++) {
    slot *s = calloc(N, sizeof *s);
    memset(done, 0, sizeof done);
    dock_parallel par = {t, 0, 1, NULL, NULL, NULL, NULL, NULL};
    CU_ASSERT_EQUAL_FATAL(dock_parallel_for(N, sizeof *s, s, done, work, &c, &par, &e), DOCK_OK);
    for (int i = 0; i < N; i++) CU_ASSERT_EQUAL(done[i], 1);
    if (t == 1)
      memcpy(ref, s, N * sizeof *s);
    else
      CU_ASSERT_EQUAL(memcmp(ref, s, N * sizeof *s), 0);
    free(s);
  }
  int first = 0;
  for (int i = 0; i < N; i++) first += ref[i].verdict == DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT;
  CU_ASSERT(first > 0 && first < N); /* near the boundary: the dispersion matters */
  free(ref);
}

int main(void)
{
  if (CU_initialize_registry() != CUE_SUCCESS) return DOCK_EXIT_FAILURE;
  CU_pSuite s = CU_add_suite("explore", NULL, NULL);
  CU_add_test(s, "fig6 values match eq. 23", test_fig6_values_match_eq_23);
  CU_add_test(s, "a dispersed m2 leaves the controller at nominal gains",
              test_dispersed_m2_leaves_the_controller_at_nominal_gains);
  CU_add_test(s, "a latch-map cell equals a dock-sim run", test_map_cell_equals_dock_sim_run);
  CU_add_test(s, "refined velocity brackets the first-impact latch", test_refined_velocity_brackets_the_first_impact_latch);
  CU_add_test(s, "early stop agrees with the full run", test_early_stop_agrees_with_the_full_run);
  CU_add_test(s, "PRNG is reproducible per stream", test_rng_is_reproducible_per_stream);
  CU_add_test(s, "PRNG matches the published vectors", test_rng_matches_published_vectors);
  CU_add_test(s, "Wilson interval known values", test_wilson_interval_known_values);
  CU_add_test(s, "ranges and dispersions parse and reject", test_ranges_and_dispersions_parse_and_reject);
  CU_add_test(s, "parallel results do not depend on thread count", test_parallel_results_do_not_depend_on_thread_count);
  CU_basic_set_mode(CU_BRM_VERBOSE);
  CU_basic_run_tests();
  unsigned failed = CU_get_number_of_failures() + CU_get_number_of_tests_failed();
  unsigned ran = CU_get_number_of_tests_run();
  CU_cleanup_registry();
  return (failed == 0 && ran > 0) ? DOCK_EXIT_OK : DOCK_EXIT_FAILURE;
}
