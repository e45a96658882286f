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

#include "dock_check.h"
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
#define DOCK_EXEC_MAX_START_PEERS 8       /* [-] the stack's other components, with room to spare */

/** The executor of one component: opaque to it (its state is the framework's, dock_exec_impl.h);
 * a component asks it through the calls below. */
typedef struct dock_exec dock_exec;

/**
 * A sample of one input, of this docking. @p refused is NULL when the sample passed its check;
 * otherwise it names why not (the framework has already counted it, dock_exec_rejected_inputs, and
 * logged it) and the handler decides what the refusal means (hold, repeat, cut).
 * @return DOCK_OK, or a failure status that ends the run.
 */
typedef int (*dock_input_fn)(void *self, dock_exec *x, const void *sample, const dock_error *refused);

enum {
  DOCK_IN_PACER = 1u,           /**< the run's clock: its writer leaving or falling silent ends the run as a failure */
  DOCK_IN_REQUIRED = 2u,        /**< matched before the start */
  DOCK_IN_WATCH = 4u,           /**< the writer's liveliness is watched (dock_component.on_watch) */
  DOCK_IN_LIVELINESS_ONLY = 8u, /**< BEST_EFFORT, VOLATILE: only its writer's liveliness matters */
  DOCK_IN_ONE_WRITER = 16u,     /**< obey the writers of one participant only: the one proven in the
                                     topic's role by its RUNNING health (dock_exec_core.h, dock_pin);
                                     any other writer's samples are refused, counted and reported */
  DOCK_IN_KEEP_ALL = 32u        /**< a KEEP_ALL reader whatever the table's depth: the recorder loses
                                     none it has received, however far behind it falls */
};

typedef struct dock_input {
  dock_topic_id topic;
  unsigned flags;
  dock_input_fn on_sample; /**< may be NULL for DOCK_IN_LIVELINESS_ONLY */
  /** The check of each sample before @p on_sample: NULL for the framework's (dock_sample_checks:
   *  every IDL field); a component names its topic owner's domain check here (the plant's
   *  dock_plant_check_truth_any, the monitor's dock_latch_check_status_any), which includes it. */
  dock_sample_check_fn check;
} dock_input;

/** Why a run ended (dock_exec_end), for the component's finish. */
typedef enum dock_end {
  DOCK_END_NONE = 0,
  DOCK_END_DONE,         /**< the step said DOCK_EXEC_DONE */
  DOCK_END_FAILED,       /**< a handler, the step or the framework failed (logged) */
  DOCK_END_PACER_GONE,   /**< the pacing input's writer left before the end */
  DOCK_END_PACER_SILENT, /**< the pacing input fell silent for longer than the step timeout */
  DOCK_END_STOPPED,      /**< SIGINT, SIGTERM, or the composed process asked it to stop */
  DOCK_END_STALLED,      /**< the run's clock did not run for longer than its peers wait for it */
  DOCK_END_NEW_RUN       /**< the pacing topic came from another participant: a restarted plant's new run */
} dock_end;

typedef struct dock_component {
  const char *name; /**< "dock-plant": the program and the log prefix */
  Docking_ComponentId id;
  const char *summary; /**< one line for --help */
  /** Its own flags (dock_opt.h), their offsets into its state; NULL if none. Parsed after
   *  defaults, with the scenario and node flags (dock_node_parse_flags). */
  const dock_opt *opts;
  size_t size;            /**< [bytes] of its state, zeroed by the framework */
  bool owns_scenario;     /**< it publishes ScenarioParams (dock-gnc); the others wait for it */
  bool needs_plan;        /**< it waits for the ApproachPlan of the scenario too */
  bool watch_peer_health; /**< a peer reporting FAILED ends its run; it may name start peers (dock_exec_set_start_peers) */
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
  /** The end (dock_exec_end says which); may change @p rc; writes the DONE detail. May be NULL. */
  int (*finish)(void *self, dock_exec *x, int rc, char *detail, size_t len);
} dock_component;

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

/** The writer of a declared output (0 if none): to dispose its instance, wait for its acknowledgements. */
dds_entity_t dock_exec_writer(const dock_exec *x, dock_topic_id topic);
/** Publish one FaultReport on the declared FaultReport output (logged). @return DOCK_OK or DOCK_ERR_IO. */
int dock_exec_publish_fault(dock_exec *x, Docking_FaultKind kind, Docking_ComponentId component, int64_t step, double t_s,
                            bool active, bool contact_begun, double detect_ms, const char *detail);

