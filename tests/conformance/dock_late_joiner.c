/*
 * dock-late-joiner: joins a running docking stack late and checks durability and history as
 * the one QoS table documents them: a reader of a TRANSIENT_LOCAL topic gets, per instance,
 * (KEEP_LAST d) at most d samples written before it existed, and at least one if the topic is
 * not written any more (the scenario, the plan, the health of each component); a reader of a
 * VOLATILE topic gets nothing written before it existed. "Before" is the sample's source
 * timestamp against the reader's creation time (one clock: same machine).
 *
 * usage: dock-late-joiner [--domain N] [--dds-config F] [--listen S] [--optional TOPIC]...
 * Every topic the table lists must have a writer and, if TRANSIENT_LOCAL, have delivered
 * something, except the --optional ones (ThrustCommand in a coast approach, FaultReport
 * without a fault).
 * Exit 0 when every topic behaves as documented, 1 otherwise (one line per violation).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_exit.h"
#include "dock_node.h"

#define NAME "dock-late-joiner"
#define MAX_INST 16

typedef struct topic_count {
  dds_entity_t rd;
  dds_instance_handle_t inst[MAX_INST];
  int historical[MAX_INST];
  int n_inst;
  long live;
} topic_count;

static int instance_slot(topic_count *c, dds_instance_handle_t ih)
{
  for (int i = 0; i < c->n_inst; i++)
    if (c->inst[i] == ih) return i;
  if (c->n_inst == MAX_INST) return MAX_INST - 1;
  c->inst[c->n_inst] = ih;
  c->historical[c->n_inst] = 0;
  return c->n_inst++;
}

/* One topic's counts against the QoS table. @return the failures printed. */
static int judge_topic(const topic_count *ct, dock_topic_id id, const char *const *optional, int n_opt)
{
  const dock_topic_info *t = dock_topic_info_of(id);
  int bad = 0;
  dds_subscription_matched_status_t ss;
  dds_get_subscription_matched_status(ct->rd, &ss);
  bool opt_topic = false;
  for (int k = 0; k < n_opt; k++) opt_topic = opt_topic || strcmp(optional[k], t->name) == 0;
  int hist_total = 0, hist_max = 0;
  for (int k = 0; k < ct->n_inst; k++) {
    hist_total += ct->historical[k];
    if (ct->historical[k] > hist_max) hist_max = ct->historical[k];
  }
  printf("%-16s %-15s %-11s writers %u, instances %d, written before joining: %d (max %d per instance), live: %ld\n", t->name,
         t->transient_local ? "TRANSIENT_LOCAL" : "VOLATILE",
         t->history_depth > 0 ? (t->history_depth == 1 ? "KEEP_LAST 1" : "KEEP_LAST n") : "KEEP_ALL", (unsigned)ss.total_count,
         ct->n_inst, hist_total, hist_max, ct->live);
  if (ss.total_count == 0) {
    if (!opt_topic) {
      printf("FAIL: %s: no writer matched the late joiner\n", t->name);
      bad++;
    }
    return bad;
  }
  if (!t->transient_local && hist_total > 0) {
    printf("FAIL: %s is VOLATILE but the late joiner got %d sample(s) written before it joined\n", t->name, hist_total);
    bad++;
  }
  /* A topic written all the time may deliver its newest sample, written after we joined, as
   * the history: only a topic that is silent now must have delivered an older one. */
  if (t->transient_local && hist_total == 0 && ct->live == 0 && !opt_topic) {
    printf("FAIL: %s is TRANSIENT_LOCAL but the late joiner got nothing written before it joined\n", t->name);
    bad++;
  }
  if (t->transient_local && t->history_depth > 0 && hist_max > t->history_depth) {
    printf("FAIL: %s keeps KEEP_LAST %d but the late joiner got %d old samples of one instance\n", t->name, t->history_depth,
           hist_max);
    bad++;
  }
  return bad;
}

