/* What the studies' write share (study_output.h). */
#include "study_output.h"

#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "dock_gnuplot.h"
#include "dock_latch_monitor.h"
#include "dock_output.h"
#include "dock_version.h"

static const char *const VERDICT_COLOURS[] = {"#ffffff", "#2e9e44", "#f2c12e", "#d1495b", "#8aa1b1", "#5b2a86", "#000000"};

const char *study_verdict_name(int v)
{
  return v == STUDY_VERDICT_RUN_ERROR ? "RUN_ERROR" : dock_latch_verdict_name((dock_latch_verdict)v);
}

const char *study_verdict_colour(int v) { return VERDICT_COLOURS[v >= 0 && v <= STUDY_N_VERDICTS ? v : 0]; }

/* no enhanced text: a label prints as written, so k_ty and e_star read as the names the user typed */
const char STUDY_PLOT_SETUP[] = DOCK_GNUPLOT_TERM_PLAIN "set datafile separator ','\nset grid\n";

void study_csv_num(sbuf *b, double v)
{
  if (isnan(v))
    sb_printf(b, ",");
  else
    sb_printf(b, ",%.17g", v);
}

long study_count_done(const unsigned char *done, long n)
{
  long k = 0;
  for (long i = 0; i < n; i++) k += done[i];
  return k;
}

int study_write_text(const char *dir, const char *file, const sbuf *b, dock_error *err)
{
  char path[1100];
  snprintf(path, sizeof path, "%s/%s", dir, file);
  if (b->oom) return dock_fail(err, DOCK_ERR_IO, "out of memory building %s", path);
  return dock_write_file_atomic(path, b->s ? b->s : "", err);
}

int study_write_json(const char *dir, const char *study, cJSON *root, dock_error *err)
{
  dock_json_exact_numbers(root); /* STUDY.json numbers read back to the same double */
  char *text = cJSON_Print(root);
  if (text == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory building the JSON");
  sbuf b = {0};
  sb_printf(&b, "%s\n", text);
  free(text);
  char file[64];
  snprintf(file, sizeof file, "%s.json", study);
  int rc = study_write_text(dir, file, &b, err);
  sb_free(&b);
  return rc;
}

int study_plot(const char *dir, const char *name, const sbuf *script, dock_error *err)
{
  if (script->oom || script->s == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory building the %s figure", name);
  const char *figures[] = {name};
  return dock_gnuplot_render(dir, script->s, figures, 1, err);
}

cJSON *study_json_base(const study_out *o, const char *study, const dock_params *prm, bool interrupted, long done, long total)
{
  cJSON *root = cJSON_CreateObject();
  cJSON_AddStringToObject(root, "study", study);
  cJSON_AddStringToObject(root, "program", "dock-explore");
  cJSON_AddBoolToObject(root, "interrupted", interrupted);
  cJSON_AddNumberToObject(root, "items_done", (double)done);
  cJSON_AddNumberToObject(root, "items_total", (double)total);
  cJSON *sw = cJSON_AddObjectToObject(root, "software"); /* provenance: what made this, and how */
  cJSON_AddStringToObject(sw, "version", dock_version());
  cJSON_AddStringToObject(sw, "git_revision", dock_git_revision());
  cJSON *cl = cJSON_AddArrayToObject(root, "command_line");
  for (int i = 0; i < o->argc; i++) cJSON_AddItemToArray(cl, cJSON_CreateString(o->argv[i]));
  cJSON *sc = cJSON_AddObjectToObject(root, "scenario");
  for (int i = 0; i < DOCK_DP_COUNT; i++) {
    char buf[64];
    dock_params_format(prm, (dock_param_id)i, buf, sizeof buf);
    const dock_param_info *in = dock_param_info_of((dock_param_id)i);
    double v = dock_params_get(prm, (dock_param_id)i);
    if (in->kind == DOCK_PARAM_ENUM)
      cJSON_AddStringToObject(sc, in->name, buf);
    else if (isfinite(v))
      cJSON_AddNumberToObject(sc, in->name, v);
    else
      cJSON_AddNullToObject(sc, in->name); /* as in every JSON: U to be planned, a limit not given */
  }
  return root;
}

void study_json_range(cJSON *o, const char *key, const dock_range *r)
{
  cJSON *a = cJSON_AddObjectToObject(o, key);
  cJSON_AddStringToObject(a, "name", r->name);
  cJSON_AddNumberToObject(a, "lo", r->lo);
  cJSON_AddNumberToObject(a, "hi", r->hi);
  cJSON_AddNumberToObject(a, "n", r->n);
}

int study_parse_axis(const char *opt, const char *value, const char *bare, dock_range *r, dock_error *err)
{
  int rc = dock_range_parse(value, bare, r, err);
  if (rc != DOCK_OK) return rc;
  if (bare && !(r->lo > 0)) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--%s: values must be positive", opt);
  return DOCK_OK;
}

void study_json_dispersions(cJSON *o, const dock_dispersion *d, int n)
{
  cJSON *dj = cJSON_AddArrayToObject(o, "dispersions");
  for (int k = 0; k < n; k++) {
    char t[96];
    dock_dispersion_format(&d[k], t, sizeof t);
    cJSON_AddItemToArray(dj, cJSON_CreateString(t));
  }
}
