/* The impact-docking plant (docs/model.md, sections 1-4 and 6). See dock_plant.h for the method. */
#include "dock_plant.h"

#include <math.h>
#include <string.h>

#include "dock_plant_linalg.h"

/* Quantities whose zero crossings are events. Each is linear in the augmented state. */
typedef enum quantity { Q_P, Q_DP, Q_Y3, Q_VY3, Q_PLIM, Q_FORCE, Q_COUNT } quantity;

/* An event function in a phase: quantity q crossing zero in direction dir (+1 rising). */
typedef struct watch {
  quantity q;
  int dir;
  dock_plant_event_kind kind;
} watch;

/* Below this a root bracket is as narrow as the arithmetic allows for tau < 1 s. */
#define ROOT_TOL_S 1e-15
#define ROOT_MAX_ITER 200

const char *dock_plant_event_name(dock_plant_event_kind kind)
{
  static const char *const names[DOCK_PLANT_EV_KIND_COUNT] = {"CONTACT_BEGIN", "CONTACT_END", "FORCE_ZERO", "FORCE_RESUME",
                                                              "CAPTURE",       "MODEL_LIMIT", "P_MAX",      "Y3_MAX"};
  return (kind >= 0 && kind < DOCK_PLANT_EV_KIND_COUNT) ? names[kind] : "UNKNOWN";
}

/* ---- model assembly ---------------------------------------------------------------- */

/* Mechanical form on q = (x1, x2, x3, x4, y3): m q'' = -K q - C q' + G u + f0. */
typedef struct mech {
  double K[5][5], C[5][5], G[5][2], f0[5];
} mech;

static void add_link(mech *s, int a, int b, double k, double c)
{
  /* force k (q_a - q_b) + c (q_a' - q_b') pushing a back and b forward */
  s->K[a][a] += k;
  s->K[a][b] -= k;
  s->K[b][a] -= k;
  s->K[b][b] += k;
  s->C[a][a] += c;
  s->C[a][b] -= c;
  s->C[b][a] -= c;
  s->C[b][b] += c;
}

static bool phase_is_hc(const dock_plant *pl, dock_plant_phase ph)
{
  return ph == DOCK_PLANT_PHASE_CONTACT && pl->contact_model == DOCK_CONTACT_HC;
}

static void assemble(const dock_plant *pl, const dock_params *prm, dock_plant_phase ph, mech *s)
{
  memset(s, 0, sizeof *s);
  /* actuator: + on the probe, - on the base; thrust on the base */
  s->G[0][0] = -1.0;
  s->G[1][0] = 1.0;
  s->G[0][1] = 1.0;
  /* drogue link F_t = k_t (l_t - (x4 - x3)) + b_t (v3 - v4): - on 3, + on 4 */
  add_link(s, 2, 3, prm->k_t, prm->b_t);
  s->f0[2] -= prm->k_t * prm->l_t;
  s->f0[3] += prm->k_t * prm->l_t;
  /* pawl spring anchored to the Target base frame, rest at y3 = -r2y (closed) */
  s->K[4][4] += prm->k_ty;
  s->C[4][4] += prm->b_ty;
  s->f0[4] -= prm->k_ty * prm->r2y;
  if (ph == DOCK_PLANT_PHASE_CONTACT && !phase_is_hc(pl, ph)) {
    add_link(s, 1, 2, pl->K_i, pl->B_i);
    /* F_iy = tan(theta) F_ix acts on the pawl only (the cone's reaction is not modelled) */
    s->K[4][1] -= pl->tan_theta * pl->K_i;
    s->K[4][2] += pl->tan_theta * pl->K_i;
    s->C[4][1] -= pl->tan_theta * pl->B_i;
    s->C[4][2] += pl->tan_theta * pl->B_i;
  } else if (ph == DOCK_PLANT_PHASE_CAPTURED) {
    add_link(s, 1, 2, pl->K_i, pl->B_link);
  }
}

/* Fastest rate of a phase: Gershgorin bounds on the mass-normalised stiffness and damping. */
static double rate_bound(const dock_plant *pl, const mech *s)
{
  double lk = 0.0, lc = 0.0;
  for (int i = 0; i < 5; i++) {
    double sk = 0.0, sc = 0.0;
    for (int j = 0; j < 5; j++) {
      double w = 1.0 / sqrt(pl->m[i] * pl->m[j]);
      sk += fabs(s->K[i][j]) * w;
      sc += fabs(s->C[i][j]) * w;
    }
    lk = fmax(lk, sk);
    lc = fmax(lc, sc);
  }
  return sqrt(lk) + lc;
}

