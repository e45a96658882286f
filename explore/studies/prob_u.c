/* prob-u: the first-impact latch probability against the approach velocity, a Monte Carlo at each U
 * of a range on the same draws (common random numbers: the curve's points differ by U alone), with a
 * Wilson interval per point (study_prob.h). */
#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_refine.h"
#include "study.h"
#include "study_output.h"
#include "study_parse.h"
#include "study_prob.h"

/* The probabilities a plan asks for: the lowest U on the grid that reaches each. */
static const double LEVELS[] = {0.5, 0.9, 0.95, 0.99};
#define N_LEVELS ((int)(sizeof LEVELS / sizeof LEVELS[0]))

typedef struct pu_study {
  study_prob g;           /* the grid, its options and its results */
  dock_refine_result thr; /* the nominal scenario's threshold (the curve's step with nothing dispersed) */
} pu_study;

static void pu_defaults(void *st)
{
  pu_study *s = st;
  dock_error e;
  dock_range_parse("0.55:0.80:26", "U", &s->g.x, &e);
  dock_range_parse("0:0:1", "none", &s->g.y, &e);
  s->g.runs = 200;
  s->g.seed = 1;
}

static int pu_parse(void *st, const char *opt, const char *v, dock_error *err)
{
  pu_study *s = st;
  if (strcmp(opt, "U") == 0) return study_parse_axis(opt, v, "U", &s->g.x, err);
  if (strcmp(opt, "runs") == 0) return study_parse_runs(v, &s->g.runs, err);
  if (strcmp(opt, "seed") == 0) return study_parse_seed(v, &s->g.seed, err);
  return study_parse_disperse(v, s->g.disp, &s->g.n_disp, err); /* disperse */
}

static int pu_run(void *st, const study_run_env *env, dock_error *err)
{
  pu_study *s = st;
  s->g.base = *env->scenario;
  int rc = study_prob_run(&s->g, env, "prob-u", err);
  if (rc != DOCK_OK) return rc;
  dock_plant *pl = malloc(sizeof *pl);
  dock_refine_opts ro;
  dock_refine_opts_defaults(&ro);
  if (pl == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  rc = dock_refine_first_latch(&s->g.base, &ro, pl, &s->thr, err);
  free(pl);
  return rc;
}

static int write_csv(const pu_study *s, const char *dir, dock_error *err)
{
  const study_prob *g = &s->g;
  bool disp = study_prob_dispersed(g);
  sbuf b = {0};
  sb_printf(&b, "U,runs,first_impact_latches,P,ci95_lo,ci95_hi,run_errors\n");
  for (long c = 0; c < g->cells; c++) {
    double lo, hi, P = study_prob_p(g, c, &lo, &hi);
    sb_printf(&b, "%.17g,%ld,%ld", dock_range_value(&g->x, (int)c), g->runs_done[c], g->count[c]);
    study_csv_num(&b, g->runs_done[c] ? P : NAN);
    study_csv_num(&b, disp && g->runs_done[c] ? lo : NAN); /* nothing dispersed: no interval */
    study_csv_num(&b, disp && g->runs_done[c] ? hi : NAN);
    sb_printf(&b, ",%ld\n", g->errors[c]);
  }
  int rc = study_write_text(dir, "prob-u.csv", &b, err);
  sb_free(&b);
  return rc;
}

/* prob-u-runs.csv: per run, the lowest U of the grid that latches at impact 1 and the verdict at every
 * U (1: latched at impact 1), so that any point can be checked run by run (montecarlo's rows). */
static int write_runs(const pu_study *s, const char *dir, dock_error *err)
{
  const study_prob *g = &s->g;
  sbuf b = {0};
  sb_printf(&b, "run,lowest_first_impact_U,first_impact_at_each_U\n");
  for (long r = 0; r < g->runs; r++) {
    double lowest = NAN;
    for (long c = g->cells - 1; c >= 0; c--)
      if (g->done[c * g->runs + r] && g->slots[c * g->runs + r].first) lowest = dock_range_value(&g->x, (int)c);
    sb_printf(&b, "%ld", r);
    study_csv_num(&b, lowest);
    sb_printf(&b, ",");
    for (long c = 0; c < g->cells; c++)
      sb_printf(&b, "%c",
                !g->done[c * g->runs + r]         ? '-'
                : g->slots[c * g->runs + r].error ? 'E'
                                                  : '0' + g->slots[c * g->runs + r].first);
    sb_printf(&b, "\n");
  }
  int rc = study_write_text(dir, "prob-u-runs.csv", &b, err);
  sb_free(&b);
  return rc;
}

static void add_dispersions(cJSON *root, const study_prob *g)
{
  cJSON_AddNumberToObject(root, "runs_per_U", (double)g->runs);
  cJSON_AddNumberToObject(root, "seed", (double)g->seed);
  cJSON_AddStringToObject(root, "prng",
                          "as montecarlo: run r draws at every U what montecarlo --set U=.. --seed S draws in run r");
  cJSON_AddStringToObject(root, "design_held",
                          "the controller holds the nominal design at each U; the plant runs the dispersed values");
  cJSON_AddBoolToObject(root, "dispersed", study_prob_dispersed(g));
  study_json_dispersions(root, g->disp, g->n_disp);
}

static cJSON *json_point(const study_prob *g, long c)
{
  double lo, hi, P = study_prob_p(g, c, &lo, &hi);
  cJSON *o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "U", dock_range_value(&g->x, (int)c));
  cJSON_AddNumberToObject(o, "runs", (double)g->runs_done[c]);
  cJSON_AddNumberToObject(o, "first_impact_latches", (double)g->count[c]);
  cJSON_AddNumberToObject(o, "run_errors", (double)g->errors[c]);
  if (g->runs_done[c])
    cJSON_AddNumberToObject(o, "p", P);
  else
    cJSON_AddNullToObject(o, "p");
  if (!study_prob_dispersed(g) || !g->runs_done[c]) {
    cJSON_AddNullToObject(o, "ci95_wilson"); /* nothing to estimate: every run is the nominal one */
    return o;
  }
  cJSON *ci = cJSON_AddArrayToObject(o, "ci95_wilson");
  cJSON_AddItemToArray(ci, cJSON_CreateNumber(lo));
  cJSON_AddItemToArray(ci, cJSON_CreateNumber(hi));
  return o;
}

