/**
 * @file command_guard.h
 * @brief The actuator-side command guard: which command the actuator applies each period
 *        (docs/fault-tolerance.md, "Safe states").
 *
 * One guard handles one command stream (the plant keeps one for the actuator force F_c and
 * one for the GNC thrust F_thr). Commands arrive from the network with a step number: the
 * step of the sensor sample they answer. The guard validates every step before any use,
 * keeps the newest valid command, and each period applies it only while it is young enough,
 * in periods and in wall time; otherwise, and in the safe state, the actuator gets zero.
 *
 * Rules:
 * - offer() refuses, in this order: SAFE (in the safe state); STALE (step < 0, older than
 *   the newest answered step, or older than the ring of publication times, so it could never
 *   be applied); DUPLICATE (step == newest answered); FUTURE (step > k_now); VALUE (NaN,
 *   infinite or |x| > limit, applied or issued). Only ACCEPTED changes the held command; a
 *   VALUE refusal marks its step answered (the period then holds the last valid command).
 * - select(k) applies the held command of step s iff not safe, 0 <= k - s <= max_age_periods
 *   and 0 <= now_ns - pub_ns(s) <= (max_age_periods + 1) * period_ns, where pub_ns(s) is the
 *   publication time of sensor sample s, still in the ring. Otherwise zero.
 * - Source: FRESH iff the applied command answers the period's own sample (k - s == 0);
 *   HELD iff it is older (1 <= k - s <= max_age_periods); ZERO when nothing is applied.
 * - writer_lost() enters the safe state; writer_alive() leaves it only if resume_after_loss,
 *   and drops the held command, so only commands accepted afterwards are applied.
 *
 * Time is passed in as monotonic int64 nanoseconds, never read. In lockstep pass any clock
 * consistent between sensed() and select() (e.g. simulated time in ns). Pure C: no I/O,
 * no globals, no allocation.
 */
#ifndef COMMAND_GUARD_H
#define COMMAND_GUARD_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** [-] slots in the ring of sensor publication times; max_age_periods <= RING - 2. */
#define COMMAND_GUARD_RING 64

typedef struct command_guard_config {
  int max_age_periods;    /**< [periods] a held command older than this is never applied, in [0, RING - 2] */
  int64_t period_ns;      /**< [ns] control period, > 0 and (max_age_periods + 1) * period_ns <= INT64_MAX */
  double limit;           /**< [N] |value| bound; finite and > 0 */
  bool resume_after_loss; /**< [-] true (real time): a writer alive again is obeyed again, with fresh commands
                               only; false (lockstep): the safe state holds for the rest of the run */
} command_guard_config;

typedef enum command_guard_verdict {
  COMMAND_GUARD_ACCEPTED = 0,
  COMMAND_GUARD_REFUSED_VALUE,     /**< NaN, infinite, or |value| > limit (either of the two values) */
  COMMAND_GUARD_REFUSED_FUTURE,    /**< step > k_now: for a sample not yet published */
  COMMAND_GUARD_REFUSED_DUPLICATE, /**< step equal to the newest answered one */
  COMMAND_GUARD_REFUSED_STALE,     /**< step negative, older than the newest answered one, or out of the ring */
  COMMAND_GUARD_REFUSED_SAFE       /**< writer lost and not (yet) back: nothing accepted */
} command_guard_verdict;

typedef enum command_guard_source {
  COMMAND_GUARD_FRESH, /**< the command answering the period's own sample (age 0) */
  COMMAND_GUARD_HELD,  /**< an older valid command, within both bounds (age 1..max_age) */
  COMMAND_GUARD_ZERO   /**< no command within the bounds, or the safe state: zero */
} command_guard_source;

typedef struct command_guard_output {
  double applied;              /**< [N] what the actuator applies over the period; 0 when ZERO */
  double issued;               /**< [N] what the controller issued (recorded); 0 when ZERO */
  command_guard_source source; /**< [-] */
  int64_t age_periods;         /**< [periods] k - step of the held command (applied or not); -1 when none
                                    is held, in the safe state, or k < step */
  int64_t age_ns;              /**< [ns] now - publication time of the sample the held command answers;
                                    0 when none, unknown (out of the ring) or negative */
} command_guard_output;

