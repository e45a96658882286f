/**
 * @file dock_exec.h
 * @brief The executor: the one loop every DDS node of the stack runs in.
 *
 * A component declares its inputs (a topic, a handler, a role), its outputs, and what it does
 * once per dispatch round (its step); the framework owns everything else, as ros2_control's
 * controller manager does for a controller:
 *   parse flags -> participant -> scenario (published by its owner, read by the others) ->
 *   plan -> configure (the component declares its endpoints and inits its library) -> start
 *   gate (every declared endpoint matched, the named peers RUNNING) -> loop -> finish.
 * The loop waits on one waitset: the readers' samples, their watched writers' liveliness, the
 * stop guard condition (SIGINT/SIGTERM are taken by one signal thread, never by a handler that
 * could interrupt DDS) and the component's own wake time. Each round it asserts liveliness,
 * takes every sample of every input, passes each one of this docking through the check of its
 * topic's row in the QoS table (dock_check.h) and then to its handler, polls the watches, and
 * calls the step. The run ends on the step's DOCK_EXEC_DONE, on a failure, on the pacing
 * input's writer leaving or falling silent, or on a stop; the exit status follows dock_exit.h.
 *
 * The same calls run a component as a process of its own (dock_exec_main) or as a thread of a
 * composed process (dock-launch --composed): nothing here is per process but the signal thread.
 */
#ifndef DOCK_EXEC_H
#define DOCK_EXEC_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_answer_gate.h"
#include "dock_check.h"
#include "dock_exec_core.h"
#include "dock_fault.h"
#include "dock_endpoints.h"
#include "dock_gates.h"
#include "dock_health.h"
#include "dock_opt.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A step's "the run is over for this component" (not an error). */
#define DOCK_EXEC_DONE 1

#define DOCK_EXEC_MAX_INPUTS DOCK_T_COUNT /* the recorder reads every topic */

typedef struct dock_exec dock_exec;

/**
 * A sample of one input, of this docking. @p refused is NULL when the sample passed its check;
 * otherwise it names why not (the framework has already counted it in rejected_inputs and
 * logged it) and the handler decides what the refusal means (hold, repeat, cut).
 * @return DOCK_OK, or a failure status that ends the run.
 */
typedef int (*dock_input_fn)(void *self, dock_exec *x, const void *sample, const dock_error *refused);

enum {
  DOCK_IN_PACER = 1u,           /**< the run's clock: its writer leaving or falling silent ends the run as a failure */
  DOCK_IN_REQUIRED = 2u,        /**< matched before the start */
  DOCK_IN_WATCH = 4u,           /**< the writer's liveliness is watched (dock_component.on_watch) */
  DOCK_IN_LIVELINESS_ONLY = 8u, /**< BEST_EFFORT, VOLATILE: only its writer's liveliness matters */
  DOCK_IN_ONE_WRITER = 16u,     /**< obey one writer: the first one heard, until it is unmatched; a
                                     second writer's samples are refused, counted and reported */
  DOCK_IN_KEEP_ALL = 32u        /**< a KEEP_ALL reader whatever the table's depth: the recorder loses
                                     none it has received, however far behind it falls */
};

typedef struct dock_input {
  dock_topic_id topic;
  unsigned flags;
  dock_input_fn on_sample;      /**< may be NULL for DOCK_IN_LIVELINESS_ONLY */
  /** The check of each sample before @p on_sample: NULL for the framework's (dock_sample_checks:
   *  every IDL field); a component names its topic owner's domain check here (the plant's
   *  dock_plant_check_truth_any, the monitor's dock_latch_check_status_any), which includes it. */
  dock_sample_check_fn check;
} dock_input;

/** Why a run ended (dock_exec.end), for the component's finish. */
typedef enum dock_end {
  DOCK_END_NONE = 0,
  DOCK_END_DONE,          /**< the step said DOCK_EXEC_DONE */
  DOCK_END_FAILED,        /**< a handler, the step or the framework failed (logged) */
  DOCK_END_PACER_GONE,    /**< the pacing input's writer left before the end */
  DOCK_END_PACER_SILENT,  /**< the pacing input fell silent for longer than the step timeout */
  DOCK_END_STOPPED        /**< SIGINT, SIGTERM, or the composed process asked it to stop */
} dock_end;

