/**
 * @file dock_node.h
 * @brief What every DDS process of the stack shares: the common flags, the Cyclone
 *        configuration (loopback-only unless told otherwise), the participant, readers and
 *        writers with the table's QoS, one waitset, the stop flag, the log and the health topic.
 *
 * A node maps topics to library calls; it holds no physics.
 *
 * Exit statuses: dock_exit.h.
 */
#ifndef DOCK_NODE_H
#define DOCK_NODE_H

#include <getopt.h>
#include <stdbool.h>
#include <stdint.h>

#include <dds/dds.h>

#include "dock_credentials.h"
#include "dock_exit.h"
#include "dock_params.h"
#include "dock_qos.h"
#include "docking.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A local participant property (never sent) set in secure mode: a participant QoS with a property
 * list keeps Cyclone 0.10.2 from announcing __Hostname, __ProcessName and __Pid in the clear SPDP. */
#define DOCK_DISCREET_PROPERTY "impact_docking.discreet"

/** The QoS of a participant named @p name: with @p secure (its config has DDS Security) no name
 * and no Cyclone location properties in the clear SPDP, else the name as entity name and user
 * data. The caller deletes it. */
dds_qos_t *dock_node_participant_qos(const char *name, bool secure);

/** The built-in configuration used when neither CYCLONEDDS_URI nor --dds-config is given: loopback
 * only, and an SPDP announcement every DOCK_SPDP_INTERVAL (1 s unless set), so that a peer whose
 * proxy was deleted by a forged participant message is rediscovered within it (docs/security.md). */
#define DOCK_LOOPBACK_CONFIG                                                                        \
  "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"                               \
  "<AllowMulticast>false</AllowMulticast></General>"                                                \
  "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>" \
  "<Peers><Peer address=\"127.0.0.1\"/></Peers><SPDPInterval>${DOCK_SPDP_INTERVAL:-1s}</SPDPInterval></Discovery>"

typedef enum dock_time_mode { DOCK_TIME_LOCKSTEP = 0, DOCK_TIME_REALTIME = 1 } dock_time_mode;

/** The flags every process takes (besides --scenario / --set). */
typedef struct dock_node_opts {
  int domain;                 /**< --domain N (default 0) */
  const char *dds_config;     /**< --dds-config FILE */
  const char *security_dir;   /**< --security-dir DIR: DIR/<role>/cyclonedds.xml added last */
  const char *security_role;  /**< the role whose identity --security-dir gives (NULL: the program's own) */
  dock_time_mode time_mode;   /**< --time lockstep|realtime */
  uint32_t docking_id;        /**< --docking-id N (default 1) */
  double startup_timeout;     /**< [s] --startup-timeout S: discovery, scenario, matches (default 30) */
  double step_timeout;        /**< [s] --step-timeout S: silence during the run (default 10) */
  bool scenario_given;        /**< a --scenario or --set was given */
  int rt_priority;            /**< --rt-priority N: SCHED_FIFO priority 1-99 (0: the default scheduler) */
  const char *cpu_list;       /**< --cpu LIST: CPU affinity, e.g. "1" or "0,1" (NULL: any) */
  int lease_ms;               /**< [ms] --lease-ms N: liveliness lease of the short-lease topics (default DOCK_QOS_LEASE_MS) */
  int deadline_ms;            /**< [ms] --deadline-ms N: deadline of the periodic topics (default DOCK_QOS_DEADLINE_MS) */
} dock_node_opts;

void dock_node_opts_defaults(dock_node_opts *o);

/**
 * Parse argv[i] if it is a common or scenario flag.
 * @return slots consumed (1 or 2), 0 if not one, -1 on a bad value (message printed).
 */
int dock_node_parse_common(const char *prog, int argc, char **argv, int i, dock_node_opts *o);

/**
 * A program's common argument at argv[i]: a common flag (dock_node_parse_common), --version, or
 * --help / -h (@p usage(@p ctx) prints the text).
 * @return the slots taken (1 or 2); 0 if argv[i] is none of those; -1 to exit now with
 *         *exit_status (0 after --version or --help; 2 after a bad value, its message printed).
 */
