/* dock-design's report: the table or the JSON object (dock_design_report.h). */
#include "dock_design_report.h"

#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_output.h"

/* Why no probe mass gives e_I_wanted (the library's message names the peak e_I). */
static const char *m2_reason(const dock_params *prm, dock_error *e)
{
  double m2;
  if (dock_design_m2_for_e_I(prm->m1, prm->m3, prm->m4, prm->e_I_wanted, &m2, e) == DOCK_OK)
    snprintf(e->msg, sizeof e->msg, "m2 = %g kg", m2);
  return e->msg;
}

/* A number, or null when it is not finite (NaN: none; inf: no limit), as every JSON of the project. */
static bool add_number(cJSON *obj, const char *key, double v)
{
  cJSON *item = isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
  if (item == NULL) return false;
  if (!cJSON_AddItemToObject(obj, key, item)) {
    cJSON_Delete(item);
    return false;
  }
  return true;
}

static int add_refine_json(cJSON *root, const refine_report *rr)
{
  cJSON *o = cJSON_AddObjectToObject(root, "refined");
  if (o == NULL) return -1;
  const dock_refine_result *r = &rr->r;
  bool ok = cJSON_AddStringToObject(o, "method", rr->robust ? "robust" : "refine") != NULL &&
            cJSON_AddBoolToObject(o, "found", r->found) != NULL &&
            cJSON_AddBoolToObject(o, "at_scan_floor", r->at_floor) != NULL && add_number(o, "U_first_latch", r->U_first) &&
            add_number(o, "U_below", r->U_below) && add_number(o, "U_cmd", r->U_cmd) &&
            add_number(o, "U_min_required", r->U_req) && add_number(o, "simulations", (double)r->runs) &&
            add_number(o, "failed_runs", (double)r->errors);
  if (ok && rr->robust) {
    bool any = dock_dispersions_any(rr->disp, rr->o.n_disp);
    ok = add_number(o, "P_wanted", rr->o.P) && add_number(o, "P_at_U_first", r->P_first) &&
         add_number(o, "P_at_U_below", r->P_below) && add_number(o, "runs_per_velocity", (double)rr->o.runs) &&
         add_number(o, "seed", (double)rr->o.seed) && add_number(o, "draws_seed", (double)dock_robust_draws_seed(rr->o.seed)) &&
         cJSON_AddBoolToObject(o, "dispersed", any) != NULL;
    cJSON *a = ok ? cJSON_AddArrayToObject(o, "dispersions") : NULL;
    ok = a != NULL;
    for (int i = 0; ok && i < rr->o.n_disp; i++) {
      char t[96];
      dock_dispersion_format(&rr->disp[i], t, sizeof t);
      ok = cJSON_AddItemToArray(a, cJSON_CreateString(t));
    }
  }
  return ok ? 0 : -1;
}

/* requirements.first_impact_latch_at_U_planned: the search's own judge at the planned velocity. */
static bool add_req3_json(cJSON *reqs, const dock_design *d, const refine_report *rr, const plan_check *pc)
{
  cJSON *r3 = cJSON_AddObjectToObject(reqs, "first_impact_latch_at_U_planned");
  bool ok = r3 != NULL && cJSON_AddBoolToObject(r3, "ok", pc->req3_ok) && add_number(r3, "U_planned", d->U_planned) &&
            add_number(r3, "U_first_latch", rr->r.U_first);
  if (ok && rr->robust)
    ok = add_number(r3, "P", pc->P_at_U_planned) && add_number(r3, "P_wanted", rr->o.P);
  else if (ok)
    ok = cJSON_AddStringToObject(r3, "verdict", pc->simulated ? dock_latch_verdict_name(pc->verdict) : "not simulated");
  return ok;
}

