/**
 * @file console_derived.h
 * @brief What the console derives from the topics it reads, published as its own points
 *        (topic "Console" of the dictionary): the sensor-to-command latency, the pawl's open line,
 *        the planned approach velocity as a line, each component's health and liveliness, the
 *        active fault count. These are the console's quantities, not the IDL's, hence a table here.
 */
#ifndef CONSOLE_DERIVED_H
#define CONSOLE_DERIVED_H

#include <stdbool.h>
#include <stdint.h>

#include "dock_idl_fields.h"
#include "dock_fault_topic.h"
#include "docking.h"

#define CONSOLE_N_COMPONENTS 5  /* Docking::ComponentId PLANT .. RECORDER */
#define CONSOLE_N_FAULT_KINDS 5 /* Docking::FaultKind COMMAND_LOST .. INPUT_FLOOD */

/** One sample of the console's points. Starts as every topic does (docking_id, step, t). */
typedef struct console_derived {
  uint32_t docking_id;
  int64_t step;
  double t;                             /**< [s] */
  double sensor_to_command_latency;     /**< [ms] ActuatorCommand of step k minus ProbeSensor of step k, source stamps */
  double pawl_open_line;                /**< [m] the pawl is open at y3 >= 0 (dock_latch_monitor.h) */
  double U_planned;                     /**< [m/s] ApproachPlan.U_planned, repeated to draw a line */
  int32_t health[CONSOLE_N_COMPONENTS]; /**< [-] HealthState (STARTING 0 .. FAILED 4), -1: never heard */
  int32_t alive[CONSOLE_N_COMPONENTS];  /**< [-] 1: its ComponentHealth writer is alive, 0: not (or never seen) */
  int32_t active_faults;                /**< [-] FaultReport kinds active now */
} console_derived;

/** The field table of console_derived, in the generated table's form. */
extern const dock_idl_struct console_derived_struct;

/** What the derivation remembers between samples. */
typedef struct console_deriver {
  console_derived now;
  struct {
    int64_t step, src_ns;
  } probe[256]; /**< recent ProbeSensor source stamps by step */
  bool fault_active[CONSOLE_N_FAULT_KINDS];
} console_deriver;

void console_deriver_init(console_deriver *d, uint32_t docking_id);

/**
 * A sample of topic @p topic (valid: its data; else only its key, an instance's state change) with
 * its source stamp. @return true if the console's points changed (d->now is then a new sample).
 */
bool console_deriver_see(console_deriver *d, int topic, const void *sample, bool valid, bool alive, int64_t src_ns);

#endif
