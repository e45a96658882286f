/* map: the verdict of one full run per cell of a grid over two parameters. */
#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_design.h"
#include "dock_run.h"
#include "study.h"
#include "study_output.h"

typedef struct map_cell {
  int verdict, contacts, contacts_before_latch;
  double x, y, U, U_post, y3_peak, t_latch, max_pen;
} map_cell;

typedef struct map_study {
  dock_range x, y;
  /* results */
  dock_params base;
  long n; /* x.n * y.n cells, x fastest */
  map_cell *cells;
  unsigned char *done;
  bool has_U;              /* one axis is U: eq. 28 along the other */
  double *U_eq28, *U_anch; /* [m/s] per value of the other axis */
  dock_design d0;          /* the base scenario's design */
} map_study;

static void map_defaults(void *st)
{
  map_study *s = st;
  dock_error e;
  dock_range_parse("U=0.4:1.2:41", NULL, &s->x, &e);
  dock_range_parse("k_f=100:2000:39", NULL, &s->y, &e);
}

static int map_parse(void *st, const char *opt, const char *v, dock_error *err)
{
  map_study *s = st;
  return dock_range_parse(v, NULL, strcmp(opt, "x") == 0 ? &s->x : &s->y, err);
}

static int map_check(void *st, dock_error *err)
{
  map_study *s = st;
  if (s->x.id == s->y.id) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--x and --y vary the same parameter %s", s->x.name);
  return DOCK_OK;
}

static int cell_params(const dock_params *base, const dock_range *x, const dock_range *y, int ix, int iy, dock_params *p,
                       dock_error *err)
{
  *p = *base;
  int rc = dock_params_set_number(p, x->id, dock_range_value(x, ix), err);
  if (rc == DOCK_OK) rc = dock_params_set_number(p, y->id, dock_range_value(y, iy), err);
  return rc;
}

static int map_work(void *ctx, long i, void *slot, dock_plant *pl, dock_error *err)
{
  const map_study *m = ctx;
  map_cell *cell = slot;
  int ix = (int)(i % m->x.n), iy = (int)(i / m->x.n);
  dock_params p;
  int rc = cell_params(&m->base, &m->x, &m->y, ix, iy, &p, err);
  if (rc != DOCK_OK) return rc;
  dock_run_result res;
  cell->x = dock_range_value(&m->x, ix);
  cell->y = dock_range_value(&m->y, iy);
  if ((rc = dock_run(&p, pl, NULL, &res, err)) != DOCK_OK) {
    if (rc == DOCK_ERR_BAD_PARAM) return rc;
    cell->verdict = STUDY_VERDICT_RUN_ERROR;
    cell->U = p.U;
    cell->U_post = cell->y3_peak = cell->t_latch = cell->max_pen = NAN;
    return DOCK_OK;
  }
  const dock_latch_summary *s = &res.summary;
  cell->verdict = (int)s->verdict;
  cell->contacts = s->contacts;
  cell->contacts_before_latch = s->contacts_before_latch;
  cell->U = res.U;
  cell->U_post = s->has_u_rel_post ? s->U_rel_post_first : NAN;
  cell->y3_peak = s->has_y3_peak ? s->y3_peak_after_first_impact : NAN;
  cell->t_latch = s->has_t_latch ? s->t_latch : NAN;
  cell->max_pen = s->max_penetration;
  return DOCK_OK;
}

static const dock_range *other_axis(const map_study *s) { return s->x.id == DOCK_DP_U ? &s->y : &s->x; }

