/* The plant's sensor models and the trajectory row (dock_sensors.h). */
#include "dock_sensors.h"

#include <string.h>

void dock_row_from_plant(const dock_plant *pl, int64_t k, double F_c_issued, double F_c_applied, double F_thr, dock_row *row)
{
  row->k = k;
  row->t = dock_plant_time(pl);
  memcpy(row->x, pl->x, sizeof row->x);
  dock_plant_contact_force(pl, &row->F_ix, &row->F_iy);
  row->F_c = F_c_issued;
  row->F_thr = F_thr;
  row->F_c_applied = F_c_applied;
  row->mode = dock_plant_mode_of(pl);
  row->cmd_step = k;
}

bool dock_sensor_latch_edge(const dock_plant *pl, const dock_plant_event *ev, dock_latch_obs *obs)
{
  switch (ev->kind) {
    case DOCK_PLANT_EV_CONTACT_BEGIN: obs->kind = DOCK_LATCH_OBS_CONTACT_BEGIN; break;
    case DOCK_PLANT_EV_CONTACT_END: obs->kind = DOCK_LATCH_OBS_CONTACT_END; break;
    case DOCK_PLANT_EV_CAPTURE: obs->kind = DOCK_LATCH_OBS_CAPTURE; break;
    case DOCK_PLANT_EV_MODEL_LIMIT: obs->kind = DOCK_LATCH_OBS_MODEL_LIMIT; break;
    case DOCK_PLANT_EV_P_MAX: obs->kind = DOCK_LATCH_OBS_P_MAX; break;
    case DOCK_PLANT_EV_Y3_MAX: obs->kind = DOCK_LATCH_OBS_Y3_MAX; break;
    default: return false; /* force-zero instants change the plant, not the latch state */
  }
  obs->t = ev->t;
  obs->p = ev->x[DOCK_PX2] - ev->x[DOCK_PX3];
  obs->y3 = ev->x[DOCK_PY3];
  obs->u_rel = dock_plant_u_rel(pl, ev->x);
  return true;
}

void dock_sensor_latch_sample(const dock_plant *pl, dock_latch_obs *obs)
{
  obs->kind = DOCK_LATCH_OBS_SAMPLE;
  obs->t = dock_plant_time(pl);
  obs->p = pl->x[DOCK_PX2] - pl->x[DOCK_PX3];
  obs->y3 = pl->x[DOCK_PY3];
  obs->u_rel = dock_plant_u_rel(pl, pl->x);
}

void dock_sensor_probe(const dock_plant *pl, double *extension, double *extension_rate, double *F_ix)
{
  double fy;
  *extension = pl->x[DOCK_PX2] - pl->x[DOCK_PX1];
  *extension_rate = pl->x[DOCK_PV2] - pl->x[DOCK_PV1];
  dock_plant_contact_force(pl, F_ix, &fy);
  *F_ix += pl->load_cell_bias;
}
