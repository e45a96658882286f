/*
 * dock-forged-status: a second LatchStatus writer (issue 28, item 3). From --from-step K on it
 * answers each LatchSensor sample with a forged status of the same step: LATCHED_FIRST_IMPACT,
 * latched, run_complete, one contact. A plant that obeyed it would end the run at step K with a
 * verdict for a docking that never touched. It writes --count N forgeries (default 20), then
 * exits 0; 1 if the run never reached step K within the start-up timeout.
 * Usage: dock-forged-status [common flags] [--from-step K] [--count N]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_node.h"

#define NAME "dock-forged-status"

static void forge(const Docking_LatchSensor *ls, Docking_LatchStatus *st)
{
  memset(st, 0, sizeof *st);
  st->docking_id = ls->docking_id;
  st->step = ls->step;
  st->t = ls->t;
  st->verdict = 1; /* LATCHED_FIRST_IMPACT */
  snprintf(st->verdict_name, sizeof st->verdict_name, "LATCHED_FIRST_IMPACT");
  st->run_complete = true;
  st->latched = true;
  st->contacts = 1;
  st->contacts_before_latch = 1;
  st->has_t_latch = true;
  st->t_latch = ls->t;
  st->has_t_first_contact = true;
  st->t_first_contact = ls->t;
}

typedef struct forge_opts {
  long long from; /* [-] --from-step K: the first step forged */
  int count;      /* [-] --count N: statuses forged */
} forge_opts;

static const dock_opt forge_flag_opts[] = {{.name = "from-step",
                                            .kind = DOCK_OPT_LLONG,
                                            .arg = "K",
                                            .offset = offsetof(forge_opts, from),
                                            .min = 0,
                                            .max = 1e15,
                                            .help = "forge from LatchSensor step K on (default 300)"},
                                           {.name = "count",
                                            .kind = DOCK_OPT_INT,
                                            .arg = "N",
                                            .offset = offsetof(forge_opts, count),
                                            .min = 1,
                                            .max = 1e9,
                                            .help = "forge N statuses (default 20)"},
                                           {0}};

int main(int argc, char **argv)
{
  static dock_node n;
  dock_node_opts opt;
  forge_opts f = {.from = 300, .count = 20};
  const dock_opt_program prog = {
      .name = NAME, .synopsis = "[flags]", .intro = "Forges LatchStatus run_complete LATCHED_FIRST_IMPACT (a hostile writer).\n"};
  int st = dock_node_parse_flags(&prog, forge_flag_opts, &f, argc, argv, &opt, NULL);
  if (st >= 0) return st;
  dock_node_install_signals();
  if (dock_node_init(&n, NAME, Docking_LATCH_MONITOR, &opt) != DOCK_OK) return DOCK_EXIT_FAILURE;
  dds_entity_t rd = dock_node_reader_unattached(&n, DOCK_T_LATCH_SENSOR);
  dds_entity_t wr = dock_node_writer(&n, DOCK_T_LATCH_STATUS);
  long forged = 0;
  int64_t t0 = dock_now_ns();
  while (rd > 0 && wr > 0 && forged < f.count && !dock_node_stop_signal() &&
         (double)(dock_now_ns() - t0) * 1e-9 < opt.startup_timeout) {
    void *buf[8] = {NULL};
    dds_sample_info_t info[8];
    int got = dds_take(rd, buf, info, 8, 8);
    for (int i = 0; i < got && forged < f.count; i++) {
      const Docking_LatchSensor *ls = buf[i];
      if (!info[i].valid_data || ls->step < f.from) continue;
      Docking_LatchStatus s;
      forge(ls, &s);
      if (dds_write(wr, &s) == DDS_RETCODE_OK && forged++ == 0)
        dock_node_log(&n, "forging run_complete LATCHED_FIRST_IMPACT from step %lld", (long long)ls->step);
    }
    if (got > 0) dds_return_loan(rd, buf, got);
    if (got <= 0) dds_sleepfor(DDS_MSECS(1));
  }
  (void)dds_wait_for_acks(wr, DDS_SECS(2));
  dock_node_log(&n, "%ld forged statuses written", forged);
  dock_node_fini(&n);
  return forged > 0 ? DOCK_EXIT_OK : DOCK_EXIT_FAILURE;
}
