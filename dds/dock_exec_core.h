/**
 * @file dock_exec_core.h
 * @brief The executor's decisions, as a pure library: no DDS call, no clock, no I/O. Each takes
 *        the state it judges, the event and the time, and returns a verdict that dock_exec.c acts
 *        on (logs, health, FaultReport). Tested beside it (test_dock_exec_core.c).
 */
#ifndef DOCK_EXEC_CORE_H
#define DOCK_EXEC_CORE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Floods: more samples on an input than the control periods that passed warrant ----
 * In a window of DOCK_FLOOD_WINDOW_NS an input may bring per_period samples per control period of
 * the node (its pacer's steps, or the plant's own) plus DOCK_FLOOD_SLACK; lockstep may run far
 * faster than real time, so the bound counts periods, not seconds. Another docking's samples get
 * no share per period (per_period 0): partitions keep the dockings apart, so any sample of another
 * docking in ours comes from a writer that speaks for a docking it is not in. */
#define DOCK_FLOOD_WINDOW_NS 100000000LL /**< [ns] */
#define DOCK_FLOOD_PER_PERIOD 4          /**< [-] samples of an input per control period */
#define DOCK_FLOOD_SLACK 64              /**< [-] samples a window may bring beyond those */

typedef struct dock_flood_window {
  int64_t start_ns;    /**< [ns] monotonic start of the window (0: none yet) */
  int64_t samples;     /**< [-] counted in it */
  int64_t start_clock; /**< [-] the node's control period at its start */
  bool flooding;       /**< a flood is being reported (until a window within the bound) */
} dock_flood_window;

typedef enum dock_flood_verdict {
  DOCK_FLOOD_NONE = 0, /**< nothing to report */
  DOCK_FLOOD_BEGINS,   /**< over the bound: report it (once per episode) */
  DOCK_FLOOD_ENDS      /**< a whole window within the bound after a flood */
} dock_flood_verdict;

/** [-] the samples allowed in @p w at control period @p clock_step. */
int64_t dock_flood_allowed(const dock_flood_window *w, int64_t clock_step, int per_period);

/**
 * Judge @p w after @p samples more were counted at @p now_ns, control period @p clock_step.
 * @p allowed (may be NULL) gets the bound it was judged against. The first judgement of a zeroed
 * window opens it at @p now_ns; a window ends once DOCK_FLOOD_WINDOW_NS have passed since its
 * start, and the next starts at @p now_ns.
 */
dock_flood_verdict dock_flood_judge(dock_flood_window *w, int64_t samples, int64_t now_ns, int64_t clock_step, int per_period,
                                    int64_t *allowed);

/* ---- One writer per topic (DOCK_IN_ONE_WRITER), bound to the participant proven in its role ----
 * A command or status topic obeys only the writers of one participant: the one whose ComponentHealth
 * said RUNNING in the role that writes the topic while it had that role's endpoint matched (the
 * start gate's proof; under DDS Security the role's identity). Never the first writer heard: a
 * writer present before the run, or one that joins after a lapse, is refused however early it
 * speaks. The binding moves only to a participant that proves itself in the role after the bound
 * one left the role or its writer lapsed (a restarted component, re-proven through the same
 * gate), and never to a participant that was in the role beside the bound one when it lapsed.
 * Every writer heard is remembered with its participant (no bound but the process's memory; when
 * the memory cannot grow, no writer is obeyed anew: fail closed), so a writer is looked up once. */
typedef uint64_t dock_writer_id; /**< a writer's instance handle (dds_instance_handle_t); 0: none */
/** A participant's GUID (dds_guid_t's 16 bytes, kept here without the DDS header). */
typedef struct dock_participant_id {
  unsigned char v[16];
} dock_participant_id;

typedef struct dock_pin_seen {
  dock_writer_id writer;
  dock_participant_id participant;
} dock_pin_seen;

typedef struct dock_pin {
  bool bound;                      /**< a participant was proven in the role */
  dock_participant_id participant; /**< that participant */
  bool lapsed;                     /**< its obeyed writer lapsed since it was bound (a successor may be proven) */
  bool gone;                       /**< that writer was unmatched, not only not alive (the caller sets it): the topic counts lost,
                  whatever other writers are alive, until it is back */
  dock_writer_id obeyed;           /**< the bound participant's writer last obeyed: the hot path's test (0: none) */
  dock_pin_seen *seen;             /**< every writer heard, with its participant (malloc'ed; dock_pin_fini frees it) */
  size_t n_seen, cap_seen;
  dock_participant_id *written_off; /**< participants in the role beside the bound one when it lapsed: never bound */
  size_t n_off, cap_off;
  bool full; /**< a memory could not grow: nothing is obeyed or bound anew */
} dock_pin;

typedef enum dock_pin_verdict {
  DOCK_PIN_OBEY = 0,   /**< the writer obeyed */
  DOCK_PIN_OBEY_NEW,   /**< a writer of the bound participant heard for the first time (say so) */
  DOCK_PIN_REFUSE_NEW, /**< refused, for the first time (say so) */
  DOCK_PIN_REFUSE,     /**< refused again */
  DOCK_PIN_UNBOUND,    /**< refused: no participant is proven in the role yet (the caller may look for the proof) */
  DOCK_PIN_KEPT        /**< never from dock_pin_judge: the caller kept the sample until a proof may come */
} dock_pin_verdict;

