/*
 * dock-recorder: writes trajectory.csv and summary.json from PlantTruth and LatchStatus with
 * runfiles/dock_output.h's writers, the code dock-sim uses, so both give the same bytes.
 * ScenarioParams and ApproachPlan are TRANSIENT_LOCAL: a recorder that joins late gets them.
 *
 * Nothing lost (docs/fault-tolerance.md): every row is flushed to trajectory.csv.tmp as it
 * comes; however the run ends (complete, a component lost, a fault, SIGTERM), the rows received
 * are renamed into trajectory.csv and a summary is written, each file atomically (tmp + rename),
 * so a reader never sees a half-written file. recording.json says how the run ended, which
 * samples never arrived (per-topic sequence gaps) and which faults were reported. A clean run's
 * summary.json stays byte-identical to dock-sim's; any other end adds "run_end" and
 * "missing_samples" to it.
 *
 * Restarted (docs/fault-tolerance.md, "Restarts"): a recorder started with the --out of a
 * predecessor that was killed (trajectory.csv.tmp left) or stopped (trajectory.csv with a
 * recording.json that does not say "complete") resumes that recording when it is of the same
 * run: recording.run names the run by the plant's PlantTruth writer (its GUID) and the scenario
 * hash. It keeps every whole row on disk, appends and never truncates them (only an unfinished
 * last line, which is no row, is cut and reported). PlantTruth is TRANSIENT_LOCAL with the whole
 * history kept, so the new recorder receives every row since step 0: those already on disk are
 * compared byte for byte with the file (a difference ends it as a recorder error, the file
 * untouched), the others appended. A row that never arrives is a gap in recording.json.
 *
 * Never overwritten (issue 12, item 2; docs/recording.md, "Where runs go"): an --out that holds a
 * finished run's files is refused at the start (exit 2); one that holds the unfinished recording
 * of another run is refused too (another scenario at configure, exit 2; another plant writer at
 * the first row, exit 1), its files left as they are. With --runs DIR (the default: runs/) the
 * run gets a folder of its own, DIR/START-dockK, named by the source timestamp of PlantTruth step
 * 0 and created exclusively: a restarted recorder gets the same durable step 0 again, so finds
 * the same folder and resumes it; a folder of that name that is not this run's unfinished
 * recording is refused. Should the durable history it gets not begin at step 0, it resumes the
 * unfinished folder of DIR whose recording.run names this run.
 */
#include <cJSON.h>
#include <dirent.h>
#include <errno.h>
#include <inttypes.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "dock_recorder_node.h"

#include "dock_gnc_msg.h"
#include "dock_latch_msg.h"
#include "dock_plant_msg.h"
#include "dock_output.h"
#include "dock_scenario_text.h"
#include "h5_record.h"
#include "rec_policy.h"
#include "rx_log.h"

/* Every stepwise topic's type starts with docking_id, step (as dock_exec.c's sample_head). */
typedef struct step_head {
  uint32_t docking_id;
  int64_t step;
} step_head;

/* The topics whose step numbers one sample per control period: a missing step is a lost sample. */
static bool stepwise(dock_topic_id t)
{
  return t == DOCK_T_PLANT_TRUTH || t == DOCK_T_PROBE_SENSOR || t == DOCK_T_LATCH_SENSOR || t == DOCK_T_RELNAV_SENSOR ||
         t == DOCK_T_ACTUATOR_COMMAND || t == DOCK_T_THRUST_COMMAND || t == DOCK_T_LATCH_STATUS;
}

typedef struct rec_node {
  dock_loads loads; /* peak loads and strokes over the rows (summary.json, as dock-sim's) */
  dock_exec *x;
  const char *out_dir;  /* the run's folder: --out, or (--runs) dir_buf once chosen */
  const char *runs_dir; /* --runs DIR (or the default runs/): the run's folder is made in it */
  char dir_buf[1024];
  dock_trajectory_writer traj;
  bool traj_open;
  int64_t next_step, rejected;
  /* arrival times (CLOCK_MONOTONIC ns, the host's clock) and the rows' source timestamps (stamped
   * by the plant's middleware when written): the fault tests judge the plant with them */
  rx_log commands; /* commands.csv: every ActuatorCommand received */
  rx_log truth_rx; /* truth_rx.csv: when each PlantTruth row arrived */
  double t_end;
  bool have_last, have_final, plant_ended;
  int64_t final_ns; /* when the last row and the final verdict were both in (0: not yet) */
  Docking_LatchStatus final;
  dock_plant_event *events;
  int n_events, cap_events;
  /* how the run ended, what never arrived, which faults were reported */
  rec_end end; /* "complete", "plant_lost", "monitor_lost", "stopped_by_signal", ... */
  rec_gaps g_truth, g_status;
  bool have_status;
  Docking_LatchStatus newest; /* the newest status: the summary of a run that never completed */
  cJSON *faults;
  bool recording; /* past the start gate: whatever the end, the files are written */
  /* a predecessor's recording (a restart): found at configure, resumed at the first row */
  rec_prev prev; /* its trajectory (.csv.tmp after SIGKILL, .csv after a clean stop), end and recording.run */
  bool decided;  /* the first row has come: fresh or resumed */
  bool resumed;
  rec_disk disk; /* resumed: the file's header and whole rows */
  int64_t verified, unverified, appended;
  int64_t first_rx; /* step of the first row received (-1: none) */
  /* recording.h5: every sample of every recorded topic */
  bool record[DOCK_T_COUNT]; /* the topics recorded (--record; default all) */
  bool record_given;
  h5_record h5;
  bool h5_attached, h5_written;
  char h5_note[600];                 /* what became of a predecessor's recording.h5 ("" if none) */
  rec_gaps seq[DOCK_T_COUNT];        /* per recorded topic: samples received, steps missing (where steps are a sequence) */
  dds_instance_handle_t guid_of[16]; /* the writers seen: their handles and GUIDs (a cache) */
  char guid_hex[16][33];
  int n_guids;
} rec_node;

static int add_event(rec_node *r, const dock_plant_event *ev)
{
  if (r->n_events == r->cap_events) {
    int cap = r->cap_events ? 2 * r->cap_events : 64;
    dock_plant_event *e = realloc(r->events, sizeof *e * (size_t)cap);
    if (e == NULL) return DOCK_ERR_IO;
    r->events = e;
    r->cap_events = cap;
  }
  r->events[r->n_events++] = *ev;
  return DOCK_OK;
}

