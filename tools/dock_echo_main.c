/*
 * dock-echo TOPIC...: the samples of the named topics as JSON lines, as they arrive (issue 12,
 * item 3): the topic, the source and reception times, the writer (its name and GUID), whether the
 * sample is data or an instance's end, and every IDL field (idl/dock_idl_json.h), for jq, a file
 * or a plotting tool. Read-only, as dock-console: the node framework's participant (the same
 * configuration rule, loopback-only by default), KEEP_ALL readers with the QoS table's QoS, no
 * writer at all; with --security-dir it takes the console's read-only identity (DIR/dock-console/,
 * deploy/security/grants.txt). Exit: 0 after --count samples or --duration, 1 a failure, 2 bad
 * input, 3 stopped by a signal.
 */
#include <pthread.h>
#include <signal.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_exit.h"
#include "dock_idl_json.h"
#include "dock_node.h"
#include "dock_node_flags.h"
#include "dock_opt.h"

#define NAME "dock-echo"
#define TAKE_BATCH 64

typedef struct echo_opts {
  dock_node_opts node;
  bool topic[DOCK_T_COUNT];
  long long count;   /* [-] --count N: stop after N samples (0: never) */
  double duration_s; /* [s] --duration S: stop after S seconds (0: never) */
  bool any_docking;  /* --any-docking: every docking's samples, not only --docking-id's */
} echo_opts;

static void topics_text(FILE *out)
{
  fprintf(out, "TOPIC is a topic of the QoS table (dock-qos-table): ");
  for (int t = 0; t < DOCK_T_COUNT; t++) fprintf(out, "%s%s", t ? ", " : "", dock_topic_info_of((dock_topic_id)t)->name);
  fprintf(out, ".\n");
}

static const dock_opt echo_flag_opts[] = {{.name = "count",
                                           .kind = DOCK_OPT_LLONG,
                                           .arg = "N",
                                           .offset = offsetof(echo_opts, count),
                                           .min = 1,
                                           .max = 1e18,
                                           .what = "a whole number of samples",
                                           .help = "stop after N samples (exit 0)"},
                                          {.name = "duration",
                                           .kind = DOCK_OPT_REAL,
                                           .arg = "S",
                                           .offset = offsetof(echo_opts, duration_s),
                                           .min = 0,
                                           .max = 1e7,
                                           .flags = DOCK_OPT_MIN_OPEN,
                                           .what = "seconds",
                                           .help = "[s] stop after S seconds (exit 0)"},
                                          {.name = "any-docking",
                                           .kind = DOCK_OPT_FLAG,
                                           .offset = offsetof(echo_opts, any_docking),
                                           .help = "every docking's samples (default: --docking-id's only)"},
                                          {0}};

static const dock_opt_program echo_prog = {
    .name = NAME,
    .synopsis = "[flags] TOPIC... | all",
    .intro = "Prints the samples of the named topics as JSON lines as they arrive (read-only; writes nothing on DDS).\n",
    .intro_fn = topics_text,
    .epilog = "With --security-dir DIR the console's read-only identity is used: DIR/dock-console/cyclonedds.xml.\n"
              "Each line: {\"topic\", \"src_ns\" (the writer's stamp, CLOCK_REALTIME), \"rx_ns\" (taken here,\n"
              "CLOCK_REALTIME), \"writer\", \"writer_guid\", \"valid\" (false: an instance's end, \"state\" says which),\n"
              "\"state\", \"sample\" (every IDL field)}.\n",
    .max_args = -1};

static int topic_named(const char *s)
{
  for (int t = 0; t < DOCK_T_COUNT; t++)
    if (strcmp(dock_topic_info_of((dock_topic_id)t)->name, s) == 0) return t;
  return -1;
}

