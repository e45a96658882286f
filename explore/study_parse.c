/* Options more than one study reads (study_parse.h). */
#include "study_parse.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "explore_util.h"

int study_parse_runs(const char *v, long *runs, dock_error *err)
{
  if (explore_parse_long(v, 1, 100000000, runs))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--runs '%s': expected a count from 1 to 1e8", v);
  return DOCK_OK;
}

int study_parse_seed(const char *v, uint64_t *seed, dock_error *err)
{
  char *end;
  errno = 0;
  unsigned long long x = strtoull(v, &end, 0);
  if (*v == '\0' || *end != '\0' || errno != 0 || v[0] == '-')
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--seed '%s': expected an unsigned integer", v);
  *seed = (uint64_t)x;
  return DOCK_OK;
}

int study_parse_disperse(const char *v, dock_dispersion *d, int *n, dock_error *err)
{
  if (*n == DOCK_MAX_DISPERSIONS) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--disperse: at most 16 (%s)", v);
  dock_error e;
  if (dock_dispersion_parse(v, &d[*n], &e) != DOCK_OK) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--disperse: %s", e.msg);
  for (int k = 0; k < *n; k++)
    if (d[k].id == d[*n].id) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--disperse '%s': parameter dispersed twice", v);
  dock_param_id id = d[*n].id;
  if (id == DOCK_DP_U_max || id == DOCK_DP_stroke_max || id == DOCK_DP_F_c_max)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--disperse '%s': a user limit is a requirement, not a dispersed property", v);
  (*n)++;
  return DOCK_OK;
}

int study_parse_positive_list(const char *opt, const char *v, double *out, int max, int *n, dock_error *err)
{
  *n = 0;
  for (const char *p = v; *p;) {
    char *end;
    errno = 0;
    double x = strtod(p, &end);
    if (end == p || errno != 0 || !(x > 0) || !isfinite(x) || *n == max || (*end != ',' && *end != '\0'))
      return dock_fail(err, DOCK_ERR_BAD_PARAM, "--%s '%s': expected up to %d positive numbers separated by commas", opt, v, max);
    out[(*n)++] = x;
    p = *end ? end + 1 : end;
  }
  if (*n == 0) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--%s '%s': empty", opt, v);
  return DOCK_OK;
}

int study_parse_percent(const char *opt, const char *v, double *frac, dock_error *err)
{
  size_t len = strlen(v);
  char *end;
  errno = 0;
  double x = len > 1 && v[len - 1] == '%' ? strtod(v, &end) : NAN;
  if (isnan(x) || errno != 0 || end != v + len - 1 || !(x >= 0) || !(x < 100))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--%s '%s': expected a percentage such as 10%% (0 to below 100)", opt, v);
  *frac = x / 100.0;
  return DOCK_OK;
}

int study_parse_int_span(const char *opt, const char *v, long lo, long hi, long *a, long *b, dock_error *err)
{
  char first[32];
  const char *colon = strchr(v, ':');
  size_t n = colon ? (size_t)(colon - v) : 0;
  if (colon == NULL || n == 0 || n >= sizeof first)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--%s '%s': expected A:B, whole numbers from %ld to %ld", opt, v, lo, hi);
  memcpy(first, v, n);
  first[n] = '\0';
  if (explore_parse_long(first, lo, hi, a) || explore_parse_long(colon + 1, lo, hi, b))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--%s '%s': expected A:B, whole numbers from %ld to %ld", opt, v, lo, hi);
  if (*b < *a) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--%s '%s' is empty: B < A", opt, v);
  return DOCK_OK;
}

int study_parse_search(const char *opt, const char *v, dock_refine_opts *ro, dock_error *err)
{
  if (strcmp(opt, "tol") == 0) {
    char *end;
    double t = strtod(v, &end);
    if (*v == '\0' || *end != '\0' || !(t > 0) || !isfinite(t))
      return dock_fail(err, DOCK_ERR_BAD_PARAM, "--tol '%s': expected a positive velocity", v);
    ro->tol = t;
    return DOCK_OK;
  }
  dock_range r;
  dock_error e;
  if (dock_range_parse(v, "scan", &r, &e) != DOCK_OK) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--scan: %s", e.msg);
  if (r.n < 2 || !(r.lo > 0)) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--scan '%s': needs 0 < LO < HI and N >= 2", v);
  ro->scan_lo = r.lo;
  ro->scan_hi = r.hi;
  ro->n_scan = r.n;
  return DOCK_OK;
}
