/* The latest ComponentHealth of each writer (dock_health_ledger.h): one test per rule. */
#include <CUnit/Basic.h>
#include <string.h>

#include "dock_health_ledger.h"
#include "dock_status.h"
#include "test_util.h" /* tests/core: run_suite */

static Docking_ComponentHealth health(Docking_ComponentId component, Docking_HealthState state, int64_t step)
{
  Docking_ComponentHealth h;
  memset(&h, 0, sizeof h);
  h.docking_id = 1;
  h.component = component;
  h.state = state;
  h.step = step;
  return h;
}

/* The real component's RUNNING stays whatever many others write naming it afterwards: the
 * reader's history (8 deep, one instance) lost it after eight. */
static void test_many_claimants_never_push_a_writer_out(void)
{
  dock_health_ledger l = {.e = NULL};
  Docking_ComponentHealth real = health(Docking_IMPEDANCE, Docking_RUNNING, 0);
  CU_ASSERT_EQUAL(dock_health_ledger_note(&l, 77, &real), DOCK_OK);
  for (uint64_t w = 1000; w < 1100; w++) {
    Docking_ComponentHealth claim = health(Docking_IMPEDANCE, Docking_WAITING, (int64_t)w);
    for (int k = 0; k < 20; k++) CU_ASSERT_EQUAL(dock_health_ledger_note(&l, w, &claim), DOCK_OK);
  }
  CU_ASSERT_EQUAL(l.n, 101);
  CU_ASSERT_EQUAL(l.e[0].writer, 77);
  CU_ASSERT_EQUAL(l.e[0].last.state, Docking_RUNNING);
  CU_ASSERT_FALSE(l.full);
  dock_health_ledger_fini(&l);
  CU_ASSERT_EQUAL(l.n, 0);
}

/* A writer's newer sample replaces its older one for that component; another component it names
 * is an entry of its own. */
static void test_newest_per_writer_and_component(void)
{
  dock_health_ledger l = {.e = NULL};
  Docking_ComponentHealth a = health(Docking_GNC, Docking_WAITING, 0), b = health(Docking_GNC, Docking_RUNNING, 5),
                          c = health(Docking_PLANT, Docking_FAILED, 6);
  dock_health_ledger_note(&l, 9, &a);
  dock_health_ledger_note(&l, 9, &b);
  CU_ASSERT_EQUAL(l.n, 1);
  CU_ASSERT_EQUAL(l.e[0].last.state, Docking_RUNNING);
  CU_ASSERT_EQUAL(l.e[0].last.step, 5);
  dock_health_ledger_note(&l, 9, &c);
  CU_ASSERT_EQUAL(l.n, 2);
  CU_ASSERT_EQUAL(l.e[1].last.component, Docking_PLANT);
  dock_health_ledger_fini(&l);
}

/* Fresh until judged; noted again, fresh again; the count follows. */
static void test_fresh_until_judged(void)
{
  dock_health_ledger l = {.e = NULL};
  Docking_ComponentHealth a = health(Docking_RECORDER, Docking_RUNNING, 0);
  dock_health_ledger_note(&l, 1, &a);
  dock_health_ledger_note(&l, 2, &a);
  dock_health_ledger_note(&l, 2, &a);
  CU_ASSERT_EQUAL(l.n_fresh, 2);
  dock_health_ledger_judged(&l, 0);
  dock_health_ledger_judged(&l, 0);
  dock_health_ledger_judged(&l, 7); /* out of range: nothing */
  CU_ASSERT_EQUAL(l.n_fresh, 1);
  CU_ASSERT_FALSE(l.e[0].fresh);
  CU_ASSERT_TRUE(l.e[1].fresh);
  dock_health_ledger_note(&l, 1, &a);
  CU_ASSERT_EQUAL(l.n_fresh, 2);
  dock_health_ledger_fini(&l);
}

/* Full (an allocation failed): the known writers are still noted, a new one is not. */
static void test_full_fails_closed_for_new_writers(void)
{
  dock_health_ledger l = {.e = NULL};
  Docking_ComponentHealth a = health(Docking_PLANT, Docking_WAITING, 0), b = health(Docking_PLANT, Docking_RUNNING, 1);
  dock_health_ledger_note(&l, 1, &a);
  l.full = true;
  l.cap = l.n; /* the next new entry must grow */
  CU_ASSERT_EQUAL(dock_health_ledger_note(&l, 1, &b), DOCK_OK);
  CU_ASSERT_EQUAL(l.e[0].last.state, Docking_RUNNING);
  CU_ASSERT_EQUAL(dock_health_ledger_note(&l, 2, &b), DOCK_ERR_IO);
  CU_ASSERT_EQUAL(l.n, 1);
  dock_health_ledger_fini(&l);
}

int main(void)
{
  static const test_entry tests[] = {
      {"many claimants never push a writer out", test_many_claimants_never_push_a_writer_out},
      {"newest per writer and component", test_newest_per_writer_and_component},
      {"fresh until judged", test_fresh_until_judged},
      {"full fails closed for new writers", test_full_fails_closed_for_new_writers},
      {NULL, NULL},
  };
  return run_suite("health ledger", tests);
}
