/* montecarlo: dispersed runs of the scenario at its nominal velocity, the controller holding the
 * nominal design; probabilities with Wilson intervals, the worst runs, --rerun and --keep-runs. */
#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_limits.h"
#include "dock_output.h"
#include "dock_run.h"
#include "study.h"
#include "study_compute.h"
#include "study_output.h"
#include "study_parse.h"
#include "study_runs.h"

/** [-] the normal quantile of a two-sided 95 % interval */
#define Z95 1.959963984540054
/** worst runs listed in the JSON (and kept by --keep-runs worst) */
#define N_WORST 10

/* The outcome columns of montecarlo.csv after run, the dispersed values, verdict and code, in their
 * order (write_rows writes them so), with their units: the axes a figure can take. */
typedef struct mc_column {
  const char *name, *unit;
} mc_column;
static const mc_column OUTCOMES[] = {{"contacts", "-"},
                                     {"U_rel_post_first", "m/s"},
                                     {"y3_peak_after_first_impact", "m"},
                                     {"t_latch", "s"},
                                     {"max_penetration", "m"},
                                     {"F_contact_peak", "N"},
                                     {"F_link_peak", "N"},
                                     {"F_c_peak", "N"},
                                     {"stroke_min", "m"},
                                     {"stroke_max", "m"},
                                     {"link_deflection_min", "m"},
                                     {"link_deflection_max", "m"},
                                     {"contact1_duration", "s"}};
#define N_OUTCOMES ((int)(sizeof OUTCOMES / sizeof OUTCOMES[0]))

typedef struct mc_run {
  double v[DOCK_MAX_DISPERSIONS];
  int verdict, contacts;
  double U_post, y3_peak, t_latch, max_pen;
  double t_contact1;                  /* [s] duration of the first contact (NaN: none ended) */
  dock_loads loads;                   /* peak loads and strokes: what a review asks of the worst runs */
  unsigned char limit[DOCK_N_LIMITS]; /* dock_limit_state of U_max, stroke_max, F_c_max in this run */
} mc_run;

typedef struct mc_study {
  long runs;
  uint64_t seed;
  dock_dispersion disp[DOCK_MAX_DISPERSIONS];
  int n_disp;
  long rerun;       /* --rerun I: run I again, in full (-1: the study) */
  long keep_n;      /* --keep-runs: the worst N runs kept in full (0: none; -1: all) */
  char axis[2][48]; /* --plot-x, --plot-y: columns of montecarlo.csv ("": the default) */
  /* results */
  dock_params nominal; /* the scenario at its nominal U, the design held */
  mc_run *r;
  unsigned char *done;
  long n_done;
  long *order; /* the n_done finished runs, worst first */
  long counts[STUDY_N_VERDICTS + 1];
  long limit_fails[DOCK_N_LIMITS];  /* runs that FAIL each user limit */
  dock_limit limits[DOCK_N_LIMITS]; /* the nominal's limits (their values and names) */
} mc_study;

static void mc_defaults(void *st)
{
  mc_study *s = st;
  s->runs = 1000;
  s->seed = 1;
  s->rerun = -1;
}

static int mc_parse(void *st, const char *opt, const char *v, dock_error *err)
{
  mc_study *s = st;
  long n;
  if (strcmp(opt, "runs") == 0) {
    return study_parse_runs(v, &s->runs, err);
  } else if (strcmp(opt, "seed") == 0) {
    return study_parse_seed(v, &s->seed, err);
  } else if (strcmp(opt, "disperse") == 0) {
    return study_parse_disperse(v, s->disp, &s->n_disp, err);
  } else if (strcmp(opt, "plot-x") == 0 || strcmp(opt, "plot-y") == 0) {
    char *a = s->axis[opt[5] == 'y'];
    if (strlen(v) >= sizeof s->axis[0]) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--%s '%.60s': too long", opt, v);
    snprintf(a, sizeof s->axis[0], "%s", v);
  } else if (strcmp(opt, "rerun") == 0) {
    if (explore_parse_long(v, 0, 100000000 - 1, &n))
      return dock_fail(err, DOCK_ERR_BAD_PARAM, "--rerun '%s': expected a run index from 0", v);
    s->rerun = n;
  } else { /* keep-runs */
    if (strcmp(v, "all") == 0)
      s->keep_n = -1;
    else if (strcmp(v, "worst") == 0)
      s->keep_n = N_WORST;
    else if (explore_parse_long(v, 1, 100000000, &n))
      return dock_fail(err, DOCK_ERR_BAD_PARAM, "--keep-runs '%s': expected N, worst or all", v);
    else
      s->keep_n = n;
  }
  return DOCK_OK;
}

