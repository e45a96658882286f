/*
 * dock-live-probe: an outside observer of the controller's liveliness at start-up.
 * It reads ActuatorCommand with the QoS table's reader QoS (MANUAL_BY_TOPIC, the lease of
 * --lease-ms) and counts the times its writer's liveliness was lost before the run's first
 * command: a writer created before a node's start gate must stay alive through the gate, or
 * the latch monitor may take the lapse for a lost controller at step 0.
 * It prints one line
 *   live-probe: lapses_before_first_command N, first_command_after_ms T
 * once the first command came and 0.5 s more passed, and exits 0; 1 when no command came
 * within --startup-timeout.
 */
#include <stdatomic.h>
#include <stdio.h>

#include "dock_node.h"

#define NAME "dock-live-probe"

/* [ns] how often the liveliness status is looked at: far below the 100 ms lease */
#define POLL_NS 2000000LL
/* [ns] observed after the first command: a lapse there is not this probe's question */
#define AFTER_NS 500000000LL

/* every lapse, counted as it happens (a polled status could net a lapse and its revival to 0) */
typedef struct lapse_count {
  atomic_long lapses;
  atomic_bool counting; /* until the first command */
} lapse_count;

static void on_liveliness(dds_entity_t rd, const dds_liveliness_changed_status_t st, void *arg)
{
  lapse_count *c = arg;
  (void)rd;
  if (atomic_load(&c->counting) && st.not_alive_count_change > 0) atomic_fetch_add(&c->lapses, st.not_alive_count_change);
}

int main(int argc, char **argv)
{
  static dock_node n;
  dock_node_opts opt;
  const dock_opt_program prog = {
      .name = NAME, .synopsis = "[flags]", .intro = "Counts ActuatorCommand liveliness lapses before the first command.\n"};
  int st = dock_node_parse_flags(&prog, NULL, NULL, argc, argv, &opt, NULL);
  if (st >= 0) return st;
  dock_node_install_signals();
  if (dock_node_init(&n, NAME, Docking_RECORDER, &opt) != DOCK_OK) return DOCK_EXIT_FAILURE;
  dds_entity_t rd = dock_node_reader(&n, DOCK_T_ACTUATOR_COMMAND);
  static lapse_count count;
  atomic_init(&count.lapses, 0);
  atomic_init(&count.counting, true);
  dds_listener_t *ls = dds_create_listener(&count);
  dds_lset_liveliness_changed(ls, on_liveliness);
  if (rd < 0 || dds_set_listener(rd, ls) != DDS_RETCODE_OK) return dock_node_finish(&n, DOCK_ERR_IO, 0, 0.0, "no reader");
  dds_delete_listener(ls);
  int64_t t0 = dock_now_ns(), first_ns = 0;
  while (!dock_node_stop_signal()) {
    int64_t now = dock_now_ns();
    void *buf[16] = {NULL};
    dds_sample_info_t info[16];
    int got = dds_take(rd, buf, info, 16, 16);
    for (int i = 0; i < got; i++)
      if (info[i].valid_data && first_ns == 0) {
        first_ns = now;
        atomic_store(&count.counting, false);
      }
    if (got > 0) dds_return_loan(rd, buf, got);
    if (first_ns != 0 && now - first_ns > AFTER_NS) break;
    if (first_ns == 0 && (double)(now - t0) * 1e-9 > opt.startup_timeout) {
      dock_node_log(&n, "no ActuatorCommand within %g s", opt.startup_timeout);
      return dock_node_finish(&n, DOCK_ERR_STATE, 0, 0.0, "no command");
    }
    dds_sleepfor(POLL_NS);
  }
  printf("live-probe: lapses_before_first_command %ld, first_command_after_ms %.1f\n", atomic_load(&count.lapses),
         first_ns != 0 ? (double)(first_ns - t0) * 1e-6 : -1.0);
  fflush(stdout);
  return dock_node_finish(&n, first_ns != 0 ? DOCK_OK : DOCK_ERR_STATE, 0, 0.0, "done");
}
