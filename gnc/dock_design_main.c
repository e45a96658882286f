/* dock-design: the approach planner's analysis of a scenario, as a table or as JSON. */
#include <cJSON.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_cli.h"
#include "dock_design.h"
#include "dock_params.h"

#define PROG "dock-design"

/* Exit status when --strict is given and a requirement fails. */
#define EXIT_REQUIREMENT_FAILS 1

static void usage(FILE *out)
{
  fprintf(out,
          "Usage: " PROG " [--scenario FILE] [--set NAME=VALUE]... [--json] [--strict] [--help] [--help-params]\n"
          "\n"
          "The approach planner's analysis (plant-model.md section 6, paper section III): effective\n"
          "masses, e_I (eq. 23), the post-impact velocity ratio (eq. 21), the minimum latching velocity\n"
          "(eq. 28, as printed and with the pawl anchored), the commanded velocity, the impedance gains\n"
          "(eq. 7, 29) and the probe mass for a wanted e_I; then a verdict per requirement.\n"
          "\n"
          "%s"
          "  --json              print one JSON object instead of the table\n"
          "  --strict            exit 1 if a requirement fails (default: report only, exit 0)\n"
          "  --help              this text\n"
          "\n"
          "Exit status: 0 report written; 1 --strict and a requirement fails (or out of memory);\n"
          "2 bad input (unknown option or parameter, bad value, missing scenario file).\n",
          dock_cli_scenario_usage());
}

/* Why no probe mass gives e_I_wanted (the library's message names the peak e_I). */
static const char *m2_reason(const dock_params *prm, dock_error *e)
{
  double m2;
  if (dock_design_m2_for_e_I(prm->m1, prm->m3, prm->m4, prm->e_I_wanted, &m2, e) == DOCK_OK)
    snprintf(e->msg, sizeof e->msg, "m2 = %g kg", m2);
  return e->msg;
}

/* cJSON turns NaN into null on output, but say so explicitly. */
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

static int print_json(const dock_params *prm, const dock_design *d)
{
  cJSON *root = cJSON_CreateObject();
  bool ok = root != NULL;
  const struct { const char *key; double v; } q[] = {
    {"mu_i", d->mu_i}, {"mu_c", d->mu_c}, {"mu_t", d->mu_t}, {"m_c", d->m_c}, {"m_t", d->m_t},
    {"m_i_ef", d->m_i_ef}, {"e_I", d->e_I}, {"e_star", prm->e_star}, {"U_post_ratio", d->U_post_ratio},
    {"K_i", d->K_i}, {"t_imp", d->t_imp}, {"U_min", d->U_min}, {"U_min_anchored", d->U_min_anchored},
    {"U_margin", prm->U_margin}, {"U_cmd", d->U_cmd}, {"U_planned", d->U_planned},
    {"m_f", d->m_f}, {"k_f", d->k_f}, {"b_f", d->b_f}, {"k_p", d->k_p}, {"k_d", d->k_d},
    {"omega_cl", d->omega_cl}, {"t_settle", d->t_settle}, {"e_I_wanted", prm->e_I_wanted},
    {"m2_for_e_I", d->m2_for_e_I},
  };
  for (size_t i = 0; ok && i < sizeof q / sizeof q[0]; i++) ok = add_number(root, q[i].key, q[i].v);
  if (ok) ok = cJSON_AddStringToObject(root, "U_source", prm->given[DP_U] ? "given" : "U_cmd") != NULL;
  dock_error why;
  if (ok && isnan(d->m2_for_e_I))
    ok = cJSON_AddStringToObject(root, "m2_for_e_I_reason", m2_reason(prm, &why)) != NULL;

  cJSON *reqs = ok ? cJSON_AddObjectToObject(root, "requirements") : NULL;
  cJSON *r1 = reqs ? cJSON_AddObjectToObject(reqs, "e_I_below_half") : NULL;
  ok = r1 != NULL && cJSON_AddBoolToObject(r1, "ok", d->req1_ok) && add_number(r1, "value", d->e_I) &&
       add_number(r1, "limit", 0.5);
  cJSON *r2 = ok ? cJSON_AddObjectToObject(reqs, "velocity_above_U_min") : NULL;
  ok = r2 != NULL && cJSON_AddBoolToObject(r2, "ok", d->req2_ok) && add_number(r2, "U_planned", d->U_planned) &&
       add_number(r2, "U_min_required", dock_design_U_required(d));
  if (ok) ok = cJSON_AddBoolToObject(root, "feasible", d->req1_ok && d->req2_ok) != NULL;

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
  if (isnan(v)) snprintf(val, sizeof val, "none");
  else snprintf(val, sizeof val, "%.6g", v);
  printf("  %-15s %12s  %-7s %-10s %s\n", name, val, unit, eq, what);
}

