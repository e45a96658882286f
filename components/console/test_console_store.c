/* The console's ring store (console_store.h): a time range is inclusive at both ends, to the
 * nanosecond, which the HTTP API's millisecond bounds cannot express. */
#include <CUnit/Basic.h>
#include <string.h>

#include "console_store.h"
#include "docking.h"
#include "test_util.h" /* tests/core: run_suite */

static console_dict dict;
static console_store store;

static void count_row(void *ctx, int topic, int64_t index, int64_t src_ns, const void *sample)
{
  (void)topic, (void)index, (void)src_ns, (void)sample;
  (*(int64_t *)ctx)++;
}

static int64_t visited(int64_t from_ns, int64_t to_ns)
{
  int64_t n = 0;
  (void)console_store_range(&store, DOCK_T_LATCH_SENSOR, from_ns, to_ns, 100, count_row, &n);
  return n;
}

static void setup_rows(void)
{
  dock_error err = {{0}};
  CU_ASSERT_FATAL(console_dict_build(&dict, 1, &err) == DOCK_OK);
  CU_ASSERT_FATAL(console_store_init(&store, &dict, 1u << 20, NULL) == DOCK_OK);
  Docking_LatchSensor s;
  memset(&s, 0, sizeof s);
  for (int64_t k = 1; k <= 5; k++) {
    s.step = k;
    console_store_add(&store, DOCK_T_LATCH_SENSOR, k * 1000, &s); /* stamps 1000 .. 5000 ns */
  }
}

/* Both ends are in the range, to the nanosecond. */
static void test_range_is_inclusive_at_both_ends(void)
{
  setup_rows();
  CU_ASSERT_EQUAL(visited(1000, 5000), 5);
  CU_ASSERT_EQUAL(visited(2000, 4000), 3);
  CU_ASSERT_EQUAL(visited(2001, 3999), 1);
  CU_ASSERT_EQUAL(visited(3000, 3000), 1);
  CU_ASSERT_EQUAL(visited(5001, 9000), 0);
  int64_t n = 0; /* no row asked for: none visited, no division by zero */
  CU_ASSERT_EQUAL(console_store_range(&store, DOCK_T_LATCH_SENSOR, 0, 9000, 0, count_row, &n), 0);
  CU_ASSERT_EQUAL(n, 0);
  console_store_free(&store);
  console_dict_free(&dict);
}

int main(void)
{
  static const test_entry tests[] = {
      {"range inclusive at both ends", test_range_is_inclusive_at_both_ends},
      {NULL, NULL},
  };
  return run_suite("console store", tests);
}
