/* When this node's DDS Security credentials are valid (dock_credentials.h). */
#define _GNU_SOURCE /* timegm */
#include "dock_credentials.h"

#include <openssl/asn1.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The whole file, NUL-terminated (caller frees), or NULL. */
static char *slurp(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (f == NULL) return NULL;
  char *buf = NULL;
  size_t len = 0, cap = 0, n;
  char chunk[4096];
  while ((n = fread(chunk, 1, sizeof chunk, f)) > 0) {
    if (len + n + 1 > cap) {
      cap = (len + n + 1) * 2;
      char *b = realloc(buf, cap);
      if (b == NULL) break;
      buf = b;
    }
    memcpy(buf + len, chunk, n);
    len += n;
  }
  fclose(f);
  if (buf) buf[len] = '\0';
  return buf;
}

/* @p in with every ${NAME} replaced by the environment's NAME (unset: empty), as Cyclone expands
 * its config, into @p out. @return 0, or -1 if it does not fit or a ${ is not closed. */
static int expand_vars(const char *in, char *out, size_t len)
{
  size_t o = 0;
  for (const char *p = in; *p != '\0';) {
    const char *val = NULL;
    size_t vlen = 1;
    if (p[0] == '$' && p[1] == '{') {
      const char *e = strchr(p + 2, '}');
      if (e == NULL || (size_t)(e - p - 2) >= 128) return -1;
      char name[128];
      memcpy(name, p + 2, (size_t)(e - p - 2));
      name[e - p - 2] = '\0';
      val = getenv(name);
      if (val == NULL) val = "";
      vlen = strlen(val);
      p = e + 1;
    } else {
      val = p++;
    }
    if (o + vlen >= len) return -1;
    memcpy(out + o, val, vlen);
    o += vlen;
  }
  out[o] = '\0';
  return 0;
}

/* The text between <tag> and </tag> after a "file:" prefix, ${VAR}s expanded, into @p out. */
static int file_of(const char *xml, const char *tag, char *out, size_t len)
{
  char open[64], close[64];
  snprintf(open, sizeof open, "<%s>", tag);
  snprintf(close, sizeof close, "</%s>", tag);
  const char *a = strstr(xml, open), *b;
  if (a == NULL || (b = strstr(a, close)) == NULL) return -1;
  a += strlen(open);
  while (*a == ' ' || *a == '\n' || *a == '\t') a++;
  if (strncmp(a, "file:", 5) == 0) a += 5;
  size_t n = (size_t)(b - a);
  while (n > 0 && (a[n - 1] == ' ' || a[n - 1] == '\n' || a[n - 1] == '\t')) n--;
  char raw[4096];
  if (n == 0 || n >= sizeof raw) return -1;
  memcpy(raw, a, n);
  raw[n] = '\0';
  return expand_vars(raw, out, len);
}

/* The certificate's notBefore and notAfter. @return 0, or -1 (unreadable). */
static int cert_validity(const char *path, time_t *not_before, time_t *not_after)
{
  FILE *f = fopen(path, "r");
  if (f == NULL) return -1;
  X509 *x = PEM_read_X509(f, NULL, NULL, NULL);
  fclose(f);
  if (x == NULL) return -1;
  struct tm a, b;
  int ok = ASN1_TIME_to_tm(X509_get0_notBefore(x), &a) == 1 && ASN1_TIME_to_tm(X509_get0_notAfter(x), &b) == 1;
  X509_free(x);
  if (!ok) return -1;
  *not_before = timegm(&a);
  *not_after = timegm(&b);
  return 0;
}

