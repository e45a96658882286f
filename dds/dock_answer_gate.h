/**
 * @file dock_answer_gate.h
 * @brief A node answers its pacing input only when the participant that asked can hear it.
 *
 * Lockstep is "step k in, step k out": the plant waits at step k for the answer to its sample k.
 * After a rejoin (a cut link, a proxy deleted by a forged participant message) Cyclone rebuilds
 * the matches of the two participants one endpoint at a time. It may match our reader with the
 * pacer's writer, and deliver the durable sample k that the plant waits on, before it matches
 * our writer with the plant's reader. An answer written then by a VOLATILE writer reaches no one,
 * and the plant waits for it until its step timeout (seen in CI under load: the run lost).
 *
 * The same happens at the start: our gate needs each writer matched once, with anyone (the
 * recorder), so the plant may start while our writer has not matched its reader yet (seen in CI:
 * the plant waited 10 s for the answer to step 0, which the recorder had).
 *
 * The gate: the answers are the outputs that a pacer writer's participant reads at the start, and
 * those the QoS table says it reads that are VOLATILE (@p expected of the init: a TRANSIENT_LOCAL
 * one reaches a late reader anyway). A pacing sample is dispatched only while some participant
 * that writes the pacing topic to us is matched by every answer. The matches are read again only
 * when their counts change.
 */
#ifndef DOCK_ANSWER_GATE_H
#define DOCK_ANSWER_GATE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <dds/dds.h>
#include "dock_qos.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct dock_answer_gate {
  dds_entity_t pacer_rd;              /**< the pacing input's reader */
  dds_entity_t answers[DOCK_T_COUNT]; /**< our writers that the pacer's participant reads */
  int n_answers;
  uint64_t seen_matches; /**< [-] the match counts when @c open was last computed */
  bool open;             /**< [-] some pacer writer's participant hears every answer */
} dock_answer_gate;

/**
 * Records which of @p outs (our writers, @p n of them, entries <= 0 skipped) are answers: those
 * with @p expected[i] set (NULL: none), and those matched now with a reader in the participant of
 * a matched writer of @p pacer_rd. The gate is then open only if every answer is matched there.
 * @return the number of answers (0: the gate is always open).
 */
int dock_answer_gate_init(dock_answer_gate *g, dds_entity_t pacer_rd, const dds_entity_t *outs, const bool *expected, int n);
/** Whether a pacing sample may be answered now. */
bool dock_answer_gate_open(dock_answer_gate *g);
/** Whether @p e (a reader if @p e_is_reader, else a writer) has a match in @p participant. */
bool dock_has_match_in(dds_entity_t e, bool e_is_reader, const dds_guid_t *participant);
/** Whether the writer @p writer (matched with our reader @p rd) is in the participant that @p witness
 *  (our reader if @p witness_is_reader, else our writer) is matched with: the sender speaks from the
 *  role the witness's peer plays (ComponentHealth, docs/security.md). */
bool dock_sender_in_role(dds_entity_t rd, dds_instance_handle_t writer, dds_entity_t witness, bool witness_is_reader);

/**
 * Who has been heard from on ComponentHealth: the participants whose health writer has delivered a
 * sample to us. Without multicast (every configuration of the project) a writer sends only to the
 * readers it has matched, and a TRANSIENT_LOCAL one sends its history as it matches a new reader.
 * So a sample heard proves that the writer's participant has processed our health reader's
 * discovery, and therefore (DCPSSubscription is reliable, in order) that of every reader we
 * created before it. That is the proof a reader of a VOLATILE topic needs before the run starts:
 * the writer has matched it too, and writes nothing that is lost to it (seen in CI: the recorder
 * RUNNING, matched with the controller's writer on its side only, lost the first ActuatorCommands).
 * The health reader must therefore be created after the readers it vouches for.
 */
typedef struct dock_heard {
  dds_guid_t participant[16];
  int n;
} dock_heard;

/** Notes the participant of @p writer (matched with our health reader @p rd). */
void dock_heard_note(dock_heard *h, dds_entity_t rd, dds_instance_handle_t writer);
/** Whether @p rd is a RELIABLE VOLATILE reader: what its writers write before they match it is
 *  lost to it (false for a writer). */
bool dock_reader_loses_before_match(dds_entity_t rd);
/** Whether every writer matched with @p e is vouched for by @p h; true unless @p e is a RELIABLE
 *  VOLATILE reader. Else the first writer not heard from is named in @p who. */
bool dock_heard_vouches(const dock_heard *h, dds_entity_t e, char *who, size_t len);

#ifdef __cplusplus
}
#endif
#endif