/* The run this recording is of: the plant's PlantTruth writer and the scenario. */
static void run_identity(rec_node *r, dock_exec *x, char *buf, size_t len)
{
  dds_builtintopic_endpoint_t *ep =
      dds_get_matched_publication_data(dock_exec_reader(x, DOCK_T_PLANT_TRUTH), dock_exec_publication(x));
  char g[40] = "unknown";
  if (ep != NULL) {
    for (int i = 0; i < 16; i++) snprintf(g + 2 * i, 3, "%02x", ep->key.v[i]);
    dds_builtintopic_free_endpoint(ep);
  }
  snprintf(buf, len, "%s %016llx", g, (unsigned long long)dock_exec_scenario_hash(x));
  (void)r;
}

/* Take over the predecessor's file: whole rows kept, an unfinished last line cut, appended to. */
static int resume_file(rec_node *r, dock_exec *x)
{
  dock_trajectory_writer *w = &r->traj;
  memset(w, 0, sizeof *w);
  snprintf(w->path, sizeof w->path, "%s/trajectory.csv", r->out_dir);
  snprintf(w->tmp_path, sizeof w->tmp_path, "%s.tmp", w->path);
  /* a clean stop renamed it into place: it becomes the file being written again */
  if (strcmp(r->prev.path, w->tmp_path) != 0 && rename(r->prev.path, w->tmp_path) != 0) {
    dock_exec_log(x, "%s: cannot resume it: %s", r->prev.path, strerror(errno));
    return DOCK_ERR_IO;
  }
  dock_error err = {{0}};
  int rc = rec_disk_load(&r->disk, w->tmp_path, DOCK_TRAJECTORY_HEADER, &err);
  if (rc != DOCK_OK) {
    dock_exec_log(x, "%s", err.msg);
    return rc;
  }
  w->fp = fopen(w->tmp_path, "a");
  if (w->fp == NULL) {
    dock_exec_log(x, "%s: cannot append: %s", w->tmp_path, strerror(errno));
    return DOCK_ERR_IO;
  }
  r->resumed = true;
  /* a clean stop wrote its arrival logs: they are kept, this recorder's lines follow */
  char lp[1100];
  snprintf(lp, sizeof lp, "%s/commands.csv", r->out_dir);
  if (rx_log_load(&r->commands, lp) != DOCK_OK) return DOCK_ERR_IO;
  snprintf(lp, sizeof lp, "%s/truth_rx.csv", r->out_dir);
  if (rx_log_load(&r->truth_rx, lp) != DOCK_OK) return DOCK_ERR_IO;
  dock_exec_log(x, "resuming the recording of this run (its predecessor %s): %lld rows on disk kept%s", r->prev.end,
                (long long)r->disk.rows, r->disk.cut ? ", an unfinished last line cut" : "");
  return DOCK_OK;
}

/* recording.h5 of a new recording: the scenario and version in its attributes. */
static int h5_create(rec_node *r, dock_exec *x)
{
  dock_error err = {{0}};
  static const size_t ini_len = sizeof((Docking_ScenarioParams *)0)->ini;
  char *ini = malloc(ini_len);
  int rc = ini != NULL ? dock_scenario_to_text(dock_exec_params(x), ini, ini_len, &err) : DOCK_ERR_IO;
  h5_run_info info = {ini, dock_exec_scenario_hash(x), dock_exec_options(x)->docking_id};
  if (rc == DOCK_OK) rc = h5_record_create(&r->h5, r->out_dir, &info, &err);
  free(ini);
  if (rc != DOCK_OK) {
    dock_exec_log(x, "%s", err.msg[0] ? err.msg : "out of memory");
    return rc;
  }
  r->h5_attached = true;
  return DOCK_OK;
}

/* A resumed recording appends to its predecessor's recording.h5; one that cannot be opened (a
 * SIGKILL in the middle of an append) is kept aside and a new one begun, from what the durable
 * topics replay: recording.json says so. */
static int h5_resume(rec_node *r, dock_exec *x)
{
  dock_error err = {{0}};
  int rc = h5_record_reopen(&r->h5, r->out_dir, &err);
  if (rc == DOCK_ERR_BAD_INPUT) {
    /* a table that is not the type map's is no kill's damage: refused, never overwritten */
    dock_exec_log_at(x, DOCK_LOG_ERR, "%s: not resumed, left as it is", err.msg);
    return DOCK_ERR_BAD_PARAM;
  }
  if (rc == DOCK_OK) {
    r->h5_attached = true;
    snprintf(r->h5_note, sizeof r->h5_note, "appended to the predecessor's recording.h5");
    for (int t = 0; t < DOCK_T_COUNT; t++)
      if (r->record[t] && stepwise((dock_topic_id)t) && r->h5.t[t].last_step >= 0) r->seq[t].next = r->h5.t[t].last_step + 1;
    return DOCK_OK;
  }
  char from[1100], to[1100];
  snprintf(from, sizeof from, "%s/recording.h5.tmp", r->out_dir);
  snprintf(to, sizeof to, "%s/recording.h5.damaged", r->out_dir);
  bool kept = rename(from, to) == 0;
  snprintf(r->h5_note, sizeof r->h5_note,
           "the predecessor's recording.h5 could not be reopened (%s)%s; a new one begun: "
           "it has what the durable topics replayed and what came since",
           err.msg, kept ? ", kept as recording.h5.damaged" : "");
  dock_exec_log(x, "%s", r->h5_note);
  return h5_create(r, x);
}

/* --runs: the unfinished folder of DIR (of this docking) whose recording.run names run @p id, if any. */
static bool find_own_unfinished(rec_node *r, dock_exec *x, const char *id)
{
  DIR *d = opendir(r->runs_dir);
  if (d == NULL) return false;
  char tail[32];
  snprintf(tail, sizeof tail, "-dock%u", (unsigned)dock_exec_options(x)->docking_id);
  bool found = false;
  for (struct dirent *e; !found && (e = readdir(d)) != NULL;) {
    size_t n = strlen(e->d_name), t = strlen(tail);
    if (n <= t || strcmp(e->d_name + n - t, tail) != 0) continue;
    snprintf(r->dir_buf, sizeof r->dir_buf, "%s/%s", r->runs_dir, e->d_name);
    r->out_dir = r->dir_buf;
    if (dock_run_dir_check(r->out_dir, NULL, 0) != DOCK_RUN_DIR_UNFINISHED) continue;
    rec_prev_find(r->out_dir, &r->prev);
    found = strcmp(r->prev.run, id) == 0;
  }
  closedir(d);
  if (!found) r->out_dir = NULL;
  return found;
}