int design_print_json(const dock_params *prm, const dock_design *d, const refine_report *rr, const plan_check *pc)
{
  cJSON *root = cJSON_CreateObject();
  bool ok = root != NULL;
  const struct {
    const char *key;
    double v;
  } q[] = {
      {"mu_i", d->mu_i},
      {"mu_c", d->mu_c},
      {"mu_t", d->mu_t},
      {"m_c", d->m_c},
      {"m_t", d->m_t},
      {"m_i_ef", d->m_i_ef},
      {"e_I", d->e_I},
      {"e_star", prm->e_star},
      {"U_post_ratio", d->U_post_ratio},
      {"K_i", d->K_i},
      {"t_imp", d->t_imp},
      {"U_min", d->U_min},
      {"U_min_anchored", d->U_min_anchored},
      {"U_margin", prm->U_margin},
      {"U_cmd", d->U_cmd},
      {"U_planned", d->U_planned},
      {"m_f", d->m_f},
      {"k_f", d->k_f},
      {"b_f", d->b_f},
      {"k_p", d->k_p},
      {"k_d", d->k_d},
      {"omega_cl", d->omega_cl},
      {"t_settle", d->t_settle},
      {"e_I_wanted", prm->e_I_wanted},
      {"m2_for_e_I", d->m2_for_e_I},
  };
  for (size_t i = 0; ok && i < sizeof q / sizeof q[0]; i++) ok = add_number(root, q[i].key, q[i].v);
  const char *source = prm->given[DOCK_DP_U] ? "given" : rr->asked && rr->r.found ? "refined U_cmd" : "U_cmd";
  if (ok) ok = cJSON_AddStringToObject(root, "U_source", source) != NULL;
  dock_error why;
  if (ok && isnan(d->m2_for_e_I)) ok = cJSON_AddStringToObject(root, "m2_for_e_I_reason", m2_reason(prm, &why)) != NULL;

  cJSON *reqs = ok ? cJSON_AddObjectToObject(root, "requirements") : NULL;
  cJSON *r1 = reqs ? cJSON_AddObjectToObject(reqs, "e_I_below_half") : NULL;
  ok = r1 != NULL && cJSON_AddBoolToObject(r1, "ok", d->req1_ok) && add_number(r1, "value", d->e_I) &&
       add_number(r1, "limit", 0.5);
  cJSON *r2 = ok ? cJSON_AddObjectToObject(reqs, "velocity_above_U_min") : NULL;
  ok = r2 != NULL && cJSON_AddBoolToObject(r2, "ok", d->req2_ok) && add_number(r2, "U_planned", d->U_planned) &&
       add_number(r2, "U_min_required", dock_design_U_required(d));
  if (ok && rr->asked) ok = add_req3_json(reqs, d, rr, pc);
  cJSON *lim = ok ? dock_limits_json(pc->lim) : NULL;
  ok = lim != NULL && cJSON_AddItemToObject(root, "limits", lim);
  if (ok) ok = cJSON_AddBoolToObject(root, "limits_ok", dock_limits_ok(pc->lim)) != NULL;
  if (ok && !pc->simulated) ok = cJSON_AddStringToObject(root, "limits_not_simulated", pc->why_not) != NULL;
  if (ok) ok = cJSON_AddBoolToObject(root, "feasible", pc->feasible) != NULL;
  if (ok && rr->asked) ok = add_refine_json(root, rr) == 0;

  char *text = ok ? cJSON_Print(root) : NULL;
  cJSON_Delete(root);
  if (text == NULL) {
    fprintf(stderr, PROG ": out of memory building the JSON output\n");
    return -1;
  }
  fputs(text, stdout);
  fputc('\n', stdout);
  cJSON_free(text);
  return 0;
}

static void row(const char *name, double v, const char *unit, const char *eq, const char *what)
{
  char val[32];
  if (isnan(v))
    snprintf(val, sizeof val, "none");
  else
    snprintf(val, sizeof val, "%.6g", v);
  printf("  %-15s %12s  %-7s %-10s %s\n", name, val, unit, eq, what);
}

