/*
 * dock-bad-commander: a fault injector in the role of dock-impedance (dock-launch --replace).
 * It answers every ProbeSensor with F_c = 0, except at the steps named by the environment:
 *   DOCK_BAD_NAN_AT=K    F_c_applied = NaN at step K
 *   DOCK_BAD_OVER_AT=K   F_c_applied = 1e9 N at step K (beyond any sane F_c_max)
 *   DOCK_BAD_STEPS_AT=K  after the answer to step K (the first seen from K on), hostile step numbers (issue 16, item 1):
 *                        K + 1e9, K - 1e9, INT64_MAX, INT64_MIN, -1 and K + 1 (a future step),
 *                        then a duplicate of step K with 50 N: six steps the plant must never
 *                        use and one duplicate, all refused and counted
 *   DOCK_BAD_CONST=F     answer every sample with F newtons: as a second writer next to the real
 *                        controller (issue 16, item 3), whose commands the plant must refuse
 *   DOCK_BAD_DUP_AT=K    after the answer to step K, a second command for step K with 50 N, from
 *                        the obeyed writer and within the sample checks: the command guard's
 *                        duplicate rule must refuse it (with DOCK_BAD_NAN_AT=K+1 the period of
 *                        step K+1 holds the first answer, so an accepted duplicate shows in a row)
 *   DOCK_BAD_QUIET_UNTIL=K  answer nothing before step K: a writer matched but silent until then
 *   DOCK_BAD_EARLY=1     with DOCK_BAD_CONST: also write a command for step 0 as soon as its writer has
 *                        matched, before the plant has sent step 0: the first writer the plant hears
 *   DOCK_BAD_FLOOD=N     write every command N + 1 times (N <= 16; issue 16, item 5): a flood
 *                        the plant must detect and report
 * The plant must reject those, count them and keep holding the last valid command (0),
 * so the trajectory equals the one of a run without faults.
 * And the negative candidates of dock-conformance (docs/conformance.md), one broken contract each:
 *   DOCK_BAD_SKIP_AT=K   never answer step K (lockstep: the plant waits for it)
 *   DOCK_BAD_NO_RUNNING=1  never publish ComponentHealth RUNNING (the plant's start gate waits)
 *   DOCK_BAD_LATE_MS=N   answer each sample N ms late (past the 10 ms deadline in real time)
 *   DOCK_BAD_LATE_FROM=K  with DOCK_BAD_LATE_MS: only the answers from step K on are late (the
 *                        last step's: a recorder must wait for it)
 *   DOCK_BAD_QOS=best_effort  ActuatorCommand written BEST_EFFORT (the table says RELIABLE)
 *   DOCK_BAD_TYPE=appendable  ActuatorCommand's type @appendable (XCDR2 on the wire; the IDL says @final)
 *   DOCK_BAD_TYPE=keyless     ActuatorCommand's type without its key (the IDL keys it on docking_id)
 *                        both under the right type name (tests/dds/bad_types.idl)
 *   DOCK_BAD_SPLIT=1     ActuatorCommand written from a second participant, which publishes no
 *                        ComponentHealth: no reader of the commands can know that this writer
 *                        has matched it (docs/roles.md), so the recorder must not start
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bad_types.h"
#include "dock_fault.h"
#include "dock_answer_gate.h"
#include "dock_node.h"

#define NAME "dock-bad-commander"

/* the wrong types are written from a Docking_ActuatorCommand: the same members, the same layout */
_Static_assert(sizeof(DockingBad_ActuatorCommandAppendable) == sizeof(Docking_ActuatorCommand), "layout");
_Static_assert(sizeof(DockingBad_ActuatorCommandKeyless) == sizeof(Docking_ActuatorCommand), "layout");

static long long env_step(const char *var)
{
  const char *v = getenv(var);
  return (v != NULL && v[0] != '\0') ? atoll(v) : -1;
}

/* A writer of @p id with the table's QoS but BEST_EFFORT (an endpoint the plant's reader refuses),
 * or of another type @p desc announced under the table's type name. */
