/**
 * @file dock_exec_core.h
 * @brief The executor's decisions, as a pure library: no DDS call, no clock, no I/O. Each takes
 *        the state it judges, the event and the time, and returns a verdict that dock_exec.c acts
 *        on (logs, health, FaultReport). Tested beside it (test_dock_exec_core.c).
 */
#ifndef DOCK_EXEC_CORE_H
#define DOCK_EXEC_CORE_H

#include <stdbool.h>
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
dock_flood_verdict dock_flood_judge(dock_flood_window *w, int64_t samples, int64_t now_ns, int64_t clock_step,
                                    int per_period, int64_t *allowed);

#ifdef __cplusplus
}
#endif
#endif