/* eq. 28 along the axis that is not U (when one is). */
static int eq28_line(map_study *s, dock_error *err)
{
  const dock_range *other = other_axis(s);
  s->U_eq28 = calloc((size_t)other->n, sizeof *s->U_eq28);
  s->U_anch = calloc((size_t)other->n, sizeof *s->U_anch);
  if (s->U_eq28 == NULL || s->U_anch == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  for (int i = 0; i < other->n; i++) {
    dock_params p = s->base;
    dock_design d;
    int rc = dock_params_set_number(&p, other->id, dock_range_value(other, i), err);
    if (rc == DOCK_OK) rc = dock_design_compute(&p, &d, err);
    if (rc != DOCK_OK) return rc;
    s->U_eq28[i] = d.U_min;
    s->U_anch[i] = d.U_min_anchored;
  }
  return DOCK_OK;
}

static int map_run(void *st, const study_run_env *env, dock_error *err)
{
  map_study *s = st;
  s->base = *env->scenario;
  /* Every value of both axes must be valid: check the corners before running anything. */
  dock_params probe;
  for (int a = 0; a < 2; a++)
    for (int b = 0; b < 2; b++) {
      int rc = cell_params(&s->base, &s->x, &s->y, a ? s->x.n - 1 : 0, b ? s->y.n - 1 : 0, &probe, err);
      if (rc != DOCK_OK) return rc;
    }
  s->n = (long)s->x.n * s->y.n;
  s->cells = calloc((size_t)s->n, sizeof *s->cells);
  s->done = calloc((size_t)s->n, 1);
  if (!s->cells || !s->done) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  if (env->phase) env->phase(env->phase_user, "map");
  int rc = dock_parallel_for(s->n, sizeof *s->cells, s->cells, s->done, map_work, s, &env->par, err);
  if (env->phase) env->phase(env->phase_user, NULL);
  if (rc != DOCK_OK) return rc;
  s->has_U = s->x.id == DOCK_DP_U || s->y.id == DOCK_DP_U;
  if (s->has_U && (rc = eq28_line(s, err)) != DOCK_OK) return rc;
  dock_design_compute(&s->base, &s->d0, err);
  return study_count_done(s->done, s->n) < s->n ? DOCK_STOPPED : DOCK_OK;
}

static int write_cells(const map_study *s, const char *dir, long *counts, dock_error *err)
{
  sbuf b = {0};
  sb_printf(
      &b,
      "ix,iy,%s,%s,verdict,code,contacts,contacts_before_latch,U,U_rel_post_first,y3_peak_after_first_impact,t_latch,max_penetration\n",
      s->x.name, s->y.name);
  for (long i = 0; i < s->n; i++) {
    if (!s->done[i]) continue;
    const map_cell *e = &s->cells[i];
    counts[e->verdict]++;
    sb_printf(&b, "%ld,%ld,%.17g,%.17g,%s,%d,%d,%d", i % s->x.n, i / s->x.n, e->x, e->y, study_verdict_name(e->verdict),
              e->verdict, e->contacts, e->contacts_before_latch);
    study_csv_num(&b, e->U);
    study_csv_num(&b, e->U_post);
    study_csv_num(&b, e->y3_peak);
    study_csv_num(&b, e->t_latch);
    study_csv_num(&b, e->max_pen);
    sb_printf(&b, "\n");
  }
  int rc = study_write_text(dir, "map.csv", &b, err);
  sb_free(&b);
  if (rc != DOCK_OK || !s->has_U) return rc;
  const dock_range *other = other_axis(s);
  sbuf e28 = {0};
  sb_printf(&e28, "%s,U_min_eq28,U_min_anchored\n", other->name);
  for (int i = 0; i < other->n; i++)
    sb_printf(&e28, "%.17g,%.17g,%.17g\n", dock_range_value(other, i), s->U_eq28[i], s->U_anch[i]);
  rc = study_write_text(dir, "map_eq28.csv", &e28, err);
  sb_free(&e28);
  return rc;
}

/* Per value of the other axis, the lowest U on the grid that latches at impact 1 (null: none). */
static void add_lowest_U(cJSON *root, const map_study *s)
{
  bool x_is_U = s->x.id == DOCK_DP_U;
  const dock_range *other = other_axis(s);
  cJSON *lo = cJSON_AddArrayToObject(root, "lowest_first_impact_U_on_grid");
  for (int i = 0; i < other->n; i++) {
    double best = NAN;
    int nU = x_is_U ? s->x.n : s->y.n;
    for (int j = 0; j < nU; j++) {
      long idx = x_is_U ? (long)i * s->x.n + j : (long)j * s->x.n + i;
      if (s->done[idx] && s->cells[idx].verdict == DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT) {
        best = x_is_U ? s->cells[idx].x : s->cells[idx].y;
        break;
      }
    }
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, other->name, dock_range_value(other, i));
    if (isnan(best))
      cJSON_AddNullToObject(o, "U");
    else
      cJSON_AddNumberToObject(o, "U", best);
    cJSON_AddItemToArray(lo, o);
  }
}

static int write_json(const map_study *s, const study_out *o, const long *counts, long nd, dock_error *err)
{
  cJSON *root = study_json_base(o, "map", &s->base, nd < s->n, nd, s->n);
  study_json_range(root, "x", &s->x);
  study_json_range(root, "y", &s->y);
  cJSON *v = cJSON_AddObjectToObject(root, "verdict_counts");
  for (int k = 1; k <= STUDY_N_VERDICTS; k++) cJSON_AddNumberToObject(v, study_verdict_name(k), (double)counts[k]);
  cJSON_AddNumberToObject(root, "U_min_eq28", s->d0.U_min);
  cJSON_AddNumberToObject(root, "U_min_anchored", s->d0.U_min_anchored);
  cJSON_AddStringToObject(root, "eq28_line", s->has_U ? "map_eq28.csv" : "none: neither axis is U");
  if (s->has_U) add_lowest_U(root, s);
  int rc = study_write_json(o->dir, "map", root, err);
  cJSON_Delete(root);
  return rc;
}

