/*
 * dock-plant: the plant library (plant_step) on DDS. It publishes what the sensors measure
 * (ProbeSensor, LatchSensor, RelNavSensor) and the truth for the recorder (PlantTruth), and
 * integrates each control period with the commands it receives (ActuatorCommand, and
 * ThrustCommand in a guided approach).
 *
 * The order of a period is dock_run.h's, so lockstep gives dock-sim's trajectory bit for bit:
 *   sensors(k) -> [impedance: F_c(k)], [monitor: status(k)] -> end test -> plant_step -> truth(k)
 * docs/lockstep.md explains the choices.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dock_cli.h"
#include "dock_convert.h"
#include "dock_fault.h"
#include "dock_node.h"
#include "dock_rt_stats.h"
#include "dock_scenario_text.h"

#define NAME "dock-plant"
#define MAX_REJECT_LOGS 10

typedef struct inbox {
  dds_entity_t rd;
  const char *topic;
  Docking_ComponentId from;
  bool have;
  int64_t step;           /* step of the newest sample */
  int64_t arrived_ns;     /* when it was taken */
  bool writer_gone;
  dock_watch watch;       /* liveliness of its writer */
  int64_t gone_since;     /* dock_writer_gone's state */
  union {
    Docking_ActuatorCommand act;
    Docking_ThrustCommand thr;
    Docking_LatchStatus st;
  } u;
} inbox;

typedef struct plant_node {
  dock_node n;
  dock_params prm;
  uint64_t hash;
  bool guided, need_recorder;
  dds_entity_t rd_scn, rd_plan, rd_health;
  dds_entity_t wr_probe, wr_latch, wr_relnav, wr_truth;
  inbox act, thr, st;
  Docking_ApproachPlan plan;
  plant pl;
  plant_input held;       /* last valid command: what a rejected one is replaced by */
  int64_t *pub_ns;        /* [ns] when the sensors of step k were published (real time) */
  int64_t k_last;
  /* faults (docs/fault-tolerance.md) */
  int max_age;            /* [periods] a command older than this is never applied */
  bool act_safe;          /* ActuatorCommand lost: zero force for the rest of the run */
  bool thr_safe;          /* ThrustCommand lost: zero thrust for the rest of the run */
  int64_t safe_step;      /* first period run in the safe state */
  double safe_after_ms;   /* [ms] from the last command to the first zero-force period */
  double detect_ms;       /* [ms] from the last command to the liveliness detection */
  bool zeroing;           /* real time: the current periods run at zero force for want of a fresh command */
  int64_t zero_periods;   /* [-] periods run at zero force for want of a fresh command */
  int64_t zero_logs;
  int64_t thr_refused;    /* [-] periods whose thrust command was older than max_age: zero thrust */
  int64_t max_age_applied;/* [periods] oldest command applied */
  int64_t max_wall_age_ns;/* [ns] oldest command applied, from the publication of the sample it answers */
} plant_node;

static void usage(FILE *out)
{
  fprintf(out,
          "usage: " NAME " [flags]\n"
          "The docking plant on DDS: publishes the sensors, integrates each control period with the commands.\n"
          "%s%s"
          "  --no-recorder         do not wait for dock-recorder before step 0\n"
          "  --max-command-age N   [periods] never apply a command older than N control periods (default 5):\n"
          "                        real time commands zero force instead (docs/fault-tolerance.md)\n",
          dock_cli_scenario_usage(), dock_node_common_usage());
}

/* Take every sample of an inbox's reader; keep the newest of our docking. */
static void drain(plant_node *pn, inbox *b)
{
  void *buf[8];
  dds_sample_info_t info[8];
  for (;;) {
    buf[0] = NULL;
    int got = dds_take(b->rd, buf, info, 8, 8);
    if (got <= 0) break;
    for (int i = 0; i < got; i++) {
      if (!info[i].valid_data) {
        if (info[i].instance_state != DDS_IST_ALIVE) b->writer_gone = true;
        continue;
      }
      const Docking_ActuatorCommand *any = buf[i]; /* every type starts with docking_id, step */
      if (!dock_node_mine(&pn->n, any->docking_id)) continue;
      if (b->have && any->step < b->step) continue;
      b->have = true;
      b->step = any->step;
      b->arrived_ns = dock_now_ns();
      b->watch.last_sample_ns = b->arrived_ns;
      if (b == &pn->act)
        b->u.act = *(const Docking_ActuatorCommand *)buf[i];
      else if (b == &pn->thr)
        b->u.thr = *(const Docking_ThrustCommand *)buf[i];
      else
        b->u.st = *(const Docking_LatchStatus *)buf[i];
    }
    dds_return_loan(b->rd, buf, got);
  }
}

