/**
 * @file dock_plant.h
 * @brief The impact-docking plant: four bodies on the docking axis, the latch pawl, the
 *        gated contact, capture and the model-validity limit (docs/model.md, sections 1-4, 6).
 *
 * Lifecycle: dock_plant_init() (validate the parameters, precompute the per-phase transition
 * matrices) -> dock_plant_reset() (initial state of the run) -> dock_plant_step() once per control
 * period with the held actuator and thrust commands.
 *
 * Integration. Between switching instants the Kelvin-Voigt plant is linear and
 * time-invariant with a constant (zero-order-held) input, so a period is one exact
 * matrix-exponential step of the augmented state z = [x; F_c; F_thr; 1]. Every instant at
 * which the right-hand side changes form (contact onset and end, the Kelvin-Voigt force
 * reaching zero, capture, p = r3x) is located inside the period by a safeguarded Newton
 * iteration on the exact solution, to better than 1e-12 s, and integration restarts from
 * it. A crossing and its return inside one period are found from the sign of the event
 * function's derivative at both ends. Hunt-Crossley contact phases, which are nonlinear,
 * use classical RK4 sub-steps of 1/1200 of the contact period. See docs/integration.md.
 *
 * No globals, no I/O, no allocation: the caller owns the plant struct.
 */
#ifndef DOCK_PLANT_H
#define DOCK_PLANT_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_params.h"
#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** State vector indices. */
enum { DOCK_PX1, DOCK_PV1, DOCK_PX2, DOCK_PV2, DOCK_PX3, DOCK_PV3, DOCK_PX4, DOCK_PV4, DOCK_PY3, DOCK_PVY3, DOCK_PLANT_NX };
/** Augmented state: the state, the two held inputs and the constant 1. */
enum { DOCK_PZ_FC = DOCK_PLANT_NX, DOCK_PZ_FTHR, DOCK_PZ_ONE, DOCK_PLANT_NZ };

typedef enum dock_plant_mode { DOCK_PLANT_FREE = 0, DOCK_PLANT_CAPTURED = 1 } dock_plant_mode;

/** Phase: which right-hand side is in force. */
typedef enum dock_plant_phase {
  DOCK_PLANT_PHASE_APART = 0,    /**< FREE, no contact force (p <= 0, or pawl open and p < 0) */
  DOCK_PLANT_PHASE_CONTACT = 1,  /**< FREE, inside an episode (p > 0, y3 < 0), contact force > 0 */
  DOCK_PLANT_PHASE_SLACK = 2,    /**< FREE, inside an episode but the damped force has reached zero */
  DOCK_PLANT_PHASE_CAPTURED = 3, /**< CAPTURED, bilateral link */
  DOCK_PLANT_PHASE_COUNT = 4
} dock_plant_phase;

typedef enum dock_plant_event_kind {
  DOCK_PLANT_EV_CONTACT_BEGIN = 0, /**< p rises through 0 with the pawl closed: an impact begins */
  DOCK_PLANT_EV_CONTACT_END,       /**< p falls through 0: the impact ends */
  DOCK_PLANT_EV_FORCE_ZERO,        /**< the damped contact force reaches 0 inside an episode */
  DOCK_PLANT_EV_FORCE_RESUME,      /**< ... and becomes positive again */
  DOCK_PLANT_EV_CAPTURE,           /**< p >= 0 and y3 >= 0 in FREE: the probe is held */
  DOCK_PLANT_EV_MODEL_LIMIT,       /**< p reaches r3x: the run ends */
  DOCK_PLANT_EV_P_MAX,             /**< a local maximum of p (located, for max_penetration) */
  DOCK_PLANT_EV_Y3_MAX,            /**< a local maximum of y3 (located, for the pawl peak) */
  DOCK_PLANT_EV_KIND_COUNT
} dock_plant_event_kind;

/** Name of an event kind ("CONTACT_BEGIN", ...). */
const char *dock_plant_event_name(dock_plant_event_kind kind);

/** One located instant and the state there. */
typedef struct dock_plant_event {
  dock_plant_event_kind kind;
  double t;                /**< [s] time of the event */
  double x[DOCK_PLANT_NX]; /**< [SI] state at the event */
} dock_plant_event;

#define DOCK_PLANT_MAX_EVENTS 32

/** What happened during one dock_plant_step(), in time order. */
typedef struct dock_plant_step_report {
  int n_events;
  dock_plant_event events[DOCK_PLANT_MAX_EVENTS];
  bool ended;   /**< MODEL_LIMIT reached: the state stays at the limit instant */
  double t_end; /**< [s] end of the period, (k+1) dt: no event is later */
} dock_plant_step_report;

/** The inputs held over one control period. */
typedef struct dock_plant_input {
  double F_c;   /**< [N] actuator force, + on the probe, - on the base */
  double F_thr; /**< [N] GNC thrust on the base (body 1) */
} dock_plant_input;

