/* The executor every DDS node runs in (dock_exec.h): the program, its signals and declarations. */
#include "dock_exec_impl.h"

#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dock_node_flags.h"
#include "dock_version.h"
#include "dock_rt.h"
#include "dock_sd.h"
#include "dock_scenario_text.h"

/* ---- Signals: one thread per process takes SIGINT and SIGTERM and stops every executor ---- */

#define MAX_EXECS 16
static pthread_mutex_t registry_lock = PTHREAD_MUTEX_INITIALIZER;
static dock_exec *registry[MAX_EXECS];
static pthread_once_t signals_once = PTHREAD_ONCE_INIT;

void dock_exec_request_stop(dock_exec *x)
{
  x->stop_requested = 1;
  if (x->n.stop_gc > 0) (void)dds_set_guardcondition(x->n.stop_gc, true);
}

void dock_exec_stop_all(int sig)
{
  if (sig != 0) dock_node_set_stop_signal(sig);
  pthread_mutex_lock(&registry_lock);
  for (int i = 0; i < MAX_EXECS; i++)
    if (registry[i] != NULL) dock_exec_request_stop(registry[i]);
  pthread_mutex_unlock(&registry_lock);
}

/* [ns] monotonic: when the process was last continued after a stop (SIGSTOP, SIGTSTP; 0: never) */
static _Atomic int64_t continued_ns;

int64_t dock_x_continued_ns(void) { return atomic_load(&continued_ns); }

static void *signal_thread(void *arg)
{
  (void)arg;
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGCONT);
  for (;;) {
    int sig = 0;
    if (sigwait(&set, &sig) != 0) continue;
    if (sig == SIGCONT)
      atomic_store(&continued_ns, dock_now_ns()); /* the process ran again: its loop judges the stop (dock_exec_loop.c) */
    else
      dock_exec_stop_all(sig);
  }
  return NULL;
}

static void start_signal_thread(void)
{
  pthread_t t;
  if (pthread_create(&t, NULL, signal_thread, NULL) == 0) pthread_detach(t);
}

/* Called before any other thread exists in this thread's lineage: Cyclone's threads inherit the
 * mask, so a signal reaches only the signal thread, never a thread inside DDS. */
void dock_exec_take_signals(void)
{
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGCONT); /* blocked, it still continues the process; the signal thread notes when */
  pthread_sigmask(SIG_BLOCK, &set, NULL);
  pthread_once(&signals_once, start_signal_thread);
}

static void registry_set(dock_exec *x, bool add)
{
  pthread_mutex_lock(&registry_lock);
  for (int i = 0; i < MAX_EXECS; i++) {
    if (add && registry[i] == NULL) {
      registry[i] = x;
      break;
    }
    if (!add && registry[i] == x) registry[i] = NULL;
  }
  pthread_mutex_unlock(&registry_lock);
  /* a stop that came before the registration is not lost */
  if (add && dock_node_stop_signal()) dock_exec_request_stop(x);
}

/* ---- Declarations ---- */

static dock_exec_input *input_of(const dock_exec *x, dock_topic_id topic)
{
  for (int i = 0; i < x->n_in; i++)
    if (x->in[i].decl.topic == topic) return (dock_exec_input *)&x->in[i];
  return NULL;
}

int dock_exec_input_add(dock_exec *x, const dock_input *in)
{
  if (x->n_in >= DOCK_EXEC_MAX_INPUTS || input_of(x, in->topic) != NULL) {
    dock_node_log(&x->n, "input %s declared twice, or more than %d inputs", dock_topic_info_of(in->topic)->name,
                  DOCK_EXEC_MAX_INPUTS);
    return DOCK_ERR_STATE;
  }
  dock_exec_input *e = &x->in[x->n_in];
  memset(e, 0, sizeof *e);
  e->decl = *in;
  e->rd = (in->flags & DOCK_IN_LIVELINESS_ONLY) ? dock_node_reader_liveliness(&x->n, in->topic)
          : (in->flags & DOCK_IN_KEEP_ALL)      ? dock_node_reader_keep_all(&x->n, in->topic)
                                                : dock_node_reader(&x->n, in->topic);
  if (e->rd < 0) return DOCK_ERR_IO; /* logged */
  if (in->flags & (DOCK_IN_WATCH | DOCK_IN_LIVELINESS_ONLY)) {
    const dock_topic_info *t = dock_topic_info_of(in->topic);
    dock_watch_init(&e->watch, &x->n, e->rd, t->name, Docking_PLANT);
  }
  x->n_in++;
  return DOCK_OK;
}

void dock_exec_require_input(dock_exec *x, dock_topic_id topic)
{
  dock_exec_input *e = input_of(x, topic);
  if (e != NULL) e->decl.flags |= DOCK_IN_REQUIRED;
}

dds_entity_t dock_exec_output(dock_exec *x, dock_topic_id topic, bool required)
{
  if (x->out[topic] <= 0) x->out[topic] = dock_node_writer(&x->n, topic);
  if (required) x->out_required[topic] = true;
  return x->out[topic];
}

dds_entity_t dock_exec_reader(const dock_exec *x, dock_topic_id topic)
{
  const dock_exec_input *e = input_of(x, topic);
  return e ? e->rd : 0;
}

