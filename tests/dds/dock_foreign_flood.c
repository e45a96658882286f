/*
 * dock-foreign-flood: a participant with the right to publish ComponentHealth (any identity has it;
 * the recorder's is the least privileged) that writes one RUNNING sample for each of N docking ids
 * other than the run's, in the run's own partition (issue 28, item 1). Cyclone 0.10.2 keeps
 * retrying a reliable sample that a reader's instance limit rejected, in its receive thread, for as
 * long as the writer is alive: with a 128-instance limit, about 130 such samples froze every reader
 * of every process. The stack must leave them out of its readers and report the flood.
 *
 * The writer has a topic entity of its own: the framework's topics filter out other dockings on
 * the writer's side too, and a hostile peer would not use them.
 *
 * Usage: dock-foreign-flood [common flags] [--samples N] [--when before|during|both] [--after S] [--hold S]
 *   before: as soon as the writer has matched a reader (before the stack's start);
 *   during: S seconds (default 0.5) after dock-plant reports RUNNING; both: N of each, other ids.
 *   The writer then stays (its samples keep their instances) for S seconds (default 120) or until
 *   SIGTERM. Exits 0 once every batch asked for was written and acknowledged, 1 otherwise.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_node.h"
#include "plant_running.h"

#define NAME "dock-foreign-flood"

typedef struct flood_opts {
  int samples; /* [-] per batch */
  bool before, during;
  double after_s; /* [s] after the plant's RUNNING */
  double hold_s;  /* [s] */
} flood_opts;


static bool timed_out(int64_t t0, double s) { return (double)(dock_now_ns() - t0) * 1e-9 >= s; }

/* One batch: docking ids first_id .. first_id + samples - 1 (never the run's). */
static int write_batch(dock_node *n, dds_entity_t wr, uint32_t first_id, long samples)
{
  Docking_ComponentHealth h;
  memset(&h, 0, sizeof h);
  h.component = Docking_PLANT;
  h.state = Docking_RUNNING;
  snprintf(h.detail, sizeof h.detail, "another docking");
  long written = 0;
  for (uint32_t id = first_id; written < samples; id++) {
    if (id == n->opt.docking_id) continue;
    h.docking_id = id;
    if (dds_write(wr, &h) != DDS_RETCODE_OK) {
      dock_node_log(n, "write for docking %u failed", (unsigned)id);
      return 1;
    }
    written++;
  }
  dds_return_t rc = dds_wait_for_acks(wr, DDS_SECS(5));
  dock_node_log(n, "wrote %ld ComponentHealth samples of other dockings (from id %u)%s", samples, (unsigned)first_id,
                rc == DDS_RETCODE_OK ? ", acknowledged" : ", not all acknowledged");
  return 0;
}

/* --when before|during|both. dest: the flood_opts (offset 0). */
static int parse_when(const char *w, void *dest, char *why, size_t len)
{
  flood_opts *f = dest;
  f->before = strcmp(w, "before") == 0 || strcmp(w, "both") == 0;
  f->during = strcmp(w, "during") == 0 || strcmp(w, "both") == 0;
  if (f->before || f->during) return 0;
  snprintf(why, len, "not before, during or both");
  return -1;
}

static const dock_opt flood_flag_opts[] = {
    {.name = "samples",
     .kind = DOCK_OPT_INT,
     .arg = "N",
     .offset = offsetof(flood_opts, samples),
     .min = 1,
     .max = 100000,
     .help = "ComponentHealth samples per batch (default 300)"},
    {.name = "when",
     .kind = DOCK_OPT_CALL,
     .arg = "WHEN",
     .check = parse_when,
     .help = "before, during or both (default): before the plant's RUNNING, after it, or both"},
    {.name = "after",
     .kind = DOCK_OPT_REAL,
     .arg = "S",
     .offset = offsetof(flood_opts, after_s),
     .min = 0,
     .max = 1e6,
     .help = "[s] the second batch this long after the plant's RUNNING (default 0.5)"},
    {.name = "hold",
     .kind = DOCK_OPT_REAL,
     .arg = "S",
     .offset = offsetof(flood_opts, hold_s),
     .min = 0,
     .max = 1e6,
     .help = "[s] stay this long (default 120)"},
    {0}};

static int parse_flood(int argc, char **argv, flood_opts *f, dock_node_opts *o)
{
  f->samples = 300;
  f->before = f->during = true;
  f->after_s = 0.5;
  f->hold_s = 120;
  const dock_opt_program prog = {
      .name = NAME, .synopsis = "[flags]", .intro = "Writes ComponentHealth for N other docking ids in the run's partition.\n"};
  return dock_node_parse_flags(&prog, flood_flag_opts, f, argc, argv, o, NULL);
}

int main(int argc, char **argv)
{
  static dock_node n;
  dock_node_opts opt;
  flood_opts f;
  int st = parse_flood(argc, argv, &f, &opt);
  if (st >= 0) return st;
  if (opt.security_dir != NULL && opt.security_role == NULL) opt.security_role = "dock-recorder";
  dock_node_install_signals();
  if (dock_node_init(&n, NAME, Docking_RECORDER, &opt) != DOCK_OK) return DOCK_EXIT_FAILURE;
  /* a topic entity of its own, without the framework's filter; its own reader keeps every
   * instance, so that the writer is never held back by this process */
  dds_entity_t tp = dds_create_topic(n.participant, &Docking_ComponentHealth_desc, "ComponentHealth", NULL, NULL);
  dds_qos_t *q = dock_qos_create(DOCK_T_COMPONENT_HEALTH, opt.docking_id);
  dds_entity_t wr = tp > 0 ? dds_create_writer(n.participant, tp, q, NULL) : tp;
  dds_qset_resource_limits(q, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  dds_entity_t rd = tp > 0 ? dds_create_reader(n.participant, tp, q, NULL) : tp;
  dds_delete_qos(q);
  if (rd <= 0 || wr <= 0) {
    dock_node_log(&n, "cannot create the flood's endpoints: %s", dds_strretcode(wr <= 0 ? wr : rd));
    dock_node_fini(&n);
    return DOCK_EXIT_FAILURE;
  }
  int64_t t0 = dock_now_ns();
  int rc = 0;
  if (f.before) {
    dds_publication_matched_status_t m = {0};
    while (m.current_count == 0 && !dock_node_stop_signal() && !timed_out(t0, opt.startup_timeout)) {
      (void)dds_get_publication_matched_status(wr, &m);
      dds_sleepfor(DDS_MSECS(5));
    }
    rc |= m.current_count > 0 ? write_batch(&n, wr, opt.docking_id + 1, f.samples) : 1;
  }
  if (f.during && rc == 0) {
    bool running = false;
    while (!running && !dock_node_stop_signal() && !timed_out(t0, opt.startup_timeout)) {
      running = test_plant_running(rd, opt.docking_id);
      dds_sleepfor(DDS_MSECS(10));
    }
    if (!running)
      dock_node_log(&n, "dock-plant never reported RUNNING");
    else
      dds_sleepfor(DDS_SECS(1) * f.after_s);
    rc |= running ? write_batch(&n, wr, opt.docking_id + 1 + (uint32_t)f.samples + 1000, f.samples) : 1;
  }
  int64_t t1 = dock_now_ns();
  while (!dock_node_stop_signal() && !timed_out(t1, f.hold_s)) dds_sleepfor(DDS_MSECS(20));
  dock_node_fini(&n);
  return rc == 0 ? 0 : DOCK_EXIT_FAILURE;
}
