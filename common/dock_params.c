/* The parameter table and everything that reads it. */
#include "dock_params.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

static const char *const contact_choices[] = {"kv", "hc", NULL};
static const char *const approach_choices[] = {"coast", "guided", NULL};
static const char *const plan_choices[] = {"eq28", "refine", NULL};
static const char *const load_cell_choices[] = {"none", "ideal", NULL};

typedef struct row {
  dock_param_info info;
  size_t offset;
} row;

#define INF HUGE_VAL
#define R(name, sec, unit, lo, lo_open, hi, hi_open, def, desc) \
  [DOCK_DP_##name] = {{#name, sec, DOCK_PARAM_REAL, unit, lo, hi, lo_open, hi_open, NULL, def, desc}, offsetof(dock_params, name)}
#define I(name, sec, lo, hi, def, desc) \
  [DOCK_DP_##name] = {{#name, sec, DOCK_PARAM_INT, "-", lo, hi, false, false, NULL, def, desc}, offsetof(dock_params, name)}
#define E(name, sec, choices, def, desc) \
  [DOCK_DP_##name] = {{#name, sec, DOCK_PARAM_ENUM, "-", 0, 0, false, false, choices, def, desc}, offsetof(dock_params, name)}

/* Ranges are physical validity, not design advice: a mass must be positive, an angle must
 * leave tan(theta) finite and positive, e* = 0 would make B_i infinite. */
static const row table[DOCK_DP_COUNT] = {
    R(m1, "chaser", "kg", 0, true, INF, true, "1500", "Chaser base mass (bus and lumped arm links)"),
    R(m2, "chaser", "kg", 0, true, INF, true, "40", "probe mass"),
    R(L0, "chaser", "m", 0, true, INF, true, "0.5", "probe rest offset x2 - x1"),
    R(x2_0, "chaser", "m", -INF, true, INF, true, "-0.3", "initial probe tip position (coast approach)"),
    R(x1_0, "chaser", "m", -INF, true, INF, true, "x2_0 - L0 (every spring at rest)",
      "initial base position (coast approach); the paper's literal reading d = x2 - x1, x1(0) = 0 is x1_0 = -L0 (-0.5 for case F)"),
    R(stroke_max, "chaser", "m", 0, true, INF, true, "none (no limit)",
      "user limit on the arm's travel from its rest, abs(x2 - x1 - L0), either way; checked OK or FAILS on each run"),
    R(m3, "target", "kg", 0, true, INF, true, "20", "drogue (with latch) mass"),
    R(m4, "target", "kg", 0, true, INF, true, "2000", "Target base mass"),
    R(k_t, "target", "N/m", 0, true, INF, true, "360", "drogue-base link stiffness"),
    R(b_t, "target", "N s/m", 0, false, INF, true, "0", "drogue-base link damping"),
    R(l_t, "target", "m", 0, true, INF, true, "0.5", "drogue-base link free length x4 - x3"),
    R(k_ty, "target", "N/m", 0, true, INF, true, "100", "latch pawl spring"),
    R(b_ty, "target", "N s/m", 0, false, INF, true, "0", "latch pawl damping"),
    R(r2y, "target", "m", 0, true, INF, true, "0.3", "pawl travel to open (pawl rests at y3 = -r2y)"),
    R(r3x, "target", "m", 0, true, INF, true, "0.1", "penetration where the model stops being valid (eq. 12)"),
    R(theta_deg, "target", "deg", 0, true, 90, true, "45", "drogue cone angle, F_iy = F_ix tan(theta)"),
    R(x3_0, "target", "m", -INF, true, INF, true, "0.3", "initial latch point A position (coast approach)"),
    E(contact, "contact", contact_choices, "kv", "contact model: kv (Kelvin-Voigt) or hc (Hunt-Crossley)"),
    R(K_i, "contact", "N/m", 0, true, INF, true, "1e4", "contact stiffness (N/m^n for hc); or give t_imp"),
    R(t_imp, "contact", "s", 0, true, INF, true, "from K_i (eq. 10)", "impact duration, sets K_i = mu_i pi^2 / t_imp^2"),
    R(e_star, "contact", "-", 0, true, 1, false, "1", "coefficient of restitution"),
    R(hc_exponent, "contact", "-", 1, false, 3, false, "1.5", "Hunt-Crossley exponent n"),
    R(m_f, "impedance", "kg", 0, true, INF, true, "m2", "impedance mass"),
    R(k_f, "impedance", "N/m", 0, true, INF, true, "513.3", "impedance stiffness"),
    R(b_f, "impedance", "N s/m", 0, false, INF, true, "2 sqrt(m_f k_f) (eq. 29)", "impedance damping"),
    R(dt_control, "impedance", "s", 0, true, 1, false, "1e-3", "control period (zero-order hold)"),
    I(control_delay_steps, "impedance", 0, 1000, "0", "command applied this many periods late"),
    R(F_c_max, "impedance", "N", 0, true, 1e9, false, "10000",
      "actuator force limit on abs(F_c) (always finite: the plant refuses any command beyond it); the law saturates there, and a run that reaches it FAILS the limit"),
    E(load_cell, "impedance", load_cell_choices, "none",
      "probe load cell: none (the law has no force term, so m_f must be m2) or ideal (its reading feeds eq. 5)"),
    R(load_cell_bias, "impedance", "N", -INF, true, INF, true, "0",
      "load cell bias, added to the true contact force it measures"),
    E(approach, "approach", approach_choices, "coast", "coast (start at U) or guided (GNC thrusts from standoff)"),
    E(plan, "approach", plan_choices, "eq28",
      "U when not given: eq28 (U_margin x eq. 28) or refine (U_margin x the simulated lowest first-impact latch)"),
    R(U, "approach", "m/s", 0, true, 100, false, "the planner's U_cmd", "approach velocity"),
    R(U_max, "approach", "m/s", 0, true, INF, true, "none (no limit)",
      "user limit on the approach velocity U (given or planned); checked OK or FAILS"),
    R(U_margin, "approach", "-", 1, false, 10, false, "1.1", "U_cmd = max(U_min, U_min_anchored) * U_margin"),
    R(e_I_wanted, "approach", "-", 0, true, 1, true, "0.02", "wanted e_I for the probe-mass design (inverse eq. 23)"),
    R(standoff, "approach", "m", 0, true, INF, true, "1.5", "guided: initial gap x3 - x2"),
    R(thrust_max, "approach", "N", 0, true, 1e9, false, "300",
      "guided: thrust limit on body 1 (the plant refuses any command beyond it)"),
    R(thrust_cutoff, "approach", "m", 0, false, INF, true, "0.05", "guided: gap x3 - x2 at which thrust is cut"),
    R(v_gain, "approach", "1/s", 0, true, 1000, false, "2", "guided: velocity loop bandwidth"),
    R(T, "run", "s", 0, true, 1e6, false, "20", "end time"),
    R(settle_time, "run", "s", 0, false, 1e6, false, "3", "time kept after capture"),
};

const dock_param_info *dock_param_info_of(dock_param_id id) { return (id >= 0 && id < DOCK_DP_COUNT) ? &table[id].info : NULL; }

dock_param_id dock_param_find(const char *name)
{
  for (int i = 0; i < DOCK_DP_COUNT; i++)
    if (strcmp(table[i].info.name, name) == 0) return (dock_param_id)i;
  return DOCK_DP_COUNT;
}

static double *real_field(dock_params *p, dock_param_id id) { return (double *)(void *)((char *)p + table[id].offset); }
static int *int_field(dock_params *p, dock_param_id id) { return (int *)(void *)((char *)p + table[id].offset); }

void dock_params_defaults(dock_params *p)
{
  memset(p, 0, sizeof *p);
  p->m1 = 1500;
  p->m2 = 40;
  p->L0 = 0.5;
  p->x2_0 = -0.3;
  p->x1_0 = NAN;
  p->stroke_max = INF;
  p->m3 = 20;
  p->m4 = 2000;
  p->k_t = 360;
  p->b_t = 0;
  p->l_t = 0.5;
  p->k_ty = 100;
  p->b_ty = 0;
  p->r2y = 0.3;
  p->r3x = 0.1;
  p->theta_deg = 45;
  p->x3_0 = 0.3;
  p->contact = DOCK_CONTACT_KV;
  p->K_i = 1e4;
  p->t_imp = NAN;
  p->e_star = 1;
  p->hc_exponent = 1.5;
  p->m_f = NAN;
  p->k_f = 513.3;
  p->b_f = NAN;
  p->dt_control = 1e-3;
  p->control_delay_steps = 0;
  p->F_c_max = 1e4;
  p->load_cell = DOCK_LOAD_CELL_NONE;
  p->load_cell_bias = 0;
  p->approach = DOCK_APPROACH_COAST;
  p->plan = DOCK_PLAN_EQ28;
  p->U = NAN;
  p->U_max = INF;
  p->U_margin = 1.1;
  p->e_I_wanted = 0.02;
  p->standoff = 1.5;
  p->thrust_max = 300;
  p->thrust_cutoff = 0.05;
  p->v_gain = 2;
  p->T = 20;
  p->settle_time = 3;
}

static void range_text(const dock_param_info *in, char *buf, size_t len)
{
  char lo[32], hi[32];
  if (isinf(in->min))
    snprintf(lo, sizeof lo, "-inf");
  else
    snprintf(lo, sizeof lo, "%g", in->min);
  if (isinf(in->max))
    snprintf(hi, sizeof hi, "inf");
  else
    snprintf(hi, sizeof hi, "%g", in->max);
  snprintf(buf, len, "%c%s, %s%c", in->min_open ? '(' : '[', lo, hi, in->max_open ? ')' : ']');
}

static bool in_range(const dock_param_info *in, double v)
{
  if (in->min_open ? !(v > in->min) : !(v >= in->min)) return false;
  if (in->max_open ? !(v < in->max) : !(v <= in->max)) return false;
  return true;
}

int dock_params_set_text(dock_params *p, const char *name, const char *value, const char *where, dock_error *err)
{
  dock_param_id id = dock_param_find(name);
  if (id == DOCK_DP_COUNT)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "%s: unknown parameter '%s' (see --help-params)", where, name);
  const dock_param_info *in = &table[id].info;
  char range[80];
  range_text(in, range, sizeof range);
  if (in->kind == DOCK_PARAM_ENUM) {
    for (int c = 0; in->choices[c] != NULL; c++) {
      if (strcmp(in->choices[c], value) == 0) {
        *int_field(p, id) = c;
        p->given[id] = true;
        p->finalized = false;
        return DOCK_OK;
      }
    }
    char list[80] = "";
    for (int c = 0; in->choices[c] != NULL; c++) {
      strncat(list, c ? ", " : "", sizeof list - strlen(list) - 1);
      strncat(list, in->choices[c], sizeof list - strlen(list) - 1);
    }
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "%s: %s = '%s': must be one of %s", where, name, value, list);
  }
  char *end = NULL;
  errno = 0;
  double v = strtod(value, &end);
  if (end == value || *end != '\0' || errno == ERANGE)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "%s: %s = '%s': not a number [%s]", where, name, value, in->unit);
  if (!isfinite(v))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "%s: %s = '%s': must be a finite number [%s]", where, name, value, in->unit);
  if (!in_range(in, v))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "%s: %s = %s: out of range %s [%s]", where, name, value, range, in->unit);
  if (in->kind == DOCK_PARAM_INT) {
    if (v != floor(v)) return dock_fail(err, DOCK_ERR_BAD_PARAM, "%s: %s = %s: must be an integer", where, name, value);
    *int_field(p, id) = (int)v;
  } else {
    *real_field(p, id) = v;
  }
  p->given[id] = true;
  p->finalized = false;
  return DOCK_OK;
}

