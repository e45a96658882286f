/* The approach planner's analysis: docs/model.md, section 8; paper section III. */
#include "dock_design.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

/* The 2 % band of a critically damped 2nd-order step response: its error envelope is
 * (1 + s) e^{-s} with s = omega t, decreasing for s > 0, so the settling time is the single
 * positive root of (1 + s) e^{-s} = 0.02. Newton from 6 converges in a handful of steps
 * (f is convex there), to s = 5.8339. */
static double settling_constant_2pct(void)
{
  double s = 6.0;
  for (int k = 0; k < 50; k++) {
    double f = (1.0 + s) * exp(-s) - 0.02;
    double df = -s * exp(-s);
    double step = f / df;
    s -= step;
    if (fabs(step) < 1e-15 * s) break;
  }
  return s;
}

double dock_design_e_I(double m1, double m2, double m3, double m4)
{
  double mu_i = m2 * m3 / (m2 + m3);
  double m_c = m1 + m2, m_t = m3 + m4;
  double m_i_ef = m_c * m_t / (m_c + m_t);
  return mu_i / m_i_ef;
}

/* Peak of e_I over m2 > 0 (for the error message only). e_I(m2) rises from 0 and tends to
 * m3 / m_t; since e_I = e has at most two roots in m2 (a quadratic), it has at most one
 * interior maximum, so a golden-section search on log m2 finds it. */
static double e_I_peak_over_m2(double m1, double m3, double m4, double *m2_at)
{
  double scale = m1 + m3 + m4;
  double lo = log(scale * 1e-9), hi = log(scale * 1e9);
  const double g = 0.5 * (sqrt(5.0) - 1.0);
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = dock_design_e_I(m1, exp(a), m3, m4), fb = dock_design_e_I(m1, exp(b), m3, m4);
  for (int k = 0; k < 200 && hi - lo > 1e-12; k++) {
    if (fa < fb) {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = dock_design_e_I(m1, exp(b), m3, m4);
    } else {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = dock_design_e_I(m1, exp(a), m3, m4);
    }
  }
  double m = exp(0.5 * (lo + hi));
  double e_inf = m3 / (m3 + m4);
  double e_m = dock_design_e_I(m1, m, m3, m4);
  if (e_m < e_inf) { /* monotone: the supremum is the m2 -> inf limit */
    *m2_at = INFINITY;
    return e_inf;
  }
  *m2_at = m;
  return e_m;
}

/* Eq. 23 with m_c = m1 + m2, m_t = m3 + m4, e = e_I_wanted, cleared of denominators:
 *   m2 m3 (m1 + m2 + m_t) = e m_t (m2 + m3)(m1 + m2)
 *   => A m2^2 + B m2 + C = 0,  A = m3 - e m_t,  B = m3 (m1 + m_t) - e m_t (m1 + m3),
 *                              C = -e m_t m1 m3 < 0.
 * A > 0 (e < m3/m_t): the roots have opposite signs, exactly one positive m2.
 * A = 0: linear, m2 = -C/B if B > 0.
 * A < 0 (e > m3/m_t): e_I(m2) peaks and falls back to m3/m_t, so e is reached either twice
 * (two positive roots) or never; the lighter probe (smaller root) is returned. */
int dock_design_m2_for_e_I(double m1, double m3, double m4, double e_I_wanted, double *m2, dock_error *err)
{
  if (m2 == NULL) return dock_fail(err, DOCK_ERR_BAD_PARAM, "m2_for_e_I: no output given");
  *m2 = NAN;
  if (!(m1 > 0) || !(m3 > 0) || !(m4 > 0) || !isfinite(m1) || !isfinite(m3) || !isfinite(m4))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "m2_for_e_I: masses m1 = %g, m3 = %g, m4 = %g kg must be positive and finite", m1,
                     m3, m4);
  if (!(e_I_wanted > 0) || !(e_I_wanted < 1))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "m2_for_e_I: e_I_wanted = %g must be in (0, 1)", e_I_wanted);

  double e = e_I_wanted, m_t = m3 + m4;
  double A = m3 - e * m_t;
  double B = m3 * (m1 + m_t) - e * m_t * (m1 + m3);
  double C = -e * m_t * m1 * m3;
  double root = NAN;
  /* |A| tiny relative to its terms: the quadratic degenerates to the linear equation. */
  if (fabs(A) <= 8.0 * DBL_EPSILON * m3) {
    if (B > 0) root = -C / B;
  } else {
    double disc = B * B - 4.0 * A * C;
    if (disc >= 0) {
      /* Roots without cancellation: q = -(B + sign(B) sqrt(disc)) / 2, roots q/A and C/q. */
      double sq = sqrt(disc);
      double q = -0.5 * (B + (B >= 0 ? sq : -sq));
      double r1 = (q != 0) ? q / A : NAN;
      double r2 = (q != 0) ? C / q : NAN;
      bool p1 = r1 > 0 && isfinite(r1), p2 = r2 > 0 && isfinite(r2);
      if (p1 && p2)
        root = fmin(r1, r2);
      else if (p1)
        root = r1;
      else if (p2)
        root = r2;
    }
  }
  if (!(root > 0) || !isfinite(root)) {
    if (err == NULL) return DOCK_ERR_NUMERIC; /* the peak search is only for the message */
    double m2_at;
    double peak = e_I_peak_over_m2(m1, m3, m4, &m2_at);
    if (isinf(m2_at))
      return dock_fail(err, DOCK_ERR_NUMERIC,
                       "no positive m2 gives e_I = %g for m1 = %g, m3 = %g, m4 = %g kg: e_I stays below %.6g (m2 -> inf)",
                       e_I_wanted, m1, m3, m4, peak);
    return dock_fail(err, DOCK_ERR_NUMERIC,
                     "no positive m2 gives e_I = %g for m1 = %g, m3 = %g, m4 = %g kg: e_I(m2) peaks at %.6g (m2 = %.4g kg)",
                     e_I_wanted, m1, m3, m4, peak, m2_at);
  }
  /* One Newton polish on the quadratic itself. */
  double f = (A * root + B) * root + C, df = 2.0 * A * root + B;
  if (df != 0 && isfinite(f / df)) {
    double polished = root - f / df;
    if (polished > 0) root = polished;
  }
  *m2 = root;
  return DOCK_OK;
}