/** The participant of @p w if it was heard before (no DDS call needed). */
bool dock_pin_lookup(const dock_pin *p, dock_writer_id w, dock_participant_id *participant);
/** A sample from writer @p from of participant @p participant. */
dock_pin_verdict dock_pin_judge(dock_pin *p, dock_writer_id from, const dock_participant_id *participant);

typedef enum dock_bind_verdict {
  DOCK_BIND_SAME = 0,   /**< the bound participant again */
  DOCK_BIND_FIRST,      /**< the first proof: bound (say so) */
  DOCK_BIND_SUCCESSOR,  /**< the bound one left the role or lapsed: the new one is bound (a restart; say so) */
  DOCK_BIND_CONFLICT,   /**< another participant while the bound one holds the role: refused (say so) */
  DOCK_BIND_WRITTEN_OFF /**< a participant written off at a lapse, or the memory is full: refused */
} dock_bind_verdict;

/** A participant proved itself in the role (RUNNING from it while in the role); @p bound_in_role:
 * the bound participant still has an endpoint in the role (ignored when none is bound). */
dock_bind_verdict dock_pin_offer(dock_pin *p, const dock_participant_id *participant, bool bound_in_role);
/** True if @p participant could still be bound: none is bound or the bound one lapsed, and it
 * was not written off (a sample of its may be kept for the proof). */
bool dock_pin_may_bind(const dock_pin *p, const dock_participant_id *participant);
/** The obeyed writer lapsed (not alive, or gone): each of the @p n participants in the role now,
 * other than the bound one, is written off; the binding stays (its writer may come back). */
void dock_pin_lapsed(dock_pin *p, const dock_participant_id *in_role, int n);
void dock_pin_fini(dock_pin *p);

/* ---- The pacing input: its writer gone, back, or silent ---- */
typedef struct dock_pacer_watch {
  bool started;    /**< a pacing sample came */
  bool ended;      /**< its instance was disposed and all of it taken: the run is over */
  int64_t last_ns; /**< [ns] monotonic: its newest sample */
  int64_t gone_ns; /**< [ns] monotonic: its writer unmatched since (0: it is not) */
} dock_pacer_watch;

typedef enum dock_pacer_verdict {
  DOCK_PACER_OK = 0,
  DOCK_PACER_BACK,     /**< its writer is back after vanishing (say so) */
  DOCK_PACER_VANISHED, /**< its writer just vanished: it has the rejoin time to come back (say so) */
  DOCK_PACER_LEFT,     /**< gone for longer than the rejoin time: the run is lost */
  DOCK_PACER_SILENT    /**< no sample for longer than the timeout: the run is lost */
} dock_pacer_verdict;

/** Judge the pacer at @p now_ns: @p writer_gone (its writer is unmatched now; ignored before the
 * first sample and after the end), the timeouts [s] before and after its first sample, the time
 * [ns] a vanished writer has to come back. While the writer is away, silence is its absence. */
dock_pacer_verdict dock_pacer_judge(dock_pacer_watch *w, bool writer_gone, int64_t now_ns, double startup_timeout_s,
                                    double step_timeout_s, int64_t rejoin_ns);

/* ---- Holding a pacing sample until its sender can hear our answers (dock_answer_gate.h) ---- */
typedef enum dock_hold_verdict {
  DOCK_HOLD_ANSWER = 0, /**< answer it */
  DOCK_HOLD_RELEASED,   /**< answer it: the sender hears us again after a hold (say so) */
  DOCK_HOLD_BEGINS,     /**< hold it: the first round of a hold (say so) */
  DOCK_HOLD_GOES_ON,    /**< hold it */
  DOCK_HOLD_GIVES_UP    /**< answer it anyway: held longer than the rejoin time; stop holding */
} dock_hold_verdict;

/** @p held_since_ns: 0, or when the hold began (updated); @p gate_open: the sender reads every answer. */
dock_hold_verdict dock_hold_judge(int64_t *held_since_ns, bool gate_open, int64_t now_ns, int64_t rejoin_ns);

/* ---- A newly matched writer's history is no flood ----
 * A writer matched anew (a restarted peer, a rebuilt proxy) may bring its durable history, at most
 * a sample per step so far and the newest again: those samples are spared the flood count for
 * DOCK_HISTORY_GRACE_NS after the match (a sanitized build took 150 ms over the 1150 of a
 * restarted monitor). */
#define DOCK_HISTORY_GRACE_NS 3000000000LL /**< [ns] */

typedef struct dock_history_allowance {
  int64_t writers_matched; /**< [-] writers matched so far (total_count) */
  int64_t samples;         /**< [-] samples a newly matched writer's history may still bring */
  int64_t until_ns;        /**< [ns] monotonic: the allowance ends then */
} dock_history_allowance;

/** @p got samples were taken at @p now_ns, control period @p clock_step, with @p matched_total
 * writers matched so far: @return how many of them are a new writer's history (not counted). */
int64_t dock_history_spare(dock_history_allowance *a, int64_t matched_total, int64_t clock_step, int64_t now_ns, int64_t got);

#ifdef __cplusplus
}
#endif
#endif
