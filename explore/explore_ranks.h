/**
 * @file explore_ranks.h
 * @brief The processes a study runs on: this one alone (explore_solo.c, dock-explore) or MPI
 *        ranks (explore_mpi.c, dock-explore-mpi). The driver is the same program either way.
 *
 * The options are read before explore_ranks_init, so --help and bad input end before MPI exists
 * (Open MPI keeps allocations to the end of a process, which the sanitizer build's leak check
 * would count).
 */
#ifndef EXPLORE_RANKS_H
#define EXPLORE_RANKS_H

#include "dock_explore.h"

typedef struct explore_ranks {
  int rank, nranks;
} explore_ranks;

/** The program's name: dock-explore or dock-explore-mpi. */
extern const char EXPLORE_PROG[];
/** Start (MPI_Init) and learn this process's rank. */
void explore_ranks_init(int *argc, char ***argv, explore_ranks *r);
/** Worker threads per process when --threads is not given: all cores, or 1 per MPI rank. */
int explore_ranks_default_threads(void);
/** The exchange of every rank's results (dock_parallel.exchange), or NULL for one process. */
dock_exchange_fn explore_ranks_exchange(void);
/** End cleanly (MPI_Finalize), every rank. */
void explore_ranks_finish(void);
/** End every rank after a failure on this one (MPI_Abort); returns for one process. */
void explore_ranks_abort(int status);

#endif
