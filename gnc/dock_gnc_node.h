/** @file dock_gnc_node.h
 *  @brief The gnc component as the executor runs it (dds/dock_exec.h): a process of its
 *         own (dock_gnc_main.c) or a thread of dock-launch --composed. */
#ifndef DOCK_GNC_NODE_H
#define DOCK_GNC_NODE_H

#include "dock_design.h"
#include "dock_exec.h"

extern const dock_component dock_gnc_component;

/** What dock-gnc publishes for the finalized scenario @p prm: the canonical ScenarioParams (its text
 *  checked to read back bit-exact, its hash) and the ApproachPlan computed from it (@p d the planner's
 *  analysis, @p refined: U refined by simulation). dock-replay publishes a changed scenario with it.
 *  @return DOCK_OK or a failure status with @p err set. */
int dock_gnc_scenario_and_plan(const dock_params *prm, uint32_t docking_id, Docking_ScenarioParams *scn,
                               Docking_ApproachPlan *plan, dock_design *d, bool *refined, dock_error *err);

#endif