/* --runs: the run's own folder, DIR/START-dockK, START the source timestamp of PlantTruth step 0
 * (@p src_ns; no row came: the recorder's clock now). Made exclusively; one that exists is resumed
 * only if it is this run's unfinished recording (here: it names a run; decide: this one). */
static int choose_run_dir_at(rec_node *r, dock_exec *x, const char *id, long long src_ns, int64_t step)
{
  dock_error err = {{0}};
  char name[64];
  /* a durable history that does not begin at step 0 (the durability service kept less): no
   * step-0 stamp to name the folder by; the run's unfinished folder is found by its recording.run */
  if (step > 0 && id != NULL && find_own_unfinished(r, x, id)) {
    dock_exec_log(x, "PlantTruth began at step %lld here: resuming %s, the unfinished recording of this run", (long long)step,
                  r->out_dir);
    return DOCK_OK;
  }
  if (dock_run_dir_name(src_ns, (unsigned)dock_exec_options(x)->docking_id, name, sizeof name) != DOCK_OK ||
      (size_t)snprintf(r->dir_buf, sizeof r->dir_buf, "%s/%s", r->runs_dir, name) >= sizeof r->dir_buf) {
    dock_exec_log(x, "%s: cannot name the run's folder in it", r->runs_dir);
    return DOCK_ERR_IO;
  }
  r->out_dir = r->dir_buf;
  if (step > 0) dock_exec_log(x, "PlantTruth began at step %lld here: the folder is named by that row's stamp", (long long)step);
  int rc = dock_run_dir_create(r->out_dir, &err);
  r->prev.path[0] = r->prev.run[0] = '\0';
  if (rc == DOCK_OK) return DOCK_OK;
  if (rc != DOCK_ERR_STATE) {
    dock_exec_log(x, "%s", err.msg);
    return rc;
  }
  char what[200];
  if (dock_run_dir_check(r->out_dir, what, sizeof what) == DOCK_RUN_DIR_FINISHED) {
    dock_exec_log_at(x, DOCK_LOG_ERR, "%s exists and holds %s: refused, never overwritten", r->out_dir, what);
    return DOCK_ERR_STATE;
  }
  rec_prev_find(r->out_dir, &r->prev); /* this run's unfinished recording (decide resumes it) or another's (refused there) */
  if (r->prev.run[0] == '\0') {
    /* no recording.run, which a recorder writes first of all: another recorder's folder made this
     * very millisecond (the same name), or a stray one; never shared */
    dock_exec_log_at(x, DOCK_LOG_ERR, "%s exists and names no run (no recording.run): refused, never overwritten", r->out_dir);
    return DOCK_ERR_STATE;
  }
  return DOCK_OK;
}

static int choose_run_dir(rec_node *r, dock_exec *x, const char *id)
{
  return choose_run_dir_at(r, x, id, (long long)dock_exec_source_ns(x), r->first_rx);
}

/* The first row: resume the predecessor's recording of this run, or start afresh. */
static int decide(rec_node *r, dock_exec *x)
{
  char id[128], path[1100];
  dock_error err = {{0}};
  r->decided = true;
  run_identity(r, x, id, sizeof id);
  if (r->runs_dir != NULL) {
    int rc = choose_run_dir(r, x, id);
    if (rc != DOCK_OK) return rc;
  }
  rec_decision d = rec_decide(&r->prev, id);
  if (d == REC_REFUSE) {
    /* never overwritten: another run's recording stays as it is, and this recorder ends */
    dock_exec_log_at(x, DOCK_LOG_ERR,
                     "%s holds the unfinished recording of another run (%s; this one %s): refused, "
                     "never overwritten; give another --out",
                     r->out_dir, r->prev.run, id);
    return DOCK_ERR_STATE;
  }
  if (d == REC_RESUME) {
    dock_exec_log(x, "recording into %s (resumed)", r->out_dir);
    int rc = resume_file(r, x);
    return rc == DOCK_OK ? h5_resume(r, x) : rc;
  }
  if (d == REC_FRESH_REPLACED)
    dock_exec_log(x, "%s is no recording (no recording.run: a killed dock-sim's?): replaced", r->prev.path);
  dock_exec_log(x, "recording into %s", r->out_dir);
  /* recording.run first: a folder with a trajectory is always one a restarted recorder can attribute */
  char line[160];
  snprintf(line, sizeof line, "%s\n", id);
  snprintf(path, sizeof path, "%s/recording.run", r->out_dir);
  if (dock_write_file_atomic(path, line, &err) != DOCK_OK) {
    dock_exec_log(x, "%s", err.msg);
    return DOCK_ERR_IO;
  }
  if (dock_trajectory_open(&r->traj, r->out_dir, &err) != DOCK_OK) {
    dock_exec_log(x, "%s", err.msg);
    return DOCK_ERR_IO;
  }
  r->traj_open = true;
  if (h5_create(r, x) != DOCK_OK) return DOCK_ERR_IO;
  return DOCK_OK;
}

/* The GUID of the writer of the sample being handled, as 32 hex digits (looked up once per writer). */
static const char *writer_guid(rec_node *r, dock_exec *x, dock_topic_id topic)
{
  const dds_instance_handle_t wr = dock_exec_publication(x);
  for (int i = 0; i < r->n_guids; i++)
    if (r->guid_of[i] == wr) return r->guid_hex[i];
  int slot = r->n_guids < 16 ? r->n_guids++ : (int)(wr % 16);
  char *g = r->guid_hex[slot];
  snprintf(g, 33, "unknown");
  dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(dock_exec_reader(x, topic), wr);
  if (ep != NULL) {
    for (int i = 0; i < 16; i++) snprintf(g + 2 * i, 3, "%02x", ep->key.v[i]);
    dds_builtintopic_free_endpoint(ep);
    r->guid_of[slot] = wr; /* an unknown writer is looked up again */
  }
  return g;
}