static void build_phase(dock_plant *pl, const dock_params *prm, dock_plant_phase ph)
{
  mech s;
  assemble(pl, prm, ph, &s);
  double(*M)[DOCK_PLANT_NZ] = pl->M[ph];
  memset(M, 0, sizeof pl->M[ph]);
  for (int i = 0; i < 5; i++) {
    M[2 * i][2 * i + 1] = 1.0;
    for (int j = 0; j < 5; j++) {
      M[2 * i + 1][2 * j] = -s.K[i][j] / pl->m[i];
      M[2 * i + 1][2 * j + 1] = -s.C[i][j] / pl->m[i];
    }
    M[2 * i + 1][DOCK_PZ_FC] = s.G[i][0] / pl->m[i];
    M[2 * i + 1][DOCK_PZ_FTHR] = s.G[i][1] / pl->m[i];
    M[2 * i + 1][DOCK_PZ_ONE] = s.f0[i] / pl->m[i];
  }
  double omega = fmax(1.0, rate_bound(pl, &s));
  double m_min = pl->m[0];
  for (int i = 1; i < 5; i++) m_min = fmin(m_min, pl->m[i]);
  double *sc = pl->scale[ph];
  for (int i = 0; i < 5; i++) {
    sc[2 * i] = 1.0;
    sc[2 * i + 1] = omega;
  }
  sc[DOCK_PZ_FC] = sc[DOCK_PZ_FTHR] = m_min * omega * omega;
  sc[DOCK_PZ_ONE] = 1.0;
  for (int i = 0; i < DOCK_PLANT_NZ; i++)
    for (int j = 0; j < DOCK_PLANT_NZ; j++) pl->Mbal[ph][i][j] = M[i][j] * sc[j] / sc[i];
  /* Sub-steps of at most half a radian of the fastest motion: inside one, an event function
   * turns at most once, so its end values and slopes reveal every crossing. */
  double h_max = 0.5 / omega;
  int n = (int)ceil(pl->dt / h_max);
  if (n < 1) n = 1;
  pl->nsub[ph] = n;
  pl->hsub[ph] = pl->dt / n;
  dock_plant_expm(pl->Mbal[ph], sc, pl->hsub[ph], pl->Phi[ph]);
  for (int j = 0; j < DOCK_PLANT_NZ; j++)
    for (int i = 0; i < DOCK_PLANT_NX; i++) pl->phi_cols[ph][j][i] = pl->Phi[ph][i][j];
}

int dock_plant_init(dock_plant *pl, const dock_params *prm, dock_error *err)
{
  if (prm == NULL || !prm->finalized) return dock_fail(err, DOCK_ERR_BAD_PARAM, "dock_plant_init: parameters not finalized");
  memset(pl, 0, sizeof *pl);
  pl->m[0] = prm->m1;
  pl->m[1] = prm->m2;
  pl->m[2] = prm->m3;
  pl->m[3] = prm->m4;
  pl->m[4] = prm->m3;
  double mu_i = dock_mu_i(prm);
  pl->K_i = prm->K_i;
  pl->B_i = (prm->contact == DOCK_CONTACT_KV) ? dock_contact_damping(prm) : 0.0;
  pl->B_link = 2.0 * sqrt(prm->K_i * mu_i);
  pl->tan_theta = tan(prm->theta_deg * M_PI / 180.0);
  pl->r2y = prm->r2y;
  pl->r3x = prm->r3x;
  pl->l_t = prm->l_t;
  pl->k_t = prm->k_t;
  pl->L0 = prm->L0;
  pl->k_ty = prm->k_ty;
  pl->hc_n = prm->hc_exponent;
  pl->e_star = prm->e_star;
  pl->contact_model = prm->contact;
  pl->dt = prm->dt_control;
  pl->F_c_max = prm->F_c_max;
  pl->load_cell_bias = prm->load_cell_bias;
  for (int ph = 0; ph < DOCK_PLANT_PHASE_COUNT; ph++) build_phase(pl, prm, (dock_plant_phase)ph);
  for (int ph = 0; ph < DOCK_PLANT_PHASE_COUNT; ph++)
    for (int i = 0; i < DOCK_PLANT_NZ; i++)
      for (int j = 0; j < DOCK_PLANT_NZ; j++)
        if (!isfinite(pl->Phi[ph][i][j]))
          return dock_fail(err, DOCK_ERR_NUMERIC, "dock_plant_init: transition matrix not finite (phase %d)", ph);
  pl->initialized = true;
  return DOCK_OK;
}

