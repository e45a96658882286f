/* Helpers of the dock-explore program: a growing text buffer, directories, numbers, progress.
 * Figures go through the one gnuplot runner, sim/dock_gnuplot.h. */
#ifndef EXPLORE_UTIL_H
#define EXPLORE_UTIL_H

#include <stdbool.h>
#include <stddef.h>

#include "dock_status.h"

typedef struct sbuf {
  char *s;
  size_t len, cap;
  bool oom;
} sbuf;

void sb_printf(sbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void sb_free(sbuf *b);

/** mkdir -p */
int explore_make_dir(const char *dir, dock_error *err);

/** A whole number from @p lo to @p hi in @p s. @return 0, or -1 if it is not one. */
int explore_parse_long(const char *s, long lo, long hi, long *v);

typedef struct progress {
  const char *label;
  bool tty, quiet;
  long last_shown; /* last done count printed */
  int last_pct;
  double t0;
} progress;
void progress_init(progress *p, const char *label, bool quiet);
void progress_update(void *user, long done, long total);
void progress_end(progress *p);
double explore_now(void);

#endif
