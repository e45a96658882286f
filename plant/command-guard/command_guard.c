/* The actuator-side command guard (docs/fault-tolerance.md, "Safe states"). */
#include "command_guard.h"

#include <math.h>
#include <string.h>

int command_guard_init(command_guard *g, const command_guard_config *cfg, dock_error *err)
{
  if (g == NULL || cfg == NULL) return dock_fail(err, DOCK_ERR_BAD_PARAM, "command_guard: no guard or no config");
  if (cfg->max_age_periods < 0 || cfg->max_age_periods > COMMAND_GUARD_RING - 2)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "command_guard: max_age_periods = %d outside [0, %d]", cfg->max_age_periods,
                     COMMAND_GUARD_RING - 2);
  /* the wall-time bound (max_age + 1) * period_ns must be representable */
  if (cfg->period_ns <= 0 || cfg->period_ns > INT64_MAX / (cfg->max_age_periods + 1))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "command_guard: period_ns = %lld outside [1, %lld]", (long long)cfg->period_ns,
                     (long long)(INT64_MAX / (cfg->max_age_periods + 1)));
  if (!isfinite(cfg->limit) || !(cfg->limit > 0.0))
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "command_guard: limit = %g must be finite and > 0", cfg->limit);
  memset(g, 0, sizeof *g);
  g->cfg = *cfg;
  g->bound_ns = (int64_t)(cfg->max_age_periods + 1) * cfg->period_ns;
  command_guard_reset(g);
  return DOCK_OK;
}

void command_guard_reset(command_guard *g)
{
  /* step -1 in every slot: a slot never written matches no step, which is >= 0 */
  for (int i = 0; i < COMMAND_GUARD_RING; i++) g->ring[i] = (command_guard_pub){-1, 0};
  g->k_sensed = -1;
  g->answered = -1;
  g->have_held = false;
  g->held_step = -1;
  g->held_applied = 0.0;
  g->held_issued = 0.0;
  g->safe = false;
  memset(&g->counts, 0, sizeof g->counts);
}

void command_guard_sensed(command_guard *g, int64_t k, int64_t pub_ns)
{
  /* the first publication time of a step stands: a command answering it was computed from it */
  if (k < 0 || k <= g->k_sensed) return;
  g->ring[k % COMMAND_GUARD_RING] = (command_guard_pub){k, pub_ns};
  g->k_sensed = k;
}

/* Publication time of sample s, if the ring still holds it. s is checked against the
 * window [k_sensed - RING + 1, k_sensed] before it indexes anything, and the slot's tag
 * must name s (samples skipped by sensed() leave older tags behind). */
static bool pub_of(const command_guard *g, int64_t s, int64_t *pub_ns)
{
  if (s < 0 || s > g->k_sensed || s <= g->k_sensed - COMMAND_GUARD_RING) return false;
  const command_guard_pub *slot = &g->ring[s % COMMAND_GUARD_RING];
  if (slot->step != s) return false;
  *pub_ns = slot->pub_ns;
  return true;
}

static bool value_ok(const command_guard *g, double x) { return isfinite(x) && fabs(x) <= g->cfg.limit; }

/* The step checks, before the step is used for anything. Order matters only for the verdict
 * reported: each check leaves a narrower range for the next, so no subtraction overflows. */
static command_guard_verdict check_step(const command_guard *g, int64_t k_now, int64_t step)
{
  if (step < 0 || step < g->answered) return COMMAND_GUARD_REFUSED_STALE;
  if (step == g->answered) return COMMAND_GUARD_REFUSED_DUPLICATE;
  if (step > k_now) return COMMAND_GUARD_REFUSED_FUTURE;
  /* here 0 <= step <= k_now: a step out of the ring window could never be applied */
  if (step <= k_now - COMMAND_GUARD_RING) return COMMAND_GUARD_REFUSED_STALE;
  return COMMAND_GUARD_ACCEPTED;
}

static command_guard_verdict count_verdict(command_guard *g, command_guard_verdict v)
{
  command_guard_counts *c = &g->counts;
  switch (v) {
    case COMMAND_GUARD_ACCEPTED: c->accepted++; break;
    case COMMAND_GUARD_REFUSED_VALUE: c->refused_value++; break;
    case COMMAND_GUARD_REFUSED_FUTURE: c->refused_future++; break;
    case COMMAND_GUARD_REFUSED_DUPLICATE: c->refused_duplicate++; break;
    case COMMAND_GUARD_REFUSED_STALE: c->refused_stale++; break;
    case COMMAND_GUARD_REFUSED_SAFE: c->refused_safe++; break;
  }
  return v;
}