int dock_design_compute(const dock_params *prm, dock_design *d, dock_error *err)
{
  if (prm == NULL || d == NULL) return dock_fail(err, DOCK_ERR_BAD_PARAM, "dock_design_compute: NULL argument");
  if (!prm->finalized)
    return dock_fail(err, DOCK_ERR_BAD_PARAM,
                     "dock_design_compute: the scenario is not finalized (call dock_params_finalize first)");

  dock_design r;
  r.mu_i = dock_mu_i(prm);
  r.mu_c = dock_mu_c(prm);
  r.mu_t = prm->m3 * prm->m4 / (prm->m3 + prm->m4);
  r.m_c = prm->m1 + prm->m2;
  r.m_t = prm->m3 + prm->m4;
  r.m_i_ef = r.m_c * r.m_t / (r.m_c + r.m_t);
  r.e_I = r.mu_i / r.m_i_ef;
  r.U_post_ratio = 1.0 - (1.0 + prm->e_star) * r.e_I;
  r.K_i = prm->K_i;
  r.t_imp = M_PI * sqrt(r.mu_i / r.K_i);

  /* Eq. 28: u_max = P_y / (m3 omega_y) >= r2y with P_y = (1 + e*) U mu_i tan(theta). */
  double theta = prm->theta_deg * M_PI / 180.0;
  double U_scale = prm->m3 * prm->r2y * tan(theta) / ((1.0 + prm->e_star) * r.mu_i);
  r.U_min = U_scale * sqrt(prm->k_ty / r.mu_t);
  r.U_min_anchored = U_scale * sqrt(prm->k_ty / prm->m3);
  double U_required = fmax(r.U_min, r.U_min_anchored);
  r.U_cmd = U_required * prm->U_margin;
  r.U_planned = prm->given[DOCK_DP_U] ? prm->U : r.U_cmd;

  r.m_f = prm->m_f;
  r.k_f = prm->k_f;
  r.b_f = prm->b_f;
  dock_impedance_gains(prm, &r.k_p, &r.k_d);
  r.omega_cl = sqrt(r.k_f / r.m_f);
  r.t_settle = settling_constant_2pct() / r.omega_cl;

  if (dock_design_m2_for_e_I(prm->m1, prm->m3, prm->m4, prm->e_I_wanted, &r.m2_for_e_I, NULL) != DOCK_OK) r.m2_for_e_I = NAN;

  r.req1_ok = r.e_I < 0.5;
  r.req2_ok = r.U_planned >= U_required;

  bool finite = isfinite(r.e_I) && isfinite(r.t_imp) && isfinite(r.U_min) && isfinite(r.U_min_anchored) && isfinite(r.k_p) &&
                isfinite(r.k_d) && isfinite(r.t_settle);
  if (!finite)
    return dock_fail(err, DOCK_ERR_NUMERIC, "dock_design_compute: a design quantity is not finite (check the masses and gains)");
  *d = r;
  return DOCK_OK;
}

double dock_design_settling_constant(void) { return settling_constant_2pct(); }

double dock_design_U_required(const dock_design *d) { return fmax(d->U_min, d->U_min_anchored); }

void dock_design_plan_at(dock_design *d, double U)
{
  d->U_planned = U;
  d->req2_ok = U >= dock_design_U_required(d);
}