/* Health samples must be taken, or the waitset keeps firing; a peer that reports FAILED
 * ends the run at once. */
static bool peer_failed(plant_node *pn)
{
  void *buf[8] = {NULL};
  dds_sample_info_t info[8];
  int got = dds_take(pn->rd_health, buf, info, 8, 8);
  bool failed = false;
  for (int i = 0; i < got; i++) {
    const Docking_ComponentHealth *h = buf[i];
    if (info[i].valid_data && dock_node_mine(&pn->n, h->docking_id) && h->state == Docking_FAILED &&
        h->component != Docking_PLANT) {
      dock_node_log(&pn->n, "%s reports FAILED: %s", dock_component_name(h->component), h->detail);
      failed = true;
    }
  }
  if (got > 0) dds_return_loan(pn->rd_health, buf, got);
  return failed;
}

/* The safe state: a lost controller means zero actuator force, a lost GNC zero thrust. In real
 * time a writer that is alive again (restarted, link restored, or a lapse of an overloaded
 * machine) is obeyed again with fresh commands only (the age bound still holds); in lockstep the
 * safe state holds for the rest of the run (a new writer missed the sample it would answer).
 * A lost latch monitor is waited for (lockstep) or not needed (real time): it may rejoin. */
static void check_watches(plant_node *pn, int64_t k)
{
  inbox *bs[3] = {&pn->act, &pn->thr, &pn->st};
  for (int i = 0; i < 3; i++) {
    inbox *b = bs[i];
    if (b == &pn->thr && !pn->guided) continue;
    int ch = dock_watch_poll(&b->watch, dock_watch_grace_ns(&pn->n));
    if (ch == 0) continue;
    double silent = dock_watch_silence_ms(&b->watch);
    if (ch < 0) {
      bool resume = pn->n.opt.time_mode == DOCK_TIME_REALTIME && ((b == &pn->act && pn->act_safe) ||
                                                                   (b == &pn->thr && pn->thr_safe));
      dock_node_log(&pn->n, "%s from %s alive again at step %lld%s", b->topic, dock_component_name(b->from), (long long)k,
                    resume ? ": fresh commands are applied again" : "");
      if (resume && b == &pn->act) pn->act_safe = false;
      if (resume && b == &pn->thr) pn->thr_safe = false;
      continue;
    }
    if (b == &pn->act && !pn->act_safe) {
      pn->act_safe = true;
      pn->detect_ms = silent;
      if (!pn->zeroing) {
        pn->safe_step = k;
        pn->safe_after_ms = silent;
      }
      char d[200];
      snprintf(d, sizeof d, "SAFE: %s lost (%s not alive); zero actuator force from step %lld", b->topic,
               dock_component_name(b->from), (long long)pn->safe_step);
      dock_node_log(&pn->n, "%s; zero force %.1f ms after the last command, loss detected after %.1f ms", d,
                    pn->safe_after_ms, silent);
      dock_node_health(&pn->n, Docking_RUNNING, k, plant_time(&pn->pl), d);
    } else if (b == &pn->thr && !pn->thr_safe) {
      pn->thr_safe = true;
      dock_node_log(&pn->n, "SAFE: %s lost (%s not alive, %.1f ms after its last sample); zero thrust from step %lld",
                    b->topic, dock_component_name(b->from), silent, (long long)k);
    } else if (b == &pn->st) {
      dock_node_log(&pn->n, "%s lost at step %lld (%s not alive, %.1f ms after its last sample); %s", b->topic,
                    (long long)k, dock_component_name(b->from), silent,
                    pn->n.opt.time_mode == DOCK_TIME_LOCKSTEP ? "waiting for it to rejoin" : "running on");
    }
  }
}

