/* The executor's role binding (dock_exec_impl.h): each DOCK_IN_ONE_WRITER input obeys the
 * writers of the participant proven in its role by a RUNNING health (dock_exec_core.h, dock_pin);
 * who may speak for a component on ComponentHealth; the samples kept while a successor of a
 * lapsed participant may be proven. */
#include "dock_exec_impl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_answer_gate.h"

bool dock_x_participant_of(dds_entity_t rd, dds_instance_handle_t w, dock_participant_id *p)
{
  dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(rd, w);
  if (ep == NULL) return false;
  _Static_assert(sizeof p->v == sizeof ep->participant_key.v, "a participant's GUID is 16 bytes");
  memcpy(p->v, ep->participant_key.v, sizeof p->v);
  dds_builtintopic_free_endpoint(ep);
  return true;
}


/* ---- Who may speak for a component on ComponentHealth ----
 * Any participant granted ComponentHealth can fill in any `component`. A sample counts only if its
 * writer's participant is the one this node sees in that component's role: the writer of the
 * commands it reads (dock-impedance: ActuatorCommand), of the status (dock-latch-monitor:
 * LatchStatus), of the plan (dock-gnc: ApproachPlan), or the reader of its truth (dock-recorder:
 * PlantTruth). Under DDS Security those endpoints are granted to one identity each. */

/* The topic whose writers are component @p c's role (DOCK_IN_ONE_WRITER inputs are bound to it). */
static Docking_ComponentId role_writing(dock_topic_id t)
{
  switch (t) {
    case DOCK_T_ACTUATOR_COMMAND: return Docking_IMPEDANCE;
    case DOCK_T_LATCH_STATUS: return Docking_LATCH_MONITOR;
    case DOCK_T_THRUST_COMMAND: return Docking_GNC;
    default: return Docking_PLANT; /* not a role-bound topic: a node never binds its own role */
  }
}

/* The endpoint of ours matched with component @p c's role (0 if we have none: then unbound). */
static dds_entity_t role_witness(const dock_exec *x, Docking_ComponentId c, bool *is_reader)
{
  *is_reader = true;
  switch (c) {
    case Docking_IMPEDANCE: return dock_exec_reader(x, DOCK_T_ACTUATOR_COMMAND);
    case Docking_LATCH_MONITOR: return dock_exec_reader(x, DOCK_T_LATCH_STATUS);
    case Docking_GNC: return x->rd_plan > 0 ? x->rd_plan : dock_exec_reader(x, DOCK_T_THRUST_COMMAND);
    case Docking_RECORDER: *is_reader = false; return x->out[DOCK_T_PLANT_TRUTH];
    default: return 0;
  }
}

static void say_binding(dock_exec *x, const dock_exec_input *e, dock_bind_verdict v, const char *who)
{
  const char *topic = dock_topic_info_of(e->decl.topic)->name;
  const char *role = dock_component_name(role_writing(e->decl.topic));
  char d[240];
  if (v == DOCK_BIND_FIRST) {
    dock_node_log(&x->n, "%s: bound to %s, the participant proven as %s", topic, who, role);
    return;
  }
  if (v == DOCK_BIND_SUCCESSOR) {
    dock_node_log_at(&x->n, DOCK_LOG_WARNING,
                     "%s: bound to %s, proven as %s after the bound participant left or lapsed "
                     "(a restart)",
                     topic, who, role);
    return;
  }
  snprintf(d, sizeof d, "%s reports RUNNING as %s %s: its %s is never obeyed", who, role,
           v == DOCK_BIND_CONFLICT ? "beside the participant bound in that role" : "but was written off at a lapse", topic);
  /* before the start nobody can tell which of two is ours: the run does not start (dock_x_setup) */
  if (v == DOCK_BIND_CONFLICT && x->n.state != Docking_RUNNING && x->role_conflict[0] == '\0')
    snprintf(x->role_conflict, sizeof x->role_conflict, "%s", d);
  dock_node_log_at(&x->n, DOCK_LOG_WARNING, "warning: %s", d);
  dock_node_health(&x->n, x->n.state, x->pacer_step, 0.0, d);
}

/* A RUNNING from @p writer's participant, in component @p c's role: offered to every input bound
 * to that role. False if the role is bound to another participant (its health does not count). */