/* Every sample of a recorded topic, refused ones too (marked): a row of recording.h5. */
static int record(rec_node *r, dock_exec *x, dock_topic_id topic, const void *sample, const dock_error *refused)
{
  if (!r->record[topic]) return DOCK_OK;
  struct timespec now;
  clock_gettime(CLOCK_REALTIME, &now);
  h5_rx rx = {
      dock_exec_source_ns(x), (int64_t)now.tv_sec * 1000000000 + now.tv_nsec, dock_exec_taken_ns(x), {0}, refused != NULL};
  snprintf(rx.writer_guid, sizeof rx.writer_guid, "%s", writer_guid(r, x, topic));
  /* a refused sample is recorded (marked) but never moves the sequence: its step may be anything a
   * hostile peer sent (INT64_MAX overflowed step + 1 in the sanitizer build) */
  if (stepwise(topic) && refused == NULL)
    rec_gaps_see(&r->seq[topic], ((const step_head *)sample)->step);
  else
    r->seq[topic].received++;
  dock_error err = {{0}};
  if (h5_record_add(&r->h5, topic, sample, &rx, &err) != DOCK_OK) {
    dock_exec_log(x, "%s", err.msg);
    rec_end_as(&r->end, "recorder_error", "%s", err.msg);
    return DOCK_ERR_IO;
  }
  return DOCK_OK;
}

/* The topics recorded and read for nothing else: a row each. */
#define RECORD_ONLY(fn, topic)                                                           \
  static int fn(void *self, dock_exec *x, const void *sample, const dock_error *refused) \
  {                                                                                      \
    return record(self, x, topic, sample, refused);                                      \
  }
RECORD_ONLY(on_scenario, DOCK_T_SCENARIO_PARAMS)
RECORD_ONLY(on_plan, DOCK_T_APPROACH_PLAN)
RECORD_ONLY(on_thrust, DOCK_T_THRUST_COMMAND)
RECORD_ONLY(on_probe, DOCK_T_PROBE_SENSOR)
RECORD_ONLY(on_latch_sensor, DOCK_T_LATCH_SENSOR)
RECORD_ONLY(on_relnav, DOCK_T_RELNAV_SENSOR)
RECORD_ONLY(on_health, DOCK_T_COMPONENT_HEALTH)

static int on_truth(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  rec_node *r = self;
  const Docking_PlantTruth *s = sample;
  dock_error err = {{0}};
  int rc = record(r, x, DOCK_T_PLANT_TRUTH, sample, refused);
  if (rc != DOCK_OK) return rc;
  if (refused != NULL) return DOCK_OK; /* counted and logged; recorded as a gap */
  if (r->have_last) return DOCK_OK;
  if (!r->decided) {
    r->first_rx = s->step;
    rc = decide(r, x);
    if (rc != DOCK_OK) {
      rec_end_as(&r->end, "recorder_error", "could not resume or start the recording (see the log)");
      return rc;
    }
    r->traj_open = true;
    if (r->resumed && s->step > 0) {
      /* the durable history began later: rows before it are on disk, unverified, or missing */
      int64_t from = rec_resume_from(r->disk.rows, s->step);
      r->unverified = from;
      r->next_step = from;
      r->g_truth.next = from;
    }
  }
  if (s->step < r->next_step) return DOCK_OK; /* a duplicate */
  if (s->step != r->next_step)
    dock_exec_log(r->x, "PlantTruth of step %lld arrived where step %lld was due: %lld rows missing, recorded as a gap",
                  (long long)s->step, (long long)r->next_step, (long long)(s->step - r->next_step));
  rec_gaps_see(&r->g_truth, s->step);
  dock_row row;
  dock_conv_row_from_truth(s, &row);
  dock_loads_add(&r->loads, &row, dock_exec_params(x)->l_t); /* from every row, the predecessor's too (replayed) */
  bool on_disk = r->resumed && s->step < r->disk.rows;
  if (on_disk) {
    /* already written by the predecessor: the same run must give the same bytes */
    char line[512];
    int n = dock_trajectory_format_row(&row, line, sizeof line);
    if (n < 0 || rec_disk_verify(&r->disk, s->step, line, (size_t)n) != DOCK_OK) {
      dock_exec_log(x, "row %lld on disk differs from the PlantTruth received: not this run's file; left as it is",
                    (long long)s->step);
      rec_end_as(&r->end, "recorder_error", "row %lld on disk differs from the PlantTruth received", (long long)s->step);
      return DOCK_ERR_STATE;
    }
    r->verified++;
  } else {
    if (rx_log_add(&r->truth_rx, "%lld,%lld,%lld", (long long)s->step, (long long)dock_exec_taken_ns(r->x),
                   (long long)dock_exec_source_ns(r->x)) != DOCK_OK)
      return DOCK_ERR_IO;
    r->appended++;
  }
  /* flushed as it comes: a crash of anything, this process included, loses no received row */
  if (!on_disk && (dock_trajectory_write(&r->traj, &row, &err) != DOCK_OK || fflush(r->traj.fp) != 0)) {
    dock_exec_log(r->x, "%s", err.msg[0] ? err.msg : "trajectory.csv.tmp: write failed");
    return DOCK_ERR_IO;
  }
  for (uint32_t i = 0; i < s->events._length; i++) {
    dock_plant_event ev;
    dock_conv_event_from_sample(&s->events._buffer[i], &ev);
    if (add_event(r, &ev) != DOCK_OK) {
      dock_exec_log(r->x, "out of memory");
      return DOCK_ERR_IO;
    }
  }
  r->next_step = s->step + 1;
  r->t_end = s->t;
  r->rejected = s->rejected_commands;
  r->have_last = s->last;
  return DOCK_OK;
}

/* FaultReport: every one received goes into recording.json. */
static int on_fault(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  rec_node *r = self;
  const Docking_FaultReport *f = sample;
  int rc = record(r, x, DOCK_T_FAULT_REPORT, sample, refused);
  if (rc != DOCK_OK || refused != NULL) return rc;
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "kind", dock_fault_kind_name(f->kind));
  cJSON_AddBoolToObject(o, "active", f->active);
  cJSON_AddStringToObject(o, "component", dock_component_name((Docking_ComponentId)f->component));
  cJSON_AddStringToObject(o, "reporter", dock_component_name((Docking_ComponentId)f->reporter));
  cJSON_AddNumberToObject(o, "step", (double)f->step);
  cJSON_AddNumberToObject(o, "t", f->t);
  cJSON_AddBoolToObject(o, "contact_begun", f->contact_begun);
  cJSON_AddNumberToObject(o, "detect_ms", f->detect_ms);
  cJSON_AddStringToObject(o, "detail", f->detail);
  cJSON_AddNumberToObject(o, "rx_ns", (double)dock_exec_taken_ns(x)); /* [ns] CLOCK_MONOTONIC, when it arrived here */
  cJSON_AddItemToArray(r->faults, o);
  dock_exec_log(x, "recorded fault %s %s (%s)", dock_fault_kind_name(f->kind), f->active ? "raised" : "cleared",
                dock_component_name((Docking_ComponentId)f->component));
  return DOCK_OK;
}

