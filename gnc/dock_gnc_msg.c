/* The GNC's messages (dock_gnc_msg.h). */
#include "dock_gnc_msg.h"

void dock_conv_plan(const dock_design *d, Docking_ApproachPlan *s)
{
  s->mu_i = d->mu_i;
  s->mu_c = d->mu_c;
  s->mu_t = d->mu_t;
  s->m_i_ef = d->m_i_ef;
  s->e_I = d->e_I;
  s->U_post_ratio = d->U_post_ratio;
  s->t_imp = d->t_imp;
  s->K_i = d->K_i;
  s->U_min = d->U_min;
  s->U_min_anchored = d->U_min_anchored;
  s->U_cmd = d->U_cmd;
  s->U_planned = d->U_planned;
  s->k_p = d->k_p;
  s->k_d = d->k_d;
  s->omega_cl = d->omega_cl;
  s->t_settle = d->t_settle;
  s->m2_for_e_I = d->m2_for_e_I;
  s->req1_ok = d->req1_ok;
  s->req2_ok = d->req2_ok;
}