void dock_plant_initial_state_coast(const dock_params *prm, double U, double x[DOCK_PLANT_NX])
{
  memset(x, 0, sizeof(double) * DOCK_PLANT_NX);
  x[DOCK_PX2] = prm->x2_0;
  x[DOCK_PX1] = prm->x1_0;
  x[DOCK_PX3] = prm->x3_0;
  x[DOCK_PX4] = prm->x3_0 + prm->l_t;
  x[DOCK_PY3] = -prm->r2y;
  x[DOCK_PV1] = x[DOCK_PV2] = U;
}

void dock_plant_initial_state_guided(const dock_params *prm, double x[DOCK_PLANT_NX])
{
  memset(x, 0, sizeof(double) * DOCK_PLANT_NX);
  x[DOCK_PX3] = prm->x3_0;
  x[DOCK_PX4] = prm->x3_0 + prm->l_t;
  x[DOCK_PX2] = prm->x3_0 - prm->standoff;
  x[DOCK_PX1] = x[DOCK_PX2] - prm->L0;
  x[DOCK_PY3] = -prm->r2y;
}

int dock_plant_reset(dock_plant *pl, const double x0[DOCK_PLANT_NX], dock_error *err)
{
  if (!pl->initialized) return dock_fail(err, DOCK_ERR_STATE, "dock_plant_reset: plant not initialized");
  for (int i = 0; i < DOCK_PLANT_NX; i++)
    if (!isfinite(x0[i])) return dock_fail(err, DOCK_ERR_BAD_INPUT, "dock_plant_reset: initial state %d not finite", i);
  if (!(x0[DOCK_PY3] < 0.0))
    return dock_fail(err, DOCK_ERR_BAD_INPUT, "dock_plant_reset: the pawl must start closed (y3 = %g >= 0)", x0[DOCK_PY3]);
  if (!(x0[DOCK_PX2] - x0[DOCK_PX3] < 0.0))
    return dock_fail(err, DOCK_ERR_BAD_INPUT, "dock_plant_reset: the probe tip must start short of the latch (p = %g)",
                     x0[DOCK_PX2] - x0[DOCK_PX3]);
  memcpy(pl->x, x0, sizeof pl->x);
  pl->phase = DOCK_PLANT_PHASE_APART;
  pl->v_in = 0.0;
  pl->step = 0;
  pl->ended = false;
  pl->rejected_inputs = 0;
  return DOCK_OK;
}

double dock_plant_time(const dock_plant *pl) { return (double)pl->step * pl->dt; }

dock_plant_mode dock_plant_mode_of(const dock_plant *pl)
{
  return pl->phase == DOCK_PLANT_PHASE_CAPTURED ? DOCK_PLANT_CAPTURED : DOCK_PLANT_FREE;
}

/* ---- forces and derivatives ---------------------------------------------------------- */

static double hc_force(const dock_plant *pl, double p, double dp)
{
  if (!(p > 0.0)) return 0.0;
  double damp = 1.0 + 1.5 * (1.0 - pl->e_star) * dp / pl->v_in;
  return damp > 0.0 ? pl->K_i * pow(p, pl->hc_n) * damp : 0.0;
}

void dock_plant_contact_force_at(const dock_plant *pl, dock_plant_phase phase, const double x[DOCK_PLANT_NX], double *F_ix,
                                 double *F_iy)
{
  double p = x[DOCK_PX2] - x[DOCK_PX3], dp = x[DOCK_PV2] - x[DOCK_PV3];
  double fx = 0.0, fy = 0.0;
  switch (phase) {
    case DOCK_PLANT_PHASE_CONTACT:
      fx = phase_is_hc(pl, phase) ? hc_force(pl, p, dp) : fmax(0.0, pl->K_i * p + pl->B_i * dp);
      fy = pl->tan_theta * fx;
      break;
    case DOCK_PLANT_PHASE_CAPTURED: fx = pl->K_i * p + pl->B_link * dp; break;
    default: break;
  }
  *F_ix = fx;
  *F_iy = fy;
}

void dock_plant_contact_force(const dock_plant *pl, double *F_ix, double *F_iy)
{
  dock_plant_contact_force_at(pl, pl->phase, pl->x, F_ix, F_iy);
}

