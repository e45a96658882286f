/* sensitivity: one parameter at a time, the first-impact latch threshold (the lowest U that latches
 * at impact 1, found by the search of fig4 and dock-design --refine) at the nominal scenario and with
 * the parameter moved down and up by a step, with the change. Each entry is exactly the threshold
 * `dock-design --refine --set NAME=VALUE` finds (with the same --tol). */
#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_refine.h"
#include "study.h"
#include "study_output.h"
#include "study_parse.h"

#define SENS_MAX 16

typedef struct sens_param {
  dock_param_id id;
  bool own_step; /* NAME=STEP given */
  bool relative; /* the step is a fraction of the nominal value */
  double step;   /* [-] fraction, or [unit] absolute */
} sens_param;

typedef struct sens_item {
  bool valid;   /* the moved value is one the scenario accepts */
  double value; /* [unit] the parameter's value in this entry */
  dock_refine_result r;
  char why[sizeof((dock_error *)0)->msg]; /* !valid: the scenario's refusal */
} sens_item;

typedef struct sens_study {
  sens_param par[SENS_MAX];
  int n_par;
  double step;         /* [-] the relative step of a parameter without its own (--step) */
  dock_refine_opts ro; /* the threshold search (--tol, --scan) */
  /* results */
  dock_params base;
  long n; /* 1 + 2 n_par: the nominal, then (down, up) per parameter */
  sens_item *items;
  unsigned char *done;
} sens_study;

/* What a review asks first (issue 15): contact stiffness, restitution, link damping, delay, period. */
static const char *const DEFAULT_PARAMS[] = {"K_i", "e_star", "b_t", "control_delay_steps", "dt_control"};

static void sens_defaults(void *st)
{
  sens_study *s = st;
  s->step = 0.10;
  dock_refine_opts_defaults(&s->ro);
  s->ro.tol = 1e-6; /* finer than --refine's 1e-4: a 10 % step in K_i moves the threshold by ~2e-4 m/s */
}

/* STEP of NAME=STEP: X% (relative) or an amount in the parameter's unit; whole for an integer. */
static int parse_step(const char *name, const char *t, bool is_int, sens_param *p, dock_error *err)
{
  size_t len = strlen(t);
  p->relative = len > 0 && t[len - 1] == '%';
  char *end;
  double x = strtod(t, &end);
  bool ok = len > 0 && end == t + len - (p->relative ? 1 : 0) && isfinite(x) && x >= 0;
  if (ok && is_int && !p->relative) ok = x == floor(x);
  if (!ok)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--vary %s=%s: expected a step such as 10%% or an amount >= 0 in %s's unit%s", name,
                     t, name, is_int ? " (a whole number: it is an integer)" : "");
  p->own_step = true;
  p->step = p->relative ? x / 100.0 : x;
  return DOCK_OK;
}

/* --vary NAME or NAME=STEP. */
static int parse_vary(sens_study *s, const char *v, dock_error *err)
{
  char name[48];
  const char *eq = strchr(v, '=');
  size_t n = eq ? (size_t)(eq - v) : strlen(v);
  if (n == 0 || n >= sizeof name) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--vary '%s': expected NAME or NAME=STEP", v);
  memcpy(name, v, n);
  name[n] = '\0';
  dock_param_id id = dock_param_find(name);
  if (id == DOCK_DP_COUNT) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--vary: unknown parameter '%s'", name);
  const dock_param_info *in = dock_param_info_of(id);
  if (in->kind == DOCK_PARAM_ENUM)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--vary %s: a choice, not a number: it has no step", name);
  if (id == DOCK_DP_U) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--vary U: U is what the threshold is; it cannot be varied");
  if (s->n_par == SENS_MAX) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--vary: at most %d parameters (%s)", SENS_MAX, v);
  for (int k = 0; k < s->n_par; k++)
    if (s->par[k].id == id) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--vary %s: given twice", name);
  sens_param *p = &s->par[s->n_par];
  memset(p, 0, sizeof *p);
  p->id = id;
  if (eq != NULL && parse_step(name, eq + 1, in->kind == DOCK_PARAM_INT, p, err) != DOCK_OK) return DOCK_ERR_BAD_PARAM;
  s->n_par++;
  return DOCK_OK;
}

