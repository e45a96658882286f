/* INI scenario files, read with inih. Errors name file:line. */
#include <ini.h>
#include <stdio.h>
#include <string.h>

#include "dock_params.h"

typedef struct file_ctx {
  dock_params *p;
  const char *path;
  FILE *fp;
  int line; /* line the reader has just handed to inih */
  int status;
  dock_error *err;
  bool seen[DOCK_DP_COUNT];
} file_ctx;

/* inih (as Debian builds it) does not pass line numbers to the handler; counting the lines
 * our own reader hands out gives the line each handler call belongs to. */
static char *counting_reader(char *str, int num, void *stream)
{
  file_ctx *c = stream;
  if (c->status != DOCK_OK) return NULL;
  char *r = fgets(str, num, c->fp);
  if (r == NULL) return NULL;
  c->line++;
  size_t n = strlen(r);
  if (n == (size_t)num - 1 && r[n - 1] != '\n' && !feof(c->fp)) {
    /* inih would read the rest as a new line: refuse instead of misreading it */
    c->status = dock_fail(c->err, DOCK_ERR_BAD_PARAM, "%s:%d: line longer than %d characters", c->path, c->line, num - 2);
    return NULL;
  }
  return r;
}

static int on_entry(void *user, const char *section, const char *name, const char *value)
{
  file_ctx *c = user;
  if (c->status != DOCK_OK) return 0;
  char where[300];
  snprintf(where, sizeof where, "%s:%d", c->path, c->line);
  dock_param_id id = dock_param_find(name);
  if (id == DOCK_DP_COUNT) {
    c->status = dock_fail(c->err, DOCK_ERR_BAD_PARAM, "%s: unknown parameter '%s' (see --help-params)", where, name);
    return 0;
  }
  const dock_param_info *in = dock_param_info_of(id);
  if (section[0] == '\0') {
    c->status =
        dock_fail(c->err, DOCK_ERR_BAD_PARAM, "%s: '%s' is outside any section; it belongs in [%s]", where, name, in->section);
    return 0;
  }
  if (strcmp(section, in->section) != 0) {
    c->status = dock_fail(c->err, DOCK_ERR_BAD_PARAM, "%s: '%s' belongs in [%s], not [%s]", where, name, in->section, section);
    return 0;
  }
  if (c->seen[id]) {
    c->status = dock_fail(c->err, DOCK_ERR_BAD_PARAM, "%s: '%s' is given twice", where, name);
    return 0;
  }
  c->seen[id] = true;
  c->status = dock_params_set_text(c->p, name, value, where, c->err);
  return c->status == DOCK_OK;
}

int dock_params_load_file(dock_params *p, const char *path, dock_error *err)
{
  file_ctx c = {.p = p, .path = path, .status = DOCK_OK, .err = err};
  c.fp = fopen(path, "r");
  if (c.fp == NULL) return dock_fail(err, DOCK_ERR_IO, "%s: cannot open scenario file", path);
  int rc = ini_parse_stream(counting_reader, &c, on_entry, &c);
  fclose(c.fp);
  if (c.status != DOCK_OK) return c.status;
  if (rc < 0) return dock_fail(err, DOCK_ERR_IO, "%s: cannot read scenario file", path);
  if (rc > 0)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "%s:%d: malformed line (expected [section], name = value or a comment)", path, rc);
  return DOCK_OK;
}
