/* MPI ranks: dock-explore-mpi (explore_ranks.h). Rank r computes the indices i with i % nranks == r;
 * after each parallel phase every rank broadcasts its slots, so all ranks hold every result. */
#include "explore_ranks.h"

#include <mpi.h>
#include <stdlib.h>
#include <string.h>

const char EXPLORE_PROG[] = "dock-explore-mpi";

/** MPI counts are int: broadcasts go in chunks of at most 1 GiB. */
#define CHUNK_BYTES ((size_t)1 << 30)

void explore_ranks_init(int *argc, char ***argv, explore_ranks *r)
{
  MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &r->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &r->nranks);
}

int explore_ranks_default_threads(void) { return 1; }

/* Rank @p from's slots (and done flags), broadcast from it, copied into @p slots and @p done. */
static int from_rank(int from, int rank, int nranks, unsigned char *tmp, void *slots, unsigned char *done, long n,
                     size_t slot_size, dock_error *err)
{
  size_t bytes = (size_t)n * slot_size, total = bytes + (size_t)n;
  if (from == rank) {
    memcpy(tmp, slots, bytes);
    memcpy(tmp + bytes, done, (size_t)n);
  }
  for (size_t off = 0; off < total; off += CHUNK_BYTES) {
    size_t len = total - off < CHUNK_BYTES ? total - off : CHUNK_BYTES;
    if (MPI_Bcast(tmp + off, (int)len, MPI_BYTE, from, MPI_COMM_WORLD) != MPI_SUCCESS)
      return dock_fail(err, DOCK_ERR_IO, "MPI_Bcast failed");
  }
  if (from != rank)
    for (long i = from; i < n; i += nranks) {
      memcpy((unsigned char *)slots + (size_t)i * slot_size, tmp + (size_t)i * slot_size, slot_size);
      done[i] = tmp[bytes + (size_t)i];
    }
  return DOCK_OK;
}

static int mpi_exchange(void *user, void *slots, unsigned char *done, long n, size_t slot_size, dock_error *err)
{
  (void)user;
  int rank, nranks;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
  unsigned char *tmp = malloc((size_t)n * slot_size + (size_t)n);
  if (tmp == NULL) return dock_fail(err, DOCK_ERR_IO, "out of memory gathering results");
  int rc = DOCK_OK;
  for (int r = 0; r < nranks && rc == DOCK_OK; r++) rc = from_rank(r, rank, nranks, tmp, slots, done, n, slot_size, err);
  free(tmp);
  return rc;
}

dock_exchange_fn explore_ranks_exchange(void) { return mpi_exchange; }
void explore_ranks_finish(void) { MPI_Finalize(); }
void explore_ranks_abort(int status) { MPI_Abort(MPI_COMM_WORLD, status); }