static int sens_parse(void *st, const char *opt, const char *v, dock_error *err)
{
  sens_study *s = st;
  if (strcmp(opt, "vary") == 0) return parse_vary(s, v, err);
  if (strcmp(opt, "step") == 0) return study_parse_percent(opt, v, &s->step, err);
  return study_parse_search(opt, v, &s->ro, err); /* tol, scan */
}

#define N_DEFAULT_PARAMS ((int)(sizeof DEFAULT_PARAMS / sizeof DEFAULT_PARAMS[0]))

static int sens_check(void *st, dock_error *err)
{
  (void)err;
  sens_study *s = st;
  if (s->n_par == 0) /* no --vary: the default list, each with --step */
    for (int k = 0; k < N_DEFAULT_PARAMS; k++)
      s->par[s->n_par++] = (sens_param){dock_param_find(DEFAULT_PARAMS[k]), false, false, 0};
  return DOCK_OK;
}

/* [unit] The value of parameter @p p in direction @p dir (-1, 0, +1) from the nominal @p v0. An
 * integer (the delay) moves by its relative step rounded up to a whole number, at least 1 (the
 * next integer) unless the step is 0; an absolute step is its own. */
static double moved(const sens_study *s, const sens_param *p, double v0, int dir)
{
  bool is_int = dock_param_info_of(p->id)->kind == DOCK_PARAM_INT;
  double step = p->own_step ? p->step : s->step;
  bool relative = !p->own_step || p->relative;
  if (!relative) return v0 + dir * step;
  if (!is_int) return v0 * (1.0 + dir * step);
  double k = step > 0 ? fmax(1.0, ceil(step * fabs(v0) - 1e-9)) : 0.0;
  return v0 + dir * k;
}

/* Item i: 0 the nominal; 1 + 2k and 2 + 2k parameter k down and up. */
static int sens_work(void *ctx, long i, void *slot, dock_plant *pl, dock_error *err)
{
  const sens_study *s = ctx;
  sens_item *it = slot;
  dock_params p = s->base;
  it->valid = true;
  it->value = NAN; /* the nominal entry moves no parameter */
  if (i > 0) {
    const sens_param *sp = &s->par[(i - 1) / 2];
    it->value = moved(s, sp, dock_params_get(&s->base, sp->id), (i - 1) % 2 ? 1 : -1);
    dock_error e;
    if (dock_params_set_number(&p, sp->id, it->value, &e) != DOCK_OK) { /* outside its range: no entry, and why */
      it->valid = false;
      const char *m = strncmp(e.msg, "explore: ", 9) == 0 ? e.msg + 9 : e.msg; /* set_number's prefix */
      snprintf(it->why, sizeof it->why, "%s", m);
      return DOCK_OK;
    }
  }
  return dock_refine_first_latch(&p, &s->ro, pl, &it->r, err);
}

/* A parameter the scenario cannot take at its own nominal value (K_i when t_imp is given) is bad input. */
static int check_params(const sens_study *s, dock_error *err)
{
  for (int k = 0; k < s->n_par; k++) {
    dock_params p = s->base;
    dock_error e;
    if (dock_params_set_number(&p, s->par[k].id, dock_params_get(&s->base, s->par[k].id), &e) != DOCK_OK)
      return dock_fail(err, DOCK_ERR_BAD_PARAM, "--vary %s: %s", dock_param_info_of(s->par[k].id)->name, e.msg);
  }
  return DOCK_OK;
}

