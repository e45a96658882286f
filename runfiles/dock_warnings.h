/**
 * @file dock_warnings.h
 * @brief What a designer should be told about a run itself (issue 15, item 5): parameters left at
 *        case F's defaults, likely unit slips, and where the run left the model's validity.
 *
 * Pure C, from the scenario and the run's loads: dock-sim prints them, and summary.json (dock-sim's
 * and the recorder's alike) lists them, so the two stay byte-identical.
 */
#ifndef DOCK_WARNINGS_H
#define DOCK_WARNINGS_H

#include "dock_loads.h"
#include "dock_params.h"

#ifdef __cplusplus
extern "C" {
#endif

#define DOCK_MAX_WARNINGS 8

typedef struct dock_warning {
  const char *code; /**< stable name: "defaults", "theta_deg_small", "U_large", "stroke_negative", ... */
  char text[240];   /**< one line for a person */
} dock_warning;

/** Fills @p w (room for DOCK_MAX_WARNINGS); @p loads may be NULL (before a run). @return how many. */
int dock_warnings(const dock_params *prm, const dock_loads *loads, dock_warning *w);

#ifdef __cplusplus
}
#endif
#endif
