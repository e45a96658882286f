/* dock-design --robust P: gnc/dock_refine.h's search with a Monte Carlo judge. */
#include "dock_robust.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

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
  rc = dock_refine_latches_first(&p, &c->nominal, pl, true, &first, err);
  ((mc_slot *)slot)->first = rc == DOCK_OK && first;
  ((mc_slot *)slot)->error = rc != DOCK_OK;
  /* A run the core refuses mid-way counts as not latched (and is counted); bad parameters stop the search. */
  return rc == DOCK_ERR_BAD_PARAM ? rc : DOCK_OK;
}

/* --robust: P(first-impact latch) over o->runs dispersed runs (the same seeds at every velocity:
 * common random numbers) is at least o->P. */
static int robust_judge(void *ctx, const dock_params *p, bool *pass, double *P, long *runs, long *errors,
                        dock_error *err)
{
  const dock_refine_opts *o = ctx;
  mc_ctx c;
  c.nominal = *p;
  dock_explore_hold_design(&c.nominal);
  c.o = o;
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
  *runs += n;
  *P = (double)k / (double)n;
  *pass = *P >= o->P;
  return rc;
}

int dock_refine_robust(const dock_params *prm, const dock_refine_opts *o, dock_refine_result *r, dock_error *err)
{
  if (!(o->P > 0 && o->P <= 1)) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--robust P = %g must be in (0, 1]", o->P);
  if (o->runs < 1) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--runs must be at least 1");
  for (int i = 0; i < o->n_disp; i++) {
    int rc = dock_dispersion_check(prm, &o->disp[i], err);
    if (rc != DOCK_OK) return rc;
  }
  /* With no dispersion the runs are all the same: still a valid (if wasteful) estimate. */
  return dock_refine_search(prm, o, robust_judge, (void *)o, r, err);
}