static int sens_run(void *st, const study_run_env *env, dock_error *err)
{
  sens_study *s = st;
  s->base = *env->scenario;
  int rc = check_params(s, err);
  if (rc != DOCK_OK) return rc;
  s->n = 1 + 2L * s->n_par;
  s->items = calloc((size_t)s->n, sizeof *s->items);
  s->done = calloc((size_t)s->n, 1);
  if (!s->items || !s->done) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  if (env->phase) env->phase(env->phase_user, "sensitivity");
  rc = dock_parallel_for(s->n, sizeof *s->items, s->items, s->done, sens_work, s, &env->par, err);
  if (env->phase) env->phase(env->phase_user, NULL);
  if (rc != DOCK_OK) return rc;
  return study_count_done(s->done, s->n) < s->n ? DOCK_STOPPED : DOCK_OK;
}

/* What one entry says against the nominal: the change of the threshold, the parameter's relative
 * move, the elasticity (relative change over relative move) and whether the change is larger than
 * the search's resolution (two brackets of width tol: a smaller change is not resolved). */
typedef struct sens_delta {
  double change, rel_move, elasticity;
  bool resolved, moved;
} sens_delta;

static sens_delta delta_of(const sens_study *s, const sens_item *nom, const sens_item *it, double v0)
{
  sens_delta d = {NAN, NAN, NAN, false, it->value != v0};
  if (!it->valid || !it->r.found || !nom->r.found) return d;
  d.change = it->r.U_first - nom->r.U_first;
  d.rel_move = v0 != 0 ? (it->value - v0) / v0 : NAN;
  if (d.rel_move != 0 && isfinite(d.rel_move)) d.elasticity = d.change / nom->r.U_first / d.rel_move;
  d.resolved = fabs(d.change) > s->ro.tol;
  return d;
}

static const char *LEVEL[] = {"down", "up"};

/* Why an entry has no number, or says nothing ("" when it does). */
static const char *note_of(const sens_item *it, const sens_delta *d)
{
  if (!it->valid) return "outside the parameter's valid range";
  if (!it->r.found) return "no first-impact latch in the scan";
  if (!d->moved) return "not moved: a step of 0 or a relative step of a nominal 0 (give --vary NAME=AMOUNT)";
  return "";
}

static void csv_row(sbuf *b, const char *name, const char *unit, const char *level, const sens_item *it, const sens_delta *d)
{
  sb_printf(b, "%s,%s,%s", name, unit, level);
  study_csv_num(b, it->value);
  study_csv_num(b, it->valid && it->r.found ? it->r.U_first : NAN);
  study_csv_num(b, it->valid && it->r.found ? it->r.U_below : NAN);
  study_csv_num(b, d->change);
  study_csv_num(b, d->rel_move);
  study_csv_num(b, d->elasticity);
  sb_printf(b, ",%d,%d,%d,%s\n", it->valid && it->r.found, it->valid && it->r.at_floor, d->resolved,
            isnan(it->value) ? "" : note_of(it, d));
}

