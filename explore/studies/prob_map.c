/* prob-map: the first-impact latch probability over U x a second parameter (k_f by default), a Monte
 * Carlo in every cell on the same draws (study_prob.h): each row of the map is prob-u with that
 * parameter set. */
#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study.h"
#include "study_output.h"
#include "study_parse.h"
#include "study_prob.h"

typedef struct pm_study {
  study_prob g; /* the grid, its options and its results */
} pm_study;

static void pm_defaults(void *st)
{
  pm_study *s = st;
  dock_error e;
  dock_range_parse("0.55:0.80:11", "U", &s->g.x, &e);
  dock_range_parse("k_f=100:2000:11", NULL, &s->g.y, &e);
  s->g.runs = 100;
  s->g.seed = 1;
}

static int pm_parse(void *st, const char *opt, const char *v, dock_error *err)
{
  pm_study *s = st;
  if (strcmp(opt, "U") == 0) return study_parse_axis(opt, v, "U", &s->g.x, err);
  if (strcmp(opt, "y") == 0) return dock_range_parse(v, NULL, &s->g.y, err);
  if (strcmp(opt, "runs") == 0) return study_parse_runs(v, &s->g.runs, err);
  if (strcmp(opt, "seed") == 0) return study_parse_seed(v, &s->g.seed, err);
  return study_parse_disperse(v, s->g.disp, &s->g.n_disp, err); /* disperse */
}

static int pm_check(void *st, dock_error *err)
{
  const pm_study *s = st;
  if (s->g.y.id == DOCK_DP_U) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--y U: U is the map's other axis (--U)");
  return DOCK_OK;
}

static int pm_run(void *st, const study_run_env *env, dock_error *err)
{
  pm_study *s = st;
  s->g.base = *env->scenario;
  return study_prob_run(&s->g, env, "prob-map", err);
}

static int write_csv(const pm_study *s, const char *dir, dock_error *err)
{
  const study_prob *g = &s->g;
  bool disp = study_prob_dispersed(g);
  sbuf b = {0};
  sb_printf(&b, "ix,iy,U,%s,runs,first_impact_latches,P,ci95_lo,ci95_hi,run_errors\n", g->y.name);
  for (long c = 0; c < g->cells; c++) {
    double lo, hi, P = study_prob_p(g, c, &lo, &hi);
    long ix = c % g->x.n, iy = c / g->x.n;
    sb_printf(&b, "%ld,%ld,%.17g,%.17g,%ld,%ld", ix, iy, dock_range_value(&g->x, (int)ix), dock_range_value(&g->y, (int)iy),
              g->runs_done[c], g->count[c]);
    study_csv_num(&b, g->runs_done[c] ? P : NAN);
    study_csv_num(&b, disp && g->runs_done[c] ? lo : NAN); /* nothing dispersed: no interval */
    study_csv_num(&b, disp && g->runs_done[c] ? hi : NAN);
    sb_printf(&b, ",%ld\n", g->errors[c]);
  }
  int rc = study_write_text(dir, "prob-map.csv", &b, err);
  sb_free(&b);
  return rc;
}

/* Per value of the second parameter, the lowest U of the grid whose P reaches 0.5 and 0.9 (null: none). */
static void add_lowest(cJSON *root, const study_prob *g)
{
  const double levels[] = {0.5, 0.9};
  cJSON *a = cJSON_AddArrayToObject(root, "lowest_U_on_grid_with_P_at_least");
  for (int iy = 0; iy < g->y.n; iy++) {
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, g->y.name, dock_range_value(&g->y, iy));
    for (int l = 0; l < 2; l++) {
      double U = NAN, lo, hi;
      for (int ix = 0; ix < g->x.n && isnan(U); ix++) {
        long c = (long)iy * g->x.n + ix;
        if (g->runs_done[c] && study_prob_p(g, c, &lo, &hi) >= levels[l]) U = dock_range_value(&g->x, ix);
      }
      char key[16];
      snprintf(key, sizeof key, "%g", levels[l]);
      if (isnan(U))
        cJSON_AddNullToObject(o, key);
      else
        cJSON_AddNumberToObject(o, key, U);
    }
    cJSON_AddItemToArray(a, o);
  }
}

