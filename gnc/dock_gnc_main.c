/* dock-gnc: the component in a process of its own. */
#include "dock_gnc_node.h"

int main(int argc, char **argv) { return dock_exec_main(&dock_gnc_component, argc, argv); }
