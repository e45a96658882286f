/* fig6: e_I (eq. 23) against m4/m3 for several m1/m2, analytic (the paper's figure 6). */
#include <cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_design.h"
#include "study.h"
#include "study_output.h"

#define MAX_CURVES 16

typedef struct fig6_study {
  dock_range ratio;      /* m4/m3, log-spaced */
  double cr[MAX_CURVES]; /* [-] m1/m2 of each curve */
  int n_cr;
  /* results */
  double *rt;      /* [-] ratio.n values of m4/m3 */
  double *e_I;     /* [-] ratio.n x n_cr, row-major */
  dock_params prm; /* the scenario: m1, m3 and its own point */
} fig6_study;

static void fig6_defaults(void *st)
{
  fig6_study *s = st;
  dock_error e;
  dock_range_parse("0.01:1000:101", "m4/m3", &s->ratio, &e);
  const double cr[] = {0.03, 0.3, 1, 3, 10, 37.5, 100};
  s->n_cr = 7;
  memcpy(s->cr, cr, sizeof cr);
}

static int parse_ratios(fig6_study *s, const char *v, dock_error *err)
{
  s->n_cr = 0;
  const char *p = v;
  while (*p) {
    char *end;
    errno = 0;
    double r = strtod(p, &end);
    if (end == p || errno != 0 || !(r > 0) || !isfinite(r) || s->n_cr == MAX_CURVES || (*end != ',' && *end != '\0'))
      return dock_fail(err, DOCK_ERR_BAD_PARAM, "--chaser-ratios '%s': expected up to 16 positive numbers separated by commas",
                       v);
    s->cr[s->n_cr++] = r;
    p = *end ? end + 1 : end;
  }
  if (s->n_cr == 0) return dock_fail(err, DOCK_ERR_BAD_PARAM, "--chaser-ratios '%s': empty", v);
  return DOCK_OK;
}

static int fig6_parse(void *st, const char *opt, const char *v, dock_error *err)
{
  fig6_study *s = st;
  if (strcmp(opt, "chaser-ratios") == 0) return parse_ratios(s, v, err);
  return study_parse_axis(opt, v, "m4/m3", &s->ratio, err); /* --ratio */
}

/* [-] The i-th m4/m3: log-spaced in decades, so that whole decades (1, 10, 100) come out exact. */
static double ratio_value(const dock_range *r, int i)
{
  double lr0 = log10(r->lo), lr1 = log10(r->hi);
  double rt = r->n == 1 ? r->lo : pow(10.0, lr0 + (lr1 - lr0) * i / (r->n - 1));
  if (i == r->n - 1) rt = r->hi;
  if (i == 0) rt = r->lo;
  return rt;
}

