/* The recorder's file policy (rec_policy.h): each decision and each edge, on real files in a
 * scratch folder (argv[1], made afresh). */
#include <CUnit/Basic.h>
#include <cJSON.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rec_policy.h"
#include "dock_exit.h"
#include "test_util.h" /* tests/core: run_suite */

#define HEADER "t,x1"

static char work[900];

/* A fresh folder WORK/NAME with the files given as NAME, TEXT pairs (NULL-terminated). */
static const char *folder(const char *name, ...)
{
  static char dir[1000];
  char cmd[2100];
  snprintf(dir, sizeof dir, "%s/%s", work, name);
  snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", dir, dir);
  CU_ASSERT_FATAL(system(cmd) == 0);
  va_list ap;
  va_start(ap, name);
  for (const char *f = va_arg(ap, const char *); f != NULL; f = va_arg(ap, const char *)) {
    const char *text = va_arg(ap, const char *);
    char path[1100];
    snprintf(path, sizeof path, "%s/%s", dir, f);
    FILE *fp = fopen(path, "w");
    CU_ASSERT_FATAL(fp != NULL);
    fputs(text, fp);
    fclose(fp);
  }
  va_end(ap);
  return dir;
}

static void test_gaps_in_order_none(void)
{
  rec_gaps g = rec_gaps_start("PlantTruth", 0);
  for (int64_t k = 0; k < 100; k++) rec_gaps_see(&g, k);
  CU_ASSERT_EQUAL(g.received, 100);
  CU_ASSERT_EQUAL(g.missing, 0);
  CU_ASSERT_EQUAL(g.n_ranges, 0);
  CU_ASSERT_EQUAL(g.next, 100);
}

static void test_gaps_one_range_exact_edges(void)
{
  rec_gaps g = rec_gaps_start("PlantTruth", 0);
  rec_gaps_see(&g, 0);
  rec_gaps_see(&g, 1);
  rec_gaps_see(&g, 5); /* 2, 3, 4 never came */
  CU_ASSERT_EQUAL(g.missing, 3);
  CU_ASSERT_EQUAL_FATAL(g.n_ranges, 1);
  CU_ASSERT_EQUAL(g.ranges[0][0], 2);
  CU_ASSERT_EQUAL(g.ranges[0][1], 4);
  CU_ASSERT_EQUAL(g.next, 6);
}

static void test_gaps_first_step_missing_from_0(void)
{
  rec_gaps g = rec_gaps_start("PlantTruth", 0);
  rec_gaps_see(&g, 1);
  CU_ASSERT_EQUAL(g.missing, 1);
  CU_ASSERT_EQUAL(g.ranges[0][0], 0);
  CU_ASSERT_EQUAL(g.ranges[0][1], 0);
}

static void test_gaps_no_first_expected(void)
{
  rec_gaps g = rec_gaps_start("LatchStatus", -1);
  rec_gaps_see(&g, 40); /* the first seen starts the sequence */
  rec_gaps_see(&g, 41);
  CU_ASSERT_EQUAL(g.missing, 0);
  CU_ASSERT_EQUAL(g.next, 42);
}

static void test_gaps_duplicates_and_hostile_steps_move_nothing(void)
{
  rec_gaps g = rec_gaps_start("ProbeSensor", 0);
  rec_gaps_see(&g, 0);
  rec_gaps_see(&g, 1);
  rec_gaps_see(&g, 1);
  rec_gaps_see(&g, 0);
  rec_gaps_see(&g, -7);
  rec_gaps_see(&g, INT64_MAX); /* step + 1 would overflow */
  CU_ASSERT_EQUAL(g.received, 6);
  CU_ASSERT_EQUAL(g.missing, 0);
  CU_ASSERT_EQUAL(g.next, 2);
}

