/* The command guard: one test per rule and per edge of each bound. */
#include <CUnit/Basic.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "command_guard.h"
#include "test_util.h" /* tests/core: run_suite */

#define PERIOD_NS 1000000 /* [ns] 1 ms */
#define MAX_AGE 5         /* [periods] */
#define LIMIT 100.0       /* [N] */
#define BOUND_NS ((int64_t)(MAX_AGE + 1) * PERIOD_NS)

static command_guard_config cfg_with(bool resume)
{
  return (command_guard_config){.max_age_periods = MAX_AGE, .period_ns = PERIOD_NS, .limit = LIMIT, .resume_after_loss = resume};
}

static void make(command_guard *g, bool resume)
{
  command_guard_config c = cfg_with(resume);
  dock_error err = {{0}};
  CU_ASSERT_FATAL(command_guard_init(g, &c, &err) == DOCK_OK);
}

/* Sensor samples 0..k_last, published at k * PERIOD_NS. */
static void sense_up_to(command_guard *g, int64_t k_last)
{
  for (int64_t k = g->k_sensed + 1; k <= k_last; k++) command_guard_sensed(g, k, k * PERIOD_NS);
}

static command_guard_output sel(command_guard *g, int64_t k, int64_t now_ns)
{
  command_guard_output o;
  memset(&o, 0x5a, sizeof o); /* every field must be written */
  command_guard_select(g, k, now_ns, &o);
  return o;
}

static void assert_zero(const command_guard_output *o)
{
  CU_ASSERT_EQUAL(o->source, COMMAND_GUARD_ZERO);
  CU_ASSERT_EQUAL(o->applied, 0.0);
  CU_ASSERT_EQUAL(o->issued, 0.0);
}

static void expect_bad_config(command_guard_config c, const char *field)
{
  command_guard g;
  memset(&g, 0x77, sizeof g);
  unsigned char before[sizeof g];
  memcpy(before, &g, sizeof g);
  dock_error err = {{0}};
  CU_ASSERT_EQUAL(command_guard_init(&g, &c, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT(strstr(err.msg, field) != NULL);
  CU_ASSERT(memcmp(before, &g, sizeof g) == 0); /* a refused config leaves the guard untouched */
}

/* ---- init ---- */

static void test_init_starts_empty(void)
{
  command_guard g;
  make(&g, true);
  CU_ASSERT_FALSE(command_guard_safe(&g));
  CU_ASSERT_FALSE(command_guard_answered(&g, 0));
  CU_ASSERT_EQUAL(g.bound_ns, BOUND_NS);
  command_guard_output o = sel(&g, 0, 0);
  assert_zero(&o);
  CU_ASSERT_EQUAL(o.age_periods, -1);
  CU_ASSERT_EQUAL(o.age_ns, 0);
  const command_guard_counts *c = command_guard_counts_of(&g);
  CU_ASSERT_EQUAL(c->periods_zero, 1);
  CU_ASSERT_EQUAL(c->accepted + c->periods_fresh + c->periods_held + c->max_age_applied_ns, 0);
}

static void test_init_refuses_null(void)
{
  command_guard g;
  command_guard_config c = cfg_with(true);
  dock_error err = {{0}};
  CU_ASSERT_EQUAL(command_guard_init(&g, NULL, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_EQUAL(command_guard_init(NULL, &c, &err), DOCK_ERR_BAD_PARAM);
  CU_ASSERT_EQUAL(command_guard_init(NULL, &c, NULL), DOCK_ERR_BAD_PARAM); /* err is optional */
}

static void test_init_max_age_edges(void)
{
  command_guard g;
  dock_error err = {{0}};
  command_guard_config c = cfg_with(true);
  c.max_age_periods = 0;
  CU_ASSERT_EQUAL(command_guard_init(&g, &c, &err), DOCK_OK);
  c.max_age_periods = COMMAND_GUARD_RING - 2;
  CU_ASSERT_EQUAL(command_guard_init(&g, &c, &err), DOCK_OK);
  c.max_age_periods = COMMAND_GUARD_RING - 1;
  expect_bad_config(c, "max_age_periods");
  c.max_age_periods = -1;
  expect_bad_config(c, "max_age_periods");
}

static void test_init_period_edges(void)
{
  command_guard g;
  dock_error err = {{0}};
  command_guard_config c = cfg_with(true);
  c.period_ns = 1;
  CU_ASSERT_EQUAL(command_guard_init(&g, &c, &err), DOCK_OK);
  c.period_ns = INT64_MAX / (MAX_AGE + 1); /* the largest whose wall bound fits in int64 */
  CU_ASSERT_EQUAL(command_guard_init(&g, &c, &err), DOCK_OK);
  CU_ASSERT_EQUAL(g.bound_ns, (MAX_AGE + 1) * (INT64_MAX / (MAX_AGE + 1)));
  c.period_ns = INT64_MAX / (MAX_AGE + 1) + 1;
  expect_bad_config(c, "period_ns");
  c.period_ns = 0;
  expect_bad_config(c, "period_ns");
  c.period_ns = -PERIOD_NS;
  expect_bad_config(c, "period_ns");
}

static void test_init_limit_edges(void)
{
  command_guard g;
  dock_error err = {{0}};
  command_guard_config c = cfg_with(true);
  c.limit = nextafter(0.0, 1.0);
  CU_ASSERT_EQUAL(command_guard_init(&g, &c, &err), DOCK_OK);
  c.limit = DBL_MAX;
  CU_ASSERT_EQUAL(command_guard_init(&g, &c, &err), DOCK_OK);
  const double bad[] = {0.0, -0.0, -1.0, INFINITY, -INFINITY, NAN};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    c.limit = bad[i];
    expect_bad_config(c, "limit");
  }
}

/* ---- offer: steps ---- */

static void test_step_equal_k_now_accepted(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 7);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 7, 7, 1.0, 2.0), COMMAND_GUARD_ACCEPTED);
  CU_ASSERT(command_guard_answered(&g, 7));
  CU_ASSERT_EQUAL(command_guard_counts_of(&g)->accepted, 1);
}

