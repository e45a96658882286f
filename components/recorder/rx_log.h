/**
 * @file rx_log.h
 * @brief A CSV file of what arrived and when, kept in memory and written whole at the end (never
 *        half-written): the recorder's own arrival times, so that the fault tests can judge the
 *        plant from outside it (tests/deploy/loss_realtime.sh).
 */
#ifndef RX_LOG_H
#define RX_LOG_H

#include <stddef.h>

#include "dock_status.h"

typedef struct rx_log {
  char *text;
  size_t len, cap;
} rx_log;

/** Start with the header line @p header. @return DOCK_OK or DOCK_ERR_IO (out of memory). */
int rx_log_init(rx_log *l, const char *header);
/** Append one line (printf-style, without the newline). @return DOCK_OK or DOCK_ERR_IO. */
int rx_log_add(rx_log *l, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/** Write it to DIR/NAME atomically. */
int rx_log_write(const rx_log *l, const char *dir, const char *name, dock_error *err);
void rx_log_fini(rx_log *l);
/** Replace the log by the whole lines of the file @p path, header included (a restarted recorder
 *  keeps its predecessor's log and appends to it); no file: unchanged. */
int rx_log_load(rx_log *l, const char *path);

#endif
