/* delay: the hardware-in-the-loop question (the paper's references 12-13): what a control delay and
 * the control period do to the docking. For each period of --dt and each delay 0..--max-delay
 * (control_delay_steps), the first-impact latch threshold (dock-design --refine's search) and, in
 * one full run at the study's fixed U, the energy impact 1 leaves in the bodies' motion along the
 * axis, the actuator's work over it, and the energy the delay adds against delay 0 at that period. */
#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_refine.h"
#include "dock_run.h"
#include "study.h"
#include "study_compute.h"
#include "study_output.h"
#include "study_parse.h"

#define DELAY_MAX_DT 16

/* How impact 1 ended: at its contact end, in a capture (the probe held during it), or not at all
 * (no contact, or the model's limit inside it). */
enum { END_NONE = 0, END_CONTACT = 1, END_CAPTURE = 2 };
static const char *const END_NAMES[] = {"none", "contact_end", "capture"};

/* The energy bookkeeping of impact 1, fed by the run's rows and events (dock_run_sink). */
typedef struct impact_energy {
  const dock_plant *pl; /* for dock_plant_energy_x (its configuration only) */
  int state;            /* 0 before impact 1, 1 inside it, 2 after */
  int end;              /* END_* */
  double F_held;        /* [N] the actuator force applied over the current period */
  double d_last;        /* [m] x2 - x1 where the work was last summed */
  double E_in, E_out;   /* [J] x-axis energy at impact 1's onset and end */
  double W;             /* [J] actuator work over impact 1: F_held (x2 - x1) increments, exact for a held force */
} impact_energy;

typedef struct delay_item {
  dock_refine_result r; /* the threshold at this (dt, delay) */
  int verdict, contacts, end;
  double E_in, E_out, W, U_post;
} delay_item;

typedef struct delay_study {
  double dt[DELAY_MAX_DT]; /* [s] --dt: the control periods */
  int n_dt;
  long max_delay;      /* --max-delay N: delays 0..N periods */
  dock_refine_opts ro; /* the threshold search (--tol, --scan) */
  /* results */
  dock_params base;
  double U;        /* [m/s] the velocity of the energy runs (the scenario's, or its plan) */
  long n_delay, n; /* max_delay + 1; n_dt x n_delay items, the delay fastest */
  delay_item *items;
  unsigned char *done;
} delay_study;

static void delay_defaults(void *st)
{
  delay_study *s = st;
  const double dt[] = {0.0005, 0.001, 0.002};
  memcpy(s->dt, dt, sizeof dt);
  s->n_dt = 3;
  s->max_delay = 10;
  dock_refine_opts_defaults(&s->ro);
  s->ro.tol = 1e-6; /* as sensitivity: a one-period delay moves the threshold by ~2e-3 m/s, dt by ~1e-4 */
}

static int delay_parse(void *st, const char *opt, const char *v, dock_error *err)
{
  delay_study *s = st;
  if (strcmp(opt, "dt") == 0) return study_parse_positive_list(opt, v, s->dt, DELAY_MAX_DT, &s->n_dt, err);
  if (strcmp(opt, "max-delay") == 0) {
    if (explore_parse_long(v, 0, 1000, &s->max_delay))
      return dock_fail(err, DOCK_ERR_BAD_PARAM, "--max-delay '%s': expected a whole number of periods from 0 to 1000", v);
    return DOCK_OK;
  }
  return study_parse_search(opt, v, &s->ro, err); /* tol, scan */
}

/* ---- the energy of impact 1 ---- */

static double stroke(const double *x) { return x[DOCK_PX2] - x[DOCK_PX1]; }

static int ie_row(void *user, const dock_row *row)
{
  impact_energy *e = user;
  if (e->state == 1) { /* the period that ended here was held at F_held */
    e->W += e->F_held * (stroke(row->x) - e->d_last);
    e->d_last = stroke(row->x);
  }
  e->F_held = row->F_c_applied;
  return DOCK_OK;
}

