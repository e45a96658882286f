/* The executor's decisions (dock_exec_core.h): one test per rule and per edge of each bound. */
#include <CUnit/Basic.h>
#include <string.h>

#include "dock_exec_core.h"
#include "test_util.h" /* tests/core: run_suite */

#define MS 1000000LL /* [ns] */

#define T0 (5 * DOCK_FLOOD_WINDOW_NS) /* [ns] a monotonic clock far from zero */

static dock_flood_window fresh_window(void)
{
  dock_flood_window w;
  memset(&w, 0, sizeof w);
  /* the first judgement opens the window at its time (not at the clock's zero) */
  CU_ASSERT_EQUAL(dock_flood_judge(&w, 0, T0, 7, DOCK_FLOOD_PER_PERIOD, NULL), DOCK_FLOOD_NONE);
  CU_ASSERT_EQUAL(w.start_ns, T0);
  CU_ASSERT_EQUAL(w.start_clock, 7);
  return w;
}

/* Samples before the first judgement fall in the first window, which opens then. */
static void test_flood_first_window_opens_at_the_first_judgement(void)
{
  dock_flood_window w;
  memset(&w, 0, sizeof w);
  CU_ASSERT_EQUAL(dock_flood_judge(&w, 300, T0, 0, 0, NULL), DOCK_FLOOD_BEGINS);
  CU_ASSERT_EQUAL(w.start_ns, T0);
  CU_ASSERT_EQUAL(w.samples, 300);
}

/* The bound counts control periods since the window's start, never fewer than one. */
static void test_flood_allowed_counts_periods(void)
{
  dock_flood_window w = {.start_clock = 10};
  CU_ASSERT_EQUAL(dock_flood_allowed(&w, 10, 4), 4 + DOCK_FLOOD_SLACK);
  CU_ASSERT_EQUAL(dock_flood_allowed(&w, 19, 4), 40 + DOCK_FLOOD_SLACK);
  CU_ASSERT_EQUAL(dock_flood_allowed(&w, 5, 4), 4 + DOCK_FLOOD_SLACK); /* a clock that went back */
  CU_ASSERT_EQUAL(dock_flood_allowed(&w, 1000, 0), DOCK_FLOOD_SLACK); /* another docking: no share */
}

/* Exactly the bound is no flood; one more begins one, once. */
static void test_flood_begins_once_over_the_bound(void)
{
  dock_flood_window w = fresh_window();
  int64_t allowed = 0, t = T0 + 1 * MS;
  CU_ASSERT_EQUAL(dock_flood_judge(&w, 4 + DOCK_FLOOD_SLACK, t, 7, 4, &allowed), DOCK_FLOOD_NONE);
  CU_ASSERT_EQUAL(allowed, 4 + DOCK_FLOOD_SLACK);
  CU_ASSERT_EQUAL(dock_flood_judge(&w, 1, t, 7, 4, NULL), DOCK_FLOOD_BEGINS);
  CU_ASSERT_TRUE(w.flooding);
  CU_ASSERT_EQUAL(dock_flood_judge(&w, 500, t + MS, 7, 4, NULL), DOCK_FLOOD_NONE); /* still the same episode */
}

/* A flood ends with the first whole window within the bound, not before. */
static void test_flood_ends_after_a_quiet_window(void)
{
  dock_flood_window w = fresh_window();
  int64_t t0 = w.start_ns;
  CU_ASSERT_EQUAL(dock_flood_judge(&w, 200, t0 + MS, 0, 4, NULL), DOCK_FLOOD_BEGINS);
  /* the window that saw the flood closes over the bound: no end */
  CU_ASSERT_EQUAL(dock_flood_judge(&w, 0, t0 + DOCK_FLOOD_WINDOW_NS, 0, 4, NULL), DOCK_FLOOD_NONE);
  CU_ASSERT_TRUE(w.flooding);
  CU_ASSERT_EQUAL(w.samples, 0);
  /* before the next window is whole: still flooding */
  CU_ASSERT_EQUAL(dock_flood_judge(&w, 3, t0 + DOCK_FLOOD_WINDOW_NS + 50 * MS, 1, 4, NULL), DOCK_FLOOD_NONE);
  CU_ASSERT_EQUAL(dock_flood_judge(&w, 0, t0 + 2 * DOCK_FLOOD_WINDOW_NS, 2, 4, NULL), DOCK_FLOOD_ENDS);
  CU_ASSERT_FALSE(w.flooding);
}

/* Lockstep runs far faster than real time: a thousand periods in one window bring no flood. */
static void test_flood_fast_lockstep_is_no_flood(void)
{
  dock_flood_window w = fresh_window();
  int64_t t0 = w.start_ns;
  for (int k = 0; k < 1000; k++)
    CU_ASSERT_EQUAL(dock_flood_judge(&w, 2, t0 + k * 10000, k, 4, NULL), DOCK_FLOOD_NONE);
  CU_ASSERT_FALSE(w.flooding);
}

/* Another docking's samples: the slack, then a flood, however many periods passed. */
static void test_flood_foreign_has_only_the_slack(void)
{
  dock_flood_window w = fresh_window();
  int64_t t0 = w.start_ns;
  CU_ASSERT_EQUAL(dock_flood_judge(&w, DOCK_FLOOD_SLACK, t0 + MS, 500, 0, NULL), DOCK_FLOOD_NONE);
  CU_ASSERT_EQUAL(dock_flood_judge(&w, 1, t0 + 2 * MS, 900, 0, NULL), DOCK_FLOOD_BEGINS);
}

int main(void)
{
  static const test_entry tests[] = {
      {"flood bound counts periods", test_flood_allowed_counts_periods},
      {"first window opens at the first judgement", test_flood_first_window_opens_at_the_first_judgement},
      {"flood begins once over the bound", test_flood_begins_once_over_the_bound},
      {"flood ends after a quiet window", test_flood_ends_after_a_quiet_window},
      {"fast lockstep is no flood", test_flood_fast_lockstep_is_no_flood},
      {"another docking has only the slack", test_flood_foreign_has_only_the_slack},
      {NULL, NULL},
  };
  return run_suite("executor core", tests);
}