/* Every ActuatorCommand, with its arrival time: what the plant could have applied, and when. */
static int on_command(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  rec_node *r = self;
  const Docking_ActuatorCommand *c = sample;
  int rc = record(r, x, DOCK_T_ACTUATOR_COMMAND, sample, refused);
  if (rc != DOCK_OK || refused != NULL) return rc;
  return rx_log_add(&r->commands, "%lld,%.17g,%.17g,%lld,%lld", (long long)c->step, c->F_c_issued, c->F_c_applied,
                    (long long)dock_exec_taken_ns(x), (long long)dock_exec_source_ns(x));
}

static int on_status(void *self, dock_exec *x, const void *sample, const dock_error *refused)
{
  rec_node *r = self;
  const Docking_LatchStatus *s = sample;
  int rc = record(r, x, DOCK_T_LATCH_STATUS, sample, refused);
  if (rc != DOCK_OK || refused != NULL) return rc;
  if (!r->have_status || s->step >= r->newest.step) {
    if (!r->have_status || s->step > r->newest.step) rec_gaps_see(&r->g_status, s->step);
    r->newest = *s;
    r->have_status = true;
  }
  if (s->run_complete && !r->have_final) {
    r->final = *s;
    r->have_final = true;
  }
  return DOCK_OK;
}

/* --record TOPIC,...: the topics recorded.h5 gets tables for (their names in the QoS table); the
 * last one given counts. dest: the rec_node (offset 0). */
static int parse_record(const char *list, void *dest, char *why, size_t len)
{
  rec_node *r = dest;
  char buf[512];
  snprintf(buf, sizeof buf, "%s", list);
  memset(r->record, 0, sizeof r->record);
  for (char *save = NULL, *name = strtok_r(buf, ",", &save); name != NULL; name = strtok_r(NULL, ",", &save)) {
    int t = 0;
    while (t < DOCK_T_COUNT && strcmp(dock_topic_info_of((dock_topic_id)t)->name, name) != 0) t++;
    if (t == DOCK_T_COUNT) {
      snprintf(why, len, "no topic %s (dock-qos-table lists them)", name);
      return -1;
    }
    r->record[t] = true;
  }
  r->record_given = true;
  return 0;
}

static int one_folder(const rec_node *r, char *why, size_t len)
{
  if (r->out_dir == NULL && r->runs_dir == NULL) return 0;
  snprintf(why, len, "one --out DIR (the run's folder) or one --runs DIR (a folder of runs), not both");
  return -1;
}

/* --runs DIR. dest: the rec_node (offset 0). */
static int parse_runs(const char *dir, void *dest, char *why, size_t len)
{
  rec_node *r = dest;
  if (one_folder(r, why, len) != 0) return -1;
  r->runs_dir = dir;
  return 0;
}

/* --out DIR: a finished run is never written again: refused before the run, one line, exit 2 (an
 * unfinished recording is resumed if it is this run's, refused at configure or the first row if
 * not). dest: the rec_node (offset 0). */
static int parse_out(const char *dir, void *dest, char *why, size_t len)
{
  rec_node *r = dest;
  char what[200];
  if (one_folder(r, why, len) != 0) return -1;
  if (dock_run_dir_check(dir, what, sizeof what) == DOCK_RUN_DIR_FINISHED) {
    snprintf(why, len, "holds %s: refused, never overwritten (give a new folder, or --runs DIR)", what);
    return -1;
  }
  r->out_dir = dir;
  return 0;
}

static const dock_opt recorder_opts[] = {
    {.name = "out",
     .kind = DOCK_OPT_CALL,
     .arg = "DIR",
     .check = parse_out,
     .help = "the run's folder: a finished run's is refused (exit 2), an unfinished one resumed\n"
             "if it is this run's, refused if not (never overwritten)"},
    {.name = "runs",
     .kind = DOCK_OPT_CALL,
     .arg = "DIR",
     .check = parse_runs,
     .help = "a folder of runs (the default: runs/): the run's own folder DIR/START-dockK is made\n"
             "in it, START the UTC source timestamp of PlantTruth step 0 (20261217T012345.123Z);\n"
             "a restarted recorder finds it again and appends"},
    {.name = "record",
     .kind = DOCK_OPT_CALL,
     .arg = "TOPIC,...",
     .flags = DOCK_OPT_REPEAT,
     .check = parse_record,
     .help = "the topics recording.h5 has a table for (default: all eleven)"},
    {0}};

