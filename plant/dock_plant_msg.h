/**
 * @file dock_plant_msg.h
 * @brief The plant's messages: field-by-field copies between its rows and events and the IDL's
 *        PlantTruth (no arithmetic: every double crosses DDS with its bits unchanged), and the
 *        check of a received PlantTruth that knows the plant's modes and event kinds.
 */
#ifndef DOCK_PLANT_MSG_H
#define DOCK_PLANT_MSG_H

#include "dock_check.h"
#include "dock_sensors.h"
#include "docking.h"

void dock_conv_truth_from_row(const dock_row *row, Docking_PlantTruth *s);
void dock_conv_row_from_truth(const Docking_PlantTruth *s, dock_row *row);
void dock_conv_event_to_sample(const dock_plant_event *ev, Docking_PlantEvent *s);
void dock_conv_event_from_sample(const Docking_PlantEvent *s, dock_plant_event *ev);

/** Every field (dock_check_plant_truth_fields), then the mode and each event's kind. */
int dock_plant_check_truth(const Docking_PlantTruth *s, const dock_sample_limits *l, dock_error *err);
/** The same in the generic form, for dock_input.check. */
int dock_plant_check_truth_any(const void *s, const dock_sample_limits *l, dock_error *err);

#endif
