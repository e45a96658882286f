/**
 * @file dock_guidance.h
 * @brief The guided approach (docs/model.md, section 6): GNC thrusts the Chaser base from a
 *        standoff up to the commanded approach velocity, cuts thrust before contact so the
 *        impact is free-floating, holds after a latch and backs away after a rebound.
 *
 * Inputs are what the relative-navigation sensor and the latch monitor give: the gap from
 * the probe tip to latch point A, the Chaser-minus-Target centre-of-mass velocity, and the
 * latch state. Pure C: no I/O, no globals.
 */
#ifndef DOCK_GUIDANCE_H
#define DOCK_GUIDANCE_H

#include "dock_params.h"
#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum dock_guidance_mode {
  DOCK_GUIDANCE_ACCELERATE = 0, /**< velocity loop towards U_cmd */
  DOCK_GUIDANCE_COAST,          /**< thrust cut at thrust_cutoff: the impact is free-floating */
  DOCK_GUIDANCE_HOLD,           /**< latched: no thrust, the joined stack drifts together */
  DOCK_GUIDANCE_BACK_AWAY,      /**< rebound or no capture: retreat at U_cmd / 2 */
  DOCK_GUIDANCE_STATION_KEEP    /**< back at the standoff: null the relative velocity */
} dock_guidance_mode;

const char *dock_guidance_mode_name(dock_guidance_mode m);

typedef enum dock_guidance_latch_state {
  DOCK_GUIDANCE_LATCH_PENDING = 0, /**< no verdict yet */
  DOCK_GUIDANCE_LATCH_LATCHED,     /**< captured */
  DOCK_GUIDANCE_LATCH_FAILED       /**< rebound seen, or the run ended without capture */
} dock_guidance_latch_state;

/** What GNC is told of the latch from the latch monitor's summary: latched, rebound seen
 *  (@p has_u_rel_post and @p U_rel_post_first < 0 [m/s]), or pending. The in-process run and
 *  dock-gnc both call it, so they tell guidance the same. */
dock_guidance_latch_state dock_guidance_latch_from_summary(bool latched, bool has_u_rel_post, double U_rel_post_first);

typedef struct dock_guidance_config {
  double U_cmd;         /**< [m/s] commanded approach velocity */
  double m_c;           /**< [kg] Chaser mass m1 + m2 */
  double v_gain;        /**< [1/s] velocity loop bandwidth */
  double thrust_max;    /**< [N] thrust limit */
  double thrust_cutoff; /**< [m] gap at which thrust is cut */
  double standoff;      /**< [m] gap to retreat to */
} dock_guidance_config;

typedef struct dock_guidance_input {
  double gap;   /**< [m] x3 - x2, relative navigation */
  double u_rel; /**< [m/s] Chaser minus Target CoM velocity, relative navigation */
  dock_guidance_latch_state latch;
} dock_guidance_input;

typedef struct dock_guidance {
  dock_guidance_config cfg;
  dock_guidance_mode mode;
} dock_guidance;

/** Configuration from the scenario and the planned approach velocity @p U_cmd [m/s]. */
int dock_guidance_config_from_params(const dock_params *prm, double U_cmd, dock_guidance_config *cfg, dock_error *err);
int dock_guidance_init(dock_guidance *g, const dock_guidance_config *cfg, dock_error *err);
void dock_guidance_reset(dock_guidance *g);
/** One sample: the thrust on body 1 [N] held over the coming period. DOCK_ERR_BAD_INPUT on NaN. */
int dock_guidance_step(dock_guidance *g, const dock_guidance_input *in, double *F_thr);

#ifdef __cplusplus
}
#endif
#endif
