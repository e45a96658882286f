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
  CU_ASSERT_EQUAL(dock_flood_allowed(&w, 1000, 0), DOCK_FLOOD_SLACK);  /* another docking: no share */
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
  for (int k = 0; k < 1000; k++) CU_ASSERT_EQUAL(dock_flood_judge(&w, 2, t0 + k * 10000, k, 4, NULL), DOCK_FLOOD_NONE);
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

/* ---- One writer ---- */

static dock_participant_id pp(unsigned char b)
{
  dock_participant_id id = {{0}};
  id.v[15] = b;
  return id;
}

/* No writer is obeyed before a participant is proven in the role, however early it speaks. */
static void test_pin_unbound_obeys_no_writer(void)
{
  dock_pin p = {0};
  const dock_participant_id a = pp(1);
  CU_ASSERT_EQUAL(dock_pin_judge(&p, 11, &a), DOCK_PIN_UNBOUND);
  CU_ASSERT_EQUAL(dock_pin_offer(&p, &a, true), DOCK_BIND_FIRST);
  CU_ASSERT_EQUAL(dock_pin_judge(&p, 11, &a), DOCK_PIN_OBEY_NEW);
  CU_ASSERT_EQUAL(dock_pin_judge(&p, 11, &a), DOCK_PIN_OBEY);
  dock_pin_fini(&p);
}

/* A writer of another participant is refused whether it spoke first or later; the bound
 * participant's new writer (its proxy rebuilt after a forged dispose) is obeyed. */
static void test_pin_only_the_bound_participant_is_obeyed(void)
{
  dock_pin p = {0};
  const dock_participant_id a = pp(1), b = pp(2);
  (void)dock_pin_offer(&p, &a, true);
  CU_ASSERT_EQUAL(dock_pin_judge(&p, 22, &b), DOCK_PIN_REFUSE_NEW); /* a pre-start writer */
  CU_ASSERT_EQUAL(dock_pin_judge(&p, 11, &a), DOCK_PIN_OBEY_NEW);
  CU_ASSERT_EQUAL(dock_pin_judge(&p, 22, &b), DOCK_PIN_REFUSE);
  dock_participant_id got;
  CU_ASSERT_TRUE(dock_pin_lookup(&p, 22, &got) && memcmp(&got, &b, sizeof b) == 0);
  CU_ASSERT_EQUAL(dock_pin_judge(&p, 33, &a), DOCK_PIN_OBEY_NEW); /* the same participant, rediscovered */
  dock_pin_fini(&p);
}

/* Another participant proving itself while the bound one holds the role is refused; once the
 * bound one left the role, a successor (a restart) is bound, and its writer obeyed. */
static void test_pin_successor_only_after_the_bound_left(void)
{
  dock_pin p = {0};
  const dock_participant_id a = pp(1), c = pp(3);
  (void)dock_pin_offer(&p, &a, true);
  CU_ASSERT_EQUAL(dock_pin_offer(&p, &a, true), DOCK_BIND_SAME);
  CU_ASSERT_EQUAL(dock_pin_offer(&p, &c, true), DOCK_BIND_CONFLICT);
  CU_ASSERT_EQUAL(dock_pin_judge(&p, 44, &c), DOCK_PIN_REFUSE_NEW);
  CU_ASSERT_EQUAL(dock_pin_offer(&p, &c, false), DOCK_BIND_SUCCESSOR);
  CU_ASSERT_EQUAL(dock_pin_judge(&p, 44, &c), DOCK_PIN_OBEY);
  CU_ASSERT_EQUAL(dock_pin_judge(&p, 11, &a), DOCK_PIN_REFUSE_NEW);
  dock_pin_fini(&p);
}

/* A lapse writes off every other participant in the role then: none of them is ever bound;
 * one that comes later may be (a restart); the bound one coming back ends the lapse. */