/* The 1-based column of montecarlo.csv called @p name, with its unit; 0 if there is none. */
static int column_of(const mc_study *s, const char *name, const char **unit)
{
  if (strcmp(name, "run") == 0) return *unit = "-", 1;
  for (int k = 0; k < s->n_disp; k++)
    if (strcmp(name, dock_param_info_of(s->disp[k].id)->name) == 0) return *unit = dock_param_info_of(s->disp[k].id)->unit, 2 + k;
  for (int k = 0; k < N_OUTCOMES; k++)
    if (strcmp(name, OUTCOMES[k].name) == 0) return *unit = OUTCOMES[k].unit, s->n_disp + 4 + k;
  return 0;
}

static int mc_check(void *st, dock_error *err)
{
  mc_study *s = st;
  if (s->rerun >= s->runs)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--rerun %ld: beyond --runs (the runs are 0 to runs - 1)", s->rerun);
  /* the default axes: the first two dispersed parameters, or the run index */
  for (int a = 0; a < 2; a++)
    if (s->axis[a][0] == '\0')
      snprintf(s->axis[a], sizeof s->axis[a], "%s", s->n_disp > a ? dock_param_info_of(s->disp[a].id)->name : "run");
  const char *unit;
  for (int a = 0; a < 2; a++)
    if (column_of(s, s->axis[a], &unit) == 0)
      return dock_fail(err, DOCK_ERR_BAD_PARAM,
                       "--plot-%c '%s': not a column of montecarlo.csv (run, a dispersed parameter, or an outcome: "
                       "contacts, U_rel_post_first, y3_peak_after_first_impact, t_latch, max_penetration, F_*_peak, "
                       "stroke_min/max, link_deflection_min/max, contact1_duration)",
                       a ? 'y' : 'x', s->axis[a]);
  return DOCK_OK;
}

static int mc_work(void *ctx, long i, void *slot, dock_plant *pl, dock_error *err)
{
  const mc_study *m = ctx;
  mc_run *r = slot;
  dock_params p;
  int rc = dock_disperse(&m->nominal, m->disp, m->n_disp, m->seed, (uint64_t)i, &p, r->v, err);
  if (rc != DOCK_OK) return rc;
  dock_run_result res;
  dock_limit lim[DOCK_N_LIMITS];
  if ((rc = dock_run_designed(&p, &m->nominal, pl, NULL, &res, err)) != DOCK_OK) {
    if (rc == DOCK_ERR_BAD_PARAM) return rc;
    dock_limits_check(&p, p.U, NULL, lim);
    for (int k = 0; k < DOCK_N_LIMITS; k++) r->limit[k] = (unsigned char)lim[k].state;
    r->verdict = STUDY_VERDICT_RUN_ERROR;
    r->contacts = 0;
    r->U_post = r->y3_peak = r->t_latch = r->max_pen = r->t_contact1 = NAN;
    return DOCK_OK;
  }
  const dock_latch_summary *s = &res.summary;
  dock_limits_check(&p, res.U, &res.loads, lim);
  for (int k = 0; k < DOCK_N_LIMITS; k++) r->limit[k] = (unsigned char)lim[k].state;
  r->verdict = (int)s->verdict;
  r->contacts = s->contacts;
  r->loads = res.loads;
  r->t_contact1 = s->has_t_first_contact && s->has_t_first_end ? s->t_first_end - s->t_first_contact : NAN;
  r->U_post = s->has_u_rel_post ? s->U_rel_post_first : NAN;
  r->y3_peak = s->has_y3_peak ? s->y3_peak_after_first_impact : NAN;
  r->t_latch = s->has_t_latch ? s->t_latch : NAN;
  r->max_pen = s->max_penetration;
  return DOCK_OK;
}

