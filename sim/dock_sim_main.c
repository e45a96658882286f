/* dock-sim: plant + impedance controller + latch monitor in one process. */
#include <cJSON.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dock_cli.h"
#include "dock_exit.h"
#include "dock_opt.h"
#include "dock_limits.h"
#include "dock_output.h"
#include "dock_warnings.h"
#include "dock_refine.h"
#include "dock_run.h"
#include "dock_version.h"

typedef struct sim_opts {
  const char *out_dir;     /* --out DIR (NULL: no files) */
  const char *design_file; /* --design FILE (NULL: the controllers get the run's scenario) */
  bool plot, json;
  long long bench_runs; /* [-] --bench N (0: one run) */
} sim_opts;

#define SIM(field) .offset = offsetof(sim_opts, field)
static const dock_opt sim_flag_opts[] = {
    {.name = "design",
     .kind = DOCK_OPT_FILE,
     .arg = "FILE",
     SIM(design_file),
     .help = "configure the controllers from this scenario (the values the flight software\n"
             "holds) while the plant runs the one above (a study's draw: dock-explore --rerun)"},
    {.name = "out",
     .kind = DOCK_OPT_STRING,
     .arg = "DIR",
     SIM(out_dir),
     .help = "write DIR/trajectory.csv and DIR/summary.json (a DIR that holds a run's files is\n"
             "refused, exit 2: never overwritten)"},
    {.name = "plot", .kind = DOCK_OPT_FLAG, SIM(plot), .help = "also render DIR/*.png with gnuplot (needs --out)"},
    {.name = "json", .kind = DOCK_OPT_FLAG, SIM(json), .help = "print summary.json to stdout instead of the text summary"},
    {.name = "bench",
     .kind = DOCK_OPT_LLONG,
     .arg = "N",
     SIM(bench_runs),
     .min = 1,
     .max = 1e8,
     .what = "a count",
     .help = "run N times in-process without output; print timing as JSON"},
    {0}};

static const dock_opt_program sim_prog = {
    .name = "dock-sim",
    .synopsis = "[--scenario FILE] [--set NAME=VALUE]... [--design FILE] [--out DIR [--plot]] [--json] [--bench N]",
    .intro = "Runs plant, impedance controller and latch monitor in one process (default: the paper's case F).\n"};

static void print_text_summary(const dock_run_result *res)
{
  const dock_latch_summary *s = &res->summary;
  printf("verdict            %s\n", dock_latch_verdict_name(s->verdict));
  printf("U                  %.6g m/s (%s)\n", res->U, res->U_planned ? "planner's U_cmd" : "scenario");
  printf("contacts           %d (before latch: %d)\n", s->contacts, s->contacts_before_latch);
  if (s->has_t_first_contact) printf("t_first_contact    %.9f s\n", s->t_first_contact);
  if (s->has_t_latch) printf("t_latch            %.9f s\n", s->t_latch);
  if (s->has_u_rel_pre) printf("U_rel_pre          %.6g m/s\n", s->U_rel_pre);
  if (s->has_u_rel_post) printf("U_rel_post_first   %.6g m/s\n", s->U_rel_post_first);
  if (s->has_y3_peak) printf("y3 peak after #1   %.6g m\n", s->y3_peak_after_first_impact);
  printf("max_penetration    %.6g m\n", s->max_penetration);
  if (s->has_t_model_limit) printf("model limit at     %.9f s (penetration reached r3x)\n", s->t_model_limit);
  printf("samples            %lld (t_end %.3f s)\n", (long long)res->samples, res->t_end);
}

/* The user's limits, one line each: OK, FAILS or no limit given. */
static void print_limits(const dock_params *prm, const dock_run_result *res)
{
  dock_limit lim[DOCK_N_LIMITS];
  dock_limits_check(prm, res->U, &res->loads, lim);
  for (int i = 0; i < DOCK_N_LIMITS; i++) {
    char line[200];
    dock_limit_format(&lim[i], line, sizeof line);
    printf("limit %-12s %s\n", lim[i].name, line);
  }
}

