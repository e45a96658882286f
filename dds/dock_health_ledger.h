/**
 * @file dock_health_ledger.h
 * @brief The latest ComponentHealth of each writer, as a pure library: no DDS call, no clock, no
 *        I/O. Tested beside it (test_dock_health_ledger.c).
 *
 * Why: a reader's history is one per instance, and every sample naming a component of a docking
 * is one instance (the keys are docking and component). Kept 8 deep there, eight samples from
 * anyone naming dock-impedance push the real dock-impedance's RUNNING out before the start gate
 * reads it: the start is denied. The executor's health reader is therefore KEEP_ALL and emptied
 * into this ledger at every reading: one entry per writer and component that it names, each with
 * its newest sample, so no writer can push out another's. Judged from here: the start gate (every
 * entry, each poll), the role binding (dock_exec_bind.c) and the loop (the fresh entries).
 * Memory: one entry per (writer, component) ever heard, no bound (as the binding's memory of
 * writers: each writer is an endpoint that discovery has already paid for); a failed allocation
 * fails closed (the new writer is not noted, and says nothing for anyone).
 */
#ifndef DOCK_HEALTH_LEDGER_H
#define DOCK_HEALTH_LEDGER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "docking.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct dock_health_entry {
  uint64_t writer;              /**< the writer's instance handle (its publication handle) */
  Docking_ComponentHealth last; /**< its newest sample naming last.component */
  bool fresh;                   /**< noted since it was last judged */
} dock_health_entry;

typedef struct dock_health_ledger {
  dock_health_entry *e; /**< the entries, in the order first heard */
  size_t n, cap;        /**< [-] used, allocated */
  size_t n_fresh;       /**< [-] entries with fresh set */
  bool full;            /**< an allocation failed: new writers are no longer noted */
} dock_health_ledger;

/** Note @p h from @p writer: it replaces that writer's entry for h->component (fresh again), or
 * is added. @return DOCK_OK, or DOCK_ERR_IO when the ledger could not grow (not noted). */
int dock_health_ledger_note(dock_health_ledger *l, uint64_t writer, const Docking_ComponentHealth *h);

/** Mark entry @p i judged (not fresh). */
void dock_health_ledger_judged(dock_health_ledger *l, size_t i);

/** Free the entries; the ledger is empty and usable again. */
void dock_health_ledger_fini(dock_health_ledger *l);

#ifdef __cplusplus
}
#endif
#endif
