/** @file dock_latch_monitor_node.h
 *  @brief The latch-monitor component as the executor runs it (dds/dock_exec.h): a process of its
 *         own (dock_latch_monitor_main.c) or a thread of dock-launch --composed. */
#ifndef DOCK_LATCH_MONITOR_NODE_H
#define DOCK_LATCH_MONITOR_NODE_H

#include "dock_exec.h"

extern const dock_component dock_latch_monitor_component;

#endif