static int write_plot(const map_study *s, const char *dir, dock_error *err)
{
  const dock_range *x = &s->x, *y = &s->y;
  double dx = x->n > 1 ? (x->hi - x->lo) / (x->n - 1) : 1, dy = y->n > 1 ? (y->hi - y->lo) / (y->n - 1) : 1;
  sbuf g = {0};
  sb_printf(&g,
            "%sset terminal @term size 1000,700\nset output 'map.png.tmp'\n"
            "set title 'Latch map: verdict over %s and %s (%dx%d runs)'\n"
            "set xlabel '%s [%s]'\nset ylabel '%s [%s]'\nset xrange [%.17g:%.17g]\nset yrange [%.17g:%.17g]\n"
            "set cbrange [0.5:6.5]\nunset colorbox\nset key outside right\n"
            "set palette defined (1 '%s', 2 '%s', 3 '%s', 4 '%s', 5 '%s', 6 '%s')\nset palette maxcolors 6\n"
            "plot 'map.csv' skip 1 using 3:4:6 with image notitle",
            STUDY_PLOT_SETUP, x->name, y->name, x->n, y->n, x->name, dock_param_info_of(x->id)->unit, y->name,
            dock_param_info_of(y->id)->unit, x->lo - dx / 2, x->hi + dx / 2, y->lo - dy / 2, y->hi + dy / 2,
            study_verdict_colour(1), study_verdict_colour(2), study_verdict_colour(3), study_verdict_colour(4),
            study_verdict_colour(5), study_verdict_colour(6));
  for (int k = 1; k <= STUDY_N_VERDICTS; k++)
    sb_printf(&g, ", keyentry with boxes fillcolor rgb '%s' fillstyle solid title '%s'", study_verdict_colour(k),
              study_verdict_name(k));
  if (x->id == DOCK_DP_U)
    sb_printf(&g,
              ", 'map_eq28.csv' skip 1 using 2:1 with lines linewidth 2 linecolor rgb 'black' title 'eq. 28 as printed', "
              "'map_eq28.csv' skip 1 using 3:1 with lines linewidth 2 dashtype 2 linecolor rgb 'black' title 'eq. 28 anchored'");
  else if (y->id == DOCK_DP_U)
    sb_printf(&g,
              ", 'map_eq28.csv' skip 1 using 1:2 with lines linewidth 2 linecolor rgb 'black' title 'eq. 28 as printed', "
              "'map_eq28.csv' skip 1 using 1:3 with lines linewidth 2 dashtype 2 linecolor rgb 'black' title 'eq. 28 anchored'");
  sb_printf(&g, "\nunset output\n");
  int rc = study_plot(dir, "map", &g, err);
  sb_free(&g);
  return rc;
}

static int map_write(const void *st, const study_out *o, bool stopped, dock_error *err)
{
  (void)stopped; /* the cells not done are left out, and STUDY.json says interrupted */
  const map_study *s = st;
  long counts[STUDY_N_VERDICTS + 1] = {0};
  long nd = study_count_done(s->done, s->n);
  int rc = write_cells(s, o->dir, counts, err);
  if (rc == DOCK_OK) rc = write_json(s, o, counts, nd, err);
  if (rc == DOCK_OK) rc = write_plot(s, o->dir, err);
  if (rc == DOCK_OK) {
    printf(
        "map: %ld of %ld cells (%s x %s): FIRST %ld, MULTIPLE %ld, REBOUND %ld, NO_CAPTURE %ld, MODEL_LIMIT %ld, RUN_ERROR %ld -> %s/map.{csv,png,json}\n",
        nd, s->n, s->x.name, s->y.name, counts[1], counts[2], counts[3], counts[4], counts[5], counts[6], o->dir);
    fprintf(stderr, "%s: map: %ld runs in %.3f s\n", o->prog, s->n, o->wall_s);
  }
  return rc;
}

static void map_release(void *st)
{
  map_study *s = st;
  free(s->cells);
  free(s->done);
  free(s->U_eq28);
  free(s->U_anch);
}

static const struct option map_options[] = {
    {"x", required_argument, NULL, 0}, {"y", required_argument, NULL, 0}, {NULL, 0, NULL, 0}};

const dock_study study_map = {"map",
                              "  map         the verdict over a grid of two parameters\n"
                              "              --x NAME=LO:HI:N (U=0.4:1.2:41)  --y NAME=LO:HI:N (k_f=100:2000:39)\n",
                              map_options,
                              sizeof(map_study),
                              map_defaults,
                              map_parse,
                              map_check,
                              map_run,
                              map_write,
                              map_release,
                              NULL};
