/* Computations that more than one study's run makes (study_compute.h). */
#include "study_compute.h"

#include "dock_refine.h"
#include "dock_run.h"

int study_flown_velocity(const dock_params *prm, double *U, bool *refined, dock_error *err)
{
  bool planned;
  int rc = dock_run_approach_velocity(prm, U, &planned, err); /* U given, or eq. 28's U_cmd */
  if (rc != DOCK_OK) return rc;
  return dock_refine_plan(prm, U, refined, err); /* plan = refine replaces it, as in dock-sim */
}