static void print_quantities(const dock_params *prm, const dock_design *d, const refine_report *rr)
{
  printf(PROG ": approach planner analysis (docs/model.md, section 8)\n\n");
  printf("  %-15s %12s  %-7s %-10s %s\n", "quantity", "value", "unit", "eq.", "meaning");
  row("mu_i", d->mu_i, "kg", "11", "m2 m3 / (m2 + m3), masses under impact");
  row("mu_c", d->mu_c, "kg", "5", "m1 m2 / (m1 + m2), Chaser");
  row("mu_t", d->mu_t, "kg", "27", "m3 m4 / (m3 + m4), Target");
  row("m_c", d->m_c, "kg", "17", "m1 + m2, Chaser parent");
  row("m_t", d->m_t, "kg", "18", "m3 + m4, Target parent");
  row("m_i_ef", d->m_i_ef, "kg", "20", "m_c m_t / (m_c + m_t)");
  row("e_I", d->e_I, "-", "23", "mu_i / m_i_ef, coefficient of effective masses");
  row("U_post_ratio", d->U_post_ratio, "-", "21-22", "U+ / U- = 1 - (1 + e*) e_I");
  row("K_i", d->K_i, "N/m", "9", "contact stiffness");
  row("t_imp", d->t_imp, "s", "10", "pi sqrt(mu_i / K_i), impact duration");
  row("U_min", d->U_min, "m/s", "28", "as printed, sqrt(k_ty / mu_t)");
  row("U_min_anchored", d->U_min_anchored, "m/s", "25 + 2", "pawl anchored to the base, sqrt(k_ty / m3)");
  row("U_cmd", d->U_cmd, "m/s", "-", "max(U_min, U_min_anchored) * U_margin");
  row("U_planned", d->U_planned, "m/s", "-",
      prm->given[DOCK_DP_U]      ? "U (given)"
      : rr->asked && rr->r.found ? "the search's U_cmd (U not given)"
                                 : "U_cmd (U not given)");
  row("m_f", d->m_f, "kg", "3", prm->given[DOCK_DP_m_f] ? "impedance mass (given)" : "impedance mass = m2");
  row("k_f", d->k_f, "N/m", "3", "impedance stiffness");
  row("b_f", d->b_f, "N s/m", "29", prm->given[DOCK_DP_b_f] ? "impedance damping (given)" : "2 sqrt(m_f k_f), critical");
  row("k_p", d->k_p, "N/m", "7", "k_f mu_c / m_f");
  row("k_d", d->k_d, "N s/m", "7", "b_f mu_c / m_f");
  row("omega_cl", d->omega_cl, "rad/s", "29", "sqrt(k_f / m_f)");
  row("t_settle", d->t_settle, "s", "29", "2 % settling, critically damped");
  row("e_I_wanted", prm->e_I_wanted, "-", "23", "wanted e_I for the probe-mass design");
  row("m2_for_e_I", d->m2_for_e_I, "kg", "23", "probe mass giving e_I_wanted (inverse eq. 23)");
  dock_error why;
  if (isnan(d->m2_for_e_I)) printf("  %-15s %s\n", "", m2_reason(prm, &why));
}

static void print_refine(const refine_report *rr)
{
  const dock_refine_result *r = &rr->r;
  printf("\nSimulation-verified plan (%s)\n", rr->robust ? "--robust" : "--refine");
  if (rr->robust) {
    printf("  first-impact latch probability >= %.6g over %ld dispersed runs per velocity (seed %llu)\n", rr->o.P, rr->o.runs,
           (unsigned long long)rr->o.seed);
    for (int i = 0; i < rr->o.n_disp; i++) {
      char t[96];
      dock_dispersion_format(&rr->disp[i], t, sizeof t);
      printf("  dispersed       %s\n", t);
    }
    if (!dock_dispersions_any(rr->disp, rr->o.n_disp))
      printf("  nothing dispersed: every run is the nominal one, P is 0 or 1 (this is --refine's answer)\n");
    else
      printf("  the search's draws are dock-explore montecarlo's with --seed %llu; any other seed (%llu too) checks\n"
             "  its answer on draws it did not see\n",
             (unsigned long long)dock_robust_draws_seed(rr->o.seed), (unsigned long long)rr->o.seed);
  }
  if (!r->found) {
    printf("  no velocity in %.6g..%.6g m/s latches at impact 1%s: no plan\n", rr->o.scan_lo * r->U_req, rr->o.scan_hi * r->U_req,
           rr->robust ? " often enough" : "");
  } else {
    printf("  U_first_latch   %12.6g  m/s  lowest velocity found that %s%s\n", r->U_first,
           rr->robust ? "reaches P" : "latches at impact 1", r->at_floor ? " (the lowest scanned: it may be lower)" : "");
    if (!r->at_floor) printf("  U_below         %12.6g  m/s  does not (bracket %.2g m/s)\n", r->U_below, r->U_first - r->U_below);
    if (rr->robust) printf("  P at U_first    %12.6g  -    (P at U_below %.6g)\n", r->P_first, r->P_below);
    printf("  U_cmd           %12.6g  m/s  U_first_latch x U_margin\n", r->U_cmd);
    printf("  vs eq. 28       %12.6g  m/s  (%.4g x the analytic requirement)\n", r->U_req, r->U_first / r->U_req);
  }
  printf("  simulations     %12ld\n", r->runs);
  if (r->errors > 0) printf("  failed runs     %12ld  (the simulator refused them mid-way; counted as not latched)\n", r->errors);
}

