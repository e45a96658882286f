/**
 * @file replay_compare.h
 * @brief Every IDL field of two samples of one type, compared exactly (doubles bit for bit), by the
 *        generated field table (idl/dock_idl_fields.h): a field added to the IDL is compared without
 *        a line changed here.
 */
#ifndef REPLAY_COMPARE_H
#define REPLAY_COMPARE_H

#include "dock_idl_fields.h"

/** The first field that differs, in words. */
typedef struct replay_diff {
  char field[128];   /**< "ActuatorCommand.F_c_applied", "LatchSensor.edges[2].t" */
  char recorded[96]; /**< its recorded value, as text (%.17g for a double) */
  char replayed[96]; /**< the live component's */
  const char *unit;  /**< as the IDL says ("N", "-") */
} replay_diff;

/** The short name of a type ("Docking::ActuatorCommand" -> "ActuatorCommand"). */
const char *replay_short_name(const dock_idl_struct *st);

/**
 * Compare every field of @p rec and @p live (two C samples of @p st, idlc's structs).
 * @return how many fields differ (an array element, a sequence's length or element field counts
 *         once each); the first of them in @p first when not NULL.
 */
int replay_compare(const dock_idl_struct *st, const void *rec, const void *live, replay_diff *first);

#endif
