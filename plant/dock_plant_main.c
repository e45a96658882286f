/* dock-plant: the component in a process of its own. */
#include "dock_plant_node.h"

int main(int argc, char **argv) { return dock_exec_main(&dock_plant_component, argc, argv); }
