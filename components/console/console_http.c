/* dock-console's HTTP side (console_http.h). */
#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <microhttpd.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdint.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "console_http.h"

/* ---- answers */

/* What a page of another origin may do with an answer: nothing. No framing (clickjacking), no
 * sniffing a JSON answer into a script, no script or connection but this console's own: the page
 * is Open MCT's bundle and the plugin, files of web/, no inline script. Open MCT's bundle compiles
 * its Vue templates at run time (new Function: 'unsafe-eval', seen refused in headless Chromium)
 * and Vue sets inline styles ('unsafe-inline' for styles only). */
#define CONSOLE_CSP                                                                                  \
  "default-src 'none'; script-src 'self' 'unsafe-eval'; style-src 'self' 'unsafe-inline'; "          \
  "img-src 'self' data: blob:; font-src 'self' data:; connect-src 'self'; worker-src 'self' blob:; " \
  "manifest-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'"

/* Every answer carries them: files, JSON, refusals and the stream. */
static void harden(struct MHD_Response *r, const char *type)
{
  MHD_add_response_header(r, "Content-Type", type);
  MHD_add_response_header(r, "X-Content-Type-Options", "nosniff");
  MHD_add_response_header(r, "Content-Security-Policy", CONSOLE_CSP);
  MHD_add_response_header(r, "X-Frame-Options", "DENY");
  MHD_add_response_header(r, "Referrer-Policy", "no-referrer");
  MHD_add_response_header(r, "Cross-Origin-Resource-Policy", "same-origin");
  MHD_add_response_header(r, "Cross-Origin-Opener-Policy", "same-origin");
}

static enum MHD_Result answer(struct MHD_Connection *c, unsigned status, const char *type, char *body)
{
  struct MHD_Response *r = MHD_create_response_from_buffer(strlen(body), body, MHD_RESPMEM_MUST_FREE);
  if (r == NULL) {
    free(body);
    return MHD_NO;
  }
  harden(r, type);
  MHD_add_response_header(r, "Cache-Control", "no-store");
  enum MHD_Result ok = MHD_queue_response(c, status, r);
  MHD_destroy_response(r);
  return ok;
}

static enum MHD_Result answer_json(struct MHD_Connection *c, unsigned status, cJSON *j)
{
  char *body = cJSON_PrintUnformatted(j);
  cJSON_Delete(j);
  if (body == NULL) return MHD_NO;
  return answer(c, status, "application/json", body);
}

static enum MHD_Result refuse(struct MHD_Connection *c, unsigned status, const char *why)
{
  cJSON *j = cJSON_CreateObject();
  cJSON_AddStringToObject(j, "error", why);
  return answer_json(c, status, j);
}

/* ---- the guard (console_guard.h): the connection table, kept by MHD's callbacks */