static void test_step_k_now_plus_1_refused_future(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 7);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 7, 8, 1.0, 2.0), COMMAND_GUARD_REFUSED_FUTURE);
  CU_ASSERT_FALSE(command_guard_answered(&g, 8));
  CU_ASSERT_FALSE(command_guard_answered(&g, 7));
  CU_ASSERT_FALSE(g.have_held);
  CU_ASSERT_EQUAL(command_guard_counts_of(&g)->refused_future, 1);
  /* the sample is published later: the same command is then accepted */
  sense_up_to(&g, 8);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 8, 8, 1.0, 2.0), COMMAND_GUARD_ACCEPTED);
}

/* Steps from the network: hostile values are refused and the ring is never touched. */
static void test_hostile_steps_refused_ring_untouched(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 100);
  CU_ASSERT_FATAL(command_guard_offer(&g, 100, 99, 3.0, 3.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_pub ring[COMMAND_GUARD_RING];
  memcpy(ring, g.ring, sizeof ring);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 100, INT64_MAX, 1.0, 1.0), COMMAND_GUARD_REFUSED_FUTURE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 100, 100 + 1000000000LL, 1.0, 1.0), COMMAND_GUARD_REFUSED_FUTURE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 100, INT64_MIN, 1.0, 1.0), COMMAND_GUARD_REFUSED_STALE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 100, -1, 1.0, 1.0), COMMAND_GUARD_REFUSED_STALE);
  CU_ASSERT(memcmp(ring, g.ring, sizeof ring) == 0);
  CU_ASSERT_FALSE(command_guard_answered(&g, 100));
  command_guard_output o = sel(&g, 100, 100 * PERIOD_NS);
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_HELD);
  CU_ASSERT_EQUAL(o.applied, 3.0);
  const command_guard_counts *c = command_guard_counts_of(&g);
  CU_ASSERT_EQUAL(c->refused_future, 2);
  CU_ASSERT_EQUAL(c->refused_stale, 2);
}

/* Extreme k_now from a confused caller: no overflow, no acceptance of a negative step. */
static void test_extreme_k_now(void)
{
  command_guard g;
  make(&g, true);
  CU_ASSERT_EQUAL(command_guard_offer(&g, INT64_MIN, 0, 1.0, 1.0), COMMAND_GUARD_REFUSED_FUTURE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, INT64_MIN, INT64_MIN, 1.0, 1.0), COMMAND_GUARD_REFUSED_STALE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, INT64_MAX, 0, 1.0, 1.0), COMMAND_GUARD_REFUSED_STALE); /* out of the ring */
  CU_ASSERT_EQUAL(command_guard_offer(&g, INT64_MAX, INT64_MAX, 1.0, 1.0), COMMAND_GUARD_ACCEPTED);
  /* never sensed: its publication time is unknown, so it is never applied */
  command_guard_output o = sel(&g, INT64_MAX, INT64_MAX);
  assert_zero(&o);
  CU_ASSERT_EQUAL(o.age_periods, 0);
  CU_ASSERT_EQUAL(o.age_ns, 0);
}

