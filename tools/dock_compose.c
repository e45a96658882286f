/* dock-launch --composed (dock_compose.h). */
#include "dock_compose.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "dock_exec.h"
#include "dock_gnc_node.h"
#include "dock_impedance_node.h"
#include "dock_latch_monitor_node.h"
#include "dock_plant_node.h"
#include "dock_recorder_node.h"

#define MAX_ARGS 256

typedef struct member {
  const dock_component *c;
  pthread_t thread;
  bool started;
  bool joinable;
  volatile int done; /* written by the member's thread once, read by the supervisor */
  int status;        /* its exit status, once done */
  int argc;
  char *argv[MAX_ARGS + 4];
} member;

static void *member_main(void *arg)
{
  member *m = arg;
  m->status = dock_exec_main(m->c, m->argc, m->argv);
  __atomic_store_n(&m->done, 1, __ATOMIC_RELEASE);
  return NULL;
}

static double now_s(void) { return (double)dock_now_ns() * 1e-9; }

static int start_member(member *m)
{
  if (pthread_create(&m->thread, NULL, member_main, m) != 0) {
    fprintf(stderr, "dock-launch: cannot start the %s thread\n", m->c->name);
    return -1;
  }
  m->started = m->joinable = true;
  return 0;
}

static void set_args(member *m, const dock_component *c, const char *const *args, int n_args, const char *out_dir)
{
  m->c = c;
  m->argc = 0;
  m->argv[m->argc++] = (char *)c->name;
  for (int i = 0; i < n_args && i < MAX_ARGS; i++) m->argv[m->argc++] = (char *)args[i];
  if (c == &dock_recorder_component) {
    m->argv[m->argc++] = "--out";
    m->argv[m->argc++] = (char *)out_dir;
  }
  m->argv[m->argc] = NULL;
}

/* Until every member is done; the first failure stops the others. */
static int supervise(member *ms, int n, double delay_recorder, double timeout_s)
{
  double t0 = now_s();
  int status = 0;
  bool stopping = false;
  for (;;) {
    if (!ms[n - 1].started && now_s() - t0 >= delay_recorder && start_member(&ms[n - 1]) != 0) return DOCK_EXIT_FAILURE;
    int running = 0;
    for (int i = 0; i < n; i++) {
      if (!ms[i].started) {
        running++;
        continue;
      }
      if (!__atomic_load_n(&ms[i].done, __ATOMIC_ACQUIRE)) {
        running++;
        continue;
      }
      if (ms[i].status != 0 && status == 0) {
        fprintf(stderr, "dock-launch: %s exited with status %d; stopping the others\n", ms[i].c->name, ms[i].status);
        status = DOCK_EXIT_FAILURE;
      }
    }
    if (running == 0) return status;
    if (!stopping && (status != 0 || dock_node_stop_signal() || now_s() - t0 > timeout_s)) {
      if (dock_node_stop_signal()) {
        fprintf(stderr, "dock-launch: stopped by signal %d; stopping the components\n", dock_node_stop_signal());
        status = DOCK_EXIT_STOPPED;
      } else if (status == 0) {
        fprintf(stderr, "dock-launch: no verdict within %g s; stopping the components\n", timeout_s);
        status = DOCK_EXIT_FAILURE;
      }
      stopping = true;
      if (!ms[n - 1].started) ms[n - 1].started = true, ms[n - 1].done = 1, ms[n - 1].status = 0;
      dock_exec_stop_all(0);
    }
    dds_sleepfor(DDS_MSECS(5));
  }
}

int dock_compose_run(const char *const *args, int n_args, const char *out_dir, double delay_recorder, double timeout_s)
{
  static member ms[5];
  const dock_component *order[5] = {&dock_gnc_component, &dock_impedance_component, &dock_latch_monitor_component,
                                    &dock_plant_component, &dock_recorder_component};
  dock_exec_take_signals(); /* before any thread: the components' and Cyclone's inherit the mask */
  for (int i = 0; i < 5; i++) set_args(&ms[i], order[i], args, n_args, out_dir);
  for (int i = 0; i < 4; i++)
    if (start_member(&ms[i]) != 0) {
      dock_exec_stop_all(0);
      break;
    }
  int status = supervise(ms, 5, delay_recorder, timeout_s);
  for (int i = 0; i < 5; i++)
    if (ms[i].joinable) pthread_join(ms[i].thread, NULL);
  return status;
}
