/* compare: designs side by side. One row per --case FILE, each read as `dock-sim --scenario FILE`
 * reads it (with the command line's --set overrides applied to every case): the planner's numbers
 * (e_I, eq. 28's U_min as printed and anchored, U_cmd), the simulation's first-impact threshold
 * (dock-design --refine's search), and one full run at the velocity dock-sim flies for that file:
 * its verdict, peak loads and the user's limits, OK or FAILS. */
#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_cli.h"
#include "dock_design.h"
#include "dock_limits.h"
#include "dock_refine.h"
#include "dock_run.h"
#include "study.h"
#include "study_compute.h"
#include "study_output.h"

#define CMP_MAX 16

typedef struct cmp_row { /* only numbers: a slot travels between MPI ranks as bytes */
  dock_design d;
  dock_refine_result thr;
  bool refined_plan;   /* the velocity flown is plan = refine's */
  dock_run_result run; /* the run at the velocity flown */
  bool run_error;      /* the core refused it mid-way */
} cmp_row;

typedef struct cmp_study {
  const char *file[CMP_MAX]; /* --case FILE, in order (argv's strings, alive to the end) */
  int n_case;
  /* results */
  dock_params prm[CMP_MAX]; /* each case as dock-sim reads it */
  cmp_row *rows;
  unsigned char *done;
} cmp_study;

static void cmp_defaults(void *st) { (void)st; }

static int cmp_parse(void *st, const char *opt, const char *v, dock_error *err)
{
  (void)opt; /* case */
  cmp_study *s = st;
  if (s->n_case == CMP_MAX) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--case: at most %d designs (%s)", CMP_MAX, v);
  if (strpbrk(v, ",\"\n") != NULL) /* the file names a CSV cell */
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--case '%s': a file name with a comma, quote or newline cannot be a CSV cell", v);
  s->file[s->n_case++] = v;
  return DOCK_OK;
}

static int cmp_check(void *st, dock_error *err)
{
  const cmp_study *s = st;
  if (s->n_case == 0) return dock_fail(err, DOCK_ERR_BAD_PARAM, "compare needs at least one --case FILE");
  return DOCK_OK;
}

/* Case @p k as dock-sim reads `--scenario FILE` with the command line's --set overrides; the
 * driver's own --scenario is not a case (one row per --case, none implied). */
static int load_case(const cmp_study *s, int k, const study_run_env *env, dock_params *p, dock_error *err)
{
  if (env->flags->file != NULL)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "compare: give every design as --case FILE (--scenario is none of them)");
  dock_cli_scenario c = *env->flags;
  c.file = s->file[k];
  dock_error e;
  if (dock_cli_scenario_load(&c, p, &e) != DOCK_OK) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--case %s: %s", s->file[k], e.msg);
  return DOCK_OK;
}

/* The run at the velocity dock-sim flies: the scenario's U, eq. 28's plan, or plan = refine's
 * U_cmd given as U (exactly as dock-sim sets it). */
static int flown_run(const dock_params *prm, dock_plant *pl, cmp_row *r, dock_error *err)
{
  double U;
  int rc = study_flown_velocity(prm, &U, &r->refined_plan, err);
  if (rc != DOCK_OK) return rc;
  dock_params run_prm = *prm;
  if (r->refined_plan) {
    run_prm.U = U;
    run_prm.given[DOCK_DP_U] = true;
  }
  rc = dock_run(&run_prm, pl, NULL, &r->run, err);
  if (rc != DOCK_OK && rc != DOCK_ERR_BAD_PARAM) { /* kept as a row, as montecarlo keeps RUN_ERROR */
    r->run_error = true;
    r->run.U = U;
    return DOCK_OK;
  }
  return rc;
}

static int cmp_work(void *ctx, long i, void *slot, dock_plant *pl, dock_error *err)
{
  const cmp_study *s = ctx;
  cmp_row *r = slot;
  dock_refine_opts ro;
  dock_refine_opts_defaults(&ro);
  int rc = dock_design_compute(&s->prm[i], &r->d, err);
  if (rc == DOCK_OK) rc = dock_refine_first_latch(&s->prm[i], &ro, pl, &r->thr, err);
  if (rc == DOCK_OK) rc = flown_run(&s->prm[i], pl, r, err);
  return rc;
}

static int cmp_run(void *st, const study_run_env *env, dock_error *err)
{
  cmp_study *s = st;
  for (int k = 0; k < s->n_case; k++) {
    int rc = load_case(s, k, env, &s->prm[k], err);
    if (rc != DOCK_OK) return rc;
  }
  s->rows = calloc((size_t)s->n_case, sizeof *s->rows);
  s->done = calloc((size_t)s->n_case, 1);
  if (!s->rows || !s->done) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  if (env->phase) env->phase(env->phase_user, "compare");
  int rc = dock_parallel_for(s->n_case, sizeof *s->rows, s->rows, s->done, cmp_work, s, &env->par, err);
  if (env->phase) env->phase(env->phase_user, NULL);
  if (rc != DOCK_OK) return rc;
  return study_count_done(s->done, s->n_case) < s->n_case ? DOCK_STOPPED : DOCK_OK;
}

