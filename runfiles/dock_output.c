/* trajectory.csv and summary.json, written atomically (tmp + rename). */
#include "dock_output.h"
#include "dock_warnings.h"
#include "dock_version.h"

#include <cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static int make_dir(const char *dir, dock_error *err)
{
  char path[1024];
  if (snprintf(path, sizeof path, "%s", dir) >= (int)sizeof path)
    return dock_fail(err, DOCK_ERR_IO, "%s: output directory name too long", dir);
  for (char *p = path + 1; *p; p++) {
    if (*p != '/') continue;
    *p = '\0';
    if (mkdir(path, 0777) != 0 && errno != EEXIST)
      return dock_fail(err, DOCK_ERR_IO, "%s: cannot create directory: %s", path, strerror(errno));
    *p = '/';
  }
  if (mkdir(path, 0777) != 0 && errno != EEXIST)
    return dock_fail(err, DOCK_ERR_IO, "%s: cannot create directory: %s", path, strerror(errno));
  struct stat st;
  if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) return dock_fail(err, DOCK_ERR_IO, "%s: not a directory", path);
  return DOCK_OK;
}

int dock_write_file_atomic(const char *path, const char *text, dock_error *err)
{
  char tmp[1100];
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  FILE *fp = fopen(tmp, "w");
  if (fp == NULL) return dock_fail(err, DOCK_ERR_IO, "%s: cannot write: %s", tmp, strerror(errno));
  size_t n = strlen(text);
  bool ok = fwrite(text, 1, n, fp) == n;
  ok = (fflush(fp) == 0) && ok;
  ok = (fclose(fp) == 0) && ok;
  if (!ok || rename(tmp, path) != 0) {
    unlink(tmp);
    return dock_fail(err, DOCK_ERR_IO, "%s: write failed: %s", path, strerror(errno));
  }
  return DOCK_OK;
}

int dock_trajectory_open(dock_trajectory_writer *w, const char *dir, dock_error *err)
{
  memset(w, 0, sizeof *w);
  int rc = make_dir(dir, err);
  if (rc != DOCK_OK) return rc;
  snprintf(w->path, sizeof w->path, "%s/trajectory.csv", dir);
  snprintf(w->tmp_path, sizeof w->tmp_path, "%s.tmp", w->path);
  w->fp = fopen(w->tmp_path, "w");
  if (w->fp == NULL) return dock_fail(err, DOCK_ERR_IO, "%s: cannot write: %s", w->tmp_path, strerror(errno));
  if (fputs(DOCK_TRAJECTORY_HEADER "\n", w->fp) < 0) {
    dock_trajectory_abort(w);
    return dock_fail(err, DOCK_ERR_IO, "%s: write failed", w->tmp_path);
  }
  return DOCK_OK;
}

int dock_trajectory_format_row(const dock_row *r, char *buf, size_t len)
{
  const double *x = r->x;
  /* %.17g: every double prints as the shortest text that reads back to the same bits or longer */
  return snprintf(buf, len,
                  "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%lld,%.17g,%.17g\n",
                  r->t, x[DOCK_PX1], x[DOCK_PV1], x[DOCK_PX2], x[DOCK_PV2], x[DOCK_PX3], x[DOCK_PV3], x[DOCK_PX4], x[DOCK_PV4],
                  x[DOCK_PY3], x[DOCK_PVY3], r->F_ix, r->F_iy, r->F_c, r->mode == DOCK_PLANT_CAPTURED ? "CAPTURED" : "FREE",
                  (long long)r->cmd_step, r->F_thr, r->F_c_applied);
}

int dock_trajectory_write(dock_trajectory_writer *w, const dock_row *row, dock_error *err)
{
  char line[512];
  int n = dock_trajectory_format_row(row, line, sizeof line);
  if (n < 0 || n >= (int)sizeof line || fwrite(line, 1, (size_t)n, w->fp) != (size_t)n)
    return dock_fail(err, DOCK_ERR_IO, "%s: write failed", w->tmp_path);
  return DOCK_OK;
}

int dock_trajectory_close(dock_trajectory_writer *w, dock_error *err)
{
  bool ok = fflush(w->fp) == 0;
  ok = (fclose(w->fp) == 0) && ok;
  w->fp = NULL;
  if (!ok || rename(w->tmp_path, w->path) != 0) {
    unlink(w->tmp_path);
    return dock_fail(err, DOCK_ERR_IO, "%s: write failed: %s", w->path, strerror(errno));
  }
  /* the units in a file of their own: trajectory.csv's first line stays the only header its readers know */
  char units[1100];
  snprintf(units, sizeof units, "%.*s.units.csv", (int)(strlen(w->path) - strlen(".csv")), w->path);
  return dock_write_file_atomic(units, DOCK_TRAJECTORY_HEADER "\n" DOCK_TRAJECTORY_UNITS "\n", err);
}