/* z' for the phase: linear phases M z; the Hunt-Crossley contact adds its force to the free motion. */
static void derivative(const dock_plant *pl, dock_plant_phase ph, const double z[DOCK_PLANT_NZ], double zd[DOCK_PLANT_NZ])
{
  dock_plant_phase lin = phase_is_hc(pl, ph) ? DOCK_PLANT_PHASE_APART : ph;
  for (int i = 0; i < DOCK_PLANT_NX; i += 2) {
    zd[i] = z[i + 1]; /* position rows of M are the identity on the velocity */
    double s = 0.0;
    for (int j = 0; j < DOCK_PLANT_NZ; j++) s += pl->M[lin][i + 1][j] * z[j];
    zd[i + 1] = s;
  }
  zd[DOCK_PZ_FC] = zd[DOCK_PZ_FTHR] = zd[DOCK_PZ_ONE] = 0.0;
  if (lin != ph) {
    double f = hc_force(pl, z[DOCK_PX2] - z[DOCK_PX3], z[DOCK_PV2] - z[DOCK_PV3]);
    zd[DOCK_PV2] -= f / pl->m[1];
    zd[DOCK_PV3] += f / pl->m[2];
    zd[DOCK_PVY3] += pl->tan_theta * f / pl->m[2];
  }
}

