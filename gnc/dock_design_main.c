/* dock-design: the approach planner's analysis of a scenario, as a table or as JSON. */
#include <cJSON.h>
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_cli.h"
#include "dock_exit.h"
#include "dock_opt.h"
#include "dock_design.h"
#include "dock_design_report.h"
#include "dock_params.h"
#include "dock_limits.h"
#include "dock_output.h"
#include "dock_robust.h"
#include "dock_run.h"

/* Exit status when --strict is given and a requirement fails. */
#define EXIT_REQUIREMENT_FAILS 1

/* What the flags give; the search's are copied into a refine_report after the parse. */
typedef struct design_flags {
  bool json, strict, refine;
  double robust;        /* [-] --robust P (0: not given) */
  long long runs, seed; /* [-] --runs N, --seed S */
  int threads;          /* [-] --threads N */
  refine_report *rr;    /* --disperse SPEC goes straight into it */
} design_flags;

static int add_dispersion(const char *value, void *dest, char *why, size_t len)
{
  refine_report *rr = *(refine_report **)dest;
  dock_error e;
  if (rr->o.n_disp == DOCK_MAX_DISPERSIONS) {
    snprintf(why, len, "at most %d", DOCK_MAX_DISPERSIONS);
    return -1;
  }
  if (dock_dispersion_parse(value, &rr->disp[rr->o.n_disp], &e) != DOCK_OK) {
    snprintf(why, len, "%s", e.msg);
    return -1;
  }
  rr->o.n_disp++;
  return 0;
}

#define DF(field) .offset = offsetof(design_flags, field)
static const dock_opt design_flag_opts[] = {
    {.name = "json", .kind = DOCK_OPT_FLAG, DF(json), .help = "print one JSON object instead of the table"},
    {.name = "strict",
     .kind = DOCK_OPT_FLAG,
     DF(strict),
     .help = "exit 1 if a requirement or a limit fails (default: report only, exit 0)"},
    {.name = "refine",
     .kind = DOCK_OPT_FLAG,
     DF(refine),
     .help = "find by simulation the lowest velocity that latches at impact 1 and plan\n"
             "U_cmd = that x U_margin (docs/explore.md: scan 0.1..4 x eq. 28, then bisection)"},
    {.name = "robust",
     .kind = DOCK_OPT_REAL,
     .arg = "P",
     DF(robust),
     .min = 0,
     .max = 1,
     .flags = DOCK_OPT_MIN_OPEN,
     .what = "a probability",
     .help = "the lowest velocity whose first-impact latch probability is >= P under\n"
             "--disperse, --runs, --seed, --threads; U_cmd = that x U_margin"},
    {.name = "disperse",
     .kind = DOCK_OPT_CALL,
     .arg = "SPEC",
     DF(rr),
     .check = add_dispersion,
     .flags = DOCK_OPT_REPEAT,
     .help = "with --robust: NAME=10%|NAME=0.01|NAME=normal:5% (repeatable)"},
    {.name = "runs",
     .kind = DOCK_OPT_LLONG,
     .arg = "N",
     DF(runs),
     .min = 1,
     .max = 1e8,
     .what = "a whole number",
     .help = "with --robust: Monte Carlo runs per velocity (default 200)"},
    {.name = "seed",
     .kind = DOCK_OPT_LLONG,
     .arg = "S",
     DF(seed),
     .min = 0,
     .max = 2147483647.0,
     .what = "a whole number",
     .help = "with --robust: the random seed (default 1)"},
    {.name = "threads",
     .kind = DOCK_OPT_INT,
     .arg = "N",
     DF(threads),
     .min = 1,
     .max = 1024,
     .what = "a whole number",
     .help = "with --robust: worker threads (default: all cores)"},
    {0}};

static const dock_opt_program design_prog = {
    .name = PROG,
    .synopsis = "[--scenario FILE] [--set NAME=VALUE]... [--json] [--strict] [--help] [--help-params] [--version]\n"
                "       [--refine | --robust P [--disperse SPEC]... [--runs N] [--seed S] [--threads N]]",
    .intro = "\n"
             "The approach planner's analysis (docs/model.md, section 8; the paper's section III): effective\n"
             "masses, e_I (eq. 23), the post-impact velocity ratio (eq. 21), the minimum latching velocity\n"
             "(eq. 28, as printed and with the pawl anchored), the commanded velocity, the impedance gains\n"
             "(eq. 7, 29) and the probe mass for a wanted e_I; then a verdict per requirement, and the user's\n"
             "limits (U_max, stroke_max, F_c_max) on one simulated run at the planned velocity. After --refine or\n"
             "--robust the plan flies the search's U_cmd (unless U is given) and its 3rd requirement is the\n"
             "search's own judge at that velocity.\n",
    .epilog = "Exit status: 0 report written; 1 --strict and a requirement or limit fails (or out of memory);\n"
              "2 bad input (unknown option or parameter, bad value, missing scenario file).\n"};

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

