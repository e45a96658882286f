/* The executor's decisions (dock_exec_core.h): pure functions of their state and the time. */
#include "dock_exec_core.h"

#include <stdlib.h>
#include <string.h>

int64_t dock_flood_allowed(const dock_flood_window *w, int64_t clock_step, int per_period)
{
  int64_t periods = clock_step - w->start_clock + 1;
  return (int64_t)per_period * (periods > 0 ? periods : 1) + DOCK_FLOOD_SLACK;
}

dock_flood_verdict dock_flood_judge(dock_flood_window *w, int64_t samples, int64_t now_ns, int64_t clock_step, int per_period,
                                    int64_t *allowed)
{
  dock_flood_verdict v = DOCK_FLOOD_NONE;
  if (w->start_ns == 0) { /* the first judgement opens the first window */
    w->start_ns = now_ns;
    w->start_clock = clock_step;
  }
  w->samples += samples;
  int64_t bound = dock_flood_allowed(w, clock_step, per_period);
  if (allowed) *allowed = bound;
  if (w->samples > bound && !w->flooding) {
    w->flooding = true;
    v = DOCK_FLOOD_BEGINS;
  }
  if (now_ns - w->start_ns >= DOCK_FLOOD_WINDOW_NS) {
    if (w->flooding && w->samples <= bound) {
      w->flooding = false;
      v = DOCK_FLOOD_ENDS;
    }
    w->start_ns = now_ns;
    w->samples = 0;
    w->start_clock = clock_step;
  }
  return v;
}

/* ---- One writer ---- */

static bool same_participant(const dock_participant_id *a, const dock_participant_id *b)
{
  return memcmp(a->v, b->v, sizeof a->v) == 0;
}

bool dock_pin_lookup(const dock_pin *p, dock_writer_id w, dock_participant_id *participant)
{
  for (size_t i = 0; i < p->n_seen; i++)
    if (p->seen[i].writer == w) {
      *participant = p->seen[i].participant;
      return true;
    }
  return false;
}

/* Grow @p *arr (elements of @p size) to hold one more; false (and @p *full) if it cannot. */
static bool grow(void **arr, size_t *cap, size_t n, size_t size, bool *full)
{
  if (n < *cap) return true;
  size_t c = *cap ? 2 * *cap : 8;
  void *r = realloc(*arr, c * size);
  if (r == NULL) {
    *full = true;
    return false;
  }
  *arr = r;
  *cap = c;
  return true;
}

dock_pin_verdict dock_pin_judge(dock_pin *p, dock_writer_id from, const dock_participant_id *participant)
{
  if (p->obeyed != 0 && p->obeyed == from) return DOCK_PIN_OBEY;
  if (!p->bound) return DOCK_PIN_UNBOUND; /* not remembered: its participant may be proven next */
  dock_participant_id known;
  bool heard = dock_pin_lookup(p, from, &known);
  if (!heard && grow((void **)&p->seen, &p->cap_seen, p->n_seen, sizeof *p->seen, &p->full))
    p->seen[p->n_seen++] = (dock_pin_seen){.writer = from, .participant = *participant};
  if (!heard && p->full) return DOCK_PIN_REFUSE_NEW; /* fail closed */
  if (same_participant(participant, &p->participant)) {
    p->obeyed = from;
    p->lapsed = p->gone = false; /* back (a lease lapse of a stopped host, a rediscovered proxy): no successor now */
    return heard ? DOCK_PIN_OBEY : DOCK_PIN_OBEY_NEW;
  }
  return heard ? DOCK_PIN_REFUSE : DOCK_PIN_REFUSE_NEW;
}

static bool written_off(const dock_pin *p, const dock_participant_id *participant)
{
  for (size_t i = 0; i < p->n_off; i++)
    if (same_participant(&p->written_off[i], participant)) return true;
  return false;
}