static int write_csv(const sens_study *s, const char *dir, dock_error *err)
{
  sbuf b = {0};
  const sens_item *nom = &s->items[0];
  sens_delta none = {0, NAN, NAN, false, false};
  sb_printf(&b,
            "parameter,unit,level,value,U_first_latch,U_below,change,relative_move,elasticity,found,at_U_floor,resolved,note\n");
  if (s->done[0]) csv_row(&b, "nominal", "-", "nominal", nom, &none);
  for (int k = 0; k < s->n_par; k++) {
    const dock_param_info *in = dock_param_info_of(s->par[k].id);
    for (int l = 0; l < 2; l++) {
      long i = 1 + 2L * k + l;
      if (!s->done[i]) continue;
      sens_delta d = delta_of(s, nom, &s->items[i], dock_params_get(&s->base, s->par[k].id));
      csv_row(&b, in->name, in->unit, LEVEL[l], &s->items[i], &d);
    }
  }
  int rc = study_write_text(dir, "sensitivity.csv", &b, err);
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

static void add_entry(cJSON *o, const char *key, const sens_study *s, long i, double v0)
{
  const sens_item *it = &s->items[i];
  sens_delta d = delta_of(s, &s->items[0], it, v0);
  cJSON *e = cJSON_AddObjectToObject(o, key);
  add_num(e, "value", it->value);
  cJSON_AddBoolToObject(e, "valid", it->valid);
  if (!it->valid) cJSON_AddStringToObject(e, "why", it->why);
  add_num(e, "U_first_latch", it->valid && it->r.found ? it->r.U_first : NAN);
  add_num(e, "U_below", it->valid && it->r.found ? it->r.U_below : NAN);
  add_num(e, "change", d.change);
  add_num(e, "elasticity", d.elasticity);
  cJSON_AddBoolToObject(e, "resolved", d.resolved);
  if (it->valid && *note_of(it, &d)) cJSON_AddStringToObject(e, "note", note_of(it, &d));
}

static int write_json(const sens_study *s, const study_out *o, dock_error *err)
{
  long nd = study_count_done(s->done, s->n);
  cJSON *root = study_json_base(o, "sensitivity", &s->base, nd < s->n, nd, s->n);
  cJSON_AddStringToObject(root, "threshold",
                          "the lowest U that latches at impact 1: dock-design --refine's search (scan, then bisection to tol)");
  cJSON_AddNumberToObject(root, "step", s->step);
  cJSON_AddNumberToObject(root, "tol", s->ro.tol);
  cJSON *nom = cJSON_AddObjectToObject(root, "nominal");
  add_num(nom, "U_first_latch", s->done[0] && s->items[0].r.found ? s->items[0].r.U_first : NAN);
  add_num(nom, "U_below", s->done[0] && s->items[0].r.found ? s->items[0].r.U_below : NAN);
  cJSON *rows = cJSON_AddArrayToObject(root, "parameters");
  for (int k = 0; k < s->n_par; k++) {
    const dock_param_info *in = dock_param_info_of(s->par[k].id);
    double v0 = dock_params_get(&s->base, s->par[k].id);
    cJSON *r = cJSON_CreateObject();
    cJSON_AddStringToObject(r, "name", in->name);
    cJSON_AddStringToObject(r, "unit", in->unit);
    add_num(r, "nominal", v0);
    for (int l = 0; l < 2; l++)
      if (s->done[1 + 2L * k + l] && s->done[0]) add_entry(r, LEVEL[l], s, 1 + 2L * k + l, v0);
    cJSON_AddItemToArray(rows, r);
  }
  int rc = study_write_json(o->dir, "sensitivity", root, err);
  cJSON_Delete(root);
  return rc;
}

/* sensitivity.png: the change of the threshold per parameter, a bar down and a bar up. */
static int write_plot(const sens_study *s, const char *dir, dock_error *err)
{
  sbuf g = {0};
  sb_printf(&g,
            "%sset terminal @term size 1000,600\nset output 'sensitivity.png.tmp'\n"
            "set title 'First-impact latch threshold, one parameter at a time (nominal %.6g m/s)'\n"
            "set xlabel 'parameter moved down and up [-]'\nset ylabel 'change of the threshold [m/s]'\n"
            "set style fill solid 0.8\nset boxwidth 0.35\nset key outside right\nset xrange [-0.6:%d.6]\nset xtics (",
            STUDY_PLOT_SETUP, s->items[0].r.U_first, s->n_par - 1);
  for (int k = 0; k < s->n_par; k++) sb_printf(&g, "%s'%s' %d", k ? ", " : "", dock_param_info_of(s->par[k].id)->name, k);
  sb_printf(&g, ")\nplot 'sensitivity.csv' skip 2 using ((strcol(3) eq 'down') ? int($0 / 2) - 0.18 : NaN):7 with boxes "
                "linecolor rgb '#1f77b4' title 'down', "
                "'sensitivity.csv' skip 2 using ((strcol(3) eq 'up') ? int($0 / 2) + 0.18 : NaN):7 with boxes "
                "linecolor rgb '#d62728' title 'up', 0 with lines linecolor rgb 'black' notitle\nunset output\n");
  int rc = study_plot(dir, "sensitivity", &g, err);
  sb_free(&g);
  return rc;
}

static void print_entry(const sens_study *s, const dock_param_info *in, int l, long i, double v0)
{
  const sens_item *it = &s->items[i];
  sens_delta d = delta_of(s, &s->items[0], it, v0);
  if (!it->valid)
    printf("  %-20s %-4s %-14.8g  -- %s\n", in->name, LEVEL[l], it->value, it->why);
  else if (!it->r.found)
    printf("  %-20s %-4s %-14.8g  -- no first-impact latch in the scan\n", in->name, LEVEL[l], it->value);
  else if (*note_of(it, &d))
    printf("  %-20s %-4s %-14.8g  -- %s\n", in->name, LEVEL[l], it->value, note_of(it, &d));
  else
    printf("  %-20s %-4s %-14.8g  U* = %.7f m/s  change %+.7f m/s%s\n", in->name, LEVEL[l], it->value, it->r.U_first, d.change,
           d.resolved ? "" : " (within the search's tolerance)");
}

static void print_report(const sens_study *s, const study_out *o)
{
  const sens_item *nom = &s->items[0];
  printf("sensitivity: the first-impact latch threshold U*, one parameter at a time (step %g %%, tolerance %g m/s)\n",
         100 * s->step, s->ro.tol);
  if (nom->r.found)
    printf("  nominal U* = %.7f m/s (%.7f does not latch at impact 1)\n", nom->r.U_first, nom->r.U_below);
  else
    printf("  nominal: no first-impact latch in the scan: there is no threshold to move\n");
  for (int k = 0; k < s->n_par; k++) {
    const dock_param_info *in = dock_param_info_of(s->par[k].id);
    for (int l = 0; l < 2; l++)
      if (s->done[1 + 2L * k + l]) print_entry(s, in, l, 1 + 2L * k + l, dock_params_get(&s->base, s->par[k].id));
  }
  printf("  -> %s/sensitivity.{csv,png,json}\n", o->dir);
  fprintf(stderr, "%s: sensitivity: %ld threshold searches in %.3f s\n", o->prog, s->n, o->wall_s);
}

static int sens_write(const void *st, const study_out *o, bool stopped, dock_error *err)
{
  (void)stopped; /* the entries not done are left out, and STUDY.json says interrupted */
  const sens_study *s = st;
  int rc = write_csv(s, o->dir, err);
  if (rc == DOCK_OK) rc = write_json(s, o, err);
  if (rc == DOCK_OK && s->done[0]) rc = write_plot(s, o->dir, err);
  if (rc == DOCK_OK) print_report(s, o);
  return rc;
}

static void sens_release(void *st)
{
  sens_study *s = st;
  free(s->items);
  free(s->done);
}

static const struct option sens_options[] = {{"vary", required_argument, NULL, 0},
                                             {"step", required_argument, NULL, 0},
                                             {"tol", required_argument, NULL, 0},
                                             {"scan", required_argument, NULL, 0},
                                             {NULL, 0, NULL, 0}};
static const char *const sens_outputs[] = {"sensitivity.csv", "sensitivity.json", "sensitivity.png", NULL};

const dock_study study_sensitivity = {
    "sensitivity",
    "  sensitivity the first-impact latch threshold, one parameter at a time, down and up\n"
    "              --vary NAME[=STEP] (repeatable; default K_i, e_star, b_t, control_delay_steps, dt_control)\n"
    "              --step X% (10%; an integer by at least 1)  --tol DU (1e-6 m/s)  --scan LO:HI:N (0.1:4:40)\n",
    sens_options,
    sizeof(sens_study),
    sens_defaults,
    sens_parse,
    sens_check,
    sens_run,
    sens_write,
    sens_release,
    sens_outputs};
