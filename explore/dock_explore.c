/* Ranges, dispersions, PRNG, Wilson intervals, the first-latch run and the parallel map. */
#include "dock_explore.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* ---------- parsing ---------- */

static int parse_double(const char *s, const char *end, double *v)
{
  char buf[64];
  size_t n = (size_t)(end - s);
  if (n == 0 || n >= sizeof buf) return -1;
  memcpy(buf, s, n);
  buf[n] = '\0';
  char *e;
  errno = 0;
  *v = strtod(buf, &e);
  if (*e != '\0' || errno != 0 || !isfinite(*v)) return -1;
  return 0;
}

static int real_param(const char *name, size_t len, dock_param_id *id, dock_error *err)
{
  char buf[64];
  if (len == 0 || len >= sizeof buf) return dock_fail(err, DOCK_ERR_BAD_PARAM, "missing or too long parameter name");
  memcpy(buf, name, len);
  buf[len] = '\0';
  *id = dock_param_find(buf);
  if (*id == DOCK_DP_COUNT) return dock_fail(err, DOCK_ERR_BAD_PARAM, "unknown parameter '%s'", buf);
  if (dock_param_info_of(*id)->kind != DOCK_PARAM_REAL)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "parameter '%s' is not a real number: it cannot be varied", buf);
  return DOCK_OK;
}

int dock_range_parse(const char *text, const char *bare_name, dock_range *r, dock_error *err)
{
  memset(r, 0, sizeof *r);
  const char *eq = strchr(text, '=');
  const char *spec = text;
  if (eq != NULL || bare_name == NULL) {
    if (eq == NULL) return dock_fail(err, DOCK_ERR_BAD_PARAM, "range '%s': expected NAME=LO:HI:N", text);
    int rc = real_param(text, (size_t)(eq - text), &r->id, err);
    if (rc != DOCK_OK) return rc;
    snprintf(r->name, sizeof r->name, "%s", dock_param_info_of(r->id)->name);
    spec = eq + 1;
  } else {
    r->id = DOCK_DP_COUNT;
    snprintf(r->name, sizeof r->name, "%s", bare_name);
  }
  const char *c1 = strchr(spec, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
  double n;
  if (c1 == NULL || c2 == NULL || parse_double(spec, c1, &r->lo) || parse_double(c1 + 1, c2, &r->hi) ||
      parse_double(c2 + 1, c2 + strlen(c2), &n))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "range '%s': expected %sLO:HI:N with numbers", text, bare_name ? "" : "NAME=");
  if (n != floor(n) || n < 1 || n > 100000)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "range '%s': N = %g must be a whole number from 1 to 100000", text, n);
  r->n = (int)n;
  if (r->hi < r->lo) return dock_fail(err, DOCK_ERR_BAD_PARAM, "range '%s' is empty: HI < LO", text);
  if (r->n == 1 && r->hi != r->lo) return dock_fail(err, DOCK_ERR_BAD_PARAM, "range '%s': N = 1 needs LO = HI", text);
  if (r->n > 1 && r->hi == r->lo) return dock_fail(err, DOCK_ERR_BAD_PARAM, "range '%s' is empty: LO = HI with N > 1", text);
  return DOCK_OK;
}

double dock_range_value(const dock_range *r, int i)
{
  if (r->n <= 1) return r->lo;
  if (i == r->n - 1) return r->hi;
  return r->lo + (r->hi - r->lo) * (double)i / (double)(r->n - 1);
}

int dock_dispersion_parse(const char *text, dock_dispersion *d, dock_error *err)
{
  memset(d, 0, sizeof *d);
  const char *eq = strchr(text, '=');
  if (eq == NULL) return dock_fail(err, DOCK_ERR_BAD_PARAM, "dispersion '%s': expected NAME=AMOUNT", text);
  int rc = real_param(text, (size_t)(eq - text), &d->id, err);
  if (rc != DOCK_OK) return rc;
  const char *v = eq + 1;
  d->kind = DOCK_DISP_UNIFORM;
  if (strncmp(v, "normal:", 7) == 0) {
    d->kind = DOCK_DISP_NORMAL;
    v += 7;
  } else if (strncmp(v, "uniform:", 8) == 0) {
    v += 8;
  }
  size_t len = strlen(v);
  d->relative = len > 0 && v[len - 1] == '%';
  if (parse_double(v, v + len - (d->relative ? 1 : 0), &d->amount))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "dispersion '%s': amount is not a number", text);
  if (d->amount < 0) return dock_fail(err, DOCK_ERR_BAD_PARAM, "dispersion '%s': negative amount", text);
  if (d->relative) d->amount /= 100.0;
  return DOCK_OK;
}

void dock_dispersion_format(const dock_dispersion *d, char *buf, size_t len)
{
  const char *kind = d->kind == DOCK_DISP_NORMAL ? "normal" : "uniform";
  const dock_param_info *in = dock_param_info_of(d->id);
  if (d->relative)
    snprintf(buf, len, "%s=%s:%.10g%%", in->name, kind, d->amount * 100.0);
  else if (strcmp(in->unit, "-") == 0)
    snprintf(buf, len, "%s=%s:%.10g (absolute)", in->name, kind, d->amount);
  else /* no %: an amount in the parameter's unit, which the text says (k_t=10 is not 10 %) */
    snprintf(buf, len, "%s=%s:%.10g %s (absolute)", in->name, kind, d->amount, in->unit);
}

