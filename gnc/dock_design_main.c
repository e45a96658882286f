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
#include "dock_design_report.h"
#include "dock_params.h"
#include "dock_limits.h"
#include "dock_output.h"
#include "dock_robust.h"
#include "dock_run.h"

/* Exit status when --strict is given and a requirement fails. */
#define EXIT_REQUIREMENT_FAILS 1

static void usage(FILE *out)
{
  fprintf(out,
          "Usage: " PROG " [--scenario FILE] [--set NAME=VALUE]... [--json] [--strict] [--help] [--help-params] [--version]\n"
          "       [--refine | --robust P [--disperse SPEC]... [--runs N] [--seed S] [--threads N]]\n"
          "\n"
          "The approach planner's analysis (docs/model.md, section 8; the paper's section III): effective\n"
          "masses, e_I (eq. 23), the post-impact velocity ratio (eq. 21), the minimum latching velocity\n"
          "(eq. 28, as printed and with the pawl anchored), the commanded velocity, the impedance gains\n"
          "(eq. 7, 29) and the probe mass for a wanted e_I; then a verdict per requirement, and the user's\n"
          "limits (U_max, stroke_max, F_c_max) on one simulated run at the planned velocity. After --refine or\n"
          "--robust the plan flies the search's U_cmd (unless U is given) and its 3rd requirement is the\n"
          "search's own judge at that velocity.\n"
          "\n"
          "%s"
          "  --json              print one JSON object instead of the table\n"
          "  --strict            exit 1 if a requirement or a limit fails (default: report only, exit 0)\n"
          "  --refine            find by simulation the lowest velocity that latches at impact 1 and plan\n"
          "                      U_cmd = that x U_margin (docs/explore.md: scan 0.1..4 x eq. 28, then bisection)\n"
          "  --robust P          the lowest velocity whose first-impact latch probability is >= P under\n"
          "                      --disperse NAME=10%%|NAME=0.01|NAME=normal:5%% (repeatable), --runs N (200),\n"
          "                      --seed S (1), --threads N (all cores); U_cmd = that x U_margin\n"
          "  --help              this text\n"
          "\n"
          "Exit status: 0 report written; 1 --strict and a requirement or limit fails (or out of memory);\n"
          "2 bad input (unknown option or parameter, bad value, missing scenario file).\n",
          dock_cli_scenario_usage());
}

/* One run at the planned velocity: the user's limits and, after a search, its verdict there. The
 * controller holds the scenario's design (dock_run: design = truth, a single run). */
static void simulate_plan(const dock_params *prm, const dock_design *d, plan_check *pc)
{
  dock_params p = *prm;
  dock_error e = {{0}};
  dock_plant *pl = malloc(sizeof *pl); /* ~20 kB: off the stack */
  dock_run_result res;
  int rc = pl ? dock_params_set_number(&p, DOCK_DP_U, d->U_planned, &e) : dock_fail(&e, DOCK_ERR_IO, "out of memory");
  if (rc == DOCK_OK) rc = dock_run(&p, pl, NULL, &res, &e);
  free(pl);
  pc->simulated = rc == DOCK_OK;
  if (!pc->simulated) snprintf(pc->why_not, sizeof pc->why_not, "%s", e.msg);
  pc->verdict = pc->simulated ? res.summary.verdict : DOCK_LATCH_VERDICT_NO_CAPTURE;
  pc->contacts = pc->simulated ? res.summary.contacts : 0;
  dock_limits_check(prm, d->U_planned, pc->simulated ? &res.loads : NULL, pc->lim);
}

/* The planned velocity checked: U_planned follows the search when U is not given, one run there
 * checks the limits, and the search's own judge there is the 3rd requirement. */
static int check_plan(const dock_params *prm, dock_design *d, const refine_report *rr, plan_check *pc, dock_error *err)
{
  memset(pc, 0, sizeof *pc);
  pc->P_at_U_planned = NAN;
  if (rr->asked && rr->r.found && !prm->given[DOCK_DP_U]) dock_design_plan_at(d, rr->r.U_cmd);
  simulate_plan(prm, d, pc);
  if (rr->asked && rr->r.found && rr->robust) {
    dock_params p = *prm;
    long errors = 0;
    int rc = dock_params_set_number(&p, DOCK_DP_U, d->U_planned, err);
    if (rc == DOCK_OK) rc = dock_robust_probability(&p, &rr->o, &pc->P_at_U_planned, &errors, err);
    if (rc != DOCK_OK) return rc;
    pc->req3_ok = pc->P_at_U_planned >= rr->o.P;
  } else if (rr->asked && rr->r.found) {
    pc->req3_ok = pc->simulated && pc->verdict == DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT;
  }
  pc->feasible = d->req1_ok && d->req2_ok && (!rr->asked || pc->req3_ok) && dock_limits_ok(pc->lim);
  return DOCK_OK;
}

/* One search option with its value (--robust, --disperse, --runs, --seed, --threads) into @p rr.
 * @return 0, or the exit status of bad input (its line printed). */
