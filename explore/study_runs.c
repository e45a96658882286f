/* One study run again, in full (study_runs.h). */
#include "study_runs.h"

#include <stdio.h>
#include <stdlib.h>

#include "dock_output.h"
#include "dock_scenario_text.h"

/* A scenario as the canonical INI text, bit-exact, written whole or not at all. */
static int write_scenario(const char *dir, const char *file, const dock_params *p, dock_error *err)
{
  static char text[16384];
  int rc = dock_scenario_to_text(p, text, sizeof text, err);
  if (rc != DOCK_OK) return rc;
  char path[1100];
  snprintf(path, sizeof path, "%s/%s", dir, file);
  return dock_write_file_atomic(path, text, err);
}

int dock_study_keep_run(const dock_study_draws *d, long i, const char *dir, dock_plant *pl, dock_run_result *res, char *cmd,
                        size_t cmd_len, dock_error *err)
{
  dock_params truth;
  int rc = dock_disperse(d->nominal, d->disp, d->n_disp, d->seed, (uint64_t)i, &truth, NULL, err);
  if (rc != DOCK_OK || (rc = dock_make_dir(dir, err)) != DOCK_OK) return rc;
  if ((rc = write_scenario(dir, "scenario.ini", &truth, err)) != DOCK_OK ||
      (rc = write_scenario(dir, "design.ini", d->nominal, err)) != DOCK_OK)
    return rc;
  dock_trajectory_writer traj;
  if ((rc = dock_trajectory_open(&traj, dir, err)) != DOCK_OK) return rc;
  dock_run_collector k = {&traj, NULL, 0, 0, {{0}}};
  dock_run_sink sink = dock_run_collector_sink(&k);
  dock_run_result r;
  rc = dock_run_designed(&truth, d->nominal, pl, &sink, &r, err);
  if (rc != DOCK_OK) {
    dock_trajectory_abort(&traj);
    if (k.err.msg[0]) *err = k.err;
  } else if ((rc = dock_trajectory_close(&traj, err)) == DOCK_OK) {
    rc = dock_summary_write(dir, &truth, &r, k.events, k.n_events, NULL, err);
  }
  dock_run_collector_free(&k);
  if (rc == DOCK_OK && res != NULL) *res = r;
  snprintf(cmd, cmd_len, "dock-sim --scenario %s/scenario.ini --design %s/design.ini --out %s/dock-sim", dir, dir, dir);
  return rc;
}
