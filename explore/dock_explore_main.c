/* dock-explore STUDY: the driver of the table of studies (study.h): the paper's figures 4 and 6,
 * latch maps and Monte Carlo (docs/explore.md). Linked twice: with explore_solo.c (dock-explore,
 * threads) and with explore_mpi.c (dock-explore-mpi, MPI ranks x threads). */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "dock_cli.h"
#include "dock_version.h"
#include "explore_ranks.h"
#include "explore_util.h"
#include "study.h"

static volatile sig_atomic_t g_stop; /* set by SIGINT: finish the runs started, write what is done */
static void on_sigint(int sig)
{
  (void)sig;
  g_stop = 1;
}

/* The driver's own options, besides the scenario flags and the study's. */
static const struct option DRIVER_OPTIONS[] = {
    {"threads", required_argument, NULL, 0}, {"out", required_argument, NULL, 0}, {"quiet", no_argument, NULL, 0},
    {NULL, 0, NULL, 0}};

typedef struct cli {
  const dock_study *study;
  void *st;               /* the study's state: its options, then its results */
  const char *out;
  int threads;            /* 0: the default of explore_ranks_default_threads */
  bool quiet;
} cli;

static int bad(const char *fmt, const char *a)
{
  fprintf(stderr, "%s: ", EXPLORE_PROG);
  fprintf(stderr, fmt, a);
  fputc('\n', stderr);
  return DOCK_EXIT_BAD_INPUT;
}

static void usage(FILE *out)
{
  fprintf(out, "usage: %s STUDY [--scenario FILE] [--set NAME=VALUE]... [--threads N] [--out DIR] [--quiet] [options]\n"
               "Studies (docs/explore.md, docs/studies.md):\n", EXPLORE_PROG);
  for (int i = 0; dock_studies[i] != NULL; i++) fputs(dock_studies[i]->usage, out);
  fprintf(out,
          "%s"
          "  --threads N         worker threads (default: all cores%s)\n"
          "  --out DIR           where STUDY.csv, STUDY.png, STUDY.json go (default out/explore)\n"
          "  --quiet             no progress on stderr\n"
          "  --version           (alone) print the version and the git revision, and exit\n"
          "Exit: 0 done; 1 failure; 2 bad input; 130 interrupted (the finished rows are written).\n",
          dock_cli_scenario_usage(), explore_ranks_exchange() != NULL ? "; 1 per rank under MPI" : "");
}

static bool has_option(const struct option *t, const char *name)
{
  for (; t != NULL && t->name != NULL; t++)
    if (strcmp(t->name, name) == 0) return true;
  return false;
}

/* The study whose option --NAME is, or NULL. */
static const dock_study *owner_of(const char *name)
{
  for (int i = 0; dock_studies[i] != NULL; i++)
    if (has_option(dock_studies[i]->options, name)) return dock_studies[i];
  return NULL;
}

/* "unknown study 'X' (fig6, fig4, ...)" */
static int unknown_study(const char *name)
{
  char list[200] = "";
  for (int i = 0; dock_studies[i] != NULL; i++) {
    strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
    strncat(list, dock_studies[i]->name, sizeof list - strlen(list) - 1);
  }
  fprintf(stderr, "%s: unknown study '%s' (%s)\n", EXPLORE_PROG, name, list);
  return DOCK_EXIT_BAD_INPUT;
}

/* One option with its value: the driver's, or the study's. */
static int parse_option(cli *c, const char *o, const char *v)
{
  dock_error e;
  long n;
  if (strcmp(o, "--threads") == 0) {
    if (explore_parse_long(v, 1, 1024, &n)) return bad("--threads '%s': expected a count from 1 to 1024", v);
    c->threads = (int)n;
  } else if (strcmp(o, "--out") == 0) {
    c->out = v;
  } else if (strncmp(o, "--", 2) == 0 && has_option(c->study->options, o + 2)) {
    if (c->study->parse(c->st, o + 2, v, &e) != DOCK_OK) return bad("%s", e.msg);
  } else if (strncmp(o, "--", 2) == 0 && owner_of(o + 2) != NULL) {
    fprintf(stderr, "%s: %s is an option of %s, not of %s (see --help)\n", EXPLORE_PROG, o, owner_of(o + 2)->name,
            c->study->name);
    return DOCK_EXIT_BAD_INPUT;
  } else {
    return bad("unknown option '%s' (see --help)", o);
  }
  return 0;
}

/* A study that names its outputs never overwrites them: a folder holding one is refused before
 * the run (as dock-sim refuses a folder holding a run's files), so a long study's results are
 * never replaced by a second one given the same --out by mistake. */
static int refuse_used_folder(const cli *c)
{
  for (const char *const *f = c->study->outputs; f != NULL && *f != NULL; f++) {
    char path[1100];
    struct stat st;
    snprintf(path, sizeof path, "%s/%s", c->out, *f);
    if (stat(path, &st) == 0) {
      fprintf(stderr, "%s: --out %s holds %s, the output of a %s study: refused, never overwritten (give a new folder)\n",
              EXPLORE_PROG, c->out, *f, c->study->name);
      return DOCK_EXIT_BAD_INPUT;
    }
  }
  return 0;
}