static int parse_search_option(const char *o, const char *v, refine_report *rr)
{
  char *end;
  errno = 0;
  if (strcmp(o, "--robust") == 0) {
    rr->asked = rr->robust = true;
    rr->o.P = strtod(v, &end);
    if (*v == '\0' || *end != '\0' || !(rr->o.P > 0 && rr->o.P <= 1)) {
      fprintf(stderr, PROG ": --robust '%s': expected a probability in (0, 1]\n", v);
      return DOCK_EXIT_BAD_INPUT;
    }
  } else if (strcmp(o, "--disperse") == 0) {
    dock_error e;
    if (rr->o.n_disp == DOCK_MAX_DISPERSIONS || dock_dispersion_parse(v, &rr->disp[rr->o.n_disp], &e) != DOCK_OK) {
      fprintf(stderr, PROG ": --disperse: %s\n", rr->o.n_disp == DOCK_MAX_DISPERSIONS ? "at most 16" : e.msg);
      return DOCK_EXIT_BAD_INPUT;
    }
    rr->o.n_disp++;
  } else {
    long n = strtol(v, &end, 10);
    long hi = strcmp(o, "--threads") == 0 ? 1024 : 100000000L;
    bool seed = strcmp(o, "--seed") == 0;
    if (*v == '\0' || *end != '\0' || errno != 0 || n < (seed ? 0 : 1) || n > (seed ? 0x7fffffffL : hi)) {
      fprintf(stderr, PROG ": %s '%s': expected a whole number from %d to %ld\n", o, v, seed ? 0 : 1,
              seed ? 0x7fffffffL : hi);
      return DOCK_EXIT_BAD_INPUT;
    }
    if (strcmp(o, "--runs") == 0) rr->o.runs = n;
    else if (seed) rr->o.seed = (uint64_t)n;
    else rr->o.threads = (int)n;
  }
  return 0;
}

static bool is_search_option(const char *o)
{
  return strcmp(o, "--robust") == 0 || strcmp(o, "--runs") == 0 || strcmp(o, "--seed") == 0 ||
         strcmp(o, "--threads") == 0 || strcmp(o, "--disperse") == 0;
}

/* The options (the scenario flags are dock_cli's). @return 0 to go on, -1 done (--help, --version),
 * or the exit status of bad input. */
static int parse_args(int argc, char **argv, bool *json, bool *strict, refine_report *rr)
{
  for (int i = 1; i < argc; i++) {
    int w = dock_cli_scenario_flag_width(argc, argv, i);
    if (w > 0) { /* a missing value (w == 1) is reported by dock_cli_load_scenario */
      i += w - 1;
      continue;
    }
    if (strcmp(argv[i], "--json") == 0) *json = true;
    else if (strcmp(argv[i], "--refine") == 0) rr->asked = true;
    else if (is_search_option(argv[i])) {
      if (i + 1 >= argc) {
        fprintf(stderr, PROG ": %s: missing its value\n", argv[i]);
        return DOCK_EXIT_BAD_INPUT;
      }
      int rc = parse_search_option(argv[i], argv[i + 1], rr);
      i++;
      if (rc != 0) return rc;
    } else if (strcmp(argv[i], "--strict") == 0) *strict = true;
    else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage(stdout);
      return -1;
    } else if (strcmp(argv[i], "--version") == 0) {
      dock_version_print(PROG);
      return -1;
    } else if (strcmp(argv[i], "--help-params") == 0) {
      dock_params_write_markdown(stdout);
      return -1;
    } else {
      fprintf(stderr, PROG ": %s '%s' (see --help)\n", argv[i][0] == '-' ? "unknown option" : "unexpected argument",
              argv[i]);
      return DOCK_EXIT_BAD_INPUT;
    }
  }
  return 0;
}

static int run(int argc, char **argv)
{
  bool json = false, strict = false;
  refine_report rr;
  memset(&rr, 0, sizeof rr);
  dock_refine_opts_defaults(&rr.o);
  rr.o.threads = dock_explore_cores();
  int a = parse_args(argc, argv, &json, &strict, &rr);
  if (a != 0) return a < 0 ? 0 : a;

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
      dock_plant *pl = malloc(sizeof *pl); /* ~20 kB: off the stack */
      rc = pl ? dock_refine_first_latch(&prm, &rr.o, pl, &rr.r, &err) : dock_fail(&err, DOCK_ERR_IO, "out of memory");
      free(pl);
    }
    if (rc != DOCK_OK) {
      fprintf(stderr, PROG ": %s\n", err.msg);
      return rc == DOCK_ERR_BAD_PARAM ? DOCK_EXIT_BAD_INPUT : 1;
    }
  }
  plan_check pc;
  if (check_plan(&prm, &d, &rr, &pc, &err) != DOCK_OK) {
    fprintf(stderr, PROG ": %s\n", err.msg);
    return 1;
  }
  if (json) {
    if (design_print_json(&prm, &d, &rr, &pc) != 0) return 1;
  } else {
    design_print_table(&prm, &d, &rr, &pc);
  }
  if (fflush(stdout) != 0) {
    fprintf(stderr, PROG ": cannot write the output\n");
    return 1;
  }
  return strict && !pc.feasible ? EXIT_REQUIREMENT_FAILS : 0;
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
