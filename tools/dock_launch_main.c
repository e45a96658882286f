/*
 * dock-launch: the multi-process simulation on one workstation. Starts dock-gnc,
 * dock-impedance, dock-latch-monitor, dock-plant and dock-recorder on loopback with
 * deploy/cyclonedds-loopback.xml, waits for the recorder's files, renders the plots, and
 * prints the verdict. A child that fails stops the run: the launcher names it, stops the
 * others (SIGTERM, then SIGKILL) and reaps every one, on every exit path.
 *
 * Where the run goes (issue 12, item 2; docs/recording.md, "Where runs go"): --out DIR, which must
 * not hold a run's files (refused before anything starts, exit 2: never overwritten), or a new
 * folder of its own in --runs DIR (default runs/), START-dockK, made here exclusively at the launch
 * instant and given to the recorder as its --out: this process needs the folder before any sample
 * exists (launch.pids, the domain lock's note, then the plots and the verdict line).
 */
#include <cJSON.h>
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "dock_cli.h"
#include "dock_compose.h"
#include "dock_domain_lock.h"
#include "dock_launch_console.h"
#include "dock_node.h"
#include "dock_output.h"
#include "dock_paths.h"
#include "dock_version.h"

#define NAME "dock-launch"
#define MAX_ARGS 256

enum { C_GNC, C_IMPEDANCE, C_MONITOR, C_PLANT, C_RECORDER, C_COUNT };
static const char *const child_names[C_COUNT] = {"dock-gnc", "dock-impedance", "dock-latch-monitor", "dock-plant",
                                                 "dock-recorder"};

typedef struct child {
  pid_t pid;
  bool running;
  int status;     /* waitpid status once it ended */
} child;

typedef struct launch {
  child c[C_COUNT];
  pid_t pgid;
  char bin_dir[PATH_MAX];
  const char *args[MAX_ARGS]; /* the flags every child gets */
  int n_args;
  const char *out_dir;
  const char *runs_dir;         /* --runs DIR (default runs/ when no --out): out_dir is made in it */
  char run_dir[PATH_MAX];       /* the run's own folder in runs_dir */
  char config[PATH_MAX];
  char security_dir[PATH_MAX]; /* --security-dir DIR, absolute ("" if not given): passed to every node */
  double timeout, delay_recorder;
  bool plot;
  bool composed;                /* --composed: the components as threads of this process */
  int domain;                   /* --domain N (-1: the first free one on this host) */
  unsigned docking_id;          /* --docking-id K (default 1): the domain lock is per docking */
  char domain_text[16];
  const char *replace[C_COUNT]; /* --replace NAME=PATH: another program in that role */
  const char *console;          /* --console / --console-listen ADDR:PORT: dock-console beside the stack (NULL: none) */
  double console_linger;        /* [s] --console-linger S: it serves the finished run this long */
} launch;

static volatile sig_atomic_t stop_signal = 0;
static void on_signal(int sig) { stop_signal = sig; }

