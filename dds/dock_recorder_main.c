/*
 * dock-recorder: writes trajectory.csv and summary.json from PlantTruth and LatchStatus with
 * sim/dock_output.h's writers, the code dock-sim uses, so both give the same bytes.
 * ScenarioParams and ApproachPlan are TRANSIENT_LOCAL: a recorder that joins late gets them.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_cli.h"
#include "dock_convert.h"
#include "dock_node.h"
#include "dock_output.h"

#define NAME "dock-recorder"

typedef struct rec_node {
  dock_node n;
  dock_params prm;
  uint64_t hash;
  const char *out_dir;
  dds_entity_t rd_scn, rd_plan, rd_truth, rd_status;
  Docking_ApproachPlan plan;
  dock_trajectory_writer traj;
  bool traj_open;
  int64_t next_step, rejected;
  double t_end;
  bool have_last, have_final, plant_ended;
  Docking_LatchStatus final;
  plant_event *events;
  int n_events, cap_events;
} rec_node;

static int take_plan(rec_node *r)
{
  int64_t t0 = dock_now_ns();
  for (;;) {
    void *buf[1] = {NULL};
    dds_sample_info_t info;
    int got = dds_take(r->rd_plan, buf, &info, 1, 1);
    if (got > 0) {
      const Docking_ApproachPlan *p = buf[0];
      bool ok = info.valid_data && dock_node_mine(&r->n, p->docking_id) && p->scenario_hash == r->hash;
      if (ok) r->plan = *p;
      dds_return_loan(r->rd_plan, buf, got);
      if (ok) return DOCK_OK;
      continue;
    }
    if (dock_node_stop_signal()) return DOCK_ERR_STATE;
    if ((double)(dock_now_ns() - t0) * 1e-9 > r->n.opt.startup_timeout) {
      dock_node_log(&r->n, "no ApproachPlan for scenario %016llx within %g s (dock-gnc)", (unsigned long long)r->hash,
                    r->n.opt.startup_timeout);
      return DOCK_ERR_STATE;
    }
    dds_sleepfor(DDS_MSECS(10));
  }
}

static int setup(rec_node *r, int argc, char **argv)
{
  dock_node *n = &r->n;
  dock_error err = {{0}};
  r->rd_scn = dock_node_reader(n, DOCK_T_SCENARIO_PARAMS);
  r->rd_plan = dock_node_reader(n, DOCK_T_APPROACH_PLAN);
  r->rd_truth = dock_node_reader(n, DOCK_T_PLANT_TRUTH);
  r->rd_status = dock_node_reader(n, DOCK_T_LATCH_STATUS);
  if (r->rd_scn < 0 || r->rd_plan < 0 || r->rd_truth < 0 || r->rd_status < 0) return DOCK_ERR_IO;
  dock_params local;
  if (n->opt.scenario_given && dock_cli_load_scenario(argc, argv, &local, &err) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return DOCK_ERR_BAD_PARAM;
  }
  dock_node_health(n, Docking_WAITING, 0, 0.0, "waiting for ScenarioParams and ApproachPlan");
  int rc = dock_node_wait_scenario(n, r->rd_scn, n->opt.scenario_given ? &local : NULL, &r->prm, &r->hash);
  if (rc != DOCK_OK || (rc = take_plan(r)) != DOCK_OK) return rc;
  dock_node_log(n, "got ScenarioParams %016llx and ApproachPlan (U = %.17g m/s)", (unsigned long long)r->hash,
                r->plan.U_planned);
  if ((rc = dock_trajectory_open(&r->traj, r->out_dir, &err)) != DOCK_OK) {
    dock_node_log(n, "%s", err.msg);
    return rc;
  }
  r->traj_open = true;
  dds_entity_t ents[] = {r->rd_truth, r->rd_status};
  return dock_node_wait_matched(n, ents, 2, 0, NULL, 0);
}

static int add_event(rec_node *r, const plant_event *ev)
{
  if (r->n_events == r->cap_events) {
    int cap = r->cap_events ? 2 * r->cap_events : 64;
    plant_event *e = realloc(r->events, sizeof *e * (size_t)cap);
    if (e == NULL) return DOCK_ERR_IO;
    r->events = e;
    r->cap_events = cap;
  }
  r->events[r->n_events++] = *ev;
  return DOCK_OK;
}

static int on_truth(rec_node *r, const Docking_PlantTruth *s)
{
  dock_error err = {{0}};
  if (r->have_last) return DOCK_OK;
  if (s->step != r->next_step) {
    dock_node_log(&r->n, "PlantTruth of step %lld arrived where step %lld was due: rows lost", (long long)s->step,
                  (long long)r->next_step);
    return DOCK_ERR_STATE;
  }
  dock_row row;
  dock_conv_row_from_truth(s, &row);
  if (dock_trajectory_write(&r->traj, &row, &err) != DOCK_OK) {
    dock_node_log(&r->n, "%s", err.msg);
    return DOCK_ERR_IO;
  }
  for (uint32_t i = 0; i < s->events._length; i++) {
    plant_event ev;
    dock_conv_event_from_sample(&s->events._buffer[i], &ev);
    if (add_event(r, &ev) != DOCK_OK) {
      dock_node_log(&r->n, "out of memory");
      return DOCK_ERR_IO;
    }
  }
  r->next_step++;
  r->t_end = s->t;
  r->rejected = s->rejected_commands;
  r->have_last = s->last;
  return DOCK_OK;
}

static int run(rec_node *r)
{
  int64_t last_ns = dock_now_ns();
  bool started = false;
  while (!(r->have_last && r->have_final)) {
    void *buf[32] = {NULL};
    dds_sample_info_t info[32];
    int got = dds_take(r->rd_truth, buf, info, 32, 32);
    int rc = DOCK_OK;
    for (int i = 0; i < got && rc == DOCK_OK; i++) {
      if (info[i].valid_data && dock_node_mine(&r->n, ((Docking_PlantTruth *)buf[i])->docking_id)) {
        rc = on_truth(r, buf[i]);
        started = true;
        last_ns = dock_now_ns();
      }
      if (info[i].instance_state != DDS_IST_ALIVE) r->plant_ended = true;
    }
    if (got > 0) dds_return_loan(r->rd_truth, buf, got);
    if (rc != DOCK_OK) return rc;
    buf[0] = NULL;
    int gots = dds_take(r->rd_status, buf, info, 8, 8);
    for (int i = 0; i < gots; i++) {
      const Docking_LatchStatus *s = buf[i];
      if (info[i].valid_data && dock_node_mine(&r->n, s->docking_id) && s->run_complete && !r->have_final) {
        r->final = *s;
        r->have_final = true;
      }
    }
    if (gots > 0) dds_return_loan(r->rd_status, buf, gots);
    if (r->have_last && r->have_final) break;
    /* the instance state shows on every sample still queued: the end counts once they are taken */
    if (r->plant_ended && !r->have_last && got <= 0) {
      dock_node_log(&r->n, "dock-plant left before the last row (after step %lld)", (long long)r->next_step - 1);
      return DOCK_ERR_STATE;
    }
    if (dock_node_stop_signal()) return DOCK_ERR_STATE;
    double quiet = (double)(dock_now_ns() - last_ns) * 1e-9;
    double limit = started ? r->n.opt.step_timeout : r->n.opt.startup_timeout;
    if (quiet > limit) {
      dock_node_log(&r->n, "nothing recorded for %g s: %s", limit,
                    r->have_last ? "no final LatchStatus from dock-latch-monitor" : "dock-plant stopped publishing");
      return DOCK_ERR_STATE;
    }
    if (got <= 0 && gots <= 0) dock_node_wait(&r->n, DDS_MSECS(100));
  }
  return DOCK_OK;
}

