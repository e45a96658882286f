/*
 * dock-health-spoofer: a participant with the right to publish ComponentHealth (the recorder's,
 * the lowest privilege) that claims "dock-impedance FAILED" once the plant runs (issue 16,
 * item 4). The plant must ignore it and say so; the run goes on.
 * Usage: dock-health-spoofer [common flags]; exits 0 once it has sent 3 claims, 1 if the plant
 * never ran within the start-up timeout.
 * DOCK_SPOOF_BEFORE_START=1: instead, from its start until the plant runs, 16 claims
 * "dock-impedance WAITING" every millisecond, so that a reader keeping 8 samples per component
 * has lost the real dock-impedance's RUNNING (said once, at its start) before any reading of it,
 * 20 ms apart, can see it; exits 0 once the plant ran, 1 if it never did (the start denied).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_node.h"
#include "plant_running.h"
#include "dock_exit.h"

#define NAME "dock-health-spoofer"


/* The claims before the start, until the plant runs (true) or the start-up timeout (false). */
static bool flood_until_the_plant_runs(dock_node *n, dds_entity_t rd, const dock_node_opts *opt)
{
  Docking_ComponentHealth h;
  memset(&h, 0, sizeof h);
  h.docking_id = opt->docking_id;
  h.component = Docking_IMPEDANCE;
  h.state = Docking_WAITING;
  snprintf(h.detail, sizeof h.detail, "spoofed, before the start");
  int64_t t0 = dock_now_ns(), sent = 0;
  bool running = false;
  while (!running && !dock_node_stop_signal() && (double)(dock_now_ns() - t0) * 1e-9 < opt->startup_timeout) {
    for (int k = 0; k < 16; k++, sent++) {
      h.step = sent;
      (void)dds_write(n->health_writer, &h);
    }
    /* its own claims come back to this reader too: emptied, so that the plant's sample is seen */
    for (int k = 0; k < 16 && !running; k++) running = test_plant_running(rd, opt->docking_id);
    dds_sleepfor(DDS_MSECS(1));
  }
  dock_node_log(n, "%lld claims naming dock-impedance sent before the plant %s", (long long)sent,
                running ? "ran" : "ran (it never did)");
  return running;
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
    bool ran = flood_until_the_plant_runs(&n, rd, &opt);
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
