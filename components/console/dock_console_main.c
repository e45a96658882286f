/*
 * dock-console: the live mission console (issue 13). Reads every topic of the docking read-only
 * and serves Open MCT with the project's plugin, the telemetry dictionary (from the IDL and the QoS
 * table), history from a bounded ring of the run, and the samples live (server-sent events); with
 * --recording DIR it serves a finished run's recording.h5 instead. It writes nothing on DDS.
 * docs/console.md. Exit: 0 never (it serves until stopped), 1 a failure, 2 bad input, 3 stopped.
 */
#include <arpa/inet.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "console_dds.h"
#include "console_h5.h"
#include "console_http.h"
#include "dock_node_flags.h"
#include "dock_paths.h"
#include "dock_version.h"

#define NAME "dock-console"

typedef struct console_opts {
  dock_node_opts node;
  const char *listen;    /* --listen ADDR:PORT */
  const char *recording; /* --recording DIR: serve it, join no domain */
  double ring_mb;        /* [MiB] --ring-mb: each topic's ring */
} console_opts;

#define CON(field) .offset = offsetof(console_opts, field)
static const dock_opt console_flag_opts[] = {
    {.name = "listen",
     .kind = DOCK_OPT_STRING,
     .arg = "ADDR:PORT",
     CON(listen),
     .help = "HTTP address, a numeric IPv4 one (default 127.0.0.1:8090: this host only)"},
    {.name = "recording",
     .kind = DOCK_OPT_STRING,
     .arg = "DIR",
     CON(recording),
     .help = "serve the finished run in DIR/recording.h5 instead of a live domain"},
    {.name = "ring-mb",
     .kind = DOCK_OPT_REAL,
     .arg = "N",
     CON(ring_mb),
     .min = 0.01,
     .max = 4096,
     .what = "MiB",
     .help = "[MiB] history kept per topic of the live run (default 8, the newest kept)"},
    {0}};

static const dock_opt_program console_prog = {
    .name = NAME,
    .synopsis = "[--listen ADDR:PORT] [--recording DIR] [--ring-mb N] [common flags]",
    .intro = "Serves the live mission console (Open MCT) of a docking: joins the domain read-only, reads every topic.\n"};

/* The web files: DATA/console/ (index.html, the plugin, Open MCT's bundle fetched by npm ci). */
static int find_web_root(char *root, size_t len)
{
  char tried[2 * PATH_MAX + 64];
  if (dock_find_data("console/index.html", root, len, tried, sizeof tried) != 0) {
    fprintf(stderr, NAME ": cannot find console/index.html (looked in %s)\n", tried);
    return -1;
  }
  *strrchr(root, '/') = '\0';
  char omct[PATH_MAX + 32];
  snprintf(omct, sizeof omct, "%s/openmct/openmct.js", root);
  if (access(omct, R_OK) != 0) {
    fprintf(stderr, NAME ": %s is missing: run scripts/install-deps.sh (npm ci fetches Open MCT) and build again\n", omct);
    return -1;
  }
  return 0;
}

static int fill_store(const console_opts *o, const console_dict *d, console_store *s, dock_error *err)
{
  if (o->recording == NULL) return console_store_init(s, d, (size_t)(o->ring_mb * 1048576.0), NULL);
  int64_t rows[CONSOLE_N_TOPICS];
  if (console_h5_count(o->recording, rows, err) != DOCK_OK) return DOCK_ERR_IO;
  /* a finished run is served whole: its rings are as long as its tables */
  if (console_store_init(s, d, 1, rows) != DOCK_OK) return dock_fail(err, DOCK_ERR_IO, "out of memory for the recording");
  return console_h5_load(o->recording, d, s, err);
}

/* Serve until SIGINT or SIGTERM (blocked in every thread, taken here: no asynchronous handler). */
static int serve(const console_opts *o, console_dds *dds, sigset_t *stop)
{
  const struct timespec zero = {0, 0}, nap = {0, 100000000L};
  for (;;) {
    int sig = sigtimedwait(stop, NULL, &zero);
    if (sig > 0) {
      fprintf(stderr, NAME ": stopped by signal %d\n", sig);
      return DOCK_EXIT_STOPPED;
    }
    if (o->recording == NULL)
      console_dds_poll(dds, DDS_MSECS(100));
    else
      nanosleep(&nap, NULL);
  }
}

int main(int argc, char **argv)
{
  static console_opts o;
  o.listen = "127.0.0.1:8090";
  o.ring_mb = CONSOLE_RING_BYTES_DEFAULT / 1048576.0;
  int st = dock_node_parse_flags(&console_prog, console_flag_opts, &o, argc, argv, &o.node, NULL);
  if (st >= 0) return st;
  static console_http h;
  dock_error err = {{0}};
  struct sockaddr_in sa;
  if (console_parse_listen(o.listen, &sa, &err) != DOCK_OK) {
    fprintf(stderr, NAME ": %s\n", err.msg);
    return DOCK_EXIT_BAD_INPUT;
  }
  if (find_web_root(h.web_root, sizeof h.web_root) != 0) return DOCK_EXIT_FAILURE;
  static console_dict d;
  static console_store s;
  if (console_dict_build(&d, o.node.docking_id, &err) != DOCK_OK || fill_store(&o, &d, &s, &err) != DOCK_OK) {
    fprintf(stderr, NAME ": %s\n", err.msg);
    return o.recording != NULL ? DOCK_EXIT_BAD_INPUT : DOCK_EXIT_FAILURE;
  }
  snprintf(h.source, sizeof h.source, "%s%s", o.recording ? "recording " : "live", o.recording ? o.recording : "");
  h.dict = &d;
  h.store = &s;
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, NULL); /* before any thread: DDS's and the server's inherit it */
  static console_dds dds;
  if (o.recording == NULL && console_dds_init(&dds, &o.node, &s) != DOCK_OK) return DOCK_EXIT_FAILURE;
  if (console_http_start(&h, &sa, &err) != DOCK_OK) {
    fprintf(stderr, NAME ": %s\n", err.msg);
    if (o.recording == NULL) console_dds_fini(&dds);
    return DOCK_EXIT_FAILURE;
  }
  char a[INET_ADDRSTRLEN];
  inet_ntop(AF_INET, &sa.sin_addr, a, sizeof a);
  if ((ntohl(sa.sin_addr.s_addr) >> 24) != 127)
    fprintf(stderr, NAME ": warning: listening on %s, not loopback: other hosts can read this console\n", a);
  printf(NAME ": serving http://%s:%u/ (%s, docking %u)\n", a, (unsigned)ntohs(sa.sin_port), h.source,
         (unsigned)o.node.docking_id);
  fflush(stdout);
  st = serve(&o, &dds, &stop);
  console_http_stop(&h);
  if (o.recording == NULL) console_dds_fini(&dds);
  console_store_free(&s);
  console_dict_free(&d);
  return st;
}