/* ---- What a component asks of its executor. The executor's state is its own (dock_exec_impl.h);
 * these are plain calls, none of them a DDS call or an allocation, so the control step costs what
 * it did when the nodes read the fields. ---- */

/** The run's scenario, finalized (units: dock_params.h): its owner's flags, or ScenarioParams. */
const dock_params *dock_exec_params(const dock_exec *x);
/** [-] The ScenarioParams hash of the run. */
uint64_t dock_exec_scenario_hash(const dock_exec *x);
/** The scenario's owner (owns_scenario): the hash of the ScenarioParams it publishes, in configure. */
void dock_exec_set_scenario_hash(dock_exec *x, uint64_t hash);
/** The run's ApproachPlan (needs_plan; all zero otherwise). */
const Docking_ApproachPlan *dock_exec_plan(const dock_exec *x);
/** The common flags (dock_options.h): the docking id, the time mode, the timeouts [s], whether a
 * --scenario or --set was given. */
const dock_node_opts *dock_exec_options(const dock_exec *x);
/** [N] This host's actuator limit, below the scenario's F_c_max (the plant, in configure): the
 * run's parameters and the sample checks' bound on the commands take it, for this node only. */
void dock_exec_lower_actuator_limit(dock_exec *x, double F_c_max_N);

/** [ns] monotonic: when the sample being handled (in a dock_input_fn) was taken. */
int64_t dock_exec_taken_ns(const dock_exec *x);
/** [ns] its source timestamp: when the writer's middleware stamped it, written. */
int64_t dock_exec_source_ns(const dock_exec *x);
/** Its writer (for dds_get_matched_publication_data of its reader). */
dds_instance_handle_t dock_exec_publication(const dock_exec *x);
/** An input the component refused (the framework counts those its checks refuse): published with its health. */
void dock_exec_count_rejected(dock_exec *x);
/** [-] Inputs refused so far, by the framework's checks and the component. */
int64_t dock_exec_rejected_inputs(const dock_exec *x);

/** [ns] monotonic: the start of this round's step. */
int64_t dock_exec_now_ns(const dock_exec *x);
/** [ns] monotonic: the component wants its next step by then (0: no wake time). */
void dock_exec_wake_at_ns(dock_exec *x, int64_t t_ns);
/** [-] A component that is its own clock (no pacing input: the plant): the control period it is at;
 * the flood checks count periods by it, and its last one is the step its end reports. */
void dock_exec_set_clock_step(dock_exec *x, int64_t step);
/** This round left samples in an input's reader (its share of the round was used up): a component
 * must not end on what it has taken while more waits. */
bool dock_exec_inputs_left(const dock_exec *x);
/** The run is over for this component: the pacing instance was disposed and all of it taken. */
bool dock_exec_run_over(const dock_exec *x);
/** [ns] monotonic: since when the pacing input's writer is away (0: it is not). */
int64_t dock_exec_pacer_away_since_ns(const dock_exec *x);
/** This executor is to stop (a signal, or the composed process asked it). */
bool dock_exec_stopping(const dock_exec *x);
/** Why the run ended (in finish). */
dock_end dock_exec_end(const dock_exec *x);

/** The peers that must report RUNNING before its start (in declare or configure; watch_peer_health).
 * @return DOCK_OK, or DOCK_ERR_BAD_PARAM for more than DOCK_EXEC_MAX_START_PEERS (none set). */
int dock_exec_set_start_peers(dock_exec *x, const Docking_ComponentId *peers, int n);
/** The detail of its RUNNING health (in configure), printf-style. */
void dock_exec_set_running_detail(dock_exec *x, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/** One line of the node's log ("NAME: TEXT", dock_node_log), at info. */
void dock_exec_log(const dock_exec *x, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/** One line of the node's log at @p level (dock_node_log_at). */
void dock_exec_log_at(const dock_exec *x, dock_log_level level, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/** Publish its health now (logged when the state changes): @p step [-], @p t_s [s]. */
void dock_exec_health(dock_exec *x, Docking_HealthState state, int64_t step, double t_s, const char *detail);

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
