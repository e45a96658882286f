/* dock-recorder's file policy (rec_policy.h): pure decisions on files and numbers, no DDS. */
#include "rec_policy.h"

#include <cJSON.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

rec_gaps rec_gaps_start(const char *topic, int64_t first) { return (rec_gaps){.topic = topic, .next = first}; }

void rec_gaps_see(rec_gaps *g, int64_t step)
{
  g->received++;
  if (step < 0 || step == INT64_MAX) return; /* no place in a sequence (a checked sample never has one) */
  if (g->next >= 0 && step > g->next) {
    g->missing += step - g->next;
    if (g->n_ranges < REC_GAPS_RANGES) {
      g->ranges[g->n_ranges][0] = g->next;
      g->ranges[g->n_ranges][1] = step - 1;
      g->n_ranges++;
    }
  }
  if (step >= g->next) g->next = step + 1;
}

cJSON *rec_gaps_json(const rec_gaps *g)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "received", (double)g->received);
  cJSON_AddNumberToObject(o, "missing", (double)g->missing);
  cJSON *r = cJSON_AddArrayToObject(o, "ranges");
  for (int i = 0; i < g->n_ranges; i++) {
    cJSON *pair = cJSON_CreateArray();
    cJSON_AddItemToArray(pair, cJSON_CreateNumber((double)g->ranges[i][0]));
    cJSON_AddItemToArray(pair, cJSON_CreateNumber((double)g->ranges[i][1]));
    cJSON_AddItemToArray(r, pair);
  }
  cJSON_AddBoolToObject(o, "ranges_truncated", g->missing > 0 && g->n_ranges == REC_GAPS_RANGES);
  return o;
}

/* The whole of @p path, NUL-terminated (the caller frees it). */
static int read_text(const char *path, char **text, size_t *len)
{
  FILE *f = fopen(path, "rb");
  if (f == NULL) return DOCK_ERR_IO;
  size_t cap = 1 << 16, n = 0, got;
  char *b = malloc(cap + 1);
  while (b != NULL && (got = fread(b + n, 1, cap - n, f)) > 0) {
    n += got;
    if (n < cap) continue;
    char *nb = realloc(b, 2 * cap + 1);
    if (nb == NULL) free(b);
    b = nb;
    cap *= 2;
  }
  bool bad = ferror(f) != 0;
  fclose(f);
  if (b == NULL || bad) {
    free(b);
    return DOCK_ERR_IO;
  }
  b[n] = '\0';
  *text = b;
  *len = n;
  return DOCK_OK;
}

/* A stopped predecessor: trajectory.csv with a recording.json that does not say "complete". */
static void find_stopped(const char *dir, rec_prev *p)
{
  char path[1100], *text = NULL;
  size_t n = 0;
  struct stat st;
  snprintf(path, sizeof path, "%s/recording.json", dir);
  if (read_text(path, &text, &n) != DOCK_OK) return;
  cJSON *j = cJSON_Parse(text);
  const char *end = cJSON_GetStringValue(cJSON_GetObjectItem(j, "run_end"));
  snprintf(path, sizeof path, "%s/trajectory.csv", dir);
  if (end != NULL && strcmp(end, "complete") != 0 && stat(path, &st) == 0) {
    snprintf(p->path, sizeof p->path, "%s", path);
    snprintf(p->end, sizeof p->end, "%s", end);
  }
  cJSON_Delete(j);
  free(text);
}

int rec_prev_find(const char *dir, rec_prev *p)
{
  char path[1100], *text = NULL;
  size_t n = 0;
  struct stat st;
  memset(p, 0, sizeof *p);
  snprintf(path, sizeof path, "%s/trajectory.csv.tmp", dir);
  if (stat(path, &st) == 0) {
    snprintf(p->path, sizeof p->path, "%s", path);
    snprintf(p->end, sizeof p->end, "killed");
  } else {
    find_stopped(dir, p);
  }
  snprintf(path, sizeof path, "%s/recording.run", dir);
  if (read_text(path, &text, &n) == DOCK_OK) {
    snprintf(p->run, sizeof p->run, "%s", text);
    char *nl = strchr(p->run, '\n');
    if (nl) *nl = '\0';
    free(text);
  }
  return DOCK_OK;
}

