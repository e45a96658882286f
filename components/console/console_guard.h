/**
 * @file console_guard.h
 * @brief dock-console's admission rules against web attackers (issue 28, item 6), a pure library
 *        (no socket, no clock of its own): which connection a new one displaces, which ones have
 *        waited too long for their request, which stream a new stream displaces, and which `Host`
 *        headers name this console. console_http.c applies them (it shuts the sockets down).
 *
 * A connection is WAITING (for its request's headers: just connected, or kept alive after an
 * answer), BUSY (a request being answered) or STREAM (the live stream). Held connections never
 * lock a new client out: a new connection beyond the limits displaces the oldest WAITING one
 * (the client's own when the client is at its limit), else the oldest STREAM, else a BUSY one
 * answering for longer than CONSOLE_BUSY_EVICT_NS; a WAITING connection is closed after
 * CONSOLE_REQUEST_TIMEOUT_NS however slowly it trickles its headers. docs/console.md, "Hardening".
 */
#ifndef CONSOLE_GUARD_H
#define CONSOLE_GUARD_H

#include <stdbool.h>
#include <stdint.h>

/** [-] connections at once, every client together */
#define CONSOLE_MAX_CONNECTIONS 64
/** [-] connections at once from one client address */
#define CONSOLE_MAX_PER_CLIENT 48
/** [-] live streams at once (each a thread that writes every 50 ms) */
#define CONSOLE_MAX_STREAMS 16
/** [-] slots beyond the limits: displaced connections still closing */
#define CONSOLE_CONN_SLACK 16
#define CONSOLE_CONN_SLOTS (CONSOLE_MAX_CONNECTIONS + CONSOLE_CONN_SLACK)
/** [ns] from the connection (or the end of the previous answer) to the request's complete headers */
#define CONSOLE_REQUEST_TIMEOUT_NS 5000000000LL
/** [ns] a BUSY connection answering longer than this may be displaced when nothing else can */
#define CONSOLE_BUSY_EVICT_NS 2000000000LL

typedef enum console_conn_state {
  CONSOLE_CONN_FREE = 0, /**< the slot is unused */
  CONSOLE_CONN_WAITING,  /**< waiting for a request's headers */
  CONSOLE_CONN_BUSY,     /**< answering a request */
  CONSOLE_CONN_STREAM    /**< serving the live stream */
} console_conn_state;

typedef struct console_conn {
  console_conn_state state;
  uint32_t client;  /**< [-] the client's IPv4 address (network order): what "per client" counts */
  int fd;           /**< [-] the socket, for the caller to shut down (never used here) */
  int64_t since_ns; /**< [ns] monotonic: when it entered its state */
  bool evicted;     /**< displaced or timed out: closing, counted in no limit */
} console_conn;

typedef struct console_conns {
  console_conn c[CONSOLE_CONN_SLOTS];
} console_conns;

/** Empty the table. */
void console_conns_init(console_conns *t);

/** A new connection from @p client at @p now_ns: @return true when admitted; @p evict is the slot
 *  it displaces (already marked evicted; its socket is the caller's to shut down), or -1. Refused
 *  only when every connection that counts is BUSY and young, or no slot is free. */
bool console_conns_admit(console_conns *t, uint32_t client, int64_t now_ns, int *evict);

/** Record an admitted connection, WAITING. @return its slot, or -1 when no slot is free. */
int console_conns_add(console_conns *t, uint32_t client, int fd, int64_t now_ns);

/** Slot @p i enters @p state at @p now_ns (a slot out of range or free is ignored). */
void console_conns_set(console_conns *t, int i, console_conn_state state, int64_t now_ns);

/** Slot @p i becomes a STREAM: @return the slot of the oldest stream it displaces when
 *  CONSOLE_MAX_STREAMS are already open (marked evicted), or -1. */
int console_conns_stream(console_conns *t, int i, int64_t now_ns);

/** The WAITING connections past CONSOLE_REQUEST_TIMEOUT_NS at @p now_ns: marked evicted, their
 *  slots written to @p out (at most @p max). @return how many. */
int console_conns_expired(console_conns *t, int64_t now_ns, int *out, int max);

/** Slot @p i is closed: free again. */
void console_conns_remove(console_conns *t, int i);

/** [-] connections that count against the limits (not evicted), all or of @p client only. */
int console_conns_count(const console_conns *t, bool one_client, uint32_t client);

/** Whether @p host (a request's Host header; NULL when it had none) names this console listening
 *  on @p listen_addr (IPv4, network order) port @p port: 127.0.0.1, localhost, [::1] or the listen
 *  address, each with ":PORT" (bare only when PORT is 80). Anything else, a DNS-rebinding name
 *  above all, is refused. */
bool console_host_allowed(const char *host, uint32_t listen_addr, uint16_t port);

#endif
