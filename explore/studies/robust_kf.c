/* robust-kf: the robust approach velocity against k_f. At each k_f of --kf, dock-design --robust P's
 * search (explore/dock_robust.h: the lowest U whose first-impact latch fraction over --runs dispersed
 * runs is at least P, the same draws at every velocity) and, beside it, the single-run threshold of
 * --refine: how much margin the dispersions cost, and which k_f costs least. */
#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_robust.h"
#include "study.h"
#include "study_output.h"
#include "study_parse.h"

typedef struct rk_item {
  dock_refine_result robust, refine;
} rk_item;

typedef struct rk_study {
  dock_range kf;       /* --kf LO:HI:N */
  dock_refine_opts ro; /* --P, --runs, --seed, --tol, --scan; the dispersions */
  dock_dispersion disp[DOCK_MAX_DISPERSIONS];
  /* results */
  dock_params base;
  rk_item *items;
  unsigned char *done;
} rk_study;

static void rk_defaults(void *st)
{
  rk_study *s = st;
  dock_error e;
  dock_range_parse("100:2000:11", "k_f", &s->kf, &e);
  dock_refine_opts_defaults(&s->ro); /* dock-design --robust's: P 0.9, 200 runs, seed 1, tol 1e-4 */
}

static int parse_P(const char *v, double *P, dock_error *err)
{
  char *end;
  double x = strtod(v, &end);
  if (*v == '\0' || *end != '\0' || !(x > 0 && x <= 1))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--P '%s': expected a probability in (0, 1]", v);
  *P = x;
  return DOCK_OK;
}

static int rk_parse(void *st, const char *opt, const char *v, dock_error *err)
{
  rk_study *s = st;
  if (strcmp(opt, "kf") == 0) return study_parse_axis(opt, v, "k_f", &s->kf, err);
  if (strcmp(opt, "P") == 0) return parse_P(v, &s->ro.P, err);
  if (strcmp(opt, "runs") == 0) return study_parse_runs(v, &s->ro.runs, err);
  if (strcmp(opt, "seed") == 0) return study_parse_seed(v, &s->ro.seed, err);
  if (strcmp(opt, "disperse") == 0) return study_parse_disperse(v, s->disp, &s->ro.n_disp, err);
  return study_parse_search(opt, v, &s->ro, err); /* tol, scan */
}

static int kf_params(const rk_study *s, long i, dock_params *p, dock_error *err)
{
  *p = s->base;
  return dock_params_set_number(p, DOCK_DP_k_f, dock_range_value(&s->kf, (int)i), err);
}

static int rk_work(void *ctx, long i, void *slot, dock_plant *pl, dock_error *err)
{
  const rk_study *s = ctx;
  rk_item *it = slot;
  dock_params p;
  dock_refine_opts o = s->ro;
  o.disp = s->disp;
  o.threads = 1; /* the k_f values share the workers */
  int rc = kf_params(s, i, &p, err);
  if (rc == DOCK_OK) rc = dock_refine_robust(&p, &o, &it->robust, err);
  if (rc == DOCK_OK) rc = dock_refine_first_latch(&p, &o, pl, &it->refine, err);
  return rc;
}

static int rk_run(void *st, const study_run_env *env, dock_error *err)
{
  rk_study *s = st;
  s->base = *env->scenario;
  dock_params p;
  int rc = kf_params(s, 0, &p, err); /* both ends valid before anything runs */
  if (rc == DOCK_OK) rc = kf_params(s, s->kf.n - 1, &p, err);
  if (rc != DOCK_OK) return rc;
  s->items = calloc((size_t)s->kf.n, sizeof *s->items);
  s->done = calloc((size_t)s->kf.n, 1);
  if (!s->items || !s->done) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  if (env->phase) env->phase(env->phase_user, "robust-kf");
  rc = dock_parallel_for(s->kf.n, sizeof *s->items, s->items, s->done, rk_work, s, &env->par, err);
  if (env->phase) env->phase(env->phase_user, NULL);
  if (rc != DOCK_OK) return rc;
  return study_count_done(s->done, s->kf.n) < s->kf.n ? DOCK_STOPPED : DOCK_OK;
}

