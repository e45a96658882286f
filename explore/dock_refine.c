/* The lowest first-impact latch velocity: coarse upward scan, then bisection of the first transition. */
#include "dock_refine.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dock_design.h"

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

/* Does velocity U pass? For --refine: one run latches at impact 1. For --robust: P(first) >= P. */
typedef struct judge {
  const dock_params *prm;
  const dock_refine_opts *o;
  plant *pl;          /* --refine */
  long runs, errors;
  double last_P;
} judge;

typedef struct mc_ctx {
  dock_params nominal;
  const dock_refine_opts *o;
} mc_ctx;

typedef struct mc_slot {
  int first, error;
} mc_slot;

static int mc_work(void *ctx, long i, void *slot, plant *pl, dock_error *err)
{
  mc_ctx *c = ctx;
  dock_params p;
  int rc = dock_disperse(&c->nominal, c->o->disp, c->o->n_disp, c->o->seed, (uint64_t)i, &p, NULL, err);
  if (rc != DOCK_OK) return rc;
  bool first = false;
  rc = dock_explore_first_latch(&p, pl, true, &first, err);
  ((mc_slot *)slot)->first = rc == DOCK_OK && first;
  ((mc_slot *)slot)->error = rc != DOCK_OK;
  /* A run the core refuses mid-way counts as not latched (and is counted); bad parameters stop the search. */
  return rc == DOCK_ERR_BAD_PARAM ? rc : DOCK_OK;
}

static int judge_U(judge *J, double U, bool *pass, dock_error *err)
{
  dock_params p = *J->prm;
  int rc = dock_explore_set(&p, DP_U, U, err);
  if (rc != DOCK_OK) return rc;
  if (J->o->n_disp == 0 && J->o->P <= 0) { /* --refine */
    J->runs++;
    rc = dock_explore_first_latch(&p, J->pl, true, pass, err);
    if (rc != DOCK_OK && rc != DOCK_ERR_BAD_PARAM) { /* refused mid-way: not a latch, counted */
      J->errors++;
      *pass = false;
      rc = DOCK_OK;
    }
    return rc;
  }
  mc_ctx c;
  c.nominal = p;
  dock_explore_hold_design(&c.nominal);
  c.o = J->o;
  long n = J->o->runs;
  mc_slot *slots = calloc((size_t)n, sizeof *slots);
  unsigned char *done = calloc((size_t)n, 1);
  if (slots == NULL || done == NULL) {
    free(slots);
    free(done);
    return dock_fail(err, DOCK_ERR_IO, "out of memory");
  }
  dock_parallel par = {J->o->threads, 0, 1, NULL, NULL, NULL, NULL, NULL};
  rc = dock_parallel_for(n, sizeof *slots, slots, done, mc_work, &c, &par, err);
  long k = 0;
  for (long i = 0; i < n; i++) {
    k += slots[i].first;
    J->errors += slots[i].error;
  }
  free(slots);
  free(done);
  J->runs += n;
  J->last_P = (double)k / (double)n;
  *pass = J->last_P >= J->o->P;
  return rc;
}

static int search(judge *J, dock_refine_result *r, dock_error *err)
{
  const dock_refine_opts *o = J->o;
  dock_design d;
  int rc = dock_design_compute(J->prm, &d, err);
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
    if ((rc = judge_U(J, U, &pass, err)) != DOCK_OK) return rc;
    if (pass) {
      hi = U;
      r->P_first = J->last_P;
      if (i == 0) r->at_floor = true;
      break;
    }
    lo = U;
    r->P_below = J->last_P;
  }
  r->runs = J->runs;
  r->errors = J->errors;
  if (isnan(hi)) return DOCK_OK; /* nothing in the scan latches at impact 1 */
  r->found = true;
  if (!r->at_floor) {
    while (hi - lo > o->tol) {
      double m = 0.5 * (lo + hi);
      bool pass;
      if ((rc = judge_U(J, m, &pass, err)) != DOCK_OK) return rc;
      if (pass) {
        hi = m;
        r->P_first = J->last_P;
      } else {
        lo = m;
        r->P_below = J->last_P;
      }
    }
    r->U_below = lo;
  }
  r->U_first = hi;
  r->U_cmd = hi * J->prm->U_margin;
  r->runs = J->runs;
  r->errors = J->errors;
  return DOCK_OK;
}

int dock_refine_first_latch(const dock_params *prm, const dock_refine_opts *o, plant *pl, dock_refine_result *r,
                            dock_error *err)
{
  dock_refine_opts oo = *o;
  oo.n_disp = 0;
  oo.P = 0;
  judge J = {prm, &oo, pl, 0, 0, NAN};
  return search(&J, r, err);
}

int dock_refine_robust(const dock_params *prm, const dock_refine_opts *o, dock_refine_result *r, dock_error *err)
{
  if (!(o->P > 0 && o->P <= 1)) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--robust P = %g must be in (0, 1]", o->P);
  if (o->runs < 1) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--runs must be at least 1");
  for (int i = 0; i < o->n_disp; i++) {
    int rc = dock_dispersion_check(prm, &o->disp[i], err);
    if (rc != DOCK_OK) return rc;
  }
  judge J = {prm, o, NULL, 0, 0, NAN};
  /* With no dispersion the runs are all the same: still a valid (if wasteful) estimate. */
  return search(&J, r, err);
}

int dock_refine_plan(const dock_params *prm, double *U, bool *refined, dock_error *err)
{
  *refined = false;
  if (prm->plan != DOCK_PLAN_REFINE || prm->given[DP_U]) return DOCK_OK;
  plant *pl = malloc(sizeof *pl);
  if (pl == NULL) return dock_fail(err, DOCK_ERR_IO, "plan = refine: out of memory");
  dock_refine_opts o;
  dock_refine_opts_defaults(&o);
  dock_refine_result r;
  int rc = dock_refine_first_latch(prm, &o, pl, &r, err);
  free(pl);
  if (rc != DOCK_OK) return rc;
  if (!r.found)
    return dock_fail(err, DOCK_ERR_NUMERIC,
                     "plan = refine: no first-impact latch between %g and %g x U_req = %.6g m/s; give U instead",
                     o.scan_lo, o.scan_hi, r.U_req);
  *U = r.U_cmd;
  *refined = true;
  return DOCK_OK;
}