static dds_entity_t odd_writer(dock_node *n, dock_topic_id id, const dds_topic_descriptor_t *desc, bool best_effort)
{
  const dock_topic_info *t = dock_topic_info_of(id);
  /* the descriptor's members are const: a copy is initialised, not assigned */
  const dds_topic_descriptor_t renamed =
      desc == NULL ? *t->desc
                   : (dds_topic_descriptor_t){.m_size = desc->m_size,
                                              .m_align = desc->m_align,
                                              .m_flagset = desc->m_flagset,
                                              .m_nkeys = desc->m_nkeys,
                                              .m_typename = t->desc->m_typename,
                                              .m_keys = desc->m_keys,
                                              .m_nops = desc->m_nops,
                                              .m_ops = desc->m_ops,
                                              .m_meta = desc->m_meta,
                                              .type_information = desc->type_information,
                                              .type_mapping = desc->type_mapping,
                                              .restrict_data_representation = desc->restrict_data_representation};
  dds_entity_t tp = dds_create_topic(n->participant, &renamed, t->name, NULL, NULL);
  if (tp < 0) return tp;
  dds_qos_t *q = dock_qos_create(id, n->opt.docking_id);
  if (best_effort) dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_userdata(q, n->name, strlen(n->name));
  dds_entity_t wr = dds_create_writer(n->participant, tp, q, NULL);
  dds_delete_qos(q);
  return wr;
}

/* The commands' writer in a participant of its own (DOCK_BAD_SPLIT), with the table's QoS and
 * the component's name on it: health comes only from the node's participant. */
static dds_entity_t split_writer(dock_node *n)
{
  dds_qos_t *pq = dock_node_participant_qos(n->name, false);
  dds_entity_t pp = dds_create_participant((dds_domainid_t)n->opt.domain, pq, NULL);
  dds_delete_qos(pq);
  if (pp < 0) return pp;
  const dock_topic_info *t = dock_topic_info_of(DOCK_T_ACTUATOR_COMMAND);
  dds_entity_t tp = dds_create_topic(pp, t->desc, t->name, NULL, NULL);
  if (tp < 0) return tp;
  dds_qos_t *q = dock_qos_create(DOCK_T_ACTUATOR_COMMAND, n->opt.docking_id);
  dds_qset_userdata(q, n->name, strlen(n->name));
  dds_entity_t wr = dds_create_writer(pp, tp, q, NULL);
  dds_delete_qos(q);
  return wr;
}

/* The role's other readers (the QoS table: dock-impedance reads the scenario and the plan), so
 * that a negative candidate of dock-conformance breaks only the contract it is meant to. */
static int role_readers(dock_node *n)
{
  bool ok = dock_node_reader(n, DOCK_T_SCENARIO_PARAMS) >= 0 && dock_node_reader(n, DOCK_T_APPROACH_PLAN) >= 0;
  return ok ? DOCK_OK : DOCK_ERR_IO;
}

/* DOCK_BAD_EARLY: step 0's command before the plant asked for it. @return DOCK_OK or DOCK_ERR_IO. */
static int write_early(dds_entity_t wr, uint32_t docking_id, double f)
{
  if (env_step("DOCK_BAD_EARLY") != 1) return DOCK_OK;
  const Docking_ActuatorCommand c = {.docking_id = docking_id, .step = 0, .t = 0.0, .F_c_issued = f, .F_c_applied = f};
  return dds_write(wr, &c) == DDS_RETCODE_OK ? DOCK_OK : DOCK_ERR_IO;
}

/* Commands for hostile steps (far ahead, far behind, the extremes, -1, the next, the same), once.
 * @return DOCK_OK or DOCK_ERR_IO. */
static int send_hostile_steps(dock_node *n, dds_entity_t wr, const Docking_ActuatorCommand *c)
{
  const int64_t k = c->step;
  const int64_t hostile[] = {k + 1000000000LL, k - 1000000000LL, INT64_MAX, INT64_MIN, -1, k + 1, k};
  for (size_t h = 0; h < sizeof hostile / sizeof hostile[0]; h++) {
    Docking_ActuatorCommand b = *c;
    b.step = hostile[h];
    b.F_c_issued = b.F_c_applied = 50.0;
    dock_node_log(n, "step %lld: injecting a command for step %lld", (long long)k, (long long)b.step);
    if (dds_write(wr, &b) != DDS_RETCODE_OK) return DOCK_ERR_IO;
  }
  return DOCK_OK;
}

