/* The plant's messages (dock_plant_msg.h). */
#include "dock_plant_msg.h"

#include <string.h>

void dock_conv_truth_from_row(const dock_row *row, Docking_PlantTruth *s)
{
  s->step = row->k;
  s->t = row->t;
  memcpy(s->x, row->x, sizeof s->x);
  s->F_ix = row->F_ix;
  s->F_iy = row->F_iy;
  s->F_c = row->F_c;
  s->F_thr = row->F_thr;
  s->F_c_applied = row->F_c_applied;
  s->mode = (int32_t)row->mode;
  s->cmd_step = row->cmd_step;
}

void dock_conv_row_from_truth(const Docking_PlantTruth *s, dock_row *row)
{
  row->k = s->step;
  row->t = s->t;
  memcpy(row->x, s->x, sizeof row->x);
  row->F_ix = s->F_ix;
  row->F_iy = s->F_iy;
  row->F_c = s->F_c;
  row->F_thr = s->F_thr;
  row->F_c_applied = s->F_c_applied;
  row->mode = (dock_plant_mode)s->mode;
  row->cmd_step = s->cmd_step;
}

void dock_conv_event_to_sample(const dock_plant_event *ev, Docking_PlantEvent *s)
{
  s->kind = (int32_t)ev->kind;
  s->t = ev->t;
  memcpy(s->x, ev->x, sizeof s->x);
}

void dock_conv_event_from_sample(const Docking_PlantEvent *s, dock_plant_event *ev)
{
  ev->kind = (dock_plant_event_kind)s->kind;
  ev->t = s->t;
  memcpy(ev->x, s->x, sizeof ev->x);
}

_Static_assert(sizeof((Docking_PlantTruth *)0)->x / sizeof(double) == DOCK_PLANT_NX, "PlantTruth.x holds the plant's state");
_Static_assert(sizeof((Docking_PlantEvent *)0)->x / sizeof(double) == DOCK_PLANT_NX, "PlantEvent.x holds the plant's state");

int dock_plant_check_truth(const Docking_PlantTruth *s, const dock_sample_limits *l, dock_error *err)
{
  DOCK_CHK_TRY(dock_check_plant_truth_fields(s, l, err));
  dock_chk c = {"PlantTruth", (long long)s->step, l, err};
  if (s->mode != (int32_t)DOCK_PLANT_FREE && s->mode != (int32_t)DOCK_PLANT_CAPTURED)
    return dock_chk_refuse(&c, "mode = %d: not a dock_plant_mode", (int)s->mode);
  for (uint32_t i = 0; i < s->events._length; i++) {
    const Docking_PlantEvent *e = &s->events._buffer[i];
    if (e->kind < 0 || e->kind >= (int32_t)DOCK_PLANT_EV_KIND_COUNT)
      return dock_chk_refuse(&c, "events[%u].kind = %d: not a dock_plant_event_kind", (unsigned)i, (int)e->kind);
  }
  return DOCK_OK;
}

int dock_plant_check_truth_any(const void *s, const dock_sample_limits *l, dock_error *err)
{
  return dock_plant_check_truth((const Docking_PlantTruth *)s, l, err);
}
