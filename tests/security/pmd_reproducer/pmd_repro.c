/*
 * pmd-repro: a minimal reproducer of Cyclone DDS 0.10.2 deleting a proxy participant on one
 * forged, unauthenticated DCPSParticipantMessage dispose (README.md beside this file).
 *
 *   pmd-repro FORGE_TOOL [--domain N] [--spdp-interval D] [--forge-after S] [--watch S]
 *
 * Two processes on loopback only (the Cyclone config is set here, whatever CYCLONEDDS_URI says):
 * the child creates participant R with a reader of topic "PmdRepro", the parent participant W
 * with a writer of it. Once they match, and --forge-after seconds later (default 5: past the
 * directed SPDP messages Cyclone sends a newly discovered peer, 1 s apart, 4 times), the parent
 * runs FORGE_TOOL (dock-forge-pmd) to send W, as R, the forged dispose of R:
 *   FORGE_TOOL --domain N --src <R's GUID prefix> --dst <W's GUID prefix>
 * and then prints W's publication-matched current_count and R's subscription-matched
 * current_count every time they change, for --watch seconds (default 12). On 0.10.2 W's count
 * drops to 0 at once (W deleted its proxy of R) and comes back with R's next SPDP announcement;
 * R never notices. Exit status: 0 reproduced (W lost R), 1 not reproduced or an error, 2 bad usage.
 */
#include <errno.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/select.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <dds/dds.h>
#include <dds/version.h>

#include "repro_type.h"

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void prefix_text(const dds_guid_t *g, char *buf, size_t len)
{
  snprintf(buf, len, "%02x%02x%02x%02x:%02x%02x%02x%02x:%02x%02x%02x%02x", g->v[0], g->v[1], g->v[2], g->v[3], g->v[4], g->v[5],
           g->v[6], g->v[7], g->v[8], g->v[9], g->v[10], g->v[11]);
}

static dds_entity_t make_topic(dds_entity_t pp) { return dds_create_topic(pp, &PmdRepro_Msg_desc, "PmdRepro", NULL, NULL); }

/* The child: participant R and its reader; reports its GUID prefix on @p out, then its
 * subscription-matched count on every change, until the parent closes @p in. */
static int reader_process(int domain, int out, int in)
{
  dds_entity_t pp = dds_create_participant(domain, NULL, NULL);
  if (pp < 0) {
    fprintf(stderr, "reader: cannot create the participant: %s\n", dds_strretcode(pp));
    return 1;
  }
  dds_qos_t *q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_entity_t rd = dds_create_reader(pp, make_topic(pp), q, NULL);
  dds_delete_qos(q);
  dds_guid_t g;
  char line[64];
  dds_get_guid(pp, &g);
  prefix_text(&g, line, sizeof line);
  strcat(line, "\n");
  if (rd < 0 || write(out, line, strlen(line)) != (ssize_t)strlen(line)) return 1;
  close(out);
  int last = -1;
  for (;;) {
    dds_subscription_matched_status_t m;
    if (dds_get_subscription_matched_status(rd, &m) == DDS_RETCODE_OK && (int)m.current_count != last) {
      last = (int)m.current_count;
      printf("reader R: subscription matched current_count=%d\n", last);
      fflush(stdout);
    }
    fd_set fds;
    FD_ZERO(&fds);
    FD_SET(in, &fds);
    struct timeval tv = {0, 10000};
    if (select(in + 1, &fds, NULL, NULL, &tv) > 0) break; /* EOF: the parent is done */
  }
  dds_delete(pp);
  return 0;
}

static int usage(void)
{
  fprintf(stderr, "usage: pmd-repro FORGE_TOOL [--domain N] [--spdp-interval D] [--forge-after S] [--watch S]\n");
  return 2;
}

static void set_loopback_config(const char *spdp)
{
  static char uri[1024];
  snprintf(uri, sizeof uri,
           "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces><AllowMulticast>false</AllowMulticast>"
           "</General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20"
           "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>%s%s%s</Discovery>",
           spdp ? "<SPDPInterval>" : "", spdp ? spdp : "", spdp ? "</SPDPInterval>" : "");
  setenv("CYCLONEDDS_URI", uri, 1);
}

/* W matched with R, within 10 s. @return 0, or -1 (printed). */
static int wait_match(dds_entity_t wr, dds_publication_matched_status_t *m, double forge_after)
{
  double t0 = now_s();
  while (now_s() - t0 < 10 && (dds_get_publication_matched_status(wr, m) != DDS_RETCODE_OK || m->current_count == 0))
    dds_sleepfor(DDS_MSECS(10));
  if (m->current_count == 0) {
    fprintf(stderr, "pmd-repro: W and R did not match within 10 s\n");
    return -1;
  }
  printf("pmd-repro: matched after %.3f s; forging in %g s\n", now_s() - t0, forge_after);
  return 0;
}

/* The forging tool, from R's GUID prefix to W's. @return 0 when it succeeded. */
static int run_forge(const char *forge, int domain, const char *r_prefix, const char *w_prefix)
{
  char dom[16];
  snprintf(dom, sizeof dom, "%d", domain);
  pid_t f = fork();
  if (f == 0) {
    execl(forge, forge, "--domain", dom, "--src", r_prefix, "--dst", w_prefix, (char *)NULL);
    _exit(127);
  }
  int fst = 0;
  if (f < 0 || waitpid(f, &fst, 0) != f || !WIFEXITED(fst) || WEXITSTATUS(fst) != 0) {
    fprintf(stderr, "pmd-repro: %s failed\n", forge);
    return -1;
  }
  return 0;
}

typedef struct repro_args {
  const char *forge, *spdp;
  int domain;
  double forge_after, watch; /* [s] */
} repro_args;