/* ---- the files ---- */

static const char *verdict_of(const cmp_row *r)
{
  return r->run_error ? study_verdict_name(STUDY_VERDICT_RUN_ERROR) : dock_latch_verdict_name(r->run.summary.verdict);
}

static void row_limits(const cmp_study *s, int k, dock_limit lim[DOCK_N_LIMITS])
{
  const cmp_row *r = &s->rows[k];
  dock_limits_check(&s->prm[k], r->run.U, r->run_error ? NULL : &r->run.loads, lim);
}

static const char CSV_HEADER[] = "case,file,e_I,U_min_eq28,U_min_anchored,U_cmd_eq28,U_first_latch,U_below,U_flown,U_source,"
                                 "verdict,contacts,F_contact_peak,F_link_peak,F_c_peak,stroke_min,stroke_max,"
                                 "link_deflection_min,link_deflection_max,U_max,stroke_max_limit,F_c_max,limits_ok\n";

static void csv_row(sbuf *b, const cmp_study *s, int k)
{
  const cmp_row *r = &s->rows[k];
  const dock_loads *l = &r->run.loads;
  bool any = !r->run_error && l->any;
  sb_printf(b, "%d,%s", k, s->file[k]);
  const double v[] = {r->d.e_I,
                      r->d.U_min,
                      r->d.U_min_anchored,
                      r->d.U_cmd,
                      r->thr.found ? r->thr.U_first : NAN,
                      r->thr.found ? r->thr.U_below : NAN,
                      r->run.U};
  for (size_t j = 0; j < sizeof v / sizeof v[0]; j++) study_csv_num(b, v[j]);
  sb_printf(b, ",%s,%s,%d",
            s->prm[k].given[DOCK_DP_U] ? "scenario"
            : r->refined_plan          ? "refine"
                                       : "eq28",
            verdict_of(r), r->run.summary.contacts);
  const double w[] = {l->F_contact_peak, l->F_link_peak,   l->F_c_peak,     l->stroke_min,
                      l->stroke_max,     l->link_defl_min, l->link_defl_max};
  for (size_t j = 0; j < sizeof w / sizeof w[0]; j++) study_csv_num(b, any ? w[j] : NAN);
  dock_limit lim[DOCK_N_LIMITS];
  row_limits(s, k, lim);
  for (int j = 0; j < DOCK_N_LIMITS; j++) sb_printf(b, ",%s", dock_limit_state_name(lim[j].state));
  sb_printf(b, ",%s\n", dock_limits_ok(lim) ? "OK" : "FAILS");
}

static int write_csv(const cmp_study *s, const char *dir, dock_error *err)
{
  sbuf b = {0};
  sb_printf(&b, "%s", CSV_HEADER);
  for (int k = 0; k < s->n_case; k++)
    if (s->done[k]) csv_row(&b, s, k);
  int rc = study_write_text(dir, "compare.csv", &b, err);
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

static cJSON *json_case(const cmp_study *s, int k)
{
  const cmp_row *r = &s->rows[k];
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "file", s->file[k]);
  add_num(o, "e_I", r->d.e_I);
  add_num(o, "U_min_eq28", r->d.U_min);
  add_num(o, "U_min_anchored", r->d.U_min_anchored);
  add_num(o, "U_cmd_eq28", r->d.U_cmd);
  add_num(o, "U_first_latch", r->thr.found ? r->thr.U_first : NAN);
  add_num(o, "U_below", r->thr.found ? r->thr.U_below : NAN);
  add_num(o, "U_flown", r->run.U);
  cJSON_AddStringToObject(o, "verdict_at_U_flown", verdict_of(r));
  cJSON_AddNumberToObject(o, "contacts", r->run.summary.contacts);
  const dock_loads *l = &r->run.loads;
  bool any = !r->run_error && l->any;
  cJSON *lj = cJSON_AddObjectToObject(o, "loads");
  add_num(lj, "F_contact_peak", any ? l->F_contact_peak : NAN);
  add_num(lj, "F_link_peak", any ? l->F_link_peak : NAN);
  add_num(lj, "F_c_peak", any ? l->F_c_peak : NAN);
  add_num(lj, "stroke_min", any ? l->stroke_min : NAN);
  add_num(lj, "stroke_max", any ? l->stroke_max : NAN);
  add_num(lj, "link_deflection_min", any ? l->link_defl_min : NAN);
  add_num(lj, "link_deflection_max", any ? l->link_defl_max : NAN);
  dock_limit lim[DOCK_N_LIMITS];
  row_limits(s, k, lim);
  cJSON *lm = cJSON_AddObjectToObject(o, "limits");
  for (int j = 0; j < DOCK_N_LIMITS; j++) cJSON_AddStringToObject(lm, lim[j].name, dock_limit_state_name(lim[j].state));
  cJSON_AddBoolToObject(o, "limits_ok", dock_limits_ok(lim));
  return o;
}

