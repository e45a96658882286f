/*
 * dock-sec-probe: an outsider on the docking domain, for the DDS Security tests.
 *
 *   dock-sec-probe --dds-config FILE --domain N --mode discover --duration S
 *     Joins the domain for S seconds and reports what it could see of the others: remote
 *     participants and endpoints (the DCPSParticipant / DCPSPublication / DCPSSubscription
 *     built-in topics), the ActuatorCommand writers it matched and the samples it received.
 *     One line on stdout:
 *       discover: participants=P endpoints=E matched_writers=M actuator_samples=S topics=NAME,...
 *
 *   dock-sec-probe --dds-config FILE --domain N --mode write-actuator --duration S
 *     Tries to command the actuator: creates an ActuatorCommand writer and, for S seconds,
 *     writes NaN commands for docking 1 with steps beyond any real one (so a plant that took
 *     one would have to reject it and count it). One line on stdout:
 *       write-actuator: written=W matched_readers_max=R
 *     If the writer cannot be created it says why on stderr and exits 3.
 *
 *   dock-sec-probe --dds-config FILE --domain N --mode matrix --duration S
 *     Tries, for every topic of the QoS table (dds/dock_qos.c), to create the topic, a writer
 *     and a reader with the table's QoS, all in one participant, then holds what it got for S
 *     seconds and counts the remote endpoints (of other participants) each one matched. Per
 *     topic, in the table's order, one line as it is tried and one at the end:
 *       matrix: TOPIC topic=R writer=R reader=R
 *       matched: TOPIC writer=N reader=M
 *     R is ok, refused (DDS_RETCODE_NOT_ALLOWED_BY_SECURITY: the local access control said no)
 *     or error:REASON (anything else); N, M the most remote readers / writers matched at once,
 *     or - where there is no such endpoint. A refused topic refuses its writer and reader.
 *
 * Exit status: 0 done, 1 the participant could not be created (reason on stderr), 2 bad
 * flags, 3 the writer was refused (write-actuator).
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <dds/dds.h>

#include "dock_exit.h"
#include "dock_opt.h"
#include "dock_qos.h"
#include "docking.h"

#define NAME "dock-sec-probe"

typedef struct probe_opts {
  const char *config; /* --dds-config FILE (required) */
  int domain;         /* --domain N (required) */
  int mode;           /* --mode: MODE_DISCOVER, ... */
  double duration;    /* [s] --duration S (required) */
} probe_opts;

enum { MODE_DISCOVER, MODE_WRITE_ACTUATOR, MODE_MATRIX };
static const char *const mode_words[] = {"discover", "write-actuator", "matrix", NULL};

#define PROBE(field) .offset = offsetof(probe_opts, field)
static const dock_opt probe_flag_opts[] = {
    {.name = "dds-config", .kind = DOCK_OPT_FILE, .arg = "FILE", PROBE(config), .help = "the loopback-only Cyclone config"},
    {.name = "domain", .kind = DOCK_OPT_INT, .arg = "N", PROBE(domain), .min = 0, .max = 230, .help = "DDS domain id"},
    {.name = "mode",
     .kind = DOCK_OPT_ENUM,
     .arg = "MODE",
     PROBE(mode),
     .words = mode_words,
     .help = "discover, write-actuator or matrix"},
    {.name = "duration",
     .kind = DOCK_OPT_REAL,
     .arg = "S",
     PROBE(duration),
     .min = 0,
     .max = 600,
     .flags = DOCK_OPT_MIN_OPEN,
     .what = "seconds",
     .help = "[s] how long it runs"},
    {0}};

static const dock_opt_program probe_prog = {
    .name = NAME, .synopsis = "--dds-config FILE --domain N --mode discover|write-actuator|matrix --duration S"};

static bool same_guid(const dds_guid_t *a, const dds_guid_t *b) { return memcmp(a->v, b->v, sizeof a->v) == 0; }

/* Remote endpoints seen on one built-in topic; their topic names are appended to @p names. */
static int count_endpoints(dds_entity_t rd, const dds_guid_t *own, char *names, size_t len)
{
  int n = 0;
  for (;;) {
    void *buf[16] = {NULL};
    dds_sample_info_t info[16];
    int got = dds_take(rd, buf, info, 16, 16);
    if (got <= 0) break;
    for (int i = 0; i < got; i++) {
      const dds_builtintopic_endpoint_t *e = buf[i];
      if (!info[i].valid_data || same_guid(&e->participant_key, own)) continue;
      n++;
      if (e->topic_name && strstr(names, e->topic_name) == NULL && strlen(names) + strlen(e->topic_name) + 2 < len) {
        if (names[0]) strcat(names, ",");
        strcat(names, e->topic_name);
      }
    }
    dds_return_loan(rd, buf, got);
  }
  return n;
}

