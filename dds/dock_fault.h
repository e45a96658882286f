/**
 * @file dock_fault.h
 * @brief Fault detection shared by the nodes (docs/fault-tolerance.md): a watch on one
 *        reader that tells when its writer stops being alive (liveliness lease or the
 *        match lost), and the FaultReport topic.
 *
 * The watch needs no thread: the reader's liveliness and match statuses wake the node's
 * waitset, and the node polls the watch in its loop.
 */
#ifndef DOCK_FAULT_H
#define DOCK_FAULT_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_fault_topic.h"
#include "dock_participant.h"

typedef struct dock_watch {
  dds_entity_t rd;
  const char *topic;                  /**< for messages */
  Docking_ComponentId writer;         /**< the component that writes it */
  bool seen_alive;                    /**< a writer was alive once */
  bool lost;                          /**< declared lost now */
  int64_t last_sample_ns;             /**< [ns] monotonic time of the newest sample taken (the node sets it) */
  int64_t lost_ns;                    /**< [ns] when the loss was detected */
  int64_t notalive_ns;                /**< [ns] since when the writer has been seen not alive (0: alive) */
  int losses;                         /**< [-] times declared lost */
  dds_instance_handle_t last_changed; /**< the writer whose liveliness changed last (0: none) */
  bool last_changed_died;             /**< [-] and that change was to not alive, or an alive writer unmatched */
  bool held_lost;                     /**< set by the caller: the topic counts lost whatever writers are alive (the one writer it
                       obeys is gone, dock_pin) */
} dock_watch;

/** Watch @p rd (already a node reader); its liveliness and match changes wake @p n's waitset. */
void dock_watch_init(dock_watch *w, dock_node *n, dds_entity_t rd, const char *topic, Docking_ComponentId writer);

/**
 * @return +1 if the writer has just been declared lost, -1 if it has just come back, else 0.
 * Real time (@p grace_ns 0): lost as soon as it is not alive (its 100 ms liveliness lease
 * expired, or unmatched). Lockstep (@p grace_ns > 0): lost only once it is unmatched (its
 * participant's lease expired: 1 s in the avionics configs) and stays so for @p grace_ns; a stall
 * of the machine stops simulated time too and is no fault of the writer, and liveliness
 * messages of live participants can be held up while a killed one's lease runs (measured).
 */
int dock_watch_poll(dock_watch *w, int64_t grace_ns);

/** [ms] lockstep: how long a writer must stay unmatched to be declared lost. */
#define DOCK_LOCKSTEP_GRACE_MS 100


/**
 * The writer of @p rd has left for good: no match any more (its participant's lease expired
 * or it deleted the writer). A lapse of its 100 ms liveliness lease (a loaded machine, a writer
 * blocked on a slow reader, liveliness messages held up while a killed participant's lease runs)
 * is no departure: the instance turns NOT_ALIVE_NO_WRITERS and back to ALIVE with the next
 * sample. A writer that is matched but silent is caught by the nodes' --step-timeout.
 * @p since_ns keeps the state between calls (start it at 0).
 */
bool dock_writer_gone(dds_entity_t rd, int64_t *since_ns);

/** [ns] the grace of @p n's time mode. */
int64_t dock_watch_grace_ns(const dock_node *n);

/** [ms] from the newest sample to the detection of the loss (or to now while alive). */
double dock_watch_silence_ms(const dock_watch *w);

/** Publish one FaultReport (logged). @return DOCK_OK or DOCK_ERR_IO. */
int dock_fault_publish(dock_node *n, dds_entity_t wr, Docking_FaultKind kind, Docking_ComponentId component, int64_t step,
                       double t, bool active, bool contact_begun, double detect_ms, const char *detail);

const char *dock_fault_kind_name(Docking_FaultKind k);

/** [ns] the loop's turn when idle, and the least time between two liveliness assertions: a tenth
 * of the node's lease (--lease-ms), so a writer is asserted every 1/10 to 1/5 of it. */
int64_t dock_live_tick_ns(const dock_node *n);

/** Assert the liveliness of the node's MANUAL_BY_TOPIC writers, at most every
 * dock_live_tick_ns(); call it from every turn of the node's loop. */
void dock_live_assert(dock_node *n);
/** @p wr (one of the node's MANUAL_BY_TOPIC writers, else ignored) wrote at @p now_ns: a write asserts
 * its liveliness, so dock_live_assert leaves it out until it has been idle for a tick. */
void dock_live_written(dock_node *n, dds_entity_t wr, int64_t now_ns);

#endif