static bool bind_role(dock_exec *x, Docking_ComponentId c, dds_instance_handle_t writer, bool running, bool say)
{
  dock_participant_id pp;
  bool ok = true, have = false;
  for (int i = 0; i < x->n_in; i++) {
    dock_exec_input *e = &x->in[i];
    if (!(e->decl.flags & DOCK_IN_ONE_WRITER) || role_writing(e->decl.topic) != c) continue;
    if (!have && !(have = dock_x_participant_of(x->rd_health, writer, &pp))) return false;
    dds_guid_t g;
    memcpy(g.v, e->pin.participant.v, sizeof g.v);
    bool bound_in_role = e->pin.bound && dock_has_match_in(e->rd, true, &g);
    dock_bind_verdict v = running ? dock_pin_offer(&e->pin, &pp, bound_in_role)
                          : (!e->pin.bound || memcmp(&pp, &e->pin.participant, sizeof pp) == 0) ? DOCK_BIND_SAME
                                                                                                : DOCK_BIND_CONFLICT;
    if (v == DOCK_BIND_CONFLICT || v == DOCK_BIND_WRITTEN_OFF) ok = false;
    if ((v == DOCK_BIND_FIRST || v == DOCK_BIND_SUCCESSOR) && e->n_pending > 0) e->replay = true; /* next round */
    if (v != DOCK_BIND_SAME && say && (v != DOCK_BIND_CONFLICT || running)) {
      char who[96];
      dock_node_writer_name(x->rd_health, writer, who, sizeof who);
      say_binding(x, e, v, who);
    }
  }
  return ok;
}

void dock_x_gate_on_bound_roles(dock_exec *x)
{
  for (int i = 0; i < x->n_in; i++) {
    if (!(x->in[i].decl.flags & DOCK_IN_ONE_WRITER)) continue;
    Docking_ComponentId role = role_writing(x->in[i].decl.topic);
    bool have = false;
    for (int k = 0; k < x->n_start_peers; k++) have |= x->start_peers[k] == role;
    if (!have && x->n_start_peers < (int)(sizeof x->start_peers / sizeof x->start_peers[0]))
      x->start_peers[x->n_start_peers++] = role;
  }
}

/* A role-bound sample from a writer of no bound participant while none is bound or the bound one
 * lapsed (a restarted monitor's first status, before its RUNNING was judged here): look at each
 * writer's newest health (the ledger, the reader emptied into it first) for a RUNNING in that role.
 * An entry is said once, at its first judgement: this runs for every such sample during a lapse. */
static void prove_now(dock_exec *x, Docking_ComponentId role)
{
  dock_health_ledger *l = &x->health_ledger;
  if (x->rd_health <= 0 || dock_node_pull_health(x->rd_health, x->n.opt.docking_id, l) < 0) return;
  for (size_t i = 0; i < l->n; i++) {
    const Docking_ComponentHealth *h = &l->e[i].last;
    if (h->component != role || h->state != Docking_RUNNING) continue;
    bool say = l->e[i].fresh;
    dock_health_ledger_judged(l, i);
    (void)dock_x_health_sender_ok(x, h, l->e[i].writer, say);
  }
}

bool dock_x_health_sender_ok(void *ctx, const Docking_ComponentHealth *h, dds_instance_handle_t writer, bool say)
{
  dock_exec *x = ctx;
  bool is_reader;
  dds_entity_t witness = role_witness(x, h->component, &is_reader);
  if (witness <= 0) return true;
  /* in its role, a RUNNING proves it (the binding); any state from a participant other than the
   * one bound in that role does not count */
  if (dock_sender_in_role(x->rd_health, writer, witness, is_reader))
    return bind_role(x, h->component, writer, h->state == Docking_RUNNING, say);
  if (say) {
    char who[96];
    dock_node_writer_name(x->rd_health, writer, who, sizeof who);
    /* not one of the run's rejected inputs: a restarted component's health may come before its
     * role's endpoint has matched here, and a run must not depend on that order */
    if (x->spoofed_health++ < MAX_REFUSAL_LOGS) {
      char d[240];
      snprintf(d, sizeof d, "ignored ComponentHealth naming %s (%s) from %s: not (or not yet) the participant in %s's role",
               dock_component_name(h->component), h->state == Docking_FAILED ? "FAILED" : "a state", who,
               dock_component_name(h->component));
      dock_node_log(&x->n, "%s", d);
      dock_node_health(&x->n, x->n.state, x->pacer_step, 0.0, d);
    }
  }
  return false;
}


/* ---- Samples kept while a successor may be proven ----
 * A restarted controller's first command can come before its RUNNING (two writers: no order
 * between them at the reader). In lockstep that command is its only answer to the step, so it
 * is kept, a copy, while no participant is bound or the bound one lapsed, and handed on once its
 * participant is bound; dropped (and counted) otherwise. Fixed-size types only (every role-bound
 * topic is: bounded strings are arrays). */
static void pending_drop(dock_exec *x, dock_exec_input *e, bool count)
{
  for (int i = 0; i < e->n_pending; i++) {
    free(e->pending[i].sample);
    if (count) x->n.rejected_inputs++;
  }
  e->n_pending = 0;
  e->replay = false;
}

