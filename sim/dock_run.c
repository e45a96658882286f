/* One docking run in one process; the order of a period is documented in dock_run.h. */
#include "dock_run.h"

#include <math.h>
#include <string.h>

#include "dock_design.h"
#include "dock_guidance.h"
#include "dock_impedance.h"

int dock_run_approach_velocity(const dock_params *prm, double *U, bool *planned, dock_error *err)
{
  dock_design d;
  int rc = dock_design_compute(prm, &d, err);
  if (rc != DOCK_OK) return rc;
  *U = d.U_planned;
  *planned = !prm->given[DOCK_DP_U];
  return DOCK_OK;
}


static int observe(dock_latch_monitor *lm, const dock_latch_obs *o, dock_error *err)
{
  int rc = dock_latch_monitor_observe(lm, o);
  if (rc != DOCK_OK)
    return dock_fail(err, rc, "latch monitor refused an observation at t = %.9f s (%s)", o->t, dock_status_name(rc));
  return DOCK_OK;
}

int dock_run(const dock_params *prm, dock_plant *pl, const dock_run_sink *sink, dock_run_result *res, dock_error *err)
{
  return dock_run_designed(prm, prm, pl, sink, res, err);
}

int dock_run_designed(const dock_params *prm, const dock_params *design, dock_plant *pl, const dock_run_sink *sink,
                      dock_run_result *res, dock_error *err)
{
  memset(res, 0, sizeof *res);
  int rc = dock_run_approach_velocity(prm, &res->U, &res->U_planned, err);
  if (rc != DOCK_OK) return rc;
  if ((rc = dock_plant_init(pl, prm, err)) != DOCK_OK) return rc;
  double x0[DOCK_PLANT_NX];
  const bool guided = prm->approach == DOCK_APPROACH_GUIDED;
  if (guided)
    dock_plant_initial_state_guided(prm, x0);
  else
    dock_plant_initial_state_coast(prm, res->U, x0);
  if ((rc = dock_plant_reset(pl, x0, err)) != DOCK_OK) return rc;
  dock_impedance_config icfg;
  dock_impedance ctl;
  if ((rc = dock_impedance_config_from_params(design, &icfg, err)) != DOCK_OK) return rc;
  if ((rc = dock_impedance_init(&ctl, &icfg, err)) != DOCK_OK) return rc;
  dock_latch_monitor lm;
  if ((rc = dock_latch_monitor_init(&lm, prm->settle_time, err)) != DOCK_OK) return rc;
  dock_guidance gnc;
  if (guided) {
    dock_guidance_config gcfg;
    if ((rc = dock_guidance_config_from_params(design, res->U, &gcfg, err)) != DOCK_OK) return rc;
    if ((rc = dock_guidance_init(&gnc, &gcfg, err)) != DOCK_OK) return rc;
    dock_guidance_reset(&gnc);
  }

  dock_latch_obs obs;
  dock_sensor_latch_sample(pl, &obs);
  if ((rc = observe(&lm, &obs, err)) != DOCK_OK) return rc;
  const int64_t k_last = dock_params_last_sample(prm);
  dock_plant_step_report rep;
  dock_row row;
  for (int64_t k = 0;; k++) {
    dock_impedance_input sensed;
    dock_sensor_probe(pl, &sensed.extension, &sensed.extension_rate, &sensed.F_ix);
    double F_issued, F_applied;
    if ((rc = dock_impedance_step(&ctl, &sensed, &F_issued, &F_applied)) != DOCK_OK)
      return dock_fail(err, rc, "impedance controller refused its sensor sample at step %lld", (long long)k);
    double F_thr = 0.0;
    if (guided) {
      const dock_latch_summary *seen = dock_latch_monitor_summary(&lm);
      dock_guidance_input gin = {pl->x[DOCK_PX3] - pl->x[DOCK_PX2], dock_plant_u_rel(pl, pl->x),
                                 dock_guidance_latch_from_summary(seen->latched, seen->has_u_rel_post, seen->U_rel_post_first)};
      if ((rc = dock_guidance_step(&gnc, &gin, &F_thr)) != DOCK_OK)
        return dock_fail(err, rc, "guidance refused its navigation sample at step %lld", (long long)k);
    }
    dock_row_from_plant(pl, k, F_issued, F_applied, F_thr, &row);
    dock_loads_add(&res->loads, &row, prm->l_t);
    if (sink != NULL && sink->on_row != NULL && (rc = sink->on_row(sink->user, &row)) != DOCK_OK)
      return dock_fail(err, rc, "writing the row of step %lld failed", (long long)k);
    res->samples = k + 1;
    res->t_end = row.t;
    if (k == k_last || dock_latch_monitor_run_complete(&lm, k, prm->dt_control)) break;
    dock_plant_input in = {F_applied, F_thr};
    if ((rc = dock_plant_step(pl, &in, &rep, err)) != DOCK_OK) return rc;
    for (int i = 0; i < rep.n_events; i++) {
      if (sink != NULL && sink->on_event != NULL && (rc = sink->on_event(sink->user, &rep.events[i])) != DOCK_OK)
        return dock_fail(err, rc, "recording an event failed");
      if (dock_sensor_latch_edge(pl, &rep.events[i], &obs) && (rc = observe(&lm, &obs, err)) != DOCK_OK) return rc;
    }
    if (rep.ended) break;
    dock_sensor_latch_sample(pl, &obs);
    if ((rc = observe(&lm, &obs, err)) != DOCK_OK) return rc;
  }
  dock_latch_monitor_finish(&lm, res->t_end);
  res->summary = *dock_latch_monitor_summary(&lm);
  res->rejected_commands = pl->rejected_inputs;
  return DOCK_OK;
}