int dock_params_set_assignment(dock_params *p, const char *assignment, dock_error *err)
{
  const char *eq = strchr(assignment, '=');
  if (eq == NULL || eq == assignment) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--set: '%s': expected NAME=VALUE", assignment);
  char name[64];
  size_t n = (size_t)(eq - assignment);
  if (n >= sizeof name) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--set: '%s': name too long", assignment);
  memcpy(name, assignment, n);
  name[n] = '\0';
  return dock_params_set_text(p, name, eq + 1, "--set", err);
}

double dock_mu_i(const dock_params *p) { return p->m2 * p->m3 / (p->m2 + p->m3); }
double dock_mu_c(const dock_params *p) { return p->m1 * p->m2 / (p->m1 + p->m2); }

double dock_contact_damping(const dock_params *p)
{
  /* Damping ratio that gives restitution e* for a linear oscillator's half cycle. */
  double le = log(p->e_star);
  double zeta = -le / sqrt(M_PI * M_PI + le * le);
  return 2.0 * zeta * sqrt(p->K_i * dock_mu_i(p));
}

int dock_params_finalize(dock_params *p, dock_error *err)
{
  if (p->given[DOCK_DP_K_i] && p->given[DOCK_DP_t_imp])
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "K_i and t_imp both given: give one (t_imp sets K_i by eq. 10)");
  if (!(p->x3_0 > p->x2_0))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "x3_0 = %g must be greater than x2_0 = %g (the probe starts short of the latch)",
                     p->x3_0, p->x2_0);
  if (p->approach == DOCK_APPROACH_GUIDED && !(p->standoff > p->thrust_cutoff))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "standoff = %g must be greater than thrust_cutoff = %g", p->standoff,
                     p->thrust_cutoff);
  double mu_i = dock_mu_i(p);
  if (p->given[DOCK_DP_t_imp])
    p->K_i = mu_i * M_PI * M_PI / (p->t_imp * p->t_imp);
  else
    p->t_imp = M_PI * sqrt(mu_i / p->K_i);
  if (!p->given[DOCK_DP_x1_0]) p->x1_0 = p->x2_0 - p->L0;
  if (!p->given[DOCK_DP_m_f]) p->m_f = p->m2;
  if (!p->given[DOCK_DP_b_f]) p->b_f = 2.0 * sqrt(p->m_f * p->k_f);
  if (!isfinite(p->K_i) || !(p->K_i > 0))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "t_imp = %g gives a contact stiffness K_i that is not finite", p->t_imp);
  p->finalized = true;
  return DOCK_OK;
}

