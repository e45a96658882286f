/* The console's derived points (console_derived.h). */
#include <stddef.h>
#include <string.h>

#include "console_derived.h"
#include "dock_qos.h"

#define F(kind, member, count, unit, doc)                                                                          \
  {                                                                                                                \
#member, kind, offsetof(console_derived, member), sizeof((console_derived *)0)->member, count, unit, doc, NULL \
  }
static const dock_idl_field derived_fields[] = {
    F(DOCK_F_U32, docking_id, 1, "-", ""),
    F(DOCK_F_I64, step, 1, "-", "control period of the newest sample used"),
    F(DOCK_F_F64, t, 1, "s", ""),
    F(DOCK_F_F64, sensor_to_command_latency, 1, "ms", "ActuatorCommand of step k minus ProbeSensor of step k (source stamps)"),
    F(DOCK_F_F64, pawl_open_line, 1, "m", "the pawl is open at y3 >= 0"),
    F(DOCK_F_F64, U_planned, 1, "m/s", "ApproachPlan.U_planned"),
    F(DOCK_F_I32, health, CONSOLE_N_COMPONENTS, "-", "plant gnc impedance latch_monitor recorder"),
    F(DOCK_F_I32, alive, CONSOLE_N_COMPONENTS, "-", "plant gnc impedance latch_monitor recorder"),
    F(DOCK_F_I32, active_faults, 1, "-", "FaultReport kinds active"),
};
#undef F

const dock_idl_struct console_derived_struct = {"Console", sizeof(console_derived),
                                                (int)(sizeof derived_fields / sizeof derived_fields[0]), derived_fields};

void console_deriver_init(console_deriver *d, uint32_t docking_id)
{
  memset(d, 0, sizeof *d);
  d->now.docking_id = docking_id;
  for (int i = 0; i < CONSOLE_N_COMPONENTS; i++) d->now.health[i] = -1;
  for (int i = 0; i < 256; i++) d->probe[i].step = -1;
}

static bool see_health(console_deriver *d, const Docking_ComponentHealth *h, bool valid, bool alive)
{
  int c = (int)h->component;
  if (c < 0 || c >= CONSOLE_N_COMPONENTS) return false;
  if (valid) d->now.health[c] = (int32_t)h->state;
  d->now.alive[c] = alive ? 1 : 0;
  return true;
}

static bool see_fault(console_deriver *d, const Docking_FaultReport *f)
{
  int k = (int)f->kind;
  if (k < 0 || k >= CONSOLE_N_FAULT_KINDS) return false;
  d->fault_active[k] = f->active;
  int n = 0;
  for (int i = 0; i < CONSOLE_N_FAULT_KINDS; i++) n += d->fault_active[i];
  d->now.active_faults = n;
  return true;
}

static bool see_command(console_deriver *d, const Docking_ActuatorCommand *c, int64_t src_ns)
{
  int slot = (int)((uint64_t)c->step % 256u);
  d->now.step = c->step;
  d->now.t = c->t;
  if (d->probe[slot].step != c->step) return false; /* its sensor sample was not seen: no latency */
  d->now.sensor_to_command_latency = (double)(src_ns - d->probe[slot].src_ns) * 1e-6;
  return true;
}

bool console_deriver_see(console_deriver *d, int topic, const void *sample, bool valid, bool alive, int64_t src_ns)
{
  if (topic == DOCK_T_COMPONENT_HEALTH) return see_health(d, sample, valid, alive);
  if (!valid) return false;
  switch (topic) {
    case DOCK_T_PROBE_SENSOR: {
      const Docking_ProbeSensor *p = sample;
      int slot = (int)((uint64_t)p->step % 256u);
      d->probe[slot].step = p->step;
      d->probe[slot].src_ns = src_ns;
      return false;
    }
    case DOCK_T_ACTUATOR_COMMAND: return see_command(d, sample, src_ns);
    case DOCK_T_APPROACH_PLAN: d->now.U_planned = ((const Docking_ApproachPlan *)sample)->U_planned; return true;
    case DOCK_T_FAULT_REPORT: return see_fault(d, sample);
    default: return false;
  }
}