static int run_bench(const dock_params *prm, long runs)
{
  static dock_plant pl;
  dock_error err = {{0}};
  dock_run_result res;
  dock_run_collector rec = {0};
  dock_run_sink sink = dock_run_collector_sink(&rec);
  if (dock_run(prm, &pl, &sink, &res, &err) != DOCK_OK) {
    fprintf(stderr, "dock-sim: %s\n", err.msg);
    return DOCK_EXIT_FAILURE;
  }
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  for (long i = 0; i < runs; i++) {
    if (dock_run(prm, &pl, NULL, &res, &err) != DOCK_OK) {
      fprintf(stderr, "dock-sim: %s\n", err.msg);
      return DOCK_EXIT_FAILURE;
    }
  }
  clock_gettime(CLOCK_MONOTONIC, &b);
  double sec = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
  cJSON *o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "runs", (double)runs);
  cJSON_AddNumberToObject(o, "seconds_per_run", sec / (double)runs);
  cJSON_AddNumberToObject(o, "samples", (double)res.samples);
  cJSON_AddStringToObject(o, "verdict", dock_latch_verdict_name(res.summary.verdict));
  cJSON *ev = cJSON_AddArrayToObject(o, "events");
  for (int i = 0; i < rec.n_events; i++) {
    cJSON *e = cJSON_CreateObject();
    cJSON_AddStringToObject(e, "kind", dock_plant_event_name(rec.events[i].kind));
    cJSON_AddNumberToObject(e, "t", rec.events[i].t);
    cJSON_AddItemToArray(ev, e);
  }
  char *text = cJSON_PrintUnformatted(o);
  printf("%s\n", text);
  free(text);
  cJSON_Delete(o);
  dock_run_collector_free(&rec);
  return DOCK_EXIT_OK;
}