static void nap_ms(long ms)
{
  struct timespec ts = {.tv_sec = ms / 1000, .tv_nsec = (ms % 1000) * 1000000L};
  nanosleep(&ts, NULL);
}

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void usage(FILE *out)
{
  fprintf(out,
          "usage: " NAME " [--out DIR | --runs DIR] [flags]\n"
          "Runs the five docking processes over Cyclone DDS on this machine and writes DIR/trajectory.csv,\n"
          "DIR/summary.json and the plots, as dock-sim does.\n"
          "  --out DIR             the run's folder; one that holds a run's files is refused (exit 2): never overwritten\n"
          "  --runs DIR            a folder of runs (the default, without --out: runs/): the run gets a new folder in it,\n"
          "                        START-dockK, START its launch instant in UTC (20261217T012345.123Z), K the docking id\n"
          "%s"
          "  --domain N            DDS domain id (default: the first one from 0 free for this docking on this host; one run per domain and docking)\n"
          "  --dds-config FILE     Cyclone config, added after $CYCLONEDDS_URI (default: cyclonedds-loopback.xml in\n"
          "                        ../share/impact_docking/ of this program)\n"
          "  --security-dir DIR    DDS Security: each process adds DIR/<its program>/cyclonedds.xml, its role's whole\n"
          "                        config (identity, permissions, governance, network), instead of the default above\n"
          "  --time MODE           lockstep (default) or realtime\n"
          "  --docking-id N        docking instance key (default 1)\n"
          "  --startup-timeout S   passed to the processes (default 30)\n"
          "  --step-timeout S      passed to the processes (default 10)\n"
          "  --timeout S           give up on the whole run after S seconds (default 600)\n"
          "  --delay-recorder S    start dock-recorder S seconds after the others (a late joiner)\n"
          "  --no-plot             do not render the plots\n"
          "  --replace NAME=PATH   run PATH in the role of NAME (e.g. dock-impedance=./fault-injector)\n"
          "  --console             also start dock-console (the live mission console, docs/console.md) at 127.0.0.1:8090\n"
          "  --console-listen A:P  ... at this address instead (implies --console)\n"
          "  --console-linger S    the console serves the finished run S seconds more (default 0; Ctrl-C ends it)\n"
          "  --composed            run the five components as threads of this one process (same topics, QoS, executor)\n"
          "  --rt-priority N       passed to the components: SCHED_FIFO priority N, memory locked\n"
          "  --cpu LIST            passed to the components: their CPU affinity, e.g. 1 or 0,1\n"
          "  --lease-ms N          passed to the components: the liveliness lease (default 100)\n"
          "  --deadline-ms N       passed to the components: the periodic topics' deadline (default 10)\n"
          "  --version             print the version and the git revision, and exit\n"
          "The processes' pids are written to DIR/launch.pids while they run.\n"
          "Exit status: 0 the run completed; 1 a process failed or the run timed out (named on stderr); 2 bad\n"
          "input; 3 stopped by SIGINT or SIGTERM: every process is stopped and reaped first, and DIR holds either\n"
          "no run files or whole ones whose recording.json and summary.json say \"run_end\": \"stopped_by_signal\"\n"
          "(or \"complete\" if the run had ended before the signal).\n",
          dock_cli_scenario_usage());
}

static const char *describe(int status, char *buf, size_t len)
{
  if (WIFEXITED(status))
    snprintf(buf, len, "exited with status %d", WEXITSTATUS(status));
  else if (WIFSIGNALED(status))
    snprintf(buf, len, "was killed by signal %d (%s)", WTERMSIG(status), strsignal(WTERMSIG(status)));
  else
    snprintf(buf, len, "ended with wait status %d", status);
  return buf;
}

static int start_child(launch *L, int which)
{
  char path[PATH_MAX + 32];
  if (L->replace[which] != NULL)
    snprintf(path, sizeof path, "%s", L->replace[which]);
  else
    snprintf(path, sizeof path, "%s/%s", L->bin_dir, child_names[which]);
  const char *argv[MAX_ARGS + 8];
  int n = 0;
  argv[n++] = path;
  for (int i = 0; i < L->n_args; i++) argv[n++] = L->args[i];
  if (which == C_RECORDER) {
    argv[n++] = "--out";
    argv[n++] = L->out_dir;
  }
  argv[n] = NULL;
  pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) {
    fprintf(stderr, NAME ": cannot start %s: %s\n", child_names[which], strerror(errno));
    return -1;
  }
  if (pid == 0) {
    /* the launcher's death (even SIGKILL) must not leave this process behind */
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);
    if (setpgid(0, L->pgid) != 0) setpgid(0, 0);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    execv(path, (char *const *)argv);
    fprintf(stderr, NAME ": cannot run %s: %s\n", path, strerror(errno));
    _exit(127);
  }
  if (L->pgid == 0) L->pgid = pid;
  (void)setpgid(pid, L->pgid); /* also from here: no race with the child's own call */
  L->c[which].pid = pid;
  L->c[which].running = true;
  return 0;
}

static void write_pids(const launch *L)
{
  char path[PATH_MAX], tmp[PATH_MAX + 8];
  snprintf(path, sizeof path, "%s/launch.pids", L->out_dir);
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  FILE *f = fopen(tmp, "w");
  if (f == NULL) return;
  for (int i = 0; i < C_COUNT; i++)
    if (L->c[i].pid > 0) fprintf(f, "%s %ld\n", child_names[i], (long)L->c[i].pid);
  fclose(f);
  rename(tmp, path);
}

