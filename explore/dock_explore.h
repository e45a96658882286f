/**
 * @file dock_explore.h
 * @brief Design-space exploration on the core libraries (issue 4): parameter ranges and
 *        dispersions, a reproducible per-run PRNG, Wilson intervals, the first-impact-latch
 *        classification of one run, and a deterministic parallel map over run indices.
 *
 * Pure C, no globals: every run gets its own dock_params and its own plant (each worker
 * thread allocates one). Results are written into a caller-owned slot per index and read
 * in index order afterwards, so outputs do not depend on thread count or scheduling.
 */
#ifndef DOCK_EXPLORE_H
#define DOCK_EXPLORE_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "dock_params.h"
#include "dock_run.h"
#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** `NAME=LO:HI:N`: N values of a real parameter from LO to HI inclusive, evenly spaced. */
typedef struct dock_range {
  dock_param_id id; /**< DOCK_DP_COUNT for a pseudo-parameter (a study's own axis) */
  char name[40];
  double lo, hi; /**< [unit of the parameter] */
  int n;         /**< [-] >= 1; n == 1 means the single value lo (lo must equal hi) */
} dock_range;

/**
 * Parse `NAME=LO:HI:N` (NAME a real parameter of the table) or, with @p bare_name not NULL,
 * `LO:HI:N` for that study axis. Errors: unknown parameter, not a number, N < 1, HI < LO,
 * N == 1 with HI != LO, N > 100000.
 */
int dock_range_parse(const char *text, const char *bare_name, dock_range *r, dock_error *err);
/** [unit] The i-th value: lo + (hi - lo) i / (n - 1), exactly hi at i = n - 1. */
double dock_range_value(const dock_range *r, int i);

typedef enum dock_dispersion_kind { DOCK_DISP_UNIFORM = 0, DOCK_DISP_NORMAL = 1 } dock_dispersion_kind;

/**
 * One dispersed parameter: `NAME=10%` (uniform, +-10 % of nominal), `NAME=0.01` (uniform,
 * +-0.01 in the parameter's unit), `NAME=normal:5%` or `NAME=normal:0.01` (normal, that
 * standard deviation, truncated at 3 sigma by redrawing).
 */
typedef struct dock_dispersion {
  dock_param_id id;
  dock_dispersion_kind kind;
  bool relative; /**< amount is a fraction of the nominal value */
  double amount; /**< half-width (uniform) or sigma (normal); fraction if relative */
} dock_dispersion;

#define DOCK_MAX_DISPERSIONS 16

int dock_dispersion_parse(const char *text, dock_dispersion *d, dock_error *err);
/**
 * Text of a dispersion, e.g. "k_t=uniform:10%", or for an amount in the parameter's own unit
 * "k_t=uniform:10 N/m (absolute)" (for the JSON and the reports: `k_t=10` is not 10 %).
 */
void dock_dispersion_format(const dock_dispersion *d, char *buf, size_t len);
/** Whether any of @p d disperses anything (an amount above 0): if not, every run is the nominal one. */
bool dock_dispersions_any(const dock_dispersion *d, int n);

/**
 * xoshiro256** (Blackman and Vigna), state seeded by splitmix64. Run i of a study seeded S draws
 * each parameter from a stream of (S, i, the parameter) alone (dock_disperse_stream), whatever
 * thread runs it.
 */
typedef struct dock_rng {
  uint64_t s[4];
} dock_rng;
void dock_rng_seed(dock_rng *g, uint64_t seed, uint64_t stream);
/** Vigna's splitmix64: advance @p x and return its next output (dock_rng_seed's mixer). */
uint64_t dock_splitmix64(uint64_t *x);
uint64_t dock_rng_next(dock_rng *g);
/** [-] Uniform in [0, 1), 53 random bits. */
double dock_rng_uniform(dock_rng *g);
/** [-] Standard normal (Box-Muller, the cosine branch), truncated to |z| <= 3 by redrawing. */
double dock_rng_normal(dock_rng *g);

/**
 * The stream parameter @p id draws from in run @p run of a study seeded @p seed: xoshiro256**
 * seeded by dock_rng_seed(seed ^ splitmix64(FNV-1a of the parameter's name), run). One stream per
 * parameter, so that a run's draws do not depend on the order of the --disperse options, and
 * adding a dispersion leaves the other parameters' draws as they were.
 */
void dock_disperse_stream(dock_rng *g, uint64_t seed, uint64_t run, dock_param_id id);

/**
 * The seed of the draws a `dock-design --robust` search with --seed @p seed makes (a domain of
 * its own, 53 bits): `dock-explore montecarlo --seed dock_robust_draws_seed(S)` repeats them,
 * and any other seed, S itself included, checks the search's answer on draws it did not see.
 */
uint64_t dock_robust_draws_seed(uint64_t seed);

/**
 * Draw run @p run of a Monte Carlo study: @p nominal (finalized) with each dispersion applied
 * (each from its own stream, dock_disperse_stream), re-finalized. The drawn values go to
 * @p values[i] (the parameter's value).
 * @return DOCK_OK or DOCK_ERR_BAD_PARAM if a drawn value leaves the parameter's valid range.
 */
int dock_disperse(const dock_params *nominal, const dock_dispersion *d, int n_disp, uint64_t seed, uint64_t run, dock_params *out,
                  double *values, dock_error *err);
/** Check that every value a dispersion can draw (+-amount, or +-3 sigma) is inside its valid range. */
int dock_dispersion_check(const dock_params *nominal, const dock_dispersion *d, dock_error *err);

/**
 * The controller's design held fixed for a dispersed study: m_f, k_f, b_f of @p p (finalized)
 * become given, so a dispersed m2 changes the plant and not the impedance filter.
 */
void dock_explore_hold_design(dock_params *p);


/** Wilson score interval for @p k successes in @p n trials at normal quantile @p z (1.959964 for 95 %). */
void dock_wilson(long k, long n, double z, double *lo, double *hi);


/** The work of one index: fill @p slot (slot_size bytes). @p pl is the worker's own plant. */
typedef int (*dock_work_fn)(void *ctx, long index, void *slot, dock_plant *pl, dock_error *err);

/**
 * Share the results of every rank: on return every rank's @p slots and @p done hold every
 * index that any rank finished (index i is computed by rank i % nranks). NULL for one process.
 */
typedef int (*dock_exchange_fn)(void *user, void *slots, unsigned char *done, long n, size_t slot_size, dock_error *err);

typedef struct dock_parallel {
  int threads;               /**< worker threads in this process (>= 1) */
  int rank, nranks;          /**< this process's share: indices with i % nranks == rank */
  dock_exchange_fn exchange; /**< gather across ranks (MPI), or NULL */
  void *exchange_user;
  volatile sig_atomic_t *stop; /**< set (by a SIGINT handler) to stop starting new indices; may be NULL */
  /** Progress: called from the calling thread about 10 times a second, and once at the end. */
  void (*progress)(void *user, long done, long total);
  void *progress_user;
} dock_parallel;

/**
 * Compute fn(i) for every i in [0, n) of this rank on opts->threads threads, then exchange.
 * @p done[i] is set to 1 for each finished index (the caller zeroes it). On a stop request the
 * indices already started finish and the call returns DOCK_OK with some done[i] == 0.
 * @return DOCK_OK or the first failing status (lowest failing index's message).
 */
int dock_parallel_for(long n, size_t slot_size, void *slots, unsigned char *done, dock_work_fn fn, void *ctx,
                      const dock_parallel *opts, dock_error *err);

/** Cores online (>= 1). */
int dock_explore_cores(void);

#ifdef __cplusplus
}
#endif
#endif
