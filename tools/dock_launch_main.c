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
#include <stddef.h>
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
#include "dock_exit.h"
#include "dock_compose.h"
#include "dock_domain_lock.h"
#include "dock_launch_console.h"
#include "dock_node.h"
#include "dock_node_flags.h"
#include "dock_opt.h"
#include "dock_output.h"
#include "dock_paths.h"

#define NAME "dock-launch"
#define MAX_ARGS 256

enum { C_GNC, C_IMPEDANCE, C_MONITOR, C_PLANT, C_RECORDER, C_COUNT };
static const char *const child_names[C_COUNT] = {"dock-gnc", "dock-impedance", "dock-latch-monitor", "dock-plant",
                                                 "dock-recorder"};

typedef struct child {
  pid_t pid;
  bool running;
  int status; /* waitpid status once it ended */
} child;

typedef struct launch {
  child c[C_COUNT];
  pid_t pgid;
  char bin_dir[PATH_MAX];
  const char *args[MAX_ARGS]; /* the flags every child gets */
  int n_args;
  dock_node_opts node;        /* the node flags (dds/dock_node_flags.h): passed on to every process */
  dock_cli_scenario scenario; /* --scenario, --set: checked here, passed on */
  const char *out_dir;
  const char *runs_dir;   /* --runs DIR (default runs/ when no --out): out_dir is made in it */
  char run_dir[PATH_MAX]; /* the run's own folder in runs_dir */
  char config[PATH_MAX];
  char security_dir[PATH_MAX];    /* --security-dir DIR, absolute ("" if not given): passed to every node */
  double timeout, delay_recorder; /* [s] --timeout S, --delay-recorder S */
  bool no_plot;                   /* --no-plot */
  bool composed;                  /* --composed: the components as threads of this process */
  char domain_text[16];
  const char *replace[C_COUNT]; /* --replace NAME=PATH: another program in that role */
  bool console_flag;            /* --console */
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

/* --replace NAME=PATH: the role NAME taken by another program */
static int check_replace(const char *v, void *dest, char *why, size_t len)
{
  const char **replace = dest;
  const char *eq = strchr(v, '=');
  int which = -1;
  for (int k = 0; eq != NULL && k < C_COUNT; k++)
    if (strlen(child_names[k]) == (size_t)(eq - v) && strncmp(child_names[k], v, (size_t)(eq - v)) == 0) which = k;
  if (which < 0 || eq[1] == '\0') {
    snprintf(why, len,
             "expected NAME=PATH with NAME one of dock-gnc, dock-impedance, dock-latch-monitor, dock-plant, "
             "dock-recorder");
    return -1;
  }
  replace[which] = eq + 1;
  return 0;
}

#define L_(field) .offset = offsetof(launch, field)
#define SECONDS .kind = DOCK_OPT_REAL, .arg = "S", .min = 0, .max = 1e6, .what = "seconds"
static const dock_opt launch_flag_opts[] = {
    {.name = "out",
     .kind = DOCK_OPT_STRING,
     .arg = "DIR",
     L_(out_dir),
     .help = "the run's folder; one that holds a run's files is refused (exit 2): never overwritten"},
    {.name = "runs",
     .kind = DOCK_OPT_STRING,
     .arg = "DIR",
     L_(runs_dir),
     .help = "a folder of runs (the default, without --out: runs/): the run gets a new folder in it,\n"
             "START-dockK, START its launch instant in UTC (20261217T012345.123Z), K the docking id"},
    {.name = "timeout", SECONDS, L_(timeout), .help = "give up on the whole run after S seconds (default 600)"},
    {.name = "delay-recorder",
     SECONDS,
     L_(delay_recorder),
     .help = "start dock-recorder S seconds after the others (a late joiner)"},
    {.name = "no-plot", .kind = DOCK_OPT_FLAG, L_(no_plot), .help = "do not render the plots"},
    {.name = "replace",
     .kind = DOCK_OPT_CALL,
     .arg = "NAME=PATH",
     L_(replace),
     .check = check_replace,
     .flags = DOCK_OPT_REPEAT,
     .help = "run PATH in the role of NAME (e.g. dock-impedance=./fault-injector)"},
    {.name = "console",
     .kind = DOCK_OPT_FLAG,
     L_(console_flag),
     .help = "also start dock-console (the live mission console, docs/console.md) at 127.0.0.1:8090"},
    {.name = "console-listen",
     .kind = DOCK_OPT_STRING,
     .arg = "A:P",
     L_(console),
     .help = "... at this address instead (implies --console)"},
    {.name = "console-linger",
     SECONDS,
     L_(console_linger),
     .help = "the console serves the finished run S seconds more (default 0; Ctrl-C ends it)"},
    {.name = "composed",
     .kind = DOCK_OPT_FLAG,
     L_(composed),
     .help = "run the five components as threads of this one process (same topics, QoS, executor)"},
    {0}};

static const dock_opt_program launch_prog = {
    .name = NAME,
    .synopsis = "[--out DIR | --runs DIR] [flags]",
    .intro = "Runs the five docking processes over Cyclone DDS on this machine and writes DIR/trajectory.csv,\n"
             "DIR/summary.json and the plots, as dock-sim does.\n",
    .epilog = "The scenario and node flags are checked here and passed to every process, except:\n"
              "--domain N (default here: the first one from 0 free for this docking on this host; one run per\n"
              "domain and docking), --dds-config FILE (default: cyclonedds-loopback.xml in\n"
              "../share/impact_docking/ of this program) and --security-dir DIR (each process adds\n"
              "DIR/<its program>/cyclonedds.xml, its role's whole config, instead of the default above).\n"
              "The processes' pids are written to DIR/launch.pids while they run.\n"
              "Exit status: 0 the run completed; 1 a process failed or the run timed out (named on stderr); 2 bad\n"
              "input; 3 stopped by SIGINT or SIGTERM: every process is stopped and reaped first, and DIR holds either\n"
              "no run files or whole ones whose recording.json and summary.json say \"run_end\": \"stopped_by_signal\"\n"
              "(or \"complete\" if the run had ended before the signal).\n"};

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
    if (getppid() != parent) _exit(DOCK_EXIT_EXEC_FAILED);
    if (setpgid(0, L->pgid) != 0) setpgid(0, 0);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    execv(path, (char *const *)argv);
    fprintf(stderr, NAME ": cannot run %s: %s\n", path, strerror(errno));
    _exit(DOCK_EXIT_EXEC_FAILED);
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
  printf("output  %s/trajectory.csv, %s/summary.json%s\n", L->out_dir, L->out_dir, !L->no_plot ? ", plots *.png" : "");
  cJSON_Delete(o);
  return 0;
}