static int declare(void *self, dock_exec *x)
{
  rec_node *r = self;
  r->x = x;
  r->g_truth = rec_gaps_start("PlantTruth", 0);
  r->g_status = rec_gaps_start("LatchStatus", -1);
  r->first_rx = -1;
  r->faults = cJSON_CreateArray();
  if (r->out_dir == NULL && r->runs_dir == NULL) r->runs_dir = "runs"; /* in the working directory */
  if (!r->record_given)
    for (int t = 0; t < DOCK_T_COUNT; t++) r->record[t] = true;
  /* KEEP_ALL: nothing received is lost, however far behind the recorder falls. Required (the start
   * gate waits for the match, and the plant for the recorder): every sample from the first is
   * recorded; ThrustCommand's writer exists only in a guided approach. */
  const unsigned all = DOCK_IN_KEEP_ALL | DOCK_IN_REQUIRED;
  const dock_input in[] = {
      {DOCK_T_PLANT_TRUTH, DOCK_IN_PACER | all, on_truth, dock_plant_check_truth_any},
      /* the verdict is the proven monitor's: another writer's statuses are refused, counted, reported */
      {DOCK_T_LATCH_STATUS, all | DOCK_IN_ONE_WRITER | DOCK_IN_WATCH, on_status, dock_latch_check_status_any},
      {DOCK_T_FAULT_REPORT, all, on_fault, NULL},
      {DOCK_T_ACTUATOR_COMMAND, all, on_command, NULL}, /* every command the plant may apply is logged */
      {DOCK_T_SCENARIO_PARAMS, all, on_scenario, NULL},
      {DOCK_T_APPROACH_PLAN, all, on_plan, NULL},
      {DOCK_T_THRUST_COMMAND, DOCK_IN_KEEP_ALL, on_thrust, NULL},
      {DOCK_T_PROBE_SENSOR, all, on_probe, NULL},
      {DOCK_T_LATCH_SENSOR, all, on_latch_sensor, NULL},
      {DOCK_T_RELNAV_SENSOR, all, on_relnav, NULL},
      {DOCK_T_COMPONENT_HEALTH, all, on_health, NULL}, /* last: at the start it vouches for the readers made
                                                  before it (dock_heard, dds/dock_answer_gate.h) */
  };
  int rc;
  /* every topic of the QoS table is recorded: a topic added there without its input here stops
   * the recorder at once, naming it */
  bool listed[DOCK_T_COUNT] = {false};
  for (size_t i = 0; i < sizeof in / sizeof in[0]; i++) listed[in[i].topic] = true;
  for (int t = 0; t < DOCK_T_COUNT; t++)
    if (!listed[t]) {
      dock_exec_log_at(x, DOCK_LOG_ERR, "topic %s of the QoS table has no input in the recorder",
                       dock_topic_info_of((dock_topic_id)t)->name);
      return DOCK_ERR_STATE;
    }
  for (size_t i = 0; i < sizeof in / sizeof in[0]; i++) {
    /* the first four make trajectory.csv and summary.json; the others only recording.h5 */
    if (i >= 4 && !r->record[in[i].topic]) continue;
    if ((rc = dock_exec_input_add(x, &in[i])) != DOCK_OK) return rc;
    r->seq[in[i].topic] = rec_gaps_start(dock_topic_info_of(in[i].topic)->name, in[i].topic == DOCK_T_LATCH_STATUS ? -1 : 0);
  }
  dock_error err = {{0}};
  if (h5_record_init(&r->h5, r->record, &err) != DOCK_OK) {
    dock_exec_log(x, "%s", err.msg);
    return DOCK_ERR_IO;
  }
  if (rx_log_init(&r->commands, "step,F_c_issued,F_c_applied,rx_ns,src_ns") != DOCK_OK ||
      rx_log_init(&r->truth_rx, "step,rx_ns,src_ns") != DOCK_OK)
    return DOCK_ERR_IO;
  return DOCK_OK;
}

static int configure(void *self, dock_exec *x)
{
  rec_node *r = self;
  dock_error err = {{0}};
  int rc;
  dock_exec_log(x, "got ScenarioParams %016llx and ApproachPlan (U = %.17g m/s)", (unsigned long long)dock_exec_scenario_hash(x),
                dock_exec_plan(x)->U_planned);
  /* the folder must be writable before the start, as when the file was opened here; with --runs
   * the folder of runs (the run's own is made at the first row, named by its step 0) */
  if ((rc = dock_make_dir(r->runs_dir != NULL ? r->runs_dir : r->out_dir, &err)) != DOCK_OK) {
    dock_exec_log(x, "%s", err.msg);
    return rc;
  }
  if (r->runs_dir != NULL) {
    dock_exec_log(x, "the run's folder will be made in %s, named by the start of the run", r->runs_dir);
  } else {
    /* the file is opened at the first row: a predecessor's recording of the same run is resumed */
    rec_prev_find(r->out_dir, &r->prev);
    /* a recording that would be resumed (it names a run) whose recording.h5 has a table that is not
     * the type map's (rank, columns) is never appended to: refused before the run (exit 2) */
    if (r->prev.run[0] != '\0' && h5_record_check(r->out_dir, r->record, &err) != DOCK_OK) {
      dock_exec_log_at(x, DOCK_LOG_ERR, "%s: refused, never overwritten; give another --out", err.msg);
      return DOCK_ERR_BAD_PARAM;
    }
    char hash[20];
    snprintf(hash, sizeof hash, "%016llx", (unsigned long long)dock_exec_scenario_hash(x));
    if (rec_prev_other_scenario(&r->prev, hash)) {
      dock_exec_log_at(x, DOCK_LOG_ERR,
                       "--out %s holds the unfinished recording of another scenario (%s, this one %s): "
                       "refused, never overwritten; give another --out",
                       r->out_dir, strchr(r->prev.run, ' ') + 1, hash);
      return DOCK_ERR_BAD_PARAM;
    }
    if (r->prev.path[0] != '\0')
      dock_exec_log(x, "found a recording that did not end (%s, %s): resumed at the first row if it is this run's", r->prev.path,
                    r->prev.end);
  }
  /* a guided approach has a ThrustCommand writer from step 0: matched (and heard from) before the
   * start like the other commands, or its first commands are lost to a VOLATILE reader */
  if (dock_exec_params(x)->approach == DOCK_APPROACH_GUIDED && r->record[DOCK_T_THRUST_COMMAND])
    dock_exec_require_input(x, DOCK_T_THRUST_COMMAND);
  dock_exec_set_running_detail(x, "recording");
  return DOCK_OK;
}

static int start(void *self, dock_exec *x)
{
  rec_node *r = self;
  (void)x;
  r->recording = true;
  return DOCK_OK;
}

/* [ns] how long a complete run waits for the commands that answer its last step */
#define LAST_ANSWER_WAIT_NS 2000000000LL

/* The commands answering the last row's step are still to come: the final verdict and the last
 * command answer the same step, from two writers, and a recorder behind the run may have lost
 * the command's first transmission (a full socket buffer: it comes again after a heartbeat, once
 * the final verdict is in). Not waited for once their writer has left, nor past
 * LAST_ANSWER_WAIT_NS (the step then shows as missing in recording.json). */
static bool last_answers_pending(rec_node *r, dock_exec *x)
{
  static const dock_topic_id answers[] = {DOCK_T_ACTUATOR_COMMAND, DOCK_T_THRUST_COMMAND};
  if (r->final_ns == 0) r->final_ns = dock_now_ns();
  if (dock_now_ns() - r->final_ns > LAST_ANSWER_WAIT_NS) return false;
  for (size_t i = 0; i < sizeof answers / sizeof answers[0]; i++) {
    dock_topic_id t = answers[i];
    dds_entity_t rd = dock_exec_reader(x, t);
    dds_subscription_matched_status_t m;
    if (!r->record[t] || r->seq[t].received == 0 || r->seq[t].next > r->next_step - 1 || rd <= 0) continue;
    if (dds_get_subscription_matched_status(rd, &m) == DDS_RETCODE_OK && m.current_count > 0) return true;
  }
  return false;
}

