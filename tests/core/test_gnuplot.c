/* The one gnuplot runner (sim/dock_gnuplot.h), with a fake gnuplot first on PATH: a figure is
 * published only when gnuplot exited 0 and left every figure non-empty; otherwise the old
 * figures stay, no temporary is left, and the message names what went wrong. */
#include <CUnit/Basic.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "dock_gnuplot.h"
#include "dock_exit.h"

#ifndef WORK_DIR
#error "WORK_DIR must be defined"
#endif

static char g_bin[600], g_out[600];

/* The fake: what it does is the first word of its script, "#MODE" on line 1. */
static const char FAKE[] = "#!/bin/sh\n"
                           "mode=$(head -n 1 \"$1\")\n"
                           "case $mode in\n"
                           "  '#ok')      printf 'new' > a.png.tmp; printf 'new' > b.png.tmp; exit 0 ;;\n"
                           "  '#fail')    printf 'half' > a.png.tmp; echo 'line 3: undefined variable: x' >&2; exit 3 ;;\n"
                           "  '#empty')   printf 'new' > a.png.tmp; : > b.png.tmp; exit 0 ;;\n"
                           "  '#missing') printf 'new' > a.png.tmp; exit 0 ;;\n"
                           "  '#signal')  printf 'half' > a.png.tmp; kill -KILL $$ ;;\n"
                           "esac\n"
                           "exit 9\n";

static void put(const char *path, const char *text)
{
  FILE *fp = fopen(path, "w");
  CU_ASSERT_PTR_NOT_NULL_FATAL(fp);
  fputs(text, fp);
  fclose(fp);
}

static char *slurp(const char *path)
{
  static char buf[64];
  FILE *fp = fopen(path, "r");
  if (fp == NULL) return NULL;
  size_t n = fread(buf, 1, sizeof buf - 1, fp);
  buf[n] = '\0';
  fclose(fp);
  return buf;
}

/* The folder holds only a.png and b.png with the text "old" (no temporary, no script left). */
static void expect_old_figures_only(void)
{
  char p[700];
  snprintf(p, sizeof p, "%s/a.png", g_out);
  CU_ASSERT_STRING_EQUAL(slurp(p), "old");
  snprintf(p, sizeof p, "%s/b.png", g_out);
  CU_ASSERT_STRING_EQUAL(slurp(p), "old");
  DIR *d = opendir(g_out);
  int files = 0;
  for (struct dirent *e; (e = readdir(d)) != NULL;)
    if (e->d_name[0] != '.' || strlen(e->d_name) > 2) files++;
  closedir(d);
  CU_ASSERT_EQUAL(files, 2);
}

static int render(const char *mode, dock_error *e)
{
  char p[700];
  snprintf(p, sizeof p, "%s/a.png", g_out);
  put(p, "old");
  snprintf(p, sizeof p, "%s/b.png", g_out);
  put(p, "old");
  const char *figs[] = {"a", "b"};
  char script[64];
  snprintf(script, sizeof script, "#%s\nplot x\n", mode);
  return dock_gnuplot_render(g_out, script, figs, 2, e);
}

static void test_published_when_gnuplot_succeeds(void)
{
  dock_error e = {{0}};
  CU_ASSERT_EQUAL(render("ok", &e), DOCK_OK);
  char p[700];
  snprintf(p, sizeof p, "%s/a.png", g_out);
  CU_ASSERT_STRING_EQUAL(slurp(p), "new");
  snprintf(p, sizeof p, "%s/b.png", g_out);
  CU_ASSERT_STRING_EQUAL(slurp(p), "new");
}

static void test_failed_exit_status_publishes_nothing(void)
{
  dock_error e = {{0}};
  CU_ASSERT_EQUAL(render("fail", &e), DOCK_ERR_IO);
  CU_ASSERT_PTR_NOT_NULL(strstr(e.msg, "exit 3"));
  CU_ASSERT_PTR_NOT_NULL(strstr(e.msg, "undefined variable"));
  expect_old_figures_only();
}

static void test_empty_or_missing_figure_publishes_none(void)
{
  dock_error e = {{0}};
  CU_ASSERT_EQUAL(render("empty", &e), DOCK_ERR_IO);
  CU_ASSERT_PTR_NOT_NULL(strstr(e.msg, "b.png.tmp missing or empty"));
  expect_old_figures_only();
  CU_ASSERT_EQUAL(render("missing", &e), DOCK_ERR_IO);
  CU_ASSERT_PTR_NOT_NULL(strstr(e.msg, "b.png.tmp missing or empty"));
  expect_old_figures_only();
}

static void test_killed_gnuplot_publishes_nothing(void)
{
  dock_error e = {{0}};
  CU_ASSERT_EQUAL(render("signal", &e), DOCK_ERR_IO);
  CU_ASSERT_PTR_NOT_NULL(strstr(e.msg, "killed by signal 9"));
  expect_old_figures_only();
}

static void test_missing_gnuplot_is_named(void)
{
  const char *path = getenv("PATH");
  char saved[4096];
  snprintf(saved, sizeof saved, "%s", path ? path : "");
  setenv("PATH", "/nonexistent", 1);
  dock_error e = {{0}};
  int rc = render("ok", &e);
  setenv("PATH", saved, 1);
  CU_ASSERT_EQUAL(rc, DOCK_ERR_IO);
  CU_ASSERT_PTR_NOT_NULL(strstr(e.msg, "gnuplot not found"));
  expect_old_figures_only();
}

int main(void)
{
  snprintf(g_bin, sizeof g_bin, "%s/gnuplot_fake", WORK_DIR);
  snprintf(g_out, sizeof g_out, "%s/gnuplot_out", WORK_DIR);
  char cmd[2600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s' && mkdir -p '%s' '%s'", g_bin, g_out, g_bin, g_out);
  if (system(cmd) != 0) return DOCK_EXIT_FAILURE;
  char fake[700];
  snprintf(fake, sizeof fake, "%s/gnuplot", g_bin);
  FILE *fp = fopen(fake, "w");
  if (fp == NULL) return DOCK_EXIT_FAILURE;
  fputs(FAKE, fp);
  fclose(fp);
  chmod(fake, 0755);
  char path[5000];
  snprintf(path, sizeof path, "%s:%s", g_bin, getenv("PATH") ? getenv("PATH") : "/usr/bin:/bin");
  setenv("PATH", path, 1);

  if (CU_initialize_registry() != CUE_SUCCESS) return DOCK_EXIT_FAILURE;
  CU_pSuite s = CU_add_suite("gnuplot runner", NULL, NULL);
  CU_add_test(s, "figures published when gnuplot succeeds", test_published_when_gnuplot_succeeds);
  CU_add_test(s, "a failed exit status publishes nothing", test_failed_exit_status_publishes_nothing);
  CU_add_test(s, "an empty or missing figure publishes none", test_empty_or_missing_figure_publishes_none);
  CU_add_test(s, "a killed gnuplot publishes nothing", test_killed_gnuplot_publishes_nothing);
  CU_add_test(s, "a missing gnuplot is named", test_missing_gnuplot_is_named);
  CU_basic_set_mode(CU_BRM_VERBOSE);
  CU_basic_run_tests();
  unsigned failed = CU_get_number_of_failures();
  CU_cleanup_registry();
  return failed ? DOCK_EXIT_FAILURE : DOCK_EXIT_OK;
}
