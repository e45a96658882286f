/*
 * dock-replay (issue 12, item 4): regression-tests a component against a recording. It takes the
 * place of dock-plant and dock-gnc for one live component: republishes the recorded inputs of the
 * component's role (ScenarioParams and ApproachPlan as dock-gnc published them, then the pacing
 * sensor sample of each step) in lockstep, waits for the component's answer of each step and
 * compares every IDL field of it with the recorded answer of that step, bit for bit.
 * docs/recording.md ("Regression-testing a controller"). Exit: 0 no mismatch, 1 mismatches or the
 * component failed to answer, 2 bad input, 3 stopped by a signal.
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_answer_gate.h"
#include "dock_cli.h"
#include "dock_fault.h"
#include "dock_gnc_node.h"
#include "dock_node.h"
#include "dock_scenario_text.h"
#include "dock_version.h"
#include "h5_record.h"
#include "replay_compare.h"

#define NAME "dock-replay"

/* A role: the topic that paces it (one sample per step), its answer, and what it waits for first. */
typedef struct replay_role {
  const char *name;
  Docking_ComponentId id;
  dock_topic_id input, answer;
  bool needs_plan;
  bool (*run_over)(const void *answer); /* the component answers no further step after this one (NULL: never) */
} replay_role;

/* The monitor answers nothing once its run is complete (components/latch-monitor) */
static bool status_complete(const void *answer) { return ((const Docking_LatchStatus *)answer)->run_complete; }

static const replay_role roles[] = {
    {"dock-impedance", Docking_IMPEDANCE, DOCK_T_PROBE_SENSOR, DOCK_T_ACTUATOR_COMMAND, true, NULL},
    {"dock-latch-monitor", Docking_LATCH_MONITOR, DOCK_T_LATCH_SENSOR, DOCK_T_LATCH_STATUS, false, status_complete},
};
#define N_ROLES (sizeof roles / sizeof roles[0])

typedef struct replay_opts {
  dock_node_opts node;
  const char *recording;
  const replay_role *role;
  const char *json;
} replay_opts;

/* The recording, in the order it is replayed. */
typedef struct replay_rec {
  h5_rows in, out, scn, plan;
  int64_t n;                        /* [-] steps to replay */
  int64_t *in_row, *out_row;        /* per replayed step: its input row, its recorded answer's row (-1: none) */
  Docking_ScenarioParams *scenario; /* what the component is given (8 kB: not on the stack) */
  Docking_ApproachPlan plan_sample;
  bool changed_scenario; /* --scenario / --set: not the recording's */
} replay_rec;

/* What the replay found. */
typedef struct replay_result {
  int64_t replayed, mismatches, first_step, fields_first, unrecorded;
  replay_diff first;
  char failure[300]; /* why it stopped early ("" : it did not) */
} replay_result;

static int parse_role(const char *value, void *dest, char *why, size_t len)
{
  for (size_t r = 0; r < N_ROLES; r++)
    if (strcmp(value, roles[r].name) == 0) {
      *(const replay_role **)dest = &roles[r];
      return 0;
    }
  snprintf(why, len, "unknown role (dock-impedance or dock-latch-monitor)");
  return -1;
}

static const dock_opt replay_flag_opts[] = {
    {.name = "role",
     .kind = DOCK_OPT_CALL,
     .arg = "ROLE",
     .offset = offsetof(replay_opts, role),
     .check = parse_role,
     .help = "dock-impedance (ProbeSensor in, ActuatorCommand compared) or dock-latch-monitor\n"
             "(LatchSensor in, LatchStatus compared)"},
    {.name = "json",
     .kind = DOCK_OPT_STRING,
     .arg = "FILE",
     .offset = offsetof(replay_opts, json),
     .help = "also write the result as one JSON object"},
    {0}};

