/**
 * @file console_http.h
 * @brief dock-console's HTTP side (libmicrohttpd, one thread per connection): the web files
 *        (Open MCT and the project's plugin), the dictionary, history queries and the live stream
 *        (server-sent events). Only GET; a bad request gets a 4xx with one line of JSON saying why,
 *        and the server goes on. The routes: docs/console.md.
 */
#ifndef CONSOLE_HTTP_H
#define CONSOLE_HTTP_H

#include <limits.h>
#include <netinet/in.h>

#include "console_dict.h"
#include "console_store.h"

/** [-] samples per topic per stream batch at most (a batch every CONSOLE_STREAM_PERIOD_MS) */
#define CONSOLE_STREAM_PER_TOPIC 8
#define CONSOLE_STREAM_PERIOD_MS 50
/** [-] rows a history answer holds at most unless ?max= asks fewer (evenly spread when more) */
#define CONSOLE_HISTORY_MAX 20000

typedef struct console_http {
  struct MHD_Daemon *daemon;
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