/* Reap whatever ended. @return the index of a child that ended, or -1. */
static int reap_one(launch *L)
{
  int status;
  pid_t pid = waitpid(-1, &status, WNOHANG);
  if (pid <= 0) return -1;
  for (int i = 0; i < C_COUNT; i++) {
    if (L->c[i].pid == pid && L->c[i].running) {
      L->c[i].running = false;
      L->c[i].status = status;
      return i;
    }
  }
  return -1;
}

static int n_running(const launch *L)
{
  int n = 0;
  for (int i = 0; i < C_COUNT; i++) n += L->c[i].running;
  return n;
}

/* Every exit path goes through here: SIGTERM, a grace period, SIGKILL, reap all. */
static void stop_all(launch *L, double grace)
{
  if (n_running(L) == 0) return;
  for (int i = 0; i < C_COUNT; i++)
    if (L->c[i].running) kill(L->c[i].pid, SIGTERM);
  if (L->pgid > 0) kill(-L->pgid, SIGTERM);
  double t0 = now_s();
  while (n_running(L) > 0 && now_s() - t0 < grace) {
    if (reap_one(L) < 0) nap_ms(10);
  }
  for (int i = 0; i < C_COUNT; i++) {
    if (!L->c[i].running) continue;
    fprintf(stderr, NAME ": %s did not stop within %g s of SIGTERM; killing it\n", child_names[i], grace);
    kill(L->c[i].pid, SIGKILL);
  }
  if (L->pgid > 0) kill(-L->pgid, SIGKILL);
  for (int i = 0; i < C_COUNT; i++) {
    if (!L->c[i].running) continue;
    int st;
    if (waitpid(L->c[i].pid, &st, 0) == L->c[i].pid) {
      L->c[i].running = false;
      L->c[i].status = st;
    }
  }
}

/* No --dds-config: the loopback config relative to this program (installed, then build tree). */
static int default_config(launch *L)
{
  char tried[2 * PATH_MAX + 128];
  if (dock_find_data("cyclonedds-loopback.xml", L->config, sizeof L->config, tried, sizeof tried) == 0) return 0;
  fprintf(stderr, NAME ": cannot find cyclonedds-loopback.xml (looked in %s); give --dds-config FILE\n", tried);
  return -1;
}

static int print_verdict(const launch *L)
{
  char path[PATH_MAX + 16];
  snprintf(path, sizeof path, "%s/summary.json", L->out_dir);
  FILE *f = fopen(path, "r");
  if (f == NULL) {
    fprintf(stderr, NAME ": dock-recorder ended but %s is missing\n", path);
    return -1;
  }
  static char text[1 << 20];
  size_t n = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[n] = '\0';
  cJSON *o = cJSON_Parse(text);
  const cJSON *v = o ? cJSON_GetObjectItemCaseSensitive(o, "verdict") : NULL;
  const cJSON *c = o ? cJSON_GetObjectItemCaseSensitive(o, "contacts") : NULL;
  if (!cJSON_IsString(v)) {
    fprintf(stderr, NAME ": %s has no verdict\n", path);
    cJSON_Delete(o);
    return -1;
  }
  printf("verdict %s (%d contact%s)\n", v->valuestring, cJSON_IsNumber(c) ? c->valueint : 0,
         cJSON_IsNumber(c) && c->valueint == 1 ? "" : "s");
  printf("output  %s/trajectory.csv, %s/summary.json%s\n", L->out_dir, L->out_dir, L->plot ? ", plots *.png" : "");
  cJSON_Delete(o);
  return 0;
}

