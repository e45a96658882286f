/* A node's participant (dock_participant.h). */
#include "dock_participant.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>
#include <unistd.h>

#include "dock_mw_log.h"

static volatile sig_atomic_t stop_signal = 0;

static void on_signal(int sig) { stop_signal = sig; }

void dock_node_set_stop_signal(int sig) { stop_signal = sig; }

bool dock_node_stopping(const dock_node *n)
{
  return stop_signal != 0 || (n != NULL && n->stop_requested != NULL && *n->stop_requested != 0);
}

void dock_node_install_signals(void)
{
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

int dock_node_stop_signal(void) { return (int)stop_signal; }


static void log_line(const dock_node *n, dock_log_level level, const char *fmt, va_list ap)
{
  dock_log_vwrite(n->name, level, fmt, ap);
}

void dock_node_log(const dock_node *n, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  log_line(n, DOCK_LOG_INFO, fmt, ap);
  va_end(ap);
}

void dock_node_log_at(const dock_node *n, dock_log_level level, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  log_line(n, level, fmt, ap);
  va_end(ap);
}

const char *dock_component_name(Docking_ComponentId c)
{
  switch (c) {
    case Docking_PLANT: return "dock-plant";
    case Docking_GNC: return "dock-gnc";
    case Docking_IMPEDANCE: return "dock-impedance";
    case Docking_LATCH_MONITOR: return "dock-latch-monitor";
    case Docking_RECORDER: return "dock-recorder";
  }
  return "?";
}

char *dock_node_config_uri(const char *abs_file)
{
  const char *env = getenv("CYCLONEDDS_URI");
  bool add = env != NULL && env[0] != '\0';
  size_t len = strlen(abs_file) + (add ? strlen(env) + 1 : 0) + 8;
  char *uri = malloc(len);
  if (uri != NULL) snprintf(uri, len, "%s%sfile://%s", add ? env : "", add ? "," : "", abs_file);
  return uri;
}

/* CYCLONEDDS_URI gets FILE added after what it holds (@p flag names where FILE came from). */
static int add_config_file(dock_node *n, const char *flag, const char *file)
{
  char abs[PATH_MAX];
  if (realpath(file, abs) == NULL || access(abs, R_OK) != 0) {
    dock_node_log_at(n, DOCK_LOG_ERR, "%s: %s: cannot read it (%s)", flag, file, strerror(errno));
    return DOCK_ERR_IO;
  }
  char *uri = dock_node_config_uri(abs);
  if (uri == NULL || setenv("CYCLONEDDS_URI", uri, 1) != 0) {
    free(uri);
    dock_node_log(n, "%s: %s: cannot set CYCLONEDDS_URI", flag, abs);
    return DOCK_ERR_IO;
  }
  free(uri);
  return DOCK_OK;
}

/* $CYCLONEDDS_URI, then --dds-config, then --security-dir's file of this role (a whole config:
 * its interfaces too, which Cyclone adds up, so nothing else should name them): Cyclone merges the
 * list, the last one winning where two set a value. Nothing at all: the built-in loopback config,
 * never Cyclone's own default (it multicasts on the first real interface). */
static int choose_config(dock_node *n, char *desc, size_t len)
{
  const char *env = getenv("CYCLONEDDS_URI");
  bool builtin = (env == NULL || env[0] == '\0') && n->opt.dds_config == NULL && n->opt.security_dir == NULL;
  if (builtin) setenv("CYCLONEDDS_URI", DOCK_LOOPBACK_CONFIG, 1);
  int rc = n->opt.dds_config != NULL ? add_config_file(n, "--dds-config", n->opt.dds_config) : DOCK_OK;
  if (rc == DOCK_OK && n->opt.security_dir != NULL) {
    char file[PATH_MAX];
    const char *role = n->opt.security_role != NULL ? n->opt.security_role : n->name;
    snprintf(file, sizeof file, "%s/%s/cyclonedds.xml", n->opt.security_dir, role);
    rc = add_config_file(n, "--security-dir", file);
  }
  if (rc != DOCK_OK) return rc;
  /* a keystore's config (dock-keystore) names its files ${DOCK_ROLE_DIR}/...: its own folder,
   * wherever the keystore was moved (Cyclone resolves a relative file: against the working
   * directory, never the config's folder) */
  char role_dir[PATH_MAX];
  int found = dock_credentials_role_dir(getenv("CYCLONEDDS_URI"), role_dir, sizeof role_dir);
  if (found < 0 || (found == 1 && setenv(DOCK_ROLE_DIR_VAR, role_dir, 1) != 0)) {
    dock_node_log(n, "cannot set %s to the folder of the keystore config", DOCK_ROLE_DIR_VAR);
    return DOCK_ERR_IO;
  }
  snprintf(desc, len, "%s", builtin ? "built-in loopback-only config" : getenv("CYCLONEDDS_URI"));
  return DOCK_OK;
}

int dock_node_choose_config(const char *prog, const dock_node_opts *opt, char *desc, size_t len)
{
  dock_node tmp;
  memset(&tmp, 0, sizeof tmp);
  tmp.name = prog;
  tmp.opt = *opt;
  return choose_config(&tmp, desc, len);
}

static void utc_text(time_t t, char *buf, size_t len)
{
  struct tm tm;
  if (gmtime_r(&t, &tm) == NULL || strftime(buf, len, "%Y-%m-%d %H:%M:%S UTC", &tm) == 0) snprintf(buf, len, "?");
}

/* DDS Security deletes a participant whose certificate or grant expires, silently: say it ahead. */
static void warn_credentials(dock_node *n)
{
  char why[4200];
  if (dock_credentials_read(getenv("CYCLONEDDS_URI"), &n->cred, why, sizeof why) != 0) {
    dock_node_log_at(n, DOCK_LOG_WARNING, "warning: %s", why);
    return;
  }
  const struct {
    const char *what;
    time_t end;
  } ends[] = {{"identity certificate", n->cred.identity_not_after}, {"permissions grant", n->cred.grant_not_after}};
  for (size_t i = 0; i < 2; i++) {
    double left = difftime(ends[i].end, time(NULL));
    if (ends[i].end == 0 || left > DOCK_CREDENTIALS_WARN_S) continue;
    char at[40];
    utc_text(ends[i].end, at, sizeof at);
    if (left <= 0)
      dock_node_log_at(n, DOCK_LOG_WARNING, "warning: this node's DDS Security %s expired at %s: its participant will be refused",
                       ends[i].what, at);
    else
      dock_node_log_at(n, DOCK_LOG_WARNING,
                       "warning: this node's DDS Security %s expires in %.0f s (at %s): DDS Security deletes the "
                       "participant then",
                       ends[i].what, left, at);
  }
}

/* After a failure: was it the credentials running out? (Nothing else says so.) */
void dock_node_name_expiry(const dock_node *n)
{
  time_t end = dock_credentials_end(&n->cred);
  if (end == 0 || difftime(time(NULL), end) < 0) return;
  char at[40];
  utc_text(end, at, sizeof at);
  dock_node_log_at(n, DOCK_LOG_ERR,
                   "DDS Security: this node's %s expired at %s, %.0f s ago: its participant was deleted then, "
                   "which is why its peers fell silent",
                   end == n->cred.grant_not_after ? "permissions grant" : "identity certificate", at, difftime(time(NULL), end));
}

/* The component's name travels with every endpoint (user data, outside matching), so that peers
 * and dock-doctor can name it. Without security the participant carries it too (entity name and
 * user data), beside the host, process and pid that Cyclone adds. With security the participant
 * announcement (SPDP) is the one discovery message left in the clear, so it carries none of them
 * (issue 16, item 6): the endpoints' names travel in encrypted discovery. Cyclone 0.10.2 adds its
 * __Hostname, __ProcessName and __Pid only to a participant QoS without a property list, so a
 * local (not propagated) property keeps them off the wire. */
dds_qos_t *dock_node_participant_qos(const char *name, bool secure)
{
  dds_qos_t *pq = dds_create_qos();
  if (secure) {
    dds_qset_prop(pq, DOCK_DISCREET_PROPERTY, "no name, host, process or pid in the clear");
  } else {
    dds_qset_entity_name(pq, name);
    dds_qset_userdata(pq, name, strlen(name));
  }
  return pq;
}

/* The participant; without a start-up bound (--startup-timeout 0: the installed units) a failure
 * is tried again every second until it works or a signal stops the node. While the host's link
 * is down (an admin-down interface, a cable out) Cyclone finds no interface of the config and
 * fails at once; a unit restarted every 200 ms for that hit systemd's start limit (5 in 10 s) and
 * stayed failed after the link came back. Said once, at error priority, and again every minute. */
static dds_entity_t create_participant(dock_node *n, const char *desc)
{
  dds_qos_t *pq = dock_node_participant_qos(n->name, n->cred.secure);
  dds_entity_t pp;
  int tries = 1;
  for (;; tries++) {
    pp = dds_create_participant((dds_domainid_t)n->opt.domain, pq, NULL);
    if (pp >= 0 || n->opt.startup_timeout > 0 || dock_node_stop_signal() != 0) break;
    if (tries % 60 == 1)
      dock_node_log_at(n, DOCK_LOG_ERR,
                       "cannot create the DDS participant on domain %d with %s: %s (try %d; trying again every second)",
                       n->opt.domain, desc, dds_strretcode(pp), tries);
    dds_sleepfor(DDS_SECS(1));
  }
  dds_delete_qos(pq);
  if (pp < 0 && tries > 1 && dock_node_stop_signal() != 0)
    dock_node_log(n, "stopped by signal %d while trying to create the DDS participant", dock_node_stop_signal());
  else if (pp < 0)
    dock_node_log_at(n, DOCK_LOG_ERR, "cannot create the DDS participant on domain %d with %s: %s", n->opt.domain, desc,
                     dds_strretcode(pp));
  else if (tries > 1)
    dock_node_log_at(n, DOCK_LOG_WARNING, "the DDS participant on domain %d was created at try %d", n->opt.domain, tries);
  return pp;
}

int dock_node_open(dock_node *n, const char *name, Docking_ComponentId component, const dock_node_opts *opt, char *desc,
                   size_t desc_len)
{
  memset(n, 0, sizeof *n);
  n->name = name;
  n->component = component;
  n->opt = *opt;
  dock_mw_log_install(name); /* before the participant: the middleware's lines rate-limited from its first */
  int rc = choose_config(n, desc, desc_len);
  if (rc != DOCK_OK) return rc;
  warn_credentials(n);
  /* a certificate or grant whose validity has not begun (this host's clock behind the issuing
   * machine's): Cyclone would refuse it with "certificate is not yet valid", naming neither the
   * file nor the clock */
  char why[1600];
  if (n->cred.secure && dock_credentials_started(&n->cred, time(NULL), why, sizeof why) != 0) {
    dock_node_log_at(n, DOCK_LOG_ERR, "%s", why);
    return DOCK_ERR_BAD_PARAM;
  }
  n->participant = create_participant(n, desc);
  if (n->participant < 0) return DOCK_ERR_IO;
  n->waitset = dds_create_waitset(n->participant);
  n->stop_gc = dds_create_guardcondition(n->participant);
  if (n->waitset > 0 && n->stop_gc > 0) (void)dds_waitset_attach(n->waitset, n->stop_gc, n->stop_gc);
  if (n->waitset < 0 || n->stop_gc < 0) {
    dock_node_log_at(n, DOCK_LOG_ERR, "cannot create the waitset: %s", dds_strretcode(n->waitset < 0 ? n->waitset : n->stop_gc));
    dds_delete(n->participant);
    n->participant = 0;
    return DOCK_ERR_IO;
  }
  return DOCK_OK;
}

void dock_node_fini(dock_node *n)
{
  dock_mw_log_flush();
  if (n->participant > 0) dds_delete(n->participant);
  n->participant = 0;
}
