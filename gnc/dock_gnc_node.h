/** @file dock_gnc_node.h
 *  @brief The gnc component as the executor runs it (dds/dock_exec.h): a process of its
 *         own (dock_gnc_main.c) or a thread of dock-launch --composed. */
#ifndef DOCK_GNC_NODE_H
#define DOCK_GNC_NODE_H

#include "dock_exec.h"

extern const dock_component dock_gnc_component;

#endif
