/* The first-impact latch probability over a grid (study_prob.h). */
#include "study_prob.h"

#include <stdlib.h>

#include "dock_refine.h"
#include "study_output.h"

int study_prob_cell(const study_prob *p, long cell, dock_params *out, dock_error *err)
{
  *out = p->base;
  int rc = DOCK_OK;
  if (p->y.id != DOCK_DP_COUNT) rc = dock_params_set_number(out, p->y.id, dock_range_value(&p->y, (int)(cell / p->x.n)), err);
  if (rc == DOCK_OK) rc = dock_params_set_number(out, DOCK_DP_U, dock_range_value(&p->x, (int)(cell % p->x.n)), err);
  dock_explore_hold_design(out); /* after the cell's own k_f: its b_f is derived from it, as in map */
  return rc;
}

static int prob_work(void *ctx, long i, void *slot, dock_plant *pl, dock_error *err)
{
  const study_prob *p = ctx;
  study_prob_slot *s = slot;
  dock_params nominal, truth;
  int rc = study_prob_cell(p, i / p->runs, &nominal, err);
  if (rc == DOCK_OK) rc = dock_disperse(&nominal, p->disp, p->n_disp, p->seed, (uint64_t)(i % p->runs), &truth, NULL, err);
  if (rc != DOCK_OK) return rc;
  bool first = false;
  rc = dock_refine_latches_first(&truth, &nominal, pl, true, &first, err);
  s->first = rc == DOCK_OK && first;
  s->error = rc != DOCK_OK;
  return rc == DOCK_ERR_BAD_PARAM ? rc : DOCK_OK; /* a refused run is counted; bad parameters stop the study */
}

/* Every grid value and every dispersion around it inside its range, before anything runs. */
static int check_corners(const study_prob *p, dock_error *err)
{
  for (int a = 0; a < 2; a++)
    for (int b = 0; b < 2; b++) {
      dock_params c;
      long cell = (long)(b ? p->y.n - 1 : 0) * p->x.n + (a ? p->x.n - 1 : 0);
      int rc = study_prob_cell(p, cell, &c, err);
      for (int k = 0; k < p->n_disp && rc == DOCK_OK; k++) rc = dock_dispersion_check(&c, &p->disp[k], err);
      if (rc != DOCK_OK) return rc;
    }
  return DOCK_OK;
}

static void tally(study_prob *p)
{
  for (long i = 0; i < p->n; i++) {
    if (!p->done[i]) continue;
    long c = i / p->runs;
    p->runs_done[c]++;
    p->count[c] += p->slots[i].first;
    p->errors[c] += p->slots[i].error;
  }
}

int study_prob_run(study_prob *p, const study_run_env *env, const char *label, dock_error *err)
{
  int rc = check_corners(p, err);
  if (rc != DOCK_OK) return rc;
  p->cells = (long)p->x.n * p->y.n;
  p->n = p->cells * p->runs;
  p->slots = calloc((size_t)p->n, sizeof *p->slots);
  p->done = calloc((size_t)p->n, 1);
  p->count = calloc((size_t)p->cells, sizeof *p->count);
  p->errors = calloc((size_t)p->cells, sizeof *p->errors);
  p->runs_done = calloc((size_t)p->cells, sizeof *p->runs_done);
  if (!p->slots || !p->done || !p->count || !p->errors || !p->runs_done) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  if (env->phase) env->phase(env->phase_user, label);
  rc = dock_parallel_for(p->n, sizeof *p->slots, p->slots, p->done, prob_work, p, &env->par, err);
  if (env->phase) env->phase(env->phase_user, NULL);
  if (rc != DOCK_OK) return rc;
  tally(p);
  return study_count_done(p->done, p->n) < p->n ? DOCK_STOPPED : DOCK_OK;
}

bool study_prob_dispersed(const study_prob *p) { return dock_dispersions_any(p->disp, p->n_disp); }

double study_prob_p(const study_prob *p, long cell, double *lo, double *hi)
{
  long n = p->runs_done[cell];
  dock_wilson(p->count[cell], n, STUDY_Z95, lo, hi);
  return n ? (double)p->count[cell] / (double)n : 0.0;
}

void study_prob_release(study_prob *p)
{
  free(p->slots);
  free(p->done);
  free(p->count);
  free(p->errors);
  free(p->runs_done);
}
