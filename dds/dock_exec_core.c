/* The executor's decisions (dock_exec_core.h): pure functions of their state and the time. */
#include "dock_exec_core.h"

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