static int64_t mono_ns(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

/* The table slot of @p c, -1 if none (stored + 1 in its socket context: NULL is "none"). */
static int slot_of(struct MHD_Connection *c)
{
  const union MHD_ConnectionInfo *i = MHD_get_connection_info(c, MHD_CONNECTION_INFO_SOCKET_CONTEXT);
  return i != NULL && i->socket_context != NULL ? (int)(intptr_t)i->socket_context - 1 : -1;
}

/* Close slot @p i's connection, under h->mu: its socket is shut down, MHD's thread of it sees the
 * end and closes it. The slot is freed in MHD_CONNECTION_NOTIFY_CLOSED, which MHD calls before it
 * closes the descriptor: the one shut down here is never another connection's. */
static void shut(console_http *h, int i)
{
  if (i >= 0) shutdown(h->conns.c[i].fd, SHUT_RDWR);
}

static void set_state(console_http *h, struct MHD_Connection *c, console_conn_state st)
{
  pthread_mutex_lock(&h->mu);
  console_conns_set(&h->conns, slot_of(c), st, mono_ns());
  pthread_mutex_unlock(&h->mu);
}

/* A new connection (the listening thread, before MHD_CONNECTION_NOTIFY_STARTED of it). */
static enum MHD_Result on_accept(void *cls, const struct sockaddr *addr, socklen_t len)
{
  console_http *h = cls;
  uint32_t client = 0;
  if (addr->sa_family == AF_INET && len >= (socklen_t)sizeof(struct sockaddr_in))
    client = ((const struct sockaddr_in *)(const void *)addr)->sin_addr.s_addr;
  int ev = -1;
  pthread_mutex_lock(&h->mu);
  bool ok = !h->stopping && console_conns_admit(&h->conns, client, mono_ns(), &ev);
  shut(h, ev);
  h->counts.displaced += ev >= 0;
  h->counts.refused += !ok;
  pthread_mutex_unlock(&h->mu);
  return ok ? MHD_YES : MHD_NO;
}

static void on_connection(void *cls, struct MHD_Connection *c, void **socket_context, enum MHD_ConnectionNotificationCode code)
{
  console_http *h = cls;
  if (code == MHD_CONNECTION_NOTIFY_CLOSED) {
    pthread_mutex_lock(&h->mu);
    console_conns_remove(&h->conns, (int)(intptr_t)*socket_context - 1);
    *socket_context = NULL; /* a late callback of this connection finds no slot */
    pthread_mutex_unlock(&h->mu);
    return;
  }
  const union MHD_ConnectionInfo *fd = MHD_get_connection_info(c, MHD_CONNECTION_INFO_CONNECTION_FD);
  const union MHD_ConnectionInfo *from = MHD_get_connection_info(c, MHD_CONNECTION_INFO_CLIENT_ADDRESS);
  uint32_t client = 0;
  if (from != NULL && from->client_addr->sa_family == AF_INET)
    client = ((const struct sockaddr_in *)(const void *)from->client_addr)->sin_addr.s_addr;
  pthread_mutex_lock(&h->mu);
  int i = fd != NULL ? console_conns_add(&h->conns, client, fd->connect_fd, mono_ns()) : -1;
  pthread_mutex_unlock(&h->mu);
  *socket_context = (void *)(intptr_t)(i + 1);
  if (i < 0 && fd != NULL) shutdown(fd->connect_fd, SHUT_RDWR); /* never a connection the guard does not see */
}

/* A request answered: the connection waits for the next one (kept alive), on the request clock again. */
static void on_completed(void *cls, struct MHD_Connection *c, void **con_cls, enum MHD_RequestTerminationCode code)
{
  (void)con_cls;
  (void)code;
  set_state(cls, c, CONSOLE_CONN_WAITING);
}

/* Every 100 ms: the connections that have waited too long for their request are closed. */
static void *reap(void *arg)
{
  console_http *h = arg;
  const struct timespec nap = {0, 100000000L};
  for (;;) {
    int out[CONSOLE_CONN_SLOTS];
    pthread_mutex_lock(&h->mu);
    bool stop = h->stopping;
    int n = stop ? 0 : console_conns_expired(&h->conns, mono_ns(), out, CONSOLE_CONN_SLOTS);
    for (int k = 0; k < n; k++) shut(h, out[k]);
    h->counts.timed_out += n;
    pthread_mutex_unlock(&h->mu);
    if (stop) return NULL;
    nanosleep(&nap, NULL);
  }
}

/* ---- the web files */

static const char *content_type(const char *path)
{
  static const char *const types[][2] = {{".html", "text/html; charset=utf-8"},
                                         {".js", "text/javascript"},
                                         {".css", "text/css"},
                                         {".json", "application/json"},
                                         {".png", "image/png"},
                                         {".svg", "image/svg+xml"},
                                         {".woff", "font/woff"},
                                         {".woff2", "font/woff2"},
                                         {".ttf", "font/ttf"},
                                         {".ico", "image/x-icon"}};
  const char *dot = strrchr(path, '.');
  for (size_t i = 0; dot != NULL && i < sizeof types / sizeof types[0]; i++)
    if (strcmp(dot, types[i][0]) == 0) return types[i][1];
  return "application/octet-stream";
}

/* A path of names made of [A-Za-z0-9._-], none starting with '.': never outside the web root. */
static bool safe_path(const char *url)
{
  if (url[0] != '/') return false;
  for (const char *p = url; *p != '\0'; p++) {
    if (*p == '/' && (p[1] == '.' || p[1] == '/')) return false;
    if (*p != '/' && *p != '.' && *p != '_' && *p != '-' && !(*p >= 'a' && *p <= 'z') && !(*p >= 'A' && *p <= 'Z') &&
        !(*p >= '0' && *p <= '9'))
      return false;
  }
  return true;
}

static enum MHD_Result serve_file(console_http *h, struct MHD_Connection *c, const char *url)
{
  if (strcmp(url, "/") == 0) url = "/index.html";
  if (!safe_path(url)) return refuse(c, MHD_HTTP_BAD_REQUEST, "a path of plain names only");
  char path[PATH_MAX + 600];
  snprintf(path, sizeof path, "%s%s", h->web_root, url);
  int fd = open(path, O_RDONLY | O_CLOEXEC);
  struct stat st;
  if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    if (fd >= 0) close(fd);
    return refuse(c, MHD_HTTP_NOT_FOUND, "no such file");
  }
  struct MHD_Response *r = MHD_create_response_from_fd((uint64_t)st.st_size, fd);
  if (r == NULL) {
    close(fd);
    return MHD_NO;
  }
  harden(r, content_type(path));
  enum MHD_Result ok = MHD_queue_response(c, MHD_HTTP_OK, r);
  MHD_destroy_response(r);
  return ok;
}