void dock_x_pending_free(dock_exec_input *e)
{
  for (int i = 0; i < e->n_pending; i++) free(e->pending[i].sample);
  e->n_pending = 0;
}

static void pending_keep(dock_exec *x, dock_exec_input *e, const void *sample, dds_instance_handle_t from,
                         const dock_participant_id *pp)
{
  const dds_topic_descriptor_t *d = dock_topic_info_of(e->decl.topic)->desc;
  if (!(d->m_flagset & DDS_TOPIC_FIXED_SIZE)) return;
  if (e->n_pending == DOCK_EXEC_MAX_PENDING) { /* the oldest goes */
    free(e->pending[0].sample);
    memmove(&e->pending[0], &e->pending[1], (DOCK_EXEC_MAX_PENDING - 1) * sizeof e->pending[0]);
    e->n_pending--;
    x->n.rejected_inputs++;
  }
  void *copy = malloc(d->m_size);
  if (copy == NULL) return;
  memcpy(copy, sample, d->m_size);
  e->pending[e->n_pending++] = (dock_exec_pending){.sample = copy, .writer = from, .participant = *pp, .source_ns = x->source_ns};
}

int dock_x_replay_pending(dock_exec *x, dock_exec_input *e)
{
  int rc = DOCK_OK;
  for (int i = 0; i < e->n_pending && rc == DOCK_OK; i++) {
    dock_exec_pending *p = &e->pending[i];
    if (dock_pin_judge(&e->pin, p->writer, &p->participant) > DOCK_PIN_OBEY_NEW) {
      x->n.rejected_inputs++;
      continue;
    }
    x->source_ns = p->source_ns;
    x->publication = p->writer;
    rc = dock_x_deliver(x, e, p->sample);
  }
  pending_drop(x, e, false);
  return rc;
}

/* DOCK_IN_ONE_WRITER: is this sample from a writer of the participant bound in the topic's role
 * (dock_exec_core.h, dock_pin)? The bound participant's writer is the hot path: no DDS call. A
 * writer is looked up once (its participant remembered). A sample from another participant while
 * none is bound or the bound one lapsed looks for the proof in the health held now, and is kept
 * if it is not there yet (a successor's first answer). */
static dock_pin_verdict judge_writer(dock_exec *x, dock_exec_input *e, const void *sample, dds_instance_handle_t from)
{
  const Docking_ComponentId role = role_writing(e->decl.topic);
  dock_participant_id pp;
  if (!dock_pin_lookup(&e->pin, from, &pp) && !dock_x_participant_of(e->rd, from, &pp)) return DOCK_PIN_REFUSE;
  dock_pin_verdict v = dock_pin_judge(&e->pin, from, &pp);
  if (v <= DOCK_PIN_OBEY_NEW) {
    if (e->n_pending > 0) pending_drop(x, e, true); /* the bound one is back: no successor */
    return v;
  }
  if (v == DOCK_PIN_UNBOUND || e->pin.lapsed) {
    prove_now(x, role);
    v = dock_pin_judge(&e->pin, from, &pp);
    if (v > DOCK_PIN_OBEY_NEW && dock_pin_may_bind(&e->pin, &pp)) {
      pending_keep(x, e, sample, from, &pp);
      return DOCK_PIN_KEPT;
    }
  }
  return v;
}

bool dock_x_from_bound_writer(dock_exec *x, dock_exec_input *e, const void *sample, dds_instance_handle_t from)
{
  if (e->pin.obeyed != 0 && e->pin.obeyed == from) return true; /* the hot path */
  const dock_topic_info *t = dock_topic_info_of(e->decl.topic);
  const char *role = dock_component_name(role_writing(e->decl.topic));
  char who[96];
  dock_pin_verdict v = judge_writer(x, e, sample, from);
  if (v == DOCK_PIN_OBEY) return true;
  if (v == DOCK_PIN_OBEY_NEW) {
    dock_node_writer_name(e->rd, from, who, sizeof who);
    dock_node_log(&x->n, "%s: obeying the writer of %s, the participant proven as %s", t->name, who, role);
    return true;
  }
  if (v == DOCK_PIN_KEPT) return false;
  x->n.rejected_inputs++;
  if (e->foreign++ == 0) {
    char d[240];
    dock_node_writer_name(e->rd, from, who, sizeof who);
    if (v == DOCK_PIN_UNBOUND)
      snprintf(d, sizeof d, "a writer of %s (%s) is refused: no participant has proven itself as %s yet", t->name, who, role);
    else
      snprintf(d, sizeof d, "a second writer of %s (%s) is refused: only the participant proven as %s is obeyed", t->name, who,
               role);
    dock_node_log(&x->n, "%s (further samples only counted)", d);
    dock_node_health(&x->n, x->n.state, x->pacer_step, 0.0, d);
  }
  return false;
}