static void test_pin_lapse_writes_off_the_others(void)
{
  dock_pin p = {0};
  const dock_participant_id a = pp(1), b = pp(2), c = pp(3), d = pp(4);
  (void)dock_pin_offer(&p, &a, true);
  (void)dock_pin_judge(&p, 11, &a);
  const dock_participant_id in_role[] = {a, b};
  dock_pin_lapsed(&p, in_role, 2);
  CU_ASSERT_EQUAL(p.obeyed, 0);
  CU_ASSERT_EQUAL(dock_pin_offer(&p, &b, true), DOCK_BIND_WRITTEN_OFF);
  CU_ASSERT_EQUAL(dock_pin_judge(&p, 11, &a), DOCK_PIN_OBEY); /* back: the lapse is over */
  CU_ASSERT_EQUAL(dock_pin_offer(&p, &c, true), DOCK_BIND_CONFLICT);
  dock_pin_lapsed(&p, in_role, 1);
  CU_ASSERT_EQUAL(dock_pin_offer(&p, &d, true), DOCK_BIND_SUCCESSOR);
  dock_pin_fini(&p);
}

/* The memory of writers has no bound: 1000 hostile writers, each refused, none obeyed after a
 * lapse (a ring of 8 forgot the ninth). */
static void test_pin_memory_is_unbounded(void)
{
  dock_pin p = {0};
  const dock_participant_id a = pp(1), h = pp(9);
  (void)dock_pin_offer(&p, &a, true);
  for (dock_writer_id w = 100; w < 1100; w++) CU_ASSERT_EQUAL(dock_pin_judge(&p, w, &h), DOCK_PIN_REFUSE_NEW);
  const dock_participant_id in_role[] = {a, h};
  dock_pin_lapsed(&p, in_role, 2);
  for (dock_writer_id w = 100; w < 1100; w++) CU_ASSERT_EQUAL(dock_pin_judge(&p, w, &h), DOCK_PIN_REFUSE);
  CU_ASSERT_EQUAL(dock_pin_offer(&p, &h, false), DOCK_BIND_WRITTEN_OFF);
  CU_ASSERT_EQUAL(p.n_seen, 1000);
  /* and of participants written off: 12 beside the bound one at a lapse, none ever bound */
  dock_participant_id many[13];
  many[0] = a;
  for (int i = 1; i < 13; i++) many[i] = pp((unsigned char)(20 + i));
  dock_pin_lapsed(&p, many, 13);
  for (int i = 1; i < 13; i++) CU_ASSERT_EQUAL(dock_pin_offer(&p, &many[i], false), DOCK_BIND_WRITTEN_OFF);
  dock_pin_fini(&p);
}

/* ---- The pacer ---- */

#define S 1000000000LL /* [ns] */

static void test_pacer_silent_after_its_timeouts(void)
{
  dock_pacer_watch w = {.last_ns = 0};
  /* before the first sample: the start-up timeout (30 s) */
  CU_ASSERT_EQUAL(dock_pacer_judge(&w, false, 29 * S, 30, 10, 3 * S), DOCK_PACER_OK);
  CU_ASSERT_EQUAL(dock_pacer_judge(&w, false, 31 * S, 30, 10, 3 * S), DOCK_PACER_SILENT);
  /* after it: the step timeout (10 s) */
  w = (dock_pacer_watch){.started = true, .last_ns = 100 * S};
  CU_ASSERT_EQUAL(dock_pacer_judge(&w, false, 109 * S, 30, 10, 3 * S), DOCK_PACER_OK);
  CU_ASSERT_EQUAL(dock_pacer_judge(&w, false, 111 * S, 30, 10, 3 * S), DOCK_PACER_SILENT);
}

/* A writer that vanishes has the rejoin time to come back; silence meanwhile is its absence. */
static void test_pacer_vanished_back_or_left(void)
{
  dock_pacer_watch w = {.started = true, .last_ns = 0};
  CU_ASSERT_EQUAL(dock_pacer_judge(&w, true, 1 * S, 30, 10, 3 * S), DOCK_PACER_VANISHED);
  CU_ASSERT_EQUAL(dock_pacer_judge(&w, true, 3 * S, 30, 10, 3 * S), DOCK_PACER_OK);
  CU_ASSERT_EQUAL(dock_pacer_judge(&w, false, 3 * S + 1, 30, 10, 3 * S), DOCK_PACER_BACK);
  CU_ASSERT_EQUAL(w.gone_ns, 0);
  CU_ASSERT_EQUAL(dock_pacer_judge(&w, true, 5 * S, 30, 10, 3 * S), DOCK_PACER_VANISHED);
  CU_ASSERT_EQUAL(dock_pacer_judge(&w, true, 8 * S + 1, 30, 10, 3 * S), DOCK_PACER_LEFT);
  /* away longer than the step timeout yet not silent: its absence is judged, not its silence */
  dock_pacer_watch a = {.started = true, .last_ns = 0, .gone_ns = 1};
  CU_ASSERT_EQUAL(dock_pacer_judge(&a, true, 2 * S, 30, 1, 3 * S), DOCK_PACER_OK);
}

