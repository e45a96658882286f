/* The plant's sensor models and the trajectory row (dock_sensors.h). */
#include "dock_sensors.h"

#include <string.h>

void dock_row_from_plant(const plant *pl, int64_t k, double F_c_issued, double F_c_applied, double F_thr, dock_row *row)
{
  row->k = k;
  row->t = plant_time(pl);
  memcpy(row->x, pl->x, sizeof row->x);
  plant_contact_force(pl, &row->F_ix, &row->F_iy);
  row->F_c = F_c_issued;
  row->F_thr = F_thr;
  row->F_c_applied = F_c_applied;
  row->mode = plant_mode_of(pl);
  row->cmd_step = k;
}

bool dock_sensor_latch_edge(const plant *pl, const plant_event *ev, latch_obs *obs)
{
  switch (ev->kind) {
    case PLANT_EV_CONTACT_BEGIN: obs->kind = LATCH_OBS_CONTACT_BEGIN; break;
    case PLANT_EV_CONTACT_END: obs->kind = LATCH_OBS_CONTACT_END; break;
    case PLANT_EV_CAPTURE: obs->kind = LATCH_OBS_CAPTURE; break;
    case PLANT_EV_MODEL_LIMIT: obs->kind = LATCH_OBS_MODEL_LIMIT; break;
    case PLANT_EV_P_MAX: obs->kind = LATCH_OBS_P_MAX; break;
    case PLANT_EV_Y3_MAX: obs->kind = LATCH_OBS_Y3_MAX; break;
    default: return false; /* force-zero instants change the plant, not the latch state */
  }
  obs->t = ev->t;
  obs->p = ev->x[PX2] - ev->x[PX3];
  obs->y3 = ev->x[PY3];
  obs->u_rel = plant_u_rel(pl, ev->x);
  return true;
}

void dock_sensor_latch_sample(const plant *pl, latch_obs *obs)
{
  obs->kind = LATCH_OBS_SAMPLE;
  obs->t = plant_time(pl);
  obs->p = pl->x[PX2] - pl->x[PX3];
  obs->y3 = pl->x[PY3];
  obs->u_rel = plant_u_rel(pl, pl->x);
}

void dock_sensor_probe(const plant *pl, double *extension, double *extension_rate, double *F_ix)
{
  double fy;
  *extension = pl->x[PX2] - pl->x[PX1];
  *extension_rate = pl->x[PV2] - pl->x[PV1];
  plant_contact_force(pl, F_ix, &fy);
  *F_ix += pl->load_cell_bias;
}
