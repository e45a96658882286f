/**
 * @file dock_status.h
 * @brief Status codes shared by every library of the project.
 *
 * Functions return DOCK_OK (0) on success and a negative code on failure, as
 * Cyclone DDS's own API does. A function that fails also fills a dock_error
 * (when it takes one) with one human-readable line naming what was wrong.
 * DOCK_STOPPED is no failure: the work was stopped on request (a signal) before its end,
 * and what it finished is valid (a study writes it; dock-explore exits 130).
 */
#ifndef DOCK_STATUS_H
#define DOCK_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum dock_status {
  DOCK_OK = 0,
  DOCK_ERR_BAD_PARAM = -1, /**< a parameter is unknown, malformed or out of its range */
  DOCK_ERR_IO = -2,        /**< a file could not be opened, read or written */
  DOCK_ERR_NUMERIC = -3,   /**< a numerical procedure failed (singular matrix, no root) */
  DOCK_ERR_STATE = -4,     /**< a call made in the wrong state (e.g. step after the run ended) */
  DOCK_ERR_BAD_INPUT = -5, /**< an input sample is NaN, infinite or out of range */
  DOCK_STOPPED = -6        /**< stopped on request before the end; the finished part is valid */
} dock_status;

/** One line of diagnostic text that travels with a failing status. */
typedef struct dock_error {
  char msg[320];
} dock_error;

/** Fill @p err (if not NULL) printf-style; returns @p status so callers can `return dock_fail(...)`. */
int dock_fail(dock_error *err, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/** Name of a status code, for logs. */
const char *dock_status_name(int status);

#ifdef __cplusplus
}
#endif
#endif