command_guard_verdict command_guard_offer(command_guard *g, int64_t k_now, int64_t step, double applied, double issued)
{
  if (g->safe) return count_verdict(g, COMMAND_GUARD_REFUSED_SAFE);
  command_guard_verdict v = check_step(g, k_now, step);
  if (v != COMMAND_GUARD_ACCEPTED) return count_verdict(g, v);
  /* a valid step with a bad value is answered: the controller had its say for that sample,
   * and the period holds the last valid command instead of waiting for another */
  g->answered = step;
  if (!value_ok(g, applied) || !value_ok(g, issued)) return count_verdict(g, COMMAND_GUARD_REFUSED_VALUE);
  g->have_held = true;
  g->held_step = step;
  g->held_applied = applied;
  g->held_issued = issued;
  return count_verdict(g, COMMAND_GUARD_ACCEPTED);
}

bool command_guard_answered(const command_guard *g, int64_t k) { return g->answered >= 0 && k <= g->answered; }

/* Both bounds for the held command; fills the ages it could compute. */
static bool held_within_bounds(const command_guard *g, int64_t k, int64_t now_ns, command_guard_output *out)
{
  if (k < g->held_step) return false; /* offers check step <= k_now; defensive */
  int64_t age = k - g->held_step;     /* no overflow: k >= held_step >= 0 */
  out->age_periods = age;
  int64_t pub;
  if (!pub_of(g, g->held_step, &pub)) return false; /* out of the ring: older than any bound */
  if (now_ns < pub) return false;                   /* a clock running backwards proves no bound */
  /* now >= pub: the difference fits in uint64 even when the int64 one would overflow */
  uint64_t wall = (uint64_t)now_ns - (uint64_t)pub;
  out->age_ns = wall > (uint64_t)INT64_MAX ? INT64_MAX : (int64_t)wall;
  return age <= g->cfg.max_age_periods && wall <= (uint64_t)g->bound_ns;
}

static void count_period(command_guard *g, const command_guard_output *out)
{
  command_guard_counts *c = &g->counts;
  if (out->source == COMMAND_GUARD_ZERO) {
    c->periods_zero++;
    return;
  }
  if (out->source == COMMAND_GUARD_FRESH)
    c->periods_fresh++;
  else
    c->periods_held++;
  if (out->age_periods > c->max_age_applied_periods) c->max_age_applied_periods = out->age_periods;
  if (out->age_ns > c->max_age_applied_ns) c->max_age_applied_ns = out->age_ns;
}

void command_guard_select(command_guard *g, int64_t k, int64_t now_ns, command_guard_output *out)
{
  *out = (command_guard_output){0.0, 0.0, COMMAND_GUARD_ZERO, -1, 0};
  if (!g->safe && g->have_held && held_within_bounds(g, k, now_ns, out)) {
    out->applied = g->held_applied;
    out->issued = g->held_issued;
    out->source = out->age_periods == 0 ? COMMAND_GUARD_FRESH : COMMAND_GUARD_HELD;
  }
  count_period(g, out);
}

void command_guard_writer_lost(command_guard *g) { g->safe = true; }

void command_guard_writer_alive(command_guard *g)
{
  /* a command held from before the loss answers a state long gone: only fresh ones count */
  if (!g->safe || !g->cfg.resume_after_loss) return;
  g->safe = false;
  g->have_held = false;
  g->held_step = -1;
  g->held_applied = 0.0;
  g->held_issued = 0.0;
}

bool command_guard_published_at(const command_guard *g, int64_t step, int64_t *pub_ns) { return pub_of(g, step, pub_ns); }

bool command_guard_safe(const command_guard *g) { return g->safe; }

bool command_guard_held(const command_guard *g, int64_t *step, double *applied)
{
  if (step != NULL) *step = g->held_step;
  if (applied != NULL) *applied = g->held_applied;
  return g->have_held;
}

const command_guard_counts *command_guard_counts_of(const command_guard *g) { return &g->counts; }

const char *command_guard_verdict_name(command_guard_verdict v)
{
  switch (v) {
    case COMMAND_GUARD_ACCEPTED: return "ACCEPTED";
    case COMMAND_GUARD_REFUSED_VALUE: return "REFUSED_VALUE";
    case COMMAND_GUARD_REFUSED_FUTURE: return "REFUSED_FUTURE";
    case COMMAND_GUARD_REFUSED_DUPLICATE: return "REFUSED_DUPLICATE";
    case COMMAND_GUARD_REFUSED_STALE: return "REFUSED_STALE";
    case COMMAND_GUARD_REFUSED_SAFE: return "REFUSED_SAFE";
    default: return "UNKNOWN";
  }
}

const char *command_guard_source_name(command_guard_source s)
{
  switch (s) {
    case COMMAND_GUARD_FRESH: return "FRESH";
    case COMMAND_GUARD_HELD: return "HELD";
    case COMMAND_GUARD_ZERO: return "ZERO";
    default: return "UNKNOWN";
  }
}