static void test_gaps_ranges_truncated_after_16(void)
{
  rec_gaps g = rec_gaps_start("PlantTruth", 0);
  for (int64_t k = 0; k < 2 * (REC_GAPS_RANGES + 3); k += 2) rec_gaps_see(&g, k); /* every odd step missing */
  CU_ASSERT_EQUAL(g.n_ranges, REC_GAPS_RANGES);
  CU_ASSERT_EQUAL(g.missing, REC_GAPS_RANGES + 2);
  cJSON *j = rec_gaps_json(&g);
  CU_ASSERT(cJSON_IsTrue(cJSON_GetObjectItem(j, "ranges_truncated")));
  CU_ASSERT_EQUAL(cJSON_GetArraySize(cJSON_GetObjectItem(j, "ranges")), REC_GAPS_RANGES);
  CU_ASSERT_EQUAL(cJSON_GetObjectItem(j, "missing")->valuedouble, REC_GAPS_RANGES + 2);
  cJSON_Delete(j);
}

static void test_gaps_json_exactly_16_missing_ranges_not_truncated_if_none(void)
{
  rec_gaps g = rec_gaps_start("PlantTruth", 0);
  rec_gaps_see(&g, 0);
  cJSON *j = rec_gaps_json(&g);
  CU_ASSERT(cJSON_IsFalse(cJSON_GetObjectItem(j, "ranges_truncated")));
  CU_ASSERT_EQUAL(cJSON_GetObjectItem(j, "received")->valuedouble, 1);
  cJSON_Delete(j);
}

static void test_prev_none(void)
{
  rec_prev p;
  CU_ASSERT_EQUAL(rec_prev_find(folder("none", NULL), &p), DOCK_OK);
  CU_ASSERT_STRING_EQUAL(p.path, "");
  CU_ASSERT_STRING_EQUAL(p.run, "");
  CU_ASSERT_EQUAL(rec_decide(&p, "g 00"), REC_FRESH);
}

static void test_prev_killed_same_run_resumed(void)
{
  rec_prev p;
  const char *d = folder("killed", "trajectory.csv.tmp", HEADER "\n1,2\n", "recording.run", "g1 abcd\n", NULL);
  rec_prev_find(d, &p);
  CU_ASSERT(strstr(p.path, "/killed/trajectory.csv.tmp") != NULL);
  CU_ASSERT_STRING_EQUAL(p.end, "killed");
  CU_ASSERT_STRING_EQUAL(p.run, "g1 abcd");
  CU_ASSERT_EQUAL(rec_decide(&p, "g1 abcd"), REC_RESUME);
  CU_ASSERT_FALSE(rec_prev_other_scenario(&p, "abcd"));
  CU_ASSERT(rec_prev_other_scenario(&p, "abce"));
}

static void test_prev_other_run_refused(void)
{
  rec_prev p;
  rec_prev_find(folder("other", "trajectory.csv.tmp", HEADER "\n", "recording.run", "g1 abcd\n", NULL), &p);
  CU_ASSERT_EQUAL(rec_decide(&p, "g2 abcd"), REC_REFUSE);
  /* a run whose recording.run is there but no trajectory yet: still another run's folder */
  rec_prev_find(folder("other_run_only", "recording.run", "g1 abcd\n", NULL), &p);
  CU_ASSERT_EQUAL(rec_decide(&p, "g2 abcd"), REC_REFUSE);
  CU_ASSERT_EQUAL(rec_decide(&p, "g1 abcd"), REC_FRESH);
}

static void test_prev_stray_trajectory_replaced(void)
{
  rec_prev p;
  rec_prev_find(folder("stray", "trajectory.csv.tmp", HEADER "\n", NULL), &p);
  CU_ASSERT_EQUAL(rec_decide(&p, "g1 abcd"), REC_FRESH_REPLACED);
  CU_ASSERT_FALSE(rec_prev_other_scenario(&p, "abcd")); /* names no scenario */
}

