/**
 * @file dock_gnc_msg.h
 * @brief The GNC's messages: the design as an ApproachPlan sample, field by field (no arithmetic).
 */
#ifndef DOCK_GNC_MSG_H
#define DOCK_GNC_MSG_H

#include "dock_design.h"
#include "docking.h"

void dock_conv_plan(const dock_design *d, Docking_ApproachPlan *s);

#endif