static void test_step_older_than_answered_refused_stale(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 10);
  CU_ASSERT_FATAL(command_guard_offer(&g, 10, 9, 5.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 10, 8, 6.0, 6.0), COMMAND_GUARD_REFUSED_STALE);
  CU_ASSERT_EQUAL(g.held_step, 9);
  CU_ASSERT_EQUAL(g.held_applied, 5.0);
}

static void test_step_equal_answered_refused_duplicate(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 10);
  CU_ASSERT_FATAL(command_guard_offer(&g, 10, 9, 5.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 10, 9, 6.0, 6.0), COMMAND_GUARD_REFUSED_DUPLICATE);
  CU_ASSERT_EQUAL(g.held_applied, 5.0);
  /* a step refused for its value was answered too */
  CU_ASSERT_FATAL(command_guard_offer(&g, 10, 10, NAN, 0.0) == COMMAND_GUARD_REFUSED_VALUE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 10, 10, 6.0, 6.0), COMMAND_GUARD_REFUSED_DUPLICATE);
  CU_ASSERT_EQUAL(command_guard_counts_of(&g)->refused_duplicate, 2);
}

/* Out of the ring window: k_now - RING refused, k_now - RING + 1 accepted. */
static void test_step_ring_window_edges(void)
{
  const int64_t k_now = 200;
  command_guard g;
  make(&g, true);
  sense_up_to(&g, k_now);
  CU_ASSERT_EQUAL(command_guard_offer(&g, k_now, k_now - COMMAND_GUARD_RING, 1.0, 1.0), COMMAND_GUARD_REFUSED_STALE);
  CU_ASSERT_FALSE(command_guard_answered(&g, k_now - COMMAND_GUARD_RING));
  CU_ASSERT_EQUAL(command_guard_offer(&g, k_now, k_now - COMMAND_GUARD_RING + 1, 1.0, 1.0), COMMAND_GUARD_ACCEPTED);
}

/* The order of the checks decides the verdict when several apply. */
static void test_refusal_order(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 5);
  CU_ASSERT_FATAL(command_guard_offer(&g, 5, 3, 1.0, 1.0) == COMMAND_GUARD_ACCEPTED);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 5, 2, NAN, NAN), COMMAND_GUARD_REFUSED_STALE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 5, 3, NAN, NAN), COMMAND_GUARD_REFUSED_DUPLICATE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 5, 6, NAN, NAN), COMMAND_GUARD_REFUSED_FUTURE);
  command_guard_writer_lost(&g);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 5, 2, NAN, NAN), COMMAND_GUARD_REFUSED_SAFE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 5, 4, 1.0, 1.0), COMMAND_GUARD_REFUSED_SAFE);
  CU_ASSERT_FALSE(command_guard_answered(&g, 4));
  CU_ASSERT_EQUAL(command_guard_counts_of(&g)->refused_safe, 2);
}

/* ---- offer: values ---- */

static void test_limit_exactly_accepted(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 2);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 2, 0, LIMIT, -LIMIT), COMMAND_GUARD_ACCEPTED);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 2, 1, -LIMIT, LIMIT), COMMAND_GUARD_ACCEPTED);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 2, 2, -0.0, 0.0), COMMAND_GUARD_ACCEPTED);
}

static void test_just_beyond_limit_refused(void)
{
  const double above = nextafter(LIMIT, INFINITY);
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 4);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 4, 1, above, 0.0), COMMAND_GUARD_REFUSED_VALUE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 4, 2, 0.0, above), COMMAND_GUARD_REFUSED_VALUE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 4, 3, -above, 0.0), COMMAND_GUARD_REFUSED_VALUE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 4, 4, 0.0, -above), COMMAND_GUARD_REFUSED_VALUE);
  CU_ASSERT_FALSE(g.have_held);
  CU_ASSERT_EQUAL(command_guard_counts_of(&g)->refused_value, 4);
}

static void test_non_finite_refused(void)
{
  const double bad[] = {NAN, -NAN, INFINITY, -INFINITY};
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 10);
  int64_t step = 0;
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    CU_ASSERT_EQUAL(command_guard_offer(&g, 10, step++, bad[i], 1.0), COMMAND_GUARD_REFUSED_VALUE);
    CU_ASSERT_EQUAL(command_guard_offer(&g, 10, step++, 1.0, bad[i]), COMMAND_GUARD_REFUSED_VALUE);
  }
  CU_ASSERT_FALSE(g.have_held);
}