/* ---- samples as JSON */

/* {"topic": T, "utc": ms, "values": {KEY: value, ...}}: one datum per sample, every point of its topic. */
static cJSON *datum_json(const console_dict *d, int topic, int64_t src_ns, const void *sample)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "topic", console_topic_name(topic));
  cJSON_AddNumberToObject(o, "utc", (double)src_ns * 1e-6);
  cJSON *v = cJSON_AddObjectToObject(o, "values");
  for (int i = 0; i < d->n; i++)
    if (d->fields[i].topic == topic) cJSON_AddItemToObject(v, d->fields[i].key, console_field_json(&d->fields[i], sample));
  return o;
}

/* ---- history: GET /api/history?key=K&start=MS&end=MS[&max=N][&strategy=latest] */

typedef struct history {
  const console_field *f;
  cJSON *rows;
} history;

static void history_row(void *ctx, int topic, int64_t index, int64_t src_ns, const void *sample)
{
  history *q = ctx;
  (void)topic;
  (void)index;
  cJSON *o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "utc", (double)src_ns * 1e-6);
  cJSON_AddItemToObject(o, "value", console_field_json(q->f, sample));
  cJSON_AddItemToArray(q->rows, o);
}

/* A number argument: absent gives @p dflt; present, it must be all of a finite number in [lo, hi]. */
static bool number_arg(struct MHD_Connection *c, const char *name, double dflt, double lo, double hi, double *v)
{
  const char *s = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, name);
  if (s == NULL) {
    *v = dflt;
    return true;
  }
  char *end;
  errno = 0;
  *v = strtod(s, &end);
  return s[0] != '\0' && *end == '\0' && errno == 0 && isfinite(*v) && *v >= lo && *v <= hi;
}

/* [ms] the latest time a query may name (the year 2255): its nanoseconds fit an int64 */
#define CONSOLE_MAX_MS 9e12

/* [ns] of @p ms in [0, CONSOLE_MAX_MS]: whole milliseconds exactly (a double holds no 19-digit ns count exactly). */
static int64_t ms_to_ns(double ms)
{
  double whole = floor(ms);
  return (int64_t)whole * 1000000 + (int64_t)llround((ms - whole) * 1e6);
}

static enum MHD_Result serve_history(console_http *h, struct MHD_Connection *c)
{
  const char *key = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "key");
  if (key == NULL) return refuse(c, MHD_HTTP_BAD_REQUEST, "history needs key=TOPIC.FIELD");
  history q = {console_dict_find(h->dict, key), NULL};
  if (q.f == NULL) return refuse(c, MHD_HTTP_NOT_FOUND, "no such telemetry key (see /api/dictionary)");
  double start, end, max;
  if (!number_arg(c, "start", 0, 0, CONSOLE_MAX_MS, &start) || !number_arg(c, "end", CONSOLE_MAX_MS, 0, CONSOLE_MAX_MS, &end) ||
      !(start <= end))
    return refuse(c, MHD_HTTP_BAD_REQUEST, "start and end are milliseconds since 1970 in [0, 9e12], start <= end");
  if (!number_arg(c, "max", CONSOLE_HISTORY_MAX, 1, CONSOLE_HISTORY_MAX, &max) || max != floor(max))
    return refuse(c, MHD_HTTP_BAD_REQUEST, "max is an integer in [1, 20000]");
  const char *strategy = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "strategy");
  if (strategy != NULL && strcmp(strategy, "latest") == 0) max = 1;
  q.rows = cJSON_CreateArray();
  pthread_mutex_lock(&h->store->mu);
  console_store_range(h->store, q.f->topic, ms_to_ns(start), ms_to_ns(end), (int64_t)max, history_row, &q);
  pthread_mutex_unlock(&h->store->mu);
  return answer_json(c, MHD_HTTP_OK, q.rows);
}