static void test_prev_stopped_resumed_complete_not(void)
{
  rec_prev p;
  rec_prev_find(folder("stopped", "trajectory.csv", HEADER "\n", "recording.json", "{\"run_end\": \"stopped_by_signal\"}",
                       "recording.run", "g1 abcd\n", NULL),
                &p);
  CU_ASSERT(strstr(p.path, "/stopped/trajectory.csv") != NULL);
  CU_ASSERT_STRING_EQUAL(p.end, "stopped_by_signal");
  CU_ASSERT_EQUAL(rec_decide(&p, "g1 abcd"), REC_RESUME);
  rec_prev_find(folder("complete", "trajectory.csv", HEADER "\n", "recording.json", "{\"run_end\": \"complete\"}",
                       "recording.run", "g1 abcd\n", NULL),
                &p);
  CU_ASSERT_STRING_EQUAL(p.path, "");
}

static void test_disk_whole_rows_indexed_unfinished_line_cut(void)
{
  const char *d = folder("disk", "t.csv", HEADER "\n0,a\n1,bb\n2,c", NULL);
  char path[1100];
  snprintf(path, sizeof path, "%s/t.csv", d);
  rec_disk k;
  dock_error err = {{0}};
  CU_ASSERT_EQUAL_FATAL(rec_disk_load(&k, path, HEADER, &err), DOCK_OK);
  CU_ASSERT_EQUAL(k.rows, 2);
  CU_ASSERT_EQUAL(k.cut, 3);
  struct stat st;
  CU_ASSERT_EQUAL(stat(path, &st), 0);
  CU_ASSERT_EQUAL(st.st_size, (off_t)strlen(HEADER "\n0,a\n1,bb\n")); /* the file cut too */
  CU_ASSERT_EQUAL(rec_disk_verify(&k, 0, "0,a\n", 4), DOCK_OK);
  CU_ASSERT_EQUAL(rec_disk_verify(&k, 1, "1,bb\n", 5), DOCK_OK);
  rec_disk_free(&k);
}

static void test_disk_verify_row_k_differs(void)
{
  const char *d = folder("verify", "t.csv", HEADER "\n0,a\n1,bb\n", NULL);
  char path[1100];
  snprintf(path, sizeof path, "%s/t.csv", d);
  rec_disk k;
  dock_error err = {{0}};
  CU_ASSERT_EQUAL_FATAL(rec_disk_load(&k, path, HEADER, &err), DOCK_OK);
  CU_ASSERT_EQUAL(k.cut, 0);
  CU_ASSERT_EQUAL(rec_disk_verify(&k, 1, "1,bc\n", 5), DOCK_ERR_STATE);  /* same length, one byte */
  CU_ASSERT_EQUAL(rec_disk_verify(&k, 1, "1,b\n", 4), DOCK_ERR_STATE);   /* a prefix */
  CU_ASSERT_EQUAL(rec_disk_verify(&k, 1, "1,bb\nx", 6), DOCK_ERR_STATE); /* longer */
  CU_ASSERT_EQUAL(rec_disk_verify(&k, 0, "1,bb\n", 5), DOCK_ERR_STATE);  /* another row's */
  CU_ASSERT_EQUAL(rec_disk_verify(&k, 2, "2,c\n", 4), DOCK_ERR_STATE);   /* not on disk */
  CU_ASSERT_EQUAL(rec_disk_verify(&k, -1, "0,a\n", 4), DOCK_ERR_STATE);
  rec_disk_free(&k);
}

static void test_disk_other_header_left_as_it_is(void)
{
  const char *d = folder("header", "t.csv", "t,x2\n0,a\n1", NULL);
  char path[1100];
  snprintf(path, sizeof path, "%s/t.csv", d);
  rec_disk k;
  dock_error err = {{0}};
  CU_ASSERT_EQUAL(rec_disk_load(&k, path, HEADER, &err), DOCK_ERR_STATE);
  CU_ASSERT(strstr(err.msg, "its header differs") != NULL);
  struct stat st;
  stat(path, &st);
  CU_ASSERT_EQUAL(st.st_size, 10); /* not cut */
  rec_disk_free(&k);
  CU_ASSERT_EQUAL(rec_disk_load(&k, "/nonexistent/t.csv", HEADER, &err), DOCK_ERR_IO);
  rec_disk_free(&k);
  /* the header's prefix with a longer first line is another header */
  d = folder("header2", "t.csv", HEADER ",y\n", NULL);
  snprintf(path, sizeof path, "%s/t.csv", d);
  CU_ASSERT_EQUAL(rec_disk_load(&k, path, HEADER, &err), DOCK_ERR_STATE);
  rec_disk_free(&k);
}

