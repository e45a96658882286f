/* dock-console's DDS side (console_dds.h). */
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "console_dds.h"

#define NAME "dock-console"
#define TAKE_BATCH 64

/* The node's participant without its health writer: the console writes nothing. */
static int node_init(dock_node *n, const dock_node_opts *opt)
{
  char desc[PATH_MAX + 64];
  /* no component of the stack: the id names a health sample, and the console writes none */
  int rc = dock_node_open(n, NAME, (Docking_ComponentId)0, opt, desc, sizeof desc);
  if (rc == DOCK_OK) dock_node_log(n, "domain %d, docking %u, %s, read-only", opt->domain, (unsigned)opt->docking_id, desc);
  return rc;
}

int console_dds_init(console_dds *c, const dock_node_opts *opt, console_store *store)
{
  memset(c, 0, sizeof *c);
  c->store = store;
  console_deriver_init(&c->der, opt->docking_id);
  if (node_init(&c->n, opt) != DOCK_OK) return DOCK_ERR_IO;
  for (int t = 0; t < DOCK_T_COUNT; t++) {
    c->rd[t] = dock_node_reader_keep_all(&c->n, (dock_topic_id)t);
    if (c->rd[t] < 0) return DOCK_ERR_IO; /* logged */
  }
  return DOCK_OK;
}

/* Every topic's type starts with docking_id (uint32, the key). */
static bool mine(const console_dds *c, const void *sample)
{
  uint32_t id;
  memcpy(&id, sample, sizeof id);
  return id == c->n.opt.docking_id;
}

/* @return the samples taken (TAKE_BATCH: more may wait) */
static int take_batch(console_dds *c, int t)
{
  void *ptrs[TAKE_BATCH] = {NULL};
  dds_sample_info_t si[TAKE_BATCH];
  int got = dds_take(c->rd[t], ptrs, si, TAKE_BATCH, TAKE_BATCH);
  for (int i = 0; i < got; i++) {
    if (!mine(c, ptrs[i])) continue; /* an invalid sample carries its key: its docking is known */
    if (si[i].valid_data) console_store_add(c->store, t, si[i].source_timestamp, ptrs[i]);
    bool alive = si[i].instance_state == DDS_IST_ALIVE;
    if (console_deriver_see(&c->der, t, ptrs[i], si[i].valid_data, alive, si[i].source_timestamp))
      console_store_add(c->store, CONSOLE_TOPIC, si[i].valid_data ? si[i].source_timestamp : dds_time(), &c->der.now);
  }
  if (got > 0) dds_return_loan(c->rd[t], ptrs, got);
  return got;
}

void console_dds_poll(console_dds *c, dds_duration_t timeout)
{
  (void)dds_waitset_wait(c->n.waitset, NULL, 0, timeout);
  for (int t = 0; t < DOCK_T_COUNT; t++)
    while (take_batch(c, t) == TAKE_BATCH) continue;
}

void console_dds_fini(console_dds *c) { dock_node_fini(&c->n); }
