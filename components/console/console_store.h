/**
 * @file console_store.h
 * @brief The samples of the current run (or of a recording), one ring per topic of bounded
 *        size: the newest rows are kept, the oldest overwritten. Shared by the DDS thread (adds)
 *        and the HTTP threads (queries, the live stream), under one mutex; a condition variable
 *        wakes the streams when a sample is added.
 */
#ifndef CONSOLE_STORE_H
#define CONSOLE_STORE_H

#include <pthread.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "console_dict.h"

/** [bytes] a topic's ring by default: about 30 s of every 1 kHz topic at most. */
#define CONSOLE_RING_BYTES_DEFAULT (8u << 20)

typedef struct console_ring {
  size_t sample_size; /**< [bytes] the topic's C struct */
  size_t row_size;    /**< [bytes] int64 source stamp, then the sample */
  int64_t cap;        /**< [rows] */
  int64_t total;      /**< [rows] added since the start (the newest is total - 1) */
  unsigned char *rows;
} console_ring;

typedef struct console_store {
  pthread_mutex_t mu;
  pthread_cond_t added;
  console_ring r[CONSOLE_N_TOPICS];
  bool closing; /**< the console stops: streams end */
} console_store;

/** Rings of @p cap_rows[t] rows each (0: @p bytes / row size). @return DOCK_OK or DOCK_ERR_IO. */
int console_store_init(console_store *s, const console_dict *d, size_t bytes, const int64_t *cap_rows);
void console_store_free(console_store *s);

/** Add one sample of @p topic stamped @p src_ns [ns since 1970] and wake the streams. */
void console_store_add(console_store *s, int topic, int64_t src_ns, const void *sample);

/** Called with the mutex held for each row visited. */
typedef void (*console_row_fn)(void *ctx, int topic, int64_t index, int64_t src_ns, const void *sample);

/** Visit @p topic's rows with index in [@p from, total) (clamped to those kept), at most @p max
 *  (evenly spread when more; the newest always among them). @return the next index to ask for. */
int64_t console_store_visit(console_store *s, int topic, int64_t from, int64_t max, console_row_fn fn, void *ctx);

/** Visit @p topic's kept rows stamped in [@p from_ns, @p to_ns], at most @p max (every k-th when
 *  more, the newest in range always among them). @return how many were in range. */
int64_t console_store_range(console_store *s, int topic, int64_t from_ns, int64_t to_ns, int64_t max, console_row_fn fn,
                            void *ctx);

/** Stop: wake every stream for the last time. */
void console_store_close(console_store *s);

#endif
