/**
 * @file latch_monitor.h
 * @brief The latch monitor: contact episodes, capture and the verdict (plant-model.md section 5).
 *
 * It sees only what the Target's latch sensors and the relative-navigation sensor report:
 * time-tagged edges (contact begin/end, capture, model limit), the penetration p, the pawl
 * position y3 and the Chaser-minus-Target centre-of-mass velocity at those edges and at
 * each sample, and the located local maxima of p and y3. Pure C: no I/O, no globals.
 */
#ifndef LATCH_MONITOR_H
#define LATCH_MONITOR_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum latch_obs_kind {
  LATCH_OBS_SAMPLE = 0,   /**< the regular sample at t = k dt */
  LATCH_OBS_CONTACT_BEGIN,
  LATCH_OBS_CONTACT_END,
  LATCH_OBS_CAPTURE,
  LATCH_OBS_MODEL_LIMIT,
  LATCH_OBS_P_MAX,
  LATCH_OBS_Y3_MAX
} latch_obs_kind;

/** One observation, in time order. */
typedef struct latch_obs {
  latch_obs_kind kind;
  double t;      /**< [s] */
  double p;      /**< [m] penetration x2 - x3 */
  double y3;     /**< [m] pawl position (open when >= 0) */
  double u_rel;  /**< [m/s] Chaser minus Target CoM velocity */
} latch_obs;

typedef enum latch_verdict {
  LATCH_VERDICT_PENDING = 0,
  LATCH_VERDICT_LATCHED_FIRST_IMPACT,
  LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS,
  LATCH_VERDICT_REBOUND,
  LATCH_VERDICT_NO_CAPTURE,
  LATCH_VERDICT_MODEL_LIMIT
} latch_verdict;

const char *latch_verdict_name(latch_verdict v);

/** The summary quantities; a field whose `has_` flag is false is null in summary.json. */
typedef struct latch_summary {
  latch_verdict verdict;
  bool latched;
  int contacts;               /**< [-] contact episodes (impacts) in FREE */
  int contacts_before_latch;  /**< [-] impacts up to capture (0 if not latched) */
  bool has_t_latch;         double t_latch;          /**< [s] capture instant */
  bool has_t_first_contact; double t_first_contact;  /**< [s] onset of impact 1 */
  bool has_t_first_end;     double t_first_end;      /**< [s] end of impact 1 */
  bool has_y3_peak;         double y3_peak_after_first_impact; /**< [m] */
  bool has_u_rel_pre;       double U_rel_pre;        /**< [m/s] just before impact 1 */
  bool has_u_rel_post;      double U_rel_post_first; /**< [m/s] just after impact 1 */
  double max_penetration;     /**< [m] largest p over the run, 0 if never > 0 */
  bool has_t_model_limit;   double t_model_limit;    /**< [s] */
} latch_summary;

typedef struct latch_monitor {
  double settle_time;   /**< [s] the run ends at the last sample <= t_latch + settle_time */
  latch_summary s;
  bool in_contact;
  bool ended;
  double t_last;        /**< [s] time of the last observation */
} latch_monitor;

/** @p settle_time [s] >= 0. */
int latch_monitor_init(latch_monitor *m, double settle_time, dock_error *err);
void latch_monitor_reset(latch_monitor *m);
/**
 * Feed one observation. Observations must come in time order.
 * @return DOCK_OK, DOCK_ERR_BAD_INPUT (NaN field, time going back), DOCK_ERR_STATE (after the end).
 */
int latch_monitor_observe(latch_monitor *m, const latch_obs *o);
/**
 * True when sample @p k (at k dt [s]) is the last one the run needs: the last sample at or
 * before capture + settle_time, or the model limit was reached.
 */
bool latch_monitor_run_complete(const latch_monitor *m, int64_t k, double dt);
/** Close the run at @p t_end [s] and fix the verdict. */
void latch_monitor_finish(latch_monitor *m, double t_end);
const latch_summary *latch_monitor_summary(const latch_monitor *m);

#ifdef __cplusplus
}
#endif
#endif