/* The run; returns the exit status. Children are all reaped by the caller's stop_all. */
static int supervise(launch *L)
{
  int order[] = {C_GNC, C_IMPEDANCE, C_MONITOR, C_PLANT};
  for (size_t i = 0; i < sizeof order / sizeof order[0]; i++)
    if (start_child(L, order[i]) != 0) return 1;
  write_pids(L);
  double t0 = now_s();
  bool recorder_started = false, recorder_done = false;
  double done_at = 0;
  for (;;) {
    if (!recorder_started && now_s() - t0 >= L->delay_recorder) {
      if (start_child(L, C_RECORDER) != 0) return 1;
      recorder_started = true;
      write_pids(L);
    }
    int i = reap_one(L);
    if (i >= 0) {
      int st = L->c[i].status;
      bool ok = WIFEXITED(st) && WEXITSTATUS(st) == 0;
      if (!ok) {
        char d[96];
        fprintf(stderr, NAME ": %s %s; stopping the others\n", child_names[i], describe(st, d, sizeof d));
        return 1;
      }
      if (i == C_RECORDER) {
        recorder_done = true;
        done_at = now_s();
      }
      continue;
    }
    if (recorder_done && n_running(L) == 0) return 0;
    if (stop_signal) {
      fprintf(stderr, NAME ": stopped by signal %d; stopping the processes\n", (int)stop_signal);
      return DOCK_EXIT_STOPPED;
    }
    if (recorder_done && now_s() - done_at > 10.0) {
      for (int k = 0; k < C_COUNT; k++)
        if (L->c[k].running)
          fprintf(stderr, NAME ": %s did not end within 10 s of the recorder's files; stopping it\n", child_names[k]);
      return 1;
    }
    if (now_s() - t0 > L->timeout) {
      fprintf(stderr, NAME ": no verdict within %g s; still running:", L->timeout);
      for (int k = 0; k < C_COUNT; k++)
        if (L->c[k].running) fprintf(stderr, " %s", child_names[k]);
      fprintf(stderr, "\n");
      return 1;
    }
    nap_ms(10);
  }
}

/* The SIGINT or SIGTERM taken so far (0: none): this process's handler, or the composed
 * components' signal thread. */
static int signal_seen(const launch *L) { return L->composed ? dock_node_stop_signal() : (int)stop_signal; }