/* [m/s] The lowest U on the grid whose P reaches @p level (NAN: none). */
static double lowest_U(const study_prob *g, double level)
{
  for (long c = 0; c < g->cells; c++) {
    double lo, hi;
    if (g->runs_done[c] && study_prob_p(g, c, &lo, &hi) >= level) return dock_range_value(&g->x, (int)c);
  }
  return NAN;
}

static int write_json(const pu_study *s, const study_out *o, dock_error *err)
{
  const study_prob *g = &s->g;
  long nd = study_count_done(g->done, g->n);
  cJSON *root = study_json_base(o, "prob-u", &g->base, nd < g->n, nd, g->n);
  study_json_range(root, "U_range", &g->x);
  add_dispersions(root, g);
  cJSON *th = cJSON_AddObjectToObject(root, "nominal_threshold");
  if (s->thr.found)
    cJSON_AddNumberToObject(th, "U_first_latch", s->thr.U_first);
  else
    cJSON_AddNullToObject(th, "U_first_latch");
  cJSON *lv = cJSON_AddObjectToObject(root, "lowest_U_on_grid_with_P_at_least");
  for (int k = 0; k < N_LEVELS; k++) {
    char key[16];
    snprintf(key, sizeof key, "%g", LEVELS[k]);
    double U = lowest_U(g, LEVELS[k]);
    if (isnan(U))
      cJSON_AddNullToObject(lv, key);
    else
      cJSON_AddNumberToObject(lv, key, U);
  }
  cJSON *pts = cJSON_AddArrayToObject(root, "points");
  for (long c = 0; c < g->cells; c++) cJSON_AddItemToArray(pts, json_point(g, c));
  int rc = study_write_json(o->dir, "prob-u", root, err);
  cJSON_Delete(root);
  return rc;
}

