/* Real-time statistics. */
#include "dock_rt_stats.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int dock_rt_stats_init(dock_rt_stats *s, int64_t cap)
{
  memset(s, 0, sizeof *s);
  if (cap < 1) cap = 1;
  s->age_ns = malloc(sizeof *s->age_ns * (size_t)cap);
  if (s->age_ns == NULL) return -1;
  s->cap = cap;
  return 0;
}

void dock_rt_stats_add_age(dock_rt_stats *s, int64_t age_ns)
{
  if (s->n < s->cap) s->age_ns[s->n++] = age_ns;
}

static int cmp_i64(const void *a, const void *b)
{
  int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
  return (x > y) - (x < y);
}

int64_t dock_rt_stats_age_quantile(const dock_rt_stats *s, double q)
{
  if (s->n == 0) return 0;
  int64_t *c = malloc(sizeof *c * (size_t)s->n);
  if (c == NULL) return -1;
  memcpy(c, s->age_ns, sizeof *c * (size_t)s->n);
  qsort(c, (size_t)s->n, sizeof *c, cmp_i64);
  int64_t r = (int64_t)ceil(q * (double)s->n);
  if (r < 1) r = 1;
  if (r > s->n) r = s->n;
  int64_t v = c[r - 1];
  free(c);
  return v;
}

void dock_rt_stats_fini(dock_rt_stats *s)
{
  free(s->age_ns);
  s->age_ns = NULL;
}