typedef struct dock_component {
  const char *name;                 /**< "dock-plant": the program and the log prefix */
  Docking_ComponentId id;
  const char *summary;              /**< one line for --help */
  /** Its own flags (dock_opt.h), their offsets into its state; NULL if none. Parsed after
   *  defaults, with the scenario and node flags (dock_node_parse_flags). */
  const dock_opt *opts;
  size_t size;                      /**< [bytes] of its state, zeroed by the framework */
  bool owns_scenario;               /**< it publishes ScenarioParams (dock-gnc); the others wait for it */
  bool needs_plan;                  /**< it waits for the ApproachPlan of the scenario too */
  bool watch_peer_health;           /**< a peer reporting FAILED ends its run; configure may name start peers */
  /** Its state's defaults, before its flags are parsed. May be NULL (all zero). */
  void (*defaults)(void *self);
  /** Before the scenario: declare inputs and outputs, so that discovery shows them and a QoS
   * mismatch is reported while the component still waits. May be NULL. */
  int (*declare)(void *self, dock_exec *x);
  /** Its scenario is known: init the library (and declare what depends on the scenario). */
  int (*configure)(void *self, dock_exec *x);
  /** Past the start gate, before the loop. May be NULL. */
  int (*start)(void *self, dock_exec *x);
  /** Once per dispatch round: DOCK_OK, DOCK_EXEC_DONE, or a failure. */
  int (*step)(void *self, dock_exec *x);
  /** A watched input's writer is lost (+1) or alive again (-1). May be NULL. */
  void (*on_watch)(void *self, dock_exec *x, dock_topic_id topic, int change, double silence_ms);
  /** The end (dock_exec.end says which); may change @p rc; writes the DONE detail. May be NULL. */
  int (*finish)(void *self, dock_exec *x, int rc, char *detail, size_t len);
} dock_component;

typedef struct dock_exec_input {
  dock_input decl;
  dds_entity_t rd;
  dock_watch watch;
  int64_t refused;                  /**< [-] samples its check refused */
  dock_pin pin;                     /**< DOCK_IN_ONE_WRITER: the writer obeyed and those refused (dock_exec_core.h) */
  dock_flood_window flood;          /**< the flood check's window (dock_exec_core.h) */
  dock_history_allowance history;   /**< what a newly matched writer's history may bring, not counted as a flood */
  int64_t foreign;                  /**< [-] samples refused as another writer's */
} dock_exec_input;

