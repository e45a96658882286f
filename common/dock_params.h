/**
 * @file dock_params.h
 * @brief The scenario: every parameter of a docking run, its unit, default and valid range.
 *
 * One table (dock_params.c) is the single definition of each parameter: the INI parser,
 * the `--set NAME=VALUE` overrides, the validation, `--help-params` and docs/parameters.md
 * all read it. Defaults are the paper's case F (docs/model.md, section 9).
 *
 * Lifecycle: dock_params_defaults() -> dock_params_load_file() / dock_params_set() any
 * number of times -> dock_params_finalize() (cross-checks and derived values). Only a
 * finalized dock_params may be given to the libraries.
 */
#ifndef DOCK_PARAMS_H
#define DOCK_PARAMS_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum dock_contact_model {
  DOCK_CONTACT_KV = 0, /**< Kelvin-Voigt, linear spring-damper (eq. 8-9) */
  DOCK_CONTACT_HC = 1  /**< Hunt-Crossley, K p^n (1 + 1.5 (1 - e*) dp / v_in) */
} dock_contact_model;

typedef enum dock_plan {
  DOCK_PLAN_EQ28 = 0,  /**< U_cmd = max(eq. 28 as printed, anchored) * U_margin */
  DOCK_PLAN_REFINE = 1 /**< U_cmd = (lowest first-impact latch velocity by simulation) * U_margin */
} dock_plan;

typedef enum dock_load_cell {
  DOCK_LOAD_CELL_NONE = 0, /**< no force sensor: the law has no force term, so it needs m_f = m2 */
  DOCK_LOAD_CELL_IDEAL = 1 /**< a probe load cell: the measured contact force (plus its bias) feeds eq. 5 */
} dock_load_cell;

typedef enum dock_approach {
  DOCK_APPROACH_COAST = 0, /**< the paper's: Chaser starts at U, no thrust */
  DOCK_APPROACH_GUIDED = 1 /**< Chaser starts at rest at `standoff`; GNC thrusts to U, cuts before contact */
} dock_approach;

/** Parameter identifiers, in table order. */
typedef enum dock_param_id {
  DOCK_DP_m1,
  DOCK_DP_m2,
  DOCK_DP_L0,
  DOCK_DP_x2_0,
  DOCK_DP_x1_0,
  DOCK_DP_stroke_max,
  DOCK_DP_m3,
  DOCK_DP_m4,
  DOCK_DP_k_t,
  DOCK_DP_b_t,
  DOCK_DP_l_t,
  DOCK_DP_k_ty,
  DOCK_DP_b_ty,
  DOCK_DP_r2y,
  DOCK_DP_r3x,
  DOCK_DP_theta_deg,
  DOCK_DP_x3_0,
  DOCK_DP_contact,
  DOCK_DP_K_i,
  DOCK_DP_t_imp,
  DOCK_DP_e_star,
  DOCK_DP_hc_exponent,
  DOCK_DP_m_f,
  DOCK_DP_k_f,
  DOCK_DP_b_f,
  DOCK_DP_dt_control,
  DOCK_DP_control_delay_steps,
  DOCK_DP_F_c_max,
  DOCK_DP_load_cell,
  DOCK_DP_load_cell_bias,
  DOCK_DP_approach,
  DOCK_DP_plan,
  DOCK_DP_U,
  DOCK_DP_U_max,
  DOCK_DP_U_margin,
  DOCK_DP_e_I_wanted,
  DOCK_DP_standoff,
  DOCK_DP_thrust_max,
  DOCK_DP_thrust_cutoff,
  DOCK_DP_v_gain,
  DOCK_DP_T,
  DOCK_DP_settle_time,
  DOCK_DP_COUNT
} dock_param_id;