static int parse(launch *L, int argc, char **argv)
{
  const char *dds_config = NULL;
  for (int i = 1; i < argc; i++) {
    const char *f = argv[i];
    int w = dock_cli_scenario_flag_width(argc, argv, i);
    bool passthrough = w == 2 || strcmp(f, "--domain") == 0 || strcmp(f, "--time") == 0 ||
                       strcmp(f, "--docking-id") == 0 || strcmp(f, "--startup-timeout") == 0 ||
                       strcmp(f, "--step-timeout") == 0 || strcmp(f, "--rt-priority") == 0 || strcmp(f, "--cpu") == 0 ||
                       strcmp(f, "--lease-ms") == 0 || strcmp(f, "--deadline-ms") == 0;
    bool valued = passthrough || strcmp(f, "--out") == 0 || strcmp(f, "--runs") == 0 || strcmp(f, "--dds-config") == 0 ||
                  strcmp(f, "--security-dir") == 0 || strcmp(f, "--replace") == 0 ||
                  strcmp(f, "--timeout") == 0 || strcmp(f, "--delay-recorder") == 0 ||
                  strcmp(f, "--console-listen") == 0 || strcmp(f, "--console-linger") == 0;
    if (strcmp(f, "--help") == 0 || strcmp(f, "-h") == 0) {
      usage(stdout);
      return 0;
    }
    if (strcmp(f, "--version") == 0) {
      dock_version_print(NAME);
      return 0;
    }
    if (strcmp(f, "--help-params") == 0) {
      dock_params_write_markdown(stdout);
      return 0;
    }
    if (strcmp(f, "--no-plot") == 0) {
      L->plot = false;
      continue;
    }
    if (strcmp(f, "--composed") == 0) {
      L->composed = true;
      continue;
    }
    if (strcmp(f, "--console") == 0) {
      if (L->console == NULL) L->console = "127.0.0.1:8090";
      continue;
    }
    if (!valued) {
      fprintf(stderr, NAME ": unknown option '%s' (see --help)\n", f);
      return DOCK_EXIT_BAD_INPUT;
    }
    if (i + 1 >= argc) {
      fprintf(stderr, NAME ": %s: missing its value\n", f);
      return DOCK_EXIT_BAD_INPUT;
    }
    const char *v = argv[++i];
    if (strcmp(f, "--domain") == 0) {
      char *end = NULL;
      long d = strtol(v, &end, 10);
      if (end == v || *end != '\0' || d < 0 || d > 232) {
        fprintf(stderr, NAME ": --domain '%s': expected an integer in [0, 232]\n", v);
        return DOCK_EXIT_BAD_INPUT;
      }
      L->domain = (int)d;
      continue; /* passed on once claimed (main) */
    }
    if (strcmp(f, "--docking-id") == 0) {
      char *end = NULL;
      unsigned long k = strtoul(v, &end, 10);
      if (end == v || *end != '\0' || v[0] == '-' || k > 0xffffffffUL) {
        fprintf(stderr, NAME ": --docking-id '%s': expected an unsigned 32-bit integer\n", v);
        return DOCK_EXIT_BAD_INPUT;
      }
      L->docking_id = (unsigned)k; /* and passed on to the components below */
    }
    if (passthrough) {
      if (L->n_args + 2 > MAX_ARGS - 4) {
        fprintf(stderr, NAME ": too many flags\n");
        return DOCK_EXIT_BAD_INPUT;
      }
      L->args[L->n_args++] = f;
      L->args[L->n_args++] = v;
    } else if (strcmp(f, "--out") == 0 || strcmp(f, "--runs") == 0) {
      if (L->out_dir != NULL || L->runs_dir != NULL) {
        fprintf(stderr, NAME ": %s: one --out DIR (the run's folder) or one --runs DIR (a folder of runs), not both\n", f);
        return DOCK_EXIT_BAD_INPUT;
      }
      if (strcmp(f, "--out") == 0) L->out_dir = v;
      else L->runs_dir = v;
    } else if (strcmp(f, "--replace") == 0) {
      const char *eq = strchr(v, '=');
      int which = -1;
      for (int k = 0; eq != NULL && k < C_COUNT; k++)
        if (strlen(child_names[k]) == (size_t)(eq - v) && strncmp(child_names[k], v, (size_t)(eq - v)) == 0) which = k;
      if (which < 0 || eq[1] == '\0') {
        fprintf(stderr, NAME ": --replace '%s': expected NAME=PATH with NAME one of dock-gnc, dock-impedance, "
                        "dock-latch-monitor, dock-plant, dock-recorder\n", v);
        return DOCK_EXIT_BAD_INPUT;
      }
      L->replace[which] = eq + 1;
    } else if (strcmp(f, "--dds-config") == 0) {
      dds_config = v;
    } else if (strcmp(f, "--security-dir") == 0) {
      if (realpath(v, L->security_dir) == NULL) {
        fprintf(stderr, NAME ": --security-dir %s: no such folder\n", v);
        return DOCK_EXIT_BAD_INPUT;
      }
    } else if (strcmp(f, "--console-listen") == 0) {
      L->console = v; /* dock-console checks it, and refuses a bad one at its start */
    } else {
      char *end;
      double x = strtod(v, &end);
      if (end == v || *end != '\0' || !(x >= 0) || x > 1e6) {
        fprintf(stderr, NAME ": %s '%s': expected seconds\n", f, v);
        return DOCK_EXIT_BAD_INPUT;
      }
      if (strcmp(f, "--timeout") == 0) L->timeout = x;
      else if (strcmp(f, "--console-linger") == 0) L->console_linger = x;
      else L->delay_recorder = x;
    }
  }
  if (L->out_dir == NULL && L->runs_dir == NULL) L->runs_dir = "runs"; /* in the working directory */
  if (dds_config != NULL) {
    if (realpath(dds_config, L->config) == NULL || access(L->config, R_OK) != 0) {
      fprintf(stderr, NAME ": --dds-config %s: cannot read it\n", dds_config);
      return DOCK_EXIT_BAD_INPUT;
    }
  } else if (L->security_dir[0] == '\0' && default_config(L) != 0) {
    return DOCK_EXIT_BAD_INPUT;
  }
  for (int k = 0; L->composed && k < C_COUNT; k++)
    if (L->replace[k] != NULL) {
      fprintf(stderr, NAME ": --replace runs another program: it cannot be composed into this process\n");
      return DOCK_EXIT_BAD_INPUT;
    }
  /* composed: one CYCLONEDDS_URI, set before any thread exists (setenv is not thread-safe) */
  if (!L->composed && L->config[0] != '\0') { /* with --security-dir alone, each role's file is its whole config */
    L->args[L->n_args++] = "--dds-config";
    L->args[L->n_args++] = L->config;
  }
  if (L->security_dir[0] != '\0') {
    if (L->composed) { /* one process, one CYCLONEDDS_URI: the roles' identities cannot differ */
      fprintf(stderr, NAME ": --security-dir gives each process its own identity: it cannot be --composed\n");
      return DOCK_EXIT_BAD_INPUT;
    }
    L->args[L->n_args++] = "--security-dir";
    L->args[L->n_args++] = L->security_dir;
  }
  /* The scenario is checked here first, so that a typo gives one message, not five. */
  dock_params prm;
  dock_error err = {{0}};
  if (dock_cli_load_scenario(argc, argv, &prm, &err) != DOCK_OK) {
    fprintf(stderr, NAME ": %s\n", err.msg);
    return DOCK_EXIT_BAD_INPUT;
  }
  return -1;
}