/* Before the first sample and after the end, a writer that is not there is no loss. */
static void test_pacer_gone_ignored_before_start_and_after_end(void)
{
  dock_pacer_watch w = {.last_ns = 0};
  CU_ASSERT_EQUAL(dock_pacer_judge(&w, true, 1 * S, 30, 10, 3 * S), DOCK_PACER_OK);
  w = (dock_pacer_watch){.started = true, .ended = true, .last_ns = 0};
  CU_ASSERT_EQUAL(dock_pacer_judge(&w, true, 5 * S, 30, 10, 3 * S), DOCK_PACER_OK);
}

/* ---- Holding the pacer ---- */

static void test_hold_begins_goes_on_releases_gives_up(void)
{
  int64_t since = 0;
  CU_ASSERT_EQUAL(dock_hold_judge(&since, true, 1 * S, 3 * S), DOCK_HOLD_ANSWER);
  CU_ASSERT_EQUAL(dock_hold_judge(&since, false, 2 * S, 3 * S), DOCK_HOLD_BEGINS);
  CU_ASSERT_EQUAL(since, 2 * S);
  CU_ASSERT_EQUAL(dock_hold_judge(&since, false, 5 * S, 3 * S), DOCK_HOLD_GOES_ON);
  CU_ASSERT_EQUAL(dock_hold_judge(&since, true, 5 * S + 1, 3 * S), DOCK_HOLD_RELEASED);
  CU_ASSERT_EQUAL(since, 0);
  CU_ASSERT_EQUAL(dock_hold_judge(&since, false, 6 * S, 3 * S), DOCK_HOLD_BEGINS);
  CU_ASSERT_EQUAL(dock_hold_judge(&since, false, 9 * S + 1, 3 * S), DOCK_HOLD_GIVES_UP);
}

/* ---- History allowance ---- */

/* A writer matched at step 100 may bring 102 samples of history within the grace, no more. */
static void test_history_of_a_new_writer_is_spared(void)
{
  dock_history_allowance a = {.writers_matched = 1};
  CU_ASSERT_EQUAL(dock_history_spare(&a, 1, 100, 1 * S, 5), 0); /* no new writer */
  CU_ASSERT_EQUAL(dock_history_spare(&a, 2, 100, 2 * S, 60), 60);
  CU_ASSERT_EQUAL(dock_history_spare(&a, 2, 101, 2 * S, 60), 42);
  CU_ASSERT_EQUAL(dock_history_spare(&a, 2, 102, 2 * S, 10), 0);
}

static void test_history_allowance_ends_after_the_grace(void)
{
  dock_history_allowance a = {.writers_matched = 0};
  CU_ASSERT_EQUAL(dock_history_spare(&a, 1, 10, 1 * S, 3), 3);
  CU_ASSERT_EQUAL(dock_history_spare(&a, 1, 10, 1 * S + DOCK_HISTORY_GRACE_NS + 1, 3), 0);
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
      {"no writer obeyed before a participant is proven", test_pin_unbound_obeys_no_writer},
      {"only the bound participant's writers obeyed", test_pin_only_the_bound_participant_is_obeyed},
      {"a successor bound only after the bound one left", test_pin_successor_only_after_the_bound_left},
      {"a lapse writes off the others in the role", test_pin_lapse_writes_off_the_others},
      {"writer memory is unbounded", test_pin_memory_is_unbounded},
      {"pacer silent after its timeouts", test_pacer_silent_after_its_timeouts},
      {"pacer vanished, back or left", test_pacer_vanished_back_or_left},
      {"pacer gone ignored before start, after end", test_pacer_gone_ignored_before_start_and_after_end},
      {"hold begins, goes on, releases, gives up", test_hold_begins_goes_on_releases_gives_up},
      {"new writer's history spared", test_history_of_a_new_writer_is_spared},
      {"history allowance ends after the grace", test_history_allowance_ends_after_the_grace},
      {NULL, NULL},
  };
  return run_suite("executor core", tests);
}
