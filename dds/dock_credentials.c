/* When this node's DDS Security credentials run out (dock_credentials.h). */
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

/* The text between <tag> and </tag> after a "file:" prefix, into @p out. */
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
  if (n == 0 || n >= len) return -1;
  memcpy(out, a, n);
  out[n] = '\0';
  return 0;
}

static time_t cert_not_after(const char *path)
{
  FILE *f = fopen(path, "r");
  if (f == NULL) return 0;
  X509 *x = PEM_read_X509(f, NULL, NULL, NULL);
  fclose(f);
  if (x == NULL) return 0;
  struct tm tm;
  time_t t = ASN1_TIME_to_tm(X509_get0_notAfter(x), &tm) == 1 ? timegm(&tm) : 0;
  X509_free(x);
  return t;
}

/* <not_after>YYYY-MM-DDTHH:MM:SS</not_after> in the signed (S/MIME, text) grant, UTC. */
static time_t grant_not_after(const char *path)
{
  char *doc = slurp(path);
  if (doc == NULL) return 0;
  const char *a = strstr(doc, "<not_after>");
  struct tm tm;
  memset(&tm, 0, sizeof tm);
  time_t t = 0;
  if (a != NULL && sscanf(a + 11, "%4d-%2d-%2dT%2d:%2d:%2d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                          &tm.tm_min, &tm.tm_sec) == 6) {
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    t = timegm(&tm);
  }
  free(doc);
  return t;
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

int dock_credentials_read(const char *config, dock_credentials *c, char *why, size_t why_len)
{
  memset(c, 0, sizeof *c);
  if (config == NULL) return 0;
  char *owned = config_text(config);
  const char *xml = owned ? owned : config;
  int rc = 0;
  char path[4096];
  c->secure = strstr(xml, "<Security>") != NULL;
  if (c->secure) {
    if (file_of(xml, "IdentityCertificate", path, sizeof path) == 0 && (c->identity_not_after = cert_not_after(path)) == 0) {
      snprintf(why, why_len, "cannot read the validity of the identity certificate %s", path);
      rc = -1;
    }
    if (rc == 0 && file_of(xml, "Permissions", path, sizeof path) == 0 && (c->grant_not_after = grant_not_after(path)) == 0) {
      snprintf(why, why_len, "cannot read <not_after> in the permissions %s", path);
      rc = -1;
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
