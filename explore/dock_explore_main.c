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

typedef struct cli {
  const dock_study *study;
  void *st; /* the study's state: its options, then its results */
  const char *out;
  int threads; /* 0: the default of explore_ranks_default_threads */
  bool quiet;
  dock_cli_scenario sc;    /* --scenario, --set */
  const char *study_value; /* where the parse puts the study's values: the study reads them from the record, in order */
} cli;

/* The driver's own options, besides the scenario flags and the study's. */
static const dock_opt driver_opts[] = {
    {.name = "threads",
     .kind = DOCK_OPT_INT,
     .arg = "N",
     .offset = offsetof(cli, threads),
     .min = 1,
     .max = 1024,
     .what = "a count",
     .help = "worker threads (default: all cores; 1 per rank under MPI)"},
    {.name = "out",
     .kind = DOCK_OPT_STRING,
     .arg = "DIR",
     .offset = offsetof(cli, out),
     .help = "where STUDY.csv, STUDY.png, STUDY.json go (default out/explore)"},
    {.name = "quiet", .kind = DOCK_OPT_FLAG, .offset = offsetof(cli, quiet), .help = "no progress on stderr"},
    {0}};

static int bad(const char *fmt, const char *a)
{
  fprintf(stderr, "%s: ", EXPLORE_PROG);
  fprintf(stderr, fmt, a);
  fputc('\n', stderr);
  return DOCK_EXIT_BAD_INPUT;
}

static void studies_text(FILE *out)
{
  fprintf(out, "Studies (docs/explore.md, docs/studies.md):\n");
  for (int i = 0; dock_studies[i] != NULL; i++) fputs(dock_studies[i]->usage, out);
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

static const dock_study *g_parsed; /* the study whose options are parsed (main thread, for another_studys) */

/* "--runs is an option of montecarlo, not of fig4": an unknown option another study takes. */
static int another_studys(const char *name)
{
  const dock_study *o = strncmp(name, "--", 2) == 0 ? owner_of(name + 2) : NULL;
  if (o == NULL || g_parsed == NULL) return 0;
  fprintf(stderr, "%s: %s is an option of %s, not of %s (see --help)\n", EXPLORE_PROG, name, o->name, g_parsed->name);
  return 1;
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

/* The study's options as a dock_opt table (caller frees): each takes a value, may be repeated (the
 * study's parse refuses what it must), and lands in cli.study_value; the record gives them in order. */
static dock_opt *study_opts(const dock_study *s)
{
  int n = 0;
  for (const struct option *o = s ? s->options : NULL; o != NULL && o->name != NULL; o++) n++;
  dock_opt *t = calloc((size_t)n + 1, sizeof *t);
  for (int i = 0; t != NULL && i < n; i++)
    t[i] = (dock_opt){.name = s->options[i].name,
                      .kind = DOCK_OPT_STRING,
                      .arg = "VALUE",
                      .offset = offsetof(cli, study_value),
                      .flags = DOCK_OPT_REPEAT,
                      .help = "the study's (above)"};
  return t;
}

static const dock_opt_program explore_prog = {
    .name = EXPLORE_PROG,
    .synopsis = "STUDY [--scenario FILE] [--set NAME=VALUE]... [--threads N] [--out DIR] [--quiet] [options]",
    .intro_fn = studies_text,
    .epilog = "Exit: 0 done; 1 failure; 2 bad input; 130 interrupted (the finished rows are written).\n",
    .max_args = 1,
    .unknown = another_studys};

/* The study's options, in command-line order, through its parse. @return DOCK_OPT_GO or the exit status. */
static int study_options(cli *c, const dock_opt_result *res, int table)
{
  dock_error e;
  for (int i = 0; i < res->n_given; i++)
    if (res->given[i].table == table && c->study->parse(c->st, res->given[i].opt->name, res->given[i].value, &e) != DOCK_OK)
      return bad("%s", e.msg);
  return DOCK_OPT_GO;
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

/* 0: go on; -1: done (--help, --version, --help-params); otherwise the exit status. */
static int parse_args(int argc, char **argv, cli *c)
{
  static dock_opt_result res; /* 6 kB */
  memset(c, 0, sizeof *c);
  c->out = "out/explore";
  /* the study comes first: its options are known only once it is */
  c->study = argc > 1 ? dock_study_find(argv[1]) : NULL;
  if (argc > 1 && argv[1][0] != '-' && c->study == NULL) return unknown_study(argv[1]);
  dock_opt *own = study_opts(c->study);
  if (own == NULL || (c->study && (c->st = calloc(1, c->study->size)) == NULL)) {
    free(own);
    return bad("%s", "out of memory");
  }
  if (c->study) c->study->defaults(c->st);
  g_parsed = c->study;
  const dock_opt_table t[] = {{dock_cli_scenario_opts, &c->sc}, {driver_opts, c}, {own, c}, {dock_opt_standard, NULL}};
  int st = dock_opt_parse(&explore_prog, t, 4, argc, argv, &res);
  if (st == DOCK_OPT_GO && c->study == NULL) st = bad("name the study first: %s STUDY [options] (see --help)", EXPLORE_PROG);
  if (st == DOCK_OPT_GO) st = study_options(c, &res, 2);
  free(own);
  if (st != DOCK_OPT_GO) return st == DOCK_EXIT_OK ? -1 : st;
  dock_error e;
  if (c->study->check && c->study->check(c->st, &e) != DOCK_OK) return bad("%s", e.msg);
  return refuse_used_folder(c);
}

static progress g_prog; /* the program's one progress line (main thread only) */

static void on_phase(void *user, const char *label)
{
  const cli *c = user;
  if (label)
    progress_init(&g_prog, label, c->quiet);
  else
    progress_end(&g_prog);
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
  study_run_env env = {prm,
                       {c->threads, r->rank, r->nranks, explore_ranks_exchange(), NULL, &g_stop, progress_update, &g_prog},
                       on_phase,
                       c,
                       &c->sc};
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

int main(int argc, char **argv)
{
  static cli c;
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
  if (dock_cli_scenario_load(&c.sc, &prm, &err) != DOCK_OK) {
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