bool rec_prev_other_scenario(const rec_prev *p, const char *hash)
{
  const char *sp = strchr(p->run, ' ');
  return sp != NULL && strcmp(sp + 1, hash) != 0;
}

rec_decision rec_decide(const rec_prev *p, const char *run_id)
{
  if (p->run[0] != '\0' && strcmp(run_id, p->run) != 0) return REC_REFUSE;
  if (p->path[0] != '\0' && p->run[0] != '\0') return REC_RESUME;
  return p->path[0] != '\0' ? REC_FRESH_REPLACED : REC_FRESH;
}

/* Index the whole rows after the header (of @p hl bytes); @return the end of the last whole one. */
static int index_rows(rec_disk *d, size_t hl, size_t *whole)
{
  size_t cap = 1024;
  d->line_off = malloc(sizeof *d->line_off * cap);
  if (d->line_off == NULL) return DOCK_ERR_IO;
  *whole = hl;
  for (size_t i = hl; i < d->len; i++) {
    if (d->text[i] != '\n') continue;
    if ((size_t)d->rows == cap) {
      size_t *nl = realloc(d->line_off, sizeof *nl * cap * 2);
      if (nl == NULL) return DOCK_ERR_IO;
      d->line_off = nl;
      cap *= 2;
    }
    d->line_off[d->rows++] = *whole;
    *whole = i + 1;
  }
  return DOCK_OK;
}

int rec_disk_load(rec_disk *d, const char *path, const char *header, dock_error *err)
{
  memset(d, 0, sizeof *d);
  if (read_text(path, &d->text, &d->len) != DOCK_OK) return dock_fail(err, DOCK_ERR_IO, "%s: cannot read it to resume", path);
  const size_t hl = strlen(header);
  if (d->len < hl + 1 || memcmp(d->text, header, hl) != 0 || d->text[hl] != '\n')
    return dock_fail(err, DOCK_ERR_STATE, "%s: not a trajectory (its header differs): not resumed, left as it is", path);
  size_t whole;
  if (index_rows(d, hl + 1, &whole) != DOCK_OK) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  if (whole < d->len) {
    /* the predecessor was killed in the middle of a line: no row, cut and reported */
    d->cut = (long long)(d->len - whole);
    if (truncate(path, (off_t)whole) != 0)
      return dock_fail(err, DOCK_ERR_IO, "%s: cannot cut its unfinished last line: %s", path, strerror(errno));
    d->text[whole] = '\0';
    d->len = whole;
  }
  return DOCK_OK;
}

int rec_disk_verify(const rec_disk *d, int64_t k, const char *line, size_t n)
{
  if (k < 0 || k >= d->rows) return DOCK_ERR_STATE;
  size_t off = d->line_off[k];
  size_t end = k + 1 < d->rows ? d->line_off[k + 1] : d->len;
  return n == end - off && memcmp(d->text + off, line, n) == 0 ? DOCK_OK : DOCK_ERR_STATE;
}

void rec_disk_free(rec_disk *d)
{
  free(d->text);
  free(d->line_off);
  memset(d, 0, sizeof *d);
}

int64_t rec_resume_from(int64_t disk_rows, int64_t first_step) { return first_step <= disk_rows ? first_step : disk_rows; }

void rec_end_as(rec_end *e, const char *how, const char *fmt, ...)
{
  if (e->how != NULL) return;
  e->how = how;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(e->detail, sizeof e->detail, fmt, ap);
  va_end(ap);
}

bool rec_end_complete(const rec_end *e) { return e->how != NULL && strcmp(e->how, "complete") == 0; }

cJSON *rec_end_summary_extra(const rec_end *e, bool verdict_final, const cJSON *missing)
{
  if (rec_end_complete(e)) return NULL;
  cJSON *extra = cJSON_CreateObject();
  cJSON_AddStringToObject(extra, "run_end", e->how != NULL ? e->how : "unknown");
  cJSON_AddStringToObject(extra, "run_end_detail", e->detail);
  cJSON_AddBoolToObject(extra, "verdict_final", verdict_final);
  cJSON_AddItemToObject(extra, "missing_samples", cJSON_Duplicate(missing, 1));
  return extra;
}
