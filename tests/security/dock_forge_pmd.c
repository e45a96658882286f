/*
 * dock-forge-pmd: one hand-made, unauthenticated RTPS datagram set that makes Cyclone DDS 0.10.2
 * delete a proxy participant (issue "Hostile peers on the bus", item 2; docs/security-pmd.md).
 *
 *   dock-forge-pmd --domain N --src PREFIX --dst PREFIX|all [--about PREFIX] [--count N] [--interval-ms M]
 *
 * The set is one RTPS message, as if sent by participant --src (the victim: its GUID prefix is in
 * the plaintext SPDP, and dock-doctor prints it) on its non-secure participant-message writer
 * (entity id 0x000200c2, DCPSParticipantMessage):
 *   header    "RTPS" 2.1, vendor 01.10 (Eclipse), guidPrefix = --src
 *   INFO_DST  guidPrefix = --dst (left out with "all": every participant that reads it takes it)
 *   GAP       reader 0x000200c7 (0 with "all"), writer 0x000200c2, gapStart 1, gapList base S,
 *             0 bits: "every sequence number below S is irrelevant", so the reliable built-in
 *             reader delivers the DATA at once
 *   DATA      flags E|Q|K, writerSN S, inline QoS PID_STATUS_INFO = DISPOSE|UNREGISTER, then
 *             the serialized key (CDR_LE): --about's GUID prefix (default --src) and the kind
 *             00 00 00 02
 * Cyclone 0.10.2's handle_pmd_message (src/core/ddsi/src/ddsi_pmd.c) takes a disposed or
 * unregistered sample as "delete the proxy participant named in the key", without checking who
 * sent it. The set goes to the metatraffic unicast port of participant indices 0..20 of the
 * domain (7400 + 250 domain + 10 + 2 index), on 127.0.0.1 only: the destination address is the
 * constant INADDR_LOOPBACK, no flag can change it, and the socket is bound to 127.0.0.1 (from
 * which Linux routes nothing off the host). --count repeats the set --interval-ms apart (the
 * writer sequence number S = 2^24 + repetition).
 *
 * Output: one line per set sent. Exit status: 0 sent, 1 a socket error (said on stderr), 2 bad
 * input (one line naming it).
 */
#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#define NAME "dock-forge-pmd"
#define N_INDICES 21   /* participant indices 0..20 (deploy/cyclonedds-loopback.xml: MaxAutoParticipantIndex 20) */
#define MAX_DOMAIN 232 /* the largest id the RTPS port mapping allows with 21 indices */
#define MAX_COUNT 100
#define MAX_INTERVAL_MS 10000
#define FIRST_SEQ (1LL << 24)

typedef struct prefix {
  unsigned char b[12];
} prefix;

/* The only destination there is: 127.0.0.1, PORT. */
static struct sockaddr_in loopback_to(uint16_t port)
{
  struct sockaddr_in a;
  memset(&a, 0, sizeof a);
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

static int bad(const char *flag, const char *value, const char *why)
{
  fprintf(stderr, NAME ": %s '%s': %s\n", flag, value, why);
  return 2;
}

/* 24 hex digits; ':', '.', '-' and ' ' between them are ignored (dock-doctor prints 8:8:8). */
static int parse_prefix(const char *s, prefix *p)
{
  int n = 0;
  for (const char *c = s; *c; c++) {
    if (*c == ':' || *c == '.' || *c == '-' || *c == ' ') continue;
    int v;
    if (*c >= '0' && *c <= '9')
      v = *c - '0';
    else if (*c >= 'a' && *c <= 'f')
      v = *c - 'a' + 10;
    else if (*c >= 'A' && *c <= 'F')
      v = *c - 'A' + 10;
    else
      return -1;
    if (n >= 24) return -1;
    if (n % 2 == 0)
      p->b[n / 2] = (unsigned char)(v << 4);
    else
      p->b[n / 2] |= (unsigned char)v;
    n++;
  }
  return n == 24 ? 0 : -1;
}

static int parse_long(const char *s, long lo, long hi, long *out)
{
  char *end;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (errno != 0 || end == s || *end != '\0' || v < lo || v > hi) return -1;
  *out = v;
  return 0;
}

static void prefix_text(const prefix *p, char *buf, size_t len)
{
  const unsigned char *b = p->b;
  snprintf(buf, len, "%02x%02x%02x%02x:%02x%02x%02x%02x:%02x%02x%02x%02x", b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7], b[8],
           b[9], b[10], b[11]);
}