/* The ActuatorCommand writer: split (DOCK_BAD_SPLIT), of an odd type (DOCK_BAD_TYPE) or QoS
 * (DOCK_BAD_QOS=best_effort), or the node's own. */
static dds_entity_t command_writer(dock_node *n, bool split, const char *bad_qos)
{
  const char *bad_type = getenv("DOCK_BAD_TYPE");
  const dds_topic_descriptor_t *odd = NULL;
  if (bad_type != NULL && strcmp(bad_type, "appendable") == 0) odd = &DockingBad_ActuatorCommandAppendable_desc;
  if (bad_type != NULL && strcmp(bad_type, "keyless") == 0) odd = &DockingBad_ActuatorCommandKeyless_desc;
  bool best_effort = bad_qos != NULL && strcmp(bad_qos, "best_effort") == 0;
  if (split) return split_writer(n);
  if (best_effort || odd != NULL) return odd_writer(n, DOCK_T_ACTUATOR_COMMAND, odd, best_effort);
  return dock_node_writer(n, DOCK_T_ACTUATOR_COMMAND);
}

/* Answer only while the plant can hear us, as every node does (dock_answer_gate.h): our start
 * gate needs our writer matched with anyone (the recorder), and the plant's step 0, answered
 * before our writer had matched its reader, was waited for until its step timeout (seen in CI).
 * Not for a writer of odd QoS (DOCK_BAD_QOS): it may not match the plant at all, by design. */
static bool init_answer_gate(dock_answer_gate *g, dds_entity_t rd, dds_entity_t wr)
{
  const bool expected[1] = {true};
  return dock_answer_gate_init(g, rd, &wr, expected, 1) > 0;
}

/* Whether the plant can hear an answer now (else wait 1 ms, and the loop asks again). */
static bool plant_hears(dock_answer_gate *g, bool gated)
{
  if (!gated || dock_answer_gate_open(g)) return true;
  dds_sleepfor(DDS_MSECS(1));
  return false;
}

