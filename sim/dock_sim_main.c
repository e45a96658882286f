/* dock-sim: plant + impedance controller + latch monitor in one process. */
#include <cJSON.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dock_cli.h"
#include "dock_limits.h"
#include "dock_output.h"
#include "dock_warnings.h"
#include "dock_refine.h"
#include "dock_run.h"
#include "dock_version.h"

static void usage(FILE *out)
{
  fprintf(out,
          "usage: dock-sim [--scenario FILE] [--set NAME=VALUE]... [--design FILE] [--out DIR [--plot]] [--json] [--bench N]\n"
          "Runs plant, impedance controller and latch monitor in one process (default: the paper's case F).\n"
          "%s"
          "  --design FILE       configure the controllers from this scenario (the values the flight software\n"
          "                      holds) while the plant runs the one above (a study's draw: dock-explore --rerun)\n"
          "  --out DIR           write DIR/trajectory.csv and DIR/summary.json (a DIR that holds a run's files is\n"
          "                      refused, exit 2: never overwritten)\n"
          "  --plot              also render DIR/*.png with gnuplot (needs --out)\n"
          "  --json              print summary.json to stdout instead of the text summary\n"
          "  --bench N           run N times in-process without output; print timing as JSON\n"
          "  --version           print the version and the git revision, and exit\n",
          dock_cli_scenario_usage());
}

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
    return 1;
  }
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  for (long i = 0; i < runs; i++) {
    if (dock_run(prm, &pl, NULL, &res, &err) != DOCK_OK) {
      fprintf(stderr, "dock-sim: %s\n", err.msg);
      return 1;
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
  return 0;
}

static int run(int argc, char **argv)
{
  const char *out_dir = NULL, *design_file = NULL;
  bool plot = false, json = false;
  long bench_runs = 0;
  for (int i = 1; i < argc; i++) {
    int w = dock_cli_scenario_flag_width(argc, argv, i);
    if (w > 0) {
      i += w - 1;
      continue;
    }
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage(stdout);
      return 0;
    } else if (strcmp(argv[i], "--version") == 0) {
      dock_version_print("dock-sim");
      return 0;
    } else if (strcmp(argv[i], "--help-params") == 0) {
      dock_params_write_markdown(stdout);
      return 0;
    } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (strcmp(argv[i], "--design") == 0 && i + 1 < argc) {
      design_file = argv[++i];
    } else if (strcmp(argv[i], "--plot") == 0) {
      plot = true;
    } else if (strcmp(argv[i], "--json") == 0) {
      json = true;
    } else if (strcmp(argv[i], "--bench") == 0 && i + 1 < argc) {
      char *end;
      errno = 0;
      bench_runs = strtol(argv[++i], &end, 10);
      if (*end != '\0' || errno != 0 || bench_runs < 1 || bench_runs > 100000000) {
        fprintf(stderr, "dock-sim: --bench '%s': expected a count from 1 to 1e8\n", argv[i]);
        return DOCK_EXIT_BAD_INPUT;
      }
    } else {
      fprintf(stderr, "dock-sim: unknown or incomplete option '%s' (see --help)\n", argv[i]);
      return DOCK_EXIT_BAD_INPUT;
    }
  }
  if (plot && out_dir == NULL) {
    fprintf(stderr, "dock-sim: --plot needs --out DIR\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  dock_params prm;
  dock_error err = {{0}};
  if (dock_cli_load_scenario(argc, argv, &prm, &err) != DOCK_OK) {
    fprintf(stderr, "dock-sim: %s\n", err.msg);
    return DOCK_EXIT_BAD_INPUT;
  }
  /* never an overwritten output: a folder holding a run's files is refused before the run (a
   * trajectory.csv.tmp alone, which a killed dock-sim leaves, is no output and is replaced) */
  char what[200];
  if (out_dir != NULL && dock_run_dir_check(out_dir, what, sizeof what) != DOCK_RUN_DIR_FREE) {
    fprintf(stderr, "dock-sim: --out %s holds %s: refused, never overwritten (give a new folder)\n", out_dir, what);
    return DOCK_EXIT_BAD_INPUT;
  }
  /* plan = refine: the velocity comes from a simulation search; the run uses it as a given U,
   * the files describe the scenario as written (as dock-launch's recorder does). */
  dock_params run_prm = prm;
  double U_refined;
  bool refined;
  if (dock_refine_plan(&prm, &U_refined, &refined, &err) != DOCK_OK) {
    fprintf(stderr, "dock-sim: %s\n", err.msg);
    return 1;
  }
  if (refined) {
    run_prm.U = U_refined;
    run_prm.given[DOCK_DP_U] = true;
  }
  if (bench_runs > 0) return run_bench(&run_prm, bench_runs);
  dock_params design = run_prm;
  if (design_file != NULL) {
    dock_params_defaults(&design);
    if (dock_params_load_file(&design, design_file, &err) != DOCK_OK || dock_params_finalize(&design, &err) != DOCK_OK) {
      fprintf(stderr, "dock-sim: --design %s: %s\n", design_file, err.msg);
      return DOCK_EXIT_BAD_INPUT;
    }
  }

  static dock_plant pl; /* ~20 kB of matrices: kept off the stack */
  dock_trajectory_writer traj;
  dock_run_collector rec = {0};
  if (out_dir != NULL) {
    if (dock_trajectory_open(&traj, out_dir, &err) != DOCK_OK) {
      fprintf(stderr, "dock-sim: %s\n", err.msg);
      return 1;
    }
    rec.traj = &traj;
  }
  dock_run_sink sink = dock_run_collector_sink(&rec);
  dock_run_result res;
  int rc = dock_run_designed(&run_prm, &design, &pl, &sink, &res, &err);
  if (refined) res.U_planned = true;
  if (rc != DOCK_OK) {
    if (rec.traj) dock_trajectory_abort(rec.traj);
    fprintf(stderr, "dock-sim: %s\n", rec.err.msg[0] ? rec.err.msg : err.msg);
    dock_run_collector_free(&rec);
    return rc == DOCK_ERR_BAD_PARAM ? DOCK_EXIT_BAD_INPUT : 1;
  }
  int status = 0;
  if (out_dir != NULL) {
    if (dock_trajectory_close(&traj, &err) != DOCK_OK ||
        dock_summary_write(out_dir, &prm, &res, rec.events, rec.n_events, NULL, &err) != DOCK_OK ||
        (plot && dock_plot_render(out_dir, &err) != DOCK_OK)) {
      fprintf(stderr, "dock-sim: %s\n", err.msg);
      status = 1;
    }
  }
  if (json) {
    cJSON *o = dock_summary_json(&prm, &res, rec.events, rec.n_events);
    char *text = cJSON_Print(o);
    printf("%s\n", text);
    free(text);
    cJSON_Delete(o);
  } else {
    print_text_summary(&res);
    print_limits(&prm, &res);
    dock_warning w[DOCK_MAX_WARNINGS];
    int nw = dock_warnings(&prm, &res.loads, w);
    for (int i = 0; i < nw; i++) fprintf(stderr, "dock-sim: warning: %s\n", w[i].text);
    if (out_dir != NULL && status == 0)
      printf("output             %s/trajectory.csv, %s/summary.json%s\n", out_dir, out_dir,
             plot ? " and *.png" : "");
  }
  dock_run_collector_free(&rec);
  return status;
}

/* getopt_long first (common/dock_cli.h): --opt=value is --opt value */
int main(int argc, char **argv)
{
  static const struct option own[] = {
      {"out", required_argument, NULL, 0}, {"design", required_argument, NULL, 0}, {"bench", required_argument, NULL, 0}, {"plot", no_argument, NULL, 0},
      {"json", no_argument, NULL, 0}, {NULL, 0, NULL, 0}};
  const struct option *const tables[] = {own, dock_cli_scenario_options, NULL};
  return dock_cli_main("dock-sim", argc, argv, tables, run);
}
