/** @file dock_recorder_node.h
 *  @brief The recorder component as the executor runs it (dds/dock_exec.h): a process of its
 *         own (dock_recorder_main.c) or a thread of dock-launch --composed. */
#ifndef DOCK_RECORDER_NODE_H
#define DOCK_RECORDER_NODE_H

#include "dock_exec.h"

extern const dock_component dock_recorder_component;

#endif
