/* One docking run in one process; the order of a period is documented in dock_run.h. */
#include "dock_run.h"

#include <math.h>
#include <string.h>

#include "approach_guidance.h"
#include "dock_design.h"
#include "impedance.h"

int dock_run_approach_velocity(const dock_params *prm, double *U, bool *planned, dock_error *err)
{
  dock_design d;
  int rc = dock_design_compute(prm, &d, err);
  if (rc != DOCK_OK) return rc;
  *U = d.U_planned;
  *planned = !prm->given[DP_U];
  return DOCK_OK;
}





static int observe(latch_monitor *lm, const latch_obs *o, dock_error *err)
{
  int rc = latch_monitor_observe(lm, o);
  if (rc != DOCK_OK)
    return dock_fail(err, rc, "latch monitor refused an observation at t = %.9f s (%s)", o->t, dock_status_name(rc));
  return DOCK_OK;
}

int dock_run(const dock_params *prm, plant *pl, const dock_run_sink *sink, dock_run_result *res, dock_error *err)
{
  return dock_run_designed(prm, prm, pl, sink, res, err);
}

int dock_run_designed(const dock_params *prm, const dock_params *design, plant *pl, const dock_run_sink *sink,
                      dock_run_result *res, dock_error *err)
{
  memset(res, 0, sizeof *res);
  int rc = dock_run_approach_velocity(prm, &res->U, &res->U_planned, err);
  if (rc != DOCK_OK) return rc;
  if ((rc = plant_init(pl, prm, err)) != DOCK_OK) return rc;
  double x0[PLANT_NX];
  const bool guided = prm->approach == DOCK_APPROACH_GUIDED;
  if (guided)
    plant_initial_state_guided(prm, x0);
  else
    plant_initial_state_coast(prm, res->U, x0);
  if ((rc = plant_reset(pl, x0, err)) != DOCK_OK) return rc;
  impedance_config icfg;
  impedance ctl;
  if ((rc = impedance_config_from_params(design, &icfg, err)) != DOCK_OK) return rc;
  if ((rc = impedance_init(&ctl, &icfg, err)) != DOCK_OK) return rc;
  latch_monitor lm;
  if ((rc = latch_monitor_init(&lm, prm->settle_time, err)) != DOCK_OK) return rc;
  guidance gnc;
  if (guided) {
    guidance_config gcfg;
    if ((rc = guidance_config_from_params(design, res->U, &gcfg, err)) != DOCK_OK) return rc;
    if ((rc = guidance_init(&gnc, &gcfg, err)) != DOCK_OK) return rc;
    guidance_reset(&gnc);
  }

  latch_obs obs;
  dock_sensor_latch_sample(pl, &obs);
  if ((rc = observe(&lm, &obs, err)) != DOCK_OK) return rc;
  const int64_t k_last = dock_params_last_sample(prm);
  plant_step_report rep;
  dock_row row;
  for (int64_t k = 0;; k++) {
    impedance_input sensed;
    dock_sensor_probe(pl, &sensed.extension, &sensed.extension_rate, &sensed.F_ix);
    double F_issued, F_applied;
    if ((rc = impedance_step(&ctl, &sensed, &F_issued, &F_applied)) != DOCK_OK)
      return dock_fail(err, rc, "impedance controller refused its sensor sample at step %lld", (long long)k);
    double F_thr = 0.0;
    if (guided) {
      const latch_summary *seen = latch_monitor_summary(&lm);
      guidance_input gin = {pl->x[PX3] - pl->x[PX2], plant_u_rel(pl, pl->x),
                            guidance_latch_from_summary(seen->latched, seen->has_u_rel_post, seen->U_rel_post_first)};
      if ((rc = guidance_step(&gnc, &gin, &F_thr)) != DOCK_OK)
        return dock_fail(err, rc, "guidance refused its navigation sample at step %lld", (long long)k);
    }
    dock_row_from_plant(pl, k, F_issued, F_applied, F_thr, &row);
    dock_loads_add(&res->loads, &row, prm->l_t);
    if (sink != NULL && sink->on_row != NULL && (rc = sink->on_row(sink->user, &row)) != DOCK_OK)
      return dock_fail(err, rc, "writing the row of step %lld failed", (long long)k);
    res->samples = k + 1;
    res->t_end = row.t;
    if (k == k_last || latch_monitor_run_complete(&lm, k, prm->dt_control)) break;
    plant_input in = {F_applied, F_thr};
    if ((rc = plant_step(pl, &in, &rep, err)) != DOCK_OK) return rc;
    for (int i = 0; i < rep.n_events; i++) {
      if (sink != NULL && sink->on_event != NULL && (rc = sink->on_event(sink->user, &rep.events[i])) != DOCK_OK)
        return dock_fail(err, rc, "recording an event failed");
      if (dock_sensor_latch_edge(pl, &rep.events[i], &obs) && (rc = observe(&lm, &obs, err)) != DOCK_OK) return rc;
    }
    if (rep.ended) break;
    dock_sensor_latch_sample(pl, &obs);
    if ((rc = observe(&lm, &obs, err)) != DOCK_OK) return rc;
  }
  latch_monitor_finish(&lm, res->t_end);
  res->summary = *latch_monitor_summary(&lm);
  res->rejected_commands = pl->rejected_inputs;
  return DOCK_OK;
}
