/* The executor's decisions (dock_exec_core.h): pure functions of their state and the time. */
#include "dock_exec_core.h"

#include <stdlib.h>

int64_t dock_flood_allowed(const dock_flood_window *w, int64_t clock_step, int per_period)
{
  int64_t periods = clock_step - w->start_clock + 1;
  return (int64_t)per_period * (periods > 0 ? periods : 1) + DOCK_FLOOD_SLACK;
}

dock_flood_verdict dock_flood_judge(dock_flood_window *w, int64_t samples, int64_t now_ns, int64_t clock_step,
                                    int per_period, int64_t *allowed)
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

bool dock_pin_refused(const dock_pin *p, dock_writer_id w)
{
  for (size_t i = 0; i < p->n_refused; i++)
    if (p->refused[i] == w) return true;
  return false;
}

/* Remember @p w as refused for good; false if the memory cannot grow (then nothing is obeyed anew). */
static bool remember(dock_pin *p, dock_writer_id w)
{
  if (w == 0 || dock_pin_refused(p, w)) return true;
  if (p->n_refused == p->cap) {
    size_t cap = p->cap ? 2 * p->cap : 8;
    dock_writer_id *r = realloc(p->refused, cap * sizeof *r);
    if (r == NULL) {
      p->full = true;
      return false;
    }
    p->refused = r;
    p->cap = cap;
  }
  p->refused[p->n_refused++] = w;
  return true;
}

dock_pin_verdict dock_pin_judge(dock_pin *p, dock_writer_id from, bool obeyed_matched)
{
  if (p->obeyed != 0 && p->obeyed == from) return DOCK_PIN_OBEY;
  bool free_pin = p->obeyed == 0 || !obeyed_matched;
  if (free_pin && !p->full && !dock_pin_refused(p, from)) {
    p->obeyed = from;
    return DOCK_PIN_OBEY_NEW;
  }
  if (dock_pin_refused(p, from)) return DOCK_PIN_REFUSE;
  (void)remember(p, from);
  return DOCK_PIN_REFUSE_NEW;
}

void dock_pin_lost(dock_pin *p, const dock_writer_id *matched, int n)
{
  for (int i = 0; i < n; i++)
    if (matched[i] != p->obeyed) (void)remember(p, matched[i]);
  p->obeyed = 0;
}

void dock_pin_fini(dock_pin *p)
{
  free(p->refused);
  p->refused = NULL;
  p->n_refused = p->cap = 0;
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
  if (w->gone_ns != 0) return DOCK_PACER_OK; /* silence while it is away is its absence, not a stall */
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

int64_t dock_history_spare(dock_history_allowance *a, int64_t matched_total, int64_t clock_step, int64_t now_ns,
                           int64_t got)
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
