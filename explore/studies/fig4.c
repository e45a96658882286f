/* fig4: per k_t and mass pair (m2, m3), the k_f with the lowest first-impact latch velocity, by
 * simulation search (the paper's figure 4; docs/explore.md, "How the figure-4 search works"). */
#include <cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_design.h"
#include "dock_refine.h"
#include "study.h"
#include "study_output.h"
#include "study_parse.h"

/** [-] golden-section ratio (sqrt(5) - 1) / 2 */
#define GOLDEN 0.6180339887498949

typedef struct f4_curve { /* the search at one k_f of one point */
  double U_first, U_below;
  int found, at_floor;
  long runs;
} f4_curve;

typedef struct f4_point { /* the best k_f of one point */
  double r_best, U_best, U_below, U_eq28, U_anch;
  int found, at_floor, edge;
  long runs;
} f4_point;

typedef struct fig4_study {
  dock_range kt, m2, m3, kfr;
  int golden;          /* golden-section steps after the grid */
  dock_refine_opts ro; /* the velocity search */
  /* results */
  dock_params base;
  long np, nc; /* points; points x k_f grid */
  f4_curve *cv;
  f4_point *pts;
  unsigned char *dc, *dp;
  bool case_F;                   /* the scenario's mission is case F's: the paper's point applies */
  char not_case_F[160];          /* otherwise, the parameters that differ */
  double *pair_eq28, *pair_anch; /* [m/s] eq. 28 (as printed, anchored) per mass pair (m2 slow, m3 fast) */
  bool paper_done;               /* the paper's point was searched */
  dock_refine_result paper;      /* at k_t = 360, k_f = 513.3 with the scenario's masses */
  dock_params paper_prm;
} fig4_study;

static void fig4_defaults(void *st)
{
  fig4_study *s = st;
  dock_error e;
  dock_range_parse("300:700:9", "k_t", &s->kt, &e);
  dock_range_parse("20:40:2", "m2", &s->m2, &e);
  dock_range_parse("20:40:2", "m3", &s->m3, &e);
  dock_range_parse("0.25:4:16", "k_f/k_t", &s->kfr, &e);
  s->golden = 4;
  dock_refine_opts_defaults(&s->ro);
}

static int fig4_parse(void *st, const char *opt, const char *v, dock_error *err)
{
  fig4_study *s = st;
  long n;
  if (strcmp(opt, "golden") == 0) {
    if (explore_parse_long(v, 0, 50, &n)) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--golden '%s': expected 0 to 50", v);
    s->golden = (int)n;
  } else if (strcmp(opt, "tol") == 0 || strcmp(opt, "scan") == 0) {
    return study_parse_search(opt, v, &s->ro, err);
  } else if (strcmp(opt, "kt") == 0) {
    return study_parse_axis(opt, v, "k_t", &s->kt, err);
  } else if (strcmp(opt, "m2") == 0) {
    return study_parse_axis(opt, v, "m2", &s->m2, err);
  } else if (strcmp(opt, "m3") == 0) {
    return study_parse_axis(opt, v, "m3", &s->m3, err);
  } else { /* kf-ratio */
    return study_parse_axis(opt, v, "k_f/k_t", &s->kfr, err);
  }
  return DOCK_OK;
}

/* The scenario of point @p pidx: k_t fastest, then m3, then m2. */
static void point_params(const fig4_study *s, long pidx, dock_params *p, dock_error *err)
{
  int ikt = (int)(pidx % s->kt.n), im3 = (int)(pidx / s->kt.n % s->m3.n), im2 = (int)(pidx / s->kt.n / s->m3.n);
  *p = s->base;
  dock_params_set_number(p, DOCK_DP_k_t, dock_range_value(&s->kt, ikt), err);
  dock_params_set_number(p, DOCK_DP_m2, dock_range_value(&s->m2, im2), err);
  dock_params_set_number(p, DOCK_DP_m3, dock_range_value(&s->m3, im3), err);
}

static int eval_at(const fig4_study *s, long pidx, double ratio, dock_plant *pl, dock_refine_result *r, dock_error *err)
{
  dock_params p;
  point_params(s, pidx, &p, err);
  int rc = dock_params_set_number(&p, DOCK_DP_k_f, ratio * p.k_t, err);
  if (rc != DOCK_OK) return rc;
  return dock_refine_first_latch(&p, &s->ro, pl, r, err);
}