/*
 * Wait until the required inboxes hold step k. Lockstep: until they all do (or the step
 * timeout); real time: until the actuator command of step k is in or @p cutoff_ns passes.
 * @return DOCK_OK, DOCK_ERR_STATE (stopped, or a peer left; logged).
 */
static int await_step(plant_node *pn, int64_t k, int64_t cutoff_ns)
{
  int64_t t0 = dock_now_ns();
  for (;;) {
    dock_live_assert(&pn->n);
    if (peer_failed(pn)) return DOCK_ERR_STATE;
    drain(pn, &pn->act);
    drain(pn, &pn->thr);
    drain(pn, &pn->st);
    check_watches(pn, k);
    inbox *need[3];
    int nn = 0;
    if (!pn->act_safe) need[nn++] = &pn->act;
    if (pn->guided && !pn->thr_safe) need[nn++] = &pn->thr;
    if (cutoff_ns == 0) need[nn++] = &pn->st;
    int missing = -1;
    for (int i = 0; i < nn && missing < 0; i++)
      if (!need[i]->have || need[i]->step < k) missing = i;
    if (missing < 0) return DOCK_OK;
    int64_t now = dock_now_ns();
    if (cutoff_ns > 0 && now >= cutoff_ns) return DOCK_OK;
    if (dock_node_stop_signal()) return DOCK_ERR_STATE;
    /* a lost controller or GNC is handled by the watches (safe state); a lost monitor may rejoin */
    if (need[missing] != &pn->st && !need[missing]->watch.seen_alive &&
        dock_writer_gone(need[missing]->rd, &need[missing]->gone_since)) {
      dock_node_log(&pn->n, "%s left before step %lld (no %s writer any more)", dock_component_name(need[missing]->from),
                    (long long)k, need[missing]->topic);
      return DOCK_ERR_STATE;
    }
    if ((double)(now - t0) * 1e-9 > pn->n.opt.step_timeout) {
      dock_node_log(&pn->n, "no %s for step %lld within %g s: %s stopped answering", need[missing]->topic, (long long)k,
                    pn->n.opt.step_timeout, dock_component_name(need[missing]->from));
      return DOCK_ERR_STATE;
    }
    if (cutoff_ns > 0) {
      int64_t left = cutoff_ns - now;
      dock_node_wait(&pn->n, left < DDS_MSECS(DOCK_LIVE_ASSERT_MS) ? left : DDS_MSECS(DOCK_LIVE_ASSERT_MS));
    } else {
      dock_node_wait(&pn->n, DDS_MSECS(DOCK_LIVE_ASSERT_MS));
    }
  }
}

/* Sensors of the current sample (step k); @p rep: the period that ended at it (NULL at k = 0);
 * @p with_sample false when the plant stopped at the model limit inside that period. */