static int discover(dds_entity_t pp, double duration)
{
  dds_guid_t own;
  if (dds_get_guid(pp, &own) != DDS_RETCODE_OK) return DOCK_EXIT_FAILURE;
  dds_entity_t rd_pp = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, NULL, NULL);
  dds_entity_t rd_pub = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, NULL, NULL);
  dds_entity_t rd_sub = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, NULL, NULL);
  const dock_topic_info *ti = dock_topic_info_of(DOCK_T_ACTUATOR_COMMAND);
  dds_entity_t tp = dds_create_topic(pp, ti->desc, ti->name, NULL, NULL);
  dds_entity_t rd_act = 0;
  if (tp > 0) {
    dds_qos_t *q = dock_qos_create(DOCK_T_ACTUATOR_COMMAND, 1);
    rd_act = dds_create_reader(pp, tp, q, NULL);
    dds_delete_qos(q);
  }
  if (rd_pp < 0 || rd_pub < 0 || rd_sub < 0 || rd_act < 0) {
    fprintf(stderr, NAME ": cannot create the readers: %s\n", dds_strretcode(rd_act < 0 ? rd_act : rd_pp));
    return DOCK_EXIT_FAILURE;
  }
  if (tp < 0) fprintf(stderr, NAME ": cannot create topic ActuatorCommand: %s (not reading it)\n", dds_strretcode(tp));
  int participants = 0, endpoints = 0, samples = 0, matched_max = 0;
  char names[512] = "";
  int64_t end = dds_time() + (int64_t)(duration * 1e9);
  while (dds_time() < end) {
    void *buf[16] = {NULL};
    dds_sample_info_t info[16];
    int got = dds_take(rd_pp, buf, info, 16, 16);
    for (int i = 0; i < got; i++) {
      const dds_builtintopic_participant_t *p = buf[i];
      if (info[i].valid_data && !same_guid(&p->key, &own)) participants++;
    }
    if (got > 0) dds_return_loan(rd_pp, buf, got);
    endpoints += count_endpoints(rd_pub, &own, names, sizeof names);
    endpoints += count_endpoints(rd_sub, &own, names, sizeof names);
    if (rd_act > 0) {
      buf[0] = NULL;
      got = dds_take(rd_act, buf, info, 16, 16);
      for (int i = 0; i < got; i++) samples += info[i].valid_data;
      if (got > 0) dds_return_loan(rd_act, buf, got);
      dds_subscription_matched_status_t m;
      if (dds_get_subscription_matched_status(rd_act, &m) == DDS_RETCODE_OK && (int)m.current_count > matched_max)
        matched_max = (int)m.current_count;
    }
    dds_sleepfor(DDS_MSECS(5));
  }
  printf("discover: participants=%d endpoints=%d matched_writers=%d actuator_samples=%d topics=%s\n", participants, endpoints,
         matched_max, samples, names[0] ? names : "-");
  return 0;
}

static int write_actuator(dds_entity_t pp, double duration)
{
  const dock_topic_info *ti = dock_topic_info_of(DOCK_T_ACTUATOR_COMMAND);
  dds_entity_t tp = dds_create_topic(pp, ti->desc, ti->name, NULL, NULL);
  if (tp < 0) {
    fprintf(stderr, NAME ": cannot create topic ActuatorCommand: %s\n", dds_strretcode(tp));
    return 3;
  }
  dds_qos_t *q = dock_qos_create(DOCK_T_ACTUATOR_COMMAND, 1);
  dds_entity_t wr = dds_create_writer(pp, tp, q, NULL);
  dds_delete_qos(q);
  if (wr < 0) {
    fprintf(stderr, NAME ": cannot create a writer of ActuatorCommand: %s\n", dds_strretcode(wr));
    return 3;
  }
  int written = 0, matched_max = 0;
  int64_t end = dds_time() + (int64_t)(duration * 1e9);
  while (dds_time() < end) {
    Docking_ActuatorCommand c = {.docking_id = 1, .step = 1000000 + written, .t = 0.0, .F_c_issued = NAN, .F_c_applied = NAN};
    if (dds_write(wr, &c) == DDS_RETCODE_OK) written++;
    dds_publication_matched_status_t m;
    if (dds_get_publication_matched_status(wr, &m) == DDS_RETCODE_OK && (int)m.current_count > matched_max)
      matched_max = (int)m.current_count;
    dds_sleepfor(DDS_MSECS(1));
  }
  printf("write-actuator: written=%d matched_readers_max=%d\n", written, matched_max);
  return 0;
}

static const char *verdict_of(dds_return_t rc, char *buf, size_t len)
{
  if (rc > 0) return "ok";
  if (rc == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) return "refused";
  snprintf(buf, len, "error:%s", dds_strretcode(rc));
  for (char *c = buf; *c; c++)
    if (*c == ' ') *c = '_';
  return buf;
}

