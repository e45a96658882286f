/*
 * dock-qos-offender: a participant whose endpoints deliberately break the docking contract,
 * to prove that the components and dock-doctor report what does not match.
 *
 * usage: dock-qos-offender [--domain N] [--dds-config F] [--duration S]
 *                          { [--best-effort] [--volatile] [--deadline-ms N] [--partition P] [--type-of T2]
 *                            (--writer TOPIC | --reader TOPIC) }...
 * The modifiers apply to the next --writer/--reader only (table QoS otherwise). Writers write one
 * sample (docking_id 1, zeros). Exits 0 after S seconds (default 5), 1 on a DDS error.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_exit.h"
#include "dock_node.h"

#define NAME "dock-qos-offender"

static int topic_id(const char *name)
{
  for (int i = 0; i < DOCK_T_COUNT; i++)
    if (strcmp(dock_topic_info_of((dock_topic_id)i)->name, name) == 0) return i;
  fprintf(stderr, NAME ": unknown topic '%s'\n", name);
  return -1;
}

/* One sample with docking_id 1 and zeros (every docking type starts with docking_id), on the
 * command and sensor topics. */
static void write_one(dds_entity_t wr, const dds_topic_descriptor_t *td)
{
  static uint64_t sample[2048];
  memset(sample, 0, sizeof sample);
  const uint32_t one = 1;
  memcpy(sample, &one, sizeof one);
  if (td == dock_topic_info_of(DOCK_T_PROBE_SENSOR)->desc || td == dock_topic_info_of(DOCK_T_ACTUATOR_COMMAND)->desc ||
      td == dock_topic_info_of(DOCK_T_THRUST_COMMAND)->desc)
    (void)dds_write(wr, sample);
}

/* The flags: the modifiers and endpoints are taken in command-line order from the parse's record. */
typedef struct offender_opts {
  dock_node_opts node;
  double duration;   /* [s] --duration S */
  bool flag;         /* --best-effort, --volatile (their order is read from the record) */
  int deadline_ms;   /* [ms] --deadline-ms N (the next endpoint's) */
  const char *value; /* --partition, --type-of, --writer, --reader (idem) */
} offender_opts;

#define OFF(field) .offset = offsetof(offender_opts, field)
static const dock_opt offender_flag_opts[] = {
    {.name = "domain",
     .kind = DOCK_OPT_INT,
     .arg = "N",
     OFF(node.domain),
     .min = 0,
     .max = 232,
     .help = "DDS domain id (default 0)"},
    {.name = "dds-config", .kind = DOCK_OPT_FILE, .arg = "FILE", OFF(node.dds_config), .help = "Cyclone DDS XML config"},
    {.name = "docking-id",
     .kind = DOCK_OPT_UINT32,
     .arg = "N",
     OFF(node.docking_id),
     .min = 0,
     .max = 4294967295.0,
     .help = "the docking its endpoints' partition and samples name (default 1)"},
    {.name = "duration",
     .kind = DOCK_OPT_REAL,
     .arg = "S",
     OFF(duration),
     .min = 0,
     .max = 600,
     .help = "[s] stay S seconds (default 5)"},
    {.name = "best-effort",
     .kind = DOCK_OPT_FLAG,
     OFF(flag),
     .flags = DOCK_OPT_REPEAT,
     .help = "the next endpoint is BEST_EFFORT"},
    {.name = "volatile", .kind = DOCK_OPT_FLAG, OFF(flag), .flags = DOCK_OPT_REPEAT, .help = "the next endpoint is VOLATILE"},
    {.name = "deadline-ms",
     .kind = DOCK_OPT_INT,
     .arg = "N",
     OFF(deadline_ms),
     .min = 1,
     .max = 1e6,
     .flags = DOCK_OPT_REPEAT,
     .help = "[ms] the next endpoint's deadline"},
    {.name = "partition",
     .kind = DOCK_OPT_STRING,
     .arg = "P",
     OFF(value),
     .flags = DOCK_OPT_REPEAT,
     .help = "the next endpoint's own partition"},
    {.name = "type-of",
     .kind = DOCK_OPT_STRING,
     .arg = "T2",
     OFF(value),
     .flags = DOCK_OPT_REPEAT,
     .help = "the next endpoint has the type of topic T2"},
    {.name = "writer",
     .kind = DOCK_OPT_STRING,
     .arg = "TOPIC",
     OFF(value),
     .flags = DOCK_OPT_REPEAT,
     .help = "a writer of TOPIC"},
    {.name = "reader",
     .kind = DOCK_OPT_STRING,
     .arg = "TOPIC",
     OFF(value),
     .flags = DOCK_OPT_REPEAT,
     .help = "a reader of TOPIC"},
    {0}};

