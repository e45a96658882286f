/** @file dock_plant_node.h
 *  @brief The plant component as the executor runs it (dds/dock_exec.h): a process of its
 *         own (dock_plant_main.c) or a thread of dock-launch --composed. */
#ifndef DOCK_PLANT_NODE_H
#define DOCK_PLANT_NODE_H

#include "dock_exec.h"

extern const dock_component dock_plant_component;

#endif