/* @return DOCK_OPT_GO to go on, else the exit status */
static int parse(int argc, char **argv, echo_opts *o)
{
  static dock_opt_result res; /* 6 kB */
  const dock_opt_table tables[] = {{echo_flag_opts, o}, {dock_node_flag_opts, &o->node}, {dock_opt_standard, NULL}};
  int st = dock_opt_parse(&echo_prog, tables, 3, argc, argv, &res);
  if (st != DOCK_OPT_GO) return st;
  for (int i = 0; i < res.n_args; i++) {
    const char *f = res.args[i];
    int t = strcmp(f, "all") == 0 ? DOCK_T_COUNT : topic_named(f);
    if (t < 0) {
      fprintf(stderr, NAME ": '%s' is no topic of the QoS table (see --help or dock-qos-table)\n", f);
      return DOCK_EXIT_BAD_INPUT;
    }
    for (int k = 0; k < DOCK_T_COUNT; k++)
      if (k == t || t == DOCK_T_COUNT) o->topic[k] = true;
  }
  if (res.n_args == 0) {
    fprintf(stderr, NAME ": name at least one topic, or all (see --help)\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  return DOCK_OPT_GO;
}

static const char *state_name(const dds_sample_info_t *si)
{
  switch (si->instance_state) {
    case DDS_IST_ALIVE: return "alive";
    case DDS_IST_NOT_ALIVE_DISPOSED: return "disposed";
    default: return "no_writers";
  }
}

/* The writers seen, by instance handle: a sample taken after its writer left (the plant's last
 * ones, the instances' ends) still names it. */
#define MAX_WRITERS 64
typedef struct writer_ids {
  dds_instance_handle_t handle[MAX_WRITERS];
  char name[MAX_WRITERS][96], guid[MAX_WRITERS][33];
  int n;
} writer_ids;

static int writer_of(writer_ids *w, dds_entity_t rd, dds_instance_handle_t wr)
{
  for (int i = 0; i < w->n; i++)
    if (w->handle[i] == wr) return i;
  dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(rd, wr);
  if (ep == NULL) return -1; /* gone before we learnt who it was */
  int slot = w->n < MAX_WRITERS ? w->n++ : (int)(wr % MAX_WRITERS);
  w->handle[slot] = wr;
  for (int i = 0; i < 16; i++) snprintf(w->guid[slot] + 2 * i, 3, "%02x", ep->key.v[i]);
  dds_builtintopic_free_endpoint(ep);
  dock_node_writer_name(rd, wr, w->name[slot], sizeof w->name[slot]);
  return slot;
}

/* One JSON line. @return 0, or -1 if stdout cannot take it (a closed pipe, a full disk). */
static int print_sample(writer_ids *w, dds_entity_t rd, int t, const void *sample, const dds_sample_info_t *si, dds_time_t rx_ns)
{
  const dock_topic_info *q = dock_topic_info_of((dock_topic_id)t);
  const dock_idl_struct *st = dock_idl_struct_of(q->type_name);
  int k = writer_of(w, rd, si->publication_handle);
  const char *who = k >= 0 ? w->name[k] : "a writer no longer matched", *guid = k >= 0 ? w->guid[k] : "unknown";
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "topic", q->name);
  cJSON_AddItemToObject(o, "src_ns", dock_json_int64((long long)si->source_timestamp));
  cJSON_AddItemToObject(o, "rx_ns", dock_json_int64((long long)rx_ns));
  cJSON_AddStringToObject(o, "writer", who);
  cJSON_AddStringToObject(o, "writer_guid", guid);
  cJSON_AddBoolToObject(o, "valid", si->valid_data);
  cJSON_AddStringToObject(o, "state", state_name(si));
  if (si->valid_data && st != NULL) {
    cJSON_AddItemToObject(o, "sample", dock_idl_to_json(st, sample));
  } else { /* an instance's end carries its key only */
    uint32_t id;
    memcpy(&id, sample, sizeof id);
    cJSON *key = cJSON_AddObjectToObject(o, "sample");
    cJSON_AddItemToObject(key, "docking_id", dock_json_int64((long long)id));
  }
  char *line = cJSON_PrintUnformatted(o);
  cJSON_Delete(o);
  if (line == NULL) return -1;
  int rc = puts(line) < 0 ? -1 : 0; /* flushed after each take: a line a write(2) was the slow part */
  free(line);
  return rc;
}

typedef struct echo_run {
  dock_node n;
  dds_entity_t rd[DOCK_T_COUNT];
  writer_ids writers;
  long long printed;
} echo_run;

/* Take what topic @p t holds. @return the samples taken (TAKE_BATCH: more may wait), -1 output failed */
static int take_batch(echo_run *e, const echo_opts *o, int t)
{
  void *ptrs[TAKE_BATCH] = {NULL};
  dds_sample_info_t si[TAKE_BATCH];
  int got = dds_take(e->rd[t], ptrs, si, TAKE_BATCH, TAKE_BATCH);
  dds_time_t rx = dds_time();
  int rc = got;
  for (int i = 0; i < got && rc >= 0; i++) {
    uint32_t id;
    memcpy(&id, ptrs[i], sizeof id); /* every type starts with its key docking_id */
    if (!o->any_docking && !dock_node_mine(&e->n, id)) continue;
    if (o->count > 0 && e->printed >= o->count) break;
    if (print_sample(&e->writers, e->rd[t], t, ptrs[i], &si[i], rx) != 0) rc = -1;
    e->printed++;
  }
  if (got > 0) dds_return_loan(e->rd[t], ptrs, got);
  if (got > 0 && fflush(stdout) != 0) rc = -1;
  return rc;
}

static int echo(const echo_opts *o, const sigset_t *stop)
{
  static echo_run e;
  char desc[4200];
  if (dock_node_open(&e.n, NAME, (Docking_ComponentId)0, &o->node, desc, sizeof desc) != DOCK_OK) return DOCK_EXIT_FAILURE;
  dock_node_log(&e.n, "domain %d, %s, read-only", o->node.domain, desc);
  int st = -1;
  for (int t = 0; t < DOCK_T_COUNT && st < 0; t++)
    if (o->topic[t] && (e.rd[t] = dock_node_reader_keep_all(&e.n, (dock_topic_id)t)) < 0) st = DOCK_EXIT_FAILURE;
  const dds_time_t end = o->duration_s > 0 ? dds_time() + (dds_duration_t)(o->duration_s * 1e9) : DDS_NEVER;
  const struct timespec zero = {0, 0};
  while (st < 0) {
    if (sigtimedwait(stop, NULL, &zero) > 0)
      st = DOCK_EXIT_STOPPED;
    else if (dds_time() >= end || (o->count > 0 && e.printed >= o->count))
      st = DOCK_EXIT_OK;
    if (st >= 0) break;
    (void)dds_waitset_wait(e.n.waitset, NULL, 0, DDS_MSECS(100));
    for (int t = 0; t < DOCK_T_COUNT && st < 0; t++) {
      int got = 0;
      while (o->topic[t] && (got = take_batch(&e, o, t)) == TAKE_BATCH) continue;
      if (o->topic[t] && got < 0) {
        fprintf(stderr, NAME ": cannot write to stdout: stopped after %lld samples\n", e.printed);
        st = DOCK_EXIT_FAILURE;
      }
    }
  }
  dock_node_fini(&e.n);
  return st;
}

int main(int argc, char **argv)
{
  static echo_opts o;
  dock_node_opts_defaults(&o.node);
  o.node.security_role = "dock-console"; /* the read-only identity of deploy/security/grants.txt */
  int st = parse(argc, argv, &o);
  if (st != DOCK_OPT_GO) return st;
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, NULL); /* before DDS's threads, which inherit it */
  return echo(&o, &stop);
}
