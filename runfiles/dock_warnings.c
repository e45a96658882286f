/* Warnings about a run (dock_warnings.h). */
#include "dock_warnings.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* [m] the model's validity is left only beyond this (a row's rounding is no warning) */
#define PENETRATION_SLACK_M 1e-9

static void add(dock_warning *w, int *n, const char *code, const char *fmt, ...)
{
  if (*n >= DOCK_MAX_WARNINGS) return;
  w[*n].code = code;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(w[*n].text, sizeof w[*n].text, fmt, ap);
  va_end(ap);
  (*n)++;
}

/* The physical parameters a mission of one's own must give; left out, they are case F's. */
static const dock_param_id MISSION[] = {DOCK_DP_m1,   DOCK_DP_m2,   DOCK_DP_m3,  DOCK_DP_m4,        DOCK_DP_k_t, DOCK_DP_b_t,
                                        DOCK_DP_k_ty, DOCK_DP_b_ty, DOCK_DP_r2y, DOCK_DP_theta_deg, DOCK_DP_K_i, DOCK_DP_e_star};

/* By value, not by the `given` flags: the recorder's scenario comes as canonical text, in which
 * every value is written, so only the values tell the same story on both sides. */
static void defaults_left(const dock_params *p, dock_warning *w, int *n)
{
  dock_params f;
  dock_params_defaults(&f);
  char names[160] = "";
  int k = 0;
  for (size_t i = 0; i < sizeof MISSION / sizeof MISSION[0]; i++) {
    dock_param_id id = MISSION[i];
    if (dock_params_get(p, id) != dock_params_get(&f, id)) continue;
    size_t len = strlen(names);
    snprintf(names + len, sizeof names - len, "%s%s", k++ ? ", " : "", dock_param_info_of(id)->name);
  }
  if (k > 0)
    add(w, n, "defaults", "%d physical parameters at case F's values (%s)%s", k, names,
        p->e_star == 1.0 ? "; e_star = 1, a perfectly elastic contact, is optimistic" : "");
}

int dock_warnings(const dock_params *p, const dock_loads *l, dock_warning *w)
{
  int n = 0;
  defaults_left(p, w, &n);
  if (p->theta_deg < 5)
    add(w, &n, "theta_deg_small", "theta_deg = %g: a cone angle below 5 degrees (radians given for degrees?)", p->theta_deg);
  if (p->given[DOCK_DP_U] && p->U > 5) add(w, &n, "U_large", "U = %g m/s: above 5 m/s (mm/s or cm/s meant?)", p->U);
  if (l == NULL || !l->any) return n;
  if (l->stroke_min < 0)
    add(w, &n, "stroke_negative",
        "the arm stroke x2 - x1 reached %.4g m: the base passes through the probe (no end stop in the model)", l->stroke_min);
  if (l->link_defl_min < -p->l_t)
    add(w, &n, "drogue_through_base",
        "the drogue link compressed by %.4g m, more than its %g m length: the drogue passes through its base", -l->link_defl_min,
        p->l_t);
  if (l->y3_min < -p->r2y - PENETRATION_SLACK_M)
    add(w, &n, "pawl_beyond_rest",
        "the pawl reached y3 = %.4g m, beyond its rest at %g m (after the capture the model lets it swing through the probe)",
        l->y3_min, -p->r2y);
  return n;
}