dock_watch *dock_exec_watch(dock_exec *x, dock_topic_id topic)
{
  dock_exec_input *e = input_of(x, topic);
  return e && (e->decl.flags & (DOCK_IN_WATCH | DOCK_IN_LIVELINESS_ONLY)) ? &e->watch : NULL;
}

int dock_exec_write(dock_exec *x, dock_topic_id topic, const void *sample, int64_t step)
{
  int rc = dds_write(x->out[topic], sample);
  if (rc == DDS_RETCODE_OK && dock_topic_info_of(topic)->lease_manual) dock_live_written(&x->n, x->out[topic], x->now_ns);
  if (rc != DDS_RETCODE_OK) {
    dock_node_log(&x->n, "publishing %s of step %lld failed: %s", dock_topic_info_of(topic)->name, (long long)step,
                  dds_strretcode(rc));
    return DOCK_ERR_IO;
  }
  return DOCK_OK;
}


/* ---- The program ---- */

/* The component's flags, the scenario's, the node's: one table each (dock_node_parse_flags). */
static int parse_args(dock_exec *x, dock_node_opts *o)
{
  const dock_component *c = x->c;
  char intro[1024];
  snprintf(intro, sizeof intro, "%s\n", c->summary);
  const dock_opt_program p = {.name = c->name, .synopsis = "[flags]", .intro = intro};
  /* dock_opt_parse (getopt_long) is not thread-safe: the composed process's executors parse in turn */
  static pthread_mutex_t getopt_lock = PTHREAD_MUTEX_INITIALIZER;
  pthread_mutex_lock(&getopt_lock);
  int st = dock_node_parse_flags(&p, c->opts, x->self, x->argc, x->argv, o, NULL);
  pthread_mutex_unlock(&getopt_lock);
  return st;
}

static int run_exec(dock_exec *x, const dock_node_opts *opt)
{
  char why[256];
  if (dock_rt_apply(opt->rt_priority, opt->cpu_list, why, sizeof why) != 0) {
    fprintf(stderr, "%s: %s\n", x->c->name, why);
    return DOCK_EXIT_FAILURE;
  }
  int init = dock_node_init(&x->n, x->c->name, x->c->id, opt);
  if (init != DOCK_OK && dock_node_stop_signal() != 0) return DOCK_EXIT_STOPPED; /* while it waited for its link */
  if (init != DOCK_OK) return init == DOCK_ERR_BAD_PARAM ? DOCK_EXIT_BAD_INPUT : DOCK_EXIT_FAILURE;
  x->n.stop_requested = &x->stop_requested;
  x->pacer_step = -1;
  registry_set(x, true);
  /* started, for systemd, once on the domain: the wait for the run's peers (other hosts that boot
   * later) is the node's, under its watchdog, and never holds up a target's start */
  dock_sd_ready("on the domain, waiting for the run's peers");
  int rc = dock_x_setup(x);
  if (rc == DOCK_OK) {
    dock_node_health(&x->n, Docking_RUNNING, 0, 0.0, x->running_detail);
    char status[sizeof x->running_detail + 16];
    snprintf(status, sizeof status, "RUNNING%s%s", x->running_detail[0] ? ": " : "", x->running_detail);
    dock_sd_status(status);
    rc = dock_x_run_loop(x);
  }
  dock_sd_stopping(rc == DOCK_OK ? "run over, finishing" : "stopping");
  if (x->end == DOCK_END_NONE)
    x->end = rc == DOCK_OK ? DOCK_END_DONE : dock_node_stopping(&x->n) ? DOCK_END_STOPPED : DOCK_END_FAILED;
  char detail[256];
  snprintf(detail, sizeof detail, "run over");
  if (x->c->finish) rc = x->c->finish(x->self, x, rc, detail, sizeof detail);
  registry_set(x, false);
  for (int i = 0; i < x->n_in; i++) { /* the writers' memory, the samples kept */
    dock_pin_fini(&x->in[i].pin);
    dock_x_pending_free(&x->in[i]);
  }
  dock_health_ledger_fini(&x->health_ledger);
  /* the step its end reports: the newest pacing sample's, or the own clock's of a node without one (the plant) */
  return dock_node_finish(&x->n, rc, dock_x_pacer_of(x) != NULL ? x->pacer_step : x->clock_step, 0.0, detail);
}

int dock_exec_main(const dock_component *c, int argc, char **argv)
{
  dock_exec_take_signals();
  dock_exec *x = calloc(1, sizeof *x);
  void *self = calloc(1, c->size > 0 ? c->size : 1);
  if (x == NULL || self == NULL) {
    fprintf(stderr, "%s: out of memory\n", c->name);
    free(x);
    free(self);
    return DOCK_EXIT_FAILURE;
  }
  x->c = c;
  x->self = self;
  x->argc = argc;
  x->argv = argv;
  if (c->defaults) c->defaults(self);
  dock_node_opts opt;
  int status = parse_args(x, &opt);
  if (status == DOCK_OPT_GO) status = run_exec(x, &opt);
  free(self);
  free(x);
  return status;
}