static const dock_opt_program offender_prog = {
    .name = NAME,
    .synopsis = "[--domain N] [--dds-config F] [--duration S] { [modifiers] (--writer TOPIC | --reader TOPIC) }...",
    .intro = "A participant whose endpoints break the docking contract; the modifiers apply to the next endpoint only.\n"};

int main(int argc, char **argv)
{
  static offender_opts oo;
  static dock_opt_result res; /* 6 kB */
  dock_node_opts_defaults(&oo.node);
  oo.duration = 5;
  const dock_opt_table tables[] = {{offender_flag_opts, &oo}, {dock_opt_standard, NULL}};
  int st = dock_opt_parse(&offender_prog, tables, 2, argc, argv, &res);
  if (st != DOCK_OPT_GO) return st;
  const dock_node_opts opt = oo.node;
  double duration = oo.duration;
  char desc[4200];
  if (dock_node_choose_config(NAME, &opt, desc, sizeof desc) != DOCK_OK) return DOCK_EXIT_FAILURE;
  dds_qos_t *pq = dds_create_qos();
  dds_qset_entity_name(pq, NAME);
  dds_qset_userdata(pq, NAME, strlen(NAME));
  dds_entity_t pp = dds_create_participant((dds_domainid_t)opt.domain, pq, NULL);
  dds_delete_qos(pq);
  if (pp < 0) {
    fprintf(stderr, NAME ": cannot create the participant with %s: %s\n", desc, dds_strretcode(pp));
    return DOCK_EXIT_FAILURE;
  }
  bool best_effort = false, is_volatile = false;
  int deadline_ms = -1, type_of = -1;
  const char *partition = NULL;
  for (int i = 0; i < res.n_given; i++) {
    const char *f = res.given[i].opt->name, *v = res.given[i].value;
    if (strcmp(f, "best-effort") == 0)
      best_effort = true;
    else if (strcmp(f, "volatile") == 0)
      is_volatile = true;
    else if (strcmp(f, "deadline-ms") == 0)
      deadline_ms = atoi(v);
    else if (strcmp(f, "partition") == 0)
      partition = v;
    else if (strcmp(f, "type-of") == 0) {
      if ((type_of = topic_id(v)) < 0) return DOCK_EXIT_BAD_INPUT;
    } else if (strcmp(f, "writer") == 0 || strcmp(f, "reader") == 0) {
      bool is_writer = f[0] == 'w';
      int id = topic_id(v);
      if (id < 0) return DOCK_EXIT_BAD_INPUT;
      const dock_topic_info *t = dock_topic_info_of((dock_topic_id)id);
      const dds_topic_descriptor_t *td = type_of >= 0 ? dock_topic_info_of((dock_topic_id)type_of)->desc : t->desc;
      dds_entity_t tp = dds_create_topic(pp, td, t->name, NULL, NULL);
      dds_qos_t *q = dock_qos_create((dock_topic_id)id, opt.docking_id);
      dds_qset_userdata(q, NAME, strlen(NAME));
      if (best_effort) dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
      if (is_volatile) dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      if (deadline_ms > 0) dds_qset_deadline(q, DDS_MSECS(deadline_ms));
      if (partition) {
        const char *ps[1] = {partition};
        dds_qset_partition(q, 1, ps);
      }
      dds_entity_t e = tp < 0 ? tp : is_writer ? dds_create_writer(pp, tp, q, NULL) : dds_create_reader(pp, tp, q, NULL);
      dds_delete_qos(q);
      if (e < 0) {
        fprintf(stderr, NAME ": cannot create the %s of %s: %s\n", is_writer ? "writer" : "reader", t->name, dds_strretcode(e));
        return DOCK_EXIT_FAILURE;
      }
      if (is_writer) write_one(e, td);
      fprintf(stderr, NAME ": %s of %s (type %s)%s%s%s%s\n", is_writer ? "writer" : "reader", t->name, td->m_typename,
              best_effort ? ", BEST_EFFORT" : "", is_volatile ? ", VOLATILE" : "", deadline_ms > 0 ? ", short deadline" : "",
              partition ? ", own partition" : "");
      best_effort = is_volatile = false;
      deadline_ms = type_of = -1;
      partition = NULL;
    }
  }
  dds_sleepfor((dds_duration_t)(duration * 1e9));
  dds_delete(pp);
  return DOCK_EXIT_OK;
}
