/**
 * @file dock_loads.h
 * @brief What a design review reads off a run: its peak loads and strokes (issue 15, item 5).
 *
 * Accumulated from the rows of a run, so that dock-sim and the recorder (from the PlantTruth rows
 * it receives) compute the same doubles and write the same summary.json. Only extrema are kept:
 * a row seen twice (a restarted recorder's durable replay) changes nothing. Pure C.
 */
#ifndef DOCK_LOADS_H
#define DOCK_LOADS_H

#include <stdbool.h>

#include "dock_sensors.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct dock_loads {
  bool any;              /**< [-] a row was added */
  double F_contact_peak; /**< [N] largest contact force F_ix before the capture (the impacts) */
  double F_link_peak;    /**< [N] largest |F_ix| of the capture link, once captured (0 if never) */
  double F_c_peak;       /**< [N] largest |F_c| the controller issued */
  double stroke_min;     /**< [m] smallest arm stroke x2 - x1 */
  double stroke_max;     /**< [m] largest arm stroke x2 - x1 */
  double link_defl_min;  /**< [m] smallest drogue-link deflection x4 - x3 - l_t (< 0: compressed) */
  double link_defl_max;  /**< [m] largest drogue-link deflection */
  double y3_min;         /**< [m] lowest pawl position (its rest is -r2y) */
} dock_loads;

void dock_loads_init(dock_loads *l);
/** One row of the run; @p l_t [m] is the drogue-base link's free length. */
void dock_loads_add(dock_loads *l, const dock_row *row, double l_t);

#ifdef __cplusplus
}
#endif
#endif