static int collect_row(void *user, const dock_row *row)
{
  dock_run_collector *c = user;
  return c->traj ? dock_trajectory_write(c->traj, row, &c->err) : DOCK_OK;
}

static int collect_event(void *user, const dock_plant_event *ev)
{
  dock_run_collector *c = user;
  if (c->n_events == c->cap_events) {
    int cap = c->cap_events ? 2 * c->cap_events : 64;
    dock_plant_event *e = realloc(c->events, sizeof *e * (size_t)cap);
    if (e == NULL) return DOCK_ERR_IO;
    c->events = e;
    c->cap_events = cap;
  }
  c->events[c->n_events++] = *ev;
  return DOCK_OK;
}

dock_run_sink dock_run_collector_sink(dock_run_collector *c)
{
  dock_run_sink s = {c, collect_row, collect_event};
  return s;
}

void dock_run_collector_free(dock_run_collector *c)
{
  free(c->events);
  c->events = NULL;
  c->n_events = c->cap_events = 0;
}

void dock_trajectory_abort(dock_trajectory_writer *w)
{
  if (w->fp != NULL) fclose(w->fp);
  w->fp = NULL;
  if (w->tmp_path[0] != '\0') unlink(w->tmp_path);
}

/* cJSON prints 15 digits when they read back within its tolerance, which is not always the
 * same double; %.17g always is. */
static cJSON *exact_number(double v)
{
  char buf[32];
  snprintf(buf, sizeof buf, "%.17g", v);
  return cJSON_CreateRaw(buf);
}

void dock_json_exact_numbers(cJSON *node)
{
  for (cJSON *it = node; it != NULL; it = it->next) {
    if (cJSON_IsNumber(it) && isfinite(it->valuedouble)) {
      char buf[32];
      for (int digits = 15; digits <= 17; digits++) { /* the shortest text that reads back the same double */
        snprintf(buf, sizeof buf, "%.*g", digits, it->valuedouble);
        if (strtod(buf, NULL) == it->valuedouble) break;
      }
      char *text = strdup(buf);
      if (text == NULL) continue; /* out of memory: cJSON's own printing stays */
      it->type = cJSON_Raw;
      it->valuestring = text;
    }
    if (it->child != NULL) dock_json_exact_numbers(it->child);
  }
}

static void add_exact(cJSON *o, const char *key, double v)
{
  cJSON_AddItemToObject(o, key, isfinite(v) ? exact_number(v) : cJSON_CreateNull());
}

static void add_opt(cJSON *o, const char *key, bool has, double v)
{
  if (has)
    add_exact(o, key, v);
  else
    cJSON_AddNullToObject(o, key);
}

/* The review quantities: peak loads, strokes, and each contact's duration (from its begin to its
 * end, or to the capture that ends it). */
static void add_loads(cJSON *o, const dock_loads *l, const dock_plant_event *events, int n_events)
{
  cJSON *j = cJSON_AddObjectToObject(o, "loads");
  add_opt(j, "F_contact_peak", l->any, l->F_contact_peak);
  add_opt(j, "F_link_peak", l->any, l->F_link_peak);
  add_opt(j, "F_c_peak", l->any, l->F_c_peak);
  add_opt(j, "stroke_min", l->any, l->stroke_min);
  add_opt(j, "stroke_max", l->any, l->stroke_max);
  add_opt(j, "link_deflection_min", l->any, l->link_defl_min);
  add_opt(j, "link_deflection_max", l->any, l->link_defl_max);
  cJSON *d = cJSON_AddArrayToObject(j, "contact_durations");
  double begun = NAN;
  for (int i = 0; i < n_events; i++) {
    dock_plant_event_kind k = events[i].kind;
    if (k == DOCK_PLANT_EV_CONTACT_BEGIN) begun = events[i].t;
    if ((k == DOCK_PLANT_EV_CONTACT_END || k == DOCK_PLANT_EV_CAPTURE) && !isnan(begun)) {
      cJSON *v = cJSON_CreateObject();
      add_exact(v, "t", begun);
      add_exact(v, "duration", events[i].t - begun);
      cJSON_AddStringToObject(v, "ended_by", k == DOCK_PLANT_EV_CAPTURE ? "capture" : "separation");
      cJSON_AddItemToArray(d, v);
      begun = NAN;
    }
  }
}