static int ie_event(void *user, const dock_plant_event *ev)
{
  impact_energy *e = user;
  if (e->state == 0 && ev->kind == DOCK_PLANT_EV_CONTACT_BEGIN) {
    e->state = 1;
    e->d_last = stroke(ev->x);
    e->E_in = dock_plant_energy_x(e->pl, DOCK_PLANT_PHASE_APART, ev->x); /* p = 0: no contact energy */
  } else if (e->state == 1 && (ev->kind == DOCK_PLANT_EV_CONTACT_END || ev->kind == DOCK_PLANT_EV_CAPTURE)) {
    e->state = 2;
    e->end = ev->kind == DOCK_PLANT_EV_CAPTURE ? END_CAPTURE : END_CONTACT;
    e->W += e->F_held * (stroke(ev->x) - e->d_last);
    /* at a capture the contact spring still holds energy (p >= 0); at a contact end p = 0 (and may
     * be -1e-17, which Hunt-Crossley's p^(n+1) would turn into NaN) */
    e->E_out = dock_plant_energy_x(e->pl, e->end == END_CAPTURE ? DOCK_PLANT_PHASE_CONTACT : DOCK_PLANT_PHASE_APART, ev->x);
  }
  return DOCK_OK;
}

/* The full run of @p p (the study's U) with impact 1's energy; a run the core refuses is RUN_ERROR. */
static int energy_run(const dock_params *p, dock_plant *pl, delay_item *it, dock_error *err)
{
  impact_energy e = {pl, 0, END_NONE, 0, 0, NAN, NAN, 0};
  dock_run_sink sink = {&e, ie_row, ie_event};
  dock_run_result res;
  int rc = dock_run(p, pl, &sink, &res, err);
  it->E_in = it->E_out = it->W = it->U_post = NAN;
  if (rc != DOCK_OK) {
    it->verdict = STUDY_VERDICT_RUN_ERROR;
    return rc == DOCK_ERR_BAD_PARAM ? rc : DOCK_OK;
  }
  it->verdict = (int)res.summary.verdict;
  it->contacts = res.summary.contacts;
  it->end = e.end;
  it->U_post = res.summary.has_u_rel_post ? res.summary.U_rel_post_first : NAN;
  if (e.end != END_NONE) {
    it->E_in = e.E_in;
    it->E_out = e.E_out;
    it->W = e.W;
  }
  return DOCK_OK;
}

/* ---- the study ---- */

static int item_params(const delay_study *s, long i, bool with_U, dock_params *p, dock_error *err)
{
  *p = s->base;
  int rc = dock_params_set_number(p, DOCK_DP_dt_control, s->dt[i / s->n_delay], err);
  if (rc == DOCK_OK) rc = dock_params_set_number(p, DOCK_DP_control_delay_steps, (double)(i % s->n_delay), err);
  if (rc == DOCK_OK && with_U) rc = dock_params_set_number(p, DOCK_DP_U, s->U, err);
  return rc;
}

static int delay_work(void *ctx, long i, void *slot, dock_plant *pl, dock_error *err)
{
  const delay_study *s = ctx;
  delay_item *it = slot;
  dock_params p;
  int rc = item_params(s, i, false, &p, err);
  if (rc == DOCK_OK) rc = dock_refine_first_latch(&p, &s->ro, pl, &it->r, err);
  if (rc == DOCK_OK) rc = item_params(s, i, true, &p, err);
  if (rc == DOCK_OK) rc = energy_run(&p, pl, it, err);
  return rc;
}

/* Every period and the largest delay must be values the scenario takes, before anything runs. */
static int check_grid(const delay_study *s, dock_error *err)
{
  for (int j = 0; j < s->n_dt; j++) {
    dock_params p;
    int rc = item_params(s, (long)j * s->n_delay + s->n_delay - 1, false, &p, err);
    if (rc != DOCK_OK) return rc;
  }
  return DOCK_OK;
}

static int delay_run(void *st, const study_run_env *env, dock_error *err)
{
  delay_study *s = st;
  s->base = *env->scenario;
  s->n_delay = s->max_delay + 1;
  s->n = s->n_dt * s->n_delay;
  bool refined;
  int rc = check_grid(s, err);
  if (rc == DOCK_OK) rc = study_flown_velocity(&s->base, &s->U, &refined, err);
  if (rc != DOCK_OK) return rc;
  s->items = calloc((size_t)s->n, sizeof *s->items);
  s->done = calloc((size_t)s->n, 1);
  if (!s->items || !s->done) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  if (env->phase) env->phase(env->phase_user, "delay");
  rc = dock_parallel_for(s->n, sizeof *s->items, s->items, s->done, delay_work, s, &env->par, err);
  if (env->phase) env->phase(env->phase_user, NULL);
  if (rc != DOCK_OK) return rc;
  return study_count_done(s->done, s->n) < s->n ? DOCK_STOPPED : DOCK_OK;
}