/* Phase 1: item i is (point i / kfr.n, k_f grid value i % kfr.n). */
static int curve_work(void *ctx, long i, void *slot, dock_plant *pl, dock_error *err)
{
  const fig4_study *s = ctx;
  f4_curve *cv = slot;
  dock_refine_result r;
  int rc = eval_at(s, i / s->kfr.n, dock_range_value(&s->kfr, (int)(i % s->kfr.n)), pl, &r, err);
  cv->U_first = r.U_first;
  cv->U_below = r.U_below;
  cv->found = r.found;
  cv->at_floor = r.at_floor;
  cv->runs = r.runs;
  return rc;
}

/* Lower U is better; not found is worst. */
static bool better(double Ua, bool fa, double Ub, bool fb) { return fa && (!fb || Ua < Ub); }

static void take(f4_point *pt, double ratio, const dock_refine_result *r)
{
  pt->r_best = ratio, pt->U_best = r->U_first, pt->U_below = r->U_below, pt->at_floor = r->at_floor;
}

/* Golden-section refinement of @p pt between the neighbours of grid value @p best. */
static int golden_refine(const fig4_study *s, long pidx, int best, dock_plant *pl, f4_point *pt, long *runs, dock_error *err)
{
  double a = dock_range_value(&s->kfr, best > 0 ? best - 1 : 0);
  double b = dock_range_value(&s->kfr, best < s->kfr.n - 1 ? best + 1 : s->kfr.n - 1);
  double x1 = b - GOLDEN * (b - a), x2 = a + GOLDEN * (b - a);
  dock_refine_result r1, r2;
  if (s->golden <= 0 || !(b > a)) return DOCK_OK;
  int rc;
  if ((rc = eval_at(s, pidx, x1, pl, &r1, err)) != DOCK_OK) return rc;
  if ((rc = eval_at(s, pidx, x2, pl, &r2, err)) != DOCK_OK) return rc;
  *runs += r1.runs + r2.runs;
  for (int it = 0;; it++) {
    if (better(r1.U_first, r1.found, pt->U_best, true)) take(pt, x1, &r1);
    if (better(r2.U_first, r2.found, pt->U_best, true)) take(pt, x2, &r2);
    if (it + 1 >= s->golden) break;
    if (better(r1.U_first, r1.found, r2.U_first, r2.found) || (!r1.found && !r2.found)) {
      b = x2, x2 = x1, r2 = r1, x1 = b - GOLDEN * (b - a);
      if ((rc = eval_at(s, pidx, x1, pl, &r1, err)) != DOCK_OK) return rc;
      *runs += r1.runs;
    } else {
      a = x1, x1 = x2, r1 = r2, x2 = a + GOLDEN * (b - a);
      if ((rc = eval_at(s, pidx, x2, pl, &r2, err)) != DOCK_OK) return rc;
      *runs += r2.runs;
    }
  }
  return DOCK_OK;
}

/* Phase 2: item pidx is a point; it reads phase 1's curves. */
static int point_work(void *ctx, long pidx, void *slot, dock_plant *pl, dock_error *err)
{
  const fig4_study *s = ctx;
  f4_point *pt = slot;
  const f4_curve *cv = s->cv + pidx * s->kfr.n;
  int best = -1;
  long runs = 0;
  for (int k = 0; k < s->kfr.n; k++) {
    runs += cv[k].runs;
    if (better(cv[k].U_first, cv[k].found, best < 0 ? NAN : cv[best].U_first, best >= 0 && cv[best].found)) best = k;
  }
  dock_params p;
  point_params(s, pidx, &p, err);
  dock_design d;
  int rc = dock_design_compute(&p, &d, err);
  if (rc != DOCK_OK) return rc;
  pt->U_eq28 = d.U_min;
  pt->U_anch = d.U_min_anchored;
  pt->found = best >= 0;
  pt->r_best = pt->U_best = pt->U_below = NAN;
  if (best >= 0) {
    pt->r_best = dock_range_value(&s->kfr, best);
    pt->U_best = cv[best].U_first;
    pt->U_below = cv[best].U_below;
    pt->at_floor = cv[best].at_floor;
    if ((rc = golden_refine(s, pidx, best, pl, pt, &runs, err)) != DOCK_OK) return rc;
    double r0 = s->kfr.lo, rn = s->kfr.hi, step = s->kfr.n > 1 ? (rn - r0) / (s->kfr.n - 1) : 1;
    pt->edge = (pt->r_best - r0 < 0.5 * step) || (rn - pt->r_best < 0.5 * step);
  }
  pt->runs = runs;
  return DOCK_OK;
}