struct dock_exec {
  dock_node n;
  const dock_component *c;
  void *self;
  int argc;
  char **argv;
  dock_params prm;                  /**< the run's scenario, finalized */
  uint64_t hash;                    /**< its ScenarioParams hash */
  Docking_ApproachPlan plan;        /**< when needs_plan */
  dock_sample_limits lim;           /**< what every received sample is checked against */
  dock_exec_input in[DOCK_EXEC_MAX_INPUTS];
  int n_in;
  dds_entity_t out[DOCK_T_COUNT];   /**< writers, by topic */
  bool out_required[DOCK_T_COUNT];
  dds_entity_t rd_health;
  dds_entity_t rd_plan;             /**< the ApproachPlan's reader (when needs_plan): GNC's witness */
  int64_t spoofed_health;           /**< [-] ComponentHealth samples whose sender may not speak for their component */
  Docking_ComponentId start_peers[8]; /**< peers that must report RUNNING before its start (configure) */
  int n_start_peers;
  int64_t wake_ns;                  /**< [ns] monotonic: the component wants its step by then (0: none) */
  int64_t now_ns;                   /**< [ns] monotonic time of this round's start */
  int64_t taken_ns;                 /**< [ns] monotonic time the sample being handled was taken */
  int64_t source_ns;                /**< [ns] its source timestamp: the writer's middleware stamped it when written */
  dds_instance_handle_t publication;/**< its writer (dds_get_matched_publication_data of its reader) */
  dds_entity_t rd_scn;              /**< the ScenarioParams reader (not the owner's): watched for a republished scenario */
  int64_t scenario_republished;     /**< [-] ScenarioParams seen again after the start, with the run's hash (a restarted dock-gnc) */
  int64_t scenario_foreign;         /**< [-] ... with another hash: ignored, logged, in the health */
  dock_pacer_watch pacer;           /**< the pacing input's first and newest sample, its writer's absence, the end */
  bool pacer_disposed;              /**< a pacing sample said its instance disposed (pacer_ended once the reader is empty) */
  bool inputs_left;                 /**< this round left samples in an input's reader (its share of the round was used up):
                                         a component must not end on what it has taken while more waits */
  int64_t pacer_step;               /**< [-] step of the newest pacing sample (-1: none) */
  int64_t clock_step;               /**< [-] the node's control period: the pacer's step, or the plant's own */
  dock_answer_gate gate;            /**< the pacing sample is answered only when its sender can hear us */
  bool gate_on;                     /**< [-] the gate has answers to check (and has not given up) */
  int64_t held_since_ns;            /**< [ns] monotonic: a pacing sample is held since (0: none is) */
  int64_t pacer_held;               /**< [-] times a pacing sample was held (a rejoin) */
  uint64_t foreign_seen[DOCK_T_COUNT]; /**< [-] another docking's samples of each topic judged so far */
  dock_flood_window foreign_flood[DOCK_T_COUNT]; /**< their flood check */
  dock_end end;
  char running_detail[192];         /**< the RUNNING health detail (configure may set it) */
  volatile int stop_requested;      /**< dock_exec_request_stop */
};

/** Parse argv, run @p c to its end, return the exit status (dock_exit.h). Blocks SIGINT and
 * SIGTERM in the calling thread and starts the process's signal thread once. */
int dock_exec_main(const dock_component *c, int argc, char **argv);

/** The scenario of this process's own --scenario and --set (the defaults if none), finalized.
 *  @return DOCK_OK, or DOCK_ERR_BAD_PARAM with @p err set. */
int dock_exec_own_scenario(const dock_exec *x, dock_params *p, dock_error *err);

/** Declare an input (in configure). @return DOCK_OK or DOCK_ERR_IO (logged). */
int dock_exec_input_add(dock_exec *x, const dock_input *in);
/** An input already declared must be matched before the start (in configure). */
void dock_exec_require_input(dock_exec *x, dock_topic_id topic);
/** Declare an output (in declare or configure): a writer of @p topic with the table's QoS; @p required: it
 * must have matched a reader before the start. @return the writer, or < 0 (logged). */
dds_entity_t dock_exec_output(dock_exec *x, dock_topic_id topic, bool required);
/** The reader of a declared input. */
dds_entity_t dock_exec_reader(const dock_exec *x, dock_topic_id topic);
/** The watch of a declared input (NULL if none). */
dock_watch *dock_exec_watch(dock_exec *x, dock_topic_id topic);
/** Write @p sample on the declared output @p topic; a failure is logged. @return DOCK_OK or DOCK_ERR_IO. */
int dock_exec_write(dock_exec *x, dock_topic_id topic, const void *sample, int64_t step);

/** The run is over for this component: the pacing instance was disposed and all of it taken. */
static inline bool dock_exec_run_over(const dock_exec *x) { return x->pacer.ended; }
/** [ns] monotonic: since when the pacing input's writer is away (0: it is not). */
static inline int64_t dock_exec_pacer_away_since_ns(const dock_exec *x) { return x->pacer.gone_ns; }

/** Ask a running executor to stop at its next round (from another thread of a composed process). */
void dock_exec_request_stop(dock_exec *x);
/** Block SIGINT and SIGTERM in the calling thread and start the process's signal thread (once).
 * dock_exec_main does it; a process that starts executors on threads calls it first. */
void dock_exec_take_signals(void);
/** Stop every executor of this process (the signal thread does this on SIGINT / SIGTERM). */
void dock_exec_stop_all(int sig);

#ifdef __cplusplus
}
#endif
#endif