/* <TAG>YYYY-MM-DDTHH:MM:SS</TAG> of the signed (S/MIME, text) grant, UTC (0: none). */
static time_t grant_time(const char *doc, const char *tag)
{
  char open[32];
  snprintf(open, sizeof open, "<%s>", tag);
  const char *a = strstr(doc, open);
  struct tm tm;
  memset(&tm, 0, sizeof tm);
  if (a == NULL || sscanf(a + strlen(open), "%4d-%2d-%2dT%2d:%2d:%2d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                          &tm.tm_min, &tm.tm_sec) != 6)
    return 0;
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return timegm(&tm);
}

/* The text of a CYCLONEDDS_URI, which may be a comma-separated list of file:// URIs and XML
 * fragments that Cyclone merges (--dds-config adds its file to it): every file read in its place,
 * the rest kept as written (caller frees; NULL if out of memory). */
static char *config_text(const char *config)
{
  size_t cap = strlen(config) + 2, len = 0;
  char *out = malloc(cap), *list = strdup(config), *save = NULL;
  if (out == NULL || list == NULL) {
    free(out);
    free(list);
    return NULL;
  }
  out[0] = '\0';
  for (char *item = strtok_r(list, ",", &save); item != NULL; item = strtok_r(NULL, ",", &save)) {
    char *file = strncmp(item, "file://", 7) == 0 ? slurp(item + 7) : NULL;
    const char *text = file ? file : item;
    size_t n = strlen(text);
    char *grown = len + n + 2 > cap ? realloc(out, cap = (len + n + 2) * 2) : out;
    if (grown != NULL) {
      out = grown;
      memcpy(out + len, text, n);
      len += n;
      out[len++] = ',';
      out[len] = '\0';
    }
    free(file);
  }
  free(list);
  return out;
}

/* One more validity start to check at start. */
static void add_start(dock_credentials *c, const char *what, const char *path, time_t not_before)
{
  if (c->n_start >= DOCK_CREDENTIALS_STARTS) return;
  dock_credential_start *s = &c->start[c->n_start++];
  s->what = what;
  snprintf(s->path, sizeof s->path, "%s", path);
  s->not_before = not_before;
}

int dock_credentials_read(const char *config, dock_credentials *c, char *why, size_t why_len)
{
  memset(c, 0, sizeof *c);
  if (config == NULL) return 0;
  char *owned = config_text(config);
  const char *xml = owned ? owned : config;
  int rc = 0;
  char path[4096];
  time_t from, to;
  c->secure = strstr(xml, "<Security>") != NULL;
  if (c->secure) {
    if (file_of(xml, "IdentityCertificate", path, sizeof path) == 0) {
      if (cert_validity(path, &from, &to) == 0) {
        c->identity_not_after = to;
        add_start(c, "identity certificate", path, from);
      } else {
        snprintf(why, why_len, "cannot read the validity of the identity certificate %s", path);
        rc = -1;
      }
    }
    /* the CAs' own starts too: a chain with a CA not valid yet is refused the same way */
    static const struct {
      const char *tag, *what;
    } cas[] = {{"IdentityCA", "identity CA certificate"}, {"PermissionsCA", "permissions CA certificate"}};
    for (size_t i = 0; i < 2; i++)
      if (file_of(xml, cas[i].tag, path, sizeof path) == 0 && cert_validity(path, &from, &to) == 0)
        add_start(c, cas[i].what, path, from);
    if (rc == 0 && file_of(xml, "Permissions", path, sizeof path) == 0) {
      char *doc = slurp(path);
      c->grant_not_after = doc ? grant_time(doc, "not_after") : 0;
      from = doc ? grant_time(doc, "not_before") : 0;
      free(doc);
      if (c->grant_not_after == 0) {
        snprintf(why, why_len, "cannot read <not_after> in the permissions %s", path);
        rc = -1;
      } else if (from != 0) {
        add_start(c, "permissions grant", path, from);
      }
    }
  }
  free(owned);
  return rc;
}

time_t dock_credentials_end(const dock_credentials *c)
{
  time_t a = c->identity_not_after, b = c->grant_not_after;
  if (a == 0) return b;
  if (b == 0) return a;
  return a < b ? a : b;
}

static void utc(time_t t, char *buf, size_t len)
{
  struct tm tm;
  if (gmtime_r(&t, &tm) == NULL || strftime(buf, len, "%Y-%m-%d %H:%M:%S UTC", &tm) == 0) snprintf(buf, len, "?");
}

int dock_credentials_started(const dock_credentials *c, time_t now, char *why, size_t why_len)
{
  for (int i = 0; i < c->n_start; i++) {
    const dock_credential_start *s = &c->start[i];
    if (s->not_before <= now) continue;
    char from[40], clock[40];
    utc(s->not_before, from, sizeof from);
    utc(now, clock, sizeof clock);
    snprintf(why, why_len,
             "DDS Security: the %s %s is not valid yet: valid from %s, and this host's clock says %s (%.0f s earlier); "
             "this host's clock must agree with the issuing machine's (within the backdating of dock-keystore "
             "--backdate): set the clock (NTP), then start again",
             s->what, s->path, from, clock, difftime(s->not_before, now));
    return -1;
  }
  return 0;
}

int dock_credentials_role_dir(const char *config, char *dir, size_t len)
{
  if (config == NULL) return 0;
  char *list = strdup(config), *save = NULL;
  if (list == NULL) return 0;
  int found = 0;
  for (char *item = strtok_r(list, ",", &save); item != NULL; item = strtok_r(NULL, ",", &save)) {
    if (strncmp(item, "file://", 7) != 0) continue;
    char *text = slurp(item + 7);
    if (text != NULL && strstr(text, "${" DOCK_ROLE_DIR_VAR "}") != NULL) {
      const char *file = item + 7, *slash = strrchr(file, '/');
      size_t n = slash == NULL ? 0 : (size_t)(slash - file);
      if (n == 0 || n >= len) {
        found = -1;
      } else {
        memcpy(dir, file, n);
        dir[n] = '\0';
        found = 1;
      }
    }
    free(text);
  }
  free(list);
  return found;
}