/* Every axis end must be valid before anything runs. */
static int check_axes(const fig4_study *s, dock_error *err)
{
  dock_params probe = s->base;
  const dock_range *ax[] = {&s->kt, &s->m2, &s->m3};
  const dock_param_id ids[] = {DOCK_DP_k_t, DOCK_DP_m2, DOCK_DP_m3};
  int rc;
  for (int k = 0; k < 3; k++)
    if ((rc = dock_params_set_number(&probe, ids[k], ax[k]->lo, err)) != DOCK_OK ||
        (rc = dock_params_set_number(&probe, ids[k], ax[k]->hi, err)) != DOCK_OK)
      return rc;
  if ((rc = dock_params_set_number(&probe, DOCK_DP_k_f, s->kfr.lo * s->kt.lo, err)) != DOCK_OK ||
      (rc = dock_params_set_number(&probe, DOCK_DP_k_f, s->kfr.hi * s->kt.hi, err)) != DOCK_OK)
    return rc;
  return DOCK_OK;
}

/* The physical parameters of the paper's figure 4 besides k_t and k_f: its point k_f = 513.3 at
 * k_t = 360 belongs to case F's mission, and means nothing on another one. */
static const dock_param_id CASE_F_MISSION[] = {DOCK_DP_m1,      DOCK_DP_m2,   DOCK_DP_m3,    DOCK_DP_m4,  DOCK_DP_b_t,
                                               DOCK_DP_l_t,     DOCK_DP_k_ty, DOCK_DP_b_ty,  DOCK_DP_r2y, DOCK_DP_theta_deg,
                                               DOCK_DP_contact, DOCK_DP_K_i,  DOCK_DP_e_star};

static void check_case_F(fig4_study *s)
{
  dock_params f;
  dock_params_defaults(&f);
  s->case_F = true;
  s->not_case_F[0] = '\0';
  for (size_t i = 0; i < sizeof CASE_F_MISSION / sizeof CASE_F_MISSION[0]; i++) {
    dock_param_id id = CASE_F_MISSION[i];
    if (dock_params_get(&s->base, id) == dock_params_get(&f, id)) continue;
    size_t n = strlen(s->not_case_F);
    snprintf(s->not_case_F + n, sizeof s->not_case_F - n, "%s%s", s->case_F ? "" : ", ", dock_param_info_of(id)->name);
    s->case_F = false;
  }
}

