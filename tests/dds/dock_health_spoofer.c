/*
 * dock-health-spoofer: a participant with the right to publish ComponentHealth (the recorder's,
 * the lowest privilege) that claims "dock-impedance FAILED" once the plant runs (issue 16,
 * item 4). The plant must ignore it and say so; the run goes on.
 * Usage: dock-health-spoofer [common flags]; exits 0 once it has sent 3 claims, 1 if the plant
 * never ran within the start-up timeout.
 * DOCK_SPOOF_BEFORE_START=1: instead, from its start until the plant runs, claims
 * "dock-impedance WAITING" (flood_until_the_plant_runs), so that a reader keeping 8 samples per
 * component has lost the real dock-impedance's RUNNING (said once, at its start) before any
 * reading of it can see it; exits 0 once the plant ran, 1 if it never did (the start denied).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_node.h"
#include "plant_running.h"
#include "dock_exit.h"

#define NAME "dock-health-spoofer"


/* Take what @p rd holds (never our own samples): the plant's RUNNING (@p plant), the real
 * dock-impedance's RUNNING (@p impedance). */
static void scan_health(dds_entity_t rd, uint32_t docking_id, bool *plant, bool *impedance)
{
  void *buf[16] = {NULL};
  dds_sample_info_t info[16];
  int got;
  do {
    got = dds_take(rd, buf, info, 16, 16);
    for (int i = 0; i < got; i++) {
      const Docking_ComponentHealth *h = buf[i];
      if (!info[i].valid_data || h->docking_id != docking_id || h->state != Docking_RUNNING) continue;
      *plant |= h->component == Docking_PLANT;
      *impedance |= h->component == Docking_IMPEDANCE;
    }
    if (got > 0) dds_return_loan(rd, buf, got);
  } while (got == 16);
}

/* The claims before the start, until the plant runs (true) or the start-up timeout (false): 16
 * every millisecond, and 64 at once right after the real dock-impedance's RUNNING has come here
 * (so they reach the plant tens of microseconds after it: its start gate, reading every 20 ms,
 * cannot read in between, so a reader keeping 8 has lost the RUNNING for certain). */
static bool flood_until_the_plant_runs(dock_node *n, dds_entity_t rd, const dock_node_opts *opt)
{
  Docking_ComponentHealth h;
  memset(&h, 0, sizeof h);
  h.docking_id = opt->docking_id;
  h.component = Docking_IMPEDANCE;
  h.state = Docking_WAITING;
  snprintf(h.detail, sizeof h.detail, "spoofed, before the start");
  int64_t t0 = dock_now_ns(), sent = 0, after_running = -1;
  bool running = false, real = false;
  while (!running && !dock_node_stop_signal() && (double)(dock_now_ns() - t0) * 1e-9 < opt->startup_timeout) {
    scan_health(rd, opt->docking_id, &running, &real);
    int burst = real && after_running < 0 ? 64 : 16;
    if (real && after_running < 0) after_running = sent;
    for (int k = 0; k < burst; k++, sent++) {
      h.step = sent;
      (void)dds_write(n->health_writer, &h);
    }
    dds_sleepfor(DDS_MSECS(1));
  }
  dock_node_log(n, "%lld claims naming dock-impedance sent before the plant %s; 64 right after the real RUNNING: %s",
                (long long)sent, running ? "ran" : "ran (it never did)", after_running >= 0 ? "yes" : "no (never seen)");
  return running;
}

/* A ComponentHealth reader that never gets this participant's own samples: 16 of our claims
 * after the real RUNNING would push it out of an 8-deep history before we looked. */
static dds_entity_t others_health_reader(dock_node *n)
{
  dds_qos_t *q = dock_qos_create(DOCK_T_COMPONENT_HEALTH, n->opt.docking_id);
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  dds_qset_ignorelocal(q, DDS_IGNORELOCAL_PARTICIPANT);
  dds_entity_t rd = dds_create_reader(n->participant, n->topics[DOCK_T_COMPONENT_HEALTH], q, NULL);
  dds_delete_qos(q);
  return rd;
}

int main(int argc, char **argv)
{
  static dock_node n;
  dock_node_opts opt;
  const dock_opt_program prog = {.name = NAME, .synopsis = "[flags]", .intro = "Claims dock-impedance FAILED.\n"};
  int st = dock_node_parse_flags(&prog, NULL, NULL, argc, argv, &opt, NULL);
  if (st >= 0) return st;
  dock_node_install_signals();
  if (dock_node_init(&n, NAME, Docking_RECORDER, &opt) != DOCK_OK) return DOCK_EXIT_FAILURE;
  dds_entity_t rd = dock_node_reader_unattached(&n, DOCK_T_COMPONENT_HEALTH);
  const char *before = getenv("DOCK_SPOOF_BEFORE_START");
  if (rd > 0 && before != NULL && strcmp(before, "1") == 0) {
    bool ran = flood_until_the_plant_runs(&n, others_health_reader(&n), &opt);
    dock_node_fini(&n);
    return ran ? DOCK_EXIT_OK : DOCK_EXIT_FAILURE;
  }
  int64_t t0 = dock_now_ns();
  bool running = false;
  while (rd > 0 && !running && !dock_node_stop_signal() && (double)(dock_now_ns() - t0) * 1e-9 < opt.startup_timeout) {
    running = test_plant_running(rd, opt.docking_id);
    dds_sleepfor(DDS_MSECS(10));
  }
  if (!running) {
    dock_node_log(&n, "dock-plant never reported RUNNING");
    dock_node_fini(&n);
    return DOCK_EXIT_FAILURE;
  }
  dds_sleepfor(DDS_MSECS(100));
  Docking_ComponentHealth h;
  memset(&h, 0, sizeof h);
  h.docking_id = opt.docking_id;
  h.component = Docking_IMPEDANCE;
  h.state = Docking_FAILED;
  snprintf(h.detail, sizeof h.detail, "spoofed");
  for (int i = 0; i < 3; i++) {
    h.step = 100 + i;
    dock_node_log(&n, "claiming dock-impedance FAILED (%d of 3)", i + 1);
    if (dds_write(n.health_writer, &h) != DDS_RETCODE_OK) dock_node_log(&n, "write failed");
    dds_sleepfor(DDS_MSECS(50));
  }
  (void)dds_wait_for_acks(n.health_writer, DDS_SECS(2));
  dock_node_fini(&n);
  return DOCK_EXIT_OK;
}
