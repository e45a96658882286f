/* The latest ComponentHealth of each writer (dock_health_ledger.h). */
#include "dock_health_ledger.h"

#include <stdlib.h>

#include "dock_status.h"

static dock_health_entry *find(dock_health_ledger *l, uint64_t writer, Docking_ComponentId component)
{
  for (size_t i = 0; i < l->n; i++)
    if (l->e[i].writer == writer && l->e[i].last.component == component) return &l->e[i];
  return NULL;
}

static dock_health_entry *add(dock_health_ledger *l)
{
  if (l->full) return NULL;
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 16;
    dock_health_entry *e = realloc(l->e, cap * sizeof *e);
    if (e == NULL) {
      l->full = true;
      return NULL;
    }
    l->e = e;
    l->cap = cap;
  }
  return &l->e[l->n++];
}

int dock_health_ledger_note(dock_health_ledger *l, uint64_t writer, const Docking_ComponentHealth *h)
{
  dock_health_entry *e = find(l, writer, h->component);
  if (e == NULL) {
    if ((e = add(l)) == NULL) return DOCK_ERR_IO;
    e->writer = writer;
    e->fresh = false;
  }
  e->last = *h;
  if (!e->fresh) l->n_fresh++;
  e->fresh = true;
  return DOCK_OK;
}

void dock_health_ledger_judged(dock_health_ledger *l, size_t i)
{
  if (i >= l->n || !l->e[i].fresh) return;
  l->e[i].fresh = false;
  l->n_fresh--;
}

void dock_health_ledger_fini(dock_health_ledger *l)
{
  free(l->e);
  *l = (dock_health_ledger){.e = NULL};
}
