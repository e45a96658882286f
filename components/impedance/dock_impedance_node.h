/** @file dock_impedance_node.h
 *  @brief The impedance component as the executor runs it (dds/dock_exec.h): a process of its
 *         own (dock_impedance_main.c) or a thread of dock-launch --composed. */
#ifndef DOCK_IMPEDANCE_NODE_H
#define DOCK_IMPEDANCE_NODE_H

#include "dock_exec.h"

extern const dock_component dock_impedance_component;

#endif
