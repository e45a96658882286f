/* dock-explore STUDY: the paper's figures 4 and 6, latch maps and Monte Carlo (issue 4).
 * Built twice: dock-explore (threads) and, with -DDOCK_EXPLORE_MPI, dock-explore-mpi (MPI ranks x threads). */
#include <cJSON.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef DOCK_EXPLORE_MPI
#include <mpi.h>
#define PROG "dock-explore-mpi"
#else
#define PROG "dock-explore"
#endif

#include "dock_cli.h"
#include "dock_version.h"
#include "dock_design.h"
#include "dock_explore.h"
#include "dock_output.h"
#include "dock_refine.h"
#include "explore_util.h"
#include "study_runs.h"

#define EXIT_INTERRUPTED 130

static volatile sig_atomic_t g_stop; /* set by SIGINT: finish the runs started, write what is done */
static void on_sigint(int sig)
{
  (void)sig;
  g_stop = 1;
}

typedef struct cli {
  const char *study, *out;
  int threads;
  bool quiet;
  dock_range x, y;
  long runs;
  uint64_t seed;
  dock_dispersion disp[DOCK_MAX_DISPERSIONS];
  int n_disp;
  dock_range kt, m2, m3, kfr, ratio;
  double cr[16];
  int n_cr;
  int golden;
  dock_refine_opts ro;
  int rank, nranks;
  long rerun;             /* montecarlo --rerun I: run I again, in full (-1: the study) */
  long keep_n;            /* montecarlo --keep-runs: the worst N runs kept in full (0: none; all: runs) */
  int argc;               /* the command line, for the provenance in STUDY.json */
  char **argv;
} cli;

static int bad(const char *fmt, const char *a)
{
  fprintf(stderr, PROG ": ");
  fprintf(stderr, fmt, a);
  fputc('\n', stderr);
  return DOCK_EXIT_BAD_INPUT;
}

static void usage(FILE *out)
{
  fprintf(out,
          "usage: " PROG " STUDY [--scenario FILE] [--set NAME=VALUE]... [--threads N] [--out DIR] [--quiet] [options]\n"
          "Studies (docs/explore.md):\n"
          "  fig6        e_I (eq. 23) against m4/m3 for several m1/m2 (analytic)\n"
          "              --ratio LO:HI:N (m4/m3, log-spaced; 0.01:1000:101)  --chaser-ratios R,R,... (0.03,0.3,1,3,10,37.5,100)\n"
          "  fig4        per k_t and (m2, m3): the k_f with the lowest first-impact latch velocity, by simulation\n"
          "              --kt LO:HI:N (300:700:9)  --m2 LO:HI:N (20:40:2)  --m3 LO:HI:N (20:40:2)\n"
          "              --kf-ratio LO:HI:N (k_f/k_t grid, 0.25:4:16)  --golden N (refinement steps, 4)\n"
          "  map         the verdict over a grid of two parameters\n"
          "              --x NAME=LO:HI:N (U=0.4:1.2:41)  --y NAME=LO:HI:N (k_f=100:2000:39)\n"
          "  montecarlo  --runs N (1000) --seed S (1) --disperse NAME=10%%|NAME=0.01|NAME=normal:5%% (repeatable)\n"
          "              --rerun I (run I again in full: DIR/run_I with its scenario, design, trajectory, summary)\n"
          "              --keep-runs N|worst|all (keep the N worst runs, the 10 worst, or every run in DIR/runs/)\n"
          "Velocity search (fig4): --scan LO:HI:N (factors of eq. 28's U, 0.1:4:40)  --tol DU (1e-4 m/s)\n"
          "%s"
          "  --threads N         worker threads (default: all cores%s)\n"
          "  --out DIR           where STUDY.csv, STUDY.png, STUDY.json go (default out/explore)\n"
          "  --quiet             no progress on stderr\n"
          "  --version           (alone) print the version and the git revision, and exit\n"
          "Exit: 0 done; 1 failure; 2 bad input; 130 interrupted (the finished rows are written).\n",
          dock_cli_scenario_usage(),
#ifdef DOCK_EXPLORE_MPI
          "; 1 per rank under MPI"
#else
          ""
#endif
  );
}

static int parse_long(const char *s, long lo, long hi, long *v)
{
  char *e;
  errno = 0;
  long x = strtol(s, &e, 10);
  if (*s == '\0' || *e != '\0' || errno != 0 || x < lo || x > hi) return -1;
  *v = x;
  return 0;
}

static int parse_args(int argc, char **argv, cli *c)
{
  dock_error e;
  memset(c, 0, sizeof *c);
  c->out = "out/explore";
  c->threads = 0;
  c->runs = 1000;
  c->seed = 1;
  c->golden = 4;
  c->rerun = -1;
  c->argc = argc;
  c->argv = argv;
  dock_refine_opts_defaults(&c->ro);
  dock_range_parse("U=0.4:1.2:41", NULL, &c->x, &e);
  dock_range_parse("k_f=100:2000:39", NULL, &c->y, &e);
  dock_range_parse("300:700:9", "k_t", &c->kt, &e);
  dock_range_parse("20:40:2", "m2", &c->m2, &e);
  dock_range_parse("20:40:2", "m3", &c->m3, &e);
  dock_range_parse("0.25:4:16", "k_f/k_t", &c->kfr, &e);
  dock_range_parse("0.01:1000:101", "m4/m3", &c->ratio, &e);
  const double cr[] = {0.03, 0.3, 1, 3, 10, 37.5, 100};
  c->n_cr = 7;
  memcpy(c->cr, cr, sizeof cr);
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
  c->study = argv[1];
  if (strcmp(c->study, "fig6") && strcmp(c->study, "fig4") && strcmp(c->study, "map") && strcmp(c->study, "montecarlo"))
    return bad("unknown study '%s' (fig6, fig4, map, montecarlo)", c->study);
  for (int i = 2; i < argc; i++) {
    int w = dock_cli_scenario_flag_width(argc, argv, i);
    if (w > 0) {
      i += w - 1;
      continue;
    }
    const char *o = argv[i];
    const char *v = i + 1 < argc ? argv[i + 1] : NULL;
    long n;
    dock_range *rg = NULL;
    const char *bare = NULL;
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
    if (v == NULL) return bad("%s: missing its value", o);
    i++;
    if (strcmp(o, "--threads") == 0) {
      if (parse_long(v, 1, 1024, &n)) return bad("--threads '%s': expected a count from 1 to 1024", v);
      c->threads = (int)n;
    } else if (strcmp(o, "--out") == 0) {
      c->out = v;
    } else if (strcmp(o, "--runs") == 0) {
      if (parse_long(v, 1, 100000000, &n)) return bad("--runs '%s': expected a count from 1 to 1e8", v);
      c->runs = n;
      c->ro.runs = n;
    } else if (strcmp(o, "--seed") == 0) {
      char *end;
      errno = 0;
      unsigned long long s = strtoull(v, &end, 0);
      if (*v == '\0' || *end != '\0' || errno != 0 || v[0] == '-') return bad("--seed '%s': expected an unsigned integer", v);
      c->seed = (uint64_t)s;
      c->ro.seed = c->seed;
    } else if (strcmp(o, "--disperse") == 0) {
      if (c->n_disp == DOCK_MAX_DISPERSIONS) return bad("--disperse: at most 16 (%s)", v);
      if (dock_dispersion_parse(v, &c->disp[c->n_disp], &e) != DOCK_OK) return bad("--disperse: %s", e.msg);
      for (int k = 0; k < c->n_disp; k++)
        if (c->disp[k].id == c->disp[c->n_disp].id) return bad("--disperse '%s': parameter dispersed twice", v);
      c->n_disp++;
    } else if (strcmp(o, "--chaser-ratios") == 0) {
      c->n_cr = 0;
      const char *p = v;
      while (*p) {
        char *end;
        errno = 0;
        double r = strtod(p, &end);
        if (end == p || errno != 0 || !(r > 0) || !isfinite(r) || c->n_cr == 16 || (*end != ',' && *end != '\0'))
          return bad("--chaser-ratios '%s': expected up to 16 positive numbers separated by commas", v);
        c->cr[c->n_cr++] = r;
        p = *end ? end + 1 : end;
      }
      if (c->n_cr == 0) return bad("--chaser-ratios '%s': empty", v);
    } else if (strcmp(o, "--rerun") == 0) {
      if (parse_long(v, 0, 100000000 - 1, &n)) return bad("--rerun '%s': expected a run index from 0", v);
      c->rerun = n;
    } else if (strcmp(o, "--keep-runs") == 0) {
      if (strcmp(v, "all") == 0) c->keep_n = -1;
      else if (strcmp(v, "worst") == 0) c->keep_n = 10;
      else if (parse_long(v, 1, 100000000, &n)) return bad("--keep-runs '%s': expected N, worst or all", v);
      else c->keep_n = n;
    } else if (strcmp(o, "--golden") == 0) {
      if (parse_long(v, 0, 50, &n)) return bad("--golden '%s': expected 0 to 50", v);
      c->golden = (int)n;
    } else if (strcmp(o, "--tol") == 0) {
      char *end;
      double t = strtod(v, &end);
      if (*end != '\0' || !(t > 0) || !isfinite(t)) return bad("--tol '%s': expected a positive velocity", v);
      c->ro.tol = t;
    } else if (strcmp(o, "--scan") == 0) {
      dock_range s;
      if (dock_range_parse(v, "scan", &s, &e) != DOCK_OK) return bad("--scan: %s", e.msg);
      if (s.n < 2 || !(s.lo > 0)) return bad("--scan '%s': needs 0 < LO < HI and N >= 2", v);
      c->ro.scan_lo = s.lo;
      c->ro.scan_hi = s.hi;
      c->ro.n_scan = s.n;
    } else {
      if (strcmp(o, "--x") == 0) rg = &c->x;
      else if (strcmp(o, "--y") == 0) rg = &c->y;
      else if (strcmp(o, "--kt") == 0) rg = &c->kt, bare = "k_t";
      else if (strcmp(o, "--m2") == 0) rg = &c->m2, bare = "m2";
      else if (strcmp(o, "--m3") == 0) rg = &c->m3, bare = "m3";
      else if (strcmp(o, "--kf-ratio") == 0) rg = &c->kfr, bare = "k_f/k_t";
      else if (strcmp(o, "--ratio") == 0) rg = &c->ratio, bare = "m4/m3";
      else return bad("unknown option '%s' (see --help)", o);
      if (dock_range_parse(v, bare, rg, &e) != DOCK_OK) return bad("%s", e.msg);
      if (bare && !(rg->lo > 0)) return bad("%s: values must be positive", o);
    }
  }
  if (strcmp(c->study, "map") == 0 && c->x.id == c->y.id) return bad("--x and --y vary the same parameter %s", c->x.name);
  if ((c->rerun >= 0 || c->keep_n != 0) && strcmp(c->study, "montecarlo") != 0)
    return bad("--rerun and --keep-runs are montecarlo's (not %s)", c->study);
  if (c->rerun >= c->runs) {
    char t[32];
    snprintf(t, sizeof t, "%ld", c->rerun);
    return bad("--rerun %s: beyond --runs (the runs are 0 to runs - 1)", t);
  }
  return 0;
}

