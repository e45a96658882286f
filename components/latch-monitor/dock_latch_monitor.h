/**
 * @file dock_latch_monitor.h
 * @brief The latch monitor: contact episodes, capture and the verdict (docs/model.md, section 6).
 *
 * It sees only what the Target's latch sensors and the relative-navigation sensor report:
 * time-tagged edges (contact begin/end, capture, model limit), the penetration p, the pawl
 * position y3 and the Chaser-minus-Target centre-of-mass velocity at those edges and at
 * each sample, and the located local maxima of p and y3. Pure C: no I/O, no globals.
 */
#ifndef DOCK_LATCH_MONITOR_H
#define DOCK_LATCH_MONITOR_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum dock_latch_obs_kind {
  DOCK_LATCH_OBS_SAMPLE = 0, /**< the regular sample at t = k dt */
  DOCK_LATCH_OBS_CONTACT_BEGIN,
  DOCK_LATCH_OBS_CONTACT_END,
  DOCK_LATCH_OBS_CAPTURE,
  DOCK_LATCH_OBS_MODEL_LIMIT,
  DOCK_LATCH_OBS_P_MAX,
  DOCK_LATCH_OBS_Y3_MAX
} dock_latch_obs_kind;

/** One observation, in time order. */
typedef struct dock_latch_obs {
  dock_latch_obs_kind kind;
  double t;     /**< [s] */
  double p;     /**< [m] penetration x2 - x3 */
  double y3;    /**< [m] pawl position (open when >= 0) */
  double u_rel; /**< [m/s] Chaser minus Target CoM velocity */
} dock_latch_obs;

typedef enum dock_latch_verdict {
  DOCK_LATCH_VERDICT_PENDING = 0,
  DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT,
  DOCK_LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS,
  DOCK_LATCH_VERDICT_REBOUND,
  DOCK_LATCH_VERDICT_NO_CAPTURE,
  DOCK_LATCH_VERDICT_MODEL_LIMIT
} dock_latch_verdict;

const char *dock_latch_verdict_name(dock_latch_verdict v);

/** The summary quantities; a field whose `has_` flag is false is null in summary.json. */
typedef struct dock_latch_summary {
  dock_latch_verdict verdict;
  bool latched;
  int contacts;              /**< [-] contact episodes (impacts) in FREE */
  int contacts_before_latch; /**< [-] impacts up to capture (0 if not latched) */
  bool has_t_latch;
  double t_latch; /**< [s] capture instant */
  bool has_t_first_contact;
  double t_first_contact; /**< [s] onset of impact 1 */
  bool has_t_first_end;
  double t_first_end; /**< [s] end of impact 1 */
  bool has_y3_peak;
  double y3_peak_after_first_impact; /**< [m] */
  bool has_u_rel_pre;
  double U_rel_pre; /**< [m/s] just before impact 1 */
  bool has_u_rel_post;
  double U_rel_post_first; /**< [m/s] just after impact 1 */
  double max_penetration;  /**< [m] largest p over the run, 0 if never > 0 */
  bool has_t_model_limit;
  double t_model_limit; /**< [s] */
} dock_latch_summary;

typedef struct dock_latch_monitor {
  double settle_time; /**< [s] the run ends at the last sample <= t_latch + settle_time */
  dock_latch_summary s;
  bool in_contact;
  bool ended;
  double t_last; /**< [s] time of the last observation */
} dock_latch_monitor;

/** @p settle_time [s] >= 0. */
int dock_latch_monitor_init(dock_latch_monitor *m, double settle_time, dock_error *err);
void dock_latch_monitor_reset(dock_latch_monitor *m);
/**
 * Feed one observation. Observations must come in time order.
 * @return DOCK_OK, DOCK_ERR_BAD_INPUT (NaN field, time going back), DOCK_ERR_STATE (after the end).
 */
int dock_latch_monitor_observe(dock_latch_monitor *m, const dock_latch_obs *o);
/**
 * True when sample @p k (at k dt [s]) is the last one the run needs: the last sample at or
 * before capture + settle_time, or the model limit was reached.
 */
bool dock_latch_monitor_run_complete(const dock_latch_monitor *m, int64_t k, double dt);
/** Close the run at @p t_end [s] and fix the verdict. */
void dock_latch_monitor_finish(dock_latch_monitor *m, double t_end);
const dock_latch_summary *dock_latch_monitor_summary(const dock_latch_monitor *m);

#ifdef __cplusplus
}
#endif
#endif