static int severity(int v)
{
  switch (v) {
    case STUDY_VERDICT_RUN_ERROR: return 5;
    case DOCK_LATCH_VERDICT_MODEL_LIMIT: return 4;
    case DOCK_LATCH_VERDICT_REBOUND: return 3;
    case DOCK_LATCH_VERDICT_NO_CAPTURE: return 2;
    case DOCK_LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS: return 1;
    default: return 0;
  }
}

/* The sort key of a run: qsort gets no context, so each key carries what the order needs. */
typedef struct worst_key {
  int severity;
  double peak; /* the pawl peak after impact 1; -inf when none */
  long run;
} worst_key;

static int worse_first(const void *a, const void *b)
{
  const worst_key *x = a, *y = b;
  if (x->severity != y->severity) return y->severity - x->severity;
  if (x->peak != y->peak) return x->peak < y->peak ? -1 : 1;
  return x->run < y->run ? -1 : (x->run > y->run);
}

/* The finished runs, worst first (the order of the JSON's worst_cases and of --keep-runs). */
static int order_worst_first(mc_study *s, dock_error *err)
{
  worst_key *k = calloc((size_t)s->n_done + 1, sizeof *k);
  if (k == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  long q = 0;
  for (long i = 0; i < s->runs; i++) {
    if (!s->done[i]) continue;
    const mc_run *r = &s->r[i];
    k[q++] = (worst_key){severity(r->verdict), isnan(r->y3_peak) ? -INFINITY : r->y3_peak, i};
  }
  qsort(k, (size_t)q, sizeof *k, worse_first);
  for (long j = 0; j < q; j++) s->order[j] = k[j].run;
  free(k);
  return DOCK_OK;
}

/* The nominal scenario: its velocity fixed (the scenario's U, or the one dock-sim flies: the
 * planner's U_cmd, or with plan = refine the refined one, given explicitly) and the controller's
 * design held; every dispersion inside its parameter's range. */
static int nominal_of(mc_study *s, const dock_params *prm, dock_error *err)
{
  s->nominal = *prm;
  dock_explore_hold_design(&s->nominal);
  int rc;
  if (!s->nominal.given[DOCK_DP_U]) {
    double U;
    bool refined;
    if ((rc = study_flown_velocity(prm, &U, &refined, err)) != DOCK_OK) return rc;
    if ((rc = dock_params_set_number(&s->nominal, DOCK_DP_U, U, err)) != DOCK_OK) return rc;
  }
  for (int i = 0; i < s->n_disp; i++)
    if ((rc = dock_dispersion_check(&s->nominal, &s->disp[i], err)) != DOCK_OK) return rc;
  return DOCK_OK;
}

static int mc_run_study(void *st, const study_run_env *env, dock_error *err)
{
  mc_study *s = st;
  int rc = nominal_of(s, env->scenario, err);
  if (rc != DOCK_OK || s->rerun >= 0) return rc; /* --rerun: write runs that one run, in full */
  long n = s->runs;
  s->r = calloc((size_t)n, sizeof *s->r);
  s->done = calloc((size_t)n, 1);
  s->order = calloc((size_t)n, sizeof *s->order);
  if (!s->r || !s->done || !s->order) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  if (env->phase) env->phase(env->phase_user, "montecarlo");
  rc = dock_parallel_for(n, sizeof *s->r, s->r, s->done, mc_work, s, &env->par, err);
  if (env->phase) env->phase(env->phase_user, NULL);
  if (rc != DOCK_OK) return rc;
  dock_limits_check(&s->nominal, s->nominal.U, NULL, s->limits);
  for (long i = 0; i < n; i++)
    if (s->done[i]) {
      s->n_done++;
      s->counts[s->r[i].verdict]++;
      for (int k = 0; k < DOCK_N_LIMITS; k++) s->limit_fails[k] += s->r[i].limit[k] == DOCK_LIMIT_FAILS;
    }
  if ((rc = order_worst_first(s, err)) != DOCK_OK) return rc;
  return s->n_done < n ? DOCK_STOPPED : DOCK_OK;
}

/* --rerun I: run I of the study again, in full, in DIR/run_I, and say how to run it outside. */
static int rerun_one(const mc_study *s, const char *out, dock_error *err)
{
  char dir[1100], cmd[3400];
  snprintf(dir, sizeof dir, "%s/run_%ld", out, s->rerun);
  dock_study_draws d = {&s->nominal, s->disp, s->n_disp, s->seed};
  dock_plant *pl = malloc(sizeof *pl);
  if (pl == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  dock_run_result res;
  int rc = dock_study_keep_run(&d, s->rerun, dir, pl, &res, cmd, sizeof cmd, err);
  free(pl);
  if (rc != DOCK_OK) return rc;
  printf("montecarlo run %ld (seed %llu): %s, %d contacts -> %s/{scenario.ini,design.ini,trajectory.csv,summary.json}\n"
         "again outside the study: %s\n",
         s->rerun, (unsigned long long)s->seed, dock_latch_verdict_name(res.summary.verdict), res.summary.contacts, dir, cmd);
  return DOCK_OK;
}

/* --keep-runs: the first @p n runs of the worst-first order in full, in DIR/runs/run_I; each must
 * give its study row's verdict again. */
static int keep_runs(const mc_study *s, const char *out, long n, cJSON *root, dock_error *err)
{
  char dir[1100], cmd[3400];
  dock_study_draws d = {&s->nominal, s->disp, s->n_disp, s->seed};
  snprintf(dir, sizeof dir, "%s/runs", out);
  int rc = dock_make_dir(dir, err);
  dock_plant *pl = rc == DOCK_OK ? malloc(sizeof *pl) : NULL;
  if (rc == DOCK_OK && pl == NULL) rc = dock_fail(err, DOCK_ERR_IO, "out of memory");
  cJSON *kj = cJSON_AddArrayToObject(root, "kept_runs");
  for (long q = 0; q < n && rc == DOCK_OK; q++) {
    long i = s->order[q];
    dock_run_result res;
    snprintf(dir, sizeof dir, "%s/runs/run_%ld", out, i);
    rc = dock_study_keep_run(&d, i, dir, pl, &res, cmd, sizeof cmd, err);
    if (rc == DOCK_OK && (int)res.summary.verdict != s->r[i].verdict)
      rc = dock_fail(err, DOCK_ERR_STATE, "run %ld kept gives %s, its study row %s", i,
                     dock_latch_verdict_name(res.summary.verdict), study_verdict_name(s->r[i].verdict));
    cJSON_AddItemToArray(kj, cJSON_CreateNumber((double)i));
  }
  free(pl);
  return rc;
}

static int write_rows(const mc_study *s, const char *dir, dock_error *err)
{
  sbuf b = {0};
  sb_printf(&b, "run");
  for (int k = 0; k < s->n_disp; k++) sb_printf(&b, ",%s", dock_param_info_of(s->disp[k].id)->name);
  sb_printf(&b, ",verdict,code");
  for (int k = 0; k < N_OUTCOMES; k++) sb_printf(&b, ",%s", OUTCOMES[k].name);
  sb_printf(&b, ",limits_failed\n");
  for (long i = 0; i < s->runs; i++) {
    if (!s->done[i]) continue;
    const mc_run *r = &s->r[i];
    sb_printf(&b, "%ld", i);
    for (int k = 0; k < s->n_disp; k++) study_csv_num(&b, r->v[k]);
    sb_printf(&b, ",%s,%d,%d", study_verdict_name(r->verdict), r->verdict, r->contacts); /* OUTCOMES' order */
    study_csv_num(&b, r->U_post);
    study_csv_num(&b, r->y3_peak);
    study_csv_num(&b, r->t_latch);
    study_csv_num(&b, r->max_pen);
    const dock_loads *l = &r->loads;
    const double no = NAN;
    study_csv_num(&b, l->any ? l->F_contact_peak : no);
    study_csv_num(&b, l->any ? l->F_link_peak : no);
    study_csv_num(&b, l->any ? l->F_c_peak : no);
    study_csv_num(&b, l->any ? l->stroke_min : no);
    study_csv_num(&b, l->any ? l->stroke_max : no);
    study_csv_num(&b, l->any ? l->link_defl_min : no);
    study_csv_num(&b, l->any ? l->link_defl_max : no);
    study_csv_num(&b, r->t_contact1);
    int nf = 0;
    for (int k = 0; k < DOCK_N_LIMITS; k++)
      if (r->limit[k] == DOCK_LIMIT_FAILS) sb_printf(&b, "%s%s", nf++ ? "+" : ",", s->limits[k].name);
    sb_printf(&b, "%s\n", nf ? "" : ",none");
  }
  int rc = study_write_text(dir, "montecarlo.csv", &b, err);
  sb_free(&b);
  return rc;
}

/* Per verdict: the count, p and its Wilson 95 % interval; with nothing dispersed every run is the
 * nominal one, p is 0 or 1 and no interval is given (null): there is nothing to estimate. */
static void add_probabilities(cJSON *root, const mc_study *s)
{
  bool dispersed = dock_dispersions_any(s->disp, s->n_disp);
  cJSON_AddBoolToObject(root, "dispersed", dispersed);
  cJSON *pj = cJSON_AddObjectToObject(root, "probability");
  long nd = s->n_done;
  for (int k = 1; k <= STUDY_N_VERDICTS; k++) {
    double lo, hi;
    dock_wilson(s->counts[k], nd, Z95, &lo, &hi);
    cJSON *o = cJSON_AddObjectToObject(pj, study_verdict_name(k));
    cJSON_AddNumberToObject(o, "count", (double)s->counts[k]);
    cJSON_AddNumberToObject(o, "p", nd ? (double)s->counts[k] / (double)nd : 0);
    if (!dispersed) {
      cJSON_AddNullToObject(o, "ci95_wilson");
      continue;
    }
    cJSON *ci = cJSON_AddArrayToObject(o, "ci95_wilson");
    cJSON_AddItemToArray(ci, cJSON_CreateNumber(lo));
    cJSON_AddItemToArray(ci, cJSON_CreateNumber(hi));
  }
}

/* Per user limit: its value (null: none given) and the runs that FAIL it, with p and its interval. */
static void add_limits(cJSON *root, const mc_study *s)
{
  cJSON *lj = cJSON_AddObjectToObject(root, "limits");
  bool dispersed = dock_dispersions_any(s->disp, s->n_disp);
  for (int k = 0; k < DOCK_N_LIMITS; k++) {
    const dock_limit *l = &s->limits[k];
    cJSON *o = cJSON_AddObjectToObject(lj, l->name);
    cJSON_AddStringToObject(o, "quantity", l->quantity);
    cJSON_AddStringToObject(o, "unit", l->unit);
    if (isinf(l->limit))
      cJSON_AddNullToObject(o, "limit");
    else
      cJSON_AddNumberToObject(o, "limit", l->limit);
    cJSON_AddNumberToObject(o, "runs_failing", (double)s->limit_fails[k]);
    cJSON_AddNumberToObject(o, "p_fails", s->n_done ? (double)s->limit_fails[k] / (double)s->n_done : 0);
    double lo, hi;
    dock_wilson(s->limit_fails[k], s->n_done, Z95, &lo, &hi);
    if (!dispersed || isinf(l->limit)) {
      cJSON_AddNullToObject(o, "ci95_wilson");
      continue;
    }
    cJSON *ci = cJSON_AddArrayToObject(o, "ci95_wilson");
    cJSON_AddItemToArray(ci, cJSON_CreateNumber(lo));
    cJSON_AddItemToArray(ci, cJSON_CreateNumber(hi));
  }
}

static void add_worst(cJSON *root, const mc_study *s)
{
  cJSON *wj = cJSON_AddArrayToObject(root, "worst_cases");
  for (long q = 0; q < s->n_done && q < N_WORST; q++) { /* all ten, even when every run latched: the closest calls */
    const mc_run *r = &s->r[s->order[q]];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, "run", (double)s->order[q]);
    cJSON_AddStringToObject(o, "verdict", study_verdict_name(r->verdict));
    cJSON_AddNumberToObject(o, "contacts", r->contacts);
    if (isnan(r->y3_peak))
      cJSON_AddNullToObject(o, "y3_peak_after_first_impact");
    else
      cJSON_AddNumberToObject(o, "y3_peak_after_first_impact", r->y3_peak);
    for (int k = 0; k < s->n_disp; k++) cJSON_AddNumberToObject(o, dock_param_info_of(s->disp[k].id)->name, r->v[k]);
    cJSON_AddItemToArray(wj, o);
  }
  cJSON_AddStringToObject(
      root, "worst_order",
      "RUN_ERROR, MODEL_LIMIT, REBOUND, NO_CAPTURE, LATCHED_MULTIPLE_IMPACTS, LATCHED_FIRST_IMPACT; within one, the lowest pawl peak after impact 1 first");
}

/* montecarlo.json; with --keep-runs, the kept runs are run (and checked) before it is written. */
static int write_json(const mc_study *s, const study_out *o, dock_error *err)
{
  cJSON *root = study_json_base(o, "montecarlo", &s->nominal, s->n_done < s->runs, s->n_done, s->runs);
  cJSON_AddNumberToObject(root, "runs", (double)s->n_done);
  cJSON_AddNumberToObject(root, "seed", (double)s->seed);
  cJSON_AddStringToObject(
      root, "prng",
      "xoshiro256**, one stream per run and dispersed parameter: splitmix64 of (seed ^ splitmix64(FNV-1a of its name), run index)");
  cJSON_AddStringToObject(
      root, "design_held",
      "the controller holds the nominal design (m_f, k_f, b_f and the gains of the nominal masses, no load cell term unless declared); the plant runs the dispersed values");
  study_json_dispersions(root, s->disp, s->n_disp);
  add_probabilities(root, s);
  add_limits(root, s);
  add_worst(root, s);
  int rc = DOCK_OK;
  if (s->keep_n != 0) rc = keep_runs(s, o->dir, s->keep_n < 0 || s->keep_n > s->n_done ? s->n_done : s->keep_n, root, err);
  if (rc == DOCK_OK) rc = study_write_json(o->dir, "montecarlo", root, err);
  cJSON_Delete(root);
  return rc;
}

/* The verdict every run has when nothing is dispersed (the first done run's). */
static int nominal_verdict(const mc_study *s) { return s->n_done > 0 ? s->r[s->order[0]].verdict : 0; }

static int write_plot(const mc_study *s, const char *dir, dock_error *err)
{
  double lo1, hi1;
  dock_wilson(s->counts[1], s->n_done, Z95, &lo1, &hi1);
  double p_first = s->n_done ? (double)s->counts[1] / (double)s->n_done : 0;
  const char *xu, *yu;
  int xc = column_of(s, s->axis[0], &xu), yc = column_of(s, s->axis[1], &yu);
  char title[200];
  if (dock_dispersions_any(s->disp, s->n_disp))
    snprintf(title, sizeof title, "Monte Carlo, %ld runs (U = %.4g m/s): P(first-impact latch) = %.3f, 95%% CI [%.3f, %.3f]",
             s->n_done, s->nominal.U, p_first, lo1, hi1);
  else
    snprintf(title, sizeof title, "Monte Carlo, %ld runs (U = %.4g m/s): nothing dispersed, every run %s", s->n_done,
             s->nominal.U, study_verdict_name(nominal_verdict(s)));
  sbuf g = {0};
  sb_printf(&g,
            "%sset terminal @term size 1000,700\nset output 'montecarlo.png.tmp'\n"
            "set title \"%s\"\n"
            "set xlabel '%s [%s]'\nset ylabel '%s [%s]'\nset key outside right\n"
            "set cbrange [0.5:6.5]\nunset colorbox\nset palette defined (1 '%s', 2 '%s', 3 '%s', 4 '%s', 5 '%s', 6 '%s')\n"
            "set palette maxcolors 6\n"
            "plot 'montecarlo.csv' skip 1 using %d:%d:%d with points pointtype 7 pointsize 0.8 palette notitle",
            STUDY_PLOT_SETUP, title, s->axis[0], xu, s->axis[1], yu, study_verdict_colour(1), study_verdict_colour(2),
            study_verdict_colour(3), study_verdict_colour(4), study_verdict_colour(5), study_verdict_colour(6), xc, yc,
            s->n_disp + 3);
  for (int k = 1; k <= STUDY_N_VERDICTS; k++)
    sb_printf(&g, ", keyentry with points pointtype 7 linecolor rgb '%s' title '%s %ld'", study_verdict_colour(k),
              study_verdict_name(k), s->counts[k]);
  sb_printf(&g, "\nunset output\n");
  int rc = study_plot(dir, "montecarlo", &g, err);
  sb_free(&g);
  return rc;
}

static void print_report(const mc_study *s, const study_out *o)
{
  long nd = s->n_done;
  printf("montecarlo: %ld of %ld runs at U = %.6g m/s, seed %llu\n", nd, s->runs, s->nominal.U, (unsigned long long)s->seed);
  for (int k = 0; k < s->n_disp; k++) {
    char t[96];
    dock_dispersion_format(&s->disp[k], t, sizeof t);
    printf("  dispersed %s\n", t);
  }
  if (!dock_dispersions_any(s->disp, s->n_disp))
    printf("  nothing dispersed: every run is the nominal run, %s; there is no probability to estimate\n",
           study_verdict_name(nominal_verdict(s)));
  else
    for (int k = 1; k <= STUDY_N_VERDICTS; k++) {
      double lo, hi;
      dock_wilson(s->counts[k], nd, Z95, &lo, &hi);
      printf("  %-26s %6ld  p = %.4f  95%% CI [%.4f, %.4f]\n", study_verdict_name(k), s->counts[k],
             nd ? (double)s->counts[k] / (double)nd : 0.0, lo, hi);
    }
  for (int k = 0; k < DOCK_N_LIMITS; k++) {
    const dock_limit *l = &s->limits[k];
    if (isinf(l->limit))
      printf("  limit %-10s no limit given\n", l->name);
    else if (s->limit_fails[k] == 0)
      printf("  limit %-10s OK in every run (%s, %.6g %s)\n", l->name, l->quantity, l->limit, l->unit);
    else
      printf("  limit %-10s FAILS in %ld of %ld runs (%s, %.6g %s)\n", l->name, s->limit_fails[k], nd, l->quantity, l->limit,
             l->unit);
  }
  printf("  -> %s/montecarlo.{csv,png,json}\n", o->dir);
  fprintf(stderr, "%s: montecarlo: %ld runs in %.3f s\n", o->prog, s->runs, o->wall_s);
}

static int mc_write(const void *st, const study_out *o, bool stopped, dock_error *err)
{
  (void)stopped; /* the runs not done are left out, and STUDY.json says interrupted */
  const mc_study *s = st;
  if (s->rerun >= 0) return rerun_one(s, o->dir, err);
  int rc = write_rows(s, o->dir, err);
  if (rc == DOCK_OK) rc = write_json(s, o, err);
  if (rc == DOCK_OK) rc = write_plot(s, o->dir, err);
  if (rc == DOCK_OK) print_report(s, o);
  return rc;
}

static void mc_release(void *st)
{
  mc_study *s = st;
  free(s->r);
  free(s->done);
  free(s->order);
}

static const struct option mc_options[] = {{"runs", required_argument, NULL, 0},      {"seed", required_argument, NULL, 0},
                                           {"disperse", required_argument, NULL, 0},  {"rerun", required_argument, NULL, 0},
                                           {"keep-runs", required_argument, NULL, 0}, {"plot-x", required_argument, NULL, 0},
                                           {"plot-y", required_argument, NULL, 0},    {NULL, 0, NULL, 0}};

const dock_study study_montecarlo = {
    "montecarlo",
    "  montecarlo  --runs N (1000) --seed S (1) --disperse NAME=10%|NAME=0.01|NAME=normal:5% (repeatable)\n"
    "              --rerun I (run I again in full: DIR/run_I with its scenario, design, trajectory, summary)\n"
    "              --keep-runs N|worst|all (keep the N worst runs, the 10 worst, or every run in DIR/runs/)\n"
    "              --plot-x NAME --plot-y NAME (the figure's axes: run, a dispersed parameter or an outcome\n"
    "              column such as F_c_peak or stroke_min; default the first two dispersed)\n",
    mc_options,
    sizeof(mc_study),
    mc_defaults,
    mc_parse,
    mc_check,
    mc_run_study,
    mc_write,
    mc_release,
    NULL};