static int publish_sensors(plant_node *pn, int64_t k, const plant_step_report *rep, bool with_sample)
{
  const plant *pl = &pn->pl;
  uint32_t id = pn->n.opt.docking_id;
  double t = plant_time(pl);
  int rc = DDS_RETCODE_OK;

  Docking_LatchEdge edges[Docking_MAX_OBS];
  uint32_t ne = 0;
  latch_obs obs;
  for (int i = 0; rep != NULL && i < rep->n_events && ne < Docking_MAX_OBS - 1; i++)
    if (dock_run_obs_from_event(pl, &rep->events[i], &obs)) dock_conv_edge_from_obs(&obs, &edges[ne++]);
  if (with_sample) {
    dock_run_obs_from_sample(pl, &obs);
    dock_conv_edge_from_obs(&obs, &edges[ne++]);
  }
  Docking_LatchSensor ls = {.docking_id = id, .step = k, .t = t, .y3 = pl->x[PY3], .p = pl->x[PX2] - pl->x[PX3]};
  ls.edges._buffer = edges;
  ls.edges._length = ne;
  ls.edges._maximum = Docking_MAX_OBS;
  ls.edges._release = false;
  /* the controller's sample first: it is the one the plant waits for */
  if (pn->pub_ns) pn->pub_ns[k] = dock_now_ns();
  if (with_sample) {
    Docking_ProbeSensor ps = {.docking_id = id, .step = k, .t = t};
    dock_run_sensor_sample(pl, &ps.extension, &ps.extension_rate, &ps.F_ix);
    rc = dds_write(pn->wr_probe, &ps);
  }
  if (rc == DDS_RETCODE_OK) rc = dds_write(pn->wr_latch, &ls);
  if (rc == DDS_RETCODE_OK && with_sample) {
    /* relative navigation: gap, CoM relative velocity, Chaser CoM velocity */
    Docking_RelNavSensor rn = {.docking_id = id, .step = k, .t = t};
    rn.gap = pl->x[PX3] - pl->x[PX2];
    rn.u_rel = plant_u_rel(pl, pl->x);
    rn.v_chaser = (pn->prm.m1 * pl->x[PV1] + pn->prm.m2 * pl->x[PV2]) / (pn->prm.m1 + pn->prm.m2);
    rc = dds_write(pn->wr_relnav, &rn);
  }
  if (rc != DDS_RETCODE_OK) {
    dock_node_log(&pn->n, "publishing the sensors of step %lld failed: %s", (long long)k, dds_strretcode(rc));
    return DOCK_ERR_IO;
  }
  return DOCK_OK;
}

static int publish_truth(plant_node *pn, const dock_row *row, const plant_step_report *rep, bool last)
{
  Docking_PlantTruth tr;
  memset(&tr, 0, sizeof tr);
  Docking_PlantEvent evs[Docking_MAX_EDGES];
  tr.docking_id = pn->n.opt.docking_id;
  dock_conv_truth_from_row(row, &tr);
  uint32_t ne = 0;
  for (int i = 0; rep != NULL && i < rep->n_events && ne < Docking_MAX_EDGES; i++)
    dock_conv_event_to_sample(&rep->events[i], &evs[ne++]);
  tr.events._buffer = evs;
  tr.events._length = ne;
  tr.events._maximum = Docking_MAX_EDGES;
  tr.events._release = false;
  tr.rejected_commands = pn->pl.rejected_inputs;
  tr.last = last;
  int rc = dds_write(pn->wr_truth, &tr);
  if (rc != DDS_RETCODE_OK) {
    dock_node_log(&pn->n, "publishing PlantTruth of step %lld failed: %s (is dock-recorder stuck?)", (long long)row->k,
                  dds_strretcode(rc));
    return DOCK_ERR_IO;
  }
  return DOCK_OK;
}

static void make_row(const plant_node *pn, int64_t k, double F_c, double F_thr, dock_row *row)
{
  row->k = k;
  row->t = plant_time(&pn->pl);
  memcpy(row->x, pn->pl.x, sizeof row->x);
  plant_contact_force(&pn->pl, &row->F_ix, &row->F_iy);
  row->F_c = F_c;
  row->F_thr = F_thr;
  row->mode = plant_mode_of(&pn->pl);
}

/* Integrate one period; a refused command (NaN, infinite, beyond F_c_max) is counted by
 * plant_step and replaced by the last valid one, which the actuator keeps holding. */
static int step_plant(plant_node *pn, int64_t k, plant_input in, plant_step_report *rep, bool *rejected)
{
  dock_error err = {{0}};
  *rejected = false;
  int rc = plant_step(&pn->pl, &in, rep, &err);
  if (rc == DOCK_ERR_BAD_INPUT) {
    *rejected = true;
    if (pn->pl.rejected_inputs <= MAX_REJECT_LOGS)
      dock_node_log(&pn->n, "step %lld: %s; holding the last valid F_c = %g N, F_thr = %g N%s", (long long)k,
                    err.msg[0] ? err.msg : "command rejected (NaN, infinite or beyond F_c_max)", pn->held.F_c,
                    pn->held.F_thr, pn->pl.rejected_inputs == MAX_REJECT_LOGS ? " (further ones only counted)" : "");
    pn->n.rejected_inputs = pn->pl.rejected_inputs;
    rc = plant_step(&pn->pl, &pn->held, rep, &err);
  } else if (rc == DOCK_OK) {
    pn->held = in;
  }
  if (rc != DOCK_OK) {
    dock_node_log(&pn->n, "plant_step at step %lld failed: %s", (long long)k, err.msg);
    return rc;
  }
  return DOCK_OK;
}