/* The k_f of the grid with the lowest robust velocity (-1: none found). */
static long best_kf(const rk_study *s)
{
  long best = -1;
  for (long i = 0; i < s->kf.n; i++)
    if (s->done[i] && s->items[i].robust.found && (best < 0 || s->items[i].robust.U_first < s->items[best].robust.U_first))
      best = i;
  return best;
}

static int write_csv(const rk_study *s, const char *dir, dock_error *err)
{
  sbuf b = {0};
  sb_printf(&b, "k_f,U_robust,U_robust_below,P_at_U_robust,P_at_U_below,U_cmd,U_first_latch,U_below,margin,found,at_U_floor,"
                "run_errors\n");
  for (long i = 0; i < s->kf.n; i++) {
    if (!s->done[i]) continue;
    const dock_refine_result *r = &s->items[i].robust, *f = &s->items[i].refine;
    sb_printf(&b, "%.17g", dock_range_value(&s->kf, (int)i));
    const double v[] = {r->found ? r->U_first : NAN,
                        r->found ? r->U_below : NAN,
                        r->P_first,
                        r->P_below,
                        r->U_cmd,
                        f->found ? f->U_first : NAN,
                        f->found ? f->U_below : NAN,
                        r->found && f->found ? r->U_first - f->U_first : NAN};
    for (size_t j = 0; j < sizeof v / sizeof v[0]; j++) study_csv_num(&b, v[j]);
    sb_printf(&b, ",%d,%d,%ld\n", r->found, r->at_floor, r->errors);
  }
  int rc = study_write_text(dir, "robust-kf.csv", &b, err);
  sb_free(&b);
  return rc;
}

static void add_num(cJSON *o, const char *key, double v)
{
  if (isfinite(v))
    cJSON_AddNumberToObject(o, key, v);
  else
    cJSON_AddNullToObject(o, key); /* as in every STUDY.json: no such number */
}

static void add_search(cJSON *root, const rk_study *s)
{
  cJSON_AddNumberToObject(root, "P_wanted", s->ro.P);
  cJSON_AddNumberToObject(root, "runs_per_velocity", (double)s->ro.runs);
  cJSON_AddNumberToObject(root, "seed", (double)s->ro.seed);
  cJSON_AddNumberToObject(root, "draws_seed", (double)dock_robust_draws_seed(s->ro.seed));
  cJSON_AddNumberToObject(root, "tol", s->ro.tol);
  cJSON_AddBoolToObject(root, "dispersed", dock_dispersions_any(s->disp, s->ro.n_disp));
  study_json_dispersions(root, s->disp, s->ro.n_disp);
}

static int write_json(const rk_study *s, const study_out *o, dock_error *err)
{
  long nd = study_count_done(s->done, s->kf.n);
  cJSON *root = study_json_base(o, "robust-kf", &s->base, nd < s->kf.n, nd, s->kf.n);
  study_json_range(root, "k_f", &s->kf);
  add_search(root, s);
  long b = best_kf(s);
  add_num(root, "best_k_f_on_grid", b >= 0 ? dock_range_value(&s->kf, (int)b) : NAN);
  cJSON *rows = cJSON_AddArrayToObject(root, "rows");
  for (long i = 0; i < s->kf.n; i++) {
    if (!s->done[i]) continue;
    const dock_refine_result *r = &s->items[i].robust, *f = &s->items[i].refine;
    cJSON *e = cJSON_CreateObject();
    cJSON_AddNumberToObject(e, "k_f", dock_range_value(&s->kf, (int)i));
    add_num(e, "U_robust", r->found ? r->U_first : NAN);
    add_num(e, "U_robust_below", r->found ? r->U_below : NAN);
    add_num(e, "P_at_U_robust", r->P_first);
    add_num(e, "P_at_U_below", r->P_below);
    add_num(e, "U_cmd", r->U_cmd);
    add_num(e, "U_first_latch", f->found ? f->U_first : NAN);
    cJSON_AddNumberToObject(e, "run_errors", (double)r->errors);
    cJSON_AddItemToArray(rows, e);
  }
  int rc = study_write_json(o->dir, "robust-kf", root, err);
  cJSON_Delete(root);
  return rc;
}

