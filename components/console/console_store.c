/* The rings of the console's samples (console_store.h). */
#include <stdlib.h>
#include <string.h>

#include "console_store.h"

int console_store_init(console_store *s, const console_dict *d, size_t bytes, const int64_t *cap_rows)
{
  memset(s, 0, sizeof *s);
  pthread_mutex_init(&s->mu, NULL);
  pthread_cond_init(&s->added, NULL);
  for (int t = 0; t < CONSOLE_N_TOPICS; t++) {
    console_ring *r = &s->r[t];
    r->sample_size = d->st[t]->size;
    r->row_size = sizeof(int64_t) + ((r->sample_size + 7u) & ~(size_t)7u);
    r->cap = cap_rows != NULL && cap_rows[t] > 0 ? cap_rows[t] : (int64_t)(bytes / r->row_size);
    if (r->cap < 1) r->cap = 1;
    r->rows = malloc((size_t)r->cap * r->row_size);
    if (r->rows == NULL) return DOCK_ERR_IO;
  }
  return DOCK_OK;
}

void console_store_free(console_store *s)
{
  for (int t = 0; t < CONSOLE_N_TOPICS; t++) free(s->r[t].rows);
  pthread_cond_destroy(&s->added);
  pthread_mutex_destroy(&s->mu);
}

static unsigned char *row_at(const console_ring *r, int64_t index) { return r->rows + (size_t)(index % r->cap) * r->row_size; }

static int64_t stamp_at(const console_ring *r, int64_t index)
{
  int64_t ns;
  memcpy(&ns, row_at(r, index), sizeof ns);
  return ns;
}

void console_store_add(console_store *s, int topic, int64_t src_ns, const void *sample)
{
  pthread_mutex_lock(&s->mu);
  console_ring *r = &s->r[topic];
  unsigned char *row = row_at(r, r->total);
  memcpy(row, &src_ns, sizeof src_ns);
  memcpy(row + sizeof(int64_t), sample, r->sample_size);
  r->total++;
  pthread_cond_broadcast(&s->added);
  pthread_mutex_unlock(&s->mu);
}

int64_t console_store_visit(console_store *s, int topic, int64_t from, int64_t max, console_row_fn fn, void *ctx)
{
  const console_ring *r = &s->r[topic];
  int64_t oldest = r->total > r->cap ? r->total - r->cap : 0;
  if (from < oldest) from = oldest;
  int64_t n = r->total - from;
  if (n <= 0 || max <= 0) return r->total;
  /* more rows than asked for: every k-th, counted back from the newest so that it is shown */
  int64_t every = n > max ? (n + max - 1) / max : 1;
  int64_t first = r->total - 1 - ((n - 1) / every) * every;
  for (int64_t i = first; i < r->total; i += every) fn(ctx, topic, i, stamp_at(r, i), row_at(r, i) + sizeof(int64_t));
  return r->total;
}

/* A topic's stamps are not always in order (several writers, a restarted one): rows are tested one by one. */
int64_t console_store_range(console_store *s, int topic, int64_t from_ns, int64_t to_ns, int64_t max, console_row_fn fn,
                            void *ctx)
{
  if (max <= 0) return 0; /* nothing asked (and no division by it below) */
  const console_ring *r = &s->r[topic];
  int64_t oldest = r->total > r->cap ? r->total - r->cap : 0, n = 0;
  for (int64_t i = oldest; i < r->total; i++) n += stamp_at(r, i) >= from_ns && stamp_at(r, i) <= to_ns;
  int64_t every = n > max ? (n + max - 1) / max : 1, skip = (n - 1) % every;
  for (int64_t i = oldest; i < r->total && max > 0; i++) {
    int64_t ns = stamp_at(r, i);
    if (ns < from_ns || ns > to_ns) continue;
    if (skip-- == 0) {
      fn(ctx, topic, i, ns, row_at(r, i) + sizeof(int64_t));
      skip = every - 1;
    }
  }
  return n;
}

void console_store_close(console_store *s)
{
  pthread_mutex_lock(&s->mu);
  s->closing = true;
  pthread_cond_broadcast(&s->added);
  pthread_mutex_unlock(&s->mu);
}
