/**
 * @file study_compute.h
 * @brief Computations that more than one study's run makes (pure: no I/O).
 */
#ifndef STUDY_COMPUTE_H
#define STUDY_COMPUTE_H

#include <stdbool.h>

#include "dock_params.h"
#include "dock_status.h"

/**
 * [m/s] The velocity dock-sim flies for @p prm (finalized): U if given; else, with plan = refine,
 * the refine search's U_cmd (dock_refine_plan); else eq. 28's U_cmd. @p refined says which plan.
 */
int study_flown_velocity(const dock_params *prm, double *U, bool *refined, dock_error *err);

#endif