/* The run; returns the exit status. Children are all reaped by the caller's stop_all. */
static int supervise(launch *L)
{
  int order[] = {C_GNC, C_IMPEDANCE, C_MONITOR, C_PLANT};
  for (size_t i = 0; i < sizeof order / sizeof order[0]; i++)
    if (start_child(L, order[i]) != 0) return DOCK_EXIT_FAILURE;
  write_pids(L);
  double t0 = now_s();
  bool recorder_started = false, recorder_done = false;
  double done_at = 0;
  for (;;) {
    if (!recorder_started && now_s() - t0 >= L->delay_recorder) {
      if (start_child(L, C_RECORDER) != 0) return DOCK_EXIT_FAILURE;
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
        return DOCK_EXIT_FAILURE;
      }
      if (i == C_RECORDER) {
        recorder_done = true;
        done_at = now_s();
      }
      continue;
    }
    if (recorder_done && n_running(L) == 0) return DOCK_EXIT_OK;
    if (stop_signal) {
      fprintf(stderr, NAME ": stopped by signal %d; stopping the processes\n", (int)stop_signal);
      return DOCK_EXIT_STOPPED;
    }
    if (recorder_done && now_s() - done_at > 10.0) {
      for (int k = 0; k < C_COUNT; k++)
        if (L->c[k].running)
          fprintf(stderr, NAME ": %s did not end within 10 s of the recorder's files; stopping it\n", child_names[k]);
      return DOCK_EXIT_FAILURE;
    }
    if (now_s() - t0 > L->timeout) {
      fprintf(stderr, NAME ": no verdict within %g s; still running:", L->timeout);
      for (int k = 0; k < C_COUNT; k++)
        if (L->c[k].running) fprintf(stderr, " %s", child_names[k]);
      fprintf(stderr, "\n");
      return DOCK_EXIT_FAILURE;
    }
    nap_ms(10);
  }
}

/* The SIGINT or SIGTERM taken so far (0: none): this process's handler, or the composed
 * components' signal thread. */
static int signal_seen(const launch *L) { return L->composed ? dock_node_stop_signal() : (int)stop_signal; }

/* The flags every child gets: the scenario and node flags as given, in order, but for those this
 * process settles (--domain, once claimed; --dds-config and --security-dir, made absolute). */
static int pass_on(launch *L, const dock_opt_result *res, int node_table, int scenario_table)
{
  for (int i = 0; i < res->n_given; i++) {
    const dock_opt_given *g = &res->given[i];
    const char *n = g->opt->name;
    if ((g->table != node_table && g->table != scenario_table) || strcmp(n, "domain") == 0 || strcmp(n, "dds-config") == 0 ||
        strcmp(n, "security-dir") == 0)
      continue;
    if (L->n_args + 2 > MAX_ARGS - 8) {
      fprintf(stderr, NAME ": too many flags\n");
      return DOCK_EXIT_BAD_INPUT;
    }
    char *flag = malloc(strlen(n) + 3);
    if (flag == NULL) return DOCK_EXIT_FAILURE;
    sprintf(flag, "--%s", n); /* lives as long as the process: the children's argv */
    L->args[L->n_args++] = flag;
    L->args[L->n_args++] = g->value;
  }
  return DOCK_OPT_GO;
}

