/* dock-consumer SCENARIO OUT_DIR: dock-sim's run, written by a program outside the project
 * through the installed headers and libraries only. Its trajectory.csv and summary.json must be
 * byte-identical to dock-sim's on the same scenario (tests/install/install_test.sh), and the
 * planner (ImpactDocking::gnc) must give the figures dock-design prints. */
#include <stdio.h>
#include <stdlib.h>

#include <impact_docking/dock_design.h>
#include <impact_docking/dock_exit.h>
#include <impact_docking/dock_latch_monitor.h> /* dock_latch_verdict_name */
#include <impact_docking/dock_output.h>
#include <impact_docking/dock_plant.h> /* dock_plant, dock_plant_event */
#include <impact_docking/dock_run.h>
#include <impact_docking/dock_version.h>

typedef struct rec {
  dock_trajectory_writer w;
  dock_plant_event ev[256];
  int n_ev;
  dock_error err;
} rec;

static int on_row(void *u, const dock_row *row)
{
  rec *r = u;
  return dock_trajectory_write(&r->w, row, &r->err);
}

static int on_event(void *u, const dock_plant_event *ev)
{
  rec *r = u;
  if (r->n_ev < 256) r->ev[r->n_ev++] = *ev;
  return DOCK_OK;
}

int main(int argc, char **argv)
{
  if (argc != 3) {
    fprintf(stderr, "usage: dock-consumer SCENARIO OUT_DIR (installed scenarios: %s)\n", DOCK_SCENARIO_DIR);
    return DOCK_EXIT_BAD_INPUT;
  }
  static dock_params prm;
  static dock_plant pl;
  static rec r;
  dock_error err = {{0}};
  dock_params_defaults(&prm);
  if (dock_params_load_file(&prm, argv[1], &err) != DOCK_OK || dock_params_finalize(&prm, &err) != DOCK_OK) {
    fprintf(stderr, "dock-consumer: %s\n", err.msg);
    return DOCK_EXIT_BAD_INPUT;
  }
  dock_design d;
  if (dock_design_compute(&prm, &d, &err) != DOCK_OK) {
    fprintf(stderr, "dock-consumer: %s\n", err.msg);
    return DOCK_EXIT_FAILURE;
  }
  if (dock_trajectory_open(&r.w, argv[2], &err) != DOCK_OK) {
    fprintf(stderr, "dock-consumer: %s\n", err.msg);
    return DOCK_EXIT_FAILURE;
  }
  dock_run_sink sink = {&r, on_row, on_event};
  dock_run_result res;
  if (dock_run(&prm, &pl, &sink, &res, &err) != DOCK_OK || dock_trajectory_close(&r.w, &err) != DOCK_OK ||
      dock_summary_write(argv[2], &prm, &res, r.ev, r.n_ev, NULL, &err) != DOCK_OK) {
    fprintf(stderr, "dock-consumer: %s\n", r.err.msg[0] ? r.err.msg : err.msg);
    return DOCK_EXIT_FAILURE;
  }
  printf("library %s (git %s)\n", dock_version(), dock_git_revision());
  printf("verdict %s contacts %d U %.17g U_required %.17g\n", dock_latch_verdict_name(res.summary.verdict), res.summary.contacts,
         res.U, dock_design_U_required(&d));
  return DOCK_EXIT_OK;
}