/* GET /api/status: where the samples come from, how many of each topic, their time span. */
static enum MHD_Result serve_status(console_http *h, struct MHD_Connection *c)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "source", h->source);
  cJSON *n = cJSON_AddObjectToObject(o, "samples");
  int64_t first = 0, last = 0;
  pthread_mutex_lock(&h->store->mu);
  for (int t = 0; t < CONSOLE_N_TOPICS; t++) {
    const console_ring *r = &h->store->r[t];
    cJSON_AddNumberToObject(n, console_topic_name(t), (double)r->total);
    for (int64_t i = r->total > r->cap ? r->total - r->cap : 0; i < r->total; i++) {
      int64_t ns;
      memcpy(&ns, r->rows + (size_t)(i % r->cap) * r->row_size, sizeof ns);
      if (first == 0 || ns < first) first = ns;
      if (ns > last) last = ns;
    }
  }
  pthread_mutex_unlock(&h->store->mu);
  cJSON_AddNumberToObject(o, "utc_first", (double)first * 1e-6);
  cJSON_AddNumberToObject(o, "utc_last", (double)last * 1e-6);
  cJSON *k = cJSON_AddObjectToObject(o, "connections");
  pthread_mutex_lock(&h->mu);
  console_http_counts n_ = h->counts;
  int open_ = console_conns_count(&h->conns, false, 0);
  pthread_mutex_unlock(&h->mu);
  cJSON_AddNumberToObject(k, "open", open_);
  cJSON_AddNumberToObject(k, "displaced", (double)n_.displaced);
  cJSON_AddNumberToObject(k, "timed_out", (double)n_.timed_out);
  cJSON_AddNumberToObject(k, "streams_displaced", (double)n_.streams_displaced);
  cJSON_AddNumberToObject(k, "refused", (double)n_.refused);
  cJSON_AddNumberToObject(k, "foreign_host", (double)n_.foreign_host);
  return answer_json(c, MHD_HTTP_OK, o);
}

/* ---- the live stream: GET /api/events (text/event-stream) */

typedef struct stream {
  console_http *h;
  int64_t next[CONSOLE_N_TOPICS];
  cJSON *batch;
  char *text;
  size_t len, off;
} stream;

static void stream_row(void *ctx, int topic, int64_t index, int64_t src_ns, const void *sample)
{
  stream *s = ctx;
  (void)index;
  cJSON_AddItemToArray(s->batch, datum_json(s->h->dict, topic, src_ns, sample));
}

static bool stream_has_new(const stream *s)
{
  for (int t = 0; t < CONSOLE_N_TOPICS; t++)
    if (s->h->store->r[t].total > s->next[t]) return true;
  return false;
}

/* The next event: the samples added since the last (at most CONSOLE_STREAM_PER_TOPIC a topic, the
 * newest always among them), or a comment line after 1 s without any. @return false at the end. */
static bool stream_next(stream *s)
{
  console_store *st = s->h->store;
  struct timespec until;
  clock_gettime(CLOCK_REALTIME, &until);
  until.tv_sec += 1;
  pthread_mutex_lock(&st->mu);
  while (!st->closing && !stream_has_new(s))
    if (pthread_cond_timedwait(&st->added, &st->mu, &until) == ETIMEDOUT) break;
  bool closing = st->closing;
  s->batch = cJSON_CreateArray();
  for (int t = 0; t < CONSOLE_N_TOPICS && !closing; t++)
    s->next[t] = console_store_visit(st, t, s->next[t], CONSOLE_STREAM_PER_TOPIC, stream_row, s);
  pthread_mutex_unlock(&st->mu);
  free(s->text);
  s->text = NULL;
  if (!closing && cJSON_GetArraySize(s->batch) > 0) {
    char *json = cJSON_PrintUnformatted(s->batch);
    size_t n = json != NULL ? strlen(json) + 9 : 0;
    s->text = json != NULL ? malloc(n) : NULL;
    if (s->text != NULL) snprintf(s->text, n, "data: %s\n\n", json);
    free(json);
  } else if (!closing) {
    s->text = strdup(": nothing new\n\n");
  }
  cJSON_Delete(s->batch);
  s->len = s->text ? strlen(s->text) : 0;
  s->off = 0;
  return !closing && s->text != NULL;
}