/* 0: go on; -1: done (--help); otherwise the exit status. */
static int parse_args(int argc, char **argv, cli *c)
{
  memset(c, 0, sizeof *c);
  c->out = "out/explore";
  if (argc < 2) {
    usage(stderr);
    return DOCK_EXIT_BAD_INPUT;
  }
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
    usage(stdout);
    return -1;
  }
  if (strcmp(argv[1], "--help-params") == 0) { /* as --help, with or without a study */
    dock_params_write_markdown(stdout);
    return -1;
  }
  if ((c->study = dock_study_find(argv[1])) == NULL) return unknown_study(argv[1]);
  if ((c->st = calloc(1, c->study->size)) == NULL) return bad("%s", "out of memory");
  c->study->defaults(c->st);
  for (int i = 2; i < argc; i++) {
    int w = dock_cli_scenario_flag_width(argc, argv, i);
    if (w > 0) {
      i += w - 1;
      continue;
    }
    const char *o = argv[i];
    if (strcmp(o, "--help") == 0) {
      usage(stdout);
      return -1;
    } else if (strcmp(o, "--help-params") == 0) {
      dock_params_write_markdown(stdout);
      return -1;
    } else if (strcmp(o, "--quiet") == 0) {
      c->quiet = true;
      continue;
    }
    if (i + 1 >= argc) return bad("%s: missing its value", o);
    int rc = parse_option(c, o, argv[++i]);
    if (rc != 0) return rc;
  }
  dock_error e;
  if (c->study->check && c->study->check(c->st, &e) != DOCK_OK) return bad("%s", e.msg);
  return refuse_used_folder(c);
}

static progress g_prog; /* the program's one progress line (main thread only) */

static void on_phase(void *user, const char *label)
{
  const cli *c = user;
  if (label) progress_init(&g_prog, label, c->quiet);
  else progress_end(&g_prog);
}

/* The study's exit status, with its one line on stderr. */
static int exit_status(int rc, const explore_ranks *r, const dock_error *err)
{
  if (rc == DOCK_OK) return DOCK_EXIT_OK;
  if (rc == DOCK_STOPPED) {
    if (r->rank == 0) fprintf(stderr, "%s: interrupted: the finished rows are written\n", EXPLORE_PROG);
    return DOCK_EXIT_STUDY_INTERRUPTED;
  }
  if (rc == DOCK_ERR_BAD_PARAM) {
    if (r->rank == 0) fprintf(stderr, "%s: %s\n", EXPLORE_PROG, err->msg);
    return DOCK_EXIT_BAD_INPUT;
  }
  fprintf(stderr, "%s: %s\n", EXPLORE_PROG, err->msg);
  explore_ranks_abort(DOCK_EXIT_FAILURE);
  return DOCK_EXIT_FAILURE;
}

/* Run the study on every rank, then write it on rank 0. */
static int run_study(cli *c, const explore_ranks *r, const dock_params *prm, int argc, char **argv, dock_error *err)
{
  study_run_env env = {prm, {c->threads, r->rank, r->nranks, explore_ranks_exchange(), NULL, &g_stop, progress_update, &g_prog},
                       on_phase, c, argc, argv};
  if (r->rank != 0 || c->quiet) env.par.progress = NULL;
  double t0 = explore_now();
  int rc = c->study->run(c->st, &env, err);
  study_out out = {EXPLORE_PROG, c->out, prm, argc, argv, explore_now() - t0};
  if ((rc == DOCK_OK || rc == DOCK_STOPPED) && r->rank == 0) {
    int wrc = c->study->write(c->st, &out, rc == DOCK_STOPPED, err);
    if (wrc != DOCK_OK) rc = wrc;
  }
  return rc;
}

static int run(int argc, char **argv)
{
  cli c;
  if (argc == 2 && strcmp(argv[1], "--version") == 0) {
    dock_version_print(EXPLORE_PROG);
    return 0;
  }
  /* the options first: --help and bad input end before MPI exists */
  int a = parse_args(argc, argv, &c);
  if (a != 0) {
    free(c.st);
    return a < 0 ? 0 : a;
  }
  explore_ranks r;
  explore_ranks_init(&argc, &argv, &r);
  if (c.threads == 0) c.threads = explore_ranks_default_threads();
  if (r.rank != 0) c.quiet = true;
  dock_params prm;
  dock_error err = {{0}};
  int status;
  /* dock_cli reads argv[1..]: the study name is not a scenario flag, so it is skipped. */
  if (dock_cli_load_scenario(argc, argv, &prm, &err) != DOCK_OK) {
    if (r.rank == 0) fprintf(stderr, "%s: %s\n", EXPLORE_PROG, err.msg);
    status = DOCK_EXIT_BAD_INPUT;
  } else if (r.rank == 0 && explore_make_dir(c.out, &err) != DOCK_OK) {
    fprintf(stderr, "%s: %s\n", EXPLORE_PROG, err.msg);
    explore_ranks_abort(DOCK_EXIT_FAILURE);
    status = DOCK_EXIT_FAILURE;
  } else {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    int rc = run_study(&c, &r, &prm, argc, argv, &err);
    fflush(stdout);
    status = exit_status(rc, &r, &err);
  }
  if (c.study->release) c.study->release(c.st);
  free(c.st);
  explore_ranks_finish();
  return status;
}

/* getopt_long first (common/dock_cli.h): --opt=value is --opt value. The study's own options are
 * spelled out with the driver's (an unknown study's are not: it is refused by name). */
int main(int argc, char **argv)
{
  const dock_study *s = argc > 1 ? dock_study_find(argv[1]) : NULL;
  const struct option *const tables[] = {DRIVER_OPTIONS, dock_cli_scenario_options, s ? s->options : NULL, NULL};
  return dock_cli_main(EXPLORE_PROG, argc, argv, tables, run);
}