/* Done once the last row, the final verdict and the last step's commands are in and nothing is
 * left unread (a recorder behind the run takes its backlog a share per input and round: the last
 * row may be taken before the commands that came with it); the plant disposing its truth before
 * the last row is a lost run. A silent plant or monitor is the executor's pacer check. */
static int step(void *self, dock_exec *x)
{
  rec_node *r = self;
  if (r->have_last && r->have_final && !dock_exec_inputs_left(x) && !last_answers_pending(r, x)) {
    rec_end_as(&r->end, "complete", "last row and final LatchStatus received");
    return DOCK_EXEC_DONE;
  }
  if (dock_exec_run_over(x) && !r->have_last) {
    dock_exec_log(x, "dock-plant left before the last row (after step %lld)", (long long)r->next_step - 1);
    rec_end_as(&r->end, "plant_lost", "dock-plant left before the last row (after step %lld)", (long long)r->next_step - 1);
    return DOCK_ERR_STATE;
  }
  return DOCK_OK;
}

/* Why the run ended, in recording.json's words. */
static void end_reason(rec_node *r, dock_exec *x)
{
  long long last = (long long)r->next_step - 1;
  switch (dock_exec_end(x)) {
    case DOCK_END_PACER_GONE:
      rec_end_as(&r->end, "plant_lost", "dock-plant left before the last row (after step %lld)", last);
      break;
    case DOCK_END_STOPPED:
      /* stopped while the plant was already away (a dock-launch stopping the run because the plant
       * ended): say so, the signal alone would hide why the run is short */
      if (dock_exec_pacer_away_since_ns(x) != 0)
        rec_end_as(&r->end, "stopped_by_signal",
                   "dock-recorder stopped by signal %d after step %lld; dock-plant had left %.3f s before",
                   dock_node_stop_signal(), last, (double)(dock_now_ns() - dock_exec_pacer_away_since_ns(x)) * 1e-9);
      else
        rec_end_as(&r->end, "stopped_by_signal", "dock-recorder stopped by signal %d after step %lld", dock_node_stop_signal(),
                   last);
      break;
    case DOCK_END_NEW_RUN: /* a restarted plant: its rows are another run's, for another folder */
      rec_end_as(&r->end, "interrupted", "a new dock-plant began another run after step %lld: this run was interrupted", last);
      break;
    case DOCK_END_PACER_SILENT:
      if (r->have_last)
        rec_end_as(&r->end, "monitor_lost", "the last row came but no final LatchStatus within %g s",
                   dock_exec_options(x)->step_timeout);
      else
        rec_end_as(&r->end, "plant_silent", "no PlantTruth for %g s after step %lld", dock_exec_options(x)->step_timeout, last);
      break;
    default: rec_end_as(&r->end, "recorder_error", "the recorder could not go on"); break;
  }
}

/* Whether the writer's QoS lets a sample go before this KEEP_ALL reader has it, and why. */
static const char *loss_why(dock_topic_id t, char *buf, size_t len)
{
  const dock_topic_info *q = dock_topic_info_of(t);
  if (!q->reliable) return "the writer is BEST_EFFORT: a sample lost on the network is not resent";
  if (q->history_depth == 0) return NULL;
  snprintf(buf, len,
           "the writer keeps the newest %d per instance (KEEP_LAST): a sample this reader has not acknowledged "
           "is replaced once %d newer ones are written; %s",
           q->history_depth, q->history_depth,
           stepwise(t) ? "\"missing\" counts the steps that never came" : "undetectable here");
  return buf;
}

/* recording.json's "topics": per table of recording.h5, its rows and what may be missing. */
static cJSON *topics_json(rec_node *r)
{
  cJSON *o = cJSON_CreateObject();
  for (int t = 0; t < DOCK_T_COUNT; t++) {
    if (!r->record[t]) continue;
    const dock_topic_info *q = dock_topic_info_of((dock_topic_id)t);
    char buf[300];
    const char *why = loss_why((dock_topic_id)t, buf, sizeof buf);
    cJSON *e = stepwise((dock_topic_id)t) ? rec_gaps_json(&r->seq[t]) : cJSON_CreateObject();
    if (!stepwise((dock_topic_id)t)) {
      cJSON_AddNumberToObject(e, "received", (double)r->seq[t].received);
      cJSON_AddStringToObject(e, "gaps", "not detectable (its steps are no sequence)");
    }
    cJSON_AddNumberToObject(e, "rows", (double)h5_record_rows(&r->h5, (dock_topic_id)t));
    cJSON_AddStringToObject(e, "reader", "RELIABLE, KEEP_ALL");
    cJSON_AddBoolToObject(e, "loss_possible", why != NULL);
    cJSON_AddStringToObject(e, "why", why ? why : "RELIABLE, KEEP_ALL writer: it blocks rather than drop a sample");
    cJSON_AddItemToObject(o, q->name, e);
  }
  return o;
}

/* recording.json: how the run ended, per-topic gaps, faults. */
static cJSON *recording_json(rec_node *r, bool complete)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "run_end", r->end.how);
  cJSON_AddStringToObject(o, "detail", r->end.detail);
  cJSON_AddBoolToObject(o, "verdict_final", r->have_final);
  cJSON_AddNumberToObject(o, "rows", (double)(r->disk.rows + r->appended));
  cJSON_AddNumberToObject(o, "last_step", (double)(r->next_step - 1));
  cJSON_AddBoolToObject(o, "last_row_received", r->have_last);
  cJSON *m = cJSON_AddObjectToObject(o, "missing_samples");
  cJSON_AddItemToObject(m, "PlantTruth", rec_gaps_json(&r->g_truth));
  cJSON_AddItemToObject(m, "LatchStatus", rec_gaps_json(&r->g_status));
  cJSON *h = cJSON_AddObjectToObject(o, "recording_h5");
  cJSON_AddBoolToObject(h, "written", r->h5_written);
  if (r->h5_note[0]) cJSON_AddStringToObject(h, "restart", r->h5_note);
  cJSON_AddItemToObject(h, "topics", topics_json(r));
  if (r->resumed) {
    /* a restart: what the predecessor left and what became of it */
    cJSON *z = cJSON_AddObjectToObject(o, "resumed");
    cJSON_AddStringToObject(z, "predecessor_end", r->prev.end);
    cJSON_AddNumberToObject(z, "rows_on_disk", (double)r->disk.rows);
    cJSON_AddNumberToObject(z, "rows_verified", (double)r->verified);
    cJSON_AddNumberToObject(z, "rows_unverified", (double)r->unverified);
    cJSON_AddNumberToObject(z, "rows_appended", (double)r->appended);
    cJSON_AddNumberToObject(z, "first_step_received", (double)r->first_rx);
    cJSON_AddNumberToObject(z, "unfinished_line_bytes_cut", (double)r->disk.cut);
  }
  (void)complete;
  return o;
}