/* A little-endian message under construction. */
typedef struct msg {
  unsigned char b[256];
  size_t n;
} msg;

static void put(msg *m, const void *p, size_t len)
{
  memcpy(m->b + m->n, p, len);
  m->n += len;
}
static void put_u16(msg *m, uint16_t v)
{
  unsigned char b[2] = {(unsigned char)v, (unsigned char)(v >> 8)};
  put(m, b, 2);
}
static void put_u32(msg *m, uint32_t v)
{
  unsigned char b[4] = {(unsigned char)v, (unsigned char)(v >> 8), (unsigned char)(v >> 16), (unsigned char)(v >> 24)};
  put(m, b, 4);
}
/* SequenceNumber_t: int32 high, uint32 low */
static void put_sn(msg *m, int64_t sn)
{
  put_u32(m, (uint32_t)(sn >> 32));
  put_u32(m, (uint32_t)sn);
}
/* submessage header with the E (little-endian) flag; returns where octetsToNextHeader goes */
static size_t begin_sub(msg *m, unsigned char id, unsigned char flags)
{
  unsigned char h[2] = {id, (unsigned char)(flags | 0x01)};
  put(m, h, 2);
  size_t at = m->n;
  put_u16(m, 0);
  return at;
}
static void end_sub(msg *m, size_t at)
{
  size_t len = m->n - at - 2;
  m->b[at] = (unsigned char)len;
  m->b[at + 1] = (unsigned char)(len >> 8);
}

/* ENTITYID_P2P_BUILTIN_PARTICIPANT_MESSAGE_WRITER and _READER, as on the wire */
static const unsigned char PMD_WRITER[4] = {0x00, 0x02, 0x00, 0xc2};
static const unsigned char PMD_READER[4] = {0x00, 0x02, 0x00, 0xc7};
static const unsigned char UNKNOWN_ID[4] = {0, 0, 0, 0};

static void build(msg *m, const prefix *src, const prefix *dst, const prefix *about, int64_t seq)
{
  m->n = 0;
  static const unsigned char hdr[8] = {'R', 'T', 'P', 'S', 2, 1, 0x01, 0x10};
  put(m, hdr, sizeof hdr);
  put(m, src->b, 12);
  const unsigned char *rd = UNKNOWN_ID;
  if (dst) {
    size_t at = begin_sub(m, 0x0e, 0); /* INFO_DST */
    put(m, dst->b, 12);
    end_sub(m, at);
    rd = PMD_READER;
  }
  size_t at = begin_sub(m, 0x08, 0); /* GAP [1, seq): gapStart 1, gapList base seq, no bits */
  put(m, rd, 4);
  put(m, PMD_WRITER, 4);
  put_sn(m, 1);
  put_sn(m, seq);
  put_u32(m, 0);
  end_sub(m, at);
  at = begin_sub(m, 0x15, 0x02 | 0x08); /* DATA, inline QoS, serialized key */
  put_u16(m, 0);                        /* extraFlags */
  put_u16(m, 16);                       /* octetsToInlineQos: reader, writer, SN */
  put(m, rd, 4);
  put(m, PMD_WRITER, 4);
  put_sn(m, seq);
  put_u16(m, 0x0071); /* PID_STATUS_INFO */
  put_u16(m, 4);
  static const unsigned char dispose_unregister[4] = {0, 0, 0, 3};
  put(m, dispose_unregister, 4);
  put_u16(m, 0x0001); /* PID_SENTINEL */
  put_u16(m, 0);
  static const unsigned char cdr_le[4] = {0x00, 0x01, 0x00, 0x00};
  put(m, cdr_le, 4);
  put(m, about->b, 12);
  static const unsigned char kind_manual[4] = {0, 0, 0, 2};
  put(m, kind_manual, 4);
  end_sub(m, at);
}

/* A UDP socket bound to 127.0.0.1 (never another address). @return it, or -1 (printed). */
static int loopback_socket(void)
{
  int s = socket(AF_INET, SOCK_DGRAM, 0);
  if (s < 0) {
    fprintf(stderr, NAME ": socket: %s\n", strerror(errno));
    return -1;
  }
  struct sockaddr_in self = loopback_to(0);
  if (bind(s, (const struct sockaddr *)&self, sizeof self) != 0) {
    fprintf(stderr, NAME ": bind to 127.0.0.1: %s\n", strerror(errno));
    close(s);
    return -1;
  }
  return s;
}

