/* What a component asks of its executor (dock_exec.h): the executor's state stays in
 * dock_exec_impl.h, and a node reads and changes it only through these. Each is a read or a
 * store: no DDS call, no allocation, so the control step costs what it did with the fields. */
#include "dock_exec_impl.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>


/* ---- The run ---- */

const dock_params *dock_exec_params(const dock_exec *x) { return &x->prm; }

uint64_t dock_exec_scenario_hash(const dock_exec *x) { return x->hash; }

void dock_exec_set_scenario_hash(dock_exec *x, uint64_t hash) { x->hash = hash; }

const Docking_ApproachPlan *dock_exec_plan(const dock_exec *x) { return &x->plan; }

const dock_node_opts *dock_exec_options(const dock_exec *x) { return &x->n.opt; }

/* The commands are checked against the limits at dispatch (dock_check.h): they follow the lowered
 * F_c_max, as the plant's guards do. */
void dock_exec_lower_actuator_limit(dock_exec *x, double F_c_max_N)
{
  x->prm.F_c_max = F_c_max_N;
  dock_sample_limits_from_params(&x->prm, x->n.opt.docking_id, &x->lim);
}

/* ---- The sample being handled ---- */

int64_t dock_exec_taken_ns(const dock_exec *x) { return x->taken_ns; }

int64_t dock_exec_source_ns(const dock_exec *x) { return x->source_ns; }

dds_instance_handle_t dock_exec_publication(const dock_exec *x) { return x->publication; }

void dock_exec_count_rejected(dock_exec *x) { x->n.rejected_inputs++; }

int64_t dock_exec_rejected_inputs(const dock_exec *x) { return x->n.rejected_inputs; }

/* ---- The round and its clock ---- */

int64_t dock_exec_now_ns(const dock_exec *x) { return x->now_ns; }

void dock_exec_wake_at_ns(dock_exec *x, int64_t t_ns) { x->wake_ns = t_ns; }

void dock_exec_set_clock_step(dock_exec *x, int64_t step) { x->clock_step = step; }

bool dock_exec_inputs_left(const dock_exec *x) { return x->inputs_left; }

bool dock_exec_run_over(const dock_exec *x) { return x->pacer.ended; }

int64_t dock_exec_pacer_away_since_ns(const dock_exec *x) { return x->pacer.gone_ns; }

bool dock_exec_stopping(const dock_exec *x) { return dock_node_stopping(&x->n); }

dock_end dock_exec_end(const dock_exec *x) { return x->end; }

/* ---- Start, outputs, log and health ---- */

int dock_exec_set_start_peers(dock_exec *x, const Docking_ComponentId *peers, int n)
{
  if (n < 0 || n > DOCK_EXEC_MAX_START_PEERS) return DOCK_ERR_BAD_PARAM;
  memcpy(x->start_peers, peers, (size_t)n * sizeof *peers);
  x->n_start_peers = n;
  return DOCK_OK;
}

void dock_exec_set_running_detail(dock_exec *x, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(x->running_detail, sizeof x->running_detail, fmt, ap);
  va_end(ap);
}

dds_entity_t dock_exec_writer(const dock_exec *x, dock_topic_id topic) { return x->out[topic]; }

int dock_exec_publish_fault(dock_exec *x, Docking_FaultKind kind, Docking_ComponentId component, int64_t step, double t_s,
                            bool active, bool contact_begun, double detect_ms, const char *detail)
{
  return dock_fault_publish(&x->n, x->out[DOCK_T_FAULT_REPORT], kind, component, step, t_s, active, contact_begun, detect_ms,
                            detail);
}

void dock_exec_log(const dock_exec *x, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  dock_log_vwrite(x->n.name, DOCK_LOG_INFO, fmt, ap);
  va_end(ap);
}

void dock_exec_log_at(const dock_exec *x, dock_log_level level, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  dock_log_vwrite(x->n.name, level, fmt, ap);
  va_end(ap);
}

void dock_exec_health(dock_exec *x, Docking_HealthState state, int64_t step, double t_s, const char *detail)
{
  dock_node_health(&x->n, state, step, t_s, detail);
}