static bool is_last(const plant_node *pn, int64_t k)
{
  return k == pn->k_last || (pn->st.have && pn->st.u.st.run_complete);
}

static int run_lockstep(plant_node *pn, int64_t *k_end)
{
  plant_step_report rep;
  int rc = publish_sensors(pn, 0, NULL, true);
  for (int64_t k = 0; rc == DOCK_OK; k++) {
    *k_end = k;
    if ((rc = await_step(pn, k, 0)) != DOCK_OK) return rc;
    plant_input in = {pn->act_safe ? 0.0 : pn->act.u.act.F_c_applied,
                      pn->guided && !pn->thr_safe ? pn->thr.u.thr.F_thr : 0.0};
    dock_row row;
    make_row(pn, k, pn->act_safe ? 0.0 : pn->act.u.act.F_c_issued, in.F_thr, &row);
    if (is_last(pn, k)) return publish_truth(pn, &row, NULL, true);
    bool rejected;
    if ((rc = step_plant(pn, k, in, &rep, &rejected)) != DOCK_OK) return rc;
    if (rejected) row.F_c = pn->held.F_c;
    if ((rc = publish_truth(pn, &row, &rep, rep.ended)) != DOCK_OK) return rc;
    if (rep.ended) return publish_sensors(pn, k + 1, &rep, false);
    if (dock_node_stop_signal()) return DOCK_ERR_STATE;
    rc = publish_sensors(pn, k + 1, &rep, true);
  }
  return rc;
}

static void sleep_until(int64_t t_ns)
{
  struct timespec ts = {.tv_sec = t_ns / 1000000000, .tv_nsec = t_ns % 1000000000};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) != 0 && !dock_node_stop_signal()) {
  }
}

/* Real time: period k starts at t0 + k dt by the wall clock. The sensors go out at its start;
 * the plant waits for the command of step k until the middle of the period, then integrates
 * with the newest command it holds (older ones count as stale). */
static int run_realtime(plant_node *pn, dock_rt_stats *rs, int64_t *k_end)
{
  const int64_t dt_ns = (int64_t)llround(pn->prm.dt_control * 1e9);
  const int64_t t0 = dock_now_ns() + DDS_MSECS(20);
  plant_step_report rep;
  plant_step_report *prev = NULL;
  int rc = DOCK_OK;
  for (int64_t k = 0;; k++) {
    *k_end = k;
    int64_t start = t0 + k * dt_ns;
    sleep_until(start);
    if (dock_node_stop_signal()) return DOCK_ERR_STATE;
    if ((rc = publish_sensors(pn, k, prev, true)) != DOCK_OK) return rc;
    if ((rc = await_step(pn, k, start + dt_ns / 2)) != DOCK_OK) return rc;
    /* Never a command older than max_age periods: without a fresh one the actuator commands
     * zero force (the safe state), as it does for good once the controller is lost. */
    plant_input in = {0.0, 0.0};
    double F_issued = 0.0;
    int64_t age = pn->act.have ? k - pn->act.step : -1;
    /* the bound holds in periods and in wall time: a late loop does not stretch it */
    int64_t wall_age = pn->act.have ? dock_now_ns() - pn->pub_ns[pn->act.step] : 0;
    if (!pn->act_safe && pn->act.have && age <= pn->max_age && wall_age <= (pn->max_age + 1) * dt_ns) {
      if (wall_age > pn->max_wall_age_ns) pn->max_wall_age_ns = wall_age;
      in.F_c = pn->act.u.act.F_c_applied;
      F_issued = pn->act.u.act.F_c_issued;
      if (age > 0) rs->stale_commands++;
      if (age > pn->max_age_applied) pn->max_age_applied = age;
      dock_rt_stats_add_age(rs, wall_age);
      pn->zeroing = false;
    } else {
      if (!pn->act_safe && pn->act.have) rs->stale_refused++;
      if (!pn->act_safe) {
        pn->zero_periods++;
        if (!pn->zeroing && pn->act.have) {
          pn->zeroing = true;
          pn->safe_step = k;
          pn->safe_after_ms = (double)(dock_now_ns() - pn->act.arrived_ns) * 1e-6;
          if (pn->zero_logs++ < MAX_REJECT_LOGS)
            dock_node_log(&pn->n, "step %lld: newest ActuatorCommand is of step %lld (%.1f ms old), beyond the bound "
                          "of %d periods: refused, zero force (%.1f ms after it arrived)%s", (long long)k,
                          (long long)pn->act.step, (double)wall_age * 1e-6, pn->max_age, pn->safe_after_ms,
                          pn->zero_logs == MAX_REJECT_LOGS ? " (further ones only counted)" : "");
        }
      }
    }
    if (pn->guided && !pn->thr_safe && pn->thr.have) {
      if (k - pn->thr.step <= pn->max_age && dock_now_ns() - pn->pub_ns[pn->thr.step] <= (pn->max_age + 1) * dt_ns)
        in.F_thr = pn->thr.u.thr.F_thr;
      else
        pn->thr_refused++;
    }
    dock_row row;
    make_row(pn, k, F_issued, in.F_thr, &row);
    if (is_last(pn, k)) return publish_truth(pn, &row, NULL, true);
    bool rejected;
    if ((rc = step_plant(pn, k, in, &rep, &rejected)) != DOCK_OK) return rc;
    if (rejected) row.F_c = pn->held.F_c;
    if ((rc = publish_truth(pn, &row, &rep, rep.ended)) != DOCK_OK) return rc;
    if (rep.ended) return publish_sensors(pn, k + 1, &rep, false);
    prev = &rep;
    int64_t late = dock_now_ns() - (start + dt_ns);
    if (late > 0) {
      rs->deadline_misses++;
      if (late > rs->max_late_ns) rs->max_late_ns = late;
    }
  }
}

