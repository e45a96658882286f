/* Discrete impedance controller (docs/model.md, section 5). */
#include "dock_impedance.h"

#include <math.h>
#include <string.h>

int dock_impedance_config_from_params(const dock_params *prm, dock_impedance_config *cfg, dock_error *err)
{
  if (prm == NULL || !prm->finalized) return dock_fail(err, DOCK_ERR_BAD_PARAM, "impedance: parameters not finalized");
  /* prm holds what the flight software knows: the design values, never a study's dispersed truth */
  double mu_c = dock_mu_c(prm);
  dock_impedance_gains(prm, &cfg->k_p, &cfg->k_d);
  if (prm->load_cell == DOCK_LOAD_CELL_NONE && prm->m_f != prm->m2)
    return dock_fail(err, DOCK_ERR_BAD_PARAM,
                     "impedance: m_f = %g differs from m2 = %g, which needs the probe's contact force (eq. 5): "
                     "declare load_cell=ideal, or leave m_f at m2",
                     prm->m_f, prm->m2);
  cfg->k_force = prm->load_cell == DOCK_LOAD_CELL_NONE ? 0.0 : mu_c * (1.0 / prm->m2 - 1.0 / prm->m_f);
  cfg->L0 = prm->L0;
  cfg->F_c_max = prm->F_c_max;
  cfg->delay_steps = prm->control_delay_steps;
  return DOCK_OK;
}

int dock_impedance_init(dock_impedance *c, const dock_impedance_config *cfg, dock_error *err)
{
  if (!isfinite(cfg->k_p) || !isfinite(cfg->k_d) || !isfinite(cfg->k_force) || !isfinite(cfg->L0))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "impedance: gains must be finite");
  if (cfg->delay_steps < 0 || cfg->delay_steps > DOCK_IMPEDANCE_MAX_DELAY)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "impedance: control_delay_steps = %d outside [0, %d]", cfg->delay_steps,
                     DOCK_IMPEDANCE_MAX_DELAY);
  if (!(cfg->F_c_max > 0.0)) return dock_fail(err, DOCK_ERR_BAD_PARAM, "impedance: F_c_max = %g must be > 0", cfg->F_c_max);
  memset(c, 0, sizeof *c);
  c->cfg = *cfg;
  return DOCK_OK;
}

void dock_impedance_reset(dock_impedance *c)
{
  memset(c->pending, 0, sizeof c->pending);
  c->step = 0;
}

int dock_impedance_step(dock_impedance *c, const dock_impedance_input *in, double *F_c_issued, double *F_c_applied)
{
  if (!isfinite(in->extension) || !isfinite(in->extension_rate) || !isfinite(in->F_ix)) return DOCK_ERR_BAD_INPUT;
  const dock_impedance_config *g = &c->cfg;
  double d = in->extension - g->L0;
  double f = -g->k_p * d - g->k_d * in->extension_rate + g->k_force * in->F_ix;
  if (f > g->F_c_max) f = g->F_c_max;
  if (f < -g->F_c_max) f = -g->F_c_max;
  *F_c_issued = f;
  /* ring of delay_steps + 1 slots: the slot written now is read delay_steps samples later;
   * slots never written yet hold 0, the actuator's force before the first command arrives */
  int n = g->delay_steps + 1;
  int slot = (int)(c->step % n);
  c->pending[slot] = f;
  int64_t src = c->step - g->delay_steps;
  *F_c_applied = (src >= 0) ? c->pending[(int)(src % n)] : 0.0;
  c->step++;
  return DOCK_OK;
}
