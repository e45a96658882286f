/**
 * @file dock_log.h
 * @brief The bottom of the framework: one log line at a syslog level, with the sd-daemon prefix
 *        "<N>" when stderr is the journal. Knows nothing of nodes.
 */
#ifndef DOCK_LOG_H
#define DOCK_LOG_H

#include <stdarg.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Log levels, as syslog's and sd-daemon's (journalctl -p warning shows DOCK_LOG_WARNING and up). */
typedef enum dock_log_level {
  DOCK_LOG_ERR = 3,     /**< a fault: the run is hurt (FAULT raised, a component lost for good) */
  DOCK_LOG_WARNING = 4, /**< the safety policy acted or something is off (SAFE, ABORT, QoS mismatch) */
  DOCK_LOG_NOTICE = 5,  /**< noise a loaded machine makes, no fault: a deadline miss, a late command refused */
  DOCK_LOG_INFO = 6     /**< progress (dock_node_log) */
} dock_log_level;


/** One line of @p name at @p level (what dock_node_log_at prints). */
void dock_log_write(const char *name, dock_log_level level, const char *text);

/** [ns] monotonic clock. */
int64_t dock_now_ns(void);

/** One line of @p name at @p level from a printf format. */
void dock_log_vwrite(const char *name, dock_log_level level, const char *fmt, va_list ap);

#ifdef __cplusplus
}
#endif
#endif