int dock_node_parse_program_arg(const char *prog, int argc, char **argv, int i, dock_node_opts *o,
                                void (*usage)(void *ctx), void *ctx, int *exit_status);

/** Usage text of the common flags. */
const char *dock_node_common_usage(void);

#define DOCK_NODE_MAX_READERS 12
#define DOCK_NODE_MAX_ENDPOINTS 24

/** The docking filter of one topic (dds_set_topic_filter_extended): its readers keep only samples
 * of this docking, and the others are counted here. Cyclone 0.10.2 runs it in the receive thread
 * before a sample reaches a reader's history (before the instance is made), so another docking's
 * keys never take memory there, and a reliable sample left out counts as delivered (it is
 * acknowledged, never retried). Every type of the IDL starts with its key docking_id. */
typedef struct dock_docking_filter {
  uint32_t docking_id;                  /**< the run's */
  /* written by the receive thread, read by the node's: __atomic builtins (this header is C++'s too) */
  uint64_t foreign;                     /**< [-] samples of another docking left out */
  uint32_t last_foreign_id;             /**< [-] the docking id of the newest one */
} dock_docking_filter;

struct dock_node;
/** Samples of topic @p id left out as another docking's so far (the filter's count); @p last_id
 * (may be NULL) gets the newest one's docking id. */
uint64_t dock_node_foreign_samples(const struct dock_node *n, dock_topic_id id, uint32_t *last_id);

/** What a QoS-event listener knows of its endpoint (one per endpoint, inside its node). */
typedef struct dock_qos_event_ctx {
  struct dock_node *n;
  dock_topic_id id;
  bool is_reader;
  int logged_deadline; /**< [-] total_count at the last deadline line */
} dock_qos_event_ctx;

typedef struct dock_node {
  const char *name;                 /**< "dock-plant", the log prefix */
  Docking_ComponentId component;
  dock_node_opts opt;
  dds_entity_t participant;
  dds_entity_t topics[DOCK_T_COUNT];
  dds_entity_t waitset;
  dds_entity_t health_writer;
  Docking_HealthState state;
  bool state_published;
  int64_t rejected_inputs;          /**< [-] counted by the node, published with its health */
  dds_entity_t stop_gc;             /**< guard condition in the waitset: triggered to stop the node */
  volatile int *stop_requested;     /**< the executor's own stop flag (NULL: only signals stop it) */
  int64_t live_asserted_ns;         /**< [ns] last dds_assert_liveliness */
  bool partition_said;              /**< a peer in another partition was reported (once: usually another docking) */
  dds_entity_t manual_writers[DOCK_T_COUNT]; /**< the writers with a MANUAL_BY_TOPIC lease, asserted by the loop */
  int n_manual_writers;
  dock_qos_event_ctx qos_ctx[DOCK_NODE_MAX_ENDPOINTS];
  int n_qos_ctx;
  /** When set, a ComponentHealth sample counts only if this says its writer may speak for the
   *  component it names (the executor's binding of the field to the sender, docs/security.md);
   *  @p say: log a refusal (false when a sample already judged once is judged again). */
  bool (*health_sender_ok)(void *ctx, const Docking_ComponentHealth *h, dds_instance_handle_t writer, bool say);
  void *health_ctx;
  dock_credentials cred;            /**< the DDS Security validity ends of this node (0: none) */
  dock_docking_filter filters[DOCK_T_COUNT]; /**< the docking filter of each topic made (topics[id]) */
} dock_node;

/** Install SIGINT/SIGTERM handlers that only set the stop flag. */
void dock_node_install_signals(void);
/** Non-zero once SIGINT or SIGTERM arrived (the signal number). */
int dock_node_stop_signal(void);
/** Record a stop signal (the executor's signal thread). */
void dock_node_set_stop_signal(int sig);
/** True once this node is to stop: a signal arrived, or its executor was asked to stop. */
bool dock_node_stopping(const dock_node *n);

