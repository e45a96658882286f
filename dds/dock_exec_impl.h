/**
 * @file dock_exec_impl.h
 * @brief Inside the executor (no file outside dds/ includes it: scripts/check_framework.py): what
 *        its files share. The executor's life reads forward through them: dock_exec_main.c (the
 *        program: flags, signals, declarations, the run), dock_exec_access.c (what a component
 *        asks of its executor), dock_exec_start.c (scenario, plan, configure, start gate),
 *        dock_exec_loop.c (the round: wait, dispatch, watches, step), dock_exec_input.c (one
 *        input's samples: take, check, obey one writer, floods, health, scenario), and the pure
 *        decisions of dock_exec_core.h.
 */
#ifndef DOCK_EXEC_IMPL_H
#define DOCK_EXEC_IMPL_H

#include "dock_answer_gate.h"
#include "dock_exec.h"
#include "dock_exec_core.h"
#include "dock_health_ledger.h"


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

/* One declared input: its reader and what the executor keeps of it. */
/** A role-bound sample kept until its participant may be proven (dock_exec_bind.c). */
typedef struct dock_exec_pending {
  void *sample;    /**< a copy (malloc'ed) */
  uint64_t writer; /**< its writer's instance handle */
  dock_participant_id participant;
  int64_t source_ns; /**< [ns] its source timestamp */
} dock_exec_pending;
#define DOCK_EXEC_MAX_PENDING 16 /**< [-] samples kept per input: a restarted writer's first answers */

typedef struct dock_exec_input {
  dock_input decl;
  dds_entity_t rd;
  dock_watch watch;
  int64_t refused;                /**< [-] samples its check refused */
  dock_pin pin;                   /**< DOCK_IN_ONE_WRITER: the participant bound, the writers heard (dock_exec_core.h) */
  dock_flood_window flood;        /**< the flood check's window (dock_exec_core.h) */
  dock_history_allowance history; /**< what a newly matched writer's history may bring, not counted as a flood */
  int64_t foreign;                /**< [-] samples refused as another writer's */
  dock_exec_pending pending[DOCK_EXEC_MAX_PENDING]; /**< kept while a successor may be proven */
  int n_pending;
  bool replay;                      /**< a participant was bound: hand the kept samples on next round */
  bool pacer_role;                  /**< written by the pacer's role (the plant): from its participant alone */
  dds_instance_handle_t run_writer; /**< that participant's writer, last seen (0: none yet) */
} dock_exec_input;

/* The executor's state, behind the calls of dock_exec.h (dock_exec_access.c): a component never
 * reads it, so what the executor keeps can change without touching a node. */
struct dock_exec {
  dock_node n;
  const dock_component *c;
  void *self;
  int argc;
  char **argv;
  dock_params prm;           /**< the run's scenario, finalized */
  uint64_t hash;             /**< its ScenarioParams hash */
  Docking_ApproachPlan plan; /**< when needs_plan */
  dock_sample_limits lim;    /**< what every received sample is checked against */
  dock_exec_input in[DOCK_EXEC_MAX_INPUTS];
  int n_in;
  dds_entity_t out[DOCK_T_COUNT]; /**< writers, by topic */
  bool out_required[DOCK_T_COUNT];
  dds_entity_t rd_health;           /**< KEEP_ALL, emptied into health_ledger at every reading */
  dock_health_ledger health_ledger; /**< each writer's newest ComponentHealth: what the start, the binding and the loop judge */
  dds_entity_t rd_plan;             /**< the ApproachPlan's reader (when needs_plan): GNC's witness */
  int64_t spoofed_health;           /**< [-] ComponentHealth samples whose sender may not speak for their component */
  Docking_ComponentId start_peers[DOCK_EXEC_MAX_START_PEERS]; /**< peers that must report RUNNING before its start */
  int n_start_peers;
  int64_t wake_ns;                   /**< [ns] monotonic: the component wants its step by then (0: none) */
  int64_t now_ns;                    /**< [ns] monotonic time of this round's start */
  int64_t taken_ns;                  /**< [ns] monotonic time the sample being handled was taken */
  int64_t source_ns;                 /**< [ns] its source timestamp: the writer's middleware stamped it when written */
  dds_instance_handle_t publication; /**< its writer (dds_get_matched_publication_data of its reader) */
  dds_entity_t rd_scn;               /**< the ScenarioParams reader (not the owner's): watched for a republished scenario */
  int64_t scenario_republished; /**< [-] ScenarioParams seen again after the start, with the run's hash (a restarted dock-gnc) */
  int64_t scenario_foreign;     /**< [-] ... with another hash: ignored, logged, in the health */
  dock_pacer_watch pacer;       /**< the pacing input's first and newest sample, its writer's absence, the end */
  bool run_participant_known;   /**< the pacer's role has been heard from */
  dock_participant_id run_participant; /**< the participant of that role in this run (another one: a new run) */
  bool pacer_disposed;                 /**< a pacing sample said its instance disposed (pacer_ended once the reader is empty) */
  bool inputs_left;                    /**< this round left samples in an input's reader (its share of the round was used up):
                                         a component must not end on what it has taken while more waits */
  int64_t pacer_step;                  /**< [-] step of the newest pacing sample (-1: none) */
  int64_t clock_step;                  /**< [-] the node's control period: the pacer's step, or the plant's own */
  dock_answer_gate gate;               /**< the pacing sample is answered only when its sender can hear us */
  bool gate_on;                        /**< [-] the gate has answers to check (and has not given up) */
  int64_t held_since_ns;               /**< [ns] monotonic: a pacing sample is held since (0: none is) */
  int64_t pacer_held;                  /**< [-] times a pacing sample was held (a rejoin) */
  uint64_t foreign_seen[DOCK_T_COUNT]; /**< [-] another docking's samples of each topic judged so far */
  dock_flood_window foreign_flood[DOCK_T_COUNT]; /**< their flood check */
  dock_end end;
  char running_detail[192];    /**< the RUNNING health detail (configure may set it) */
  char role_conflict[240];     /**< before the start: two participants claimed one role (the start fails) */
  volatile int stop_requested; /**< dock_exec_request_stop */
};

/* dock_exec_start.c */
int dock_x_setup(dock_exec *x);
/* dock_exec_main.c */
/** [ns] monotonic: when the process was last continued after a stop (SIGCONT; 0: never). */
int64_t dock_x_continued_ns(void);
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
/** The participant of writer @p w matched with reader @p rd (false: not matched, or gone). */
bool dock_x_participant_of(dds_entity_t rd, dds_instance_handle_t w, dock_participant_id *p);

#endif