cJSON *dock_limits_json(const dock_limit l[DOCK_N_LIMITS])
{
  cJSON *j = cJSON_CreateObject();
  for (int i = 0; i < DOCK_N_LIMITS; i++) {
    cJSON *e = cJSON_AddObjectToObject(j, l[i].name);
    cJSON_AddStringToObject(e, "quantity", l[i].quantity);
    cJSON_AddStringToObject(e, "unit", l[i].unit);
    add_exact(e, "value", l[i].value);
    add_exact(e, "limit", l[i].limit); /* null: no limit */
    cJSON_AddStringToObject(e, "verdict", dock_limit_state_name(l[i].state));
  }
  return j;
}

cJSON *dock_summary_json(const dock_params *prm, const dock_run_result *res, const dock_plant_event *events, int n_events)
{
  const dock_latch_summary *s = &res->summary;
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "verdict", dock_latch_verdict_name(s->verdict));
  cJSON_AddBoolToObject(o, "latched", s->latched);
  cJSON_AddNumberToObject(o, "contacts", s->contacts);
  cJSON_AddNumberToObject(o, "contacts_before_latch", s->contacts_before_latch);
  add_opt(o, "t_latch", s->has_t_latch, s->t_latch);
  add_opt(o, "t_first_contact", s->has_t_first_contact, s->t_first_contact);
  add_opt(o, "t_first_contact_end", s->has_t_first_end, s->t_first_end);
  add_opt(o, "y3_peak_after_first_impact", s->has_y3_peak, s->y3_peak_after_first_impact);
  add_opt(o, "U_rel_pre", s->has_u_rel_pre, s->U_rel_pre);
  add_opt(o, "U_rel_post_first", s->has_u_rel_post, s->U_rel_post_first);
  add_exact(o, "max_penetration", s->max_penetration);
  add_opt(o, "t_model_limit", s->has_t_model_limit, s->t_model_limit);
  add_exact(o, "U", res->U);
  cJSON_AddStringToObject(o, "U_source", res->U_planned ? "planner" : "scenario");
  cJSON_AddNumberToObject(o, "samples", (double)res->samples);
  add_exact(o, "t_end", res->t_end);
  cJSON_AddNumberToObject(o, "rejected_commands", (double)res->rejected_commands);
  add_loads(o, &res->loads, events, n_events);
  if (prm != NULL) {
    dock_limit lim[DOCK_N_LIMITS];
    dock_limits_check(prm, res->U, &res->loads, lim);
    cJSON_AddItemToObject(o, "limits", dock_limits_json(lim));
    cJSON_AddBoolToObject(o, "limits_ok", dock_limits_ok(lim));
    dock_warning w[DOCK_MAX_WARNINGS];
    int nw = dock_warnings(prm, &res->loads, w);
    cJSON *wj = cJSON_AddArrayToObject(o, "warnings");
    for (int i = 0; i < nw; i++) {
      cJSON *e = cJSON_CreateObject();
      cJSON_AddStringToObject(e, "code", w[i].code);
      cJSON_AddStringToObject(e, "text", w[i].text);
      cJSON_AddItemToArray(wj, e);
    }
  }
  cJSON *ev = cJSON_AddArrayToObject(o, "events");
  for (int i = 0; i < n_events; i++) {
    cJSON *e = cJSON_CreateObject();
    cJSON_AddStringToObject(e, "kind", dock_plant_event_name(events[i].kind));
    add_exact(e, "t", events[i].t);
    add_exact(e, "p", events[i].x[DOCK_PX2] - events[i].x[DOCK_PX3]);
    add_exact(e, "y3", events[i].x[DOCK_PY3]);
    cJSON_AddItemToArray(ev, e);
  }
  /* which build wrote it: a result file names the exact sources (dock-sim and the recorder alike) */
  cJSON *sw = cJSON_AddObjectToObject(o, "software");
  cJSON_AddStringToObject(sw, "version", dock_version());
  cJSON_AddStringToObject(sw, "git_revision", dock_git_revision());
  if (prm != NULL) {
    cJSON *pj = cJSON_AddObjectToObject(o, "parameters");
    for (int id = 0; id < DOCK_DP_COUNT; id++) {
      const dock_param_info *in = dock_param_info_of((dock_param_id)id);
      if (in->kind == DOCK_PARAM_ENUM) {
        char buf[64];
        dock_params_format(prm, (dock_param_id)id, buf, sizeof buf);
        cJSON_AddStringToObject(pj, in->name, buf);
      } else {
        /* null: unlimited F_c_max */
        add_exact(pj, in->name, dock_params_get(prm, (dock_param_id)id));
      }
    }
  }
  return o;
}