/* The run's folder: --out DIR, refused if it holds a run's files; or a new one in --runs DIR, named
 * by this instant and the docking id, made exclusively (a name taken, by a run launched in the same
 * millisecond, is never reused: the next millisecond is). @return 0, or the exit status. */
static int run_folder(launch *L)
{
  dock_error err = {{0}};
  if (L->out_dir != NULL) {
    char what[200];
    if (dock_run_dir_check(L->out_dir, what, sizeof what) != DOCK_RUN_DIR_FREE) {
      fprintf(stderr, NAME ": --out %s holds %s: refused, never overwritten (give a new folder, or --runs DIR)\n", L->out_dir,
              what);
      return DOCK_EXIT_BAD_INPUT;
    }
    if (mkdir(L->out_dir, 0777) != 0 && errno != EEXIST) {
      fprintf(stderr, NAME ": cannot create %s: %s\n", L->out_dir, strerror(errno));
      return DOCK_EXIT_FAILURE;
    }
    return 0;
  }
  if (dock_make_dir(L->runs_dir, &err) != DOCK_OK) {
    fprintf(stderr, NAME ": --runs: %s\n", err.msg);
    return DOCK_EXIT_FAILURE;
  }
  for (int attempt = 0; attempt < 1000; attempt++) {
    struct timespec now;
    clock_gettime(CLOCK_REALTIME, &now);
    char name[64];
    if (dock_run_dir_name((long long)now.tv_sec * 1000000000LL + now.tv_nsec, L->docking_id, name, sizeof name) != DOCK_OK ||
        (size_t)snprintf(L->run_dir, sizeof L->run_dir, "%s/%s", L->runs_dir, name) >= sizeof L->run_dir) {
      fprintf(stderr, NAME ": --runs %s: cannot name the run's folder in it\n", L->runs_dir);
      return DOCK_EXIT_FAILURE;
    }
    int rc = dock_run_dir_create(L->run_dir, &err);
    if (rc == DOCK_OK) {
      L->out_dir = L->run_dir;
      fprintf(stderr, NAME ": the run's folder: %s\n", L->out_dir);
      return 0;
    }
    if (rc != DOCK_ERR_STATE) {
      fprintf(stderr, NAME ": %s\n", err.msg);
      return DOCK_EXIT_FAILURE;
    }
    nap_ms(1);
  }
  fprintf(stderr, NAME ": --runs %s: every name for 1 s was taken\n", L->runs_dir);
  return DOCK_EXIT_FAILURE;
}

/* The end with --console: after a good run it serves --console-linger seconds more (a signal ends
 * that), then it is stopped. @return @p rc. */
static int console_done(const launch *L, pid_t console, int rc)
{
  if (console > 0 && rc == 0 && L->console_linger > 0)
    fprintf(stderr, NAME ": dock-console serves the finished run %g s more (Ctrl-C ends it)\n", L->console_linger);
  for (double s = 0; console > 0 && rc == 0 && s < L->console_linger && !signal_seen(L); s += 0.1) nap_ms(100);
  dock_launch_console_stop(console);
  return rc;
}