/* The flags, the scenario and the --out check. @return DOCK_OPT_GO, or the exit status. */
static int parse(int argc, char **argv, sim_opts *o, dock_params *prm)
{
  dock_cli_scenario sc = {0};
  const dock_opt_table tables[] = {{dock_cli_scenario_opts, &sc}, {sim_flag_opts, o}, {dock_opt_standard, NULL}};
  int st = dock_opt_parse(&sim_prog, tables, 3, argc, argv, NULL);
  if (st != DOCK_OPT_GO) return st;
  if (o->plot && o->out_dir == NULL) {
    fprintf(stderr, "dock-sim: --plot needs --out DIR\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  dock_error err = {{0}};
  if (dock_cli_scenario_load(&sc, prm, &err) != DOCK_OK) {
    fprintf(stderr, "dock-sim: %s\n", err.msg);
    return DOCK_EXIT_BAD_INPUT;
  }
  /* never an overwritten output: a folder holding a run's files is refused before the run (a
   * trajectory.csv.tmp alone, which a killed dock-sim leaves, is no output and is replaced) */
  char what[200];
  if (o->out_dir != NULL && dock_run_dir_check(o->out_dir, what, sizeof what) != DOCK_RUN_DIR_FREE) {
    fprintf(stderr, "dock-sim: --out %s holds %s: refused, never overwritten (give a new folder)\n", o->out_dir, what);
    return DOCK_EXIT_BAD_INPUT;
  }
  return DOCK_OPT_GO;
}

/* plan = refine: the velocity comes from a simulation search; the run uses it as a given U,
 * the files describe the scenario as written (as dock-launch's recorder does). --design: the
 * controllers' scenario. @return DOCK_OPT_GO, or the exit status. */
static int plan_run(const sim_opts *o, const dock_params *prm, dock_params *run_prm, dock_params *design, bool *refined)
{
  dock_error err = {{0}};
  double U_refined;
  *run_prm = *prm;
  if (dock_refine_plan(prm, &U_refined, refined, &err) != DOCK_OK) {
    fprintf(stderr, "dock-sim: %s\n", err.msg);
    return DOCK_EXIT_FAILURE;
  }
  if (*refined) {
    run_prm->U = U_refined;
    run_prm->given[DOCK_DP_U] = true;
  }
  *design = *run_prm;
  if (o->design_file != NULL) {
    dock_params_defaults(design);
    if (dock_params_load_file(design, o->design_file, &err) != DOCK_OK || dock_params_finalize(design, &err) != DOCK_OK) {
      fprintf(stderr, "dock-sim: --design %s: %s\n", o->design_file, err.msg);
      return DOCK_EXIT_BAD_INPUT;
    }
  }
  return DOCK_OPT_GO;
}

/* The run's summary on stdout (JSON or text, the limits, the warnings on stderr). */
static void report(const sim_opts *o, const dock_params *prm, const dock_run_result *res, const dock_run_collector *rec,
                   int status)
{
  if (o->json) {
    cJSON *j = dock_summary_json(prm, res, rec->events, rec->n_events);
    char *text = cJSON_Print(j);
    printf("%s\n", text);
    free(text);
    cJSON_Delete(j);
    return;
  }
  print_text_summary(res);
  print_limits(prm, res);
  dock_warning w[DOCK_MAX_WARNINGS];
  int nw = dock_warnings(prm, &res->loads, w);
  for (int i = 0; i < nw; i++) fprintf(stderr, "dock-sim: warning: %s\n", w[i].text);
  if (o->out_dir != NULL && status == 0)
    printf("output             %s/trajectory.csv, %s/summary.json%s\n", o->out_dir, o->out_dir, o->plot ? " and *.png" : "");
}

/* One run, its files and its summary. @return the exit status. */
static int run_once(const sim_opts *o, const dock_params *prm, const dock_params *run_prm, const dock_params *design,
                    bool refined)
{
  static dock_plant pl; /* ~20 kB of matrices: kept off the stack */
  dock_error err = {{0}};
  dock_trajectory_writer traj;
  dock_run_collector rec = {0};
  if (o->out_dir != NULL) {
    if (dock_trajectory_open(&traj, o->out_dir, &err) != DOCK_OK) {
      fprintf(stderr, "dock-sim: %s\n", err.msg);
      return DOCK_EXIT_FAILURE;
    }
    rec.traj = &traj;
  }
  dock_run_sink sink = dock_run_collector_sink(&rec);
  dock_run_result res;
  int rc = dock_run_designed(run_prm, design, &pl, &sink, &res, &err);
  if (refined) res.U_planned = true;
  if (rc != DOCK_OK) {
    if (rec.traj) dock_trajectory_abort(rec.traj);
    fprintf(stderr, "dock-sim: %s\n", rec.err.msg[0] ? rec.err.msg : err.msg);
    dock_run_collector_free(&rec);
    return rc == DOCK_ERR_BAD_PARAM ? DOCK_EXIT_BAD_INPUT : DOCK_EXIT_FAILURE;
  }
  int status = DOCK_EXIT_OK;
  if (o->out_dir != NULL) {
    if (dock_trajectory_close(&traj, &err) != DOCK_OK ||
        dock_summary_write(o->out_dir, prm, &res, rec.events, rec.n_events, NULL, &err) != DOCK_OK ||
        (o->plot && dock_plot_render(o->out_dir, &err) != DOCK_OK)) {
      fprintf(stderr, "dock-sim: %s\n", err.msg);
      status = DOCK_EXIT_FAILURE;
    }
  }
  report(o, prm, &res, &rec, status);
  dock_run_collector_free(&rec);
  return status;
}

int main(int argc, char **argv)
{
  sim_opts o = {0};
  dock_params prm, run_prm, design;
  bool refined = false;
  int st = parse(argc, argv, &o, &prm);
  if (st == DOCK_OPT_GO) st = plan_run(&o, &prm, &run_prm, &design, &refined);
  if (st != DOCK_OPT_GO) return st;
  if (o.bench_runs > 0) return run_bench(&run_prm, (long)o.bench_runs);
  return run_once(&o, &prm, &run_prm, &design, refined);
}
