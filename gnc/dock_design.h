/**
 * @file dock_design.h
 * @brief The approach planner's analysis: the design quantities of docs/model.md, section 8
 *        (paper section III) and the commanded approach velocity.
 *
 * Pure functions of a finalized dock_params: no I/O, no globals.
 */
#ifndef DOCK_DESIGN_H
#define DOCK_DESIGN_H

#include <stdbool.h>

#include "dock_params.h"
#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct dock_design {
  double mu_i;           /**< [kg] m2 m3 / (m2 + m3), eq. 11 */
  double mu_c;           /**< [kg] m1 m2 / (m1 + m2), eq. 5 */
  double mu_t;           /**< [kg] m3 m4 / (m3 + m4), eq. 27 */
  double m_c, m_t;       /**< [kg] Chaser and Target parent masses */
  double m_i_ef;         /**< [kg] m_c m_t / (m_c + m_t), eq. 20 */
  double e_I;            /**< [-] mu_i / m_i_ef, eq. 23 */
  double U_post_ratio;   /**< [-] U+/U- = 1 - (1 + e*) e_I, eq. 21-22 */
  double t_imp;          /**< [s] pi sqrt(mu_i / K_i), eq. 10 */
  double K_i;            /**< [N/m] contact stiffness in force */
  double U_min;          /**< [m/s] eq. 28 as printed (sqrt(k_ty / mu_t)) */
  double U_min_anchored; /**< [m/s] eq. 28 with the pawl anchored to the base (sqrt(k_ty / m3)) */
  double U_cmd;          /**< [m/s] max(U_min, U_min_anchored) * U_margin */
  double U_planned;      /**< [m/s] the approach velocity the run will use: U if given, else U_cmd */
  double m_f, k_f, b_f;  /**< [kg], [N/m], [N s/m] impedance filter, b_f by eq. 29 unless given */
  double k_p, k_d;       /**< [N/m], [N s/m] controller gains, eq. 7 */
  double omega_cl;       /**< [rad/s] sqrt(k_f / m_f) */
  double t_settle;       /**< [s] 2 % settling time of the critically damped loop, 5.83 / omega_cl */
  double m2_for_e_I;     /**< [kg] probe mass giving e_I = e_I_wanted (inverse of eq. 23); NAN if none */
  bool req1_ok;          /**< e_I < 1/2: the Chaser goes on after impact 1 */
  bool req2_ok;          /**< planned velocity >= max(U_min, U_min_anchored) */
} dock_design;

/** Compute every design quantity of @p prm (finalized). */
int dock_design_compute(const dock_params *prm, dock_design *d, dock_error *err);

/** e_I (eq. 23) for masses m1..m4 [kg]. */
double dock_design_e_I(double m1, double m2, double m3, double m4);

/**
 * The probe mass m2 [kg] that gives e_I = @p e_I_wanted for m1, m3, m4 [kg] (eq. 23 solved
 * for m2). e_I(m2) is not monotone in general: above m3 / (m3 + m4) it can be reached twice
 * (the smaller, lighter probe is returned) or never.
 * @return DOCK_OK, DOCK_ERR_BAD_PARAM (a mass not positive, e_I_wanted outside (0, 1)), or
 *         DOCK_ERR_NUMERIC if no positive m2 gives that e_I (the message gives the peak e_I).
 */
int dock_design_m2_for_e_I(double m1, double m3, double m4, double e_I_wanted, double *m2, dock_error *err);

/**
 * [-] The 2 % settling time of a critically damped 2nd-order loop in units of 1/omega: the root
 * s of (1 + s) e^{-s} = 0.02 (about 5.834), solved by Newton. t_settle = this / omega_cl.
 */
double dock_design_settling_constant(void);

/** [m/s] The velocity the 2nd requirement asks for: max(U_min, U_min_anchored). */
double dock_design_U_required(const dock_design *d);

/**
 * Plan the approach at @p U [m/s] instead (a simulation search's U_cmd, dock-design --refine or
 * --robust, when the scenario gives no U): U_planned and the 2nd requirement follow it.
 */
void dock_design_plan_at(dock_design *d, double U);

#ifdef __cplusplus
}
#endif
#endif
