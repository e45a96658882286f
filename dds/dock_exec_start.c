/* The executor's start-up (dock_exec_impl.h): scenario, plan, configure, start gate. */
#include "dock_exec_impl.h"

#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dock_cli.h"
#include "dock_version.h"
#include "dock_rt.h"
#include "dock_sd.h"
#include "dock_scenario_text.h"

/* ---- Start-up: scenario, plan, configure, start gate ---- */


int dock_exec_own_scenario(const dock_exec *x, dock_params *p, dock_error *err)
{
  return dock_cli_scenario_load(&x->n.opt.scenario, p, err);
}

static int load_local(dock_exec *x, dock_params *p)
{
  dock_error err = {{0}};
  if (dock_exec_own_scenario(x, p, &err) != DOCK_OK) {
    dock_node_log(&x->n, "%s", err.msg);
    return DOCK_ERR_BAD_PARAM;
  }
  return DOCK_OK;
}

/* The scenario: from the flags for its owner; from ScenarioParams (and the plan) for the others,
 * which must then agree with their own flags if they were given any. */
static int get_scenario(dock_exec *x)
{
  dock_node *n = &x->n;
  if (x->c->owns_scenario) return load_local(x, &x->prm);
  dock_params local;
  if (n->opt.scenario_given && load_local(x, &local) != DOCK_OK) return DOCK_ERR_BAD_PARAM;
  dds_entity_t rd_scn = dock_node_reader_unattached(n, DOCK_T_SCENARIO_PARAMS);
  dds_entity_t rd_plan = x->c->needs_plan ? dock_node_reader_unattached(n, DOCK_T_APPROACH_PLAN) : 0;
  if (rd_scn < 0 || rd_plan < 0) return DOCK_ERR_IO;
  dock_node_health(n, Docking_WAITING, 0, 0.0,
                   x->c->needs_plan ? "waiting for ScenarioParams and ApproachPlan from dock-gnc" : "waiting for ScenarioParams");
  int rc = dock_node_wait_scenario(n, rd_scn, n->opt.scenario_given ? &local : NULL, &x->prm, &x->hash);
  if (rc == DOCK_OK && rd_plan > 0) rc = dock_node_wait_plan(n, rd_plan, x->hash, &x->plan);
  x->rd_plan = rd_plan;
  x->rd_scn = rd_scn;
  /* Both are TRANSIENT_LOCAL and read once, here; their readers stay (discovery shows every
   * reader the table names) but never wake the loop. */
  return rc;
}

/* The ComponentHealth reader that the start reads: the peers' states (watch_peer_health), and who
 * has been heard from (dock_heard), which a required reader of a VOLATILE topic waits for. Every
 * process publishes its health, and every reader is created before this one (declare, configure):
 * the recorder's input, the watcher's, or one made here. */
static dds_entity_t start_health_reader(dock_exec *x)
{
  if (x->rd_health > 0) return x->rd_health;
  dds_entity_t rd = dock_exec_reader(x, DOCK_T_COMPONENT_HEALTH);
  if (rd > 0) return rd;
  for (int i = 0; i < x->n_in; i++)
    if ((x->in[i].decl.flags & DOCK_IN_REQUIRED) && dock_reader_loses_before_match(x->in[i].rd))
      return dock_node_reader_unattached(&x->n, DOCK_T_COMPONENT_HEALTH);
  return 0;
}

static int start_gate(dock_exec *x)
{
  dds_entity_t ents[DOCK_EXEC_MAX_INPUTS + DOCK_T_COUNT];
  int ne = 0;
  for (int i = 0; i < x->n_in; i++)
    if (x->in[i].decl.flags & DOCK_IN_REQUIRED) ents[ne++] = x->in[i].rd;
  for (int t = 0; t < DOCK_T_COUNT; t++)
    if (x->out_required[t] && x->out[t] > 0) ents[ne++] = x->out[t];
  dds_entity_t health = start_health_reader(x);
  if (health < 0) return DOCK_ERR_IO;
  return dock_node_wait_matched(&x->n, ents, ne, health, x->start_peers, x->n_start_peers);
}


