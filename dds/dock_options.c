/* The common flags (dock_options.h). */
#include "dock_options.h"

#include <string.h>

#include "dock_qos.h"

void dock_node_opts_defaults(dock_node_opts *o)
{
  memset(o, 0, sizeof *o);
  o->domain = 0;
  o->time_mode = DOCK_TIME_LOCKSTEP;
  o->docking_id = 1;
  o->startup_timeout = 30;
  o->step_timeout = 10;
  o->lease_ms = DOCK_QOS_LEASE_MS;
  o->deadline_ms = DOCK_QOS_DEADLINE_MS;
}