/**
 * Choose the Cyclone configuration (flag, else CYCLONEDDS_URI, else the built-in loopback
 * one), create the participant, the health writer, the waitset.
 * @return DOCK_OK or a negative status (message logged): DOCK_ERR_BAD_PARAM for DDS Security
 *         credentials whose validity has not begun by this host's clock (bad input: exit 2).
 */
int dock_node_init(dock_node *n, const char *name, Docking_ComponentId component, const dock_node_opts *opt);
/**
 * dock_node_init without the health writer and the STARTING state: the configuration rule, the
 * credentials check, the participant, the waitset and the stop guard, for a process that writes
 * nothing (dock-console). @p desc gets the configuration used, for the caller's first line.
 */
int dock_node_open(dock_node *n, const char *name, Docking_ComponentId component, const dock_node_opts *opt,
                   char *desc, size_t desc_len);
void dock_node_fini(dock_node *n);

/** A reader / writer of topic @p id with the table's QoS; readers join the node's waitset. */
dds_entity_t dock_node_reader(dock_node *n, dock_topic_id id);
dds_entity_t dock_node_writer(dock_node *n, dock_topic_id id);
/** A reader that is not in the waitset (it is polled, or read once). */
dds_entity_t dock_node_reader_unattached(dock_node *n, dock_topic_id id);
/** A reader that only watches its writers' liveliness: BEST_EFFORT, so that a killed reader never
 * holds back the writer (Cyclone throttles a reliable writer on a reader that acknowledges nothing
 * until that reader's lease expires); not in the waitset for data (its status wakes it). */
dds_entity_t dock_node_reader_liveliness(dock_node *n, dock_topic_id id);
/** A reader as dock_node_reader, but KEEP_ALL whatever the table's depth (the recorder's). */
dds_entity_t dock_node_reader_keep_all(dock_node *n, dock_topic_id id);

/** Wait on the node's waitset for at most @p timeout (its stop guard condition wakes it). */
void dock_node_wait(dock_node *n, dds_duration_t timeout);

/** Log levels, as syslog's and sd-daemon's (journalctl -p warning shows DOCK_LOG_WARNING and up). */
typedef enum dock_log_level {
  DOCK_LOG_ERR = 3,     /**< a fault: the run is hurt (FAULT raised, a component lost for good) */
  DOCK_LOG_WARNING = 4, /**< the safety policy acted or something is off (SAFE, ABORT, QoS mismatch) */
  DOCK_LOG_NOTICE = 5,  /**< noise a loaded machine makes, no fault: a deadline miss, a late command refused */
  DOCK_LOG_INFO = 6     /**< progress (dock_node_log) */
} dock_log_level;

/** One line of @p name at @p level (what dock_node_log_at prints). */
void dock_log_write(const char *name, dock_log_level level, const char *text);

/** One line at @p level: "NAME: TEXT", a notice as "NAME: note: TEXT"; with the sd-daemon
 * prefix "<N>" when stderr is the journal (systemd's JOURNAL_STREAM names it). */
