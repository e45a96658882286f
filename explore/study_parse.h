/**
 * @file study_parse.h
 * @brief Options that more than one study reads, parsed and refused alike (one line each, for
 *        the driver's exit 2): run counts, seeds, dispersions, lists of numbers, percentages.
 */
#ifndef STUDY_PARSE_H
#define STUDY_PARSE_H

#include <stdint.h>

#include "dock_explore.h"
#include "dock_params.h"
#include "dock_refine.h"
#include "dock_status.h"

/** --runs N: a count from 1 to 1e8. */
int study_parse_runs(const char *v, long *runs, dock_error *err);
/** --seed S: an unsigned 64-bit integer (decimal, or 0x hex). */
int study_parse_seed(const char *v, uint64_t *seed, dock_error *err);
/**
 * --disperse SPEC, appended to @p d (@p n of them so far, at most DOCK_MAX_DISPERSIONS): a
 * parameter dispersed twice, or a user limit (a requirement, not a property), is refused.
 */
int study_parse_disperse(const char *v, dock_dispersion *d, int *n, dock_error *err);
/** --OPT A,B,...: up to @p max positive finite numbers, into @p out (@p n of them). */
int study_parse_positive_list(const char *opt, const char *v, double *out, int max, int *n, dock_error *err);
/** --OPT X%: a percentage from 0 to 100 (exclusive of 100) as a fraction, into @p frac. */
int study_parse_percent(const char *opt, const char *v, double *frac, dock_error *err);
/** --OPT A:B: whole numbers with @p lo <= A <= B <= @p hi, into @p a and @p b. */
int study_parse_int_span(const char *opt, const char *v, long lo, long hi, long *a, long *b, dock_error *err);
/** The threshold search's --tol DU (a positive velocity) or --scan LO:HI:N (factors of eq. 28's U,
 *  0 < LO < HI, N >= 2), by @p opt ("tol" or "scan"), into @p ro. */
int study_parse_search(const char *opt, const char *v, dock_refine_opts *ro, dock_error *err);

#endif