double dock_params_get(const dock_params *p, dock_param_id id)
{
  if (table[id].info.kind == DOCK_PARAM_REAL) return *real_field((dock_params *)p, id);
  return (double)*int_field((dock_params *)p, id);
}

void dock_params_format(const dock_params *p, dock_param_id id, char *buf, size_t len)
{
  const dock_param_info *in = &table[id].info;
  if (in->kind == DOCK_PARAM_ENUM)
    snprintf(buf, len, "%s", in->choices[*int_field((dock_params *)p, id)]);
  else if (in->kind == DOCK_PARAM_INT)
    snprintf(buf, len, "%d", *int_field((dock_params *)p, id));
  else
    snprintf(buf, len, "%.17g", *real_field((dock_params *)p, id));
}

void dock_params_write_markdown(FILE *out)
{
  fprintf(out, "| name | section | unit | default | valid | description |\n|---|---|---|---|---|---|\n");
  for (int i = 0; i < DOCK_DP_COUNT; i++) {
    const dock_param_info *in = &table[i].info;
    char valid[128] = "";
    if (in->kind == DOCK_PARAM_ENUM) {
      for (int c = 0; in->choices[c] != NULL; c++) {
        strncat(valid, c ? ", " : "", sizeof valid - strlen(valid) - 1);
        strncat(valid, in->choices[c], sizeof valid - strlen(valid) - 1);
      }
    } else {
      range_text(in, valid, sizeof valid);
    }
    fprintf(out, "| `%s` | %s | %s | %s | %s | %s |\n", in->name, in->section, in->unit, in->default_text, valid,
            in->description);
  }
}

int64_t dock_params_last_sample(const dock_params *p)
{
  int64_t n = llround(p->T / p->dt_control);
  while (n > 0 && (double)n * p->dt_control > p->T * (1.0 + 1e-12)) n--;
  return n;
}

void dock_impedance_gains(const dock_params *p, double *k_p, double *k_d)
{
  double mu_c = dock_mu_c(p);
  *k_p = p->k_f * mu_c / p->m_f;
  *k_d = p->b_f * mu_c / p->m_f;
}

int dock_params_set_number(dock_params *p, dock_param_id id, double v, dock_error *err)
{
  char buf[40];
  snprintf(buf, sizeof buf, "%.17g", v);
  int rc = dock_params_set_text(p, dock_param_info_of(id)->name, buf, "explore", err);
  if (rc != DOCK_OK) return rc;
  return dock_params_finalize(p, err);
}