/** The whole scenario. SI units; the unit of each field is in brackets. */
typedef struct dock_params {
  /* [chaser] */
  double m1;         /**< [kg] Chaser base (bus and lumped arm links) */
  double m2;         /**< [kg] probe */
  double L0;         /**< [m] probe rest offset x2 - x1 */
  double x2_0;       /**< [m] initial probe tip position (coast approach) */
  double x1_0;       /**< [m] initial base position (coast approach; default x2_0 - L0: every spring at rest) */
  double stroke_max; /**< [m] user limit on the arm's travel |x2 - x1 - L0| (default +inf: none) */
  /* [target] */
  double m3;        /**< [kg] drogue with latch */
  double m4;        /**< [kg] Target base */
  double k_t;       /**< [N/m] drogue-base link stiffness */
  double b_t;       /**< [N s/m] drogue-base link damping */
  double l_t;       /**< [m] drogue-base link free length x4 - x3 */
  double k_ty;      /**< [N/m] latch pawl spring */
  double b_ty;      /**< [N s/m] latch pawl damping */
  double r2y;       /**< [m] pawl travel needed to open (pawl rests at y3 = -r2y) */
  double r3x;       /**< [m] penetration at which the model stops being valid (eq. 12) */
  double theta_deg; /**< [deg] drogue cone angle: F_iy = F_ix tan(theta) */
  double x3_0;      /**< [m] initial latch point A position */
  /* [contact] */
  int contact;        /**< [-] dock_contact_model */
  double K_i;         /**< [N/m] contact stiffness (N/m^n for Hunt-Crossley) */
  double t_imp;       /**< [s] impact duration, eq. 10; given instead of K_i */
  double e_star;      /**< [-] coefficient of restitution, (0, 1] */
  double hc_exponent; /**< [-] Hunt-Crossley exponent n */
  /* [impedance] */
  double m_f;              /**< [kg] impedance mass (default: m2) */
  double k_f;              /**< [N/m] impedance stiffness */
  double b_f;              /**< [N s/m] impedance damping (default: critical, eq. 29) */
  double dt_control;       /**< [s] control period (zero-order hold) */
  int control_delay_steps; /**< [-] command applied this many periods late */
  double F_c_max;          /**< [N] actuator force limit (default: unlimited, +inf) */
  int load_cell;           /**< [-] dock_load_cell: whether the controller has a measured contact force */
  double load_cell_bias;   /**< [N] added by the load cell to the true contact force (a truth: the controller assumes 0) */
  /* [approach] */
  int approach;         /**< [-] dock_approach */
  int plan;             /**< [-] dock_plan: how U is planned when not given */
  double U;             /**< [m/s] approach velocity (default: the planner's U_cmd) */
  double U_max;         /**< [m/s] user limit on the approach velocity (default +inf: none) */
  double U_margin;      /**< [-] U_cmd = max(U_min, U_min_anchored) * U_margin */
  double e_I_wanted;    /**< [-] wanted e_I for the probe-mass design (inverse of eq. 23) */
  double standoff;      /**< [m] guided approach: initial gap x3 - x2 */
  double thrust_max;    /**< [N] guided approach: thrust limit on body 1 */
  double thrust_cutoff; /**< [m] guided approach: gap x3 - x2 at which thrust is cut */
  double v_gain;        /**< [1/s] guided approach: velocity loop bandwidth */
  /* [run] */
  double T;           /**< [s] end time */
  double settle_time; /**< [s] time kept after capture */

  bool given[DOCK_DP_COUNT]; /**< set by the file or --set, not defaulted */
  bool finalized;            /**< dock_params_finalize() succeeded */
} dock_params;

typedef enum dock_param_kind { DOCK_PARAM_REAL, DOCK_PARAM_INT, DOCK_PARAM_ENUM } dock_param_kind;

/** One row of the parameter table. */
typedef struct dock_param_info {
  const char *name;    /**< flat name, as in `--set NAME=VALUE` */
  const char *section; /**< INI section it belongs to */
  dock_param_kind kind;
  const char *unit;           /**< SI unit, "-" if dimensionless */
  double min, max;            /**< valid range (REAL, INT) */
  bool min_open, max_open;    /**< range bound excluded */
  const char *const *choices; /**< NULL-terminated names (ENUM) */
  const char *default_text;   /**< the default, in words */
  const char *description;
} dock_param_info;

/** The table row of @p id. */
const dock_param_info *dock_param_info_of(dock_param_id id);
/** Look a parameter up by flat name; returns DOCK_DP_COUNT if unknown. */
dock_param_id dock_param_find(const char *name);

/** Case F defaults; nothing given. */
void dock_params_defaults(dock_params *p);

/**
 * Set one parameter from text. @p where prefixes the error ("file:line" or "--set").
 * @return DOCK_OK, or DOCK_ERR_BAD_PARAM with @p err naming the parameter.
 */
int dock_params_set_text(dock_params *p, const char *name, const char *value, const char *where, dock_error *err);

/** `--set NAME=VALUE`. */
int dock_params_set_assignment(dock_params *p, const char *assignment, dock_error *err);

/**
 * Read an INI scenario file (sections as in the table). Errors name file:line.
 * @return DOCK_OK, DOCK_ERR_IO (missing file) or DOCK_ERR_BAD_PARAM.
 */
int dock_params_load_file(dock_params *p, const char *path, dock_error *err);

/**
 * Cross-checks (x3_0 > x2_0, not both K_i and t_imp) and derived values (K_i from t_imp,
 * m_f = m2, b_f critical) for whatever was not given.
 */
int dock_params_finalize(dock_params *p, dock_error *err);

/** Value of a numeric parameter as a double (ENUM and INT converted). */
double dock_params_get(const dock_params *p, dock_param_id id);
/** Set parameter @p id to @p v (as its %.17g text, so it reads back bit-exact) and finalize again. */
int dock_params_set_number(dock_params *p, dock_param_id id, double v, dock_error *err);
/** [-] index of the run's last sample: the last k with k dt_control <= T (finalized @p p). */
int64_t dock_params_last_sample(const dock_params *p);
/** Text of a parameter's current value (bit-exact for reals). */
void dock_params_format(const dock_params *p, dock_param_id id, char *buf, size_t len);

/** Write the table as Markdown (docs/parameters.md is generated by this). */
void dock_params_write_markdown(FILE *out);

/** Derived contact quantities shared by plant, controller and planner. */
double dock_mu_i(const dock_params *p); /**< [kg] m2 m3 / (m2 + m3), eq. 11 */
double dock_mu_c(const dock_params *p); /**< [kg] m1 m2 / (m1 + m2), eq. 5 */
/** The impedance gains of eq. 7: @p k_p [N/m] = k_f mu_c / m_f, @p k_d [N s/m] = b_f mu_c / m_f.
 *  The one formula: the planner (dock_design) and the controller (impedance) both call it. */
void dock_impedance_gains(const dock_params *p, double *k_p, double *k_d);
double dock_contact_damping(const dock_params *p); /**< [N s/m] B_i from e_star (KV) */

#ifdef __cplusplus
}
#endif
#endif