static int setup(plant_node *pn, int argc, char **argv)
{
  dock_node *n = &pn->n;
  dock_error err = {{0}};
  pn->rd_scn = dock_node_reader(n, DOCK_T_SCENARIO_PARAMS);
  pn->rd_plan = dock_node_reader(n, DOCK_T_APPROACH_PLAN);
  pn->rd_health = dock_node_reader(n, DOCK_T_COMPONENT_HEALTH);
  pn->act = (inbox){.rd = dock_node_reader(n, DOCK_T_ACTUATOR_COMMAND), .topic = "ActuatorCommand", .from = Docking_IMPEDANCE};
  pn->thr = (inbox){.rd = dock_node_reader(n, DOCK_T_THRUST_COMMAND), .topic = "ThrustCommand", .from = Docking_GNC};
  pn->st = (inbox){.rd = dock_node_reader(n, DOCK_T_LATCH_STATUS), .topic = "LatchStatus", .from = Docking_LATCH_MONITOR};
  if (pn->act.rd > 0) dock_watch_init(&pn->act.watch, n, pn->act.rd, pn->act.topic, pn->act.from);
  if (pn->thr.rd > 0) dock_watch_init(&pn->thr.watch, n, pn->thr.rd, pn->thr.topic, pn->thr.from);
  if (pn->st.rd > 0) dock_watch_init(&pn->st.watch, n, pn->st.rd, pn->st.topic, pn->st.from);
  pn->wr_probe = dock_node_writer(n, DOCK_T_PROBE_SENSOR);
  pn->wr_latch = dock_node_writer(n, DOCK_T_LATCH_SENSOR);
  pn->wr_relnav = dock_node_writer(n, DOCK_T_RELNAV_SENSOR);
  pn->wr_truth = dock_node_writer(n, DOCK_T_PLANT_TRUTH);
  if (pn->rd_scn < 0 || pn->rd_plan < 0 || pn->rd_health < 0 || pn->act.rd < 0 || pn->thr.rd < 0 || pn->st.rd < 0 ||
      pn->wr_probe < 0 || pn->wr_latch < 0 || pn->wr_relnav < 0 || pn->wr_truth < 0)
    return DOCK_ERR_IO;

  dock_params local;
  if (n->opt.scenario_given && dock_cli_load_scenario(argc, argv, &local, &err) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return DOCK_ERR_BAD_PARAM;
  }
  dock_node_health(n, Docking_WAITING, 0, 0.0, "waiting for ScenarioParams and ApproachPlan from dock-gnc");
  int rc = dock_node_wait_scenario(n, pn->rd_scn, n->opt.scenario_given ? &local : NULL, &pn->prm, &pn->hash);
  if (rc != DOCK_OK) return rc;
  if ((rc = dock_node_wait_plan(&pn->n, pn->rd_plan, pn->hash, &pn->plan)) != DOCK_OK) return rc;
  pn->guided = pn->prm.approach == DOCK_APPROACH_GUIDED;
  if ((rc = plant_init(&pn->pl, &pn->prm, &err)) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return rc;
  }
  double x0[PLANT_NX];
  if (pn->guided)
    plant_initial_state_guided(&pn->prm, x0);
  else
    plant_initial_state_coast(&pn->prm, pn->plan.U_planned, x0);
  if ((rc = plant_reset(&pn->pl, x0, &err)) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return rc;
  }
  pn->k_last = dock_run_last_sample(&pn->prm);
  pn->held = (plant_input){0.0, 0.0}; /* the actuator applies zero before its first command */

  dds_entity_t ents[8];
  int ne = 0;
  ents[ne++] = pn->wr_probe;
  ents[ne++] = pn->wr_latch;
  ents[ne++] = pn->act.rd;
  ents[ne++] = pn->st.rd;
  if (pn->guided) {
    ents[ne++] = pn->wr_relnav;
    ents[ne++] = pn->thr.rd;
  }
  Docking_ComponentId peers[4];
  int np = 0;
  peers[np++] = Docking_IMPEDANCE;
  peers[np++] = Docking_LATCH_MONITOR;
  peers[np++] = Docking_GNC;
  if (pn->need_recorder) {
    ents[ne++] = pn->wr_truth;
    peers[np++] = Docking_RECORDER;
  }
  return dock_node_wait_matched(n, ents, ne, pn->rd_health, peers, np);
}