/* ---------- MPI glue ---------- */

#ifdef DOCK_EXPLORE_MPI
static int mpi_exchange(void *user, void *slots, unsigned char *done, long n, size_t slot_size, dock_error *err)
{
  cli *c = user;
  size_t bytes = (size_t)n * slot_size;
  unsigned char *tmp = malloc(bytes + (size_t)n);
  if (tmp == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory gathering results");
  for (int r = 0; r < c->nranks; r++) {
    if (r == c->rank) {
      memcpy(tmp, slots, bytes);
      memcpy(tmp + bytes, done, (size_t)n);
    }
    /* Chunks of 1 GiB at most: MPI counts are int. */
    for (size_t off = 0; off < bytes + (size_t)n; off += (size_t)1 << 30) {
      size_t len = bytes + (size_t)n - off;
      if (len > (size_t)1 << 30) len = (size_t)1 << 30;
      if (MPI_Bcast(tmp + off, (int)len, MPI_BYTE, r, MPI_COMM_WORLD) != MPI_SUCCESS) {
        free(tmp);
        return dock_fail(err, DOCK_ERR_IO, "MPI_Bcast failed");
      }
    }
    if (r != c->rank)
      for (long i = r; i < n; i += c->nranks) {
        memcpy((unsigned char *)slots + (size_t)i * slot_size, tmp + (size_t)i * slot_size, slot_size);
        done[i] = tmp[bytes + (size_t)i];
      }
  }
  free(tmp);
  return DOCK_OK;
}
#endif

static progress g_prog; /* the program's one progress line (main thread only) */

static dock_parallel par_of(cli *c)
{
  dock_parallel p = {c->threads, c->rank, c->nranks, NULL, NULL, &g_stop, progress_update, &g_prog};
#ifdef DOCK_EXPLORE_MPI
  p.exchange = mpi_exchange;
  p.exchange_user = c;
#endif
  if (c->rank != 0 || c->quiet) p.progress = NULL;
  return p;
}

/* ---------- output helpers ---------- */

static void num(sbuf *b, double v)
{
  if (isnan(v)) sb_printf(b, ",");
  else sb_printf(b, ",%.17g", v);
}

static int write_text(const char *dir, const char *file, sbuf *b, dock_error *err)
{
  char path[1100];
  snprintf(path, sizeof path, "%s/%s", dir, file);
  if (b->oom) return dock_fail(err, DOCK_ERR_IO, "out of memory building %s", path);
  return dock_write_file_atomic(path, b->s ? b->s : "", err);
}

static int write_json(const char *dir, const char *study, cJSON *root, dock_error *err)
{
  dock_json_exact_numbers(root); /* STUDY.json numbers read back to the same double */
  char *text = cJSON_Print(root);
  if (text == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory building the JSON");
  sbuf b = {0};
  sb_printf(&b, "%s\n", text);
  free(text);
  char file[64];
  snprintf(file, sizeof file, "%s.json", study);
  int rc = write_text(dir, file, &b, err);
  sb_free(&b);
  return rc;
}

static cJSON *json_base(const cli *c, const dock_params *prm, bool interrupted, long done, long total)
{
  cJSON *root = cJSON_CreateObject();
  cJSON_AddStringToObject(root, "study", c->study);
  cJSON_AddStringToObject(root, "program", "dock-explore");
  cJSON_AddBoolToObject(root, "interrupted", interrupted);
  cJSON_AddNumberToObject(root, "items_done", (double)done);
  cJSON_AddNumberToObject(root, "items_total", (double)total);
  cJSON *sw = cJSON_AddObjectToObject(root, "software"); /* provenance: what made this, and how */
  cJSON_AddStringToObject(sw, "version", dock_version());
  cJSON_AddStringToObject(sw, "git_revision", dock_git_revision());
  cJSON *cl = cJSON_AddArrayToObject(root, "command_line");
  for (int i = 0; i < c->argc; i++) cJSON_AddItemToArray(cl, cJSON_CreateString(c->argv[i]));
  cJSON *sc = cJSON_AddObjectToObject(root, "scenario");
  for (int i = 0; i < DP_COUNT; i++) {
    char buf[64];
    dock_params_format(prm, (dock_param_id)i, buf, sizeof buf);
    const dock_param_info *in = dock_param_info_of((dock_param_id)i);
    if (in->kind == DOCK_PARAM_ENUM) cJSON_AddStringToObject(sc, in->name, buf);
    else if (isfinite(dock_params_get(prm, (dock_param_id)i))) cJSON_AddNumberToObject(sc, in->name, dock_params_get(prm, (dock_param_id)i));
    else cJSON_AddStringToObject(sc, in->name, buf);
  }
  return root;
}

static void json_range(cJSON *o, const char *key, const dock_range *r)
{
  cJSON *a = cJSON_AddObjectToObject(o, key);
  cJSON_AddStringToObject(a, "name", r->name);
  cJSON_AddNumberToObject(a, "lo", r->lo);
  cJSON_AddNumberToObject(a, "hi", r->hi);
  cJSON_AddNumberToObject(a, "n", r->n);
}

static const char *TERM_SETUP =
    "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) { term = \"pngcairo enhanced font 'sans,11' linewidth 1.5\" } "
    "else { term = 'png enhanced' }\n"
    "set datafile separator ','\nset grid\n";

static long count_done(const unsigned char *done, long n)
{
  long k = 0;
  for (long i = 0; i < n; i++) k += done[i];
  return k;
}

/* ---------- fig6 ---------- */

static int study_fig6(cli *c, const dock_params *prm, dock_error *err)
{
  sbuf b = {0};
  sb_printf(&b, "m4_over_m3");
  for (int j = 0; j < c->n_cr; j++) sb_printf(&b, ",e_I_m1_over_m2_%.10g", c->cr[j]);
  sb_printf(&b, "\n");
  /* Log-spaced in decades, so that whole decades (1, 10, 100) come out exact. */
  double lr0 = log10(c->ratio.lo), lr1 = log10(c->ratio.hi);
  for (int i = 0; i < c->ratio.n; i++) {
    double rt = c->ratio.n == 1 ? c->ratio.lo : pow(10.0, lr0 + (lr1 - lr0) * i / (c->ratio.n - 1));
    if (i == c->ratio.n - 1) rt = c->ratio.hi;
    if (i == 0) rt = c->ratio.lo;
    sb_printf(&b, "%.17g", rt);
    for (int j = 0; j < c->n_cr; j++) num(&b, dock_design_e_I(prm->m1, prm->m1 / c->cr[j], prm->m3, prm->m3 * rt));
    sb_printf(&b, "\n");
  }
  int rc = write_text(c->out, "fig6.csv", &b, err);
  sb_free(&b);
  if (rc != DOCK_OK) return rc;

  cJSON *root = json_base(c, prm, false, c->ratio.n, c->ratio.n);
  json_range(root, "m4_over_m3", &c->ratio);
  cJSON *a = cJSON_AddArrayToObject(root, "m1_over_m2");
  for (int j = 0; j < c->n_cr; j++) cJSON_AddItemToArray(a, cJSON_CreateNumber(c->cr[j]));
  cJSON *h = cJSON_AddObjectToObject(root, "scenario_point");
  cJSON_AddNumberToObject(h, "m4_over_m3", prm->m4 / prm->m3);
  cJSON_AddNumberToObject(h, "m1_over_m2", prm->m1 / prm->m2);
  cJSON_AddNumberToObject(h, "e_I", dock_design_e_I(prm->m1, prm->m2, prm->m3, prm->m4));
  cJSON_AddStringToObject(root, "equation", "e_I = mu_i / m_i_ef (eq. 23), m2 = m1 / (m1/m2), m4 = m3 (m4/m3)");
  rc = write_json(c->out, "fig6", root, err);
  cJSON_Delete(root);
  if (rc != DOCK_OK) return rc;

  sbuf s = {0};
  sb_printf(&s, "%sset terminal @term size 1000,650\nset output 'fig6.png.tmp'\n"
                "set title \"Figure 6: coefficient of effective masses (eq. 23), m_1 = %g kg, m_3 = %g kg\"\n"
                "set logscale x\nset xlabel 'Target mass ratio m_4/m_3'\nset ylabel 'e_I'\nset yrange [0:1.05]\n"
                "set key outside right\nplot ",
            TERM_SETUP, prm->m1, prm->m3);
  for (int j = 0; j < c->n_cr; j++)
    sb_printf(&s, "'fig6.csv' skip 1 using 1:%d with lines linewidth 2 title 'm_1/m_2 = %g', ", j + 2, c->cr[j]);
  sb_printf(&s, "0.5 with lines dashtype 2 linecolor rgb 'black' title 'e_I = 1/2', "
                "'+' using (%.17g):(%.17g) every ::0::0 with points pointtype 7 pointsize 1.5 linecolor rgb 'red' title 'scenario'\n"
                "unset output\n",
            prm->m4 / prm->m3, dock_design_e_I(prm->m1, prm->m2, prm->m3, prm->m4));
  rc = s.oom ? dock_fail(err, DOCK_ERR_IO, "out of memory") : explore_gnuplot(c->out, "fig6", s.s, err);
  sb_free(&s);
  if (rc == DOCK_OK && c->rank == 0)
    printf("fig6: %d ratios x %d curves; scenario e_I = %.6g at m4/m3 = %g, m1/m2 = %g -> %s/fig6.{csv,png,json}\n",
           c->ratio.n, c->n_cr, dock_design_e_I(prm->m1, prm->m2, prm->m3, prm->m4), prm->m4 / prm->m3,
           prm->m1 / prm->m2, c->out);
  return rc;
}

static const char *VERDICT_COLOURS[] = {"#ffffff", "#2e9e44", "#f2c12e", "#d1495b", "#8aa1b1", "#5b2a86", "#000000"};

/* A run the core libraries refused mid-way (a plant or monitor error): kept as a row, not fatal. */
#define VERDICT_RUN_ERROR 6
#define N_CODES 6
static const char *vname(int v) { return v == VERDICT_RUN_ERROR ? "RUN_ERROR" : latch_verdict_name((latch_verdict)v); }

/* ---------- map ---------- */

typedef struct map_cell {
  int verdict, contacts, contacts_before_latch;
  double x, y, U, U_post, y3_peak, t_latch, max_pen;
} map_cell;

typedef struct map_ctx {
  const cli *c;
  dock_params base;
} map_ctx;

static int map_params(const dock_params *base, const dock_range *x, const dock_range *y, int ix, int iy, dock_params *p,
                      dock_error *err)
{
  *p = *base;
  int rc = dock_params_set_number(p, x->id, dock_range_value(x, ix), err);
  if (rc == DOCK_OK) rc = dock_params_set_number(p, y->id, dock_range_value(y, iy), err);
  return rc;
}

static int map_work(void *ctx, long i, void *slot, plant *pl, dock_error *err)
{
  map_ctx *m = ctx;
  map_cell *cell = slot;
  int ix = (int)(i % m->c->x.n), iy = (int)(i / m->c->x.n);
  dock_params p;
  int rc = map_params(&m->base, &m->c->x, &m->c->y, ix, iy, &p, err);
  if (rc != DOCK_OK) return rc;
  dock_run_result res;
  cell->x = dock_range_value(&m->c->x, ix);
  cell->y = dock_range_value(&m->c->y, iy);
  if ((rc = dock_run(&p, pl, NULL, &res, err)) != DOCK_OK) {
    if (rc == DOCK_ERR_BAD_PARAM) return rc;
    cell->verdict = VERDICT_RUN_ERROR;
    cell->U = p.U;
    cell->U_post = cell->y3_peak = cell->t_latch = cell->max_pen = NAN;
    return DOCK_OK;
  }
  const latch_summary *s = &res.summary;
  cell->verdict = (int)s->verdict;
  cell->contacts = s->contacts;
  cell->contacts_before_latch = s->contacts_before_latch;
  cell->x = dock_range_value(&m->c->x, ix);
  cell->y = dock_range_value(&m->c->y, iy);
  cell->U = res.U;
  cell->U_post = s->has_u_rel_post ? s->U_rel_post_first : NAN;
  cell->y3_peak = s->has_y3_peak ? s->y3_peak_after_first_impact : NAN;
  cell->t_latch = s->has_t_latch ? s->t_latch : NAN;
  cell->max_pen = s->max_penetration;
  return DOCK_OK;
}



static int study_map(cli *c, const dock_params *prm, dock_error *err)
{
  map_ctx m = {c, *prm};
  dock_params probe;
  /* Every value of both axes must be valid: check the corners before running anything. */
  for (int a = 0; a < 2; a++)
    for (int bb = 0; bb < 2; bb++) {
      int rc = map_params(prm, &c->x, &c->y, a ? c->x.n - 1 : 0, bb ? c->y.n - 1 : 0, &probe, err);
      if (rc != DOCK_OK) return rc;
    }
  long n = (long)c->x.n * c->y.n;
  map_cell *cells = calloc((size_t)n, sizeof *cells);
  unsigned char *done = calloc((size_t)n, 1);
  if (!cells || !done) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  progress_init(&g_prog, "map", c->quiet);
  dock_parallel par = par_of(c);
  double t0 = explore_now();
  int rc = dock_parallel_for(n, sizeof *cells, cells, done, map_work, &m, &par, err);
  double wall = explore_now() - t0;
  progress_end(&g_prog);
  if (rc != DOCK_OK || c->rank != 0) goto out;
  long nd = count_done(done, n);
  long counts[N_CODES + 1] = {0};
  sbuf b = {0};
  sb_printf(&b, "ix,iy,%s,%s,verdict,code,contacts,contacts_before_latch,U,U_rel_post_first,y3_peak_after_first_impact,t_latch,max_penetration\n",
            c->x.name, c->y.name);
  for (long i = 0; i < n; i++) {
    if (!done[i]) continue;
    map_cell *e = &cells[i];
    counts[e->verdict]++;
    sb_printf(&b, "%ld,%ld,%.17g,%.17g,%s,%d,%d,%d", i % c->x.n, i / c->x.n, e->x, e->y,
              vname(e->verdict), e->verdict, e->contacts, e->contacts_before_latch);
    num(&b, e->U);
    num(&b, e->U_post);
    num(&b, e->y3_peak);
    num(&b, e->t_latch);
    num(&b, e->max_pen);
    sb_printf(&b, "\n");
  }
  if ((rc = write_text(c->out, "map.csv", &b, err)) != DOCK_OK) goto out_b;
  /* eq. 28 along the other axis, when one axis is U. */
  bool x_is_U = c->x.id == DP_U, y_is_U = c->y.id == DP_U;
  const dock_range *other = x_is_U ? &c->y : &c->x;
  sbuf e28 = {0};
  if (x_is_U || y_is_U) {
    sb_printf(&e28, "%s,U_min_eq28,U_min_anchored\n", other->name);
    for (int i = 0; i < other->n; i++) {
      dock_params p = *prm;
      dock_design d;
      if ((rc = dock_params_set_number(&p, other->id, dock_range_value(other, i), err)) != DOCK_OK ||
          (rc = dock_design_compute(&p, &d, err)) != DOCK_OK) {
        sb_free(&e28);
        goto out_b;
      }
      sb_printf(&e28, "%.17g,%.17g,%.17g\n", dock_range_value(other, i), d.U_min, d.U_min_anchored);
    }
    if ((rc = write_text(c->out, "map_eq28.csv", &e28, err)) != DOCK_OK) {
      sb_free(&e28);
      goto out_b;
    }
  }
  sb_free(&e28);
  dock_design d0;
  dock_design_compute(prm, &d0, err);
  cJSON *root = json_base(c, prm, nd < n, nd, n);
  json_range(root, "x", &c->x);
  json_range(root, "y", &c->y);
  cJSON *v = cJSON_AddObjectToObject(root, "verdict_counts");
  for (int k = 1; k <= N_CODES; k++) cJSON_AddNumberToObject(v, vname(k), (double)counts[k]);
  cJSON_AddNumberToObject(root, "U_min_eq28", d0.U_min);
  cJSON_AddNumberToObject(root, "U_min_anchored", d0.U_min_anchored);
  cJSON_AddStringToObject(root, "eq28_line", (x_is_U || y_is_U) ? "map_eq28.csv" : "none: neither axis is U");
  if (x_is_U || y_is_U) {
    /* Headline: per value of the other axis, the lowest U on the grid that latches at impact 1. */
    cJSON *lo = cJSON_AddArrayToObject(root, "lowest_first_impact_U_on_grid");
    for (int i = 0; i < other->n; i++) {
      double best = NAN;
      int nU = x_is_U ? c->x.n : c->y.n;
      for (int j = 0; j < nU; j++) {
        long idx = x_is_U ? (long)i * c->x.n + j : (long)j * c->x.n + i;
        if (done[idx] && cells[idx].verdict == LATCH_VERDICT_LATCHED_FIRST_IMPACT) {
          best = x_is_U ? cells[idx].x : cells[idx].y;
          break;
        }
      }
      cJSON *o = cJSON_CreateObject();
      cJSON_AddNumberToObject(o, other->name, dock_range_value(other, i));
      if (isnan(best)) cJSON_AddNullToObject(o, "U");
      else cJSON_AddNumberToObject(o, "U", best);
      cJSON_AddItemToArray(lo, o);
    }
  }
  rc = write_json(c->out, "map", root, err);
  cJSON_Delete(root);
  if (rc != DOCK_OK) goto out_b;
  {
    double dx = c->x.n > 1 ? (c->x.hi - c->x.lo) / (c->x.n - 1) : 1, dy = c->y.n > 1 ? (c->y.hi - c->y.lo) / (c->y.n - 1) : 1;
    sbuf s = {0};
    sb_printf(&s, "%sset terminal @term size 1000,700\nset output 'map.png.tmp'\n"
                  "set title 'Latch map: verdict over %s and %s (%dx%d runs)' noenhanced\n"
                  "set xlabel '%s [%s]' noenhanced\nset ylabel '%s [%s]' noenhanced\nset xrange [%.17g:%.17g]\nset yrange [%.17g:%.17g]\n"
                  "set cbrange [0.5:6.5]\nunset colorbox\nset key outside right\n"
                  "set palette defined (1 '%s', 2 '%s', 3 '%s', 4 '%s', 5 '%s', 6 '%s')\nset palette maxcolors 6\n"
                  "plot 'map.csv' skip 1 using 3:4:6 with image notitle",
              TERM_SETUP, c->x.name, c->y.name, c->x.n, c->y.n, c->x.name, dock_param_info_of(c->x.id)->unit, c->y.name,
              dock_param_info_of(c->y.id)->unit, c->x.lo - dx / 2,
              c->x.hi + dx / 2, c->y.lo - dy / 2, c->y.hi + dy / 2, VERDICT_COLOURS[1], VERDICT_COLOURS[2],
              VERDICT_COLOURS[3], VERDICT_COLOURS[4], VERDICT_COLOURS[5], VERDICT_COLOURS[6]);
    for (int k = 1; k <= N_CODES; k++)
      sb_printf(&s, ", keyentry with boxes fillcolor rgb '%s' fillstyle solid title '%s' noenhanced", VERDICT_COLOURS[k],
                vname(k));
    if (x_is_U)
      sb_printf(&s, ", 'map_eq28.csv' skip 1 using 2:1 with lines linewidth 2 linecolor rgb 'black' title 'eq. 28 as printed', "
                    "'map_eq28.csv' skip 1 using 3:1 with lines linewidth 2 dashtype 2 linecolor rgb 'black' title 'eq. 28 anchored'");
    else if (y_is_U)
      sb_printf(&s, ", 'map_eq28.csv' skip 1 using 1:2 with lines linewidth 2 linecolor rgb 'black' title 'eq. 28 as printed', "
                    "'map_eq28.csv' skip 1 using 1:3 with lines linewidth 2 dashtype 2 linecolor rgb 'black' title 'eq. 28 anchored'");
    sb_printf(&s, "\nunset output\n");
    rc = s.oom ? dock_fail(err, DOCK_ERR_IO, "out of memory") : explore_gnuplot(c->out, "map", s.s, err);
    sb_free(&s);
  }
  if (rc == DOCK_OK) {
    printf("map: %ld of %ld cells (%s x %s): FIRST %ld, MULTIPLE %ld, REBOUND %ld, NO_CAPTURE %ld, MODEL_LIMIT %ld, RUN_ERROR %ld -> %s/map.{csv,png,json}\n",
           nd, n, c->x.name, c->y.name, counts[1], counts[2], counts[3], counts[4], counts[5], counts[6], c->out);
    fprintf(stderr, PROG ": map: %ld runs in %.3f s\n", n, wall);
  }
  if (rc == DOCK_OK && nd < n) rc = 1;
out_b:
  sb_free(&b);
out:
  free(cells);
  free(done);
  return rc;
}

/* ---------- montecarlo ---------- */

typedef struct mc_run {
  double v[DOCK_MAX_DISPERSIONS];
  int verdict, contacts;
  double U_post, y3_peak, t_latch, max_pen;
  double t_contact1;  /* [s] duration of the first contact (NaN: none ended) */
  dock_loads loads;   /* peak loads and strokes: what a review asks of the worst runs */
} mc_run;

typedef struct mcx {
  const cli *c;
  dock_params nominal;
} mcx;

static int mc_work(void *ctx, long i, void *slot, plant *pl, dock_error *err)
{
  mcx *m = ctx;
  mc_run *r = slot;
  dock_params p;
  int rc = dock_disperse(&m->nominal, m->c->disp, m->c->n_disp, m->c->seed, (uint64_t)i, &p, r->v, err);
  if (rc != DOCK_OK) return rc;
  dock_run_result res;
  if ((rc = dock_run_designed(&p, &m->nominal, pl, NULL, &res, err)) != DOCK_OK) {
    if (rc == DOCK_ERR_BAD_PARAM) return rc;
    r->verdict = VERDICT_RUN_ERROR;
    r->contacts = 0;
    r->U_post = r->y3_peak = r->t_latch = r->max_pen = r->t_contact1 = NAN;
    return DOCK_OK;
  }
  const latch_summary *s = &res.summary;
  r->verdict = (int)s->verdict;
  r->contacts = s->contacts;
  r->loads = res.loads;
  r->t_contact1 = s->has_t_first_contact && s->has_t_first_end ? s->t_first_end - s->t_first_contact : NAN;
  r->U_post = s->has_u_rel_post ? s->U_rel_post_first : NAN;
  r->y3_peak = s->has_y3_peak ? s->y3_peak_after_first_impact : NAN;
  r->t_latch = s->has_t_latch ? s->t_latch : NAN;
  r->max_pen = s->max_penetration;
  return DOCK_OK;
}

static int severity(int v)
{
  switch (v) {
    case VERDICT_RUN_ERROR: return 5;
    case LATCH_VERDICT_MODEL_LIMIT: return 4;
    case LATCH_VERDICT_REBOUND: return 3;
    case LATCH_VERDICT_NO_CAPTURE: return 2;
    case LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS: return 1;
    default: return 0;
  }
}

static const mc_run *g_sort_runs; /* qsort has no context argument; main thread only */
static int worse_first(const void *a, const void *b)
{
  long i = *(const long *)a, j = *(const long *)b;
  const mc_run *x = &g_sort_runs[i], *y = &g_sort_runs[j];
  int sx = severity(x->verdict), sy = severity(y->verdict);
  if (sx != sy) return sy - sx;
  double px = isnan(x->y3_peak) ? -INFINITY : x->y3_peak, py = isnan(y->y3_peak) ? -INFINITY : y->y3_peak;
  if (px != py) return px < py ? -1 : 1;
  return i < j ? -1 : (i > j);
}

/* --rerun I: run I of the study again, in full, in DIR/run_I, and say how to run it outside. */
static int rerun_one(const cli *c, const dock_study_draws *d, dock_error *err)
{
  char dir[1100], cmd[3400];
  snprintf(dir, sizeof dir, "%s/run_%ld", c->out, c->rerun);
  plant *pl = malloc(sizeof *pl);
  if (pl == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  dock_run_result res;
  int rc = dock_study_keep_run(d, c->rerun, dir, pl, &res, cmd, sizeof cmd, err);
  free(pl);
  if (rc != DOCK_OK) return rc;
  printf("montecarlo run %ld (seed %llu): %s, %d contacts -> %s/{scenario.ini,design.ini,trajectory.csv,summary.json}\n"
         "again outside the study: %s\n",
         c->rerun, (unsigned long long)c->seed, latch_verdict_name(res.summary.verdict), res.summary.contacts, dir, cmd);
  return DOCK_OK;
}

/* --keep-runs: the first @p n runs of @p order (worst first) in full, in DIR/runs/run_I; each must
 * give its study row's verdict again. */
static int keep_runs(const cli *c, const dock_study_draws *d, const long *order, long n, const mc_run *runs,
                     cJSON *root, dock_error *err)
{
  char dir[1100], cmd[3400];
  snprintf(dir, sizeof dir, "%s/runs", c->out);
  int rc = dock_make_dir(dir, err);
  plant *pl = rc == DOCK_OK ? malloc(sizeof *pl) : NULL;
  if (rc == DOCK_OK && pl == NULL) rc = dock_fail(err, DOCK_ERR_IO, "out of memory");
  cJSON *kj = cJSON_AddArrayToObject(root, "kept_runs");
  for (long q = 0; q < n && rc == DOCK_OK; q++) {
    dock_run_result res;
    snprintf(dir, sizeof dir, "%s/runs/run_%ld", c->out, order[q]);
    rc = dock_study_keep_run(d, order[q], dir, pl, &res, cmd, sizeof cmd, err);
    if (rc == DOCK_OK && (int)res.summary.verdict != runs[order[q]].verdict)
      rc = dock_fail(err, DOCK_ERR_STATE, "run %ld kept gives %s, its study row %s", order[q],
                     latch_verdict_name(res.summary.verdict), vname(runs[order[q]].verdict));
    cJSON_AddItemToArray(kj, cJSON_CreateNumber((double)order[q]));
  }
  free(pl);
  return rc;
}

static int study_montecarlo(cli *c, const dock_params *prm, dock_error *err)
{
  mcx m = {c, *prm};
  dock_explore_hold_design(&m.nominal);
  /* The nominal velocity is fixed: the scenario's U, or the planner's U_cmd, given explicitly. */
  int rc;
  if (!m.nominal.given[DP_U]) {
    double U;
    bool planned;
    if ((rc = dock_run_approach_velocity(prm, &U, &planned, err)) != DOCK_OK) return rc;
    if ((rc = dock_params_set_number(&m.nominal, DP_U, U, err)) != DOCK_OK) return rc;
  }
  for (int i = 0; i < c->n_disp; i++)
    if ((rc = dock_dispersion_check(&m.nominal, &c->disp[i], err)) != DOCK_OK) return rc;
  dock_study_draws draws = {&m.nominal, c->disp, c->n_disp, c->seed};
  if (c->rerun >= 0) return c->rank == 0 ? rerun_one(c, &draws, err) : DOCK_OK;
  long n = c->runs;
  mc_run *runs = calloc((size_t)n, sizeof *runs);
  unsigned char *done = calloc((size_t)n, 1);
  long *order = calloc((size_t)n, sizeof *order);
  if (!runs || !done || !order) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  progress_init(&g_prog, "montecarlo", c->quiet);
  dock_parallel par = par_of(c);
  double t0 = explore_now();
  rc = dock_parallel_for(n, sizeof *runs, runs, done, mc_work, &m, &par, err);
  double wall = explore_now() - t0;
  progress_end(&g_prog);
  if (rc != DOCK_OK || c->rank != 0) goto out;
  long nd = 0, counts[N_CODES + 1] = {0};
  sbuf b = {0};
  sb_printf(&b, "run");
  for (int k = 0; k < c->n_disp; k++) sb_printf(&b, ",%s", dock_param_info_of(c->disp[k].id)->name);
  sb_printf(&b, ",verdict,code,contacts,U_rel_post_first,y3_peak_after_first_impact,t_latch,max_penetration,"
                "F_contact_peak,F_link_peak,F_c_peak,stroke_min,stroke_max,link_deflection_min,link_deflection_max,"
                "contact1_duration\n");
  for (long i = 0; i < n; i++) {
    if (!done[i]) continue;
    order[nd++] = i;
    mc_run *r = &runs[i];
    counts[r->verdict]++;
    sb_printf(&b, "%ld", i);
    for (int k = 0; k < c->n_disp; k++) num(&b, r->v[k]);
    sb_printf(&b, ",%s,%d,%d", vname(r->verdict), r->verdict, r->contacts);
    num(&b, r->U_post);
    num(&b, r->y3_peak);
    num(&b, r->t_latch);
    num(&b, r->max_pen);
    const dock_loads *l = &r->loads;
    const double no = NAN;
    num(&b, l->any ? l->F_contact_peak : no);
    num(&b, l->any ? l->F_link_peak : no);
    num(&b, l->any ? l->F_c_peak : no);
    num(&b, l->any ? l->stroke_min : no);
    num(&b, l->any ? l->stroke_max : no);
    num(&b, l->any ? l->link_defl_min : no);
    num(&b, l->any ? l->link_defl_max : no);
    num(&b, r->t_contact1);
    sb_printf(&b, "\n");
  }
  if ((rc = write_text(c->out, "montecarlo.csv", &b, err)) != DOCK_OK) goto out_b;
  cJSON *root = json_base(c, &m.nominal, nd < n, nd, n);
  cJSON_AddNumberToObject(root, "runs", (double)nd);
  cJSON_AddNumberToObject(root, "seed", (double)c->seed);
  cJSON_AddStringToObject(root, "prng", "xoshiro256** seeded per run by splitmix64(seed, run index)");
  cJSON_AddStringToObject(root, "design_held", "the controller holds the nominal design (m_f, k_f, b_f and the gains of the nominal masses, no load cell term unless declared); the plant runs the dispersed values");
  cJSON *dj = cJSON_AddArrayToObject(root, "dispersions");
  for (int k = 0; k < c->n_disp; k++) {
    char t[96];
    dock_dispersion_format(&c->disp[k], t, sizeof t);
    cJSON_AddItemToArray(dj, cJSON_CreateString(t));
  }
  cJSON *pj = cJSON_AddObjectToObject(root, "probability");
  double p_first = 0, lo1 = 0, hi1 = 1;
  for (int k = 1; k <= N_CODES; k++) {
    double lo, hi;
    dock_wilson(counts[k], nd, 1.959963984540054, &lo, &hi);
    cJSON *o = cJSON_AddObjectToObject(pj, vname(k));
    cJSON_AddNumberToObject(o, "count", (double)counts[k]);
    cJSON_AddNumberToObject(o, "p", nd ? (double)counts[k] / (double)nd : 0);
    cJSON *ci = cJSON_AddArrayToObject(o, "ci95_wilson");
    cJSON_AddItemToArray(ci, cJSON_CreateNumber(lo));
    cJSON_AddItemToArray(ci, cJSON_CreateNumber(hi));
    if (k == 1) {
      p_first = nd ? (double)counts[k] / (double)nd : 0;
      lo1 = lo;
      hi1 = hi;
    }
  }
  g_sort_runs = runs;
  qsort(order, (size_t)nd, sizeof *order, worse_first);
  cJSON *wj = cJSON_AddArrayToObject(root, "worst_cases");
  for (long q = 0; q < nd && q < 10; q++) { /* all ten, even when every run latched: the closest calls */
    mc_run *r = &runs[order[q]];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, "run", (double)order[q]);
    cJSON_AddStringToObject(o, "verdict", vname(r->verdict));
    cJSON_AddNumberToObject(o, "contacts", r->contacts);
    if (isnan(r->y3_peak)) cJSON_AddNullToObject(o, "y3_peak_after_first_impact");
    else cJSON_AddNumberToObject(o, "y3_peak_after_first_impact", r->y3_peak);
    for (int k = 0; k < c->n_disp; k++) cJSON_AddNumberToObject(o, dock_param_info_of(c->disp[k].id)->name, r->v[k]);
    cJSON_AddItemToArray(wj, o);
  }
  cJSON_AddStringToObject(root, "worst_order", "RUN_ERROR, MODEL_LIMIT, REBOUND, NO_CAPTURE, LATCHED_MULTIPLE_IMPACTS, LATCHED_FIRST_IMPACT; within one, the lowest pawl peak after impact 1 first");
  if (c->keep_n != 0 &&
      (rc = keep_runs(c, &draws, order, c->keep_n < 0 || c->keep_n > nd ? nd : c->keep_n, runs, root, err)) != DOCK_OK) {
    cJSON_Delete(root);
    goto out_b;
  }
  rc = write_json(c->out, "montecarlo", root, err);
  cJSON_Delete(root);
  if (rc != DOCK_OK) goto out_b;
  {
    sbuf s = {0};
    const char *xn = c->n_disp >= 1 ? dock_param_info_of(c->disp[0].id)->name : "run";
    const char *yn = c->n_disp >= 2 ? dock_param_info_of(c->disp[1].id)->name : "run";
    int xc = c->n_disp >= 1 ? 2 : 1, yc = c->n_disp >= 2 ? 3 : 1;
    sb_printf(&s, "%sset terminal @term size 1000,700\nset output 'montecarlo.png.tmp'\n"
                  "set title \"Monte Carlo, %ld runs (U = %.4g m/s): P(first-impact latch) = %.3f, 95%% CI [%.3f, %.3f]\"\n"
                  "set xlabel '%s'\nset ylabel '%s'\nset key outside right\n"
                  "set cbrange [0.5:6.5]\nunset colorbox\nset palette defined (1 '%s', 2 '%s', 3 '%s', 4 '%s', 5 '%s', 6 '%s')\n"
                  "set palette maxcolors 6\n"
                  "plot 'montecarlo.csv' skip 1 using %d:%d:%d with points pointtype 7 pointsize 0.8 palette notitle",
              TERM_SETUP, nd, m.nominal.U, p_first, lo1, hi1, xn, yn, VERDICT_COLOURS[1], VERDICT_COLOURS[2],
              VERDICT_COLOURS[3], VERDICT_COLOURS[4], VERDICT_COLOURS[5], VERDICT_COLOURS[6], xc, yc, c->n_disp + 3);
    for (int k = 1; k <= N_CODES; k++)
      sb_printf(&s, ", keyentry with points pointtype 7 linecolor rgb '%s' title '%s %ld' noenhanced", VERDICT_COLOURS[k],
                vname(k), counts[k]);
    sb_printf(&s, "\nunset output\n");
    rc = s.oom ? dock_fail(err, DOCK_ERR_IO, "out of memory") : explore_gnuplot(c->out, "montecarlo", s.s, err);
    sb_free(&s);
  }
  if (rc == DOCK_OK) {
    printf("montecarlo: %ld of %ld runs at U = %.6g m/s, seed %llu\n", nd, n, m.nominal.U, (unsigned long long)c->seed);
    for (int k = 1; k <= N_CODES; k++) {
      double lo, hi;
      dock_wilson(counts[k], nd, 1.959963984540054, &lo, &hi);
      printf("  %-26s %6ld  p = %.4f  95%% CI [%.4f, %.4f]\n", vname(k), counts[k],
             nd ? (double)counts[k] / (double)nd : 0.0, lo, hi);
    }
    printf("  -> %s/montecarlo.{csv,png,json}\n", c->out);
    fprintf(stderr, PROG ": montecarlo: %ld runs in %.3f s\n", n, wall);
  }
  if (rc == DOCK_OK && nd < n) rc = 1;
out_b:
  sb_free(&b);
out:
  free(runs);
  free(done);
  free(order);
  return rc;
}

/* ---------- fig4 ---------- */

typedef struct f4_curve {
  double U_first, U_below;
  int found, at_floor;
  long runs;
} f4_curve;

typedef struct f4_point {
  double r_best, U_best, U_below, U_eq28, U_anch;
  int found, at_floor, edge;
  long runs;
} f4_point;

typedef struct f4ctx {
  const cli *c;
  dock_params base;
  const f4_curve *curves; /* phase 2 reads phase 1 */
} f4ctx;

static void f4_point_params(const f4ctx *f, long pidx, dock_params *p, dock_error *err)
{
  const cli *c = f->c;
  int ikt = (int)(pidx % c->kt.n), im3 = (int)(pidx / c->kt.n % c->m3.n), im2 = (int)(pidx / c->kt.n / c->m3.n);
  *p = f->base;
  dock_params_set_number(p, DP_k_t, dock_range_value(&c->kt, ikt), err);
  dock_params_set_number(p, DP_m2, dock_range_value(&c->m2, im2), err);
  dock_params_set_number(p, DP_m3, dock_range_value(&c->m3, im3), err);
}

static int f4_eval(const f4ctx *f, long pidx, double ratio, plant *pl, dock_refine_result *r, dock_error *err)
{
  dock_params p;
  f4_point_params(f, pidx, &p, err);
  int rc = dock_params_set_number(&p, DP_k_f, ratio * p.k_t, err);
  if (rc != DOCK_OK) return rc;
  return dock_refine_first_latch(&p, &f->c->ro, pl, r, err);
}

static int f4_curve_work(void *ctx, long i, void *slot, plant *pl, dock_error *err)
{
  f4ctx *f = ctx;
  f4_curve *cv = slot;
  dock_refine_result r;
  int rc = f4_eval(f, i / f->c->kfr.n, dock_range_value(&f->c->kfr, (int)(i % f->c->kfr.n)), pl, &r, err);
  cv->U_first = r.U_first;
  cv->U_below = r.U_below;
  cv->found = r.found;
  cv->at_floor = r.at_floor;
  cv->runs = r.runs;
  return rc;
}

/* Lower U is better; not found is worst. */
static bool better(double Ua, bool fa, double Ub, bool fb) { return fa && (!fb || Ua < Ub); }

static int f4_point_work(void *ctx, long pidx, void *slot, plant *pl, dock_error *err)
{
  f4ctx *f = ctx;
  const cli *c = f->c;
  f4_point *pt = slot;
  const f4_curve *cv = f->curves + pidx * c->kfr.n;
  int best = -1;
  long runs = 0;
  for (int k = 0; k < c->kfr.n; k++) {
    runs += cv[k].runs;
    if (better(cv[k].U_first, cv[k].found, best < 0 ? NAN : cv[best].U_first, best >= 0 && cv[best].found)) best = k;
  }
  dock_params p;
  f4_point_params(f, pidx, &p, err);
  dock_design d;
  int rc = dock_design_compute(&p, &d, err);
  if (rc != DOCK_OK) return rc;
  pt->U_eq28 = d.U_min;
  pt->U_anch = d.U_min_anchored;
  pt->found = best >= 0;
  pt->r_best = pt->U_best = pt->U_below = NAN;
  if (best >= 0) {
    pt->r_best = dock_range_value(&c->kfr, best);
    pt->U_best = cv[best].U_first;
    pt->U_below = cv[best].U_below;
    pt->at_floor = cv[best].at_floor;
    /* Golden-section refinement between the best grid point's neighbours. */
    double a = dock_range_value(&c->kfr, best > 0 ? best - 1 : 0);
    double b = dock_range_value(&c->kfr, best < c->kfr.n - 1 ? best + 1 : c->kfr.n - 1);
    const double g = 0.6180339887498949;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    dock_refine_result r1, r2;
    if (c->golden > 0 && b > a) {
      if ((rc = f4_eval(f, pidx, x1, pl, &r1, err)) != DOCK_OK) return rc;
      if ((rc = f4_eval(f, pidx, x2, pl, &r2, err)) != DOCK_OK) return rc;
      runs += r1.runs + r2.runs;
      for (int it = 0;; it++) {
        if (better(r1.U_first, r1.found, pt->U_best, true)) {
          pt->r_best = x1, pt->U_best = r1.U_first, pt->U_below = r1.U_below, pt->at_floor = r1.at_floor;
        }
        if (better(r2.U_first, r2.found, pt->U_best, true)) {
          pt->r_best = x2, pt->U_best = r2.U_first, pt->U_below = r2.U_below, pt->at_floor = r2.at_floor;
        }
        if (it + 1 >= c->golden) break;
        if (better(r1.U_first, r1.found, r2.U_first, r2.found) || (!r1.found && !r2.found)) {
          b = x2, x2 = x1, r2 = r1, x1 = b - g * (b - a);
          if ((rc = f4_eval(f, pidx, x1, pl, &r1, err)) != DOCK_OK) return rc;
          runs += r1.runs;
        } else {
          a = x1, x1 = x2, r1 = r2, x2 = a + g * (b - a);
          if ((rc = f4_eval(f, pidx, x2, pl, &r2, err)) != DOCK_OK) return rc;
          runs += r2.runs;
        }
      }
    }
    double r0 = c->kfr.lo, rn = c->kfr.hi, step = c->kfr.n > 1 ? (rn - r0) / (c->kfr.n - 1) : 1;
    pt->edge = (pt->r_best - r0 < 0.5 * step) || (rn - pt->r_best < 0.5 * step);
  }
  pt->runs = runs;
  return DOCK_OK;
}

static int study_fig4(cli *c, const dock_params *prm, dock_error *err)
{
  f4ctx f = {c, *prm, NULL};
  /* Validate every axis end before running. */
  dock_params probe = *prm;
  int rc;
  const dock_range *ax[] = {&c->kt, &c->m2, &c->m3};
  const dock_param_id ids[] = {DP_k_t, DP_m2, DP_m3};
  for (int k = 0; k < 3; k++)
    if ((rc = dock_params_set_number(&probe, ids[k], ax[k]->lo, err)) != DOCK_OK ||
        (rc = dock_params_set_number(&probe, ids[k], ax[k]->hi, err)) != DOCK_OK)
      return rc;
  if ((rc = dock_params_set_number(&probe, DP_k_f, c->kfr.lo * c->kt.lo, err)) != DOCK_OK ||
      (rc = dock_params_set_number(&probe, DP_k_f, c->kfr.hi * c->kt.hi, err)) != DOCK_OK)
    return rc;
  long np = (long)c->kt.n * c->m2.n * c->m3.n, nc = np * c->kfr.n;
  f4_curve *cv = calloc((size_t)nc, sizeof *cv);
  f4_point *pts = calloc((size_t)np, sizeof *pts);
  unsigned char *dc = calloc((size_t)nc, 1), *dp = calloc((size_t)np, 1);
  if (!cv || !pts || !dc || !dp) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  dock_parallel par = par_of(c);
  double t0 = explore_now();
  progress_init(&g_prog, "fig4 k_f grid", c->quiet);
  rc = dock_parallel_for(nc, sizeof *cv, cv, dc, f4_curve_work, &f, &par, err);
  progress_end(&g_prog);
  long ndc = count_done(dc, nc);
  if (rc == DOCK_OK && ndc == nc && !g_stop) {
    f.curves = cv;
    progress_init(&g_prog, "fig4 refine", c->quiet);
    rc = dock_parallel_for(np, sizeof *pts, pts, dp, f4_point_work, &f, &par, err);
    progress_end(&g_prog);
  }
  double wall = explore_now() - t0;
  if (rc != DOCK_OK || c->rank != 0) goto out;
  long ndp = count_done(dp, np), runs = 0;
  sbuf b = {0}, bc = {0};
  sb_printf(&bc, "m2,m3,k_t,k_f_over_k_t,k_f,U_first_latch,U_below,at_floor\n");
  for (long i = 0; i < nc; i++) {
    if (!dc[i]) continue;
    long pidx = i / c->kfr.n;
    dock_params p;
    f4_point_params(&f, pidx, &p, err);
    double r = dock_range_value(&c->kfr, (int)(i % c->kfr.n));
    sb_printf(&bc, "%.17g,%.17g,%.17g,%.17g,%.17g", p.m2, p.m3, p.k_t, r, r * p.k_t);
    num(&bc, cv[i].found ? cv[i].U_first : NAN);
    num(&bc, cv[i].U_below);
    sb_printf(&bc, ",%d\n", cv[i].at_floor);
    if (!dp[pidx]) runs += cv[i].runs;
  }
  sb_printf(&b, "m2,m3,k_t,k_f,k_f_over_k_t,U_first_latch,U_below,U_eq28,U_eq28_anchored,U_over_eq28,at_kf_edge,at_U_floor\n");
  if (c->rank == 0 && ndp > 0)
    printf("%6s %6s %7s %9s %8s %12s %10s %10s %8s %s\n", "m2", "m3", "k_t", "k_f", "k_f/k_t", "U_first [m/s]", "eq28",
           "eq28_anch", "U/eq28", "note");
  for (long i = 0; i < np; i++) {
    if (!dp[i]) continue;
    f4_point *pt = &pts[i];
    runs += pt->runs;
    dock_params p;
    f4_point_params(&f, i, &p, err);
    sb_printf(&b, "%.17g,%.17g,%.17g", p.m2, p.m3, p.k_t);
    num(&b, pt->r_best * p.k_t);
    num(&b, pt->r_best);
    num(&b, pt->U_best);
    num(&b, pt->U_below);
    num(&b, pt->U_eq28);
    num(&b, pt->U_anch);
    num(&b, pt->U_best / pt->U_eq28);
    sb_printf(&b, ",%d,%d\n", pt->edge, pt->at_floor);
    printf("%6g %6g %7g %9.2f %8.4f %12.5f %10.5f %10.5f %8.4f %s%s%s\n", p.m2, p.m3, p.k_t, pt->r_best * p.k_t, pt->r_best,
           pt->U_best, pt->U_eq28, pt->U_anch, pt->U_best / pt->U_eq28, pt->found ? "" : "no first-impact latch in scan",
           pt->edge ? "k_f at grid edge " : "", pt->at_floor ? "U at scan floor" : "");
  }
  if ((rc = write_text(c->out, "fig4.csv", &b, err)) != DOCK_OK || (rc = write_text(c->out, "fig4_curves.csv", &bc, err)) != DOCK_OK)
    goto out_b;
  {
    cJSON *root = json_base(c, prm, ndp < np, ndp, np);
    json_range(root, "k_t", &c->kt);
    json_range(root, "m2", &c->m2);
    json_range(root, "m3", &c->m3);
    json_range(root, "k_f_over_k_t", &c->kfr);
    cJSON *sr = cJSON_AddObjectToObject(root, "velocity_search");
    cJSON_AddNumberToObject(sr, "scan_lo_times_eq28", c->ro.scan_lo);
    cJSON_AddNumberToObject(sr, "scan_hi_times_eq28", c->ro.scan_hi);
    cJSON_AddNumberToObject(sr, "scan_n", c->ro.n_scan);
    cJSON_AddNumberToObject(sr, "tol", c->ro.tol);
    cJSON_AddNumberToObject(sr, "golden_steps", c->golden);
    cJSON_AddNumberToObject(root, "simulations", (double)runs);
    /* The paper's point: k_t = 360, k_f = 513.3 with the scenario's masses. */
    dock_params pp = *prm;
    dock_refine_result rr;
    plant *pl = malloc(sizeof *pl);
    if (pl && dock_params_set_number(&pp, DP_k_t, 360, err) == DOCK_OK && dock_params_set_number(&pp, DP_k_f, 513.3, err) == DOCK_OK &&
        dock_refine_first_latch(&pp, &c->ro, pl, &rr, err) == DOCK_OK) {
      cJSON *po = cJSON_AddObjectToObject(root, "paper_point");
      cJSON_AddNumberToObject(po, "m2", pp.m2);
      cJSON_AddNumberToObject(po, "m3", pp.m3);
      cJSON_AddNumberToObject(po, "k_t", 360);
      cJSON_AddNumberToObject(po, "k_f", 513.3);
      if (rr.found) cJSON_AddNumberToObject(po, "U_first_latch", rr.U_first);
      else cJSON_AddNullToObject(po, "U_first_latch");
      cJSON_AddNumberToObject(po, "U_eq28", rr.U_req);
      printf("paper's point (m2 = %g, m3 = %g, k_t = 360, k_f = 513.3): lowest first-impact latch U = %.5f m/s (eq. 28: %.5f)\n",
             pp.m2, pp.m3, rr.U_first, rr.U_req);
    }
    free(pl);
    rc = write_json(c->out, "fig4", root, err);
    cJSON_Delete(root);
    if (rc != DOCK_OK) goto out_b;
  }
  {
    sbuf s = {0};
    sb_printf(&s, "%sset terminal @term size 1100,900\nset output 'fig4.png.tmp'\n"
                  "set multiplot layout 2,1 title 'Figure 4 by simulation search: k_f with the lowest first-impact latch velocity'\n"
                  "set key outside right\nset xlabel 'k_t [N/m]'\nset ylabel 'k_f / k_t'\nset yrange [0:*]\n"
                  "set title 'best k_f / k_t (grid %g..%g, %d values, then %d golden-section steps)'\nplot ",
              TERM_SETUP, c->kfr.lo, c->kfr.hi, c->kfr.n, c->golden);
    for (int i2 = 0; i2 < c->m2.n; i2++)
      for (int i3 = 0; i3 < c->m3.n; i3++) {
        double m2 = dock_range_value(&c->m2, i2), m3 = dock_range_value(&c->m3, i3);
        sb_printf(&s, "'fig4.csv' skip 1 using (($1==%.17g && $2==%.17g) ? $3 : NaN):5 with linespoints linewidth 2 "
                      "pointtype 7 title 'm_2 = %g, m_3 = %g', ",
                  m2, m3, m2, m3);
      }
    sb_printf(&s, "'fig4.csv' skip 1 using 3:($12 == 1 ? $5 : NaN) with points pointtype 6 pointsize 2.5 linecolor rgb 'black' "
                  "title 'U at scan floor', "
                  "'+' using (360):(513.3/360) every ::0::0 with points pointtype 3 pointsize 2.5 linecolor rgb 'black' "
                  "title \"paper: k_f = 513.3 at k_t = 360\"\n"
                  "set title 'lowest first-impact latch velocity found (solid) and eq. 28 as printed (dashed)'\n"
                  "set ylabel 'U [m/s]'\nset yrange [*:*]\nplot ");
    int lt = 1;
    for (int i2 = 0; i2 < c->m2.n; i2++)
      for (int i3 = 0; i3 < c->m3.n; i3++, lt++) {
        double m2 = dock_range_value(&c->m2, i2), m3 = dock_range_value(&c->m3, i3);
        sb_printf(&s, "%s'fig4.csv' skip 1 using (($1==%.17g && $2==%.17g) ? $3 : NaN):6 with linespoints linewidth 2 "
                      "pointtype 7 linecolor %d title 'm_2 = %g, m_3 = %g', "
                      "'fig4.csv' skip 1 using (($1==%.17g && $2==%.17g) ? $3 : NaN):8 with lines dashtype 2 linecolor %d notitle",
                  lt > 1 ? ", " : "", m2, m3, lt, m2, m3, m2, m3, lt);
      }
    sb_printf(&s, "\nunset multiplot\nunset output\n");
    rc = s.oom ? dock_fail(err, DOCK_ERR_IO, "out of memory") : explore_gnuplot(c->out, "fig4", s.s, err);
    sb_free(&s);
  }
  if (rc == DOCK_OK) {
    printf("fig4: %ld of %ld points, %ld simulations -> %s/fig4.{csv,png,json}, fig4_curves.csv\n", ndp, np, runs, c->out);
    fprintf(stderr, PROG ": fig4: %ld simulations in %.3f s (%.0f per second)\n", runs, wall, (double)runs / wall);
  }
  if (rc == DOCK_OK && (ndp < np)) rc = 1;
out_b:
  sb_free(&b);
  sb_free(&bc);
out:
  free(cv);
  free(pts);
  free(dc);
  free(dp);
  return rc;
}

static int run(int argc, char **argv)
{
  cli c;
  int rank = 0, nranks = 1;
  if (argc == 2 && strcmp(argv[1], "--version") == 0) {
    dock_version_print(PROG);
    return 0;
  }
  /* the options first: --help and bad input end before MPI exists (Open MPI keeps allocations to
   * the end of a process, which the sanitizer build's leak check would count) */
  int a = parse_args(argc, argv, &c);
  if (a != 0) return a < 0 ? 0 : a;
#ifdef DOCK_EXPLORE_MPI
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
#define FINISH(code) do { MPI_Finalize(); return (code); } while (0)
#else
#define FINISH(code) return (code)
#endif
  c.rank = rank;
  c.nranks = nranks;
  if (c.threads == 0) {
#ifdef DOCK_EXPLORE_MPI
    c.threads = 1;
#else
    c.threads = dock_explore_cores();
#endif
  }
  if (rank != 0) c.quiet = true;
  dock_params prm;
  dock_error err = {{0}};
  /* dock_cli reads argv[1..]: the study name is not a scenario flag, so it is skipped. */
  if (dock_cli_load_scenario(argc, argv, &prm, &err) != DOCK_OK) {
    if (rank == 0) fprintf(stderr, PROG ": %s\n", err.msg);
    FINISH(DOCK_EXIT_BAD_INPUT);
  }
  if (rank == 0 && explore_make_dir(c.out, &err) != DOCK_OK) {
    fprintf(stderr, PROG ": %s\n", err.msg);
#ifdef DOCK_EXPLORE_MPI
    MPI_Abort(MPI_COMM_WORLD, 1);
#endif
    return 1;
  }
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  int rc;
  if (strcmp(c.study, "fig6") == 0) rc = rank == 0 ? study_fig6(&c, &prm, &err) : DOCK_OK;
  else if (strcmp(c.study, "map") == 0) rc = study_map(&c, &prm, &err);
  else if (strcmp(c.study, "montecarlo") == 0) rc = study_montecarlo(&c, &prm, &err);
  else rc = study_fig4(&c, &prm, &err);
  fflush(stdout);
  int status = 0;
  if (rc == 1) {
    if (rank == 0) fprintf(stderr, PROG ": interrupted: the finished rows are written\n");
    status = EXIT_INTERRUPTED;
  } else if (rc == DOCK_ERR_BAD_PARAM) {
    if (rank == 0) fprintf(stderr, PROG ": %s\n", err.msg);
    status = DOCK_EXIT_BAD_INPUT;
  } else if (rc != DOCK_OK) {
    fprintf(stderr, PROG ": %s\n", err.msg);
    status = 1;
#ifdef DOCK_EXPLORE_MPI
    MPI_Abort(MPI_COMM_WORLD, 1);
#endif
  }
  FINISH(status);
}

/* getopt_long first (common/dock_cli.h): --opt=value is --opt value */
int main(int argc, char **argv)
{
  static const struct option own[] = {
      {"threads", required_argument, NULL, 0}, {"out", required_argument, NULL, 0},
      {"runs", required_argument, NULL, 0}, {"seed", required_argument, NULL, 0},
      {"disperse", required_argument, NULL, 0}, {"chaser-ratios", required_argument, NULL, 0},
      {"golden", required_argument, NULL, 0}, {"tol", required_argument, NULL, 0},
      {"scan", required_argument, NULL, 0}, {"x", required_argument, NULL, 0}, {"y", required_argument, NULL, 0},
      {"kt", required_argument, NULL, 0}, {"kf-ratio", required_argument, NULL, 0},
      {"ratio", required_argument, NULL, 0}, {"quiet", no_argument, NULL, 0}, {"rerun", required_argument, NULL, 0},
      {"keep-runs", required_argument, NULL, 0}, {NULL, 0, NULL, 0}};
  const struct option *const tables[] = {own, dock_cli_scenario_options, NULL};
  return dock_cli_main(PROG, argc, argv, tables, run);
}