/* A VALUE refusal answers its step; the period holds the last valid command. */
static void test_value_refusal_answers_and_holds_last_valid(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 3);
  CU_ASSERT_FATAL(command_guard_offer(&g, 3, 3, 10.0, 11.0) == COMMAND_GUARD_ACCEPTED);
  sense_up_to(&g, 4);
  CU_ASSERT_FALSE(command_guard_answered(&g, 4));
  CU_ASSERT_EQUAL(command_guard_offer(&g, 4, 4, 1e9, 1e9), COMMAND_GUARD_REFUSED_VALUE);
  CU_ASSERT(command_guard_answered(&g, 4));
  command_guard_output o = sel(&g, 4, 4 * PERIOD_NS);
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_HELD);
  CU_ASSERT_EQUAL(o.applied, 10.0);
  CU_ASSERT_EQUAL(o.issued, 11.0);
  CU_ASSERT_EQUAL(o.age_periods, 1);
}

static void test_accepted_replaces_held(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 2);
  CU_ASSERT_FATAL(command_guard_offer(&g, 2, 1, 10.0, 11.0) == COMMAND_GUARD_ACCEPTED);
  CU_ASSERT_FATAL(command_guard_offer(&g, 2, 2, 20.0, 21.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, 2, 2 * PERIOD_NS);
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_FRESH);
  CU_ASSERT_EQUAL(o.applied, 20.0);
  CU_ASSERT_EQUAL(o.issued, 21.0);
}

/* What the plant reads of the held command (its log, its rows' cmd_step): the newest accepted one,
 * its applied value (not the issued one), kept through a VALUE refusal, none after a loss in real time. */
static void test_held_is_the_newest_accepted(void)
{
  command_guard g;
  make(&g, true);
  int64_t step = 99;
  double applied = 99.0;
  CU_ASSERT_FALSE(command_guard_held(&g, &step, &applied));
  CU_ASSERT_EQUAL(step, -1);
  CU_ASSERT_EQUAL(applied, 0.0);
  sense_up_to(&g, 3);
  CU_ASSERT_FATAL(command_guard_offer(&g, 3, 2, 10.0, 11.0) == COMMAND_GUARD_ACCEPTED);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 3, 3, 1e9, 1e9), COMMAND_GUARD_REFUSED_VALUE);
  CU_ASSERT(command_guard_held(&g, &step, &applied));
  CU_ASSERT_EQUAL(step, 2);
  CU_ASSERT_EQUAL(applied, 10.0);
  CU_ASSERT(command_guard_held(&g, NULL, NULL));
  command_guard_writer_lost(&g);
  command_guard_writer_alive(&g);
  CU_ASSERT_FALSE(command_guard_held(&g, &step, NULL));
  CU_ASSERT_EQUAL(step, -1);
}

/* Rule 5: refusals between two periods change nothing applied. */
static void test_refusals_change_nothing_applied(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 6);
  CU_ASSERT_FATAL(command_guard_offer(&g, 6, 5, 7.0, 8.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output a = sel(&g, 6, 6 * PERIOD_NS);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 6, 4, 1.0, 1.0), COMMAND_GUARD_REFUSED_STALE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 6, 5, 1.0, 1.0), COMMAND_GUARD_REFUSED_DUPLICATE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 6, 7, 1.0, 1.0), COMMAND_GUARD_REFUSED_FUTURE);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 6, 6, INFINITY, 1.0), COMMAND_GUARD_REFUSED_VALUE);
  command_guard_output b = sel(&g, 6, 6 * PERIOD_NS);
  CU_ASSERT_EQUAL(a.applied, b.applied);
  CU_ASSERT_EQUAL(a.issued, b.issued);
  CU_ASSERT_EQUAL(a.source, b.source);
  CU_ASSERT_EQUAL(a.age_periods, b.age_periods);
  CU_ASSERT_EQUAL(a.age_ns, b.age_ns);
}

/* ---- answered ---- */

static void test_answered_means_step_or_later(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 5);
  CU_ASSERT_FALSE(command_guard_answered(&g, -1));
  CU_ASSERT_FALSE(command_guard_answered(&g, 0));
  CU_ASSERT_FATAL(command_guard_offer(&g, 5, 3, 1.0, 1.0) == COMMAND_GUARD_ACCEPTED);
  CU_ASSERT(command_guard_answered(&g, 2)); /* superseded: step 2 can no longer be accepted */
  CU_ASSERT(command_guard_answered(&g, 3));
  CU_ASSERT_FALSE(command_guard_answered(&g, 4));
  CU_ASSERT_FALSE(command_guard_answered(&g, INT64_MAX));
}

/* ---- select: bounds ---- */

static void test_age_exactly_max_age_applied(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, MAX_AGE);
  CU_ASSERT_FATAL(command_guard_offer(&g, 0, 0, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, MAX_AGE, 0); /* wall age 0: only the period bound counts */
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_HELD);
  CU_ASSERT_EQUAL(o.applied, 4.0);
  CU_ASSERT_EQUAL(o.age_periods, MAX_AGE);
}