/* The end of the run: dispose the sensor instances (readers see "run over", not "plant gone"),
 * and wait until the readers have acknowledged everything. */
static void end_run(plant_node *pn)
{
  Docking_ProbeSensor key = {.docking_id = pn->n.opt.docking_id};
  dds_entity_t ws[] = {pn->wr_truth, pn->wr_latch, pn->wr_probe, pn->wr_relnav};
  for (size_t i = 0; i < sizeof ws / sizeof ws[0]; i++) (void)dds_dispose(ws[i], &key);
  for (size_t i = 0; i < sizeof ws / sizeof ws[0]; i++) (void)dds_wait_for_acks(ws[i], DDS_SECS(5));
}

static void report_realtime(plant_node *pn, dock_rt_stats *rs, int64_t steps)
{
  dock_node_log(&pn->n,
                "realtime: %lld periods of %g ms, %lld deadline misses (worst %.3f ms late), %lld stale commands, "
                "command age p50 %.1f us p99 %.1f us max %.1f us",
                (long long)steps, pn->prm.dt_control * 1e3, (long long)rs->deadline_misses, (double)rs->max_late_ns * 1e-6,
                (long long)rs->stale_commands, (double)dock_rt_stats_age_quantile(rs, 0.5) * 1e-3,
                (double)dock_rt_stats_age_quantile(rs, 0.99) * 1e-3, (double)dock_rt_stats_age_quantile(rs, 1.0) * 1e-3);
  dock_node_log(&pn->n,
                "commands: bound %d periods; %lld applied late within the bound, %lld refused as older than the bound, "
                "%lld periods at zero force for want of a fresh command, oldest applied %lld periods (%.3f ms, bound "
                "%.3f ms); %lld stale thrust commands refused",
                pn->max_age, (long long)rs->stale_commands, (long long)rs->stale_refused, (long long)pn->zero_periods,
                (long long)pn->max_age_applied, (double)pn->max_wall_age_ns * 1e-6,
                (pn->max_age + 1) * pn->prm.dt_control * 1e3, (long long)pn->thr_refused);
}