static void print_table(const dock_params *prm, const dock_design *d)
{
  printf(PROG ": approach planner analysis (plant-model.md section 6)\n\n");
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
  row("U_planned", d->U_planned, "m/s", "-", prm->given[DP_U] ? "U (given)" : "U_cmd (U not given)");
  row("m_f", d->m_f, "kg", "3", prm->given[DP_m_f] ? "impedance mass (given)" : "impedance mass = m2");
  row("k_f", d->k_f, "N/m", "3", "impedance stiffness");
  row("b_f", d->b_f, "N s/m", "29", prm->given[DP_b_f] ? "impedance damping (given)" : "2 sqrt(m_f k_f), critical");
  row("k_p", d->k_p, "N/m", "7", "k_f mu_c / m_f");
  row("k_d", d->k_d, "N s/m", "7", "b_f mu_c / m_f");
  row("omega_cl", d->omega_cl, "rad/s", "29", "sqrt(k_f / m_f)");
  row("t_settle", d->t_settle, "s", "29", "2 % settling, critically damped");
  row("e_I_wanted", prm->e_I_wanted, "-", "23", "wanted e_I for the probe-mass design");
  row("m2_for_e_I", d->m2_for_e_I, "kg", "23", "probe mass giving e_I_wanted (inverse eq. 23)");
  dock_error why;
  if (isnan(d->m2_for_e_I)) printf("  %-15s %s\n", "", m2_reason(prm, &why));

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
    printf("  2nd  U >= U_min        FAILS  U_planned = %.6g m/s < %.6g m/s: impact 1 cannot open the pawl\n",
           d->U_planned, U_req);
  printf("  (eq. 28 is necessary, not sufficient: a first-impact latch also depends on k_t and k_f)\n");
  printf("\nVerdict: %s\n", (d->req1_ok && d->req2_ok) ? "feasible" : "NOT feasible");
}

int main(int argc, char **argv)
{
  bool json = false, strict = false;
  for (int i = 1; i < argc; i++) {
    int w = dock_cli_scenario_flag_width(argc, argv, i);
    if (w > 0) { /* a missing value (w == 1) is reported by dock_cli_load_scenario */
      i += w - 1;
      continue;
    }
    if (strcmp(argv[i], "--json") == 0) json = true;
    else if (strcmp(argv[i], "--strict") == 0) strict = true;
    else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage(stdout);
      return 0;
    } else if (strcmp(argv[i], "--help-params") == 0) {
      dock_params_write_markdown(stdout);
      return 0;
    } else {
      fprintf(stderr, PROG ": %s '%s' (see --help)\n", argv[i][0] == '-' ? "unknown option" : "unexpected argument",
              argv[i]);
      return DOCK_EXIT_BAD_INPUT;
    }
  }

  dock_params prm;
  dock_error err = {{0}};
  if (dock_cli_load_scenario(argc, argv, &prm, &err) != DOCK_OK) {
    fprintf(stderr, PROG ": %s\n", err.msg);
    return DOCK_EXIT_BAD_INPUT;
  }
  dock_design d;
  if (dock_design_compute(&prm, &d, &err) != DOCK_OK) {
    fprintf(stderr, PROG ": %s\n", err.msg);
    return DOCK_EXIT_BAD_INPUT;
  }
  if (json) {
    if (print_json(&prm, &d) != 0) return 1;
  } else {
    print_table(&prm, &d);
  }
  if (fflush(stdout) != 0) {
    fprintf(stderr, PROG ": cannot write the output\n");
    return 1;
  }
  return (strict && !(d.req1_ok && d.req2_ok)) ? EXIT_REQUIREMENT_FAILS : 0;
}