/** Every call counted, for health and tests. */
typedef struct command_guard_counts {
  int64_t accepted;                /**< [-] offers accepted */
  int64_t refused_value;           /**< [-] offers refused: NaN, infinite or beyond the limit */
  int64_t refused_future;          /**< [-] offers refused: step > k_now */
  int64_t refused_duplicate;       /**< [-] offers refused: step already answered */
  int64_t refused_stale;           /**< [-] offers refused: step older than answered, negative or out of the ring */
  int64_t refused_safe;            /**< [-] offers refused: safe state */
  int64_t periods_fresh;           /**< [-] periods applying a FRESH command */
  int64_t periods_held;            /**< [-] periods applying a HELD command */
  int64_t periods_zero;            /**< [-] periods at zero */
  int64_t max_age_applied_periods; /**< [periods] oldest command applied, in periods (0 before any) */
  int64_t max_age_applied_ns;      /**< [ns] oldest command applied, in wall time (0 before any) */
} command_guard_counts;

/** One slot of the ring: the publication time of sensor sample @c step (-1: never written). */
typedef struct command_guard_pub {
  int64_t step;   /**< [-] sample whose time this slot holds */
  int64_t pub_ns; /**< [ns] its publication time */
} command_guard_pub;

typedef struct command_guard {
  command_guard_config cfg;
  int64_t bound_ns;                           /**< [ns] (max_age_periods + 1) * period_ns */
  command_guard_pub ring[COMMAND_GUARD_RING]; /**< sample k in slot k % RING */
  int64_t k_sensed;                           /**< [-] newest sample sensed (-1: none) */
  int64_t answered;                           /**< [-] newest step answered (-1: none) */
  bool have_held;                             /**< [-] a valid command is held */
  int64_t held_step;                          /**< [-] its step */
  double held_applied;                        /**< [N] its applied value */
  double held_issued;                         /**< [N] its issued value */
  bool safe;                                  /**< [-] the safe state: zero from now on */
  command_guard_counts counts;
} command_guard;

/** @return DOCK_OK, or DOCK_ERR_BAD_PARAM naming the bad field (then @p g is untouched). */
int command_guard_init(command_guard *g, const command_guard_config *cfg, dock_error *err);
/** Back to the state after init: nothing sensed, nothing held or answered, not safe, counts zero. */
void command_guard_reset(command_guard *g);
/**
 * The sensor sample of step @p k was published at @p pub_ns [ns]. k increases by one each
 * call; a negative, repeated or older k is ignored (the first time of a step stands).
 */
void command_guard_sensed(command_guard *g, int64_t k, int64_t pub_ns);
/**
 * A command of @p step with values @p applied and @p issued [N], received while the newest
 * published sensor sample is @p k_now. Any int64 step is safe to pass.
 */
command_guard_verdict command_guard_offer(command_guard *g, int64_t k_now, int64_t step, double applied, double issued);
/**
 * True once step @p k, or a later one, was answered (accepted, or refused for its value):
 * no command of step k can be accepted any more, so a lockstep plant may run period k.
 */
bool command_guard_answered(const command_guard *g, int64_t k);
/** What the actuator applies over period @p k, decided at @p now_ns [ns]; counted. */
void command_guard_select(command_guard *g, int64_t k, int64_t now_ns, command_guard_output *out);
/** The writer was lost: the safe state, zero from now on. */
void command_guard_writer_lost(command_guard *g);
/**
 * The writer is alive (again). With resume_after_loss the safe state ends and the command held
 * before the loss is dropped; without it the safe state stays. Outside the safe state: no effect.
 */
void command_guard_writer_alive(command_guard *g);
/** The publication time of sensor sample @p step, if it is still in the ring (any int64 step is safe). */
bool command_guard_published_at(const command_guard *g, int64_t step, int64_t *pub_ns);
bool command_guard_safe(const command_guard *g);
/**
 * The valid command held (the newest accepted, until writer_alive() drops it after a loss), applied
 * or not: @p step gets its step [-] and @p applied its applied value [N], -1 and 0 when none is
 * held; either may be NULL. @return whether one is held.
 */
bool command_guard_held(const command_guard *g, int64_t *step, double *applied);
const command_guard_counts *command_guard_counts_of(const command_guard *g);
const char *command_guard_verdict_name(command_guard_verdict v);
const char *command_guard_source_name(command_guard_source s);

#ifdef __cplusplus
}
#endif
#endif
