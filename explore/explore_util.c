#include "explore_util.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

void sb_printf(sbuf *b, const char *fmt, ...)
{
  if (b->oom) return;
  for (;;) {
    va_list ap;
    va_start(ap, fmt);
    size_t room = b->cap - b->len;
    int n = vsnprintf(b->s ? b->s + b->len : NULL, b->s ? room : 0, fmt, ap);
    va_end(ap);
    if (n < 0) {
      b->oom = true;
      return;
    }
    if (b->s && (size_t)n < room) {
      b->len += (size_t)n;
      return;
    }
    size_t cap = b->cap ? b->cap : 4096;
    while (cap < b->len + (size_t)n + 1) cap *= 2;
    char *s = realloc(b->s, cap);
    if (s == NULL) {
      b->oom = true;
      return;
    }
    b->s = s;
    b->cap = cap;
  }
}

void sb_free(sbuf *b)
{
  free(b->s);
  b->s = NULL;
  b->len = b->cap = 0;
}

int explore_make_dir(const char *dir, dock_error *err)
{
  char path[1024];
  if (snprintf(path, sizeof path, "%s", dir) >= (int)sizeof path)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--out path too long");
  for (char *p = path + 1; *p; p++) {
    if (*p != '/') continue;
    *p = '\0';
    if (mkdir(path, 0777) != 0 && errno != EEXIST)
      return dock_fail(err, DOCK_ERR_IO, "cannot create %s: %s", path, strerror(errno));
    *p = '/';
  }
  if (mkdir(path, 0777) != 0 && errno != EEXIST)
    return dock_fail(err, DOCK_ERR_IO, "cannot create %s: %s", path, strerror(errno));
  return DOCK_OK;
}

int explore_parse_long(const char *s, long lo, long hi, long *v)
{
  char *e;
  errno = 0;
  long x = strtol(s, &e, 10);
  if (*s == '\0' || *e != '\0' || errno != 0 || x < lo || x > hi) return -1;
  *v = x;
  return 0;
}

double explore_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void progress_init(progress *p, const char *label, bool quiet)
{
  p->label = label;
  p->tty = isatty(STDERR_FILENO);
  p->quiet = quiet;
  p->last_shown = -1;
  p->last_pct = -1;
  p->t0 = explore_now();
}

void progress_update(void *user, long done, long total)
{
  progress *p = user;
  if (p->quiet || total <= 0) return;
  if (done > total) done = total;
  int pct = (int)(100 * done / total);
  double el = explore_now() - p->t0;
  if (p->tty) {
    if (done == p->last_shown) return;
    int w = 40, f = (int)((long)w * done / total);
    char bar[64];
    for (int i = 0; i < w; i++) bar[i] = i < f ? '#' : '-';
    bar[w] = '\0';
    fprintf(stderr, "\r%s [%s] %3d%% %ld/%ld %.1f s", p->label, bar, pct, done, total, el);
  } else {
    /* A plain line every 10 %, so a log stays short. */
    if (pct / 10 == p->last_pct / 10 && done != total) return;
    if (done == total && p->last_shown == total) return;
    fprintf(stderr, "%s: %ld/%ld (%d%%) %.1f s\n", p->label, done, total, pct, el);
  }
  p->last_shown = done;
  p->last_pct = pct;
  fflush(stderr);
}

void progress_end(progress *p)
{
  if (!p->quiet && p->tty && p->last_shown >= 0) fputc('\n', stderr);
  p->last_shown = -1;
  p->last_pct = -1;
}