static int write_files(rec_node *r)
{
  dock_error err = {{0}};
  dock_run_result res;
  memset(&res, 0, sizeof res);
  if (r->end.how == NULL) rec_end_as(&r->end, "unknown", "-");
  bool complete = rec_end_complete(&r->end);
  /* a run that never completed: the newest summary the monitor gave */
  if (r->have_final)
    dock_conv_summary_from_status(&r->final, &res.summary);
  else if (r->have_status)
    dock_conv_summary_from_status(&r->newest, &res.summary);
  res.U = dock_exec_plan(r->x)->U_planned;
  res.U_planned = !dock_exec_params(r->x)->given[DOCK_DP_U];
  res.samples = r->next_step;
  res.t_end = r->t_end;
  res.rejected_commands = r->rejected;
  res.samples = r->disk.rows + r->appended; /* the rows in trajectory.csv */
  res.loads = r->loads;
  r->traj_open = false;
  int rc = DOCK_OK;
  if (r->h5_attached && (rc = h5_record_close(&r->h5, &err)) != DOCK_OK) dock_exec_log(r->x, "%s", err.msg);
  r->h5_written = r->h5_attached && rc == DOCK_OK;
  r->h5_attached = false;
  cJSON *rec = recording_json(r, complete);
  cJSON_AddItemToObject(rec, "faults", r->faults);
  r->faults = NULL;
  /* a complete run's summary.json is dock-sim's, byte for byte: no addition */
  cJSON *extra = rec_end_summary_extra(&r->end, r->have_final, cJSON_GetObjectItem(rec, "missing_samples"));
  char path[1100];
  snprintf(path, sizeof path, "%s/recording.json", r->out_dir);
  char *text = cJSON_Print(rec);
  if (dock_trajectory_close(&r->traj, &err) != DOCK_OK ||
      rx_log_write(&r->commands, r->out_dir, "commands.csv", &err) != DOCK_OK ||
      rx_log_write(&r->truth_rx, r->out_dir, "truth_rx.csv", &err) != DOCK_OK ||
      dock_summary_write(r->out_dir, dock_exec_params(r->x), &res, r->events, r->n_events, extra, &err) != DOCK_OK ||
      text == NULL || dock_write_file_atomic(path, text, &err) != DOCK_OK) {
    dock_exec_log(r->x, "%s", err.msg[0] ? err.msg : "out of memory");
    rc = DOCK_ERR_IO;
  }
  free(text);
  cJSON_Delete(rec);
  cJSON_Delete(extra);
  if (rc != DOCK_OK) return rc;
  dock_exec_log(r->x, "wrote %s/trajectory.csv (%lld rows%s), summary.json and recording.json: %s, run end %s%s%s", r->out_dir,
                (long long)(r->disk.rows + r->appended), r->resumed ? ", resumed" : "",
                dock_latch_verdict_name(res.summary.verdict), r->end.how, r->have_final ? "" : " (verdict not final)",
                r->g_truth.missing || r->g_status.missing ? ", with gaps" : "");
  return DOCK_OK;
}

/* Whatever the end, once recording had begun: the rows received and a summary that says how it ended. */
static int finish(void *self, dock_exec *x, int rc, char *detail, size_t len)
{
  rec_node *r = self;
  if (r->end.how == NULL && rc != DOCK_OK) end_reason(r, x);
  if (r->recording && !r->decided) {
    /* no row came: a predecessor's files stay as they are; otherwise the empty recording is written */
    dock_error err = {{0}};
    /* --runs and no row: a folder named by this instant holds the empty recording */
    bool have_dir = r->runs_dir == NULL;
    if (!have_dir) {
      struct timespec now;
      clock_gettime(CLOCK_REALTIME, &now);
      have_dir = choose_run_dir_at(r, x, NULL, (long long)now.tv_sec * 1000000000LL + now.tv_nsec, 0) == DOCK_OK &&
                 r->prev.path[0] == '\0' && r->prev.run[0] == '\0';
      if (have_dir) dock_exec_log(x, "no row received: the empty recording goes into %s", r->out_dir);
    }
    if (!have_dir)
      dock_exec_log(x, "no row received and no folder of its own for the recording: nothing written");
    else if (r->prev.path[0] != '\0')
      dock_exec_log(x, "no row received: %s left as it was", r->prev.path);
    else if (dock_trajectory_open(&r->traj, r->out_dir, &err) == DOCK_OK) {
      r->traj_open = true;
      if (h5_create(r, x) != DOCK_OK && rc == DOCK_OK) rc = DOCK_ERR_IO; /* logged */
    } else
      dock_exec_log(x, "%s", err.msg);
  }
  if (r->traj_open && r->recording) {
    int wr = write_files(r);
    if (rc == DOCK_OK) rc = wr;
  }
  /* only if the files could not be written; a resumed recording's rows are never removed */
  if (r->traj_open && r->resumed && r->traj.fp != NULL)
    fclose(r->traj.fp);
  else if (r->traj_open)
    dock_trajectory_abort(&r->traj);
  /* not closed by write_files: a predecessor's file, or one that could not be finished, stays as it is */
  h5_record_abandon(&r->h5);
  rec_disk_free(&r->disk);
  cJSON_Delete(r->faults);
  free(r->events);
  rx_log_fini(&r->commands);
  rx_log_fini(&r->truth_rx);
  snprintf(detail, len, "%lld rows recorded", (long long)r->next_step);
  return rc;
}

const dock_component dock_recorder_component = {
    .name = "dock-recorder",
    .id = Docking_RECORDER,
    .summary = "Records PlantTruth and LatchStatus into DIR/trajectory.csv and DIR/summary.json, and every sample of "
               "every topic into DIR/recording.h5; DIR is --out, or a new folder of its own in --runs (default runs/).",
    .opts = recorder_opts,
    .size = sizeof(rec_node),
    .needs_plan = true,
    .declare = declare,
    .configure = configure,
    .start = start,
    .step = step,
    .finish = finish,
};
