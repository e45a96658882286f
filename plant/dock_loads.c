/* Peak loads and strokes of a run (dock_loads.h). */
#include "dock_loads.h"

#include <math.h>
#include <string.h>

void dock_loads_init(dock_loads *l) { memset(l, 0, sizeof *l); }

void dock_loads_add(dock_loads *l, const dock_row *row, double l_t)
{
  double stroke = row->x[DOCK_PX2] - row->x[DOCK_PX1], defl = row->x[DOCK_PX4] - row->x[DOCK_PX3] - l_t;
  if (!l->any) {
    l->stroke_min = l->stroke_max = stroke;
    l->link_defl_min = l->link_defl_max = defl;
    l->y3_min = row->x[DOCK_PY3];
    l->any = true;
  }
  if (row->mode == DOCK_PLANT_CAPTURED)
    l->F_link_peak = fmax(l->F_link_peak, fabs(row->F_ix));
  else
    l->F_contact_peak = fmax(l->F_contact_peak, row->F_ix);
  l->F_c_peak = fmax(l->F_c_peak, fabs(row->F_c));
  l->stroke_min = fmin(l->stroke_min, stroke);
  l->stroke_max = fmax(l->stroke_max, stroke);
  l->link_defl_min = fmin(l->link_defl_min, defl);
  l->link_defl_max = fmax(l->link_defl_max, defl);
  l->y3_min = fmin(l->y3_min, row->x[DOCK_PY3]);
}
