/* One process: dock-explore (explore_ranks.h). */
#include "explore_ranks.h"

const char EXPLORE_PROG[] = "dock-explore";

void explore_ranks_init(int *argc, char ***argv, explore_ranks *r)
{
  (void)argc;
  (void)argv;
  r->rank = 0;
  r->nranks = 1;
}

int explore_ranks_default_threads(void) { return dock_explore_cores(); }
dock_exchange_fn explore_ranks_exchange(void) { return NULL; }
void explore_ranks_finish(void) {}
void explore_ranks_abort(int status) { (void)status; }
