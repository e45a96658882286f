/* A node's health and end (dock_health.h). */
#include "dock_health.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>
#include <unistd.h>

#include "dock_endpoints.h"
#include "dock_mw_log.h"

static const char *state_name(Docking_HealthState s)
{
  switch (s) {
    case Docking_STARTING: return "STARTING";
    case Docking_WAITING: return "WAITING";
    case Docking_RUNNING: return "RUNNING";
    case Docking_DONE: return "DONE";
    case Docking_FAILED: return "FAILED";
  }
  return "?";
}

int dock_node_init(dock_node *n, const char *name, Docking_ComponentId component, const dock_node_opts *opt)
{
  char desc[PATH_MAX + 64];
  int rc = dock_node_open(n, name, component, opt, desc, sizeof desc);
  if (rc != DOCK_OK) return rc;
  n->health_writer = dock_node_writer(n, DOCK_T_COMPONENT_HEALTH);
  if (n->health_writer < 0) {
    dock_node_log(n, "cannot create the health writer");
    dds_delete(n->participant);
    n->participant = 0;
    return DOCK_ERR_IO;
  }
  char detail[PATH_MAX + 96];
  snprintf(detail, sizeof detail, "domain %d, docking %u, %s", opt->domain, (unsigned)opt->docking_id, desc);
  dock_node_health(n, Docking_STARTING, 0, 0.0, detail);
  return DOCK_OK;
}

void dock_node_health(dock_node *n, Docking_HealthState state, int64_t step, double t, const char *detail)
{
  Docking_ComponentHealth h;
  memset(&h, 0, sizeof h);
  h.docking_id = n->opt.docking_id;
  h.component = n->component;
  h.step = step;
  h.t = t;
  h.state = state;
  h.rejected_inputs = n->rejected_inputs;
  size_t len = detail ? strnlen(detail, sizeof h.detail - 1) : 0; /* cut to the IDL's bound */
  if (len > 0) memcpy(h.detail, detail, len);
  h.detail[len] = '\0';
  if (n->health_writer > 0) (void)dds_write(n->health_writer, &h);
  if (!n->state_published || state != n->state) {
    /* a failure at error priority (journalctl -p warning shows it); every other state is progress */
    dock_log_level level = state == Docking_FAILED ? DOCK_LOG_ERR : DOCK_LOG_INFO;
    if (detail && detail[0])
      dock_node_log_at(n, level, "%s (step %lld): %s", state_name(state), (long long)step, detail);
    else
      dock_node_log_at(n, level, "%s (step %lld)", state_name(state), (long long)step);
  }
  n->state = state;
  n->state_published = true;
}

int dock_node_finish(dock_node *n, int rc, int64_t step, double t, const char *done_detail)
{
  int status = 0;
  if (rc == DOCK_OK) {
    dock_node_health(n, Docking_DONE, step, t, done_detail);
  } else if (dock_node_stopping(n)) {
    if (dock_node_stop_signal())
      dock_node_log(n, "stopped by signal %d at step %lld", dock_node_stop_signal(), (long long)step);
    else
      dock_node_log(n, "stopped at step %lld", (long long)step);
    status = DOCK_EXIT_STOPPED;
  } else {
    dock_node_name_expiry(n);
    dock_node_health(n, Docking_FAILED, step, t, "see the log");
    status = rc == DOCK_ERR_BAD_PARAM ? DOCK_EXIT_BAD_INPUT : DOCK_EXIT_FAILURE;
  }
  dock_node_fini(n);
  return status;
}