static int write_json(const cmp_study *s, const study_out *o, dock_error *err)
{
  long nd = study_count_done(s->done, s->n_case);
  /* the common part's scenario is the base the driver read (case F with the --set overrides); each
   * case's own scenario is its file with the same overrides */
  cJSON *root = study_json_base(o, "compare", o->scenario, nd < s->n_case, nd, s->n_case);
  cJSON *cases = cJSON_AddArrayToObject(root, "cases");
  for (int k = 0; k < s->n_case; k++)
    if (s->done[k]) cJSON_AddItemToArray(cases, json_case(s, k));
  int rc = study_write_json(o->dir, "compare", root, err);
  cJSON_Delete(root);
  return rc;
}

/* compare.png: the velocities of each case, then its peak forces, as grouped bars. */
static void plot_bars(const cmp_study *s, sbuf *g, const char *ylabel, const int *cols, const char *const *titles, int n)
{
  sb_printf(g, "set ylabel '%s'\nset xrange [-0.6:%d.6]\nset xtics (", ylabel, s->n_case - 1);
  for (int k = 0; k < s->n_case; k++) sb_printf(g, "%s'%d' %d", k ? ", " : "", k, k);
  sb_printf(g, ")\nset boxwidth %.3f\nplot ", 0.8 / n);
  for (int j = 0; j < n; j++)
    sb_printf(g, "%s'compare.csv' skip 1 using ($1 + %.4f):%d with boxes title '%s'", j ? ", " : "",
              (j - (n - 1) / 2.0) * 0.8 / n, cols[j], titles[j]);
  sb_printf(g, "\n");
}

static int write_plot(const cmp_study *s, const char *dir, dock_error *err)
{
  sbuf g = {0};
  sb_printf(&g,
            "%sset terminal @term size 1000,900\nset output 'compare.png.tmp'\nset key outside right\n"
            "set style fill solid 0.8\nset multiplot layout 2,1 title 'Designs side by side (cases as in compare.csv)'\n"
            "set xlabel 'case [-]'\n",
            STUDY_PLOT_SETUP);
  const int vc[] = {4, 5, 7, 9};
  const char *const vt[] = {"eq. 28 as printed", "eq. 28 anchored", "first-impact threshold", "U flown"};
  plot_bars(s, &g, "U [m/s]", vc, vt, 4);
  const int fc[] = {13, 14, 15};
  const char *const ft[] = {"F_contact_peak", "F_link_peak", "F_c_peak"};
  sb_printf(&g, "set logscale y\n"); /* contact peaks span 100 N to 50 kN across designs */
  plot_bars(s, &g, "peak force [N]", fc, ft, 3);
  sb_printf(&g, "unset multiplot\nunset output\n");
  int rc = study_plot(dir, "compare", &g, err);
  sb_free(&g);
  return rc;
}

static void print_report(const cmp_study *s, const study_out *o)
{
  printf("compare: %d designs (each as dock-sim --scenario FILE reads it)\n", s->n_case);
  printf("  %-3s %-9s %-9s %-10s %-10s %-26s %-10s %-10s %-6s %s\n", "", "e_I", "eq28", "U* [m/s]", "U flown",
         "verdict at U flown", "F_c [N]", "F_cont [N]", "limits", "file");
  for (int k = 0; k < s->n_case; k++) {
    if (!s->done[k]) continue;
    const cmp_row *r = &s->rows[k];
    dock_limit lim[DOCK_N_LIMITS];
    row_limits(s, k, lim);
    printf("  %-3d %-9.5g %-9.5g %-10.6g %-10.6g %-26s %-10.5g %-10.5g %-6s %s\n", k, r->d.e_I, dock_design_U_required(&r->d),
           r->thr.found ? r->thr.U_first : NAN, r->run.U, verdict_of(r), r->run.loads.F_c_peak, r->run.loads.F_contact_peak,
           dock_limits_ok(lim) ? "OK" : "FAILS", s->file[k]);
  }
  printf("  -> %s/compare.{csv,png,json}\n", o->dir);
  fprintf(stderr, "%s: compare: %d designs in %.3f s\n", o->prog, s->n_case, o->wall_s);
}

static int cmp_write(const void *st, const study_out *o, bool stopped, dock_error *err)
{
  (void)stopped; /* the cases not done are left out, and STUDY.json says interrupted */
  const cmp_study *s = st;
  int rc = write_csv(s, o->dir, err);
  if (rc == DOCK_OK) rc = write_json(s, o, err);
  if (rc == DOCK_OK) rc = write_plot(s, o->dir, err);
  if (rc == DOCK_OK) print_report(s, o);
  return rc;
}

static void cmp_release(void *st)
{
  cmp_study *s = st;
  free(s->rows);
  free(s->done);
}

static const struct option cmp_options[] = {{"case", required_argument, NULL, 0}, {NULL, 0, NULL, 0}};
static const char *const cmp_outputs[] = {"compare.csv", "compare.json", "compare.png", NULL};

const dock_study study_compare = {
    "compare",    "  compare     designs side by side: --case FILE (repeatable, up to 16; --set applies to every case)\n",
    cmp_options,  sizeof(cmp_study),
    cmp_defaults, cmp_parse,
    cmp_check,    cmp_run,
    cmp_write,    cmp_release,
    cmp_outputs};
