/* dock-impedance: the component in a process of its own. */
#include "dock_impedance_node.h"

int main(int argc, char **argv) { return dock_exec_main(&dock_impedance_component, argc, argv); }
