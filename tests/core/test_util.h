/* Helpers shared by the core tests: scenarios from NAME=VALUE lists, CUnit registration. */
#ifndef TEST_UTIL_H
#define TEST_UTIL_H

#include <CUnit/Basic.h>
#include <stdarg.h>
#include <stdio.h>

#include "dock_params.h"

/* Case F defaults plus the given NAME=VALUE overrides (NULL-terminated), finalized. */
static inline dock_params scenario_with(const char *first, ...)
{
  dock_params p;
  dock_error err = {{0}};
  dock_params_defaults(&p);
  va_list ap;
  va_start(ap, first);
  for (const char *a = first; a != NULL; a = va_arg(ap, const char *)) {
    if (dock_params_set_assignment(&p, a, &err) != DOCK_OK) {
      fprintf(stderr, "test scenario: %s\n", err.msg);
      CU_FAIL_FATAL("bad test scenario");
    }
  }
  va_end(ap);
  if (dock_params_finalize(&p, &err) != DOCK_OK) {
    fprintf(stderr, "test scenario: %s\n", err.msg);
    CU_FAIL_FATAL("scenario does not finalize");
  }
  return p;
}

typedef struct test_entry {
  const char *name;
  void (*fn)(void);
} test_entry;

/* Run one suite of tests; exit status 0 only when every assertion passed. */
static inline int run_suite(const char *suite_name, const test_entry *tests)
{
  if (CU_initialize_registry() != CUE_SUCCESS) return 1;
  CU_pSuite s = CU_add_suite(suite_name, NULL, NULL);
  for (const test_entry *t = tests; t->name != NULL; t++) CU_add_test(s, t->name, t->fn);
  CU_basic_set_mode(CU_BRM_VERBOSE);
  CU_basic_run_tests();
  unsigned failed = CU_get_number_of_failures() + CU_get_number_of_tests_failed();
  unsigned ran = CU_get_number_of_tests_run();
  CU_cleanup_registry();
  return (failed == 0 && ran > 0) ? 0 : 1;
}

#endif