static ssize_t stream_read(void *cls, uint64_t pos, char *buf, size_t max)
{
  stream *s = cls;
  (void)pos;
  if (s->off == s->len) {
    if (s->text != NULL) {
      struct timespec nap = {0, CONSOLE_STREAM_PERIOD_MS * 1000000L}; /* the stream's rate: a batch per period */
      nanosleep(&nap, NULL);
    }
    if (!stream_next(s)) return MHD_CONTENT_READER_END_OF_STREAM;
  }
  size_t n = s->len - s->off < max ? s->len - s->off : max;
  memcpy(buf, s->text + s->off, n);
  s->off += n;
  return (ssize_t)n;
}

static void stream_free(void *cls)
{
  stream *s = cls;
  free(s->text);
  free(s);
}

static enum MHD_Result serve_events(console_http *h, struct MHD_Connection *c)
{
  stream *s = calloc(1, sizeof *s);
  if (s == NULL) return MHD_NO;
  s->h = h;
  pthread_mutex_lock(&h->mu); /* CONSOLE_MAX_STREAMS at most: the oldest beyond them ends */
  int ev = console_conns_stream(&h->conns, slot_of(c), mono_ns());
  shut(h, ev);
  h->counts.streams_displaced += ev >= 0;
  pthread_mutex_unlock(&h->mu);
  pthread_mutex_lock(&h->store->mu);
  for (int t = 0; t < CONSOLE_N_TOPICS; t++) s->next[t] = h->store->r[t].total; /* from now: the past is history's */
  pthread_mutex_unlock(&h->store->mu);
  struct MHD_Response *r = MHD_create_response_from_callback(MHD_SIZE_UNKNOWN, 64 * 1024, stream_read, s, stream_free);
  if (r == NULL) {
    free(s);
    return MHD_NO;
  }
  harden(r, "text/event-stream");
  MHD_add_response_header(r, "Cache-Control", "no-store");
  enum MHD_Result ok = MHD_queue_response(c, MHD_HTTP_OK, r);
  MHD_destroy_response(r);
  return ok;
}

/* ---- the request */

#define CONSOLE_MAX_URL 512
static int request_marker;   /* a request's first call */
static int request_had_body; /* ... a request that sent a body: refused */

static enum MHD_Result on_request(void *cls, struct MHD_Connection *c, const char *url, const char *method, const char *version,
                                  const char *upload, size_t *upload_size, void **con_cls)
{
  console_http *h = cls;
  (void)version;
  (void)upload;
  if (*con_cls == NULL) { /* the headers are in: no request clock any more */
    *con_cls = &request_marker;
    set_state(h, c, CONSOLE_CONN_BUSY);
    return MHD_YES;
  }
  if (*upload_size != 0) {
    *upload_size = 0;
    *con_cls = &request_had_body;
    return MHD_YES;
  }
  /* a page of another origin that rebinds its name to 127.0.0.1 still sends its own name */
  if (!console_host_allowed(MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_HOST), h->listen_addr,
                            h->listen_port)) {
    pthread_mutex_lock(&h->mu);
    h->counts.foreign_host++;
    pthread_mutex_unlock(&h->mu);
    return refuse(c, MHD_HTTP_MISDIRECTED_REQUEST,
                  "the Host header does not name this console (127.0.0.1:PORT, "
                  "localhost:PORT, [::1]:PORT or its --listen address)");
  }
  if (strcmp(method, "GET") != 0 && strcmp(method, "HEAD") != 0)
    return refuse(c, MHD_HTTP_METHOD_NOT_ALLOWED, "the console is read-only: GET only");
  if (*con_cls == &request_had_body) return refuse(c, MHD_HTTP_CONTENT_TOO_LARGE, "a GET takes no body");
  if (strlen(url) > CONSOLE_MAX_URL) return refuse(c, MHD_HTTP_URI_TOO_LONG, "path longer than 512 bytes");
  if (strcmp(url, "/api/dictionary") == 0) return answer_json(c, MHD_HTTP_OK, console_dict_json(h->dict, h->source));
  if (strcmp(url, "/api/history") == 0) return serve_history(h, c);
  if (strcmp(url, "/api/status") == 0) return serve_status(h, c);
  if (strcmp(url, "/api/events") == 0) return serve_events(h, c);
  if (strncmp(url, "/api/", 5) == 0) return refuse(c, MHD_HTTP_NOT_FOUND, "no such API (dictionary, history, status, events)");
  return serve_file(h, c, url);
}