/* Classical RK4 over tau for the nonlinear Hunt-Crossley contact. */
static void rk4(const dock_plant *pl, dock_plant_phase ph, const double z0[DOCK_PLANT_NZ], double tau, double z[DOCK_PLANT_NZ])
{
  double k1[DOCK_PLANT_NZ], k2[DOCK_PLANT_NZ], k3[DOCK_PLANT_NZ], k4[DOCK_PLANT_NZ], w[DOCK_PLANT_NZ];
  derivative(pl, ph, z0, k1);
  for (int i = 0; i < DOCK_PLANT_NZ; i++) w[i] = z0[i] + 0.5 * tau * k1[i];
  derivative(pl, ph, w, k2);
  for (int i = 0; i < DOCK_PLANT_NZ; i++) w[i] = z0[i] + 0.5 * tau * k2[i];
  derivative(pl, ph, w, k3);
  for (int i = 0; i < DOCK_PLANT_NZ; i++) w[i] = z0[i] + tau * k3[i];
  derivative(pl, ph, w, k4);
  for (int i = 0; i < DOCK_PLANT_NZ; i++) z[i] = z0[i] + tau / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

/* State after tau inside one segment of phase ph. */
static void propagate(const dock_plant *pl, dock_plant_phase ph, const double z0[DOCK_PLANT_NZ], double tau,
                      double z[DOCK_PLANT_NZ])
{
  if (phase_is_hc(pl, ph))
    rk4(pl, ph, z0, tau, z);
  else
    dock_plant_expm_action(pl->Mbal[ph], pl->scale[ph], tau, z0, z);
}

/* One full sub-step with the precomputed transition matrix (the hot path). */
static void step_phi(const dock_plant *pl, dock_plant_phase ph, const double z0[DOCK_PLANT_NZ], double z[DOCK_PLANT_NZ])
{
  double acc[DOCK_PLANT_NX] = {0};
  for (int j = 0; j < DOCK_PLANT_NZ; j++) {
    const double *col = pl->phi_cols[ph][j];
    const double zj = z0[j];
    for (int i = 0; i < DOCK_PLANT_NX; i++) acc[i] += col[i] * zj;
  }
  for (int i = 0; i < DOCK_PLANT_NX; i++) z[i] = acc[i];
  z[DOCK_PZ_FC] = z0[DOCK_PZ_FC];
  z[DOCK_PZ_FTHR] = z0[DOCK_PZ_FTHR];
  z[DOCK_PZ_ONE] = z0[DOCK_PZ_ONE];
}

/* ---- event functions ------------------------------------------------------------------ */

static double qval(const dock_plant *pl, quantity q, const double z[DOCK_PLANT_NZ])
{
  double p = z[DOCK_PX2] - z[DOCK_PX3], dp = z[DOCK_PV2] - z[DOCK_PV3];
  switch (q) {
    case Q_P: return p;
    case Q_DP: return dp;
    case Q_Y3: return z[DOCK_PY3];
    case Q_VY3: return z[DOCK_PVY3];
    case Q_PLIM: return p - pl->r3x;
    case Q_FORCE:
      /* zero where the damped force vanishes; for HC the sign of its damping factor times v_in */
      if (pl->contact_model == DOCK_CONTACT_HC) return pl->v_in + 1.5 * (1.0 - pl->e_star) * dp;
      return pl->K_i * p + pl->B_i * dp;
    default: return 0.0;
  }
}

/* Slope of a quantity. Positions' slopes are state velocities; the others need z' (zd), which
 * is computed only where asked for, off the hot path. */
static double qdot(const dock_plant *pl, dock_plant_phase ph, quantity q, const double z[DOCK_PLANT_NZ])
{
  double zd[DOCK_PLANT_NZ];
  switch (q) {
    case Q_P:
    case Q_PLIM: return z[DOCK_PV2] - z[DOCK_PV3];
    case Q_Y3: return z[DOCK_PVY3];
    default: break;
  }
  derivative(pl, ph, z, zd);
  double dp = zd[DOCK_PX2] - zd[DOCK_PX3], ddp = zd[DOCK_PV2] - zd[DOCK_PV3];
  switch (q) {
    case Q_DP: return ddp;
    case Q_VY3: return zd[DOCK_PVY3];
    case Q_FORCE:
      if (pl->contact_model == DOCK_CONTACT_HC) return 1.5 * (1.0 - pl->e_star) * ddp;
      return pl->K_i * dp + pl->B_i * ddp;
    default: return 0.0;
  }
}

/* The switching events watched in each phase, earliest first on a tie. The force-zero
 * watch exists only with damping: undamped, the force is K_i p and vanishes with p. */
static const watch watch_apart[] = {{Q_P, +1, DOCK_PLANT_EV_CONTACT_BEGIN}}; /* CAPTURE if the pawl is open */
static const watch watch_contact[] = {{Q_PLIM, +1, DOCK_PLANT_EV_MODEL_LIMIT},
                                      {Q_Y3, +1, DOCK_PLANT_EV_CAPTURE},
                                      {Q_P, -1, DOCK_PLANT_EV_CONTACT_END},
                                      {Q_FORCE, -1, DOCK_PLANT_EV_FORCE_ZERO}};
static const watch watch_slack[] = {{Q_PLIM, +1, DOCK_PLANT_EV_MODEL_LIMIT},
                                    {Q_Y3, +1, DOCK_PLANT_EV_CAPTURE},
                                    {Q_P, -1, DOCK_PLANT_EV_CONTACT_END},
                                    {Q_FORCE, +1, DOCK_PLANT_EV_FORCE_RESUME}};
static const watch watch_captured[] = {{Q_PLIM, +1, DOCK_PLANT_EV_MODEL_LIMIT}};

static int switching_watches(const dock_plant *pl, dock_plant_phase ph, const watch **w)
{
  switch (ph) {
    case DOCK_PLANT_PHASE_APART: *w = watch_apart; return 1;
    case DOCK_PLANT_PHASE_CONTACT: *w = watch_contact; return pl->e_star < 1.0 ? 4 : 3;
    case DOCK_PLANT_PHASE_SLACK: *w = watch_slack; return 4;
    case DOCK_PLANT_PHASE_CAPTURED: *w = watch_captured; return 1;
    default: *w = NULL; return 0;
  }
}

static const watch report_watches[] = {{Q_DP, -1, DOCK_PLANT_EV_P_MAX}, {Q_VY3, -1, DOCK_PLANT_EV_Y3_MAX}};
#define N_REPORTS ((int)(sizeof report_watches / sizeof report_watches[0]))

/* The quantity whose derivative is another quantity, for locating an interior extremum. */
static quantity derivative_quantity(quantity q)
{
  switch (q) {
    case Q_P:
    case Q_PLIM: return Q_DP;
    case Q_Y3: return Q_VY3;
    default: return Q_COUNT;
  }
}

typedef struct segment {
  const dock_plant *pl;
  dock_plant_phase ph;
  const double *z0;
} segment;

/* dir * q at tau (and its slope): the oriented event function, rising at the event. */
static double seg_eval(const segment *sg, quantity q, int dir, double tau, double *slope)
{
  double z[DOCK_PLANT_NZ];
  propagate(sg->pl, sg->ph, sg->z0, tau, z);
  if (slope != NULL) *slope = dir * qdot(sg->pl, sg->ph, q, z);
  return dir * qval(sg->pl, q, z);
}

/* Root of the oriented function in (a, b] with f(a) < 0 <= f(b): Illinois false position with
 * bisection safeguard. Returns the smallest point found on the >= 0 side. */
static int locate_root(const segment *sg, quantity q, int dir, double a, double fa, double b, double fb, double *root)
{
  int side = 0;
  for (int it = 0; it < ROOT_MAX_ITER; it++) {
    if (b - a <= ROOT_TOL_S || fb == 0.0) {
      *root = b;
      return DOCK_OK;
    }
    double c = b - fb * (b - a) / (fb - fa);
    /* bisection if false position leaves the bracket or has not converged by now */
    if (!(c > a && c < b) || it >= 40) c = 0.5 * (a + b);
    double fc = seg_eval(sg, q, dir, c, NULL);
    if (fc >= 0.0) {
      b = c;
      fb = fc;
      if (side == +1) fa *= 0.5;
      side = +1;
    } else {
      a = c;
      fa = fc;
      if (side == -1) fb *= 0.5;
      side = -1;
    }
  }
  *root = b;
  return (b - a <= 1e-12) ? DOCK_OK : DOCK_ERR_NUMERIC;
}

/* Earliest crossing of the watch inside (0, s], given values and slopes at both ends. */
/* Where the oriented slope of w's quantity rises through zero inside (0, s). */
static int locate_turn(const segment *sg, const watch *w, double s, double d0, double d1, int sense, double *tm)
{
  quantity dq = derivative_quantity(w->q);
  if (dq != Q_COUNT) return locate_root(sg, dq, sense * w->dir, 0.0, sense * d0, s, sense * d1, tm);
  /* no state quantity for the slope: bisect on its sign */
  double a = 0.0, b = s;
  for (int it = 0; it < 80 && b - a > ROOT_TOL_S; it++) {
    double m = 0.5 * (a + b), sl;
    (void)seg_eval(sg, w->q, w->dir, m, &sl);
    if (sense * sl < 0.0)
      a = m;
    else
      b = m;
  }
  *tm = b;
  return DOCK_OK;
}

/* Earliest crossing of the watch inside (0, s], given the values at both ends. @p leaving: the
 * quantity was crossed at the start of this segment and may start at exactly zero. */
static int find_crossing(const segment *sg, const watch *w, double s, const double z1[DOCK_PLANT_NZ], bool leaving, double *tau,
                         bool *found)
{
  const dock_plant *pl = sg->pl;
  double g0 = w->dir * qval(pl, w->q, sg->z0), g1 = w->dir * qval(pl, w->q, z1);
  *found = false;
  if (leaving && g0 >= 0.0) {
    /* It starts at the zero it just crossed, moving away (slope < 0). If it is back on the
     * event side at the end, it turned once inside: the crossing lies after the turn. */
    double d0 = w->dir * qdot(pl, sg->ph, w->q, sg->z0), d1 = w->dir * qdot(pl, sg->ph, w->q, z1);
    if (!(g1 >= 0.0 && d0 < 0.0 && d1 > 0.0)) return DOCK_OK;
    double tm;
    int rc = locate_turn(sg, w, s, d0, d1, +1, &tm);
    if (rc != DOCK_OK) return rc;
    double gm = seg_eval(sg, w->q, w->dir, tm, NULL);
    if (!(gm < 0.0)) return DOCK_OK;
    *found = true;
    return locate_root(sg, w->q, w->dir, tm, gm, s, g1, tau);
  }
  if (!(g0 < 0.0)) return DOCK_OK; /* not armed: the function starts on the event side */
  if (g1 >= 0.0) {
    *found = true;
    return locate_root(sg, w->q, w->dir, 0.0, g0, s, g1, tau);
  }
  /* Both ends short of zero: a brief excursion across it shows as the slope turning from
   * towards zero to away from it. Locate the turning point and look there. */
  double d0 = w->dir * qdot(pl, sg->ph, w->q, sg->z0), d1 = w->dir * qdot(pl, sg->ph, w->q, z1);
  if (!(d0 > 0.0 && d1 < 0.0)) return DOCK_OK;
  double tm;
  int rc = locate_turn(sg, w, s, d0, d1, -1, &tm); /* the slope falls through zero */
  if (rc != DOCK_OK) return rc;
  double gm = seg_eval(sg, w->q, w->dir, tm, NULL);
  if (gm >= 0.0) {
    *found = true;
    return locate_root(sg, w->q, w->dir, 0.0, g0, tm, gm, tau);
  }
  return DOCK_OK;
}

static int push_event(dock_plant_step_report *rep, dock_plant_event_kind kind, double t, const double z[DOCK_PLANT_NZ],
                      dock_error *err)
{
  /* t_start + tau can round one ulp past the period's end; an event belongs to its period */
  if (t > rep->t_end) t = rep->t_end;
  if (rep->n_events >= DOCK_PLANT_MAX_EVENTS)
    return dock_fail(err, DOCK_ERR_NUMERIC, "dock_plant_step: more than %d events in one period at t = %.9f s",
                     DOCK_PLANT_MAX_EVENTS, t);
  dock_plant_event *e = &rep->events[rep->n_events++];
  e->kind = kind;
  e->t = t;
  memcpy(e->x, z, sizeof e->x);
  return DOCK_OK;
}

/* Report the located maxima inside (0, limit] of the segment, in time order. */
static int report_maxima(const segment *sg, double limit, const double z1[DOCK_PLANT_NZ], double t0, dock_plant_step_report *rep,
                         dock_error *err)
{
  double when[N_REPORTS];
  int which[N_REPORTS], n = 0;
  for (int r = 0; r < N_REPORTS; r++) {
    const watch *w = &report_watches[r];
    double g0 = w->dir * qval(sg->pl, w->q, sg->z0), g1 = w->dir * qval(sg->pl, w->q, z1);
    if (!(g0 < 0.0 && g1 >= 0.0)) continue;
    double tau;
    int rc = locate_root(sg, w->q, w->dir, 0.0, g0, limit, g1, &tau);
    if (rc != DOCK_OK)
      return dock_fail(err, rc, "dock_plant_step: could not locate %s near t = %.9f s", dock_plant_event_name(w->kind), t0);
    int i = n++;
    while (i > 0 && when[i - 1] > tau) {
      when[i] = when[i - 1];
      which[i] = which[i - 1];
      i--;
    }
    when[i] = tau;
    which[i] = r;
  }
  for (int i = 0; i < n; i++) {
    double z[DOCK_PLANT_NZ];
    propagate(sg->pl, sg->ph, sg->z0, when[i], z);
    int rc = push_event(rep, report_watches[which[i]].kind, t0 + when[i], z, err);
    if (rc != DOCK_OK) return rc;
  }
  return DOCK_OK;
}

/* ---- the step --------------------------------------------------------------------------- */

static double hc_substep(const dock_plant *pl, double v_in)
{
  /* Linearised contact period at the peak penetration that v_in reaches (energy balance). */
  double mu = pl->m[1] * pl->m[2] / (pl->m[1] + pl->m[2]);
  double n = pl->hc_n;
  double p_max = pow((n + 1.0) * mu * v_in * v_in / (2.0 * pl->K_i), 1.0 / (n + 1.0));
  double k_eff = n * pl->K_i * pow(p_max, n - 1.0);
  double period = 2.0 * M_PI / sqrt(k_eff / mu);
  return fmin(pl->dt, period / 1200.0);
}

/* The first switching event of the watches within this substep of length @p s (none: *first < 0,
 * *t_first == s); @p t_at, the substep's start, names it in a failure. @return DOCK_OK or the failure. */
static int first_crossing(const segment *sg, const watch *ws, int nw, double s, const double z1[DOCK_PLANT_NZ],
                          quantity just_crossed, double t_at, double *t_first, int *first, dock_error *err)
{
  *t_first = s;
  *first = -1;
  for (int i = 0; i < nw; i++) {
    double te;
    bool found;
    int rc = find_crossing(sg, &ws[i], s, z1, ws[i].q == just_crossed, &te, &found);
    if (rc != DOCK_OK)
      return dock_fail(err, rc, "dock_plant_step: could not locate %s near t = %.9f s", dock_plant_event_name(ws[i].kind), t_at);
    if (found && (*first < 0 || te < *t_first)) {
      *first = i;
      *t_first = te;
    }
  }
  return DOCK_OK;
}

/* The phase after a switching event of @p kind in state @p ze. @return true when the run ended
 * there (the model limit): the state is kept as the plant's. */
static bool switch_phase(dock_plant *pl, dock_plant_event_kind kind, const double ze[DOCK_PLANT_NZ], quantity *just_crossed,
                         dock_plant_step_report *rep)
{
  switch (kind) {
    case DOCK_PLANT_EV_CONTACT_BEGIN:
      pl->phase = DOCK_PLANT_PHASE_CONTACT;
      pl->v_in = ze[DOCK_PV2] - ze[DOCK_PV3];
      if (!(pl->v_in > 0.0)) pl->v_in = 1e-12; /* grazing onset: HC damping factor stays bounded */
      break;
    case DOCK_PLANT_EV_CONTACT_END: pl->phase = DOCK_PLANT_PHASE_APART; break;
    case DOCK_PLANT_EV_FORCE_ZERO: pl->phase = DOCK_PLANT_PHASE_SLACK; break;
    case DOCK_PLANT_EV_FORCE_RESUME: pl->phase = DOCK_PLANT_PHASE_CONTACT; break;
    case DOCK_PLANT_EV_CAPTURE:
      pl->phase = DOCK_PLANT_PHASE_CAPTURED;
      *just_crossed = Q_COUNT;
      break;
    case DOCK_PLANT_EV_MODEL_LIMIT:
      memcpy(pl->x, ze, sizeof pl->x);
      pl->ended = true;
      rep->ended = true;
      return true;
    default: break;
  }
  return false;
}

int dock_plant_step(dock_plant *pl, const dock_plant_input *in, dock_plant_step_report *rep, dock_error *err)
{
  rep->n_events = 0;
  rep->ended = false;
  rep->t_end = (double)(pl->step + 1) * pl->dt;
  if (!pl->initialized) return dock_fail(err, DOCK_ERR_STATE, "dock_plant_step: plant not initialized");
  if (pl->ended) return dock_fail(err, DOCK_ERR_STATE, "dock_plant_step: the run has ended (model limit)");
  if (!isfinite(in->F_c) || !isfinite(in->F_thr) || fabs(in->F_c) > pl->F_c_max) {
    pl->rejected_inputs++;
    return dock_fail(err, DOCK_ERR_BAD_INPUT, "dock_plant_step: command rejected (F_c = %g N, F_thr = %g N, limit %g N)", in->F_c,
                     in->F_thr, pl->F_c_max);
  }
  double z[DOCK_PLANT_NZ], z1[DOCK_PLANT_NZ];
  memcpy(z, pl->x, sizeof pl->x);
  z[DOCK_PZ_FC] = in->F_c;
  z[DOCK_PZ_FTHR] = in->F_thr;
  z[DOCK_PZ_ONE] = 1.0;
  const double t_start = dock_plant_time(pl);
  double tau = 0.0;
  quantity just_crossed = Q_COUNT;
  for (;;) {
    dock_plant_phase ph = pl->phase;
    bool hc = phase_is_hc(pl, ph);
    double hs = hc ? hc_substep(pl, pl->v_in) : pl->hsub[ph];
    double remaining = pl->dt - tau;
    if (!(remaining > 0.0)) break;
    bool last = remaining <= hs * (1.0 + 1e-12);
    double s = last ? remaining : hs;
    if (!hc && s == pl->hsub[ph])
      step_phi(pl, ph, z, z1);
    else
      propagate(pl, ph, z, s, z1);
    segment sg = {pl, ph, z};
    const watch *ws;
    int nw = switching_watches(pl, ph, &ws);
    double t_first;
    int first;
    int rc = first_crossing(&sg, ws, nw, s, z1, just_crossed, t_start + tau, &t_first, &first, err);
    if (rc != DOCK_OK) return rc;
    if (first < 0) {
      if ((rc = report_maxima(&sg, s, z1, t_start + tau, rep, err)) != DOCK_OK) return rc;
      memcpy(z, z1, sizeof z);
      tau += s;
      just_crossed = Q_COUNT;
      if (last) break;
      continue;
    }
    /* a switching event at tau + t_first */
    double ze[DOCK_PLANT_NZ];
    propagate(pl, ph, z, t_first, ze);
    if ((rc = report_maxima(&sg, t_first, ze, t_start + tau, rep, err)) != DOCK_OK) return rc;
    tau += t_first;
    const double t_ev = t_start + tau;
    dock_plant_event_kind kind = ws[first].kind;
    if (kind == DOCK_PLANT_EV_CONTACT_BEGIN && !(ze[DOCK_PY3] < 0.0)) kind = DOCK_PLANT_EV_CAPTURE;
    if ((rc = push_event(rep, kind, t_ev, ze, err)) != DOCK_OK) return rc;
    memcpy(z, ze, sizeof z);
    just_crossed = ws[first].q;
    if (switch_phase(pl, kind, ze, &just_crossed, rep)) return DOCK_OK;
  }
  memcpy(pl->x, z, sizeof pl->x);
  pl->step++;
  return DOCK_OK;
}

/* ---- observables -------------------------------------------------------------------------- */

double dock_plant_u_rel(const dock_plant *pl, const double x[DOCK_PLANT_NX])
{
  double vc = (pl->m[0] * x[DOCK_PV1] + pl->m[1] * x[DOCK_PV2]) / (pl->m[0] + pl->m[1]);
  double vt = (pl->m[2] * x[DOCK_PV3] + pl->m[3] * x[DOCK_PV4]) / (pl->m[2] + pl->m[3]);
  return vc - vt;
}

double dock_plant_energy_x(const dock_plant *pl, dock_plant_phase phase, const double x[DOCK_PLANT_NX])
{
  double e = 0.0;
  for (int i = 0; i < 4; i++) e += 0.5 * pl->m[i] * x[2 * i + 1] * x[2 * i + 1];
  double ext = pl->l_t - (x[DOCK_PX4] - x[DOCK_PX3]);
  e += 0.5 * pl->k_t * ext * ext;
  double p = x[DOCK_PX2] - x[DOCK_PX3];
  if (phase == DOCK_PLANT_PHASE_CAPTURED || (phase == DOCK_PLANT_PHASE_CONTACT && !phase_is_hc(pl, phase)))
    e += 0.5 * pl->K_i * p * p;
  else if (phase == DOCK_PLANT_PHASE_CONTACT)
    e += pl->K_i * pow(p, pl->hc_n + 1.0) / (pl->hc_n + 1.0);
  return e;
}
