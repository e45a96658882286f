/* dock-console's admission rules (console_guard.h). */
#include "console_guard.h"

#include <arpa/inet.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

void console_conns_init(console_conns *t) { memset(t, 0, sizeof *t); }

static bool counts(const console_conn *c) { return c->state != CONSOLE_CONN_FREE && !c->evicted; }

int console_conns_count(const console_conns *t, bool one_client, uint32_t client)
{
  int n = 0;
  for (int i = 0; i < CONSOLE_CONN_SLOTS; i++)
    if (counts(&t->c[i]) && (!one_client || t->c[i].client == client)) n++;
  return n;
}

static int free_slot(const console_conns *t)
{
  for (int i = 0; i < CONSOLE_CONN_SLOTS; i++)
    if (t->c[i].state == CONSOLE_CONN_FREE) return i;
  return -1;
}

/* The oldest counted connection in @p state (of @p client when @p one_client), answering for at
 * least @p min_age_ns; -1 if none. */
static int oldest(const console_conns *t, console_conn_state state, bool one_client, uint32_t client, int64_t now_ns,
                  int64_t min_age_ns)
{
  int best = -1;
  for (int i = 0; i < CONSOLE_CONN_SLOTS; i++) {
    const console_conn *c = &t->c[i];
    if (!counts(c) || c->state != state || (one_client && c->client != client) || now_ns - c->since_ns < min_age_ns) continue;
    if (best < 0 || c->since_ns < t->c[best].since_ns) best = i;
  }
  return best;
}

/* Whom a new connection displaces: the idle first (they hold a slot for nothing), then a stream
 * (its page reconnects by itself), then an answer that has taken long; never a fresh answer. */
static int victim(const console_conns *t, bool one_client, uint32_t client, int64_t now_ns)
{
  int v = oldest(t, CONSOLE_CONN_WAITING, one_client, client, now_ns, 0);
  if (v < 0) v = oldest(t, CONSOLE_CONN_STREAM, one_client, client, now_ns, 0);
  if (v < 0) v = oldest(t, CONSOLE_CONN_BUSY, one_client, client, now_ns, CONSOLE_BUSY_EVICT_NS);
  return v;
}

bool console_conns_admit(console_conns *t, uint32_t client, int64_t now_ns, int *evict)
{
  *evict = -1;
  if (free_slot(t) < 0) return false;
  bool client_full = console_conns_count(t, true, client) >= CONSOLE_MAX_PER_CLIENT;
  bool all_full = console_conns_count(t, false, 0) >= CONSOLE_MAX_CONNECTIONS;
  if (!client_full && !all_full) return true;
  int v = victim(t, client_full, client, now_ns);
  if (v < 0) return false;
  t->c[v].evicted = true;
  *evict = v;
  return true;
}

int console_conns_add(console_conns *t, uint32_t client, int fd, int64_t now_ns)
{
  int i = free_slot(t);
  if (i >= 0) t->c[i] = (console_conn){CONSOLE_CONN_WAITING, client, fd, now_ns, false};
  return i;
}

void console_conns_set(console_conns *t, int i, console_conn_state state, int64_t now_ns)
{
  if (i < 0 || i >= CONSOLE_CONN_SLOTS || t->c[i].state == CONSOLE_CONN_FREE || state == CONSOLE_CONN_FREE) return;
  t->c[i].state = state;
  t->c[i].since_ns = now_ns;
}

int console_conns_stream(console_conns *t, int i, int64_t now_ns)
{
  if (i < 0 || i >= CONSOLE_CONN_SLOTS || t->c[i].state == CONSOLE_CONN_FREE) return -1;
  int n = 0;
  for (int k = 0; k < CONSOLE_CONN_SLOTS; k++)
    if (k != i && counts(&t->c[k]) && t->c[k].state == CONSOLE_CONN_STREAM) n++;
  int v = n >= CONSOLE_MAX_STREAMS ? oldest(t, CONSOLE_CONN_STREAM, false, 0, now_ns, 0) : -1;
  if (v == i) v = -1; /* cannot happen: i is not a stream yet */
  if (v >= 0) t->c[v].evicted = true;
  console_conns_set(t, i, CONSOLE_CONN_STREAM, now_ns);
  return v;
}

int console_conns_expired(console_conns *t, int64_t now_ns, int *out, int max)
{
  int n = 0;
  for (int i = 0; i < CONSOLE_CONN_SLOTS && n < max; i++) {
    console_conn *c = &t->c[i];
    if (!counts(c) || c->state != CONSOLE_CONN_WAITING || now_ns - c->since_ns < CONSOLE_REQUEST_TIMEOUT_NS) continue;
    c->evicted = true;
    out[n++] = i;
  }
  return n;
}

void console_conns_remove(console_conns *t, int i)
{
  if (i >= 0 && i < CONSOLE_CONN_SLOTS) t->c[i] = (console_conn){0};
}

/* ---- Host */

/* @p host is NAME:PORT, or NAME alone when the port is HTTP's own 80 (a browser omits it then). */
static bool host_is(const char *host, const char *name, uint16_t port)
{
  char want[80];
  snprintf(want, sizeof want, "%s:%u", name, (unsigned)port);
  return strcasecmp(host, want) == 0 || (port == 80 && strcasecmp(host, name) == 0);
}

bool console_host_allowed(const char *host, uint32_t listen_addr, uint16_t port)
{
  if (host == NULL || strlen(host) > 64) return false;
  char listen[INET_ADDRSTRLEN] = "";
  struct in_addr a = {.s_addr = listen_addr};
  if (listen_addr != htonl(INADDR_ANY)) inet_ntop(AF_INET, &a, listen, sizeof listen);
  return host_is(host, "127.0.0.1", port) || host_is(host, "localhost", port) || host_is(host, "[::1]", port) ||
         (listen[0] != '\0' && host_is(host, listen, port));
}