void dock_node_log_at(const dock_node *n, dock_log_level level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/** One line to stderr, prefixed by the node name. */
void dock_node_log(const dock_node *n, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/** Publish the health state (logged when it changes). */
void dock_node_health(dock_node *n, Docking_HealthState state, int64_t step, double t, const char *detail);

/** Name of a component ("dock-plant", ...). */
const char *dock_component_name(Docking_ComponentId c);

/**
 * Wait for the scenario on ScenarioParams; parse it. If @p local is not NULL (the process
 * was given scenario flags), the two must have the same values.
 * @return DOCK_OK, or a negative status (message logged). @p hash receives its hash.
 */
int dock_node_wait_scenario(dock_node *n, dds_entity_t reader, const dock_params *local, dock_params *p,
                            uint64_t *hash);

/**
 * Wait for the ApproachPlan of the scenario with @p hash (a late joiner gets it: TRANSIENT_LOCAL).
 * @return DOCK_OK with @p plan filled, or DOCK_ERR_STATE (stopped, or none within the start-up
 *         timeout; logged).
 */
int dock_node_wait_plan(dock_node *n, dds_entity_t reader, uint64_t hash, Docking_ApproachPlan *plan);

/**
 * Wait until each of @p ents (readers or writers) has at least one match; then, with a
 * @p health_reader (0: none), until every writer matched with a RELIABLE VOLATILE reader of
 * @p ents is heard from on ComponentHealth (dock_heard: it has matched that reader too; the
 * health reader must be created after those readers), and each component in @p peers reports
 * RUNNING there. The health samples are read, not taken.
 * @return DOCK_OK, or a negative status naming what never appeared.
 */
int dock_node_wait_matched(dock_node *n, const dds_entity_t *ents, int n_ents, dds_entity_t health_reader,
                           const Docking_ComponentId *peers, int n_peers);

/** True if the sample belongs to our docking. */
static inline bool dock_node_mine(const dock_node *n, uint32_t docking_id) { return docking_id == n->opt.docking_id; }

/**
 * End the process's life cycle: DONE (rc == DOCK_OK, with @p done_detail), stopped by a signal,
 * or FAILED; deletes the participant. @return the exit status (see the top of this file).
 */
int dock_node_finish(dock_node *n, int rc, int64_t step, double t, const char *done_detail);

/** Parse argv with the common flags only (no options of its own besides --help, which prints
 * @p usage_text). @return -1 to go on, else the exit status. */
int dock_node_parse_simple(const char *prog, int argc, char **argv, const char *usage_text, dock_node_opts *o);

/* ---- Diagnostics (issue 6). dock_node_reader/_writer already attach a listener that logs
 * incompatible-QoS events (requested and offered) and a reader's missed deadlines; every
 * endpoint and the participant carry the component's name as user data (and entity name). */

/** The CYCLONEDDS_URI that adds the config file @p abs_file (absolute) to the environment's
 * CYCLONEDDS_URI, after it: Cyclone 0.10 merges a comma-separated list in order, so the file's
 * settings win where both set one, and the environment's others stay (a trace, a port). The
 * file's alone without one. @return malloc'ed (caller frees), or NULL out of memory. */
char *dock_node_config_uri(const char *abs_file);

/** The options dock_node_parse_common() takes, for dock_cli_getopt(). */
extern const struct option dock_node_common_options[];

/** The configuration rule of every node (--dds-config added to CYCLONEDDS_URI, else
 * CYCLONEDDS_URI, else the built-in loopback one) for a program that is not a component
 * (dock-doctor, test peers): sets CYCLONEDDS_URI, describes the choice in @p desc. @return DOCK_OK or a negative status. */
int dock_node_choose_config(const char *prog, const dock_node_opts *opt, char *desc, size_t len);

/** The name of a QoS policy id ("RELIABILITY", ...). */
const char *dock_qos_policy_name(dds_qos_policy_id_t id);

/** Comma-separated names of the endpoints matched with @p e ("nobody" if none).
 * @return how many are matched, -1 if @p e is not a reader or writer. */
int dock_node_describe_matches(dds_entity_t e, char *buf, size_t len);

/** The name of the writer @p wr matched with reader @p rd (its user data, else its GUID prefix). */
void dock_node_writer_name(dds_entity_t rd, dds_instance_handle_t wr, char *buf, size_t len);

/** Log one line per endpoint: its topic and the peers it is matched with (dock_node_wait_matched
 * does this when the matches are complete). */
void dock_node_log_matched(const dock_node *n, const dds_entity_t *ents, int n_ents);

/** [s] after how long dock_node_wait_matched warns (once) about an endpoint that has not matched:
 * min(5, startup_timeout / 2). */
double dock_node_match_warn_after(const dock_node *n);

/** [ns] monotonic clock. */
int64_t dock_now_ns(void);

#ifdef __cplusplus
}
#endif
#endif