static int write_plot(const rk_study *s, const char *dir, dock_error *err)
{
  sbuf g = {0};
  sb_printf(&g,
            "%sset terminal @term size 1000,600\nset output 'robust-kf.png.tmp'\n"
            "set title 'Robust approach velocity against k_f (P >= %g over %ld runs per velocity)'\n"
            "set xlabel 'k_f [N/m]'\nset ylabel 'U [m/s]'\nset key inside left top\n"
            "plot 'robust-kf.csv' skip 1 using 1:2 with linespoints linewidth 2 pointtype 7 title 'lowest U with P >= %g', "
            "'' skip 1 using 1:7 with linespoints linewidth 2 pointtype 6 dashtype 2 title 'single-run threshold (--refine)'\n"
            "unset output\n",
            STUDY_PLOT_SETUP, s->ro.P, s->ro.runs, s->ro.P);
  int rc = study_plot(dir, "robust-kf", &g, err);
  sb_free(&g);
  return rc;
}

static void print_report(const rk_study *s, const study_out *o)
{
  printf("robust-kf: the lowest U with P(first-impact latch) >= %g over %ld runs, against k_f (draws seed %llu)\n", s->ro.P,
         s->ro.runs, (unsigned long long)dock_robust_draws_seed(s->ro.seed));
  if (!dock_dispersions_any(s->disp, s->ro.n_disp))
    printf("  nothing dispersed: every run is the nominal one, the answer --refine's\n");
  for (long i = 0; i < s->kf.n; i++) {
    if (!s->done[i]) continue;
    const dock_refine_result *r = &s->items[i].robust, *f = &s->items[i].refine;
    if (r->found)
      printf("  k_f = %-9.6g U_robust = %.6f m/s (P %.3f; %.6f: P %.3f)  single-run threshold %.6f\n",
             dock_range_value(&s->kf, (int)i), r->U_first, r->P_first, r->U_below, r->P_below, f->U_first);
    else
      printf("  k_f = %-9.6g no velocity of the scan reaches P = %g\n", dock_range_value(&s->kf, (int)i), s->ro.P);
  }
  long b = best_kf(s);
  if (b >= 0) printf("  lowest robust U on the grid: k_f = %g N/m\n", dock_range_value(&s->kf, (int)b));
  printf("  -> %s/robust-kf.{csv,png,json}\n", o->dir);
  fprintf(stderr, "%s: robust-kf: %d values of k_f in %.3f s\n", o->prog, s->kf.n, o->wall_s);
}

static int rk_write(const void *st, const study_out *o, bool stopped, dock_error *err)
{
  (void)stopped; /* the k_f values not done are left out, and STUDY.json says interrupted */
  const rk_study *s = st;
  int rc = write_csv(s, o->dir, err);
  if (rc == DOCK_OK) rc = write_json(s, o, err);
  if (rc == DOCK_OK) rc = write_plot(s, o->dir, err);
  if (rc == DOCK_OK) print_report(s, o);
  return rc;
}

static void rk_release(void *st)
{
  rk_study *s = st;
  free(s->items);
  free(s->done);
}

static const struct option rk_options[] = {{"kf", required_argument, NULL, 0},       {"P", required_argument, NULL, 0},
                                           {"runs", required_argument, NULL, 0},     {"seed", required_argument, NULL, 0},
                                           {"disperse", required_argument, NULL, 0}, {"tol", required_argument, NULL, 0},
                                           {"scan", required_argument, NULL, 0},     {NULL, 0, NULL, 0}};
static const char *const rk_outputs[] = {"robust-kf.csv", "robust-kf.json", "robust-kf.png", NULL};

const dock_study study_robust_kf = {
    "robust-kf",
    "  robust-kf   against k_f: the lowest U whose first-impact latch probability is >= P (dock-design --robust)\n"
    "              --kf LO:HI:N (100:2000:11 N/m)  --P P (0.9)  --runs N (200)  --seed S (1)  --disperse SPEC\n"
    "              --tol DU (1e-4 m/s)  --scan LO:HI:N (0.1:4:40)\n",
    rk_options,
    sizeof(rk_study),
    rk_defaults,
    rk_parse,
    NULL,
    rk_run,
    rk_write,
    rk_release,
    rk_outputs};
