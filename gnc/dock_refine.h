/**
 * @file dock_refine.h
 * @brief The simulation-verified approach plan: the lowest approach velocity that latches at
 *        the first impact (dock-design --refine), and the lowest whose first-impact latch
 *        probability under dispersions is at least P (dock-design --robust P).
 *
 * The search (docs/explore.md): the set of velocities that latch at impact 1 need not be an
 * interval (a latch window can close again at higher U), so a bisection on the whole range
 * could converge on any transition. The range [scan_lo, scan_hi] x U_req (U_req = the larger
 * eq. 28 velocity) is scanned upward on n_scan evenly spaced velocities; the first one that
 * latches and the one before it bracket the lowest transition, which bisection narrows to
 * tol. A latch window narrower than the scan step can be missed; a scenario that already
 * latches at the lowest scanned velocity is reported as at_floor (the lowest is below the scan).
 * Pure C, usable from dock-gnc: no I/O, no globals. It runs the in-process simulation
 * (sim/dock_run), not the explorer; the Monte Carlo variant (--robust) is explore/dock_robust.h.
 */
#ifndef DOCK_REFINE_H
#define DOCK_REFINE_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_params.h"
#include "dock_plant.h"
#include "dock_status.h"

struct dock_dispersion; /* explore/dock_explore.h: only --robust (explore/dock_robust.h) reads it */

#ifdef __cplusplus
extern "C" {
#endif

typedef struct dock_refine_opts {
  double scan_lo, scan_hi; /**< [-] scan range as factors of U_req (default 0.1, 4) */
  int n_scan;              /**< [-] scanned velocities (default 40) */
  double tol;              /**< [m/s] final bracket width (default 1e-4) */
  /* --robust only */
  const struct dock_dispersion *disp;
  int n_disp;
  long runs; /**< [-] Monte Carlo runs per velocity (default 200) */
  uint64_t seed;
  double P;    /**< [-] wanted first-impact latch probability, (0, 1] */
  int threads; /**< [-] worker threads for --robust (default 1) */
} dock_refine_opts;

/** Defaults listed above. */
void dock_refine_opts_defaults(dock_refine_opts *o);

typedef struct dock_refine_result {
  bool found;              /**< a first-impact latch was found in the scan */
  bool at_floor;           /**< the lowest scanned velocity already latches */
  double U_first;          /**< [m/s] lowest velocity found that latches (the bracket's upper end) */
  double U_below;          /**< [m/s] a velocity that does not, U_first - U_below <= tol (NAN at_floor) */
  double U_req;            /**< [m/s] max(eq. 28 as printed, anchored) */
  double U_cmd;            /**< [m/s] U_first * U_margin (NAN if not found) */
  double P_first, P_below; /**< [-] --robust: the probabilities at U_first and U_below */
  long runs;               /**< [-] simulations done */
  long errors;             /**< [-] runs the core libraries refused mid-way (counted as not latched) */
} dock_refine_result;

/**
 * Lowest first-impact latch velocity of @p prm (finalized; its U is ignored). @p pl: scratch plant.
 */
int dock_refine_first_latch(const dock_params *prm, const dock_refine_opts *o, dock_plant *pl, dock_refine_result *r,
                            dock_error *err);

/** Does the scenario @p p (U set) pass? @p P receives its latch probability (NAN if none). */
typedef int (*dock_refine_judge)(void *ctx, const dock_params *p, bool *pass, double *P, long *runs, long *errors,
                                 dock_error *err);

/** The scan-then-bisect search of the lowest velocity that @p judge passes (--refine, --robust). */
int dock_refine_search(const dock_params *prm, const dock_refine_opts *o, dock_refine_judge judge, void *ctx,
                       dock_refine_result *r, dock_error *err);

/**
 * Whether @p prm latches at the first impact (a run stopped as soon as impact 2 begins), its
 * controller configured from @p design (NULL: from @p prm; see dock_run_designed).
 */
int dock_refine_latches_first(const dock_params *prm, const dock_params *design, dock_plant *pl, bool early_stop,
                              bool *first_latch, dock_error *err);

/**
 * The approach velocity a run uses when the scenario asks for `plan = refine` and gives no U:
 * dock_refine_first_latch() with the default options, times U_margin. @p refined is false (and
 * @p U untouched) for any other scenario. dock-sim and dock-gnc both call this, so the DDS stack
 * flies the very velocity the in-process run does.
 * @return DOCK_OK, or DOCK_ERR_NUMERIC if the scan finds no first-impact latch.
 */
int dock_refine_plan(const dock_params *prm, double *U, bool *refined, dock_error *err);

#ifdef __cplusplus
}
#endif
#endif
