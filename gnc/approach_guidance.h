/**
 * @file approach_guidance.h
 * @brief The guided approach (plant-model.md section 5): GNC thrusts the Chaser base from a
 *        standoff up to the commanded approach velocity, cuts thrust before contact so the
 *        impact is free-floating, holds after a latch and backs away after a rebound.
 *
 * Inputs are what the relative-navigation sensor and the latch monitor give: the gap from
 * the probe tip to latch point A, the Chaser-minus-Target centre-of-mass velocity, and the
 * latch state. Pure C: no I/O, no globals.
 */
#ifndef APPROACH_GUIDANCE_H
#define APPROACH_GUIDANCE_H

#include "dock_params.h"
#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum guidance_mode {
  GUIDANCE_ACCELERATE = 0, /**< velocity loop towards U_cmd */
  GUIDANCE_COAST,          /**< thrust cut at thrust_cutoff: the impact is free-floating */
  GUIDANCE_HOLD,           /**< latched: no thrust, the joined stack drifts together */
  GUIDANCE_BACK_AWAY,      /**< rebound or no capture: retreat at U_cmd / 2 */
  GUIDANCE_STATION_KEEP    /**< back at the standoff: null the relative velocity */
} guidance_mode;

const char *guidance_mode_name(guidance_mode m);

typedef enum guidance_latch_state {
  GUIDANCE_LATCH_PENDING = 0, /**< no verdict yet */
  GUIDANCE_LATCH_LATCHED,     /**< captured */
  GUIDANCE_LATCH_FAILED       /**< rebound seen, or the run ended without capture */
} guidance_latch_state;

/** What GNC is told of the latch from the latch monitor's summary: latched, rebound seen
 *  (@p has_u_rel_post and @p U_rel_post_first < 0 [m/s]), or pending. The in-process run and
 *  dock-gnc both call it, so they tell guidance the same. */
guidance_latch_state guidance_latch_from_summary(bool latched, bool has_u_rel_post, double U_rel_post_first);

typedef struct guidance_config {
  double U_cmd;         /**< [m/s] commanded approach velocity */
  double m_c;           /**< [kg] Chaser mass m1 + m2 */
  double v_gain;        /**< [1/s] velocity loop bandwidth */
  double thrust_max;    /**< [N] thrust limit */
  double thrust_cutoff; /**< [m] gap at which thrust is cut */
  double standoff;      /**< [m] gap to retreat to */
} guidance_config;

typedef struct guidance_input {
  double gap;           /**< [m] x3 - x2, relative navigation */
  double u_rel;         /**< [m/s] Chaser minus Target CoM velocity, relative navigation */
  guidance_latch_state latch;
} guidance_input;

typedef struct guidance {
  guidance_config cfg;
  guidance_mode mode;
} guidance;

/** Configuration from the scenario and the planned approach velocity @p U_cmd [m/s]. */
int guidance_config_from_params(const dock_params *prm, double U_cmd, guidance_config *cfg, dock_error *err);
int guidance_init(guidance *g, const guidance_config *cfg, dock_error *err);
void guidance_reset(guidance *g);
/** One sample: the thrust on body 1 [N] held over the coming period. DOCK_ERR_BAD_INPUT on NaN. */
int guidance_step(guidance *g, const guidance_input *in, double *F_thr);

#ifdef __cplusplus
}
#endif
#endif
