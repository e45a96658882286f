/* The user's limits on a run (dock_limits.h). */
#include "dock_limits.h"

#include <math.h>
#include <stdio.h>

static void judge(dock_limit *l, const char *name, const char *quantity, const char *unit, double value, double limit, bool known,
                  bool saturating)
{
  l->name = name;
  l->quantity = quantity;
  l->unit = unit;
  l->limit = limit;
  l->saturating = saturating;
  l->value = known ? value : NAN;
  if (isinf(limit))
    l->state = DOCK_LIMIT_NONE;
  else if (!known)
    l->state = DOCK_LIMIT_UNCHECKED;
  /* a saturating limit is reached, not passed: the clamped command equals it */
  else
    l->state = (saturating ? value < limit : value <= limit) ? DOCK_LIMIT_OK : DOCK_LIMIT_FAILS;
}

void dock_limits_check(const dock_params *p, double U, const dock_loads *l, dock_limit out[DOCK_N_LIMITS])
{
  bool run = l != NULL && l->any;
  double travel = run ? fmax(p->L0 - l->stroke_min, l->stroke_max - p->L0) : NAN;
  judge(&out[DOCK_LIMIT_U], "U_max", "approach velocity U", "m/s", U, p->U_max, !isnan(U), false);
  judge(&out[DOCK_LIMIT_STROKE], "stroke_max", "arm travel |x2 - x1 - L0|", "m", travel, p->stroke_max, run, false);
  judge(&out[DOCK_LIMIT_F_C], "F_c_max", "peak actuator force |F_c|", "N", run ? l->F_c_peak : NAN, p->F_c_max, run, true);
}

const char *dock_limit_state_name(dock_limit_state s)
{
  switch (s) {
    case DOCK_LIMIT_OK: return "OK";
    case DOCK_LIMIT_FAILS: return "FAILS";
    case DOCK_LIMIT_UNCHECKED: return "not checked";
    default: return "no limit";
  }
}

bool dock_limits_ok(const dock_limit l[DOCK_N_LIMITS])
{
  for (int i = 0; i < DOCK_N_LIMITS; i++)
    if (l[i].state == DOCK_LIMIT_FAILS) return false;
  return true;
}

void dock_limit_format(const dock_limit *l, char *buf, size_t len)
{
  bool saturating = l->saturating;
  switch (l->state) {
    case DOCK_LIMIT_OK:
      snprintf(buf, len, "OK: %s = %.6g %s %s %.6g %s", l->quantity, l->value, l->unit, saturating ? "<" : "<=", l->limit,
               l->unit);
      break;
    case DOCK_LIMIT_FAILS:
      snprintf(buf, len, "FAILS: %s = %.6g %s %s %.6g %s%s", l->quantity, l->value, l->unit, saturating ? ">=" : ">", l->limit,
               l->unit, saturating ? " (the law saturates)" : "");
      break;
    case DOCK_LIMIT_UNCHECKED: snprintf(buf, len, "not checked: %s is not known without a run", l->quantity); break;
    default:
      if (isnan(l->value))
        snprintf(buf, len, "no limit given");
      else
        snprintf(buf, len, "no limit given (%s = %.6g %s)", l->quantity, l->value, l->unit);
  }
}