static void test_resume_from(void)
{
  CU_ASSERT_EQUAL(rec_resume_from(100, 0), 0);
  CU_ASSERT_EQUAL(rec_resume_from(100, 40), 40); /* rows 0..39 on disk unverified */
  CU_ASSERT_EQUAL(rec_resume_from(100, 100), 100);
  CU_ASSERT_EQUAL(rec_resume_from(100, 130), 100); /* 100..129 missing: a gap */
}

static void test_end_first_reason_wins(void)
{
  rec_end e = {0};
  CU_ASSERT_FALSE(rec_end_complete(&e));
  rec_end_as(&e, "plant_lost", "after step %d", 7);
  rec_end_as(&e, "complete", "later");
  CU_ASSERT_STRING_EQUAL(e.how, "plant_lost");
  CU_ASSERT_STRING_EQUAL(e.detail, "after step 7");
  CU_ASSERT_FALSE(rec_end_complete(&e));
}

static void test_end_summary_extra(void)
{
  rec_end e = {0};
  rec_end_as(&e, "complete", "all in");
  cJSON *missing = cJSON_CreateObject();
  CU_ASSERT_PTR_NULL(rec_end_summary_extra(&e, true, missing)); /* dock-sim's summary, byte for byte */
  rec_end s = {0};
  rec_end_as(&s, "stopped_by_signal", "signal 15");
  cJSON_AddNumberToObject(missing, "x", 3);
  cJSON *x = rec_end_summary_extra(&s, false, missing);
  CU_ASSERT_PTR_NOT_NULL_FATAL(x);
  CU_ASSERT_STRING_EQUAL(cJSON_GetStringValue(cJSON_GetObjectItem(x, "run_end")), "stopped_by_signal");
  CU_ASSERT_STRING_EQUAL(cJSON_GetStringValue(cJSON_GetObjectItem(x, "run_end_detail")), "signal 15");
  CU_ASSERT(cJSON_IsFalse(cJSON_GetObjectItem(x, "verdict_final")));
  CU_ASSERT_EQUAL(cJSON_GetObjectItem(cJSON_GetObjectItem(x, "missing_samples"), "x")->valuedouble, 3);
  cJSON_Delete(x);
  cJSON_Delete(missing);
}

int main(int argc, char **argv)
{
  if (argc != 2) {
    fprintf(stderr, "usage: test_rec_policy WORK_DIR\n");
    return DOCK_EXIT_BAD_INPUT;
  }
  snprintf(work, sizeof work, "%s", argv[1]);
#define T(f) \
  {          \
#f, f    \
  }
  static const test_entry tests[] = {T(test_gaps_in_order_none),
                                     T(test_gaps_one_range_exact_edges),
                                     T(test_gaps_first_step_missing_from_0),
                                     T(test_gaps_no_first_expected),
                                     T(test_gaps_duplicates_and_hostile_steps_move_nothing),
                                     T(test_gaps_ranges_truncated_after_16),
                                     T(test_gaps_json_exactly_16_missing_ranges_not_truncated_if_none),
                                     T(test_prev_none),
                                     T(test_prev_killed_same_run_resumed),
                                     T(test_prev_other_run_refused),
                                     T(test_prev_stray_trajectory_replaced),
                                     T(test_prev_stopped_resumed_complete_not),
                                     T(test_disk_whole_rows_indexed_unfinished_line_cut),
                                     T(test_disk_verify_row_k_differs),
                                     T(test_disk_other_header_left_as_it_is),
                                     T(test_resume_from),
                                     T(test_end_first_reason_wins),
                                     T(test_end_summary_extra),
                                     {NULL, NULL}};
  return run_suite("rec_policy", tests);
}