/* FORGE_TOOL [--domain N] [--spdp-interval D] [--forge-after S] [--watch S]. @return 0, or -1 bad usage. */
static int parse_args(int argc, char **argv, repro_args *a)
{
  *a = (repro_args){.domain = 47, .forge_after = 5.0, .watch = 12.0};
  if (argc < 2 || argv[1][0] == '-') return -1;
  a->forge = argv[1];
  for (int i = 2; i < argc; i++) {
    if (i + 1 >= argc) return -1;
    const char *f = argv[i], *v = argv[++i];
    if (strcmp(f, "--domain") == 0)
      a->domain = atoi(v);
    else if (strcmp(f, "--spdp-interval") == 0)
      a->spdp = v;
    else if (strcmp(f, "--forge-after") == 0)
      a->forge_after = atof(v);
    else if (strcmp(f, "--watch") == 0)
      a->watch = atof(v);
    else
      return -1;
  }
  bool ok = a->domain >= 0 && a->domain <= 232 && a->forge_after >= 0 && a->forge_after <= 60 && a->watch > 0 && a->watch <= 120;
  return ok ? 0 : -1;
}

/* W's matched count for @p watch seconds after the forgery at @p t_forge. @return 0 reproduced (W lost R), 1 not. */
static int watch_writer(dds_entity_t wr, int last, double t_forge, double watch)
{
  dds_publication_matched_status_t m = {0};
  double t_lost = -1, t_back = -1;
  printf("writer W: t=+0.000 s publication matched current_count=%d (before the forgery)\n", last);
  while (now_s() - t_forge < watch) {
    if (dds_get_publication_matched_status(wr, &m) == DDS_RETCODE_OK && (int)m.current_count != last) {
      last = (int)m.current_count;
      double t = now_s() - t_forge;
      printf("writer W: t=+%.3f s publication matched current_count=%d\n", t, last);
      fflush(stdout);
      if (last == 0 && t_lost < 0) t_lost = t;
      if (last > 0 && t_lost >= 0 && t_back < 0) t_back = t;
    }
    dds_sleepfor(DDS_MSECS(1));
  }
  if (t_lost < 0) {
    printf("pmd-repro: NOT reproduced: W kept R for %g s after the forgery\n", watch);
    return 1;
  }
  printf("pmd-repro: REPRODUCED: W deleted its proxy of R %.3f s after the forgery; ", t_lost);
  if (t_back >= 0)
    printf("R was rediscovered (next SPDP) %.3f s after the forgery\n", t_back);
  else
    printf("not rediscovered within %g s\n", watch);
  return 0;
}

int main(int argc, char **argv)
{
  repro_args a;
  if (parse_args(argc, argv, &a) != 0) return usage();
  const char *forge = a.forge, *spdp = a.spdp;
  int domain = a.domain;
  double forge_after = a.forge_after, watch = a.watch;
  if (access(forge, X_OK) != 0) {
    fprintf(stderr, "pmd-repro: %s: %s\n", forge, strerror(errno));
    return 2;
  }
  /* loopback only, unicast discovery: no packet leaves this host */
  set_loopback_config(spdp);
  printf("pmd-repro: Cyclone DDS %s, domain %d, loopback only, SPDPInterval %s\n", DDS_VERSION, domain, spdp ? spdp : "default");

  int to_parent[2], to_child[2];
  if (pipe(to_parent) != 0 || pipe(to_child) != 0) return 1;
  fflush(stdout);
  pid_t child = fork();
  if (child < 0) return 1;
  if (child == 0) {
    close(to_parent[0]);
    close(to_child[1]);
    _exit(reader_process(domain, to_parent[1], to_child[0]));
  }
  close(to_parent[1]);
  close(to_child[0]);
  int status = 1;
  char r_prefix[64] = "";
  FILE *pf = fdopen(to_parent[0], "r");
  if (pf == NULL || fgets(r_prefix, sizeof r_prefix, pf) == NULL) {
    fprintf(stderr, "pmd-repro: the reader process did not start\n");
    goto out;
  }
  r_prefix[strcspn(r_prefix, "\n")] = '\0';

  dds_entity_t pp = dds_create_participant(domain, NULL, NULL);
  if (pp < 0) {
    fprintf(stderr, "pmd-repro: cannot create the participant: %s\n", dds_strretcode(pp));
    goto out;
  }
  dds_guid_t g;
  char w_prefix[64];
  dds_get_guid(pp, &g);
  prefix_text(&g, w_prefix, sizeof w_prefix);
  printf("pmd-repro: participant W (writer) %s, participant R (reader, pid %d) %s\n", w_prefix, (int)child, r_prefix);
  fflush(stdout);
  dds_qos_t *q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_entity_t wr = dds_create_writer(pp, make_topic(pp), q, NULL);
  dds_delete_qos(q);

  dds_publication_matched_status_t m = {0};
  if (wait_match(wr, &m, forge_after) != 0) goto out_pp;
  fflush(stdout);
  dds_sleepfor((dds_duration_t)(forge_after * 1e9));

  double t_forge = now_s();
  if (run_forge(forge, domain, r_prefix, w_prefix) != 0) goto out_pp;
  status = watch_writer(wr, (int)m.current_count, t_forge, watch);
out_pp:
  fflush(stdout);
  close(to_child[1]); /* the child ends first: it reports nothing about W's own deletion */
  to_child[1] = -1;
  waitpid(child, NULL, 0);
  dds_delete(pp);
out:
  fflush(stdout);
  if (to_child[1] >= 0) {
    close(to_child[1]);
    waitpid(child, NULL, 0);
  }
  if (pf) fclose(pf);
  return status;
}