static const dock_opt_program replay_prog = {
    .name = NAME,
    .synopsis = "RECORDING --role ROLE [--json FILE] [--scenario FILE] [--set NAME=VALUE]... [common flags]",
    .intro = "\n"
             "Replays the recorded inputs of one component's role in lockstep to a live component of that role (started\n"
             "with the same --domain, e.g. `dock-impedance --domain N --time lockstep`), and compares every field of each\n"
             "of its answers with the recorded one, bit for bit. RECORDING is a run folder with dock-recorder's\n"
             "recording.h5 (dock-launch --out DIR). Prints one line: the steps replayed, the first mismatch (step, topic,\n"
             "field, both values) and the number of mismatching steps. Exit 0: no mismatch; 1: mismatches, or the\n"
             "component did not answer; 2: bad input; 3: stopped.\n",
    .epilog = "--scenario and --set give the component this scenario instead of the recording's (built as every\n"
              "program builds it: case F defaults, the file, the overrides), with the plan dock-gnc computes for it:\n"
              "a gain change regression-tested on recorded inputs.\n",
    .max_args = 1};

/* @return DOCK_OPT_GO to go on, else the exit status */
static int parse(int argc, char **argv, replay_opts *o)
{
  static dock_opt_result res; /* 6 kB */
  int st = dock_node_parse_flags(&replay_prog, replay_flag_opts, o, argc, argv, &o->node, &res);
  if (st != DOCK_OPT_GO) return st;
  if (res.n_args == 1) o->recording = res.args[0];
  if (o->recording == NULL || o->role == NULL) {
    fprintf(stderr, NAME ": %s missing (usage: " NAME " RECORDING --role ROLE; see --help)\n",
            o->recording == NULL ? "RECORDING" : "--role");
    return DOCK_EXIT_BAD_INPUT;
  }
  return DOCK_OPT_GO;
}

/* ---- The recording ---- */

static int64_t step_of(h5_rows *r, int64_t i)
{
  const void *s = h5_rows_sample(r, i);
  int64_t step;
  memcpy(&step, (const unsigned char *)s + offsetof(Docking_ProbeSensor, step), sizeof step);
  return step;
}

/* The steps to replay: the input's rows the recorder accepted, each step once (a durable history
 * replayed after a restart repeats a step), in order; and the first accepted answer of each. */