bool dock_dispersions_any(const dock_dispersion *d, int n)
{
  for (int i = 0; i < n; i++)
    if (d[i].amount > 0) return true;
  return false;
}

/* ---------- PRNG ---------- */

uint64_t dock_splitmix64(uint64_t *x)
{
  uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void dock_rng_seed(dock_rng *g, uint64_t seed, uint64_t stream)
{
  /* Mix the stream index first so that nearby (seed, stream) pairs give unrelated states. */
  uint64_t x = stream;
  uint64_t h = dock_splitmix64(&x);
  x = seed ^ h;
  for (int i = 0; i < 4; i++) g->s[i] = dock_splitmix64(&x);
}

static inline uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t dock_rng_next(dock_rng *g)
{
  uint64_t *s = g->s;
  const uint64_t result = rotl(s[1] * 5, 7) * 9;
  const uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

double dock_rng_uniform(dock_rng *g) { return (double)(dock_rng_next(g) >> 11) * 0x1.0p-53; }

double dock_rng_normal(dock_rng *g)
{
  for (;;) {
    double u1 = dock_rng_uniform(g), u2 = dock_rng_uniform(g);
    if (u1 <= 0.0) continue;
    double z = sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
    if (fabs(z) <= 3.0) return z;
  }
}

/* ---------- parameters ---------- */

void dock_explore_hold_design(dock_params *p)
{
  p->given[DOCK_DP_m_f] = true;
  p->given[DOCK_DP_k_f] = true;
  p->given[DOCK_DP_b_f] = true;
}

static double disp_halfwidth(const dock_params *nominal, const dock_dispersion *d)
{
  double base = d->relative ? fabs(dock_params_get(nominal, d->id)) : 1.0;
  return d->amount * base * (d->kind == DOCK_DISP_NORMAL ? 3.0 : 1.0);
}

int dock_dispersion_check(const dock_params *nominal, const dock_dispersion *d, dock_error *err)
{
  const dock_param_info *in = dock_param_info_of(d->id);
  double v = dock_params_get(nominal, d->id), w = disp_halfwidth(nominal, d);
  double lo = v - w, hi = v + w;
  bool bad_lo = in->min_open ? !(lo > in->min) : !(lo >= in->min);
  bool bad_hi = in->max_open ? !(hi < in->max) : !(hi <= in->max);
  if (bad_lo || bad_hi) {
    char t[80];
    dock_dispersion_format(d, t, sizeof t);
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "dispersion %s around %g reaches [%g, %g], outside the valid range of %s", t, v, lo,
                     hi, in->name);
  }
  return DOCK_OK;
}

/* 64-bit FNV-1a of a parameter's name: its stream's key, stable when the table is reordered. */
static uint64_t name_key(const char *name)
{
  uint64_t h = 1469598103934665603ull;
  for (const unsigned char *c = (const unsigned char *)name; *c; c++) {
    h ^= *c;
    h *= 1099511628211ull;
  }
  return h;
}

void dock_disperse_stream(dock_rng *g, uint64_t seed, uint64_t run, dock_param_id id)
{
  uint64_t k = name_key(dock_param_info_of(id)->name);
  dock_rng_seed(g, seed ^ dock_splitmix64(&k), run);
}

uint64_t dock_robust_draws_seed(uint64_t seed)
{
  uint64_t x = seed ^ 0x526f627573742121ull; /* "Robust!!": a domain of its own */
  return dock_splitmix64(&x) >> 11;          /* 53 bits: exact as a JSON number */
}

int dock_disperse(const dock_params *nominal, const dock_dispersion *d, int n_disp, uint64_t seed, uint64_t run, dock_params *out,
                  double *values, dock_error *err)
{
  *out = *nominal;
  for (int i = 0; i < n_disp; i++) {
    dock_rng g; /* each parameter its own stream: the draws do not depend on the options' order */
    dock_disperse_stream(&g, seed, run, d[i].id);
    double v0 = dock_params_get(nominal, d[i].id);
    double w = d[i].amount * (d[i].relative ? fabs(v0) : 1.0);
    double z = d[i].kind == DOCK_DISP_NORMAL ? dock_rng_normal(&g) : 2.0 * dock_rng_uniform(&g) - 1.0;
    double v = v0 + w * z;
    char buf[40];
    snprintf(buf, sizeof buf, "%.17g", v);
    int rc = dock_params_set_text(out, dock_param_info_of(d[i].id)->name, buf, "dispersion", err);
    if (rc != DOCK_OK) return rc;
    if (values) values[i] = v;
  }
  return dock_params_finalize(out, err);
}

void dock_wilson(long k, long n, double z, double *lo, double *hi)
{
  if (n <= 0) {
    *lo = 0.0;
    *hi = 1.0;
    return;
  }
  double nn = (double)n, ph = (double)k / nn, z2 = z * z;
  double den = 1.0 + z2 / nn;
  double c = (ph + z2 / (2.0 * nn)) / den;
  double h = z * sqrt(ph * (1.0 - ph) / nn + z2 / (4.0 * nn * nn)) / den;
  *lo = k == 0 ? 0.0 : fmax(0.0, c - h);
  *hi = k == n ? 1.0 : fmin(1.0, c + h);
}

/* ---------- parallel map ---------- */

typedef struct pool {
  long n, own_total;
  size_t slot_size;
  unsigned char *slots, *done;
  dock_work_fn fn;
  void *ctx;
  const dock_parallel *opt;
  atomic_long next;     /* next own ordinal to take */
  atomic_long finished; /* own indices finished */
  atomic_int running;   /* workers still running */
  atomic_int failed;
  pthread_mutex_t lock;
  long fail_index;
  int fail_rc;
  dock_error fail_err;
} pool;

static void *worker(void *arg)
{
  pool *P = arg;
  dock_plant *pl = malloc(sizeof *pl);
  if (pl == NULL) {
    pthread_mutex_lock(&P->lock);
    if (P->fail_rc == DOCK_OK) {
      P->fail_rc = DOCK_ERR_IO;
      P->fail_index = -1;
      snprintf(P->fail_err.msg, sizeof P->fail_err.msg, "out of memory for a plant");
    }
    pthread_mutex_unlock(&P->lock);
    atomic_store(&P->failed, 1);
  }
  while (pl != NULL && !atomic_load(&P->failed) && !(P->opt->stop && *P->opt->stop)) {
    long j = atomic_fetch_add(&P->next, 1);
    if (j >= P->own_total) break;
    long i = P->opt->rank + j * P->opt->nranks;
    dock_error e = {{0}};
    int rc = P->fn(P->ctx, i, P->slots + (size_t)i * P->slot_size, pl, &e);
    if (rc != DOCK_OK) {
      pthread_mutex_lock(&P->lock);
      if (P->fail_rc == DOCK_OK || i < P->fail_index) {
        P->fail_rc = rc;
        P->fail_index = i;
        P->fail_err = e;
      }
      pthread_mutex_unlock(&P->lock);
      atomic_store(&P->failed, 1);
      break;
    }
    P->done[i] = 1;
    atomic_fetch_add(&P->finished, 1);
  }
  free(pl);
  atomic_fetch_sub(&P->running, 1);
  return NULL;
}

int dock_parallel_for(long n, size_t slot_size, void *slots, unsigned char *done, dock_work_fn fn, void *ctx,
                      const dock_parallel *opts, dock_error *err)
{
  dock_parallel one = {1, 0, 1, NULL, NULL, NULL, NULL, NULL};
  if (opts == NULL) opts = &one;
  int nr = opts->nranks > 0 ? opts->nranks : 1;
  pool P;
  memset(&P, 0, sizeof P);
  P.n = n;
  P.own_total = n > opts->rank ? (n - opts->rank + nr - 1) / nr : 0;
  P.slot_size = slot_size;
  P.slots = slots;
  P.done = done;
  P.fn = fn;
  P.ctx = ctx;
  P.opt = opts;
  atomic_init(&P.next, 0);
  atomic_init(&P.finished, 0);
  atomic_init(&P.failed, 0);
  pthread_mutex_init(&P.lock, NULL);
  int T = opts->threads < 1 ? 1 : opts->threads;
  if (T > P.own_total && P.own_total > 0) T = (int)P.own_total;
  pthread_t *tid = calloc((size_t)T, sizeof *tid);
  if (tid == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory for threads");
  atomic_init(&P.running, T);
  int started = 0;
  for (; started < T; started++)
    if (pthread_create(&tid[started], NULL, worker, &P) != 0) break;
  if (started == 0) {
    free(tid);
    return dock_fail(err, DOCK_ERR_IO, "cannot start a worker thread");
  }
  atomic_fetch_sub(&P.running, T - started);
  if (opts->progress) {
    struct timespec ts = {0, 100000000L};
    while (atomic_load(&P.running) > 0) {
      opts->progress(opts->progress_user, atomic_load(&P.finished) * nr, n);
      nanosleep(&ts, NULL);
    }
  }
  for (int t = 0; t < started; t++) pthread_join(tid[t], NULL);
  free(tid);
  pthread_mutex_destroy(&P.lock);
  if (P.fail_rc != DOCK_OK) {
    if (err) *err = P.fail_err;
    return P.fail_rc;
  }
  int rc = DOCK_OK;
  if (opts->exchange) rc = opts->exchange(opts->exchange_user, slots, done, n, slot_size, err);
  if (opts->progress) {
    long d = 0;
    for (long i = 0; i < n; i++) d += done[i];
    opts->progress(opts->progress_user, d, n);
  }
  return rc;
}

int dock_explore_cores(void)
{
  long c = sysconf(_SC_NPROCESSORS_ONLN);
  return c < 1 ? 1 : (int)c;
}
