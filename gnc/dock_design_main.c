/* dock-design: the approach planner's analysis of a scenario, as a table or as JSON. */
#include <cJSON.h>
#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_cli.h"
#include "dock_version.h"
#include "dock_design.h"
#include "dock_params.h"
#include "dock_robust.h"

#define PROG "dock-design"

/* Exit status when --strict is given and a requirement fails. */
#define EXIT_REQUIREMENT_FAILS 1

static void usage(FILE *out)
{
  fprintf(out,
          "Usage: " PROG " [--scenario FILE] [--set NAME=VALUE]... [--json] [--strict] [--help] [--help-params] [--version]\n"
          "       [--refine | --robust P [--disperse SPEC]... [--runs N] [--seed S] [--threads N]]\n"
          "\n"
          "The approach planner's analysis (plant-model.md section 6, paper section III): effective\n"
          "masses, e_I (eq. 23), the post-impact velocity ratio (eq. 21), the minimum latching velocity\n"
          "(eq. 28, as printed and with the pawl anchored), the commanded velocity, the impedance gains\n"
          "(eq. 7, 29) and the probe mass for a wanted e_I; then a verdict per requirement.\n"
          "\n"
          "%s"
          "  --json              print one JSON object instead of the table\n"
          "  --strict            exit 1 if a requirement fails (default: report only, exit 0)\n"
          "  --refine            find by simulation the lowest velocity that latches at impact 1 and plan\n"
          "                      U_cmd = that x U_margin (docs/explore.md: scan 0.1..4 x eq. 28, then bisection)\n"
          "  --robust P          the lowest velocity whose first-impact latch probability is >= P under\n"
          "                      --disperse NAME=10%%|NAME=0.01|NAME=normal:5%% (repeatable), --runs N (200),\n"
          "                      --seed S (1), --threads N (all cores); U_cmd = that x U_margin\n"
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

typedef struct refine_report refine_report;
static int add_refine_json(cJSON *root, const refine_report *rr);

static int print_json(const dock_params *prm, const dock_design *d, const refine_report *rr)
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
  if (ok && rr != NULL) ok = add_refine_json(root, rr) == 0;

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

/* The simulation-verified plan (--refine / --robust), filled when asked for. */
typedef struct refine_report {
  bool asked, robust;
  dock_refine_opts o;
  dock_dispersion disp[DOCK_MAX_DISPERSIONS];
  dock_refine_result r;
} refine_report;

static int add_refine_json(cJSON *root, const refine_report *rr)
{
  cJSON *o = cJSON_AddObjectToObject(root, "refined");
  if (o == NULL) return -1;
  const dock_refine_result *r = &rr->r;
  bool ok = cJSON_AddStringToObject(o, "method", rr->robust ? "robust" : "refine") != NULL &&
            cJSON_AddBoolToObject(o, "found", r->found) != NULL && cJSON_AddBoolToObject(o, "at_scan_floor", r->at_floor) != NULL &&
            add_number(o, "U_first_latch", r->U_first) && add_number(o, "U_below", r->U_below) &&
            add_number(o, "U_cmd", r->U_cmd) && add_number(o, "U_min_required", r->U_req) &&
            add_number(o, "simulations", (double)r->runs) && add_number(o, "failed_runs", (double)r->errors);
  if (ok && rr->robust) {
    ok = add_number(o, "P_wanted", rr->o.P) && add_number(o, "P_at_U_first", r->P_first) &&
         add_number(o, "P_at_U_below", r->P_below) && add_number(o, "runs_per_velocity", (double)rr->o.runs) &&
         add_number(o, "seed", (double)rr->o.seed);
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

static void print_refine(const refine_report *rr)
{
  const dock_refine_result *r = &rr->r;
  printf("\nSimulation-verified plan (%s)\n", rr->robust ? "--robust" : "--refine");
  if (rr->robust)
    printf("  first-impact latch probability >= %.6g over %ld dispersed runs per velocity (seed %llu)\n", rr->o.P,
           rr->o.runs, (unsigned long long)rr->o.seed);
  if (!r->found) {
    printf("  no velocity in %.6g..%.6g m/s latches at impact 1%s: no plan\n", rr->o.scan_lo * r->U_req,
           rr->o.scan_hi * r->U_req, rr->robust ? " often enough" : "");
  } else {
    printf("  U_first_latch   %12.6g  m/s  lowest velocity found that %s%s\n", r->U_first,
           rr->robust ? "reaches P" : "latches at impact 1",
           r->at_floor ? " (the lowest scanned: it may be lower)" : "");
    if (!r->at_floor) printf("  U_below         %12.6g  m/s  does not (bracket %.2g m/s)\n", r->U_below, r->U_first - r->U_below);
    if (rr->robust) printf("  P at U_first    %12.6g  -    (P at U_below %.6g)\n", r->P_first, r->P_below);
    printf("  U_cmd           %12.6g  m/s  U_first_latch x U_margin\n", r->U_cmd);
    printf("  vs eq. 28       %12.6g  m/s  (%.4g x the analytic requirement)\n", r->U_req, r->U_first / r->U_req);
  }
  printf("  simulations     %12ld\n", r->runs);
  if (r->errors > 0) printf("  failed runs     %12ld  (the simulator refused them mid-way; counted as not latched)\n", r->errors);
}

static int run(int argc, char **argv)
{
  bool json = false, strict = false;
  refine_report rr;
  memset(&rr, 0, sizeof rr);
  dock_refine_opts_defaults(&rr.o);
  rr.o.threads = dock_explore_cores();
  for (int i = 1; i < argc; i++) {
    int w = dock_cli_scenario_flag_width(argc, argv, i);
    if (w > 0) { /* a missing value (w == 1) is reported by dock_cli_load_scenario */
      i += w - 1;
      continue;
    }
    if (strcmp(argv[i], "--json") == 0) json = true;
    else if (strcmp(argv[i], "--refine") == 0) rr.asked = true;
    else if ((strcmp(argv[i], "--robust") == 0 || strcmp(argv[i], "--runs") == 0 || strcmp(argv[i], "--seed") == 0 ||
              strcmp(argv[i], "--threads") == 0 || strcmp(argv[i], "--disperse") == 0)) {
      if (i + 1 >= argc) {
        fprintf(stderr, PROG ": %s: missing its value\n", argv[i]);
        return DOCK_EXIT_BAD_INPUT;
      }
      const char *o = argv[i], *v = argv[++i];
      char *end;
      errno = 0;
      if (strcmp(o, "--robust") == 0) {
        rr.asked = rr.robust = true;
        rr.o.P = strtod(v, &end);
        if (*v == '\0' || *end != '\0' || !(rr.o.P > 0 && rr.o.P <= 1)) {
          fprintf(stderr, PROG ": --robust '%s': expected a probability in (0, 1]\n", v);
          return DOCK_EXIT_BAD_INPUT;
        }
      } else if (strcmp(o, "--disperse") == 0) {
        dock_error e;
        if (rr.o.n_disp == DOCK_MAX_DISPERSIONS || dock_dispersion_parse(v, &rr.disp[rr.o.n_disp], &e) != DOCK_OK) {
          fprintf(stderr, PROG ": --disperse: %s\n", rr.o.n_disp == DOCK_MAX_DISPERSIONS ? "at most 16" : e.msg);
          return DOCK_EXIT_BAD_INPUT;
        }
        rr.o.n_disp++;
      } else {
        long n = strtol(v, &end, 10);
        long hi = strcmp(o, "--threads") == 0 ? 1024 : 100000000L;
        bool seed = strcmp(o, "--seed") == 0;
        if (*v == '\0' || *end != '\0' || errno != 0 || n < (seed ? 0 : 1) || n > (seed ? 0x7fffffffL : hi)) {
          fprintf(stderr, PROG ": %s '%s': expected a whole number from %d to %ld\n", o, v, seed ? 0 : 1,
                  seed ? 0x7fffffffL : hi);
          return DOCK_EXIT_BAD_INPUT;
        }
        if (strcmp(o, "--runs") == 0) rr.o.runs = n;
        else if (seed) rr.o.seed = (uint64_t)n;
        else rr.o.threads = (int)n;
      }
    }
    else if (strcmp(argv[i], "--strict") == 0) strict = true;
    else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage(stdout);
      return 0;
    } else if (strcmp(argv[i], "--version") == 0) {
      dock_version_print(PROG);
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
  if (rr.o.n_disp > 0 && !rr.robust) {
    fprintf(stderr, PROG ": --disperse needs --robust P\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  if (rr.asked) {
    rr.o.disp = rr.disp;
    int rc;
    if (rr.robust) {
      rc = dock_refine_robust(&prm, &rr.o, &rr.r, &err);
    } else {
      plant *pl = malloc(sizeof *pl); /* ~20 kB: off the stack */
      rc = pl ? dock_refine_first_latch(&prm, &rr.o, pl, &rr.r, &err) : dock_fail(&err, DOCK_ERR_IO, "out of memory");
      free(pl);
    }
    if (rc != DOCK_OK) {
      fprintf(stderr, PROG ": %s\n", err.msg);
      return rc == DOCK_ERR_BAD_PARAM ? DOCK_EXIT_BAD_INPUT : 1;
    }
  }
  if (json) {
    if (print_json(&prm, &d, rr.asked ? &rr : NULL) != 0) return 1;
  } else {
    print_table(&prm, &d);
    if (rr.asked) print_refine(&rr);
  }
  if (fflush(stdout) != 0) {
    fprintf(stderr, PROG ": cannot write the output\n");
    return 1;
  }
  if (strict && rr.asked && !rr.r.found) return EXIT_REQUIREMENT_FAILS;
  return (strict && !(d.req1_ok && d.req2_ok)) ? EXIT_REQUIREMENT_FAILS : 0;
}

/* getopt_long first (common/dock_cli.h): --opt=value is --opt value */
int main(int argc, char **argv)
{
  static const struct option own[] = {
      {"robust", required_argument, NULL, 0}, {"runs", required_argument, NULL, 0},
      {"seed", required_argument, NULL, 0}, {"threads", required_argument, NULL, 0},
      {"disperse", required_argument, NULL, 0}, {"json", no_argument, NULL, 0}, {"refine", no_argument, NULL, 0},
      {"strict", no_argument, NULL, 0}, {NULL, 0, NULL, 0}};
  const struct option *const tables[] = {own, dock_cli_scenario_options, NULL};
  return dock_cli_main(PROG, argc, argv, tables, run);
}
