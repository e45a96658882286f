/**
 * @file dock_participant.h
 * @brief A node's participant: the Cyclone configuration (loopback-only unless told otherwise), the
 *        participant, its waitset and stop guard, the stop flag, the node's log lines.
 *
 * Exit statuses: dock_exit.h.
 */
#ifndef DOCK_PARTICIPANT_H
#define DOCK_PARTICIPANT_H

#include <stdbool.h>
#include <stdint.h>

#include <dds/dds.h>

#include "dock_credentials.h"
#include "dock_exit.h"
#include "dock_log.h"
#include "dock_options.h"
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
#define DOCK_LOOPBACK_CONFIG                                                                                  \
  "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"                                         \
  "<AllowMulticast>false</AllowMulticast></General>"                                                          \
  "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>" \
  "<Peers><Peer address=\"127.0.0.1\"/></Peers><SPDPInterval>${DOCK_SPDP_INTERVAL:-1s}</SPDPInterval></Discovery>"

#define DOCK_NODE_MAX_READERS 12
#define DOCK_NODE_MAX_ENDPOINTS 24

/** The docking filter of one topic (dds_set_topic_filter_extended): its readers keep only samples
 * of this docking, and the others are counted here. Cyclone 0.10.2 runs it in the receive thread
 * before a sample reaches a reader's history (before the instance is made), so another docking's
 * keys never take memory there, and a reliable sample left out counts as delivered (it is
 * acknowledged, never retried). Every type of the IDL starts with its key docking_id. */
typedef struct dock_docking_filter {
  uint32_t docking_id; /**< the run's */
  /* written by the receive thread, read by the node's: __atomic builtins (this header is C++'s too) */
  uint64_t foreign;         /**< [-] samples of another docking left out */
  uint32_t last_foreign_id; /**< [-] the docking id of the newest one */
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
  int logged_deadline;  /**< [-] total_count at the last deadline line */
  int64_t last_miss_ns; /**< [ns] monotonic: the previous missed deadline (lockstep: runs of misses) */
  int miss_run;         /**< [-] missed deadlines in a row, each within 1.5 deadlines of the one before */
} dock_qos_event_ctx;

typedef struct dock_node {
  const char *name; /**< "dock-plant", the log prefix */
  Docking_ComponentId component;
  dock_node_opts opt;
  dds_entity_t participant;
  dds_entity_t topics[DOCK_T_COUNT];
  dds_entity_t waitset;
  dds_entity_t health_writer;
  Docking_HealthState state;
  bool state_published;
  int64_t rejected_inputs;                   /**< [-] counted by the node, published with its health */
  dds_entity_t stop_gc;                      /**< guard condition in the waitset: triggered to stop the node */
  volatile int *stop_requested;              /**< the executor's own stop flag (NULL: only signals stop it) */
  int64_t live_asserted_ns;                  /**< [ns] last dds_assert_liveliness */
  bool partition_said;                       /**< a peer in another partition was reported (once: usually another docking) */
  dds_entity_t manual_writers[DOCK_T_COUNT]; /**< the writers with a MANUAL_BY_TOPIC lease, asserted by the loop */
  int64_t manual_written_ns[DOCK_T_COUNT];   /**< [ns] monotonic: each one's last write (a write asserts it too) */
  int n_manual_writers;
  dock_qos_event_ctx qos_ctx[DOCK_NODE_MAX_ENDPOINTS];
  int n_qos_ctx;
  /** When set, a ComponentHealth sample counts only if this says its writer may speak for the
   *  component it names (the executor's binding of the field to the sender, docs/security.md);
   *  @p say: log a refusal (false when a sample already judged once is judged again). */
  bool (*health_sender_ok)(void *ctx, const Docking_ComponentHealth *h, dds_instance_handle_t writer, bool say);
  void *health_ctx;
  /** When set (the executor's, with a KEEP_ALL health reader), the start gate empties its health
   *  reader into this and judges the newest sample of each writer (dock_health_ledger.h); unset,
   *  it reads the reader's history */
  struct dock_health_ledger *health_ledger;
  dock_credentials cred;                     /**< the DDS Security validity ends of this node (0: none) */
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
 * dock_node_init without the health writer and the STARTING state: the configuration rule, the
 * credentials check, the participant, the waitset and the stop guard, for a process that writes
 * nothing (dock-console). @p desc gets the configuration used, for the caller's first line.
 */
int dock_node_open(dock_node *n, const char *name, Docking_ComponentId component, const dock_node_opts *opt, char *desc,
                   size_t desc_len);
void dock_node_fini(dock_node *n);
/** Log when this node's DDS Security credentials end (nothing without them). */
void dock_node_name_expiry(const dock_node *n);

/** One line at @p level: "NAME: TEXT", a notice as "NAME: note: TEXT"; with the sd-daemon
 * prefix "<N>" when stderr is the journal (systemd's JOURNAL_STREAM names it). */
void dock_node_log_at(const dock_node *n, dock_log_level level, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/** One line to stderr, prefixed by the node name. */
void dock_node_log(const dock_node *n, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;


/** Name of a component ("dock-plant", ...). */
const char *dock_component_name(Docking_ComponentId c);

/** True if the sample belongs to our docking. */
static inline bool dock_node_mine(const dock_node *n, uint32_t docking_id) { return docking_id == n->opt.docking_id; }

/* ---- Diagnostics (issue 6). dock_node_reader/_writer already attach a listener that logs
 * incompatible-QoS events (requested and offered) and a reader's missed deadlines; every
 * endpoint and the participant carry the component's name as user data (and entity name). */

/** The CYCLONEDDS_URI that adds the config file @p abs_file (absolute) to the environment's
 * CYCLONEDDS_URI, after it: Cyclone 0.10 merges a comma-separated list in order, so the file's
 * settings win where both set one, and the environment's others stay (a trace, a port). The
 * file's alone without one. @return malloc'ed (caller frees), or NULL out of memory. */
char *dock_node_config_uri(const char *abs_file);

/** The configuration rule of every node (--dds-config added to CYCLONEDDS_URI, else
 * CYCLONEDDS_URI, else the built-in loopback one) for a program that is not a component
 * (dock-doctor, test peers): sets CYCLONEDDS_URI, describes the choice in @p desc. @return DOCK_OK or a negative status. */
int dock_node_choose_config(const char *prog, const dock_node_opts *opt, char *desc, size_t len);


#ifdef __cplusplus
}
#endif
#endif
