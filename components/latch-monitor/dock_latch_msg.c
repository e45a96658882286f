/* The latch monitor's messages (dock_latch_msg.h). */
#include "dock_latch_msg.h"

#include <stdio.h>
#include <string.h>

#define COPY_SUMMARY(DST, SRC)                                             \
  do {                                                                     \
    (DST)->latched = (SRC)->latched;                                       \
    (DST)->contacts = (SRC)->contacts;                                     \
    (DST)->contacts_before_latch = (SRC)->contacts_before_latch;           \
    (DST)->has_t_latch = (SRC)->has_t_latch;                               \
    (DST)->t_latch = (SRC)->t_latch;                                       \
    (DST)->has_t_first_contact = (SRC)->has_t_first_contact;               \
    (DST)->t_first_contact = (SRC)->t_first_contact;                       \
    (DST)->has_t_first_end = (SRC)->has_t_first_end;                       \
    (DST)->t_first_end = (SRC)->t_first_end;                               \
    (DST)->has_y3_peak = (SRC)->has_y3_peak;                               \
    (DST)->y3_peak_after_first_impact = (SRC)->y3_peak_after_first_impact; \
    (DST)->has_u_rel_pre = (SRC)->has_u_rel_pre;                           \
    (DST)->U_rel_pre = (SRC)->U_rel_pre;                                   \
    (DST)->has_u_rel_post = (SRC)->has_u_rel_post;                         \
    (DST)->U_rel_post_first = (SRC)->U_rel_post_first;                     \
    (DST)->max_penetration = (SRC)->max_penetration;                       \
    (DST)->has_t_model_limit = (SRC)->has_t_model_limit;                   \
    (DST)->t_model_limit = (SRC)->t_model_limit;                           \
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

int dock_latch_check_status(const Docking_LatchStatus *s, const dock_sample_limits *l, dock_error *err)
{
  DOCK_CHK_TRY(dock_check_latch_status_fields(s, l, err));
  dock_chk c = {"LatchStatus", (long long)s->step, l, err};
  if (s->verdict < (int32_t)DOCK_LATCH_VERDICT_PENDING || s->verdict > (int32_t)DOCK_LATCH_VERDICT_MODEL_LIMIT)
    return dock_chk_refuse(&c, "verdict = %d: not a dock_latch_verdict", (int)s->verdict);
  const char *name = dock_latch_verdict_name((dock_latch_verdict)s->verdict);
  if (strcmp(s->verdict_name, name) != 0)
    return dock_chk_refuse(&c, "verdict_name '%s' is not the name of verdict %d (%s)", s->verdict_name, (int)s->verdict, name);
  bool latched_verdict = s->verdict == (int32_t)DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT ||
                         s->verdict == (int32_t)DOCK_LATCH_VERDICT_LATCHED_MULTIPLE_IMPACTS;
  if (latched_verdict && !s->latched) return dock_chk_refuse(&c, "verdict %s but latched is false", s->verdict_name);
  return DOCK_OK;
}

int dock_latch_check_status_any(const void *s, const dock_sample_limits *l, dock_error *err)
{
  return dock_latch_check_status((const Docking_LatchStatus *)s, l, err);
}
