/* dock-design --robust P: gnc/dock_refine.h's search with a Monte Carlo judge. */
#include "dock_robust.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dock_design.h"

typedef struct mc_ctx {
  dock_params nominal;
  const dock_refine_opts *o;
  uint64_t seed; /* the draws' seed: dock_robust_draws_seed(o->seed) */
} mc_ctx;

typedef struct mc_slot {
  int first, error;
} mc_slot;

static int mc_work(void *ctx, long i, void *slot, dock_plant *pl, dock_error *err)
{
  mc_ctx *c = ctx;
  dock_params p;
  int rc = dock_disperse(&c->nominal, c->o->disp, c->o->n_disp, c->seed, (uint64_t)i, &p, NULL, err);
  if (rc != DOCK_OK) return rc;
  bool first = false;
  rc = dock_refine_latches_first(&p, &c->nominal, pl, true, &first, err);
  ((mc_slot *)slot)->first = rc == DOCK_OK && first;
  ((mc_slot *)slot)->error = rc != DOCK_OK;
  /* A run the core refuses mid-way counts as not latched (and is counted); bad parameters stop the search. */
  return rc == DOCK_ERR_BAD_PARAM ? rc : DOCK_OK;
}

int dock_robust_probability(const dock_params *p, const dock_refine_opts *o, double *P, long *errors, dock_error *err)
{
  mc_ctx c;
  c.nominal = *p;
  dock_explore_hold_design(&c.nominal);
  c.o = o;
  c.seed = dock_robust_draws_seed(o->seed);
  long n = o->runs;
  mc_slot *slots = calloc((size_t)n, sizeof *slots);
  unsigned char *done = calloc((size_t)n, 1);
  if (slots == NULL || done == NULL) {
    free(slots);
    free(done);
    return dock_fail(err, DOCK_ERR_IO, "out of memory");
  }
  dock_parallel par = {o->threads, 0, 1, NULL, NULL, NULL, NULL, NULL};
  int rc = dock_parallel_for(n, sizeof *slots, slots, done, mc_work, &c, &par, err);
  long k = 0;
  for (long i = 0; i < n; i++) {
    k += slots[i].first;
    *errors += slots[i].error;
  }
  free(slots);
  free(done);
  *P = (double)k / (double)n;
  return rc;
}

/* --robust: P(first-impact latch) over o->runs dispersed runs (the same draws at every velocity:
 * common random numbers) is at least o->P. */
static int robust_judge(void *ctx, const dock_params *p, bool *pass, double *P, long *runs, long *errors, dock_error *err)
{
  const dock_refine_opts *o = ctx;
  int rc = dock_robust_probability(p, o, P, errors, err);
  *runs += o->runs;
  *pass = *P >= o->P;
  return rc;
}

/* Every dispersion inside its parameter's range: U's at both ends of the velocity scan (the
 * scenario's own U is not the nominal one: the search sets it). */
static int check_dispersions(const dock_params *prm, const dock_refine_opts *o, dock_error *err)
{
  dock_design d;
  int rc = dock_design_compute(prm, &d, err);
  if (rc != DOCK_OK) return rc;
  double U_req = dock_design_U_required(&d);
  for (int i = 0; i < o->n_disp && rc == DOCK_OK; i++) {
    if (o->disp[i].id != DOCK_DP_U) {
      rc = dock_dispersion_check(prm, &o->disp[i], err);
      continue;
    }
    dock_params at = *prm;
    at.U = U_req * o->scan_lo;
    rc = dock_dispersion_check(&at, &o->disp[i], err);
    at.U = U_req * o->scan_hi;
    if (rc == DOCK_OK) rc = dock_dispersion_check(&at, &o->disp[i], err);
  }
  return rc;
}

int dock_refine_robust(const dock_params *prm, const dock_refine_opts *o, dock_refine_result *r, dock_error *err)
{
  if (!(o->P > 0 && o->P <= 1)) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--robust P = %g must be in (0, 1]", o->P);
  if (o->runs < 1) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--runs must be at least 1");
  int rc = check_dispersions(prm, o, err);
  if (rc != DOCK_OK) return rc;
  /* With nothing dispersed the runs are all the same: the answer is --refine's (the caller says so). */
  return dock_refine_search(prm, o, robust_judge, (void *)o, r, err);
}