int main(int argc, char **argv)
{
  static dock_node n;
  dock_node_opts opt;
  const dock_opt_program prog = {.name = NAME, .synopsis = "[flags]", .intro = "A fault injector (see the source).\n"};
  int st = dock_node_parse_flags(&prog, NULL, NULL, argc, argv, &opt, NULL);
  if (st >= 0) return st;
  long long nan_at = env_step("DOCK_BAD_NAN_AT"), over_at = env_step("DOCK_BAD_OVER_AT");
  long long steps_at = env_step("DOCK_BAD_STEPS_AT"), dup_at = env_step("DOCK_BAD_DUP_AT");
  const char *cst = getenv("DOCK_BAD_CONST");
  double f_const = (cst != NULL && cst[0] != '\0') ? atof(cst) : 0.0;
  long long flood = env_step("DOCK_BAD_FLOOD");
  flood = flood < 0 ? 0 : flood > 16 ? 16 : flood; /* bounded */
  dock_node_install_signals();
  if (dock_node_init(&n, NAME, Docking_IMPEDANCE, &opt) != DOCK_OK) return DOCK_EXIT_FAILURE;
  long long skip_at = env_step("DOCK_BAD_SKIP_AT"), late_ms = env_step("DOCK_BAD_LATE_MS"),
            late_from = env_step("DOCK_BAD_LATE_FROM"), quiet_until = env_step("DOCK_BAD_QUIET_UNTIL");
  const char *bad_qos = getenv("DOCK_BAD_QOS");
  dds_entity_t rd = dock_node_reader(&n, DOCK_T_PROBE_SENSOR);
  if (role_readers(&n) != DOCK_OK) return DOCK_EXIT_FAILURE;
  const bool split = env_step("DOCK_BAD_SPLIT") == 1;
  dds_entity_t wr = command_writer(&n, split, bad_qos);
  dds_entity_t ents[] = {rd, wr};
  int rc = (rd < 0 || wr < 0) ? DOCK_ERR_IO : dock_node_wait_matched(&n, ents, 2, 0, NULL, 0);
  if (rc == DOCK_OK) rc = write_early(wr, opt.docking_id, f_const);
  if (rc == DOCK_OK && env_step("DOCK_BAD_NO_RUNNING") != 1)
    dock_node_health(&n, Docking_RUNNING, 0, 0.0, "commanding F_c = 0 with injected faults");
  int64_t last = -1, t0 = dock_now_ns();
  bool ended = false, steps_sent = false;
  dock_answer_gate gate;
  const bool gated = rc == DOCK_OK && bad_qos == NULL && init_answer_gate(&gate, rd, wr);
  while (rc == DOCK_OK && !ended && !dock_node_stop_signal()) {
    if (!plant_hears(&gate, gated)) continue;
    void *buf[8] = {NULL};
    dds_sample_info_t info[8];
    int got = dds_take(rd, buf, info, 8, 8);
    for (int i = 0; i < got; i++) {
      const Docking_ProbeSensor *s = buf[i];
      if (info[i].valid_data && (s->step == skip_at || s->step < quiet_until)) {
        if (s->step == skip_at) dock_node_log(&n, "step %lld: not answered", (long long)s->step);
      } else if (info[i].valid_data) {
        if (late_ms > 0 && s->step >= late_from) {
          struct timespec late = {late_ms / 1000, (late_ms % 1000) * 1000000L};
          nanosleep(&late, NULL);
        }
        double f = f_const;
        if (s->step == nan_at) f = NAN;
        if (s->step == over_at) f = 1e9;
        if (f != f_const) dock_node_log(&n, "step %lld: injecting F_c = %g", (long long)s->step, f);
        Docking_ActuatorCommand c = {.docking_id = s->docking_id, .step = s->step, .t = s->t, .F_c_issued = f, .F_c_applied = f};
        if (dds_write(wr, &c) != DDS_RETCODE_OK) rc = DOCK_ERR_IO;
        for (long long r = 0; r < flood && rc == DOCK_OK; r++)
          if (dds_write(wr, &c) != DDS_RETCODE_OK) rc = DOCK_ERR_IO;
        if (s->step == dup_at && rc == DOCK_OK) {
          Docking_ActuatorCommand dup = c;
          dup.F_c_issued = dup.F_c_applied = 50.0;
          dock_node_log(&n, "step %lld: a second command for step %lld, 50 N", (long long)s->step, (long long)s->step);
          if (dds_write(wr, &dup) != DDS_RETCODE_OK) rc = DOCK_ERR_IO;
        }
        /* at the first step from steps_at on: in real time a loaded host may skip that very one */
        if (steps_at >= 0 && !steps_sent && s->step >= steps_at) {
          steps_sent = true;
          rc = send_hostile_steps(&n, wr, &c);
        }
        last = s->step;
        t0 = dock_now_ns();
      }
      if (info[i].instance_state != DDS_IST_ALIVE) ended = true;
    }
    if (got > 0) dds_return_loan(rd, buf, got);
    if (dock_node_stop_signal() || (double)(dock_now_ns() - t0) * 1e-9 > opt.startup_timeout) rc = DOCK_ERR_STATE;
    /* asserts its idle writer as a node's loop does: a lapse of its lease while the plant is slow
     * would be a fault of this injector, not one of the faults it injects */
    dock_live_assert(&n);
    if (split) (void)dds_assert_liveliness(wr); /* not one of the node's writers */
    if (got <= 0 && rc == DOCK_OK && !ended) dock_node_wait(&n, dock_live_tick_ns(&n));
  }
  if (rc == DOCK_OK) (void)dds_wait_for_acks(wr, DDS_SECS(2));
  return dock_node_finish(&n, rc, last, 0.0, "done");
}