static int index_steps(replay_rec *r, const char *what, dock_error *err)
{
  r->in_row = calloc((size_t)r->in.n + 1, sizeof *r->in_row);
  r->out_row = calloc((size_t)r->in.n + 1, sizeof *r->out_row);
  if (r->in_row == NULL || r->out_row == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  int64_t last = -1;
  for (int64_t i = 0; i < r->in.n; i++) {
    int64_t k = step_of(&r->in, i);
    if (h5_rows_rx(&r->in, i)->refused || k <= last) continue;
    r->out_row[r->n] = -1;
    r->in_row[r->n++] = i;
    last = k;
  }
  if (r->n == 0) return dock_fail(err, DOCK_ERR_BAD_INPUT, "%s: no %s row to replay", what, replay_short_name(r->in.st));
  /* steps only grow: the answer of the replayed step j is found by a binary search on the input's steps */
  for (int64_t i = 0; i < r->out.n; i++) {
    if (h5_rows_rx(&r->out, i)->refused) continue;
    int64_t k = step_of(&r->out, i), lo = 0, hi = r->n - 1;
    while (lo < hi) {
      int64_t mid = (lo + hi) / 2;
      if (step_of(&r->in, r->in_row[mid]) < k)
        lo = mid + 1;
      else
        hi = mid;
    }
    if (step_of(&r->in, r->in_row[lo]) == k && r->out_row[lo] < 0) r->out_row[lo] = i;
  }
  return DOCK_OK;
}

/* The recorded ScenarioParams (and, for the controller, the ApproachPlan of that scenario). */
static int recorded_scenario(replay_rec *r, const replay_role *role, const char *what, dock_error *err)
{
  int64_t s = -1, p = -1;
  for (int64_t i = 0; i < r->scn.n && s < 0; i++)
    if (!h5_rows_rx(&r->scn, i)->refused) s = i;
  if (s < 0) return dock_fail(err, DOCK_ERR_BAD_INPUT, "%s: no ScenarioParams row", what);
  memcpy(r->scenario, h5_rows_sample(&r->scn, s), sizeof *r->scenario);
  if (dock_scenario_hash(r->scenario->ini) != r->scenario->hash)
    return dock_fail(err, DOCK_ERR_BAD_INPUT, "%s: the recorded ScenarioParams' hash does not match its text", what);
  for (int64_t i = 0; i < r->plan.n && p < 0; i++) {
    const Docking_ApproachPlan *pl = h5_rows_sample(&r->plan, i);
    if (!h5_rows_rx(&r->plan, i)->refused && pl->scenario_hash == r->scenario->hash) p = i;
  }
  if (p < 0 && role->needs_plan)
    return dock_fail(err, DOCK_ERR_BAD_INPUT, "%s: no ApproachPlan row of the recorded scenario %016" PRIx64, what,
                     r->scenario->hash);
  if (p >= 0) memcpy(&r->plan_sample, h5_rows_sample(&r->plan, p), sizeof r->plan_sample);
  return DOCK_OK;
}

/* --scenario / --set: the scenario under test, and the plan dock-gnc would publish for it. */
static int changed_scenario(replay_rec *r, const replay_opts *o, dock_error *err)
{
  dock_params prm;
  dock_design d;
  bool refined;
  int rc = dock_cli_scenario_load(&o->node.scenario, &prm, err);
  if (rc != DOCK_OK) return rc;
  r->changed_scenario = true;
  return dock_gnc_scenario_and_plan(&prm, o->node.docking_id, r->scenario, &r->plan_sample, &d, &refined, err);
}

static void rec_free(replay_rec *r)
{
  h5_rows_free(&r->in);
  h5_rows_free(&r->out);
  h5_rows_free(&r->scn);
  h5_rows_free(&r->plan);
  free(r->in_row);
  free(r->out_row);
  free(r->scenario);
}

static int load_recording(replay_rec *r, const replay_opts *o, dock_error *err)
{
  const replay_role *role = o->role;
  char what[1200];
  snprintf(what, sizeof what, "%s/recording.h5", o->recording);
  r->scenario = calloc(1, sizeof *r->scenario);
  if (r->scenario == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  int rc;
  if ((rc = h5_record_read(o->recording, role->input, &r->in, err)) != DOCK_OK ||
      (rc = h5_record_read(o->recording, role->answer, &r->out, err)) != DOCK_OK ||
      (rc = h5_record_read(o->recording, DOCK_T_SCENARIO_PARAMS, &r->scn, err)) != DOCK_OK ||
      (rc = h5_record_read(o->recording, DOCK_T_APPROACH_PLAN, &r->plan, err)) != DOCK_OK ||
      (rc = index_steps(r, what, err)) != DOCK_OK || (rc = recorded_scenario(r, role, what, err)) != DOCK_OK)
    return rc;
  if (o->node.scenario_given) return changed_scenario(r, o, err);
  return DOCK_OK;
}

/* ---- The replay ---- */

typedef struct replay_dds {
  dock_node n;
  dds_entity_t wr_scn, wr_plan, wr_in, rd_out, rd_health;
} replay_dds;

/* A ComponentHealth sample counts only from the participant whose writer answers us (the
 * executor's rule, dds/dock_exec.c: the sender must be in the role it names). */
static bool health_from_role(void *ctx, const Docking_ComponentHealth *h, dds_instance_handle_t writer, bool say)
{
  const replay_dds *d = ctx;
  (void)h;
  (void)say;
  return dock_sender_in_role(d->rd_health, writer, d->rd_out, true);
}

static int open_dds(replay_dds *d, const replay_opts *o, replay_rec *r)
{
  /* in the plant's role: it publishes the sensor the component is paced by */
  if (dock_node_init(&d->n, NAME, Docking_PLANT, &o->node) != DOCK_OK) return DOCK_ERR_IO;
  d->wr_scn = dock_node_writer(&d->n, DOCK_T_SCENARIO_PARAMS);
  d->wr_plan = o->role->needs_plan ? dock_node_writer(&d->n, DOCK_T_APPROACH_PLAN) : 0;
  d->wr_in = dock_node_writer(&d->n, o->role->input);
  d->rd_out = dock_node_reader(&d->n, o->role->answer);
  d->rd_health = dock_node_reader_unattached(&d->n, DOCK_T_COMPONENT_HEALTH);
  if (d->wr_scn < 0 || d->wr_plan < 0 || d->wr_in < 0 || d->rd_out < 0 || d->rd_health < 0) return DOCK_ERR_IO;
  d->n.health_sender_ok = health_from_role;
  d->n.health_ctx = d;
  r->scenario->docking_id = o->node.docking_id;
  r->plan_sample.docking_id = o->node.docking_id;
  int rc = dds_write(d->wr_scn, r->scenario);
  if (rc == DDS_RETCODE_OK && o->role->needs_plan) rc = dds_write(d->wr_plan, &r->plan_sample);
  if (rc != DDS_RETCODE_OK) {
    dock_node_log(&d->n, "publishing the scenario failed: %s", dds_strretcode(rc));
    return DOCK_ERR_IO;
  }
  dock_node_log(&d->n, "scenario %016" PRIx64 " published (%s)", r->scenario->hash,
                r->changed_scenario ? "--scenario/--set, with its plan as dock-gnc computes it" : "the recording's");
  const dds_entity_t ents[] = {d->wr_in, d->rd_out};
  return dock_node_wait_matched(&d->n, ents, 2, d->rd_health, &o->role->id, 1);
}

/* The role's health says FAILED: its detail into @p res. */
static bool role_failed(replay_dds *d, const replay_role *role, replay_result *res)
{
  void *buf[8];
  dds_sample_info_t info[8];
  bool failed = false;
  int got;
  do {
    buf[0] = NULL;
    got = dds_take(d->rd_health, buf, info, 8, 8);
    for (int i = 0; i < got && !failed; i++) {
      const Docking_ComponentHealth *h = buf[i];
      if (!info[i].valid_data || !dock_node_mine(&d->n, h->docking_id) || h->component != role->id ||
          h->state != Docking_FAILED || !health_from_role(d, h, info[i].publication_handle, true))
        continue;
      snprintf(res->failure, sizeof res->failure, "%s reports FAILED at step %" PRId64 ": %s", role->name, h->step, h->detail);
      failed = true;
    }
    if (got > 0) dds_return_loan(d->rd_health, buf, got);
  } while (got == 8 && !failed);
  return failed;
}

/* Take the answers; the one of step @p k compared with the recorded row @p rec_row (-1: none).
 * @return 1 when it came, 0 not yet. */
static int take_answer(replay_dds *d, const replay_role *role, replay_rec *r, int64_t k, int64_t rec_row, replay_result *res,
                       bool *ends)
{
  void *buf[16];
  dds_sample_info_t info[16];
  int found = 0, got;
  do {
    buf[0] = NULL;
    got = dds_take(d->rd_out, buf, info, 16, 16);
    for (int i = 0; i < got; i++) {
      const Docking_ActuatorCommand *head = buf[i]; /* every sample starts docking_id, step */
      if (!info[i].valid_data || !dock_node_mine(&d->n, head->docking_id) || head->step != k || found) continue;
      found = 1;
      if (role->run_over != NULL) *ends = role->run_over(buf[i]);
      if (rec_row < 0) {
        res->unrecorded++;
        continue;
      }
      void *rec = h5_rows_sample(&r->out, rec_row);
      memcpy(rec, &d->n.opt.docking_id, sizeof d->n.opt.docking_id); /* the key names our docking, not the recorded one */
      replay_diff diff;
      int n = replay_compare(r->out.st, rec, buf[i], &diff);
      if (n > 0 && res->mismatches++ == 0) {
        res->first = diff;
        res->first_step = k;
        res->fields_first = n;
      }
    }
    if (got > 0) dds_return_loan(d->rd_out, buf, got);
  } while (got == 16);
  return found;
}

/* Wait for the answer of step @p k. @return DOCK_OK, or DOCK_ERR_STATE with res->failure said. */
static int await_answer(replay_dds *d, const replay_role *role, replay_rec *r, int64_t j, replay_result *res, bool *ends)
{
  int64_t k = step_of(&r->in, r->in_row[j]), t0 = dock_now_ns(), gone_since = 0;
  for (;;) {
    dock_live_assert(&d->n);
    if (take_answer(d, role, r, k, r->out_row[j], res, ends)) return DOCK_OK;
    if (dock_node_stopping(&d->n)) return DOCK_ERR_STATE;
    if (role_failed(d, role, res)) return DOCK_ERR_STATE;
    if (dock_writer_gone(d->rd_out, &gone_since)) {
      snprintf(res->failure, sizeof res->failure, "%s left before answering step %" PRId64 " (no %s writer any more)", role->name,
               k, dock_topic_info_of(role->answer)->name);
      return DOCK_ERR_STATE;
    }
    if ((double)(dock_now_ns() - t0) * 1e-9 > d->n.opt.step_timeout) {
      snprintf(res->failure, sizeof res->failure, "%s did not answer step %" PRId64 " within %g s (no %s)", role->name, k,
               d->n.opt.step_timeout, dock_topic_info_of(role->answer)->name);
      return DOCK_ERR_STATE;
    }
    dock_node_wait(&d->n, dock_live_tick_ns(&d->n));
  }
}

/* The component ended its run at the replayed step @p j, before the recording's last input. In real
 * time the plant runs a few periods past the monitor's end, which answers none of them: if the
 * recorded component answered none either, the replay is over; else it is a mismatch of the end. */
static int after_the_end(replay_dds *d, const replay_role *role, replay_rec *r, int64_t j, replay_result *res)
{
  int64_t answered = 0;
  for (int64_t i = j + 1; i < r->n; i++) answered += r->out_row[i] >= 0;
  int64_t k = step_of(&r->in, r->in_row[j]);
  if (answered == 0) {
    dock_node_log(&d->n,
                  "%s ended its run at step %" PRId64 ", as the recorded one did: the %" PRId64
                  " recorded inputs after it, which it answered neither, are not replayed",
                  role->name, k, r->n - j - 1);
    return DOCK_OK;
  }
  snprintf(res->failure, sizeof res->failure,
           "%s ended its run at step %" PRId64 ": %" PRId64 " recorded steps after it not replayed (%" PRId64
           " of them answered in the recording)",
           role->name, k, r->n - j - 1, answered);
  return DOCK_ERR_STATE;
}

/* Step by step: the input of step k out, its answer in and compared, then k + 1. */
static int replay_steps(replay_dds *d, const replay_role *role, replay_rec *r, replay_result *res)
{
  for (int64_t j = 0; j < r->n; j++) {
    void *in = h5_rows_sample(&r->in, r->in_row[j]);
    memcpy(in, &d->n.opt.docking_id, sizeof d->n.opt.docking_id);
    int rc = dds_write(d->wr_in, in);
    if (rc != DDS_RETCODE_OK) {
      snprintf(res->failure, sizeof res->failure, "publishing %s of step %" PRId64 " failed: %s",
               dock_topic_info_of(role->input)->name, step_of(&r->in, r->in_row[j]), dds_strretcode(rc));
      return DOCK_ERR_IO;
    }
    bool ends = false;
    if ((rc = await_answer(d, role, r, j, res, &ends)) != DOCK_OK) return rc;
    res->replayed++;
    if (ends && j + 1 < r->n) return after_the_end(d, role, r, j, res);
  }
  return DOCK_OK;
}

/* The run is over: the pacing instance disposed (the component sees "run over", not "plant gone",
 * and ends cleanly), and acknowledged before the participant goes. */
static void end_run(replay_dds *d)
{
  Docking_ProbeSensor key = {.docking_id = d->n.opt.docking_id};
  (void)dds_dispose(d->wr_in, &key);
  (void)dds_wait_for_acks(d->wr_in, DDS_SECS(5));
}

static void json_string(FILE *f, const char *s)
{
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"' || *s == '\\')
      fprintf(f, "\\%c", *s);
    else if ((unsigned char)*s < 0x20)
      fprintf(f, "\\u%04x", (unsigned)*s);
    else
      fputc(*s, f);
  }
  fputc('"', f);
}

static int write_json(const char *path, const replay_opts *o, const replay_rec *r, const replay_result *res)
{
  FILE *f = fopen(path, "w");
  if (f == NULL) return -1;
  fprintf(f, "{\"role\": \"%s\", \"recording\": ", o->role->name);
  json_string(f, o->recording);
  fprintf(f,
          ", \"scenario_hash\": \"%016" PRIx64 "\", \"scenario_changed\": %s, \"steps_recorded\": %" PRId64
          ", \"steps_replayed\": %" PRId64 ", \"mismatches\": %" PRId64 ", \"unrecorded_answers\": %" PRId64
          ", \"first_mismatch\": ",
          r->scenario->hash, r->changed_scenario ? "true" : "false", r->n, res->replayed, res->mismatches, res->unrecorded);
  if (res->mismatches > 0) {
    fprintf(f, "{\"step\": %" PRId64 ", \"field\": ", res->first_step);
    json_string(f, res->first.field);
    fprintf(f, ", \"recorded\": ");
    json_string(f, res->first.recorded);
    fprintf(f, ", \"replayed\": ");
    json_string(f, res->first.replayed);
    fprintf(f, ", \"unit\": ");
    json_string(f, res->first.unit);
    fprintf(f, ", \"fields_differing\": %" PRId64 "}", res->fields_first);
  } else {
    fprintf(f, "null");
  }
  fprintf(f, ", \"failure\": ");
  if (res->failure[0])
    json_string(f, res->failure);
  else
    fprintf(f, "null");
  fprintf(f, "}\n");
  return fclose(f) == 0 ? 0 : -1;
}

/* The one line on stdout. */
static void summary(const replay_opts *o, const replay_result *res)
{
  printf(NAME ": %s: %" PRId64 " steps replayed, ", o->role->name, res->replayed);
  if (res->mismatches > 0)
    printf("first mismatch at step %" PRId64 ": %s recorded %s replayed %s (%s); ", res->first_step, res->first.field,
           res->first.recorded, res->first.replayed, res->first.unit);
  printf("%" PRId64 " mismatch%s", res->mismatches, res->mismatches == 1 ? "" : "es");
  if (res->unrecorded > 0) printf(" (%" PRId64 " answers with no recorded one to compare)", res->unrecorded);
  if (res->failure[0]) printf("; %s", res->failure);
  printf("\n");
  fflush(stdout);
}

static int replay(const replay_opts *o, replay_rec *r)
{
  static replay_dds d;
  replay_result res;
  memset(&res, 0, sizeof res);
  int rc = open_dds(&d, o, r);
  if (rc == DOCK_OK) {
    char detail[1200];
    snprintf(detail, sizeof detail, "replaying %" PRId64 " steps of %s to %s", r->n, o->recording, o->role->name);
    dock_node_health(&d.n, Docking_RUNNING, 0, 0.0, detail);
    rc = replay_steps(&d, o->role, r, &res);
    if (rc == DOCK_OK) end_run(&d);
    if (rc != DOCK_OK && res.failure[0]) dock_node_log(&d.n, "%s", res.failure);
  } else if (!dock_node_stopping(&d.n)) {
    snprintf(res.failure, sizeof res.failure, "%s was not ready to be replayed to (see the lines above)", o->role->name);
  }
  summary(o, &res);
  if (o->json != NULL && write_json(o->json, o, r, &res) != 0) {
    dock_node_log(&d.n, "cannot write %s", o->json);
    if (rc == DOCK_OK) rc = DOCK_ERR_IO;
  }
  char done[200];
  snprintf(done, sizeof done, "%" PRId64 " steps replayed, %" PRId64 " mismatches", res.replayed, res.mismatches);
  int st = dock_node_finish(&d.n, rc, res.replayed, 0.0, done);
  return st == DOCK_EXIT_OK && res.mismatches > 0 ? DOCK_EXIT_FAILURE : st;
}

int main(int argc, char **argv)
{
  static replay_opts o;
  int st = parse(argc, argv, &o);
  if (st >= 0) return st;
  static replay_rec r;
  dock_error err = {{0}};
  if (load_recording(&r, &o, &err) != DOCK_OK) {
    fprintf(stderr, NAME ": %s\n", err.msg);
    rec_free(&r);
    return DOCK_EXIT_BAD_INPUT;
  }
  dock_node_install_signals();
  st = replay(&o, &r);
  rec_free(&r);
  return st;
}