/* The 3rd requirement: the search's own judge at U_planned. */
static void print_req3(const dock_design *d, const refine_report *rr, const plan_check *pc)
{
  const char *v = pc->req3_ok ? "OK   " : "FAILS";
  if (!rr->r.found)
    printf("  3rd  first-impact latch FAILS  the search found no velocity that %s\n",
           rr->robust ? "reaches P" : "latches at impact 1");
  else if (rr->robust)
    printf("  3rd  first-impact latch %s  P = %.6g at U_planned = %.6g m/s %s %.6g wanted\n", v, pc->P_at_U_planned, d->U_planned,
           pc->req3_ok ? ">=" : "<", rr->o.P);
  else if (!pc->simulated)
    printf("  3rd  first-impact latch FAILS  not simulated at U_planned: %s\n", pc->why_not);
  else {
    char why[120] = "";
    if (!pc->req3_ok && d->U_planned < rr->r.U_first)
      snprintf(why, sizeof why, ": below the search's lowest first-impact latch, %.6g m/s", rr->r.U_first);
    else if (!pc->req3_ok)
      snprintf(why, sizeof why, ": the first-impact window closed again above %.6g m/s", rr->r.U_first);
    printf("  3rd  first-impact latch %s  the run at U_planned = %.6g m/s: %s (%d contact%s)%s\n", v, d->U_planned,
           dock_latch_verdict_name(pc->verdict), pc->contacts, pc->contacts == 1 ? "" : "s", why);
  }
}

static void print_requirements(const dock_design *d, const refine_report *rr, const plan_check *pc)
{
  printf("\nRequirements\n");
  if (d->req1_ok)
    printf("  1st  e_I < 1/2         OK     e_I = %.6g < 0.5: the Chaser goes on after impact 1\n", d->e_I);
  else
    printf("  1st  e_I < 1/2         FAILS  e_I = %.6g >= 0.5: U+/U- = %.6g, the Chaser stops or reverses\n", d->e_I,
           d->U_post_ratio);
  double U_req = dock_design_U_required(d);
  if (d->req2_ok)
    printf("  2nd  U >= U_min        OK     U_planned = %.6g m/s >= %.6g m/s\n", d->U_planned, U_req);
  else
    printf("  2nd  U >= U_min        FAILS  U_planned = %.6g m/s < %.6g m/s: impact 1 cannot open the pawl\n", d->U_planned,
           U_req);
  if (rr->asked)
    print_req3(d, rr, pc);
  else
    printf("  (eq. 28 is necessary, not sufficient: a first-impact latch also depends on k_t and k_f; --refine checks it)\n");
}

static void print_limits(const dock_design *d, const refine_report *rr, const plan_check *pc)
{
  if (pc->simulated)
    printf("\nLimits (one run at U_planned = %.6g m/s)\n", d->U_planned);
  else
    printf("\nLimits (no run at U_planned: %s)\n", pc->why_not);
  for (int i = 0; i < DOCK_N_LIMITS; i++) {
    char line[200];
    dock_limit_format(&pc->lim[i], line, sizeof line);
    printf("  %-12s %s\n", pc->lim[i].name, line);
  }
  if (!rr->asked && pc->simulated && pc->verdict != DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT)
    printf("  note: that run ends %s after %d contacts; the analytic plan does not promise a first-impact\n"
           "  latch (--refine plans one by simulation)\n",
           dock_latch_verdict_name(pc->verdict), pc->contacts);
}

void design_print_table(const dock_params *prm, const dock_design *d, const refine_report *rr, const plan_check *pc)
{
  print_quantities(prm, d, rr);
  if (rr->asked) print_refine(rr);
  print_requirements(d, rr, pc);
  print_limits(d, rr, pc);
  printf("\nVerdict: %s\n", pc->feasible ? "feasible" : "NOT feasible");
}