static int write_files(rec_node *r)
{
  dock_error err = {{0}};
  dock_run_result res;
  memset(&res, 0, sizeof res);
  dock_conv_summary_from_status(&r->final, &res.summary);
  res.U = r->plan.U_planned;
  res.U_planned = !r->prm.given[DP_U];
  res.samples = r->next_step;
  res.t_end = r->t_end;
  res.rejected_commands = r->rejected;
  r->traj_open = false;
  if (dock_trajectory_close(&r->traj, &err) != DOCK_OK ||
      dock_summary_write(r->out_dir, &r->prm, &res, r->events, r->n_events, NULL, &err) != DOCK_OK) {
    dock_node_log(&r->n, "%s", err.msg);
    return DOCK_ERR_IO;
  }
  dock_node_log(&r->n, "wrote %s/trajectory.csv (%lld rows) and %s/summary.json: %s", r->out_dir,
                (long long)r->next_step, r->out_dir, latch_verdict_name(res.summary.verdict));
  return DOCK_OK;
}

int main(int argc, char **argv)
{
  static rec_node r;
  dock_node_opts opt;
  dock_node_opts_defaults(&opt);
  for (int i = 1; i < argc; i++) {
    int w = dock_node_parse_common(NAME, argc, argv, i, &opt);
    if (w < 0) return DOCK_EXIT_BAD_INPUT;
    if (w > 0) {
      i += w - 1;
      continue;
    }
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      printf("usage: " NAME " --out DIR [flags]\nRecords PlantTruth and LatchStatus into DIR/trajectory.csv and "
             "DIR/summary.json.\n%s%s",
             dock_cli_scenario_usage(), dock_node_common_usage());
      return 0;
    } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
      r.out_dir = argv[++i];
    } else {
      fprintf(stderr, NAME ": unknown or incomplete option '%s' (see --help)\n", argv[i]);
      return DOCK_EXIT_BAD_INPUT;
    }
  }
  if (r.out_dir == NULL) {
    fprintf(stderr, NAME ": --out DIR is required\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  dock_node_install_signals();
  if (dock_node_init(&r.n, NAME, Docking_RECORDER, &opt) != DOCK_OK) return DOCK_EXIT_FAILURE;
  int rc = setup(&r, argc, argv);
  if (rc == DOCK_OK) {
    dock_node_health(&r.n, Docking_RUNNING, 0, 0.0, "recording");
    rc = run(&r);
  }
  if (rc == DOCK_OK) rc = write_files(&r);
  if (r.traj_open) dock_trajectory_abort(&r.traj); /* a failed run leaves no partial trajectory */
  free(r.events);
  char detail[64];
  snprintf(detail, sizeof detail, "%lld rows recorded", (long long)r.next_step);
  return dock_node_finish(&r.n, rc, r.next_step - 1, r.t_end, detail);
}