/* ---- the files ---- */

/* [J] What the delay adds to impact 1's energy change against delay 0 at the same period. */
static double energy_added(const delay_study *s, long i)
{
  long i0 = i - i % s->n_delay;
  if (!s->done[i0]) return NAN;
  const delay_item *a = &s->items[i], *z = &s->items[i0];
  return (a->E_out - a->E_in) - (z->E_out - z->E_in);
}

static int write_csv(const delay_study *s, const char *dir, dock_error *err)
{
  sbuf b = {0};
  sb_printf(&b, "dt_control,control_delay_steps,delay_s,U_first_latch,U_below,found,at_U_floor,U,verdict,contacts,"
                "impact1_end,E_in,E_out,dE_impact1,W_actuator,dissipated,E_added,U_rel_post_first\n");
  for (long i = 0; i < s->n; i++) {
    if (!s->done[i]) continue;
    const delay_item *it = &s->items[i];
    double dt = s->dt[i / s->n_delay];
    long d = i % s->n_delay;
    sb_printf(&b, "%.17g,%ld,%.17g", dt, d, (double)d * dt);
    study_csv_num(&b, it->r.found ? it->r.U_first : NAN);
    study_csv_num(&b, it->r.found ? it->r.U_below : NAN);
    sb_printf(&b, ",%d,%d", it->r.found, it->r.at_floor);
    study_csv_num(&b, s->U);
    sb_printf(&b, ",%s,%d,%s", study_verdict_name(it->verdict), it->contacts, END_NAMES[it->end]);
    study_csv_num(&b, it->E_in);
    study_csv_num(&b, it->E_out);
    study_csv_num(&b, it->E_out - it->E_in);
    study_csv_num(&b, it->W);
    study_csv_num(&b, it->W - (it->E_out - it->E_in));
    study_csv_num(&b, energy_added(s, i));
    study_csv_num(&b, it->U_post);
    sb_printf(&b, "\n");
  }
  int rc = study_write_text(dir, "delay.csv", &b, err);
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

static cJSON *json_row(const delay_study *s, long i)
{
  const delay_item *it = &s->items[i];
  cJSON *o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "control_delay_steps", (double)(i % s->n_delay));
  cJSON_AddNumberToObject(o, "delay_s", (double)(i % s->n_delay) * s->dt[i / s->n_delay]);
  add_num(o, "U_first_latch", it->r.found ? it->r.U_first : NAN);
  add_num(o, "U_below", it->r.found ? it->r.U_below : NAN);
  cJSON_AddStringToObject(o, "verdict_at_U", study_verdict_name(it->verdict));
  cJSON_AddStringToObject(o, "impact1_end", END_NAMES[it->end]);
  add_num(o, "E_in", it->E_in);
  add_num(o, "dE_impact1", it->E_out - it->E_in);
  add_num(o, "W_actuator", it->W);
  add_num(o, "E_added", energy_added(s, i));
  return o;
}

static int write_json(const delay_study *s, const study_out *o, dock_error *err)
{
  long nd = study_count_done(s->done, s->n);
  cJSON *root = study_json_base(o, "delay", &s->base, nd < s->n, nd, s->n);
  cJSON_AddNumberToObject(root, "U", s->U);
  cJSON_AddNumberToObject(root, "tol", s->ro.tol);
  cJSON_AddStringToObject(root, "energy",
                          "x-axis energy (bodies, drogue link, contact spring) at impact 1's onset (E_in) and end (its "
                          "contact end, or the capture), dE_impact1 = E_out - E_in; W_actuator the actuator's work over "
                          "impact 1; dissipated = W_actuator - dE_impact1 (contact and link damping); E_added = dE_impact1 "
                          "minus delay 0's at the same period, in one run at U");
  cJSON *per = cJSON_AddArrayToObject(root, "periods");
  for (int j = 0; j < s->n_dt; j++) {
    cJSON *p = cJSON_CreateObject();
    cJSON_AddNumberToObject(p, "dt_control", s->dt[j]);
    cJSON *rows = cJSON_AddArrayToObject(p, "delays");
    for (long d = 0; d < s->n_delay; d++)
      if (s->done[j * s->n_delay + d]) cJSON_AddItemToArray(rows, json_row(s, j * s->n_delay + d));
    cJSON_AddItemToArray(per, p);
  }
  int rc = study_write_json(o->dir, "delay", root, err);
  cJSON_Delete(root);
  return rc;
}