int console_parse_listen(const char *text, struct sockaddr_in *sa, dock_error *err)
{
  memset(sa, 0, sizeof *sa);
  sa->sin_family = AF_INET;
  const char *colon = strrchr(text, ':');
  char addr[64];
  if (colon == NULL || colon == text || (size_t)(colon - text) >= sizeof addr)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--listen '%s': expected ADDR:PORT, e.g. 127.0.0.1:8090", text);
  snprintf(addr, sizeof addr, "%.*s", (int)(colon - text), text);
  char *end;
  long port = strtol(colon + 1, &end, 10);
  if (colon[1] == '\0' || *end != '\0' || port < 1 || port > 65535)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--listen '%s': the port must be an integer in [1, 65535]", text);
  if (inet_pton(AF_INET, addr, &sa->sin_addr) != 1)
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "--listen '%s': '%s' is not a numeric IPv4 address", text, addr);
  sa->sin_port = htons((uint16_t)port);
  return DOCK_OK;
}

int console_http_start(console_http *h, const struct sockaddr_in *sa, dock_error *err)
{
  pthread_mutex_init(&h->mu, NULL);
  console_conns_init(&h->conns);
  h->listen_addr = sa->sin_addr.s_addr;
  h->listen_port = ntohs(sa->sin_port);
  /* MHD's own limit is the table's: a connection displaced but still closing keeps its slot */
  h->daemon = MHD_start_daemon(
      MHD_USE_THREAD_PER_CONNECTION | MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_ERROR_LOG, ntohs(sa->sin_port), on_accept, h,
      on_request, h, MHD_OPTION_SOCK_ADDR, sa, MHD_OPTION_CONNECTION_LIMIT, (unsigned)CONSOLE_CONN_SLOTS,
      MHD_OPTION_CONNECTION_TIMEOUT, (unsigned)CONSOLE_IDLE_TIMEOUT_S, MHD_OPTION_CONNECTION_MEMORY_LIMIT, (size_t)(32 * 1024),
      MHD_OPTION_NOTIFY_CONNECTION, on_connection, h, MHD_OPTION_NOTIFY_COMPLETED, on_completed, h, MHD_OPTION_END);
  char a[INET_ADDRSTRLEN];
  inet_ntop(AF_INET, &sa->sin_addr, a, sizeof a);
  if (h->daemon == NULL)
    return dock_fail(err, DOCK_ERR_IO, "cannot listen on %s:%u (in use, or not an address of this host)", a,
                     (unsigned)ntohs(sa->sin_port));
  if (pthread_create(&h->reaper, NULL, reap, h) != 0) {
    MHD_stop_daemon(h->daemon);
    h->daemon = NULL;
    return dock_fail(err, DOCK_ERR_IO, "cannot start the connection reaper of %s:%u", a, (unsigned)ntohs(sa->sin_port));
  }
  h->reaper_running = true;
  return DOCK_OK;
}

void console_http_stop(console_http *h)
{
  pthread_mutex_lock(&h->mu);
  h->stopping = true;
  pthread_mutex_unlock(&h->mu);
  if (h->reaper_running) pthread_join(h->reaper, NULL);
  h->reaper_running = false;
  console_store_close(h->store);
  if (h->daemon != NULL) MHD_stop_daemon(h->daemon);
  h->daemon = NULL;
}