static void test_age_max_age_plus_1_zero(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, MAX_AGE + 1);
  CU_ASSERT_FATAL(command_guard_offer(&g, 0, 0, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, MAX_AGE + 1, 0);
  assert_zero(&o);
  CU_ASSERT_EQUAL(o.age_periods, MAX_AGE + 1); /* the refused command's age, for the log */
}

static void test_wall_age_exactly_bound_applied(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 0);
  CU_ASSERT_FATAL(command_guard_offer(&g, 0, 0, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, 0, BOUND_NS);
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_FRESH);
  CU_ASSERT_EQUAL(o.applied, 4.0);
  CU_ASSERT_EQUAL(o.age_ns, BOUND_NS);
  CU_ASSERT_EQUAL(command_guard_counts_of(&g)->max_age_applied_ns, BOUND_NS);
}

static void test_wall_age_bound_plus_1ns_zero(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 0);
  CU_ASSERT_FATAL(command_guard_offer(&g, 0, 0, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, 0, BOUND_NS + 1);
  assert_zero(&o);
  CU_ASSERT_EQUAL(o.age_periods, 0);
  CU_ASSERT_EQUAL(o.age_ns, BOUND_NS + 1);
  CU_ASSERT_EQUAL(command_guard_counts_of(&g)->max_age_applied_ns, 0);
}

/* max_age 0: only the period's own command, within one period of wall time. */
static void test_max_age_zero(void)
{
  command_guard g;
  command_guard_config c = cfg_with(true);
  c.max_age_periods = 0;
  dock_error err = {{0}};
  CU_ASSERT_FATAL(command_guard_init(&g, &c, &err) == DOCK_OK);
  sense_up_to(&g, 1);
  CU_ASSERT_FATAL(command_guard_offer(&g, 0, 0, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, 0, PERIOD_NS);
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_FRESH);
  o = sel(&g, 0, PERIOD_NS + 1);
  assert_zero(&o);
  o = sel(&g, 1, PERIOD_NS);
  assert_zero(&o);
}

/* FRESH iff the command answers the period's own sample; HELD iff older, within the bounds. */
static void test_source_fresh_iff_age_0(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 3);
  CU_ASSERT_FATAL(command_guard_offer(&g, 3, 3, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, 3, 3 * PERIOD_NS + 400000);
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_FRESH);
  CU_ASSERT_EQUAL(o.age_periods, 0);
  CU_ASSERT_EQUAL(o.age_ns, 400000);
  /* real time, the controller one period late: the newest command, but it answers sample 3 */
  sense_up_to(&g, 4);
  o = sel(&g, 4, 4 * PERIOD_NS + 400000);
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_HELD);
  CU_ASSERT_EQUAL(o.applied, 4.0);
  CU_ASSERT_EQUAL(o.age_periods, 1);
  CU_ASSERT_EQUAL(o.age_ns, PERIOD_NS + 400000);
}

/* A held command whose publication time left the ring is older than any bound. */
static void test_held_step_out_of_ring_zero(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 0);
  CU_ASSERT_FATAL(command_guard_offer(&g, 0, 0, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  sense_up_to(&g, COMMAND_GUARD_RING - 1); /* sample 0 is the oldest still in the ring */
  command_guard_output o = sel(&g, 0, 0);
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_FRESH);
  sense_up_to(&g, COMMAND_GUARD_RING); /* its slot now holds sample RING */
  o = sel(&g, 0, 0);
  assert_zero(&o);
  CU_ASSERT_EQUAL(o.age_ns, 0);
}