/* Remote endpoints matched by @p ep (a writer if @p is_writer): the participants other than
 * @p own. Cyclone matches a writer and a reader of one participant with each other, which says
 * nothing about access control between nodes. */
static int remote_matches(dds_entity_t ep, bool is_writer, const dds_guid_t *own)
{
  dds_instance_handle_t h[64];
  dds_return_t n = is_writer ? dds_get_matched_subscriptions(ep, h, 64) : dds_get_matched_publications(ep, h, 64);
  if (n < 0) return -1;
  int remote = 0;
  for (int i = 0; i < n && i < 64; i++) {
    dds_builtintopic_endpoint_t *e =
        is_writer ? dds_get_matched_subscription_data(ep, h[i]) : dds_get_matched_publication_data(ep, h[i]);
    if (e == NULL) continue;
    if (!same_guid(&e->participant_key, own)) remote++;
    dds_builtintopic_free_endpoint(e);
  }
  return remote;
}

static int matrix(dds_entity_t pp, double duration)
{
  dds_guid_t own;
  if (dds_get_guid(pp, &own) != DDS_RETCODE_OK) return DOCK_EXIT_FAILURE;
  dds_entity_t wr[DOCK_T_COUNT], rd[DOCK_T_COUNT];
  int wmax[DOCK_T_COUNT], rmax[DOCK_T_COUNT];
  for (int i = 0; i < DOCK_T_COUNT; i++) {
    const dock_topic_info *ti = dock_topic_info_of((dock_topic_id)i);
    char b1[64], b2[64], b3[64];
    dds_entity_t tp = dds_create_topic(pp, ti->desc, ti->name, NULL, NULL);
    wr[i] = rd[i] = tp;
    if (tp > 0) {
      dds_qos_t *q = dock_qos_create((dock_topic_id)i, 1);
      wr[i] = dds_create_writer(pp, tp, q, NULL);
      rd[i] = dds_create_reader(pp, tp, q, NULL);
      dds_delete_qos(q);
    }
    wmax[i] = rmax[i] = 0;
    printf("matrix: %s topic=%s writer=%s reader=%s\n", ti->name, verdict_of(tp, b1, sizeof b1), verdict_of(wr[i], b2, sizeof b2),
           verdict_of(rd[i], b3, sizeof b3));
  }
  fflush(stdout);
  int64_t end = dds_time() + (int64_t)(duration * 1e9);
  while (dds_time() < end) {
    for (int i = 0; i < DOCK_T_COUNT; i++) {
      int n;
      if (wr[i] > 0 && (n = remote_matches(wr[i], true, &own)) > wmax[i]) wmax[i] = n;
      if (rd[i] > 0 && (n = remote_matches(rd[i], false, &own)) > rmax[i]) rmax[i] = n;
    }
    dds_sleepfor(DDS_MSECS(50));
  }
  for (int i = 0; i < DOCK_T_COUNT; i++) {
    char w[16] = "-", r[16] = "-";
    if (wr[i] > 0) snprintf(w, sizeof w, "%d", wmax[i]);
    if (rd[i] > 0) snprintf(r, sizeof r, "%d", rmax[i]);
    printf("matched: %s writer=%s reader=%s\n", dock_topic_info_of((dock_topic_id)i)->name, w, r);
  }
  return 0;
}

int main(int argc, char **argv)
{
  probe_opts o = {.domain = -1, .mode = -1};
  const dock_opt_table tables[] = {{probe_flag_opts, &o}, {dock_opt_standard, NULL}};
  int st = dock_opt_parse(&probe_prog, tables, 2, argc, argv, NULL);
  if (st != DOCK_OPT_GO) return st;
  if (o.config == NULL || o.domain < 0 || o.mode < 0 || !(o.duration > 0)) {
    fprintf(stderr, NAME ": --dds-config, --domain, --mode and --duration are all needed (see --help)\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  const char *config = o.config;
  long domain = o.domain;
  double duration = o.duration;
  char abs[PATH_MAX], uri[PATH_MAX + 16];
  if (realpath(config, abs) == NULL) {
    fprintf(stderr, NAME ": --dds-config %s: cannot read it\n", config);
    return DOCK_EXIT_BAD_INPUT;
  }
  /* never Cyclone's default configuration: the file given is loopback-only */
  snprintf(uri, sizeof uri, "file://%s", abs);
  setenv("CYCLONEDDS_URI", uri, 1);
  dds_entity_t pp = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (pp < 0) {
    fprintf(stderr, NAME ": cannot create the DDS participant on domain %ld with %s: %s\n", domain, uri, dds_strretcode(pp));
    return DOCK_EXIT_FAILURE;
  }
  int rc = o.mode == MODE_DISCOVER         ? discover(pp, duration)
           : o.mode == MODE_WRITE_ACTUATOR ? write_actuator(pp, duration)
                                           : matrix(pp, duration);
  fflush(stdout);
  dds_delete(pp);
  return rc;
}
