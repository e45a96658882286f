/* Log lines (dock_log.h). */
#include "dock_log.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>
#include <unistd.h>

/* Is stderr the journal? systemd sets JOURNAL_STREAM to its device and inode (systemd.exec(5));
 * a child that redirected stderr elsewhere must not prefix. */
static bool stderr_is_journal(void)
{
  const char *js = getenv("JOURNAL_STREAM");
  unsigned long long dev, ino;
  struct stat st;
  if (js == NULL || sscanf(js, "%llu:%llu", &dev, &ino) != 2 || fstat(STDERR_FILENO, &st) != 0) return false;
  return (unsigned long long)st.st_dev == dev && (unsigned long long)st.st_ino == ino;
}

void dock_log_write(const char *name, dock_log_level level, const char *text)
{
  char prefix[8] = "";
  if (stderr_is_journal()) snprintf(prefix, sizeof prefix, "<%d>", (int)level);
  fprintf(stderr, "%s%s: %s%s\n", prefix, name, level == DOCK_LOG_NOTICE ? "note: " : "", text);
  fflush(stderr);
}

void dock_log_vwrite(const char *name, dock_log_level level, const char *fmt, va_list ap)
{
  char line[1024];
  vsnprintf(line, sizeof line, fmt, ap);
  dock_log_write(name, level, line);
}

int64_t dock_now_ns(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}
