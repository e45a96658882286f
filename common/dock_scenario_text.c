/* Canonical scenario text: written from the parameter table, read with the one parser. */
#include "dock_scenario_text.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* Left out: a parameter that finalize derives when not given (its finalized value differs from
 * the default, or the default is NaN: writing it would make it "given" on the other side), and a
 * default that is not a finite number (F_c_max = unlimited), which the parser rightly refuses. */
static int left_out(const dock_params *p, const dock_params *def, dock_param_id id)
{
  if (p->given[id]) return 0;
  double v = dock_params_get(p, id), d = dock_params_get(def, id);
  return !isfinite(v) || isnan(d) || memcmp(&v, &d, sizeof v) != 0;
}

int dock_scenario_to_text(const dock_params *p, char *buf, size_t len, dock_error *err)
{
  if (!p->finalized) return dock_fail(err, DOCK_ERR_BAD_PARAM, "scenario text: parameters not finalized");
  dock_params def;
  dock_params_defaults(&def);
  size_t n = 0;
  const char *section = "";
  int w = snprintf(buf, len, "; canonical scenario (dock-gnc), values bit-exact\n");
  n += (size_t)w;
  for (int i = 0; i < DOCK_DP_COUNT && n < len; i++) {
    const dock_param_info *in = dock_param_info_of((dock_param_id)i);
    if (left_out(p, &def, (dock_param_id)i)) continue;
    if (strcmp(section, in->section) != 0) {
      section = in->section;
      n += (size_t)snprintf(buf + n, len - n, "[%s]\n", section);
      if (n >= len) break;
    }
    char val[64];
    dock_params_format(p, (dock_param_id)i, val, sizeof val);
    n += (size_t)snprintf(buf + n, len - n, "%s = %s\n", in->name, val);
  }
  if (n >= len) return dock_fail(err, DOCK_ERR_BAD_PARAM, "scenario text longer than %zu bytes", len - 1);
  return DOCK_OK;
}

/* The one parser reads a path; a pipe hands it the text without a temporary file. */
int dock_scenario_from_text(const char *text, const char *what, dock_params *p, dock_error *err)
{
  size_t n = strlen(text);
  int fd[2];
  if (n >= 60000) return dock_fail(err, DOCK_ERR_BAD_PARAM, "%s: scenario text too long (%zu bytes)", what, n);
  if (pipe(fd) != 0) return dock_fail(err, DOCK_ERR_IO, "%s: pipe: %s", what, strerror(errno));
  size_t off = 0;
  while (off < n) {
    ssize_t w = write(fd[1], text + off, n - off);
    if (w < 0) {
      close(fd[0]);
      close(fd[1]);
      return dock_fail(err, DOCK_ERR_IO, "%s: write: %s", what, strerror(errno));
    }
    off += (size_t)w;
  }
  close(fd[1]);
  char path[64];
  snprintf(path, sizeof path, "/dev/fd/%d", fd[0]);
  dock_params_defaults(p);
  dock_error perr;
  int rc = dock_params_load_file(p, path, &perr);
  close(fd[0]);
  if (rc == DOCK_OK) rc = dock_params_finalize(p, &perr);
  if (rc != DOCK_OK) return dock_fail(err, rc, "%s: %s", what, perr.msg);
  return DOCK_OK;
}

int dock_scenario_same_values(const dock_params *a, const dock_params *b)
{
  for (int i = 0; i < DOCK_DP_COUNT; i++) {
    double va = dock_params_get(a, (dock_param_id)i), vb = dock_params_get(b, (dock_param_id)i);
    if (memcmp(&va, &vb, sizeof va) != 0) return 0;
  }
  return 1;
}

uint64_t dock_scenario_hash(const char *text)
{
  uint64_t h = 1469598103934665603ull;
  for (const unsigned char *s = (const unsigned char *)text; *s; s++) {
    h ^= *s;
    h *= 1099511628211ull;
  }
  return h;
}