/* The flags and the scenario. @return DOCK_OPT_GO, or the exit status. */
static int parse(int argc, char **argv, design_flags *f, refine_report *rr, dock_params *prm)
{
  dock_cli_scenario sc = {0};
  memset(rr, 0, sizeof *rr);
  dock_refine_opts_defaults(&rr->o);
  *f = (design_flags){.runs = rr->o.runs, .seed = (long long)rr->o.seed, .threads = dock_explore_cores(), .rr = rr};
  const dock_opt_table tables[] = {{dock_cli_scenario_opts, &sc}, {design_flag_opts, f}, {dock_opt_standard, NULL}};
  int st = dock_opt_parse(&design_prog, tables, 3, argc, argv, NULL);
  if (st != DOCK_OPT_GO) return st;
  rr->asked = f->refine || f->robust > 0;
  rr->robust = f->robust > 0;
  rr->o.P = f->robust;
  rr->o.runs = (long)f->runs;
  rr->o.seed = (uint64_t)f->seed;
  rr->o.threads = f->threads;
  dock_error err = {{0}};
  if (dock_cli_scenario_load(&sc, prm, &err) != DOCK_OK) {
    fprintf(stderr, PROG ": %s\n", err.msg);
    return DOCK_EXIT_BAD_INPUT;
  }
  if (rr->o.n_disp > 0 && !rr->robust) {
    fprintf(stderr, PROG ": --disperse needs --robust P\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  return DOCK_OPT_GO;
}

/* --refine or --robust: the search. @return DOCK_OPT_GO, or the exit status. */
static int search(const dock_params *prm, refine_report *rr)
{
  dock_error err = {{0}};
  rr->o.disp = rr->disp;
  int rc;
  if (rr->robust) {
    rc = dock_refine_robust(prm, &rr->o, &rr->r, &err);
  } else {
    dock_plant *pl = malloc(sizeof *pl); /* ~20 kB: off the stack */
    rc = pl ? dock_refine_first_latch(prm, &rr->o, pl, &rr->r, &err) : dock_fail(&err, DOCK_ERR_IO, "out of memory");
    free(pl);
  }
  if (rc != DOCK_OK) {
    fprintf(stderr, PROG ": %s\n", err.msg);
    return rc == DOCK_ERR_BAD_PARAM ? DOCK_EXIT_BAD_INPUT : DOCK_EXIT_FAILURE;
  }
  return DOCK_OPT_GO;
}

int main(int argc, char **argv)
{
  static refine_report rr;
  design_flags f;
  dock_params prm;
  dock_error err = {{0}};
  int st = parse(argc, argv, &f, &rr, &prm);
  if (st != DOCK_OPT_GO) return st;
  dock_design d;
  if (dock_design_compute(&prm, &d, &err) != DOCK_OK) {
    fprintf(stderr, PROG ": %s\n", err.msg);
    return DOCK_EXIT_BAD_INPUT;
  }
  if (rr.asked && (st = search(&prm, &rr)) != DOCK_OPT_GO) return st;
  plan_check pc;
  if (check_plan(&prm, &d, &rr, &pc, &err) != DOCK_OK) {
    fprintf(stderr, PROG ": %s\n", err.msg);
    return DOCK_EXIT_FAILURE;
  }
  if (f.json) {
    if (design_print_json(&prm, &d, &rr, &pc) != 0) return DOCK_EXIT_FAILURE;
  } else {
    design_print_table(&prm, &d, &rr, &pc);
  }
  if (fflush(stdout) != 0) {
    fprintf(stderr, PROG ": cannot write the output\n");
    return DOCK_EXIT_FAILURE;
  }
  return f.strict && !pc.feasible ? EXIT_REQUIREMENT_FAILS : DOCK_EXIT_OK;
}
