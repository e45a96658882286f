/**
 * @file dock_limits.h
 * @brief The user's limits on a run (issue 15, item 5): U_max, stroke_max and F_c_max, each
 *        checked and reported as OK or FAILS.
 *
 * U_max bounds the approach velocity U the run flies (given or planned); stroke_max bounds the
 * arm's travel from its rest, |x2 - x1 - L0|, either way; F_c_max is the actuator's limit, where
 * the impedance law saturates: a run whose command reached it FAILS (the law the design assumes
 * no longer holds). U_max and stroke_max default to +inf, "no limit". Pure C: dock-sim's
 * summary.json (and the recorder's alike), dock-design and dock-explore montecarlo call it.
 */
#ifndef DOCK_LIMITS_H
#define DOCK_LIMITS_H

#include <stdbool.h>
#include <stddef.h>

#include "dock_loads.h"
#include "dock_params.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum dock_limit_state {
  DOCK_LIMIT_NONE = 0, /**< no limit given (+inf) */
  DOCK_LIMIT_OK = 1,
  DOCK_LIMIT_FAILS = 2,
  DOCK_LIMIT_UNCHECKED = 3 /**< the quantity is not known: no run (loads without a row) */
} dock_limit_state;

enum { DOCK_LIMIT_U, DOCK_LIMIT_STROKE, DOCK_LIMIT_F_C, DOCK_N_LIMITS };

typedef struct dock_limit {
  const char *name;     /**< the parameter: "U_max", "stroke_max", "F_c_max" */
  const char *quantity; /**< what it bounds, e.g. "arm travel |x2 - x1 - L0|" */
  const char *unit;
  double value;    /**< [unit] the run's value (NaN when unchecked) */
  double limit;    /**< [unit] the parameter's value (+inf: none) */
  bool saturating; /**< the limit is reached, not passed (F_c_max: the law clamps there) */
  dock_limit_state state;
} dock_limit;

/** The three limits of a run flown at @p U [m/s] with @p loads (NULL: before any run). */
void dock_limits_check(const dock_params *p, double U, const dock_loads *loads, dock_limit out[DOCK_N_LIMITS]);
/** "OK", "FAILS", "no limit", "not checked". */
const char *dock_limit_state_name(dock_limit_state s);
/** One line for a person, e.g. "FAILS: arm travel |x2 - x1 - L0| = 0.42 m > 0.3 m" (into @p buf). */
void dock_limit_format(const dock_limit *l, char *buf, size_t len);
/** No limit of @p l FAILS. */
bool dock_limits_ok(const dock_limit l[DOCK_N_LIMITS]);

#ifdef __cplusplus
}
#endif
#endif
