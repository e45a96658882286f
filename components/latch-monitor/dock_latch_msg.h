/**
 * @file dock_latch_msg.h
 * @brief The latch monitor's messages: field-by-field copies between its summary and
 *        observations and the IDL's LatchStatus and LatchEdge (no arithmetic), and the check of a
 *        received LatchStatus that knows the monitor's verdicts.
 */
#ifndef DOCK_LATCH_MSG_H
#define DOCK_LATCH_MSG_H

#include "dock_check.h"
#include "dock_latch_monitor.h"
#include "docking.h"

void dock_conv_status_from_summary(const dock_latch_summary *sum, Docking_LatchStatus *s);
void dock_conv_summary_from_status(const Docking_LatchStatus *s, dock_latch_summary *sum);
void dock_conv_edge_from_obs(const dock_latch_obs *o, Docking_LatchEdge *e);
void dock_conv_obs_from_edge(const Docking_LatchEdge *e, dock_latch_obs *o);

/** Every field (dock_check_latch_status_fields), then the verdict, its name and what it implies. */
int dock_latch_check_status(const Docking_LatchStatus *s, const dock_sample_limits *l, dock_error *err);
/** The same in the generic form, for dock_input.check. */
int dock_latch_check_status_any(const void *s, const dock_sample_limits *l, dock_error *err);

#endif