/* The answers to the pacing input are the required outputs that its writer's participant reads
 * (dock_answer_gate.h): those the start gate has matched with it, and the VOLATILE ones whose
 * readers in the QoS table include the pacing topic's writer, matched or not yet. */
static void init_answer_gate(dock_exec *x)
{
  dock_exec_input *p = dock_x_pacer_of(x);
  dds_entity_t outs[DOCK_T_COUNT];
  bool expected[DOCK_T_COUNT];
  int n = 0;
  if (p == NULL) {
    x->gate_on = false;
    return;
  }
  const char *asker = dock_topic_info_of(p->decl.topic)->writers;
  for (int t = 0; t < DOCK_T_COUNT; t++) {
    if (!x->out_required[t] || x->out[t] <= 0) continue;
    const dock_topic_info *o = dock_topic_info_of((dock_topic_id)t);
    expected[n] = !o->transient_local && strstr(o->readers, asker) != NULL;
    outs[n++] = x->out[t];
  }
  x->gate_on = dock_answer_gate_init(&x->gate, p->rd, outs, expected, n) > 0;
}

/* The inputs written by the pacing topic's writer (the plant's sensors): one participant's for a
 * run (check_run_writer, dock_exec_input.c). */
static void mark_pacer_role(dock_exec *x)
{
  dock_exec_input *p = dock_x_pacer_of(x);
  if (p == NULL) return;
  const char *role = dock_topic_info_of(p->decl.topic)->writers;
  for (int i = 0; i < x->n_in; i++) x->in[i].pacer_role = strcmp(dock_topic_info_of(x->in[i].decl.topic)->writers, role) == 0;
}

int dock_x_setup(dock_exec *x)
{
  int rc = x->c->owns_scenario ? get_scenario(x) : DOCK_OK;
  if (rc == DOCK_OK && x->c->declare) rc = x->c->declare(x->self, x);
  if (rc == DOCK_OK && !x->c->owns_scenario) rc = get_scenario(x);
  if (rc != DOCK_OK) return rc;
  dock_sample_limits_from_params(&x->prm, x->n.opt.docking_id, &x->lim);
  if ((rc = x->c->configure(x->self, x)) != DOCK_OK) return rc;
  /* after configure, which may declare inputs: the health reader is made after every input's
   * reader, so that a health sample vouches for them (dock_heard) */
  bool bound_inputs = false; /* a DOCK_IN_ONE_WRITER input is bound by the health of its role */
  for (int i = 0; i < x->n_in; i++) bound_inputs |= (x->in[i].decl.flags & DOCK_IN_ONE_WRITER) != 0;
  if (x->c->watch_peer_health || bound_inputs) {
    /* KEEP_ALL and emptied into the ledger at every reading: a reader's 8 per component would let
     * eight samples from anyone naming a component push its real RUNNING out (dock_health_ledger.h) */
    x->rd_health = dock_node_reader_keep_all(&x->n, DOCK_T_COMPONENT_HEALTH);
    if (x->rd_health < 0) return DOCK_ERR_IO;
    x->n.health_ledger = &x->health_ledger;
    x->n.health_sender_ok = dock_x_health_sender_ok;
    x->n.health_ctx = x;
  }
  dock_x_gate_on_bound_roles(x);
  mark_pacer_role(x);
  for (int t = 0; t < DOCK_T_COUNT; t++)
    if (x->out[t] < 0) return DOCK_ERR_IO;
  if ((rc = start_gate(x)) != DOCK_OK) return rc;
  if (x->role_conflict[0] != '\0') {
    dock_node_log(&x->n, "not starting: %s (two participants in one role before the start: which is ours cannot be told)",
                  x->role_conflict);
    return DOCK_ERR_STATE;
  }
  init_answer_gate(x);
  return x->c->start ? x->c->start(x->self, x) : DOCK_OK;
}
