/* dock-latch-monitor: the component in a process of its own. */
#include "dock_latch_monitor_node.h"

int main(int argc, char **argv) { return dock_exec_main(&dock_latch_monitor_component, argc, argv); }
