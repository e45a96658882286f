/**
 * @file dock_convert.h
 * @brief Field-by-field copies between the library structs and the IDL samples. No arithmetic:
 *        every double crosses DDS with its bits unchanged.

 * The checks of received samples are in dock_check.h.
 */
#ifndef DOCK_CONVERT_H
#define DOCK_CONVERT_H

#include "dock_design.h"
#include "dock_check.h"
#include "dock_sensors.h"
#include "docking.h"
#include "dock_latch_monitor.h"

void dock_conv_plan(const dock_design *d, Docking_ApproachPlan *s);
void dock_conv_status_from_summary(const dock_latch_summary *sum, Docking_LatchStatus *s);
void dock_conv_summary_from_status(const Docking_LatchStatus *s, dock_latch_summary *sum);
void dock_conv_edge_from_obs(const dock_latch_obs *o, Docking_LatchEdge *e);
void dock_conv_obs_from_edge(const Docking_LatchEdge *e, dock_latch_obs *o);
void dock_conv_truth_from_row(const dock_row *row, Docking_PlantTruth *s);
void dock_conv_row_from_truth(const Docking_PlantTruth *s, dock_row *row);
void dock_conv_event_to_sample(const dock_plant_event *ev, Docking_PlantEvent *s);
void dock_conv_event_from_sample(const Docking_PlantEvent *s, dock_plant_event *ev);

#endif