static int run(int argc, char **argv)
{
  static launch L;
  L.domain = -1;
  L.docking_id = 1;
  L.timeout = 600;
  L.plot = true;
  int st = parse(&L, argc, argv);
  if (st >= 0) return st;
  /* the components are this program's siblings, wherever the install was moved */
  if (dock_self_dir(L.bin_dir, sizeof L.bin_dir) != 0) {
    fprintf(stderr, NAME ": cannot find its own directory\n");
    return 1;
  }
  int dir_rc = run_folder(&L);
  if (dir_rc != 0) return dir_rc;
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  if (!L.composed) {
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  }

  /* one run per domain and docking on this host: two studies at once never see each other's samples */
  char why[PATH_MAX + 128];
  int claimed = -1;
  int lock_fd = dock_domain_claim(L.domain, L.docking_id, L.out_dir, &claimed, why, sizeof why);
  if (lock_fd < 0) {
    fprintf(stderr, NAME ": %s\n", why);
    if (L.runs_dir != NULL) rmdir(L.out_dir); /* the new folder, still empty: no run was made */
    return DOCK_EXIT_FAILURE;
  }
  snprintf(L.domain_text, sizeof L.domain_text, "%d", claimed);
  L.args[L.n_args++] = "--domain";
  L.args[L.n_args++] = L.domain_text;
  if (L.domain < 0) fprintf(stderr, NAME ": domain %d (the first free one on this host)\n", claimed);
  int status;
  /* the console gets the stack's flags (domain, docking, timing, config) and reads the whole run */
  const char *cargs[MAX_ARGS];
  int nc = 0;
  for (int i = 0; i < L.n_args; i++) cargs[nc++] = L.args[i];
  if (L.composed) {
    cargs[nc++] = "--dds-config";
    cargs[nc++] = L.config;
  }
  pid_t console = L.console ? dock_launch_console_start(L.bin_dir, L.console, cargs, nc) : 0;
  if (console < 0) return console == DOCK_CONSOLE_BAD_INPUT ? DOCK_EXIT_BAD_INPUT : DOCK_EXIT_FAILURE;
  if (L.composed) {
    char *uri = dock_node_config_uri(L.config); /* added to CYCLONEDDS_URI, as each node does */
    if (uri == NULL || setenv("CYCLONEDDS_URI", uri, 1) != 0) {
      fprintf(stderr, NAME ": cannot set CYCLONEDDS_URI\n");
      return DOCK_EXIT_FAILURE;
    }
    free(uri);
    fprintf(stderr, NAME ": starting the components as threads of this process with %s\n", L.config);
    status = dock_compose_run(L.args, L.n_args, L.out_dir, L.delay_recorder, L.timeout);
  } else {
    fprintf(stderr, NAME ": starting the processes with %s%s%s\n", L.config, L.config[0] && L.security_dir[0] ? " and " : "",
            L.security_dir[0] ? "each role's config in --security-dir" : "");
    status = supervise(&L);
    stop_all(&L, 5.0);
  }
  char pids[PATH_MAX + 16];
  snprintf(pids, sizeof pids, "%s/launch.pids", L.out_dir);
  unlink(pids);
  if (status != 0) return console_done(&L, console, status);
  /* A signal that came once the recorder had written a complete run: the files are whole and say
   * so (recording.json run_end complete); the plots are not rendered (or not all), and the exit
   * status is still the signal's, so that a script that interrupted the run sees it. */
  if (signal_seen(&L)) {
    fprintf(stderr, NAME ": stopped by signal %d after the run had completed; no plots\n", signal_seen(&L));
    return console_done(&L, console, DOCK_EXIT_STOPPED);
  }
  if (L.plot) {
    dock_error err = {{0}};
    if (dock_plot_render(L.out_dir, &err) != DOCK_OK) {
      fprintf(stderr, NAME ": %s\n", err.msg);
      return console_done(&L, console, 1);
    }
  }
  int v = print_verdict(&L) == 0 ? 0 : 1;
  if (signal_seen(&L) && v == 0) {
    fprintf(stderr, NAME ": stopped by signal %d while rendering the plots (the run had completed)\n", signal_seen(&L));
    return console_done(&L, console, DOCK_EXIT_STOPPED);
  }
  return console_done(&L, console, v);
}

/* getopt_long first (common/dock_cli.h): --opt=value is --opt value */
int main(int argc, char **argv)
{
  static const struct option own[] = {
      {"out", required_argument, NULL, 0}, {"runs", required_argument, NULL, 0}, {"replace", required_argument, NULL, 0},
      {"timeout", required_argument, NULL, 0}, {"delay-recorder", required_argument, NULL, 0},
      {"no-plot", no_argument, NULL, 0}, {"composed", no_argument, NULL, 0}, {"console", no_argument, NULL, 0},
      {"console-listen", required_argument, NULL, 0}, {"console-linger", required_argument, NULL, 0}, {NULL, 0, NULL, 0}};
  const struct option *const tables[] = {own, dock_node_common_options, dock_cli_scenario_options, NULL};
  return dock_cli_main(NAME, argc, argv, tables, run);
}