/* delay.png: the threshold, then the energy added, against the delay in ms, one curve per period. */
static void plot_panel(const delay_study *s, sbuf *g, const char *title, const char *ylabel, int col)
{
  sb_printf(g, "set title '%s'\nset xlabel 'control delay [ms]'\nset ylabel '%s'\nplot ", title, ylabel);
  for (int j = 0; j < s->n_dt; j++)
    sb_printf(g,
              "%s'delay.csv' skip 1 using (($1 == %.17g) ? 1000 * $3 : NaN):%d with linespoints linewidth 2 pointtype 7 "
              "title 'dt_control = %g ms'",
              j ? ", " : "", s->dt[j], col, 1000 * s->dt[j]);
  sb_printf(g, "\n");
}

static int write_plot(const delay_study *s, const char *dir, dock_error *err)
{
  sbuf g = {0};
  sb_printf(&g,
            "%sset terminal @term size 1000,900\nset output 'delay.png.tmp'\nset key outside right\n"
            "set multiplot layout 2,1 title 'Control delay and period (energy runs at U = %.6g m/s)'\n",
            STUDY_PLOT_SETUP, s->U);
  plot_panel(s, &g, "lowest velocity that latches at impact 1", "U [m/s]", 4);
  plot_panel(s, &g, "energy the delay adds to impact 1 (against delay 0)", "E_added [J]", 17);
  sb_printf(&g, "unset multiplot\nunset output\n");
  int rc = study_plot(dir, "delay", &g, err);
  sb_free(&g);
  return rc;
}

static void print_report(const delay_study *s, const study_out *o)
{
  printf("delay: the first-impact latch threshold U* and impact 1's energy at U = %.6g m/s, per period and delay\n", s->U);
  printf("  %10s %6s %9s %12s %12s %12s %12s  %s\n", "dt [s]", "delay", "[ms]", "U* [m/s]", "dE_1 [J]", "W_act [J]",
         "E_added [J]", "verdict at U");
  for (long i = 0; i < s->n; i++) {
    if (!s->done[i]) continue;
    const delay_item *it = &s->items[i];
    double dt = s->dt[i / s->n_delay];
    printf("  %10g %6ld %9g %12.7f %12.6g %12.6g %12.6g  %s\n", dt, i % s->n_delay, 1000 * dt * (double)(i % s->n_delay),
           it->r.found ? it->r.U_first : NAN, it->E_out - it->E_in, it->W, energy_added(s, i), study_verdict_name(it->verdict));
  }
  printf("  -> %s/delay.{csv,png,json}\n", o->dir);
  fprintf(stderr, "%s: delay: %ld periods x delays in %.3f s\n", o->prog, s->n, o->wall_s);
}

static int delay_write(const void *st, const study_out *o, bool stopped, dock_error *err)
{
  (void)stopped; /* the rows not done are left out, and STUDY.json says interrupted */
  const delay_study *s = st;
  int rc = write_csv(s, o->dir, err);
  if (rc == DOCK_OK) rc = write_json(s, o, err);
  if (rc == DOCK_OK) rc = write_plot(s, o->dir, err);
  if (rc == DOCK_OK) print_report(s, o);
  return rc;
}

static void delay_release(void *st)
{
  delay_study *s = st;
  free(s->items);
  free(s->done);
}

static const struct option delay_options[] = {{"dt", required_argument, NULL, 0},
                                              {"max-delay", required_argument, NULL, 0},
                                              {"tol", required_argument, NULL, 0},
                                              {"scan", required_argument, NULL, 0},
                                              {NULL, 0, NULL, 0}};
static const char *const delay_outputs[] = {"delay.csv", "delay.json", "delay.png", NULL};

const dock_study study_delay = {
    "delay",
    "  delay       per control period and delay: the first-impact latch threshold and the energy of impact 1\n"
    "              --dt LIST (0.0005,0.001,0.002 s)  --max-delay N (delays 0..N periods, 10)  --tol --scan (as sensitivity)\n",
    delay_options,
    sizeof(delay_study),
    delay_defaults,
    delay_parse,
    NULL,
    delay_run,
    delay_write,
    delay_release,
    delay_outputs};
