/*
 * dock-plant-guard-only: dock-plant with its first barrier against an ActuatorCommand's force out
 * of the way, so that a DDS-level test reaches the second, the command guard's actuator limit
 * (plant/command-guard). The plant's sample check bounds |F_c_issued| and |F_c_applied| by the
 * run's F_c_max, the guard's own bound: over DDS the guard's limit is never the one that refuses.
 * Here that check keeps every other field and bounds the forces by the sanity bound
 * DOCK_SAMPLE_MAX_ABS only, so the guard judges the real controller's commands by itself. Made by
 * the linker (-Wl,--wrap=dock_exec_input_add): the plant's code is otherwise dock-plant's, and a
 * command within the limit is applied as dock-plant applies it.
 */
#include <math.h>

#include "dock_plant_node.h"

int __real_dock_exec_input_add(dock_exec *x, const dock_input *in);
int __wrap_dock_exec_input_add(dock_exec *x, const dock_input *in);

/* The framework's check of ActuatorCommand with no force limit but the sanity bound */
static int command_check_no_force_limit(const void *s, const dock_sample_limits *l, dock_error *err)
{
  dock_sample_limits wide = *l;
  wide.F_c_max = HUGE_VAL;
  return dock_check_actuator_command(s, &wide, err);
}

int __wrap_dock_exec_input_add(dock_exec *x, const dock_input *in)
{
  dock_input d = *in;
  if (d.topic == DOCK_T_ACTUATOR_COMMAND && d.check == NULL) d.check = command_check_no_force_limit;
  return __real_dock_exec_input_add(x, &d);
}

int main(int argc, char **argv) { return dock_exec_main(&dock_plant_component, argc, argv); }
