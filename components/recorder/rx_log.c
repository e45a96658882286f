/* What arrived and when (rx_log.h). */
#include "rx_log.h"

#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_output.h"

static int grow(rx_log *l, size_t more)
{
  if (l->len + more + 1 <= l->cap) return DOCK_OK;
  size_t cap = l->cap ? l->cap : 4096;
  while (cap < l->len + more + 1) cap *= 2;
  char *t = realloc(l->text, cap);
  if (t == NULL) return DOCK_ERR_IO;
  l->text = t;
  l->cap = cap;
  return DOCK_OK;
}

int rx_log_init(rx_log *l, const char *header)
{
  memset(l, 0, sizeof *l);
  return rx_log_add(l, "%s", header);
}

int rx_log_add(rx_log *l, const char *fmt, ...)
{
  char line[256];
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  if (n < 0 || (size_t)n >= sizeof line - 1 || grow(l, (size_t)n + 1) != DOCK_OK) return DOCK_ERR_IO;
  memcpy(l->text + l->len, line, (size_t)n);
  l->len += (size_t)n;
  l->text[l->len++] = '\n';
  l->text[l->len] = '\0';
  return DOCK_OK;
}

int rx_log_write(const rx_log *l, const char *dir, const char *name, dock_error *err)
{
  char path[PATH_MAX];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  if (l->text == NULL) return dock_fail(err, DOCK_ERR_IO, "%s: out of memory", path);
  return dock_write_file_atomic(path, l->text, err);
}

void rx_log_fini(rx_log *l)
{
  free(l->text);
  memset(l, 0, sizeof *l);
}

int rx_log_load(rx_log *l, const char *path)
{
  FILE *f = fopen(path, "rb");
  if (f == NULL) return DOCK_OK; /* none: the log starts as it is */
  char line[512];
  rx_log k;
  memset(&k, 0, sizeof k);
  int rc = DOCK_OK;
  while (rc == DOCK_OK && fgets(line, sizeof line, f) != NULL) {
    size_t n = strlen(line);
    if (n == 0 || line[n - 1] != '\n') break; /* an unfinished last line is no entry */
    line[n - 1] = '\0';
    rc = rx_log_add(&k, "%s", line);
  }
  fclose(f);
  if (rc != DOCK_OK || k.text == NULL) {
    rx_log_fini(&k);
    return rc;
  }
  rx_log_fini(l);
  *l = k;
  return DOCK_OK;
}