/* Take every sample for @p listen seconds: those written before @p created are the history. */
static void collect(topic_count *c, double listen, dds_time_t created)
{
  dds_time_t end = dds_time() + (dds_duration_t)(listen * 1e9);
  while (dds_time() < end) {
    bool any = false;
    for (int i = 0; i < DOCK_T_COUNT; i++) {
      void *buf[64] = {NULL};
      dds_sample_info_t info[64];
      int n = dds_take(c[i].rd, buf, info, 64, 64);
      for (int k = 0; k < n; k++) {
        if (!info[k].valid_data) continue;
        if (info[k].source_timestamp < created)
          c[i].historical[instance_slot(&c[i], info[k].instance_handle)]++;
        else
          c[i].live++;
      }
      if (n > 0) {
        any = true;
        dds_return_loan(c[i].rd, buf, n);
      }
    }
    if (!any) dds_sleepfor(DDS_MSECS(1));
  }
}

typedef struct joiner_opts {
  double listen;           /* [s] --listen S */
  const char *optional[8]; /* --optional TOPIC... */
  int n_opt;
} joiner_opts;

/* --optional TOPIC, at most 8. dest: the joiner_opts (offset 0). */
static int add_optional(const char *topic, void *dest, char *why, size_t len)
{
  joiner_opts *j = dest;
  if (j->n_opt >= 8) {
    snprintf(why, len, "at most 8 of them");
    return -1;
  }
  j->optional[j->n_opt++] = topic;
  return 0;
}

static const dock_opt joiner_flag_opts[] = {{.name = "listen",
                                             .kind = DOCK_OPT_REAL,
                                             .arg = "S",
                                             .offset = offsetof(joiner_opts, listen),
                                             .min = 0,
                                             .max = 600,
                                             .flags = DOCK_OPT_MIN_OPEN,
                                             .what = "seconds",
                                             .help = "[s] how long it listens (default 1.5)"},
                                            {.name = "optional",
                                             .kind = DOCK_OPT_CALL,
                                             .arg = "TOPIC",
                                             .flags = DOCK_OPT_REPEAT,
                                             .check = add_optional,
                                             .help = "a topic that may have no writer or history (repeatable)"},
                                            {0}};

int main(int argc, char **argv)
{
  dock_node_opts opt;
  joiner_opts j = {.listen = 1.5};
  const dock_opt_program prog = {.name = NAME,
                                 .synopsis = "[flags]",
                                 .intro = "Joins a running docking late; checks durability and history against the QoS table.\n"};
  int st = dock_node_parse_flags(&prog, joiner_flag_opts, &j, argc, argv, &opt, NULL);
  if (st != DOCK_OPT_GO) return st;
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
  static topic_count c[DOCK_T_COUNT];
  dds_time_t created = dds_time();
  for (int i = 0; i < DOCK_T_COUNT; i++) {
    const dock_topic_info *t = dock_topic_info_of((dock_topic_id)i);
    dds_entity_t tp = dds_create_topic(pp, t->desc, t->name, NULL, NULL);
    dds_qos_t *q = dock_qos_create((dock_topic_id)i, opt.docking_id);
    /* the reader's own history is not matched with the writer's: KEEP_ALL to count every sample */
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
    c[i].rd = dds_create_reader(pp, tp, q, NULL);
    dds_delete_qos(q);
    if (c[i].rd < 0) {
      fprintf(stderr, NAME ": cannot create a reader of %s\n", t->name);
      return DOCK_EXIT_FAILURE;
    }
  }
  collect(c, j.listen, created);
  int bad = 0;
  for (int i = 0; i < DOCK_T_COUNT; i++) bad += judge_topic(&c[i], (dock_topic_id)i, j.optional, j.n_opt);
  dds_delete(pp);
  printf("%s\n", bad ? "late joiner: NOT as documented" : "late joiner: as documented");
  return bad ? DOCK_EXIT_FAILURE : DOCK_EXIT_OK;
}