/* A sample never sensed (skipped) has no publication time: its command is never applied. */
static void test_unsensed_step_zero(void)
{
  command_guard g;
  make(&g, true);
  command_guard_sensed(&g, 0, 0);
  command_guard_sensed(&g, 2, 2 * PERIOD_NS);
  CU_ASSERT_FATAL(command_guard_offer(&g, 2, 1, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, 2, 2 * PERIOD_NS);
  assert_zero(&o);
  CU_ASSERT_EQUAL(o.age_periods, 1);
  CU_ASSERT_EQUAL(o.age_ns, 0);
}

static void test_period_before_held_step_zero(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 3);
  CU_ASSERT_FATAL(command_guard_offer(&g, 3, 3, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, 2, 3 * PERIOD_NS);
  assert_zero(&o);
  CU_ASSERT_EQUAL(o.age_periods, -1);
  CU_ASSERT_EQUAL(o.age_ns, 0);
}

static void test_clock_backwards_zero(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 3);
  CU_ASSERT_FATAL(command_guard_offer(&g, 3, 3, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, 3, 3 * PERIOD_NS - 1);
  assert_zero(&o);
  CU_ASSERT_EQUAL(o.age_ns, 0);
}

/* Wall ages beyond int64: computed without overflow, refused, reported saturated. */
static void test_extreme_times(void)
{
  command_guard g;
  make(&g, true);
  command_guard_sensed(&g, 0, INT64_MIN);
  CU_ASSERT_FATAL(command_guard_offer(&g, 0, 0, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, 0, INT64_MAX);
  assert_zero(&o);
  CU_ASSERT_EQUAL(o.age_ns, INT64_MAX);
  o = sel(&g, 0, INT64_MIN + BOUND_NS);
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_FRESH);
  CU_ASSERT_EQUAL(o.age_ns, BOUND_NS);
}

/* The first publication time of a step stands; negative or older k are ignored. */
static void test_sensed_ignores_negative_repeated_older(void)
{
  command_guard g;
  make(&g, true);
  command_guard_sensed(&g, -1, 0);
  CU_ASSERT_EQUAL(g.k_sensed, -1);
  command_guard_sensed(&g, 0, 100);
  command_guard_sensed(&g, 1, 200);
  command_guard_sensed(&g, 1, 999);
  command_guard_sensed(&g, 0, 999);
  CU_ASSERT_EQUAL(g.k_sensed, 1);
  CU_ASSERT_FATAL(command_guard_offer(&g, 1, 0, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, 1, 1000);
  CU_ASSERT_EQUAL(o.age_ns, 900);
}

/* ---- counts ---- */

static void test_counts_every_verdict_and_period(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 20);
  CU_ASSERT_FATAL(command_guard_offer(&g, 10, 10, 1.0, 1.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_offer(&g, 10, 11, 1.0, 1.0);                    /* future */
  command_guard_offer(&g, 10, 10, 1.0, 1.0);                    /* duplicate */
  command_guard_offer(&g, 10, 9, 1.0, 1.0);                     /* stale */
  for (int64_t k = 10; k <= 16; k++) sel(&g, k, k * PERIOD_NS); /* 1 fresh, 5 held, 1 zero */
  CU_ASSERT_FATAL(command_guard_offer(&g, 17, 17, 1.0, 1.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_offer(&g, 18, 18, NAN, 1.0); /* value */
  sel(&g, 18, 18 * PERIOD_NS);               /* held, age 1: the oldest stays 5 */
  command_guard_writer_lost(&g);
  command_guard_offer(&g, 19, 19, 1.0, 1.0); /* safe */
  sel(&g, 19, 19 * PERIOD_NS);               /* zero */
  const command_guard_counts *c = command_guard_counts_of(&g);
  CU_ASSERT_EQUAL(c->accepted, 2);
  CU_ASSERT_EQUAL(c->refused_value, 1);
  CU_ASSERT_EQUAL(c->refused_future, 1);
  CU_ASSERT_EQUAL(c->refused_duplicate, 1);
  CU_ASSERT_EQUAL(c->refused_stale, 1);
  CU_ASSERT_EQUAL(c->refused_safe, 1);
  CU_ASSERT_EQUAL(c->periods_fresh, 1);
  CU_ASSERT_EQUAL(c->periods_held, 6);
  CU_ASSERT_EQUAL(c->periods_zero, 2);
  CU_ASSERT_EQUAL(c->max_age_applied_periods, MAX_AGE);
  CU_ASSERT_EQUAL(c->max_age_applied_ns, MAX_AGE * PERIOD_NS);
}

/* ---- safe state ---- */

static void test_writer_lost_gives_zero(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 3);
  CU_ASSERT_FATAL(command_guard_offer(&g, 3, 3, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_writer_lost(&g);
  CU_ASSERT(command_guard_safe(&g));
  command_guard_output o = sel(&g, 3, 3 * PERIOD_NS);
  assert_zero(&o);
  CU_ASSERT_EQUAL(o.age_periods, -1);
  CU_ASSERT_EQUAL(o.age_ns, 0);
  command_guard_writer_lost(&g); /* a second report changes nothing */
  CU_ASSERT(command_guard_safe(&g));
}

/* Real time: a writer alive again is obeyed again, with fresh commands only. */
static void test_writer_alive_resumes_with_fresh_only(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 3);
  CU_ASSERT_FATAL(command_guard_offer(&g, 3, 3, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_writer_lost(&g);
  command_guard_writer_alive(&g);
  CU_ASSERT_FALSE(command_guard_safe(&g));
  command_guard_output o = sel(&g, 3, 3 * PERIOD_NS); /* held from before the loss: dropped */
  assert_zero(&o);
  CU_ASSERT_EQUAL(o.age_periods, -1);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 3, 3, 6.0, 6.0), COMMAND_GUARD_REFUSED_DUPLICATE);
  sense_up_to(&g, 4);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 4, 4, 6.0, 7.0), COMMAND_GUARD_ACCEPTED);
  o = sel(&g, 4, 4 * PERIOD_NS);
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_FRESH);
  CU_ASSERT_EQUAL(o.applied, 6.0);
}

/* Lockstep: the safe state holds for the rest of the run. */
static void test_writer_alive_without_resume_stays_safe(void)
{
  command_guard g;
  make(&g, false);
  sense_up_to(&g, 3);
  CU_ASSERT_FATAL(command_guard_offer(&g, 3, 3, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_writer_lost(&g);
  command_guard_writer_alive(&g);
  CU_ASSERT(command_guard_safe(&g));
  sense_up_to(&g, 4);
  CU_ASSERT_EQUAL(command_guard_offer(&g, 4, 4, 6.0, 7.0), COMMAND_GUARD_REFUSED_SAFE);
  command_guard_output o = sel(&g, 4, 4 * PERIOD_NS);
  assert_zero(&o);
}

/* "Alive" outside the safe state (the first match of a writer) drops nothing. */
static void test_writer_alive_outside_safe_keeps_held(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 3);
  CU_ASSERT_FATAL(command_guard_offer(&g, 3, 3, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  command_guard_writer_alive(&g);
  command_guard_output o = sel(&g, 3, 3 * PERIOD_NS);
  CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_FRESH);
  CU_ASSERT_EQUAL(o.applied, 4.0);
}

/* ---- reset, names, whole runs ---- */

static void test_reset_returns_to_state_after_init(void)
{
  command_guard g, fresh;
  make(&g, true);
  make(&fresh, true);
  sense_up_to(&g, 8);
  CU_ASSERT_FATAL(command_guard_offer(&g, 8, 8, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  sel(&g, 8, 8 * PERIOD_NS);
  command_guard_writer_lost(&g);
  command_guard_reset(&g);
  CU_ASSERT_FALSE(command_guard_safe(&g));
  CU_ASSERT_FALSE(command_guard_answered(&g, 0));
  CU_ASSERT_FALSE(g.have_held);
  CU_ASSERT_EQUAL(g.k_sensed, -1);
  CU_ASSERT(memcmp(g.ring, fresh.ring, sizeof g.ring) == 0);
  CU_ASSERT(memcmp(&g.counts, &fresh.counts, sizeof g.counts) == 0);
  CU_ASSERT_EQUAL(g.cfg.max_age_periods, MAX_AGE);
  CU_ASSERT_EQUAL(g.bound_ns, BOUND_NS);
  /* the old ring entries are gone: step 8 must be sensed again before it is applied */
  CU_ASSERT_EQUAL(command_guard_offer(&g, 8, 8, 4.0, 5.0), COMMAND_GUARD_ACCEPTED);
  command_guard_output o = sel(&g, 8, 8 * PERIOD_NS);
  assert_zero(&o);
}

static void test_names(void)
{
  CU_ASSERT_STRING_EQUAL(command_guard_verdict_name(COMMAND_GUARD_ACCEPTED), "ACCEPTED");
  CU_ASSERT_STRING_EQUAL(command_guard_verdict_name(COMMAND_GUARD_REFUSED_VALUE), "REFUSED_VALUE");
  CU_ASSERT_STRING_EQUAL(command_guard_verdict_name(COMMAND_GUARD_REFUSED_FUTURE), "REFUSED_FUTURE");
  CU_ASSERT_STRING_EQUAL(command_guard_verdict_name(COMMAND_GUARD_REFUSED_DUPLICATE), "REFUSED_DUPLICATE");
  CU_ASSERT_STRING_EQUAL(command_guard_verdict_name(COMMAND_GUARD_REFUSED_STALE), "REFUSED_STALE");
  CU_ASSERT_STRING_EQUAL(command_guard_verdict_name(COMMAND_GUARD_REFUSED_SAFE), "REFUSED_SAFE");
  CU_ASSERT_STRING_EQUAL(command_guard_verdict_name((command_guard_verdict)99), "UNKNOWN");
  CU_ASSERT_STRING_EQUAL(command_guard_source_name(COMMAND_GUARD_FRESH), "FRESH");
  CU_ASSERT_STRING_EQUAL(command_guard_source_name(COMMAND_GUARD_HELD), "HELD");
  CU_ASSERT_STRING_EQUAL(command_guard_source_name(COMMAND_GUARD_ZERO), "ZERO");
  CU_ASSERT_STRING_EQUAL(command_guard_source_name((command_guard_source)99), "UNKNOWN");
}

/* Lockstep: every period waits for its own answer and applies it fresh. */
static void test_lockstep_run(void)
{
  command_guard g;
  make(&g, false);
  for (int64_t k = 0; k < 200; k++) {
    command_guard_sensed(&g, k, k * PERIOD_NS);
    CU_ASSERT_FALSE(command_guard_answered(&g, k));
    CU_ASSERT_EQUAL(command_guard_offer(&g, k, k, (double)k / 4.0, (double)k / 2.0), COMMAND_GUARD_ACCEPTED);
    CU_ASSERT(command_guard_answered(&g, k));
    command_guard_output o = sel(&g, k, k * PERIOD_NS);
    CU_ASSERT_EQUAL(o.source, COMMAND_GUARD_FRESH);
    CU_ASSERT_EQUAL(o.applied, (double)k / 4.0);
    CU_ASSERT_EQUAL(o.issued, (double)k / 2.0);
  }
  CU_ASSERT_EQUAL(command_guard_counts_of(&g)->periods_fresh, 200);
}

/* Real time, the controller goes silent: held for max_age periods, then zero. */
static void test_realtime_silent_controller(void)
{
  command_guard g;
  make(&g, true);
  sense_up_to(&g, 10);
  CU_ASSERT_FATAL(command_guard_offer(&g, 10, 10, 4.0, 5.0) == COMMAND_GUARD_ACCEPTED);
  for (int64_t k = 10; k < 30; k++) {
    command_guard_sensed(&g, k, k * PERIOD_NS);
    command_guard_output o = sel(&g, k, k * PERIOD_NS + PERIOD_NS / 2);
    if (k - 10 <= MAX_AGE) {
      CU_ASSERT_EQUAL(o.applied, 4.0);
      CU_ASSERT_EQUAL(o.source, k == 10 ? COMMAND_GUARD_FRESH : COMMAND_GUARD_HELD);
    } else {
      assert_zero(&o);
    }
  }
  const command_guard_counts *c = command_guard_counts_of(&g);
  CU_ASSERT_EQUAL(c->periods_fresh, 1);
  CU_ASSERT_EQUAL(c->periods_held, MAX_AGE);
  CU_ASSERT_EQUAL(c->periods_zero, 20 - 1 - MAX_AGE);
}

int main(void)
{
#define T(f) \
  {          \
#f, f    \
  }
  static const test_entry tests[] = {T(test_init_starts_empty),
                                     T(test_init_refuses_null),
                                     T(test_init_max_age_edges),
                                     T(test_init_period_edges),
                                     T(test_init_limit_edges),
                                     T(test_step_equal_k_now_accepted),
                                     T(test_step_k_now_plus_1_refused_future),
                                     T(test_hostile_steps_refused_ring_untouched),
                                     T(test_extreme_k_now),
                                     T(test_step_older_than_answered_refused_stale),
                                     T(test_step_equal_answered_refused_duplicate),
                                     T(test_step_ring_window_edges),
                                     T(test_refusal_order),
                                     T(test_limit_exactly_accepted),
                                     T(test_just_beyond_limit_refused),
                                     T(test_non_finite_refused),
                                     T(test_value_refusal_answers_and_holds_last_valid),
                                     T(test_accepted_replaces_held),
                                     T(test_held_is_the_newest_accepted),
                                     T(test_refusals_change_nothing_applied),
                                     T(test_answered_means_step_or_later),
                                     T(test_age_exactly_max_age_applied),
                                     T(test_age_max_age_plus_1_zero),
                                     T(test_wall_age_exactly_bound_applied),
                                     T(test_wall_age_bound_plus_1ns_zero),
                                     T(test_max_age_zero),
                                     T(test_source_fresh_iff_age_0),
                                     T(test_held_step_out_of_ring_zero),
                                     T(test_unsensed_step_zero),
                                     T(test_period_before_held_step_zero),
                                     T(test_clock_backwards_zero),
                                     T(test_extreme_times),
                                     T(test_sensed_ignores_negative_repeated_older),
                                     T(test_counts_every_verdict_and_period),
                                     T(test_writer_lost_gives_zero),
                                     T(test_writer_alive_resumes_with_fresh_only),
                                     T(test_writer_alive_without_resume_stays_safe),
                                     T(test_writer_alive_outside_safe_keeps_held),
                                     T(test_reset_returns_to_state_after_init),
                                     T(test_names),
                                     T(test_lockstep_run),
                                     T(test_realtime_silent_controller),
                                     {NULL, NULL}};
#undef T
  return run_suite("command_guard", tests);
}