/* --dds-config (or the default one), --security-dir, and what cannot be --composed. */
/* Whether the user's environment names a Cyclone config (CYCLONEDDS_URI set, not empty). */
static bool user_config(void)
{
  const char *env = getenv("CYCLONEDDS_URI");
  return env != NULL && env[0] != '\0';
}

static int settle_config(launch *L)
{
  if (L->node.security_dir != NULL && realpath(L->node.security_dir, L->security_dir) == NULL) {
    fprintf(stderr, NAME ": --security-dir %s: no such folder\n", L->node.security_dir);
    return DOCK_EXIT_BAD_INPUT;
  }
  if (L->node.dds_config != NULL) {
    if (realpath(L->node.dds_config, L->config) == NULL || access(L->config, R_OK) != 0) {
      fprintf(stderr, NAME ": --dds-config %s: cannot read it\n", L->node.dds_config);
      return DOCK_EXIT_BAD_INPUT;
    }
  } else if (L->security_dir[0] == '\0' && !user_config() && default_config(L) != 0) {
    /* the loopback file only when nothing names a config: a user's CYCLONEDDS_URI is used alone
     * (added to it, a config naming an interface gave "the same interface may not be selected twice") */
    return DOCK_EXIT_BAD_INPUT;
  }
  for (int k = 0; L->composed && k < C_COUNT; k++)
    if (L->replace[k] != NULL) {
      fprintf(stderr, NAME ": --replace runs another program: it cannot be composed into this process\n");
      return DOCK_EXIT_BAD_INPUT;
    }
  if (L->security_dir[0] != '\0' && L->composed) { /* one process, one CYCLONEDDS_URI: the roles' identities cannot differ */
    fprintf(stderr, NAME ": --security-dir gives each process its own identity: it cannot be --composed\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  /* composed: one CYCLONEDDS_URI, set before any thread exists (setenv is not thread-safe) */
  if (!L->composed && L->config[0] != '\0') { /* with --security-dir alone, each role's file is its whole config */
    L->args[L->n_args++] = "--dds-config";
    L->args[L->n_args++] = L->config;
  }
  if (L->security_dir[0] != '\0') {
    L->args[L->n_args++] = "--security-dir";
    L->args[L->n_args++] = L->security_dir;
  }
  return DOCK_OPT_GO;
}

static int parse(launch *L, int argc, char **argv)
{
  static dock_opt_result res; /* 6 kB */
  const dock_opt_table tables[] = {
      {launch_flag_opts, L}, {dock_cli_scenario_opts, &L->scenario}, {dock_node_flag_opts, &L->node}, {dock_opt_standard, NULL}};
  int st = dock_opt_parse(&launch_prog, tables, 4, argc, argv, &res);
  if (st != DOCK_OPT_GO) return st;
  if (L->out_dir != NULL && L->runs_dir != NULL) {
    fprintf(stderr, NAME ": one --out DIR (the run's folder) or one --runs DIR (a folder of runs), not both\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  if (L->out_dir == NULL && L->runs_dir == NULL) L->runs_dir = "runs"; /* in the working directory */
  if (L->console_flag && L->console == NULL) L->console = "127.0.0.1:8090";
  if ((st = pass_on(L, &res, 2, 1)) != DOCK_OPT_GO || (st = settle_config(L)) != DOCK_OPT_GO) return st;
  /* The scenario is checked here first, so that a typo gives one message, not five. */
  dock_params prm;
  dock_error err = {{0}};
  if (dock_cli_scenario_load(&L->scenario, &prm, &err) != DOCK_OK) {
    fprintf(stderr, NAME ": %s\n", err.msg);
    return DOCK_EXIT_BAD_INPUT;
  }
  return DOCK_OPT_GO;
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
    if (dock_run_dir_name((long long)now.tv_sec * 1000000000LL + now.tv_nsec, L->node.docking_id, name, sizeof name) != DOCK_OK ||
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

/* One run per domain and docking on this host: two studies at once never see each other's
 * samples. The domain claimed is passed on to every process. @return DOCK_OPT_GO or the exit status. */
static int claim_domain(launch *L)
{
  char why[PATH_MAX + 128];
  int claimed = -1;
  int lock_fd = dock_domain_claim(L->node.domain, L->node.docking_id, L->out_dir, &claimed, why, sizeof why);
  if (lock_fd < 0) {
    fprintf(stderr, NAME ": %s\n", why);
    if (L->runs_dir != NULL) rmdir(L->out_dir); /* the new folder, still empty: no run was made */
    return DOCK_EXIT_FAILURE;
  }
  snprintf(L->domain_text, sizeof L->domain_text, "%d", claimed);
  L->args[L->n_args++] = "--domain";
  L->args[L->n_args++] = L->domain_text;
  if (L->node.domain < 0) fprintf(stderr, NAME ": domain %d (the first free one on this host)\n", claimed);
  return DOCK_OPT_GO;
}

/* The console gets the stack's flags (domain, docking, timing, config) and reads the whole run.
 * @return its pid, 0 without --console, or the (negative) exit status. */
static pid_t start_console(const launch *L)
{
  if (L->console == NULL) return 0;
  const char *cargs[MAX_ARGS];
  int nc = 0;
  for (int i = 0; i < L->n_args; i++) cargs[nc++] = L->args[i];
  if (L->composed && L->config[0] != '\0') {
    cargs[nc++] = "--dds-config";
    cargs[nc++] = L->config;
  }
  pid_t console = dock_launch_console_start(L->bin_dir, L->console, cargs, nc);
  if (console < 0) return console == DOCK_CONSOLE_BAD_INPUT ? -DOCK_EXIT_BAD_INPUT : -DOCK_EXIT_FAILURE;
  return console;
}

/* The five components, as threads of this process or as processes. @return the exit status. */
static int run_stack(launch *L)
{
  const char *with = L->config[0] != '\0' ? L->config : user_config() ? getenv("CYCLONEDDS_URI") : ""; /* the user's alone */
  if (L->composed) {
    char *uri = L->config[0] != '\0' ? dock_node_config_uri(L->config) : NULL; /* added to CYCLONEDDS_URI, as each node does */
    if (L->config[0] != '\0' && (uri == NULL || setenv("CYCLONEDDS_URI", uri, 1) != 0)) {
      fprintf(stderr, NAME ": cannot set CYCLONEDDS_URI\n");
      free(uri);
      return DOCK_EXIT_FAILURE;
    }
    free(uri);
    fprintf(stderr, NAME ": starting the components as threads of this process with %s\n", with);
    return dock_compose_run(L->args, L->n_args, L->out_dir, L->delay_recorder, L->timeout);
  }
  fprintf(stderr, NAME ": starting the processes with %s%s%s\n", L->security_dir[0] && !L->config[0] ? "" : with,
          L->config[0] && L->security_dir[0] ? " and " : "", L->security_dir[0] ? "each role's config in --security-dir" : "");
  int status = supervise(L);
  stop_all(L, 5.0);
  return status;
}

/* After a complete run: the plots and the verdict. A signal that came once the recorder had
 * written a complete run: the files are whole and say so (recording.json run_end complete); the
 * plots are not rendered (or not all), and the exit status is still the signal's, so that a
 * script that interrupted the run sees it. @return the exit status. */
static int finish_run(const launch *L)
{
  if (signal_seen(L)) {
    fprintf(stderr, NAME ": stopped by signal %d after the run had completed; no plots\n", signal_seen(L));
    return DOCK_EXIT_STOPPED;
  }
  if (!L->no_plot) {
    dock_error err = {{0}};
    if (dock_plot_render(L->out_dir, &err) != DOCK_OK) {
      fprintf(stderr, NAME ": %s\n", err.msg);
      return DOCK_EXIT_FAILURE;
    }
  }
  int v = print_verdict(L) == 0 ? DOCK_EXIT_OK : DOCK_EXIT_FAILURE;
  if (signal_seen(L) && v == DOCK_EXIT_OK) {
    fprintf(stderr, NAME ": stopped by signal %d while rendering the plots (the run had completed)\n", signal_seen(L));
    return DOCK_EXIT_STOPPED;
  }
  return v;
}

int main(int argc, char **argv)
{
  static launch L;
  dock_node_opts_defaults(&L.node);
  L.node.domain = -1; /* the first free one on this host */
  L.timeout = 600;
  int st = parse(&L, argc, argv);
  if (st != DOCK_OPT_GO) return st;
  /* the components are this program's siblings, wherever the install was moved */
  if (dock_self_dir(L.bin_dir, sizeof L.bin_dir) != 0) {
    fprintf(stderr, NAME ": cannot find its own directory\n");
    return DOCK_EXIT_FAILURE;
  }
  if ((st = run_folder(&L)) != 0) return st;
  if (!L.composed) {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
  }
  if ((st = claim_domain(&L)) != DOCK_OPT_GO) return st;
  pid_t console = start_console(&L);
  if (console < 0) return (int)-console;
  int status = run_stack(&L);
  char pids[PATH_MAX + 16];
  snprintf(pids, sizeof pids, "%s/launch.pids", L.out_dir);
  unlink(pids);
  return console_done(&L, console, status != 0 ? status : finish_run(&L));
}