/** The plant. All fields are private to dock_plant.c but laid out here so callers own the memory. */
typedef struct dock_plant {
  /* configuration (from dock_params at init) */
  double m[5];                   /**< [kg] m1 m2 m3 m4 and m3 again (pawl) */
  double K_i;                    /**< [N/m] contact stiffness */
  double B_i;                    /**< [N s/m] contact damping (KV, from e_star) */
  double B_link;                 /**< [N s/m] captured link damping 2 sqrt(K_i mu_i) */
  double tan_theta;              /**< [-] */
  double r2y, r3x, l_t, k_t, L0; /**< [m], [m], [m], [N/m], [m] */
  double k_ty;                   /**< [N/m] */
  double hc_n, e_star;           /**< [-] */
  int contact_model;             /**< dock_contact_model */
  double dt;                     /**< [s] control period */
  double F_c_max;                /**< [N] commands beyond it are rejected */
  double load_cell_bias;         /**< [N] the probe load cell's bias (its reading: the contact force plus this) */
  /* per-phase matrices: M (derivative), D (balancing scale), Phi over one sub-step */
  double M[DOCK_PLANT_PHASE_COUNT][DOCK_PLANT_NZ][DOCK_PLANT_NZ];
  double Mbal[DOCK_PLANT_PHASE_COUNT][DOCK_PLANT_NZ][DOCK_PLANT_NZ];
  double scale[DOCK_PLANT_PHASE_COUNT][DOCK_PLANT_NZ];
  double Phi[DOCK_PLANT_PHASE_COUNT][DOCK_PLANT_NZ][DOCK_PLANT_NZ];
  /* Phi's state rows stored by column, so one period is 13 vectorisable axpy over 10 rows */
  double phi_cols[DOCK_PLANT_PHASE_COUNT][DOCK_PLANT_NZ][DOCK_PLANT_NX];
  int nsub[DOCK_PLANT_PHASE_COUNT];    /**< sub-steps per control period */
  double hsub[DOCK_PLANT_PHASE_COUNT]; /**< [s] sub-step, dt / nsub */
  double h_hc;                         /**< [s] RK4 step for Hunt-Crossley contact */
  /* state */
  double x[DOCK_PLANT_NX]; /**< [SI] x1 v1 x2 v2 x3 v3 x4 v4 y3 vy3 */
  dock_plant_phase phase;
  double v_in;  /**< [m/s] approach rate at the onset of the current episode (HC) */
  int64_t step; /**< index k of the sample the state belongs to: t = k dt */
  bool ended;
  bool initialized;
  int64_t rejected_inputs; /**< [-] commands refused (NaN, infinite, beyond F_c_max) */
} dock_plant;

/**
 * Validate @p prm (finalized) and precompute.
 * @return DOCK_OK, DOCK_ERR_BAD_PARAM (not finalized), DOCK_ERR_NUMERIC.
 */
int dock_plant_init(dock_plant *pl, const dock_params *prm, dock_error *err);

/** Initial state of a coast approach (docs/model.md, section 6), t = 0, phase APART. */
void dock_plant_initial_state_coast(const dock_params *prm, double U, double x[DOCK_PLANT_NX]);
/** Initial state of a guided approach: at rest, gap x3 - x2 = standoff. */
void dock_plant_initial_state_guided(const dock_params *prm, double x[DOCK_PLANT_NX]);

/** Start a run from state @p x0 at sample 0. The pawl must start closed (y3 < 0). */
int dock_plant_reset(dock_plant *pl, const double x0[DOCK_PLANT_NX], dock_error *err);

/**
 * Advance one control period [k dt, (k+1) dt] with @p in held.
 * @return DOCK_OK; DOCK_ERR_BAD_INPUT if @p in is NaN/infinite/beyond F_c_max (the step is
 *         not taken, rejected_inputs is counted); DOCK_ERR_STATE after the run ended;
 *         DOCK_ERR_NUMERIC if event location failed.
 */
int dock_plant_step(dock_plant *pl, const dock_plant_input *in, dock_plant_step_report *rep, dock_error *err);

/** [s] time of the current state. */
double dock_plant_time(const dock_plant *pl);
dock_plant_mode dock_plant_mode_of(const dock_plant *pl);

/** Contact forces acting at the current state, as the load cell reads them [N]. */
void dock_plant_contact_force(const dock_plant *pl, double *F_ix, double *F_iy);
/** Same, at an arbitrary state in a given phase. */
void dock_plant_contact_force_at(const dock_plant *pl, dock_plant_phase phase, const double x[DOCK_PLANT_NX], double *F_ix,
                                 double *F_iy);

/** [m/s] Chaser minus Target centre-of-mass velocity at state @p x. */
double dock_plant_u_rel(const dock_plant *pl, const double x[DOCK_PLANT_NX]);
/** [J] x-axis mechanical energy (bodies, drogue link, contact spring) at state @p x in @p phase. */
double dock_plant_energy_x(const dock_plant *pl, dock_plant_phase phase, const double x[DOCK_PLANT_NX]);

#ifdef __cplusplus
}
#endif
#endif