dock_bind_verdict dock_pin_offer(dock_pin *p, const dock_participant_id *participant, bool bound_in_role)
{
  if (p->bound && same_participant(participant, &p->participant)) return DOCK_BIND_SAME;
  if (p->full || written_off(p, participant)) return DOCK_BIND_WRITTEN_OFF;
  if (p->bound && bound_in_role && !p->lapsed) return DOCK_BIND_CONFLICT;
  dock_bind_verdict v = p->bound ? DOCK_BIND_SUCCESSOR : DOCK_BIND_FIRST;
  p->bound = true;
  p->participant = *participant;
  p->lapsed = p->gone = false;
  p->obeyed = 0;
  return v;
}

bool dock_pin_may_bind(const dock_pin *p, const dock_participant_id *participant)
{
  if (p->full || written_off(p, participant)) return false;
  return !p->bound || (p->lapsed && !same_participant(participant, &p->participant));
}

void dock_pin_lapsed(dock_pin *p, const dock_participant_id *in_role, int n)
{
  if (!p->bound) return;
  p->lapsed = true;
  p->obeyed = 0; /* its writer is judged again, by its participant, when it speaks */
  for (int i = 0; i < n; i++) {
    if (same_participant(&in_role[i], &p->participant) || written_off(p, &in_role[i])) continue;
    if (grow((void **)&p->written_off, &p->cap_off, p->n_off, sizeof *p->written_off, &p->full))
      p->written_off[p->n_off++] = in_role[i];
  }
}

void dock_pin_fini(dock_pin *p)
{
  free(p->seen);
  free(p->written_off);
  p->seen = NULL;
  p->written_off = NULL;
  p->n_seen = p->cap_seen = p->n_off = p->cap_off = 0;
}

/* ---- The pacer ---- */

dock_pacer_verdict dock_pacer_judge(dock_pacer_watch *w, bool writer_gone, int64_t now_ns, double startup_timeout_s,
                                    double step_timeout_s, int64_t rejoin_ns)
{
  /* once the run is over (the instance disposed) the writer may leave; before its first sample
   * a writer that is not there is the start-up timeout's business */
  bool gone = w->started && !w->ended && writer_gone;
  if (!gone && w->gone_ns != 0) {
    w->gone_ns = 0;
    return DOCK_PACER_BACK;
  }
  if (gone && w->gone_ns == 0) {
    w->gone_ns = now_ns;
    return DOCK_PACER_VANISHED;
  }
  if (gone && now_ns - w->gone_ns > rejoin_ns) return DOCK_PACER_LEFT;
  if (w->gone_ns != 0) return DOCK_PACER_OK;                       /* silence while it is away is its absence, not a stall */
  if (!w->started && startup_timeout_s <= 0) return DOCK_PACER_OK; /* no start-up bound: wait for it */
  double quiet_s = (double)(now_ns - w->last_ns) * 1e-9;
  double limit_s = w->started ? step_timeout_s : startup_timeout_s;
  return quiet_s > limit_s ? DOCK_PACER_SILENT : DOCK_PACER_OK;
}

/* ---- Holding the pacer ---- */

dock_hold_verdict dock_hold_judge(int64_t *held_since_ns, bool gate_open, int64_t now_ns, int64_t rejoin_ns)
{
  if (gate_open) {
    dock_hold_verdict v = *held_since_ns != 0 ? DOCK_HOLD_RELEASED : DOCK_HOLD_ANSWER;
    *held_since_ns = 0;
    return v;
  }
  if (*held_since_ns == 0) {
    *held_since_ns = now_ns;
    return DOCK_HOLD_BEGINS;
  }
  return now_ns - *held_since_ns > rejoin_ns ? DOCK_HOLD_GIVES_UP : DOCK_HOLD_GOES_ON;
}

/* ---- History allowance ---- */

int64_t dock_history_spare(dock_history_allowance *a, int64_t matched_total, int64_t clock_step, int64_t now_ns, int64_t got)
{
  if (matched_total > a->writers_matched) {
    a->samples += (matched_total - a->writers_matched) * (clock_step + 2);
    a->until_ns = now_ns + DOCK_HISTORY_GRACE_NS;
    a->writers_matched = matched_total;
  }
  if (now_ns > a->until_ns) a->samples = 0;
  int64_t spared = got < a->samples ? got : a->samples;
  a->samples -= spared;
  return spared;
}