int main(int argc, char **argv)
{
  static plant_node pn; /* the plant's matrices: off the stack */
  dock_node_opts opt;
  dock_node_opts_defaults(&opt);
  pn.need_recorder = true;
  pn.max_age = 5;
  for (int i = 1; i < argc; i++) {
    int w = dock_node_parse_common(NAME, argc, argv, i, &opt);
    if (w < 0) return DOCK_EXIT_BAD_INPUT;
    if (w > 0) {
      i += w - 1;
      continue;
    }
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage(stdout);
      return 0;
    } else if (strcmp(argv[i], "--no-recorder") == 0) {
      pn.need_recorder = false;
    } else if (strcmp(argv[i], "--max-command-age") == 0 && i + 1 < argc) {
      char *end = NULL;
      long v = strtol(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0' || v < 0 || v > 1000) {
        fprintf(stderr, NAME ": --max-command-age '%s': expected an integer in [0, 1000]\n", argv[i]);
        return DOCK_EXIT_BAD_INPUT;
      }
      pn.max_age = (int)v;
    } else {
      fprintf(stderr, NAME ": unknown option '%s' (see --help)\n", argv[i]);
      return DOCK_EXIT_BAD_INPUT;
    }
  }
  dock_node_install_signals();
  if (dock_node_init(&pn.n, NAME, Docking_PLANT, &opt) != DOCK_OK) return DOCK_EXIT_FAILURE;
  int rc = setup(&pn, argc, argv);
  int64_t k_end = 0;
  dock_rt_stats rs;
  memset(&rs, 0, sizeof rs);
  if (rc == DOCK_OK) {
    pn.pub_ns = calloc((size_t)pn.k_last + 2, sizeof *pn.pub_ns);
    if (pn.pub_ns == NULL || dock_rt_stats_init(&rs, pn.k_last + 2) != 0) {
      dock_node_log(&pn.n, "out of memory");
      rc = DOCK_ERR_IO;
    }
  }
  if (rc == DOCK_OK) {
    char detail[160];
    snprintf(detail, sizeof detail, "%s, U = %.17g m/s, up to %lld steps of %g s",
             opt.time_mode == DOCK_TIME_LOCKSTEP ? "lockstep" : "realtime", pn.plan.U_planned, (long long)pn.k_last,
             pn.prm.dt_control);
    dock_node_health(&pn.n, Docking_RUNNING, 0, 0.0, detail);
    rc = opt.time_mode == DOCK_TIME_LOCKSTEP ? run_lockstep(&pn, &k_end) : run_realtime(&pn, &rs, &k_end);
  }
  int status = 0;
  if (rc == DOCK_OK) {
    end_run(&pn);
    if (opt.time_mode == DOCK_TIME_REALTIME) report_realtime(&pn, &rs, k_end + 1);
    char detail[200];
    snprintf(detail, sizeof detail, "run over at step %lld (t = %.6f s), %lld rejected commands%s", (long long)k_end,
             (double)k_end * pn.prm.dt_control, (long long)pn.pl.rejected_inputs,
             pn.act_safe ? ", SAFE (zero force) since the controller was lost" : "");
    if (pn.act.watch.losses > 0 && !pn.act_safe)
      snprintf(detail + strlen(detail), sizeof detail - strlen(detail), ", controller lost %d time(s) and back",
               pn.act.watch.losses);
    dock_node_health(&pn.n, Docking_DONE, k_end, plant_time(&pn.pl), detail);
  } else if (dock_node_stop_signal()) {
    dock_node_log(&pn.n, "stopped by signal %d at step %lld", dock_node_stop_signal(), (long long)k_end);
    status = DOCK_EXIT_STOPPED;
  } else {
    dock_node_health(&pn.n, Docking_FAILED, k_end, plant_time(&pn.pl), "see the log");
    status = rc == DOCK_ERR_BAD_PARAM ? DOCK_EXIT_BAD_INPUT : DOCK_EXIT_FAILURE;
  }
  dock_rt_stats_fini(&rs);
  free(pn.pub_ns);
  dock_node_fini(&pn.n);
  return status;
}
