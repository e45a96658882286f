/*
 * dock-impedance: the impedance controller library (dock_impedance_step) as a component.
 * ProbeSensor (joint encoder, load cell) in, ActuatorCommand out, one per sample; the run is
 * over when the plant disposes its sensors.
 */
#include "dock_impedance_node.h"

#include <stdio.h>
#include <string.h>

#include "dock_impedance.h"

typedef struct imp_node {
  dock_impedance ctl;
  int64_t last_step;                /* [-] step of the last command */
  double last_issued, last_applied; /* [N] held when a sensor sample is refused */
} imp_node;

/* One sample: one command. A refused sample (out of range, NaN) issues no new command: the last
 * one is sent again for this step, so the plant keeps its actuator where it was. */
static int on_probe(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  imp_node *in = self;
  const Docking_ProbeSensor *s = sample;
  double issued = in->last_issued, applied = in->last_applied;
  /* Joined a run under way (a restart): with no delay the controller is memoryless and answers
   * the sample as its predecessor would have; a delay line starts empty, as at step 0. */
  if (in->last_step < 0 && s->step > 0 && in->ctl.cfg.delay_steps > 0)
    dock_exec_log(x,
                  "restarted at step %lld with control_delay_steps = %d: the delay line starts empty, so the "
                  "next %d commands apply 0 N (an uninterrupted controller would apply its earlier ones)",
                  (long long)s->step, in->ctl.cfg.delay_steps, in->ctl.cfg.delay_steps);
  if (refused == NULL) { /* a refused one was logged and counted by the executor */
    dock_impedance_input u = {s->extension, s->extension_rate, s->F_ix};
    if (dock_impedance_step(&in->ctl, &u, &issued, &applied) != DOCK_OK) {
      dock_exec_count_rejected(x);
      dock_exec_log(x, "step %lld: the controller refused its sample; repeating the last command", (long long)s->step);
      issued = in->last_issued;
      applied = in->last_applied;
    }
  }
  in->last_issued = issued;
  in->last_applied = applied;
  in->last_step = s->step;
  Docking_ActuatorCommand c = {
      .docking_id = dock_exec_options(x)->docking_id, .step = s->step, .t = s->t, .F_c_issued = issued, .F_c_applied = applied};
  return dock_exec_write(x, DOCK_T_ACTUATOR_COMMAND, &c, s->step);
}

static int declare(void *self, dock_exec *x)
{
  (void)self;
  const dock_input probe = {DOCK_T_PROBE_SENSOR, DOCK_IN_PACER | DOCK_IN_REQUIRED, on_probe, NULL};
  int rc = dock_exec_input_add(x, &probe);
  (void)dock_exec_output(x, DOCK_T_ACTUATOR_COMMAND, true);
  return rc;
}

static int configure(void *self, dock_exec *x)
{
  imp_node *in = self;
  dock_error err = {{0}};
  dock_impedance_config cfg;
  int rc;
  if ((rc = dock_impedance_config_from_params(dock_exec_params(x), &cfg, &err)) != DOCK_OK ||
      (rc = dock_impedance_init(&in->ctl, &cfg, &err)) != DOCK_OK) {
    dock_exec_log(x, "%s", err.msg);
    return rc;
  }
  in->last_step = -1;
  /* the planner's gains (ApproachPlan) and the controller's are one formula: they must agree */
  const Docking_ApproachPlan *plan = dock_exec_plan(x);
  if (memcmp(&cfg.k_p, &plan->k_p, sizeof cfg.k_p) != 0 || memcmp(&cfg.k_d, &plan->k_d, sizeof cfg.k_d) != 0) {
    dock_exec_log(x, "ApproachPlan gains k_p = %.17g N/m, k_d = %.17g N s/m differ from the controller's %.17g, %.17g", plan->k_p,
                  plan->k_d, cfg.k_p, cfg.k_d);
    return DOCK_ERR_STATE;
  }
  dock_exec_set_running_detail(x, "answering ProbeSensor with ActuatorCommand");
  return DOCK_OK;
}

static int step(void *self, dock_exec *x)
{
  (void)self;
  return dock_exec_run_over(x) ? DOCK_EXEC_DONE : DOCK_OK;
}

static int finish(void *self, dock_exec *x, int rc, char *detail, size_t len)
{
  imp_node *in = self;
  if (rc == DOCK_OK) (void)dds_wait_for_acks(dock_exec_writer(x, DOCK_T_ACTUATOR_COMMAND), DDS_SECS(2));
  snprintf(detail, len, "run over after step %lld, %lld refused sensor samples", (long long)in->last_step,
           (long long)dock_exec_rejected_inputs(x));
  return rc;
}

const dock_component dock_impedance_component = {
    .name = "dock-impedance",
    .id = Docking_IMPEDANCE,
    .summary = "The impedance controller on DDS: ProbeSensor in, ActuatorCommand out.",
    .size = sizeof(imp_node),
    .needs_plan = true,
    .declare = declare,
    .configure = configure,
    .step = step,
    .finish = finish,
};
