/* The lowest first-impact latch velocity: coarse upward scan, then bisection of the first transition. */
#include "dock_refine.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dock_design.h"
#include "dock_run.h"

void dock_refine_opts_defaults(dock_refine_opts *o)
{
  memset(o, 0, sizeof *o);
  o->scan_lo = 0.1;
  o->scan_hi = 4.0;
  o->n_scan = 40;
  o->tol = 1e-4;
  o->runs = 200;
  o->seed = 1;
  o->P = 0.9;
  o->threads = 1;
}

typedef struct judge_state {
  const dock_params *prm;
  const dock_refine_opts *o;
  dock_refine_judge judge;
  void *ctx;
  long runs, errors;
  double last_P;
} judge_state;

/* Does velocity U pass? */
static int judge_U(judge_state *J, double U, bool *pass, dock_error *err)
{
  dock_params p = *J->prm;
  int rc = dock_params_set_number(&p, DOCK_DP_U, U, err);
  if (rc != DOCK_OK) return rc;
  return J->judge(J->ctx, &p, pass, &J->last_P, &J->runs, &J->errors, err);
}

#define STOP_DECIDED 7

static int on_event_first(void *user, const dock_plant_event *ev)
{
  int *contact_begins = user;
  if (ev->kind == DOCK_PLANT_EV_CONTACT_BEGIN && ++*contact_begins >= 2) return STOP_DECIDED;
  return DOCK_OK;
}

int dock_refine_latches_first(const dock_params *prm, const dock_params *design, dock_plant *pl, bool early_stop,
                              bool *first_latch, dock_error *err)
{
  int contact_begins = 0;
  dock_run_sink sink = {&contact_begins, NULL, on_event_first};
  dock_run_result res;
  int rc = dock_run_designed(prm, design ? design : prm, pl, early_stop ? &sink : NULL, &res, err);
  if (rc == STOP_DECIDED) { /* impact 2 began before any capture could count as first-impact */
    *first_latch = false;
    if (err) err->msg[0] = '\0';
    return DOCK_OK;
  }
  if (rc != DOCK_OK) return rc;
  *first_latch = res.summary.verdict == DOCK_LATCH_VERDICT_LATCHED_FIRST_IMPACT;
  return DOCK_OK;
}

/* --refine: one run latches at impact 1; a run the core refuses mid-way is no latch, counted. */
static int first_latch_judge(void *ctx, const dock_params *p, bool *pass, double *P, long *runs, long *errors, dock_error *err)
{
  (void)P;
  (*runs)++;
  int rc = dock_refine_latches_first(p, NULL, ctx, true, pass, err);
  if (rc != DOCK_OK && rc != DOCK_ERR_BAD_PARAM) {
    (*errors)++;
    *pass = false;
    rc = DOCK_OK;
  }
  return rc;
}

int dock_refine_search(const dock_params *prm, const dock_refine_opts *o, dock_refine_judge judge, void *ctx,
                       dock_refine_result *r, dock_error *err)
{
  judge_state J = {prm, o, judge, ctx, 0, 0, NAN};
  dock_design d;
  int rc = dock_design_compute(prm, &d, err);
  if (rc != DOCK_OK) return rc;
  memset(r, 0, sizeof *r);
  r->U_req = dock_design_U_required(&d);
  r->U_first = r->U_below = r->U_cmd = NAN;
  r->P_first = r->P_below = NAN;
  if (o->n_scan < 2 || !(o->scan_hi > o->scan_lo) || !(o->scan_lo > 0) || !(o->tol > 0))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "refine: bad scan (need 0 < lo < hi, n >= 2, tol > 0)");
  double lo = NAN, hi = NAN;
  for (int i = 0; i < o->n_scan; i++) {
    double U = r->U_req * (o->scan_lo + (o->scan_hi - o->scan_lo) * (double)i / (double)(o->n_scan - 1));
    bool pass;
    if ((rc = judge_U(&J, U, &pass, err)) != DOCK_OK) return rc;
    if (pass) {
      hi = U;
      r->P_first = J.last_P;
      if (i == 0) r->at_floor = true;
      break;
    }
    lo = U;
    r->P_below = J.last_P;
  }
  r->runs = J.runs;
  r->errors = J.errors;
  if (isnan(hi)) return DOCK_OK; /* nothing in the scan latches at impact 1 */
  r->found = true;
  if (!r->at_floor) {
    while (hi - lo > o->tol) {
      double m = 0.5 * (lo + hi);
      bool pass;
      if ((rc = judge_U(&J, m, &pass, err)) != DOCK_OK) return rc;
      if (pass) {
        hi = m;
        r->P_first = J.last_P;
      } else {
        lo = m;
        r->P_below = J.last_P;
      }
    }
    r->U_below = lo;
  }
  r->U_first = hi;
  r->U_cmd = hi * J.prm->U_margin;
  r->runs = J.runs;
  r->errors = J.errors;
  return DOCK_OK;
}

int dock_refine_first_latch(const dock_params *prm, const dock_refine_opts *o, dock_plant *pl, dock_refine_result *r,
                            dock_error *err)
{
  dock_refine_opts oo = *o;
  oo.n_disp = 0;
  oo.P = 0;
  return dock_refine_search(prm, &oo, first_latch_judge, pl, r, err);
}

int dock_refine_plan(const dock_params *prm, double *U, bool *refined, dock_error *err)
{
  *refined = false;
  if (prm->plan != DOCK_PLAN_REFINE || prm->given[DOCK_DP_U]) return DOCK_OK;
  dock_plant *pl = malloc(sizeof *pl);
  if (pl == NULL) return dock_fail(err, DOCK_ERR_IO, "plan = refine: out of memory");
  dock_refine_opts o;
  dock_refine_opts_defaults(&o);
  dock_refine_result r;
  int rc = dock_refine_first_latch(prm, &o, pl, &r, err);
  free(pl);
  if (rc != DOCK_OK) return rc;
  if (!r.found)
    return dock_fail(err, DOCK_ERR_NUMERIC,
                     "plan = refine: no first-impact latch between %g and %g x U_req = %.6g m/s; give U instead", o.scan_lo,
                     o.scan_hi, r.U_req);
  *U = r.U_cmd;
  *refined = true;
  return DOCK_OK;
}