static int fig6_run(void *st, const study_run_env *env, dock_error *err)
{
  fig6_study *s = st;
  const dock_params *prm = env->scenario;
  s->prm = *prm;
  s->rt = calloc((size_t)s->ratio.n, sizeof *s->rt);
  s->e_I = calloc((size_t)s->ratio.n * (size_t)s->n_cr, sizeof *s->e_I);
  if (s->rt == NULL || s->e_I == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory");
  for (int i = 0; i < s->ratio.n; i++) {
    s->rt[i] = ratio_value(&s->ratio, i);
    for (int j = 0; j < s->n_cr; j++)
      s->e_I[(size_t)i * s->n_cr + j] = dock_design_e_I(prm->m1, prm->m1 / s->cr[j], prm->m3, prm->m3 * s->rt[i]);
  }
  return DOCK_OK;
}

static int write_csv(const fig6_study *s, const char *dir, dock_error *err)
{
  sbuf b = {0};
  sb_printf(&b, "m4_over_m3");
  for (int j = 0; j < s->n_cr; j++) sb_printf(&b, ",e_I_m1_over_m2_%.10g", s->cr[j]);
  sb_printf(&b, "\n");
  for (int i = 0; i < s->ratio.n; i++) {
    sb_printf(&b, "%.17g", s->rt[i]);
    for (int j = 0; j < s->n_cr; j++) study_csv_num(&b, s->e_I[(size_t)i * s->n_cr + j]);
    sb_printf(&b, "\n");
  }
  int rc = study_write_text(dir, "fig6.csv", &b, err);
  sb_free(&b);
  return rc;
}

static int write_json(const fig6_study *s, const study_out *o, dock_error *err)
{
  const dock_params *prm = &s->prm;
  cJSON *root = study_json_base(o, "fig6", prm, false, s->ratio.n, s->ratio.n);
  study_json_range(root, "m4_over_m3", &s->ratio);
  cJSON *a = cJSON_AddArrayToObject(root, "m1_over_m2");
  for (int j = 0; j < s->n_cr; j++) cJSON_AddItemToArray(a, cJSON_CreateNumber(s->cr[j]));
  cJSON *h = cJSON_AddObjectToObject(root, "scenario_point");
  cJSON_AddNumberToObject(h, "m4_over_m3", prm->m4 / prm->m3);
  cJSON_AddNumberToObject(h, "m1_over_m2", prm->m1 / prm->m2);
  cJSON_AddNumberToObject(h, "e_I", dock_design_e_I(prm->m1, prm->m2, prm->m3, prm->m4));
  cJSON_AddStringToObject(root, "equation", "e_I = mu_i / m_i_ef (eq. 23), m2 = m1 / (m1/m2), m4 = m3 (m4/m3)");
  int rc = study_write_json(o->dir, "fig6", root, err);
  cJSON_Delete(root);
  return rc;
}

static int write_plot(const fig6_study *s, const char *dir, dock_error *err)
{
  const dock_params *prm = &s->prm;
  sbuf g = {0};
  sb_printf(&g,
            "%sset terminal @term size 1000,650\nset output 'fig6.png.tmp'\n"
            "set title \"Figure 6: coefficient of effective masses e_I (eq. 23), m1 = %g kg, m3 = %g kg\"\n"
            "set logscale x\nset xlabel 'Target mass ratio m4/m3 [-]'\nset ylabel 'e_I [-]'\nset yrange [0:1.05]\n"
            "set key outside right\nplot ",
            STUDY_PLOT_SETUP, prm->m1, prm->m3);
  for (int j = 0; j < s->n_cr; j++)
    sb_printf(&g, "'fig6.csv' skip 1 using 1:%d with lines linewidth 2 title 'm1/m2 = %g', ", j + 2, s->cr[j]);
  sb_printf(&g,
            "0.5 with lines dashtype 2 linecolor rgb 'black' title 'e_I = 1/2', "
            "'+' using (%.17g):(%.17g) every ::0::0 with points pointtype 7 pointsize 1.5 linecolor rgb 'red' title 'scenario'\n"
            "unset output\n",
            prm->m4 / prm->m3, dock_design_e_I(prm->m1, prm->m2, prm->m3, prm->m4));
  int rc = study_plot(dir, "fig6", &g, err);
  sb_free(&g);
  return rc;
}

static int fig6_write(const void *st, const study_out *o, bool stopped, dock_error *err)
{
  (void)stopped; /* analytic: never stopped */
  const fig6_study *s = st;
  int rc = write_csv(s, o->dir, err);
  if (rc == DOCK_OK) rc = write_json(s, o, err);
  if (rc == DOCK_OK) rc = write_plot(s, o->dir, err);
  if (rc == DOCK_OK) {
    const dock_params *prm = &s->prm;
    printf("fig6: %d ratios x %d curves; scenario e_I = %.6g at m4/m3 = %g, m1/m2 = %g -> %s/fig6.{csv,png,json}\n", s->ratio.n,
           s->n_cr, dock_design_e_I(prm->m1, prm->m2, prm->m3, prm->m4), prm->m4 / prm->m3, prm->m1 / prm->m2, o->dir);
  }
  return rc;
}

static void fig6_release(void *st)
{
  fig6_study *s = st;
  free(s->rt);
  free(s->e_I);
}

static const struct option fig6_options[] = {
    {"ratio", required_argument, NULL, 0}, {"chaser-ratios", required_argument, NULL, 0}, {NULL, 0, NULL, 0}};

const dock_study study_fig6 = {
    "fig6",
    "  fig6        e_I (eq. 23) against m4/m3 for several m1/m2 (analytic)\n"
    "              --ratio LO:HI:N (m4/m3, log-spaced; 0.01:1000:101)  --chaser-ratios R,R,... (0.03,0.3,1,3,10,37.5,100)\n",
    fig6_options,
    sizeof(fig6_study),
    fig6_defaults,
    fig6_parse,
    NULL,
    fig6_run,
    fig6_write,
    fig6_release,
    NULL};