static int write_plot(const pu_study *s, const char *dir, dock_error *err)
{
  const study_prob *g = &s->g;
  sbuf b = {0};
  sb_printf(&b,
            "%sset terminal @term size 1000,600\nset output 'prob-u.png.tmp'\n"
            "set title \"First-impact latch probability against U (%ld runs per U, the same draws at every U%s)\"\n"
            "set xlabel 'U [m/s]'\nset ylabel 'P(first-impact latch) [-]'\nset yrange [-0.02:1.02]\nset key inside left top\n",
            STUDY_PLOT_SETUP, g->runs, study_prob_dispersed(g) ? "" : "; nothing dispersed");
  if (s->thr.found)
    sb_printf(&b,
              "set arrow from %.17g, graph 0 to %.17g, graph 1 nohead dashtype 2 linecolor rgb 'black'\n"
              "set label 'nominal threshold %.5g m/s' at %.17g, graph 0.05 offset 1,0\n",
              s->thr.U_first, s->thr.U_first, s->thr.U_first, s->thr.U_first);
  if (study_prob_dispersed(g))
    sb_printf(&b, "plot 'prob-u.csv' skip 1 using 1:4:5:6 with yerrorbars pointtype 7 linecolor rgb '#2e9e44' "
                  "title 'P with its Wilson 95 %% interval', '' skip 1 using 1:4 with lines linecolor rgb '#2e9e44' notitle\n");
  else
    sb_printf(&b, "plot 'prob-u.csv' skip 1 using 1:4 with linespoints pointtype 7 linecolor rgb '#2e9e44' "
                  "title 'P (0 or 1: nothing dispersed)'\n");
  sb_printf(&b, "unset output\n");
  int rc = study_plot(dir, "prob-u", &b, err);
  sb_free(&b);
  return rc;
}

static void print_report(const pu_study *s, const study_out *o)
{
  const study_prob *g = &s->g;
  bool disp = study_prob_dispersed(g);
  printf("prob-u: P(first-impact latch) at %d velocities, %ld runs each, seed %llu\n", g->x.n, g->runs,
         (unsigned long long)g->seed);
  for (int k = 0; k < g->n_disp; k++) {
    char t[96];
    dock_dispersion_format(&g->disp[k], t, sizeof t);
    printf("  dispersed %s\n", t);
  }
  if (!disp) printf("  nothing dispersed: every run at a U is the nominal run there; P is 0 or 1, with no interval\n");
  if (s->thr.found) printf("  nominal threshold (dock-design --refine): %.6f m/s\n", s->thr.U_first);
  for (long c = 0; c < g->cells; c++) {
    double lo, hi, P = study_prob_p(g, c, &lo, &hi);
    if (!g->runs_done[c]) continue;
    if (disp)
      printf("  U = %.6g m/s  P = %.4f  95%% CI [%.4f, %.4f]  (%ld of %ld)\n", dock_range_value(&g->x, (int)c), P, lo, hi,
             g->count[c], g->runs_done[c]);
    else
      printf("  U = %.6g m/s  P = %.0f\n", dock_range_value(&g->x, (int)c), P);
  }
  printf("  -> %s/prob-u.{csv,png,json}, prob-u-runs.csv\n", o->dir);
  fprintf(stderr, "%s: prob-u: %ld runs in %.3f s\n", o->prog, g->n, o->wall_s);
}

static int pu_write(const void *st, const study_out *o, bool stopped, dock_error *err)
{
  (void)stopped; /* the runs not done are left out of each point, and STUDY.json says interrupted */
  const pu_study *s = st;
  int rc = write_csv(s, o->dir, err);
  if (rc == DOCK_OK) rc = write_runs(s, o->dir, err);
  if (rc == DOCK_OK) rc = write_json(s, o, err);
  if (rc == DOCK_OK) rc = write_plot(s, o->dir, err);
  if (rc == DOCK_OK) print_report(s, o);
  return rc;
}

static void pu_release(void *st) { study_prob_release(&((pu_study *)st)->g); }

static const struct option pu_options[] = {{"U", required_argument, NULL, 0},
                                           {"runs", required_argument, NULL, 0},
                                           {"seed", required_argument, NULL, 0},
                                           {"disperse", required_argument, NULL, 0},
                                           {NULL, 0, NULL, 0}};
static const char *const pu_outputs[] = {"prob-u.csv", "prob-u-runs.csv", "prob-u.json", "prob-u.png", NULL};

const dock_study study_prob_u = {
    "prob-u",
    "  prob-u      P(first-impact latch) against U, a Monte Carlo at each U on the same draws\n"
    "              --U LO:HI:N (0.55:0.80:26 m/s)  --runs N (200 per U)  --seed S (1)  --disperse SPEC (as montecarlo)\n",
    pu_options,
    sizeof(pu_study),
    pu_defaults,
    pu_parse,
    NULL,
    pu_run,
    pu_write,
    pu_release,
    pu_outputs};