int dock_summary_write(const char *dir, const dock_params *prm, const dock_run_result *res, const dock_plant_event *events,
                       int n_events, const cJSON *extra, dock_error *err)
{
  int rc = make_dir(dir, err);
  if (rc != DOCK_OK) return rc;
  cJSON *o = dock_summary_json(prm, res, events, n_events);
  if (extra != NULL)
    for (const cJSON *it = extra->child; it != NULL; it = it->next) cJSON_AddItemToObject(o, it->string, cJSON_Duplicate(it, 1));
  char *text = cJSON_Print(o);
  cJSON_Delete(o);
  if (text == NULL) return dock_fail(err, DOCK_ERR_IO, "summary.json: out of memory");
  char path[1100];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  size_t n = strlen(text);
  char *withnl = malloc(n + 2);
  if (withnl == NULL) {
    free(text);
    return dock_fail(err, DOCK_ERR_IO, "summary.json: out of memory");
  }
  memcpy(withnl, text, n);
  withnl[n] = '\n';
  withnl[n + 1] = '\0';
  free(text);
  rc = dock_write_file_atomic(path, withnl, err);
  free(withnl);
  return rc;
}

int dock_make_dir(const char *dir, dock_error *err) { return make_dir(dir, err); }

/* ---- Run folders: never overwritten (issue 12, item 2) ---- */

static bool exists_in(const char *dir, const char *name)
{
  char p[1100];
  struct stat st;
  snprintf(p, sizeof p, "%s/%s", dir, name);
  return stat(p, &st) == 0;
}

dock_run_dir_state dock_run_dir_check(const char *dir, char *what, size_t what_n)
{
  char buf[160] = "";
  dock_run_dir_state st = DOCK_RUN_DIR_FREE;
  bool tmp = exists_in(dir, "trajectory.csv.tmp"), run = exists_in(dir, "recording.run");
  char p[1100];
  snprintf(p, sizeof p, "%s/recording.json", dir);
  FILE *f = fopen(p, "rb");
  if (f != NULL) {
    char *text = NULL;
    size_t n = 0, cap = 0, got;
    do {
      if (n + 4096 + 1 > cap) {
        char *t = realloc(text, cap = 2 * cap + 8192);
        if (t == NULL) break;
        text = t;
      }
      got = fread(text + n, 1, cap - n - 1, f);
      n += got;
    } while (got > 0);
    fclose(f);
    if (text != NULL) text[n] = '\0';
    cJSON *j = text != NULL ? cJSON_Parse(text) : NULL;
    free(text);
    const char *end = cJSON_GetStringValue(cJSON_GetObjectItem(j, "run_end"));
    if (end != NULL && strcmp(end, "complete") == 0 && !tmp) {
      st = DOCK_RUN_DIR_FINISHED;
      snprintf(buf, sizeof buf, "the recording of a run that completed (recording.json: run_end complete)");
    } else {
      st = DOCK_RUN_DIR_UNFINISHED;
      snprintf(buf, sizeof buf, "the recording of a run that did not complete (recording.json: run_end %s)",
               tmp   ? "not final, trajectory.csv.tmp"
               : end ? end
                     : "unreadable");
    }
    cJSON_Delete(j);
  } else if (tmp) {
    st = run ? DOCK_RUN_DIR_UNFINISHED : DOCK_RUN_DIR_FREE;
    snprintf(buf, sizeof buf,
             run ? "the recording of a run whose recorder was killed (trajectory.csv.tmp, recording.run)"
                 : "a trajectory.csv.tmp that no recorder claims (no recording.run)");
  } else if (exists_in(dir, "summary.json") || exists_in(dir, "trajectory.csv")) {
    st = DOCK_RUN_DIR_FINISHED;
    snprintf(buf, sizeof buf, "the output of a run that ended (summary.json or trajectory.csv)");
  } else if (run) {
    st = DOCK_RUN_DIR_UNFINISHED;
    snprintf(buf, sizeof buf, "the recording.run of a recording begun and never written");
  }
  if (what != NULL && what_n > 0) snprintf(what, what_n, "%s", buf);
  return st;
}

int dock_run_dir_name(long long utc_ns, unsigned docking_id, char *buf, size_t n)
{
  time_t s = (time_t)(utc_ns / 1000000000LL);
  long ms = (long)(utc_ns % 1000000000LL / 1000000LL);
  struct tm tm;
  char stamp[32];
  if (utc_ns < 0 || gmtime_r(&s, &tm) == NULL || strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%S", &tm) == 0) return DOCK_ERR_IO;
  int k = snprintf(buf, n, "%s.%03ldZ-dock%u", stamp, ms, docking_id);
  return k > 0 && (size_t)k < n ? DOCK_OK : DOCK_ERR_IO;
}

int dock_run_dir_create(const char *dir, dock_error *err)
{
  if (mkdir(dir, 0777) == 0) return DOCK_OK;
  if (errno == EEXIST) return dock_fail(err, DOCK_ERR_STATE, "%s exists already", dir);
  return dock_fail(err, DOCK_ERR_IO, "%s: cannot create it: %s", dir, strerror(errno));
}