static int write_json(const pm_study *s, const study_out *o, dock_error *err)
{
  const study_prob *g = &s->g;
  long nd = study_count_done(g->done, g->n);
  cJSON *root = study_json_base(o, "prob-map", &g->base, nd < g->n, nd, g->n);
  study_json_range(root, "U_range", &g->x);
  study_json_range(root, "y", &g->y);
  cJSON_AddNumberToObject(root, "runs_per_cell", (double)g->runs);
  cJSON_AddNumberToObject(root, "seed", (double)g->seed);
  cJSON_AddStringToObject(
      root, "prng", "as montecarlo: run r draws in every cell what montecarlo --set U=.. --set Y=.. --seed S draws in run r");
  cJSON_AddStringToObject(
      root, "design_held",
      "the controller holds each cell's design (its own k_f, b_f derived from it unless given); the plant runs the dispersed values");
  cJSON_AddBoolToObject(root, "dispersed", study_prob_dispersed(g));
  study_json_dispersions(root, g->disp, g->n_disp);
  add_lowest(root, g);
  int rc = study_write_json(o->dir, "prob-map", root, err);
  cJSON_Delete(root);
  return rc;
}

static int write_plot(const pm_study *s, const char *dir, dock_error *err)
{
  const study_prob *g = &s->g;
  const dock_range *x = &g->x, *y = &g->y;
  double dx = x->n > 1 ? (x->hi - x->lo) / (x->n - 1) : 1, dy = y->n > 1 ? (y->hi - y->lo) / (y->n - 1) : 1;
  sbuf b = {0};
  sb_printf(&b,
            "%sset terminal @term size 1000,700\nset output 'prob-map.png.tmp'\n"
            "set title \"P(first-impact latch) over U and %s (%ld runs per cell%s)\"\n"
            "set xlabel 'U [m/s]'\nset ylabel '%s [%s]'\nset cblabel 'P(first-impact latch) [-]'\n"
            "set xrange [%.17g:%.17g]\nset yrange [%.17g:%.17g]\nset cbrange [0:1]\n"
            "set palette defined (0 '#d1495b', 0.5 '#f2c12e', 1 '#2e9e44')\n"
            "plot 'prob-map.csv' skip 1 using 3:4:7 with image notitle\nunset output\n",
            STUDY_PLOT_SETUP, y->name, g->runs, study_prob_dispersed(g) ? "" : "; nothing dispersed", y->name,
            dock_param_info_of(y->id)->unit, x->lo - dx / 2, x->hi + dx / 2, y->lo - dy / 2, y->hi + dy / 2);
  int rc = study_plot(dir, "prob-map", &b, err);
  sb_free(&b);
  return rc;
}

static void print_report(const pm_study *s, const study_out *o)
{
  const study_prob *g = &s->g;
  printf("prob-map: P(first-impact latch) over %d velocities x %d values of %s, %ld runs per cell, seed %llu\n", g->x.n, g->y.n,
         g->y.name, g->runs, (unsigned long long)g->seed);
  if (!study_prob_dispersed(g))
    printf("  nothing dispersed: every run of a cell is its nominal run; P is 0 or 1, with no interval\n");
  for (int iy = 0; iy < g->y.n; iy++) {
    printf("  %s = %-10.6g P:", g->y.name, dock_range_value(&g->y, iy));
    for (int ix = 0; ix < g->x.n; ix++) {
      double lo, hi, P = study_prob_p(g, (long)iy * g->x.n + ix, &lo, &hi);
      printf(" %.2f", P);
    }
    printf("\n");
  }
  printf("  -> %s/prob-map.{csv,png,json}\n", o->dir);
  fprintf(stderr, "%s: prob-map: %ld runs in %.3f s\n", o->prog, g->n, o->wall_s);
}

static int pm_write(const void *st, const study_out *o, bool stopped, dock_error *err)
{
  (void)stopped; /* the runs not done are left out of each cell, and STUDY.json says interrupted */
  const pm_study *s = st;
  int rc = write_csv(s, o->dir, err);
  if (rc == DOCK_OK) rc = write_json(s, o, err);
  if (rc == DOCK_OK) rc = write_plot(s, o->dir, err);
  if (rc == DOCK_OK) print_report(s, o);
  return rc;
}

static void pm_release(void *st) { study_prob_release(&((pm_study *)st)->g); }

static const struct option pm_options[] = {{"U", required_argument, NULL, 0},        {"y", required_argument, NULL, 0},
                                           {"runs", required_argument, NULL, 0},     {"seed", required_argument, NULL, 0},
                                           {"disperse", required_argument, NULL, 0}, {NULL, 0, NULL, 0}};
static const char *const pm_outputs[] = {"prob-map.csv", "prob-map.json", "prob-map.png", NULL};

const dock_study study_prob_map = {
    "prob-map",
    "  prob-map    P(first-impact latch) over U x a parameter, a Monte Carlo per cell on the same draws\n"
    "              --U LO:HI:N (0.55:0.80:11 m/s)  --y NAME=LO:HI:N (k_f=100:2000:11)  --runs N (100)  --seed  --disperse\n",
    pm_options,
    sizeof(pm_study),
    pm_defaults,
    pm_parse,
    pm_check,
    pm_run,
    pm_write,
    pm_release,
    pm_outputs};
