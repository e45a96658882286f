/**
 * @file dock_exec_impl.h
 * @brief Inside the executor (never included by a node): what its files share. The executor's life
 *        reads forward through them: dock_exec.c (the program: flags, signals, declarations, the
 *        run), dock_exec_start.c (scenario, plan, configure, start gate), dock_exec_loop.c (the
 *        round: wait, dispatch, watches, step), dock_exec_input.c (one input's samples: take,
 *        check, obey one writer, floods, health, scenario), and the pure decisions of
 *        dock_exec_core.h.
 */
#ifndef DOCK_EXEC_IMPL_H
#define DOCK_EXEC_IMPL_H

#include "dock_exec.h"


#define MAX_REFUSAL_LOGS 10
/* [ns] a timer wake-up closer than this is slept with clock_nanosleep, not the waitset's wait */
#define PRECISE_SLEEP_NS 200000
/* [ns] how long the pacing writer may vanish and come back (re-discovery: the configs announce
 * every 1 s, DOCK_SPDP_INTERVAL) before the run counts as lost */
#define PACER_REJOIN_NS 3000000000LL
/* [ns] how often a held pacing sample looks again at the matches (dock_answer_gate.h) */
#define HOLD_POLL_NS 1000000LL
/* [ns] a round's time for taking samples, shared equally by the inputs (each gets one batch at
 * least; the first ones must not take it all: a sanitized recorder drained PlantTruth and fell
 * 1320 LatchSensor samples behind, lost when the plant left): past its share an input waits for
 * the next round, and the round goes on (its liveliness, watchdog and step keep their beat; a reader's condition wakes
 * the next round at once for what is left). A node far behind (a recorder after a stall, a
 * sanitized build) would otherwise drain its whole backlog in one round. */
#define DISPATCH_BUDGET_NS 20000000LL


/* dock_exec_start.c */
int dock_x_setup(dock_exec *x);
/* dock_exec_loop.c */
int dock_x_run_loop(dock_exec *x);
dock_exec_input *dock_x_pacer_of(dock_exec *x);
/* dock_exec_input.c */
int dock_x_dispatch_input(dock_exec *x, dock_exec_input *e);
int dock_x_take_health(dock_exec *x);
void dock_x_watch_scenario(dock_exec *x);
void dock_x_foreign_check(dock_exec *x);
/** Check a sample of @p e and hand it to the component (after the pin). */
int dock_x_deliver(dock_exec *x, dock_exec_input *e, const void *sample);
/** DOCK_IN_ONE_WRITER: obey this sample? (logs, counts, may keep it for a proof to come) */
bool dock_x_from_bound_writer(dock_exec *x, dock_exec_input *e, const void *sample, dds_instance_handle_t from);
/** Hand on the samples kept for a participant now bound; drop the others. */
int dock_x_replay_pending(dock_exec *x, dock_exec_input *e);
void dock_x_pending_free(dock_exec_input *e);
/** Every role a DOCK_IN_ONE_WRITER input is bound to becomes a start peer: its RUNNING, read by
 * the start gate while its endpoint is matched, binds the input before the first sample. */
void dock_x_gate_on_bound_roles(dock_exec *x);
bool dock_x_health_sender_ok(void *ctx, const Docking_ComponentHealth *h, dds_instance_handle_t writer, bool say);

#endif
