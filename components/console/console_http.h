/**
 * @file console_http.h
 * @brief dock-console's HTTP side (libmicrohttpd, one thread per connection): the web files
 *        (Open MCT and the project's plugin), the dictionary, history queries and the live stream
 *        (server-sent events). Only GET; a bad request gets a 4xx with one line of JSON saying why,
 *        and the server goes on. Hardened against web pages and local clients (issue 28, item 6):
 *        the Host check (DNS rebinding), the security headers on every answer, and the admission
 *        rules of console_guard.h. The routes: docs/console.md.
 */
#ifndef CONSOLE_HTTP_H
#define CONSOLE_HTTP_H

#include <limits.h>
#include <netinet/in.h>
#include <pthread.h>

#include "console_dict.h"
#include "console_guard.h"
#include "console_store.h"

/** [-] samples per topic per stream batch at most (a batch every CONSOLE_STREAM_PERIOD_MS) */
#define CONSOLE_STREAM_PER_TOPIC 8
#define CONSOLE_STREAM_PERIOD_MS 50
/** [-] rows a history answer holds at most unless ?max= asks fewer (evenly spread when more) */
#define CONSOLE_HISTORY_MAX 20000
/** [s] a connection that moves no byte for this long is closed (libmicrohttpd's timeout) */
#define CONSOLE_IDLE_TIMEOUT_S 10

/** [-] what the guard did, for /api/status */
typedef struct console_http_counts {
  int64_t displaced;         /**< [-] connections closed to admit a newer one (idle first) */
  int64_t timed_out;         /**< [-] connections closed for want of a complete request in time */
  int64_t streams_displaced; /**< [-] live streams ended by a newer one beyond CONSOLE_MAX_STREAMS */
  int64_t refused;           /**< [-] connections refused: every slot held by a young answer */
  int64_t foreign_host;      /**< [-] requests refused for their Host header (421) */
} console_http_counts;

typedef struct console_http {
  struct MHD_Daemon *daemon;
  uint32_t listen_addr; /**< [-] IPv4, network order: the Host check's own address */
  uint16_t listen_port; /**< [-] the Host check's port */
  pthread_mutex_t mu;   /**< guards conns and counts (the listening, connection and reaper threads) */
  console_conns conns;
  console_http_counts counts;
  pthread_t reaper; /**< closes the connections that wait too long for their request */
  bool reaper_running, stopping;
  const console_dict *dict;
  console_store *store;
  char web_root[PATH_MAX];
  char source[PATH_MAX + 16]; /**< "live", or "recording DIR" */
} console_http;

/** Parse "ADDR:PORT" (a numeric IPv4 address). @return DOCK_OK or DOCK_ERR_BAD_PARAM (@p err says why). */
int console_parse_listen(const char *text, struct sockaddr_in *sa, dock_error *err);

/** Start serving on @p sa. @return DOCK_OK or DOCK_ERR_IO (@p err says why). */
int console_http_start(console_http *h, const struct sockaddr_in *sa, dock_error *err);
/** Stop: the streams end, the connections close. */
void console_http_stop(console_http *h);

#endif
