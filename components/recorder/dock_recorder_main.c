/* dock-recorder: the component in a process of its own. */
#include "dock_recorder_node.h"

int main(int argc, char **argv) { return dock_exec_main(&dock_recorder_component, argc, argv); }
