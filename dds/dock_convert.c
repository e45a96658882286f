/* Library structs <-> IDL samples. */
#include "dock_convert.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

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

#define COPY_SUMMARY(DST, SRC)                                   \
  do {                                                           \
    (DST)->latched = (SRC)->latched;                             \
    (DST)->contacts = (SRC)->contacts;                           \
    (DST)->contacts_before_latch = (SRC)->contacts_before_latch; \
    (DST)->has_t_latch = (SRC)->has_t_latch;                     \
    (DST)->t_latch = (SRC)->t_latch;                             \
    (DST)->has_t_first_contact = (SRC)->has_t_first_contact;     \
    (DST)->t_first_contact = (SRC)->t_first_contact;             \
    (DST)->has_t_first_end = (SRC)->has_t_first_end;             \
    (DST)->t_first_end = (SRC)->t_first_end;                     \
    (DST)->has_y3_peak = (SRC)->has_y3_peak;                     \
    (DST)->y3_peak_after_first_impact = (SRC)->y3_peak_after_first_impact; \
    (DST)->has_u_rel_pre = (SRC)->has_u_rel_pre;                 \
    (DST)->U_rel_pre = (SRC)->U_rel_pre;                         \
    (DST)->has_u_rel_post = (SRC)->has_u_rel_post;               \
    (DST)->U_rel_post_first = (SRC)->U_rel_post_first;           \
    (DST)->max_penetration = (SRC)->max_penetration;             \
    (DST)->has_t_model_limit = (SRC)->has_t_model_limit;         \
    (DST)->t_model_limit = (SRC)->t_model_limit;                 \
  } while (0)

void dock_conv_status_from_summary(const dock_latch_summary *sum, Docking_LatchStatus *s)
{
  s->verdict = (int32_t)sum->verdict;
  snprintf(s->verdict_name, sizeof s->verdict_name, "%s", dock_latch_verdict_name(sum->verdict));
  COPY_SUMMARY(s, sum);
}

void dock_conv_summary_from_status(const Docking_LatchStatus *s, dock_latch_summary *sum)
{
  memset(sum, 0, sizeof *sum);
  sum->verdict = (dock_latch_verdict)s->verdict;
  COPY_SUMMARY(sum, s);
}

void dock_conv_edge_from_obs(const dock_latch_obs *o, Docking_LatchEdge *e)
{
  e->kind = (Docking_LatchEdgeKind)o->kind;
  e->t = o->t;
  e->p = o->p;
  e->y3 = o->y3;
  e->u_rel = o->u_rel;
}

void dock_conv_obs_from_edge(const Docking_LatchEdge *e, dock_latch_obs *o)
{
  o->kind = (dock_latch_obs_kind)e->kind;
  o->t = e->t;
  o->p = e->p;
  o->y3 = e->y3;
  o->u_rel = e->u_rel;
}

void dock_conv_truth_from_row(const dock_row *row, Docking_PlantTruth *s)
{
  s->step = row->k;
  s->t = row->t;
  memcpy(s->x, row->x, sizeof s->x);
  s->F_ix = row->F_ix;
  s->F_iy = row->F_iy;
  s->F_c = row->F_c;
  s->F_thr = row->F_thr;
  s->F_c_applied = row->F_c_applied;
  s->mode = (int32_t)row->mode;
  s->cmd_step = row->cmd_step;
}

void dock_conv_row_from_truth(const Docking_PlantTruth *s, dock_row *row)
{
  row->k = s->step;
  row->t = s->t;
  memcpy(row->x, s->x, sizeof row->x);
  row->F_ix = s->F_ix;
  row->F_iy = s->F_iy;
  row->F_c = s->F_c;
  row->F_thr = s->F_thr;
  row->F_c_applied = s->F_c_applied;
  row->mode = (dock_plant_mode)s->mode;
  row->cmd_step = s->cmd_step;
}

void dock_conv_event_to_sample(const dock_plant_event *ev, Docking_PlantEvent *s)
{
  s->kind = (int32_t)ev->kind;
  s->t = ev->t;
  memcpy(s->x, ev->x, sizeof s->x);
}

void dock_conv_event_from_sample(const Docking_PlantEvent *s, dock_plant_event *ev)
{
  ev->kind = (dock_plant_event_kind)s->kind;
  ev->t = s->t;
  memcpy(ev->x, s->x, sizeof ev->x);
}

