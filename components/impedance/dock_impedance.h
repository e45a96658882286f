/**
 * @file dock_impedance.h
 * @brief The discrete impedance controller (docs/model.md, section 5; paper eq. 3-7).
 *
 * F_c = -k_p d - k_d (v2 - v1) + mu_c (1/m2 - 1/m_f) F_ix_measured,  d = x2 - x1 - L0,
 * k_p = k_f mu_c / m_f, k_d = b_f mu_c / m_f. The command is limited to |F_c| <= F_c_max,
 * held over the period (zero-order hold) and applied control_delay_steps periods late;
 * before the first delayed command arrives the actuator applies zero force.
 *
 * Inputs are what sensors on the Chaser measure: the joint encoder (probe extension and
 * rate relative to the base) and the probe load cell. Pure C: no I/O, no globals.
 */
#ifndef DOCK_IMPEDANCE_H
#define DOCK_IMPEDANCE_H

#include <stdint.h>

#include "dock_params.h"
#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define DOCK_IMPEDANCE_MAX_DELAY 1000

typedef struct dock_impedance_config {
  double k_p;      /**< [N/m] position gain, eq. 7 */
  double k_d;      /**< [N s/m] rate gain, eq. 7 */
  double k_force;  /**< [-] force-sensor gain mu_c (1/m2 - 1/m_f) with a load cell; 0 without one (then m_f = m2) */
  double L0;       /**< [m] probe rest extension */
  double F_c_max;  /**< [N] command limit (+inf: none) */
  int delay_steps; /**< [-] transport/compute delay in periods */
} dock_impedance_config;

/** One sample of the Chaser's own sensors. */
typedef struct dock_impedance_input {
  double extension;      /**< [m] x2 - x1, joint encoder */
  double extension_rate; /**< [m/s] v2 - v1, joint encoder */
  double F_ix;           /**< [N] probe load cell */
} dock_impedance_input;

typedef struct dock_impedance {
  dock_impedance_config cfg;
  double pending[DOCK_IMPEDANCE_MAX_DELAY + 1]; /**< [N] issued, not yet applied (ring) */
  int64_t step;                                 /**< [-] samples taken since reset */
} dock_impedance;

/**
 * Gains from the design values that the flight software holds (eq. 5, 7, 29): in a study these
 * are the nominal scenario, not the dispersed truth the plant runs. The force term needs
 * load_cell = ideal; without a load cell m_f must equal m2 (DOCK_ERR_BAD_PARAM otherwise).
 */
int dock_impedance_config_from_params(const dock_params *prm, dock_impedance_config *cfg, dock_error *err);
int dock_impedance_init(dock_impedance *c, const dock_impedance_config *cfg, dock_error *err);
void dock_impedance_reset(dock_impedance *c);
/**
 * Take one sample: compute the command issued now (@p F_c_issued) and the command the
 * actuator applies over the coming period (@p F_c_applied).
 * @return DOCK_OK or DOCK_ERR_BAD_INPUT (NaN/infinite input; no command is issued).
 */
int dock_impedance_step(dock_impedance *c, const dock_impedance_input *in, double *F_c_issued, double *F_c_applied);

#ifdef __cplusplus
}
#endif
#endif