int main(int argc, char **argv)
{
  long domain = -1, count = 1, interval_ms = 100;
  prefix src, dst, about;
  int have_src = 0, have_dst = 0, dst_all = 0, have_about = 0;
  for (int i = 1; i < argc; i++) {
    const char *f = argv[i];
    if (strcmp(f, "--help") == 0) {
      printf("usage: " NAME " --domain N --src PREFIX --dst PREFIX|all [--about PREFIX] [--count N] [--interval-ms M]\n"
             "Sends a forged DCPSParticipantMessage dispose of --about (default --src), as --src, to 127.0.0.1 "
             "only.\n");
      return 0;
    }
    if (i + 1 >= argc) return bad(f, "", "needs a value (see --help)");
    const char *v = argv[++i];
    if (strcmp(f, "--domain") == 0) {
      if (parse_long(v, 0, MAX_DOMAIN, &domain) != 0) return bad(f, v, "not a domain id 0..232");
    } else if (strcmp(f, "--src") == 0) {
      if (parse_prefix(v, &src) != 0) return bad(f, v, "not a GUID prefix (24 hex digits)");
      have_src = 1;
    } else if (strcmp(f, "--dst") == 0) {
      if (strcmp(v, "all") == 0)
        dst_all = 1;
      else if (parse_prefix(v, &dst) != 0)
        return bad(f, v, "neither 'all' nor a GUID prefix (24 hex digits)");
      have_dst = 1;
    } else if (strcmp(f, "--about") == 0) {
      if (parse_prefix(v, &about) != 0) return bad(f, v, "not a GUID prefix (24 hex digits)");
      have_about = 1;
    } else if (strcmp(f, "--count") == 0) {
      if (parse_long(v, 1, MAX_COUNT, &count) != 0) return bad(f, v, "not a count 1..100");
    } else if (strcmp(f, "--interval-ms") == 0) {
      if (parse_long(v, 0, MAX_INTERVAL_MS, &interval_ms) != 0) return bad(f, v, "not a duration 0..10000 ms");
    } else {
      return bad(f, v, "unknown option (see --help)");
    }
  }
  if (domain < 0) return bad("--domain", "", "missing");
  if (!have_src) return bad("--src", "", "missing (the victim's GUID prefix)");
  if (!have_dst) return bad("--dst", "", "missing (a participant's GUID prefix, or all)");
  if (!have_about) about = src;

  int s = loopback_socket();
  if (s < 0) return 1;
  const uint16_t port0 = (uint16_t)(7400 + 250 * domain + 10);
  char src_t[40], dst_t[40], about_t[40];
  prefix_text(&src, src_t, sizeof src_t);
  prefix_text(&about, about_t, sizeof about_t);
  if (dst_all)
    snprintf(dst_t, sizeof dst_t, "all");
  else
    prefix_text(&dst, dst_t, sizeof dst_t);
  int status = 0;
  for (long c = 0; c < count; c++) {
    msg m;
    const int64_t seq = FIRST_SEQ + c;
    build(&m, &src, dst_all ? NULL : &dst, &about, seq);
    int sent = 0;
    for (int k = 0; k < N_INDICES; k++) {
      struct sockaddr_in to = loopback_to((uint16_t)(port0 + 2 * k));
      if (to.sin_addr.s_addr != htonl(INADDR_LOOPBACK)) abort(); /* cannot happen: never anything else */
      if (sendto(s, m.b, m.n, 0, (const struct sockaddr *)&to, sizeof to) == (ssize_t)m.n)
        sent++;
      else if (errno != ECONNREFUSED) {
        fprintf(stderr, NAME ": sendto 127.0.0.1:%d: %s\n", port0 + 2 * k, strerror(errno));
        status = 1;
      }
    }
    printf(NAME ": set %ld/%ld: GAP [1,%lld) + DATA #%lld DISPOSE|UNREGISTER of %s, as %s on 0x000200c2, to %s: "
                "%d datagrams of %zu bytes to 127.0.0.1 ports %d..%d\n",
           c + 1, count, (long long)seq, (long long)seq, about_t, src_t, dst_t, sent, m.n, port0, port0 + 2 * (N_INDICES - 1));
    fflush(stdout);
    if (c + 1 < count && interval_ms > 0) {
      struct timespec ts = {interval_ms / 1000, (interval_ms % 1000) * 1000000L};
      while (nanosleep(&ts, &ts) != 0 && errno == EINTR) {}
    }
  }
  close(s);
  return status;
}