/* eq. 28 for each mass pair: it does not depend on k_t or k_f, so one line per pair. */
static int pair_lines(fig4_study *s, dock_error *err)
{
  int n = s->m2.n * s->m3.n;
  s->pair_eq28 = calloc((size_t)n, sizeof *s->pair_eq28);
  s->pair_anch = calloc((size_t)n, sizeof *s->pair_anch);
  if (s->pair_eq28 == NULL || s->pair_anch == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  for (int i = 0; i < n; i++) {
    dock_params p;
    dock_design d;
    point_params(s, (long)i * s->kt.n, &p, err); /* point pidx has pair pidx / kt.n, k_t first */
    int rc = dock_design_compute(&p, &d, err);
    if (rc != DOCK_OK) return rc;
    s->pair_eq28[i] = d.U_min;
    s->pair_anch[i] = d.U_min_anchored;
  }
  return DOCK_OK;
}

/* The paper's point: k_t = 360, k_f = 513.3 with case F's masses (not fatal: left out). */
static void paper_point(fig4_study *s)
{
  dock_error e;
  s->paper_prm = s->base;
  dock_plant *pl = malloc(sizeof *pl);
  s->paper_done = pl && dock_params_set_number(&s->paper_prm, DOCK_DP_k_t, 360, &e) == DOCK_OK &&
                  dock_params_set_number(&s->paper_prm, DOCK_DP_k_f, 513.3, &e) == DOCK_OK &&
                  dock_refine_first_latch(&s->paper_prm, &s->ro, pl, &s->paper, &e) == DOCK_OK;
  free(pl);
}

static int fig4_run(void *st, const study_run_env *env, dock_error *err)
{
  fig4_study *s = st;
  s->base = *env->scenario;
  int rc = check_axes(s, err);
  if (rc != DOCK_OK) return rc;
  s->np = (long)s->kt.n * s->m2.n * s->m3.n;
  s->nc = s->np * s->kfr.n;
  s->cv = calloc((size_t)s->nc, sizeof *s->cv);
  s->pts = calloc((size_t)s->np, sizeof *s->pts);
  s->dc = calloc((size_t)s->nc, 1);
  s->dp = calloc((size_t)s->np, 1);
  if (!s->cv || !s->pts || !s->dc || !s->dp) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  if (env->phase) env->phase(env->phase_user, "fig4 k_f grid");
  rc = dock_parallel_for(s->nc, sizeof *s->cv, s->cv, s->dc, curve_work, s, &env->par, err);
  if (env->phase) env->phase(env->phase_user, NULL);
  bool stop = env->par.stop && *env->par.stop;
  if (rc == DOCK_OK && study_count_done(s->dc, s->nc) == s->nc && !stop) {
    if (env->phase) env->phase(env->phase_user, "fig4 refine");
    rc = dock_parallel_for(s->np, sizeof *s->pts, s->pts, s->dp, point_work, s, &env->par, err);
    if (env->phase) env->phase(env->phase_user, NULL);
  }
  if (rc != DOCK_OK || (rc = pair_lines(s, err)) != DOCK_OK) return rc;
  check_case_F(s);
  if (s->case_F) paper_point(s);
  return study_count_done(s->dp, s->np) < s->np ? DOCK_STOPPED : DOCK_OK;
}

/* fig4_curves.csv (every k_f of the grid) and fig4.csv (the best per point), with the table on
 * stdout; @p runs gets the simulations done. */
static int write_tables(const fig4_study *s, const char *dir, long *runs, dock_error *err)
{
  sbuf b = {0}, bc = {0};
  dock_error e;
  *runs = 0;
  sb_printf(&bc, "m2,m3,k_t,k_f_over_k_t,k_f,U_first_latch,U_below,at_floor\n");
  for (long i = 0; i < s->nc; i++) {
    if (!s->dc[i]) continue;
    long pidx = i / s->kfr.n;
    dock_params p;
    point_params(s, pidx, &p, &e);
    double r = dock_range_value(&s->kfr, (int)(i % s->kfr.n));
    sb_printf(&bc, "%.17g,%.17g,%.17g,%.17g,%.17g", p.m2, p.m3, p.k_t, r, r * p.k_t);
    study_csv_num(&bc, s->cv[i].found ? s->cv[i].U_first : NAN);
    study_csv_num(&bc, s->cv[i].U_below);
    sb_printf(&bc, ",%d\n", s->cv[i].at_floor);
    if (!s->dp[pidx]) *runs += s->cv[i].runs;
  }
  long ndp = study_count_done(s->dp, s->np);
  sb_printf(&b, "m2,m3,k_t,k_f,k_f_over_k_t,U_first_latch,U_below,U_eq28,U_eq28_anchored,U_over_eq28,at_kf_edge,at_U_floor\n");
  if (ndp > 0)
    printf("%6s %6s %7s %9s %8s %12s %10s %10s %8s %s\n", "m2", "m3", "k_t", "k_f", "k_f/k_t", "U_first [m/s]", "eq28",
           "eq28_anch", "U/eq28", "note");
  for (long i = 0; i < s->np; i++) {
    if (!s->dp[i]) continue;
    const f4_point *pt = &s->pts[i];
    *runs += pt->runs;
    dock_params p;
    point_params(s, i, &p, &e);
    sb_printf(&b, "%.17g,%.17g,%.17g", p.m2, p.m3, p.k_t);
    study_csv_num(&b, pt->r_best * p.k_t);
    study_csv_num(&b, pt->r_best);
    study_csv_num(&b, pt->U_best);
    study_csv_num(&b, pt->U_below);
    study_csv_num(&b, pt->U_eq28);
    study_csv_num(&b, pt->U_anch);
    study_csv_num(&b, pt->U_best / pt->U_eq28);
    sb_printf(&b, ",%d,%d\n", pt->edge, pt->at_floor);
    printf("%6g %6g %7g %9.2f %8.4f %12.5f %10.5f %10.5f %8.4f %s%s%s\n", p.m2, p.m3, p.k_t, pt->r_best * p.k_t, pt->r_best,
           pt->U_best, pt->U_eq28, pt->U_anch, pt->U_best / pt->U_eq28, pt->found ? "" : "no first-impact latch in scan",
           pt->edge ? "k_f at grid edge " : "", pt->at_floor ? "U at scan floor" : "");
  }
  int rc = study_write_text(dir, "fig4.csv", &b, err);
  if (rc == DOCK_OK) rc = study_write_text(dir, "fig4_curves.csv", &bc, err);
  sb_free(&b);
  sb_free(&bc);
  return rc;
}

static void add_paper_point(cJSON *root, const fig4_study *s)
{
  const dock_params *pp = &s->paper_prm;
  const dock_refine_result *rr = &s->paper;
  cJSON *po = cJSON_AddObjectToObject(root, "paper_point");
  cJSON_AddNumberToObject(po, "m2", pp->m2);
  cJSON_AddNumberToObject(po, "m3", pp->m3);
  cJSON_AddNumberToObject(po, "k_t", 360);
  cJSON_AddNumberToObject(po, "k_f", 513.3);
  if (rr->found)
    cJSON_AddNumberToObject(po, "U_first_latch", rr->U_first);
  else
    cJSON_AddNullToObject(po, "U_first_latch");
  cJSON_AddNumberToObject(po, "U_eq28", rr->U_req);
  printf("paper's point (m2 = %g, m3 = %g, k_t = 360, k_f = 513.3): lowest first-impact latch U = %.5f m/s (eq. 28: %.5f)\n",
         pp->m2, pp->m3, rr->U_first, rr->U_req);
}

static int write_json(const fig4_study *s, const study_out *o, long runs, dock_error *err)
{
  long ndp = study_count_done(s->dp, s->np);
  cJSON *root = study_json_base(o, "fig4", &s->base, ndp < s->np, ndp, s->np);
  study_json_range(root, "k_t", &s->kt);
  study_json_range(root, "m2", &s->m2);
  study_json_range(root, "m3", &s->m3);
  study_json_range(root, "k_f_over_k_t", &s->kfr);
  cJSON *sr = cJSON_AddObjectToObject(root, "velocity_search");
  cJSON_AddNumberToObject(sr, "scan_lo_times_eq28", s->ro.scan_lo);
  cJSON_AddNumberToObject(sr, "scan_hi_times_eq28", s->ro.scan_hi);
  cJSON_AddNumberToObject(sr, "scan_n", s->ro.n_scan);
  cJSON_AddNumberToObject(sr, "tol", s->ro.tol);
  cJSON_AddNumberToObject(sr, "golden_steps", s->golden);
  cJSON_AddNumberToObject(root, "simulations", (double)runs);
  if (s->paper_done) {
    add_paper_point(root, s);
  } else if (!s->case_F) { /* the paper's point is case F's: on another mission it is not shown */
    char t[240];
    snprintf(t, sizeof t, "not case F (%s %s): the paper's k_f = 513.3 at k_t = 360 does not apply", s->not_case_F,
             strchr(s->not_case_F, ',') ? "differ" : "differs");
    cJSON_AddNullToObject(root, "paper_point");
    cJSON_AddStringToObject(root, "paper_point_note", t);
  }
  int rc = study_write_json(o->dir, "fig4", root, err);
  cJSON_Delete(root);
  return rc;
}

/* Panel 1: the best k_f / k_t against k_t, one curve per mass pair (and the paper's point on case F). */
static void plot_best_ratio(const fig4_study *s, sbuf *g)
{
  sb_printf(g,
            "set title 'best k_f/k_t against k_t (grid %g..%g x %d, %d golden steps)'\n"
            "set xlabel 'k_t [N/m]'\nset ylabel 'k_f/k_t [-]'\nset yrange [0:*]\nplot ",
            s->kfr.lo, s->kfr.hi, s->kfr.n, s->golden);
  for (int i2 = 0; i2 < s->m2.n; i2++)
    for (int i3 = 0; i3 < s->m3.n; i3++) {
      double m2 = dock_range_value(&s->m2, i2), m3 = dock_range_value(&s->m3, i3);
      sb_printf(g,
                "'fig4.csv' skip 1 using (($1==%.17g && $2==%.17g) ? $3 : NaN):5 with linespoints linewidth 2 "
                "pointtype 7 title 'm2 = %g kg, m3 = %g kg', ",
                m2, m3, m2, m3);
    }
  sb_printf(g, "'fig4.csv' skip 1 using 3:($12 == 1 ? $5 : NaN) with points pointtype 6 pointsize 2.5 linecolor rgb 'black' "
               "title 'U at scan floor'");
  if (s->case_F)
    sb_printf(g, ", '+' using (360):(513.3/360) every ::0::0 with points pointtype 3 pointsize 2.5 linecolor rgb 'black' "
                 "title 'paper (case F): k_f = 513.3 N/m at k_t = 360 N/m'");
  sb_printf(g, "\n");
}

/* Panel 2: the lowest first-impact latch velocity found per k_t (at its best k_f), and eq. 28. */
static void plot_best_U(const fig4_study *s, sbuf *g)
{
  sb_printf(g, "set title 'lowest first-impact latch velocity at the best k_f (solid), eq. 28 as printed (dashed)'\n"
               "set xlabel 'k_t [N/m]'\nset ylabel 'U [m/s]'\nset yrange [*:*]\nplot ");
  int lt = 1;
  for (int i2 = 0; i2 < s->m2.n; i2++)
    for (int i3 = 0; i3 < s->m3.n; i3++, lt++) {
      double m2 = dock_range_value(&s->m2, i2), m3 = dock_range_value(&s->m3, i3);
      sb_printf(g,
                "%s'fig4.csv' skip 1 using (($1==%.17g && $2==%.17g) ? $3 : NaN):6 with linespoints linewidth 2 "
                "pointtype 7 linecolor %d title 'm2 = %g kg, m3 = %g kg', "
                "'fig4.csv' skip 1 using (($1==%.17g && $2==%.17g) ? $3 : NaN):8 with lines dashtype 2 linecolor %d notitle",
                lt > 1 ? ", " : "", m2, m3, lt, m2, m3, m2, m3, lt);
    }
  sb_printf(g, "\n");
}

/* One colour per k_t curve (then the colours again, dashed). */
static const char *const CURVE_COLOURS[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                            "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
#define N_CURVE_COLOURS ((int)(sizeof CURVE_COLOURS / sizeof CURVE_COLOURS[0]))

/* Panel per mass pair: the lowest first-impact latch velocity against k_f, one curve per k_t, the
 * best k_f of each k_t, and eq. 28 (which does not depend on k_f or k_t). */
static void plot_pair(const fig4_study *s, int i2, int i3, sbuf *g)
{
  double m2 = dock_range_value(&s->m2, i2), m3 = dock_range_value(&s->m3, i3);
  int pair = i2 * s->m3.n + i3;
  sb_printf(g,
            "set title 'lowest first-impact latch velocity against k_f, m2 = %g kg, m3 = %g kg'\n"
            "set xlabel 'k_f [N/m]'\nset ylabel 'U [m/s]'\nset yrange [*:*]\nplot ",
            m2, m3);
  for (int ik = 0; ik < s->kt.n; ik++) {
    double kt = dock_range_value(&s->kt, ik);
    sb_printf(g,
              "'fig4_curves.csv' skip 1 using (($1==%.17g && $2==%.17g && $3==%.17g) ? $5 : NaN):6 with linespoints "
              "linewidth 2 pointtype 7 pointsize 0.6 linecolor rgb '%s' dashtype %d title 'k_t = %g N/m', ",
              m2, m3, kt, CURVE_COLOURS[ik % N_CURVE_COLOURS], 1 + ik / N_CURVE_COLOURS, kt);
  }
  sb_printf(g,
            "'fig4.csv' skip 1 using (($1==%.17g && $2==%.17g) ? $4 : NaN):6 with points pointtype 4 pointsize 2 "
            "linecolor rgb 'black' title 'best k_f per k_t', "
            "%.17g with lines dashtype 2 linewidth 2 linecolor rgb 'black' title 'eq. 28 as printed (%.4g m/s)', "
            "%.17g with lines dashtype 3 linewidth 2 linecolor rgb 'black' title 'eq. 28 anchored (%.4g m/s)'\n",
            m2, m3, s->pair_eq28[pair], s->pair_eq28[pair], s->pair_anch[pair], s->pair_anch[pair]);
}

/* fig4.png: the best k_f / k_t and the lowest velocity per k_t, then one panel per mass pair of
 * the velocity against k_f. */
static int write_plot(const fig4_study *s, const char *dir, dock_error *err)
{
  int panels = 2 + s->m2.n * s->m3.n, cols = 2, rows = (panels + cols - 1) / cols;
  sbuf g = {0};
  sb_printf(
      &g,
      "%sset terminal @term size %d,%d\nset output 'fig4.png.tmp'\n"
      "set multiplot layout %d,%d title 'Figure 4 by simulation search: the k_f with the lowest first-impact latch velocity'\n"
      "set key outside right\n",
      STUDY_PLOT_SETUP, 1800, 60 + 420 * rows, rows, cols);
  plot_best_ratio(s, &g);
  plot_best_U(s, &g);
  for (int i2 = 0; i2 < s->m2.n; i2++)
    for (int i3 = 0; i3 < s->m3.n; i3++) plot_pair(s, i2, i3, &g);
  sb_printf(&g, "unset multiplot\nunset output\n");
  int rc = study_plot(dir, "fig4", &g, err);
  sb_free(&g);
  return rc;
}

static int fig4_write(const void *st, const study_out *o, bool stopped, dock_error *err)
{
  (void)stopped; /* the points not done are left out, and STUDY.json says interrupted */
  const fig4_study *s = st;
  long runs;
  int rc = write_tables(s, o->dir, &runs, err);
  if (rc == DOCK_OK) rc = write_json(s, o, runs, err);
  if (rc == DOCK_OK) rc = write_plot(s, o->dir, err);
  if (rc == DOCK_OK) {
    printf("fig4: %ld of %ld points, %ld simulations -> %s/fig4.{csv,png,json}, fig4_curves.csv\n",
           study_count_done(s->dp, s->np), s->np, runs, o->dir);
    fprintf(stderr, "%s: fig4: %ld simulations in %.3f s (%.0f per second)\n", o->prog, runs, o->wall_s,
            (double)runs / o->wall_s);
  }
  return rc;
}

static void fig4_release(void *st)
{
  fig4_study *s = st;
  free(s->pair_eq28);
  free(s->pair_anch);
  free(s->cv);
  free(s->pts);
  free(s->dc);
  free(s->dp);
}

static const struct option fig4_options[] = {{"kt", required_argument, NULL, 0},     {"m2", required_argument, NULL, 0},
                                             {"m3", required_argument, NULL, 0},     {"kf-ratio", required_argument, NULL, 0},
                                             {"golden", required_argument, NULL, 0}, {"scan", required_argument, NULL, 0},
                                             {"tol", required_argument, NULL, 0},    {NULL, 0, NULL, 0}};

const dock_study study_fig4 = {
    "fig4",
    "  fig4        per k_t and (m2, m3): the k_f with the lowest first-impact latch velocity, by simulation\n"
    "              --kt LO:HI:N (300:700:9)  --m2 LO:HI:N (20:40:2)  --m3 LO:HI:N (20:40:2)\n"
    "              --kf-ratio LO:HI:N (k_f/k_t grid, 0.25:4:16)  --golden N (refinement steps, 4)\n"
    "              --scan LO:HI:N (factors of eq. 28's U, 0.1:4:40)  --tol DU (1e-4 m/s)\n",
    fig4_options,
    sizeof(fig4_study),
    fig4_defaults,
    fig4_parse,
    NULL,
    fig4_run,
    fig4_write,
    fig4_release,
    NULL};
