/* dock-console's admission rules: one test per rule and per edge of each limit. */
#include <CUnit/Basic.h>
#include <arpa/inet.h>
#include <string.h>

#include "console_guard.h"
#include "test_util.h" /* tests/core: run_suite */

#define A 0x0100007fu /* 127.0.0.1, network order on this little-endian host: only compared */
#define B 0x0200007fu
#define S 1000000000LL /* [ns] a second */

static console_conns t;

/* @p n connections of @p client, WAITING since 1 s, 2 s, ... (the first is the oldest) */
static void fill(uint32_t client, int n, int64_t t0)
{
  for (int k = 0; k < n; k++) {
    int ev;
    CU_ASSERT_FATAL(console_conns_admit(&t, client, t0 + k, &ev));
    CU_ASSERT_FATAL(console_conns_add(&t, client, 100 + k, t0 + k) >= 0);
  }
}

static void test_admits_up_to_the_per_client_limit_without_eviction(void)
{
  console_conns_init(&t);
  for (int k = 0; k < CONSOLE_MAX_PER_CLIENT; k++) {
    int ev = 7;
    CU_ASSERT_FATAL(console_conns_admit(&t, A, k, &ev));
    CU_ASSERT_EQUAL(ev, -1);
    CU_ASSERT_FATAL(console_conns_add(&t, A, k, k) == k);
  }
  CU_ASSERT_EQUAL(console_conns_count(&t, true, A), CONSOLE_MAX_PER_CLIENT);
}

static void test_client_at_its_limit_displaces_its_own_oldest_idle(void)
{
  console_conns_init(&t);
  fill(B, 2, 0);
  fill(A, CONSOLE_MAX_PER_CLIENT, 10);
  int ev;
  CU_ASSERT_FATAL(console_conns_admit(&t, A, 1000, &ev));
  CU_ASSERT_EQUAL(t.c[ev].client, A); /* not B's older ones */
  CU_ASSERT_EQUAL(t.c[ev].since_ns, 10);
  CU_ASSERT(t.c[ev].evicted);
  CU_ASSERT_EQUAL(console_conns_count(&t, true, A), CONSOLE_MAX_PER_CLIENT - 1);
}

static void test_total_limit_displaces_the_oldest_idle_of_anyone(void)
{
  console_conns_init(&t);
  fill(B, CONSOLE_MAX_CONNECTIONS - CONSOLE_MAX_PER_CLIENT + 1, 0);
  fill(A, CONSOLE_MAX_PER_CLIENT - 1, 100);
  CU_ASSERT_EQUAL(console_conns_count(&t, false, 0), CONSOLE_MAX_CONNECTIONS);
  int ev;
  CU_ASSERT_FATAL(console_conns_admit(&t, A, 1000, &ev));
  CU_ASSERT_EQUAL(t.c[ev].client, B);
  CU_ASSERT_EQUAL(t.c[ev].since_ns, 0);
}

static void test_busy_connections_displaced_only_when_old(void)
{
  console_conns_init(&t);
  fill(A, CONSOLE_MAX_PER_CLIENT, 0);
  for (int i = 0; i < CONSOLE_MAX_PER_CLIENT; i++) console_conns_set(&t, i, CONSOLE_CONN_BUSY, 10 * S + i);
  int ev = 7;
  CU_ASSERT_FALSE(console_conns_admit(&t, A, 10 * S + CONSOLE_BUSY_EVICT_NS - 1, &ev)); /* the oldest: 1 ns short */
  CU_ASSERT_EQUAL(ev, -1);
  CU_ASSERT_TRUE(console_conns_admit(&t, A, 10 * S + CONSOLE_BUSY_EVICT_NS, &ev));
  CU_ASSERT_EQUAL(ev, 0);
}

static void test_stream_displaced_before_busy_after_idle(void)
{
  console_conns_init(&t);
  fill(A, CONSOLE_MAX_PER_CLIENT, 0);
  for (int i = 0; i < CONSOLE_MAX_PER_CLIENT; i++) console_conns_set(&t, i, CONSOLE_CONN_BUSY, 0);
  CU_ASSERT_EQUAL(console_conns_stream(&t, 5, 3), -1);
  CU_ASSERT_EQUAL(console_conns_stream(&t, 9, 2), -1);
  console_conns_set(&t, 20, CONSOLE_CONN_WAITING, 4);
  int ev;
  CU_ASSERT_FATAL(console_conns_admit(&t, A, 5, &ev));
  CU_ASSERT_EQUAL(ev, 20); /* the idle one first, though younger */
  CU_ASSERT_FATAL(console_conns_add(&t, A, 1, 5) >= 0);
  console_conns_set(&t, CONSOLE_MAX_PER_CLIENT, CONSOLE_CONN_BUSY, 5);
  CU_ASSERT_FATAL(console_conns_admit(&t, A, 6, &ev));
  CU_ASSERT_EQUAL(ev, 9); /* then the oldest stream */
}

static void test_streams_beyond_the_limit_displace_the_oldest(void)
{
  console_conns_init(&t);
  fill(A, CONSOLE_MAX_STREAMS + 1, 0);
  for (int i = 0; i < CONSOLE_MAX_STREAMS; i++) CU_ASSERT_EQUAL(console_conns_stream(&t, i, 100 - i), -1);
  CU_ASSERT_EQUAL(console_conns_stream(&t, CONSOLE_MAX_STREAMS, 200), CONSOLE_MAX_STREAMS - 1);
  CU_ASSERT(t.c[CONSOLE_MAX_STREAMS - 1].evicted);
  CU_ASSERT_EQUAL(t.c[CONSOLE_MAX_STREAMS].state, CONSOLE_CONN_STREAM);
}

