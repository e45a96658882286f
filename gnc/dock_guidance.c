/* Guided approach: velocity loop, thrust cut-off, hold and back-away. */
#include "dock_guidance.h"

#include <math.h>
#include <string.h>

const char *dock_guidance_mode_name(dock_guidance_mode m)
{
  switch (m) {
    case DOCK_GUIDANCE_ACCELERATE: return "ACCELERATE";
    case DOCK_GUIDANCE_COAST: return "COAST";
    case DOCK_GUIDANCE_HOLD: return "HOLD";
    case DOCK_GUIDANCE_BACK_AWAY: return "BACK_AWAY";
    case DOCK_GUIDANCE_STATION_KEEP: return "STATION_KEEP";
    default: return "UNKNOWN";
  }
}

int dock_guidance_config_from_params(const dock_params *prm, double U_cmd, dock_guidance_config *cfg, dock_error *err)
{
  if (prm == NULL || !prm->finalized) return dock_fail(err, DOCK_ERR_BAD_PARAM, "guidance: parameters not finalized");
  cfg->U_cmd = U_cmd;
  cfg->m_c = prm->m1 + prm->m2;
  cfg->v_gain = prm->v_gain;
  cfg->thrust_max = prm->thrust_max;
  cfg->thrust_cutoff = prm->thrust_cutoff;
  cfg->standoff = prm->standoff;
  return DOCK_OK;
}

int dock_guidance_init(dock_guidance *g, const dock_guidance_config *cfg, dock_error *err)
{
  if (!(cfg->U_cmd > 0.0) || !isfinite(cfg->U_cmd))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "guidance: U_cmd = %g must be finite and > 0", cfg->U_cmd);
  if (!(cfg->m_c > 0.0) || !(cfg->v_gain > 0.0) || !(cfg->thrust_max > 0.0) || !(cfg->thrust_cutoff >= 0.0) ||
      !(cfg->standoff > cfg->thrust_cutoff))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "guidance: mass, gain and thrust must be > 0, standoff > cutoff >= 0");
  memset(g, 0, sizeof *g);
  g->cfg = *cfg;
  return DOCK_OK;
}

void dock_guidance_reset(dock_guidance *g) { g->mode = DOCK_GUIDANCE_ACCELERATE; }

static double velocity_loop(const dock_guidance_config *c, double v_target, double u_rel)
{
  double f = c->m_c * c->v_gain * (v_target - u_rel);
  return fmax(-c->thrust_max, fmin(c->thrust_max, f));
}

int dock_guidance_step(dock_guidance *g, const dock_guidance_input *in, double *F_thr)
{
  if (!isfinite(in->gap) || !isfinite(in->u_rel)) return DOCK_ERR_BAD_INPUT;
  const dock_guidance_config *c = &g->cfg;
  if (in->latch == DOCK_GUIDANCE_LATCH_LATCHED) g->mode = DOCK_GUIDANCE_HOLD;
  if (in->latch == DOCK_GUIDANCE_LATCH_FAILED && g->mode != DOCK_GUIDANCE_STATION_KEEP) g->mode = DOCK_GUIDANCE_BACK_AWAY;
  if (g->mode == DOCK_GUIDANCE_ACCELERATE && in->gap <= c->thrust_cutoff) g->mode = DOCK_GUIDANCE_COAST;
  if (g->mode == DOCK_GUIDANCE_BACK_AWAY && in->gap >= c->standoff) g->mode = DOCK_GUIDANCE_STATION_KEEP;
  switch (g->mode) {
    case DOCK_GUIDANCE_ACCELERATE: *F_thr = velocity_loop(c, c->U_cmd, in->u_rel); break;
    case DOCK_GUIDANCE_BACK_AWAY: *F_thr = velocity_loop(c, -0.5 * c->U_cmd, in->u_rel); break;
    case DOCK_GUIDANCE_STATION_KEEP: *F_thr = velocity_loop(c, 0.0, in->u_rel); break;
    default: *F_thr = 0.0; break;
  }
  return DOCK_OK;
}

dock_guidance_latch_state dock_guidance_latch_from_summary(bool latched, bool has_u_rel_post, double U_rel_post_first)
{
  if (latched) return DOCK_GUIDANCE_LATCH_LATCHED;
  if (has_u_rel_post && U_rel_post_first < 0.0) return DOCK_GUIDANCE_LATCH_FAILED; /* rebound seen */
  return DOCK_GUIDANCE_LATCH_PENDING;
}