static void test_waiting_expires_at_the_request_timeout_exactly(void)
{
  console_conns_init(&t);
  fill(A, 3, 0); /* since 0, 1, 2 ns */
  console_conns_set(&t, 1, CONSOLE_CONN_BUSY, 0);
  int out[CONSOLE_CONN_SLOTS];
  CU_ASSERT_EQUAL(console_conns_expired(&t, CONSOLE_REQUEST_TIMEOUT_NS - 1, out, CONSOLE_CONN_SLOTS), 0);
  CU_ASSERT_EQUAL(console_conns_expired(&t, CONSOLE_REQUEST_TIMEOUT_NS, out, CONSOLE_CONN_SLOTS), 1);
  CU_ASSERT_EQUAL(out[0], 0);
  CU_ASSERT_EQUAL(console_conns_expired(&t, CONSOLE_REQUEST_TIMEOUT_NS + 2, out, CONSOLE_CONN_SLOTS), 1); /* once each */
  CU_ASSERT_EQUAL(out[0], 2);
  /* kept alive after an answer: the clock starts again */
  console_conns_set(&t, 1, CONSOLE_CONN_WAITING, 10 * S);
  CU_ASSERT_EQUAL(console_conns_expired(&t, 10 * S + CONSOLE_REQUEST_TIMEOUT_NS - 1, out, CONSOLE_CONN_SLOTS), 0);
}

static void test_no_free_slot_refused_and_removed_slot_reused(void)
{
  console_conns_init(&t);
  fill(A, CONSOLE_MAX_PER_CLIENT, 0);
  fill(B, CONSOLE_MAX_CONNECTIONS - CONSOLE_MAX_PER_CLIENT, 100);
  int ev;
  for (int k = 0; k < CONSOLE_CONN_SLACK; k++) { /* each displaces one still closing */
    CU_ASSERT_FATAL(console_conns_admit(&t, B, 1000 + k, &ev));
    CU_ASSERT_FATAL(console_conns_add(&t, B, 1, 1000 + k) >= 0);
  }
  CU_ASSERT_FALSE(console_conns_admit(&t, B, 2000, &ev));
  CU_ASSERT_EQUAL(console_conns_add(&t, B, 1, 2000), -1);
  console_conns_remove(&t, 0);
  CU_ASSERT_TRUE(console_conns_admit(&t, B, 2000, &ev));
  CU_ASSERT_EQUAL(console_conns_add(&t, B, 1, 2000), 0);
}

static void test_host_names_of_this_console_only(void)
{
  uint32_t lo = htonl(INADDR_LOOPBACK), lan = inet_addr("192.168.7.20"), any = htonl(INADDR_ANY);
  const char *ok[] = {"127.0.0.1:8090", "localhost:8090", "LocalHost:8090", "[::1]:8090"};
  for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) CU_ASSERT_TRUE(console_host_allowed(ok[i], lo, 8090));
  const char *bad[] = {"evil.example:8090",
                       "127.0.0.1",
                       "localhost",
                       "127.0.0.1:8091",
                       "127.0.0.1:80900",
                       "localhost.:8090",
                       "127.0.0.1:8090.evil.example",
                       "x.127.0.0.1:8090",
                       "",
                       " 127.0.0.1:8090",
                       "127.0.0.2:8090",
                       "192.168.7.20:8090",
                       "[::1]",
                       "127.0.0.1:08090"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) CU_ASSERT_FALSE(console_host_allowed(bad[i], lo, 8090));
  CU_ASSERT_FALSE(console_host_allowed(NULL, lo, 8090));
  CU_ASSERT_TRUE(console_host_allowed("192.168.7.20:8090", lan, 8090)); /* the address it was told to listen on */
  CU_ASSERT_TRUE(console_host_allowed("localhost:8090", lan, 8090));
  CU_ASSERT_FALSE(console_host_allowed("0.0.0.0:8090", any, 8090));
  CU_ASSERT_TRUE(console_host_allowed("localhost", lo, 80)); /* port 80: a browser sends no port */
  CU_ASSERT_TRUE(console_host_allowed("localhost:80", lo, 80));
  char longer[200];
  memset(longer, 'a', sizeof longer - 1);
  longer[sizeof longer - 1] = '\0';
  CU_ASSERT_FALSE(console_host_allowed(longer, lo, 8090));
}

int main(void)
{
#define T(f) \
  {          \
#f, f    \
  }
  static const test_entry tests[] = {T(test_admits_up_to_the_per_client_limit_without_eviction),
                                     T(test_client_at_its_limit_displaces_its_own_oldest_idle),
                                     T(test_total_limit_displaces_the_oldest_idle_of_anyone),
                                     T(test_busy_connections_displaced_only_when_old),
                                     T(test_stream_displaced_before_busy_after_idle),
                                     T(test_streams_beyond_the_limit_displace_the_oldest),
                                     T(test_waiting_expires_at_the_request_timeout_exactly),
                                     T(test_no_free_slot_refused_and_removed_slot_reused),
                                     T(test_host_names_of_this_console_only),
                                     {NULL, NULL}};
  return run_suite("console_guard", tests);
}
