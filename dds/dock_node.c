/* Common infrastructure of the DDS processes. */
#include "dock_node.h"
#include "dock_fault.h"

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

#include "dock_answer_gate.h"
#include "dock_cli.h"
#include "dock_mw_log.h"
#include "dock_version.h"
#include "dock_rt.h"
#include "dock_scenario_text.h"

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

int64_t dock_now_ns(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

void dock_node_opts_defaults(dock_node_opts *o)
{
  memset(o, 0, sizeof *o);
  o->domain = 0;
  o->time_mode = DOCK_TIME_LOCKSTEP;
  o->docking_id = 1;
  o->startup_timeout = 30;
  o->step_timeout = 10;
  o->lease_ms = DOCK_QOS_LEASE_MS;
  o->deadline_ms = DOCK_QOS_DEADLINE_MS;
}

static int parse_long(const char *prog, const char *flag, const char *s, long lo, long hi, long *v)
{
  char *end = NULL;
  errno = 0;
  long x = strtol(s, &end, 10);
  if (end == s || *end != '\0' || errno != 0 || x < lo || x > hi) {
    fprintf(stderr, "%s: %s '%s': expected an integer in [%ld, %ld]\n", prog, flag, s, lo, hi);
    return -1;
  }
  *v = x;
  return 0;
}

static int parse_seconds(const char *prog, const char *flag, const char *s, double *v)
{
  char *end = NULL;
  double x = strtod(s, &end);
  if (end == s || *end != '\0' || !(x > 0) || x > 1e6) {
    fprintf(stderr, "%s: %s '%s': expected a positive number of seconds\n", prog, flag, s);
    return -1;
  }
  *v = x;
  return 0;
}

int dock_node_parse_common(const char *prog, int argc, char **argv, int i, dock_node_opts *o)
{
  int w = dock_cli_scenario_flag_width(argc, argv, i);
  if (w == 1) {
    fprintf(stderr, "%s: %s: missing its value\n", prog, argv[i]);
    return -1;
  }
  if (w == 2) {
    o->scenario_given = true;
    return 2;
  }
  const char *f = argv[i];
  static const char *const valued[] = {"--domain", "--dds-config", "--security-dir", "--time", "--docking-id", "--startup-timeout",
                                       "--step-timeout", "--rt-priority", "--cpu", "--lease-ms",
                                       "--deadline-ms", NULL};
  int is_common = 0;
  for (int k = 0; valued[k]; k++)
    if (strcmp(f, valued[k]) == 0) is_common = 1;
  if (!is_common) return 0;
  if (i + 1 >= argc) {
    fprintf(stderr, "%s: %s: missing its value\n", prog, f);
    return -1;
  }
  const char *v = argv[i + 1];
  long x;
  if (strcmp(f, "--domain") == 0) {
    /* 232 is the largest domain id the default port mapping allows. */
    if (parse_long(prog, f, v, 0, 232, &x) != 0) return -1;
    o->domain = (int)x;
  } else if (strcmp(f, "--dds-config") == 0) {
    o->dds_config = v;
  } else if (strcmp(f, "--security-dir") == 0) {
    o->security_dir = v;
  } else if (strcmp(f, "--time") == 0) {
    if (strcmp(v, "lockstep") == 0)
      o->time_mode = DOCK_TIME_LOCKSTEP;
    else if (strcmp(v, "realtime") == 0)
      o->time_mode = DOCK_TIME_REALTIME;
    else {
      fprintf(stderr, "%s: --time '%s': expected lockstep or realtime\n", prog, v);
      return -1;
    }
  } else if (strcmp(f, "--docking-id") == 0) {
    if (parse_long(prog, f, v, 0, 4294967295L, &x) != 0) return -1;
    o->docking_id = (uint32_t)x;
  } else if (strcmp(f, "--startup-timeout") == 0) {
    if (parse_seconds(prog, f, v, &o->startup_timeout) != 0) return -1;
  } else if (strcmp(f, "--step-timeout") == 0) {
    if (parse_seconds(prog, f, v, &o->step_timeout) != 0) return -1;
  } else if (strcmp(f, "--rt-priority") == 0) {
    if (parse_long(prog, f, v, 1, 99, &x) != 0) return -1;
    o->rt_priority = (int)x;
  } else if (strcmp(f, "--lease-ms") == 0) {
    /* at least 10 ms: the loop asserts every lease / 5 and wakes every lease / 10 */
    if (parse_long(prog, f, v, DOCK_QOS_LEASE_MIN_MS, DOCK_QOS_LEASE_MAX_MS, &x) != 0) return -1;
    o->lease_ms = (int)x;
  } else if (strcmp(f, "--deadline-ms") == 0) {
    if (parse_long(prog, f, v, 1, DOCK_QOS_LEASE_MAX_MS, &x) != 0) return -1;
    o->deadline_ms = (int)x;
  } else if (strcmp(f, "--cpu") == 0) {
    if (dock_rt_parse_cpus(v, NULL) != 0) {
      fprintf(stderr, "%s: --cpu '%s': expected a list of CPU numbers such as 1 or 0,1 or 0-1\n", prog, v);
      return -1;
    }
    o->cpu_list = v;
  }
  return 2;
}

const struct option dock_node_common_options[] = {
    {"domain", required_argument, NULL, 0},          {"dds-config", required_argument, NULL, 0},
    {"security-dir", required_argument, NULL, 0},
    {"time", required_argument, NULL, 0},            {"docking-id", required_argument, NULL, 0},
    {"startup-timeout", required_argument, NULL, 0}, {"step-timeout", required_argument, NULL, 0},
    {"rt-priority", required_argument, NULL, 0},     {"cpu", required_argument, NULL, 0},
    {"lease-ms", required_argument, NULL, 0},        {"deadline-ms", required_argument, NULL, 0},
    {NULL, 0, NULL, 0}};

const char *dock_node_common_usage(void)
{
  return "  --domain N            DDS domain id (default 0)\n"
         "  --dds-config FILE     Cyclone DDS XML config, added after $CYCLONEDDS_URI (Cyclone merges the list:\n"
         "                        FILE wins where both set a value); neither: a built-in loopback-only one\n"
         "  --security-dir DIR    DDS Security: add DIR/<program>/cyclonedds.xml, this role's whole config (identity,\n"
         "                        permissions, governance, network; dock-keystore host lays one out)\n"
         "  --time MODE           lockstep (default) or realtime\n"
         "  --docking-id N        docking instance key (default 1)\n"
         "  --startup-timeout S   give up if peers do not appear within S seconds (default 30)\n"
         "  --step-timeout S      give up after S seconds without an expected sample (default 10)\n"
         "  --rt-priority N       run at SCHED_FIFO priority N (1-99), memory locked (default: normal scheduling)\n"
         "  --cpu LIST            run on these CPUs only, e.g. 1 or 0,1 (default: any)\n"
         "  --lease-ms N          liveliness lease of the command, sensor and status topics (default 100; every\n"
         "                        node of a docking must have the same: a reader asking a shorter one than its\n"
         "                        writer offers does not match, and says so)\n"
         "  --deadline-ms N       deadline of the periodic topics, a diagnostic (default 10; the same on every node)\n"
         "  --version             print the version and the git revision, and exit\n";
}

/* Is stderr the journal? systemd sets JOURNAL_STREAM to its device and inode (systemd.exec(5));
 * a child that redirected stderr elsewhere must not prefix. */
static bool stderr_is_journal(void)
{
  const char *js = getenv("JOURNAL_STREAM");
  unsigned long long dev, ino;
  struct stat st;
  if (js == NULL || sscanf(js, "%llu:%llu", &dev, &ino) != 2 || fstat(STDERR_FILENO, &st) != 0) return false;
  return (unsigned long long)st.st_dev == dev && (unsigned long long)st.st_ino == ino;
}

void dock_log_write(const char *name, dock_log_level level, const char *text)
{
  char prefix[8] = "";
  if (stderr_is_journal()) snprintf(prefix, sizeof prefix, "<%d>", (int)level);
  fprintf(stderr, "%s%s: %s%s\n", prefix, name, level == DOCK_LOG_NOTICE ? "note: " : "", text);
  fflush(stderr);
}

static void log_line(const dock_node *n, dock_log_level level, const char *fmt, va_list ap)
{
  char line[1024];
  vsnprintf(line, sizeof line, fmt, ap);
  dock_log_write(n->name, level, line);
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

static const char *state_name(Docking_HealthState s)
{
  switch (s) {
    case Docking_STARTING: return "STARTING";
    case Docking_WAITING: return "WAITING";
    case Docking_RUNNING: return "RUNNING";
    case Docking_DONE: return "DONE";
    case Docking_FAILED: return "FAILED";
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
    dock_node_log(n, "%s: %s: cannot read it (%s)", flag, file, strerror(errno));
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
  const struct { const char *what; time_t end; } ends[] = {{"identity certificate", n->cred.identity_not_after},
                                                           {"permissions grant", n->cred.grant_not_after}};
  for (size_t i = 0; i < 2; i++) {
    double left = difftime(ends[i].end, time(NULL));
    if (ends[i].end == 0 || left > DOCK_CREDENTIALS_WARN_S) continue;
    char at[40];
    utc_text(ends[i].end, at, sizeof at);
    if (left <= 0)
      dock_node_log_at(n, DOCK_LOG_WARNING, "warning: this node's DDS Security %s expired at %s: its participant will be refused", ends[i].what, at);
    else
      dock_node_log_at(n, DOCK_LOG_WARNING, "warning: this node's DDS Security %s expires in %.0f s (at %s): DDS Security deletes the "
                       "participant then", ends[i].what, left, at);
  }
}

/* After a failure: was it the credentials running out? (Nothing else says so.) */
static void name_expiry(const dock_node *n)
{
  time_t end = dock_credentials_end(&n->cred);
  if (end == 0 || difftime(time(NULL), end) < 0) return;
  char at[40];
  utc_text(end, at, sizeof at);
  dock_node_log(n, "DDS Security: this node's %s expired at %s, %.0f s ago: its participant was deleted then, "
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

int dock_node_open(dock_node *n, const char *name, Docking_ComponentId component, const dock_node_opts *opt,
                   char *desc, size_t desc_len)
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
    dock_node_log(n, "%s", why);
    return DOCK_ERR_BAD_PARAM;
  }
  dds_qos_t *pq = dock_node_participant_qos(name, n->cred.secure);
  n->participant = dds_create_participant((dds_domainid_t)opt->domain, pq, NULL);
  dds_delete_qos(pq);
  if (n->participant < 0) {
    dock_node_log(n, "cannot create the DDS participant on domain %d with %s: %s", opt->domain, desc,
                  dds_strretcode(n->participant));
    return DOCK_ERR_IO;
  }
  n->waitset = dds_create_waitset(n->participant);
  n->stop_gc = dds_create_guardcondition(n->participant);
  if (n->waitset > 0 && n->stop_gc > 0) (void)dds_waitset_attach(n->waitset, n->stop_gc, n->stop_gc);
  if (n->waitset < 0 || n->stop_gc < 0) {
    dock_node_log(n, "cannot create the waitset: %s", dds_strretcode(n->waitset < 0 ? n->waitset : n->stop_gc));
    dds_delete(n->participant);
    n->participant = 0;
    return DOCK_ERR_IO;
  }
  return DOCK_OK;
}

int dock_node_init(dock_node *n, const char *name, Docking_ComponentId component, const dock_node_opts *opt)
{
  char desc[PATH_MAX + 64];
  int rc = dock_node_open(n, name, component, opt, desc, sizeof desc);
  if (rc != DOCK_OK) return rc;
  n->health_writer = dock_node_writer(n, DOCK_T_COMPONENT_HEALTH);
  if (n->health_writer < 0) {
    dock_node_log(n, "cannot create the health writer");
    dds_delete(n->participant);
    n->participant = 0;
    return DOCK_ERR_IO;
  }
  char detail[PATH_MAX + 96];
  snprintf(detail, sizeof detail, "domain %d, docking %u, %s", opt->domain, (unsigned)opt->docking_id, desc);
  dock_node_health(n, Docking_STARTING, 0, 0.0, detail);
  return DOCK_OK;
}

void dock_node_fini(dock_node *n)
{
  dock_mw_log_flush();
  if (n->participant > 0) dds_delete(n->participant);
  n->participant = 0;
}


/* ---- QoS events: reported, never silently ignored ----
 * Listeners run on Cyclone's threads; they only format one line to stderr (a single fprintf). */

typedef dock_qos_event_ctx qos_event_ctx;

const char *dock_qos_policy_name(dds_qos_policy_id_t id)
{
  switch (id) {
    case DDS_USERDATA_QOS_POLICY_ID: return "USER_DATA";
    case DDS_DURABILITY_QOS_POLICY_ID: return "DURABILITY";
    case DDS_PRESENTATION_QOS_POLICY_ID: return "PRESENTATION";
    case DDS_DEADLINE_QOS_POLICY_ID: return "DEADLINE";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID: return "LATENCY_BUDGET";
    case DDS_OWNERSHIP_QOS_POLICY_ID: return "OWNERSHIP";
    case DDS_OWNERSHIPSTRENGTH_QOS_POLICY_ID: return "OWNERSHIP_STRENGTH";
    case DDS_LIVELINESS_QOS_POLICY_ID: return "LIVELINESS";
    case DDS_TIMEBASEDFILTER_QOS_POLICY_ID: return "TIME_BASED_FILTER";
    case DDS_PARTITION_QOS_POLICY_ID: return "PARTITION";
    case DDS_RELIABILITY_QOS_POLICY_ID: return "RELIABILITY";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID: return "DESTINATION_ORDER";
    case DDS_HISTORY_QOS_POLICY_ID: return "HISTORY";
    case DDS_RESOURCELIMITS_QOS_POLICY_ID: return "RESOURCE_LIMITS";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: return "DATA_REPRESENTATION";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID: return "TYPE_CONSISTENCY_ENFORCEMENT";
    default: return "another policy";
  }
}

/* What this endpoint asks or offers for the policy: the QoS the one table builds. */
static void own_policy_text(dock_topic_id id, uint32_t docking_id, dds_qos_policy_id_t pol, char *buf, size_t len)
{
  dds_qos_t *q = dock_qos_create(id, docking_id);
  dds_reliability_kind_t rk;
  dds_durability_kind_t dk;
  dds_liveliness_kind_t lk;
  dds_duration_t d = 0;
  snprintf(buf, len, "the table's value (dds/dock_qos.c)");
  switch (pol) {
    case DDS_RELIABILITY_QOS_POLICY_ID:
      if (dds_qget_reliability(q, &rk, &d)) snprintf(buf, len, "%s", rk == DDS_RELIABILITY_RELIABLE ? "RELIABLE" : "BEST_EFFORT");
      break;
    case DDS_DURABILITY_QOS_POLICY_ID:
      if (dds_qget_durability(q, &dk))
        snprintf(buf, len, "%s", dk == DDS_DURABILITY_VOLATILE ? "VOLATILE"
                                 : dk == DDS_DURABILITY_TRANSIENT_LOCAL ? "TRANSIENT_LOCAL" : "TRANSIENT or PERSISTENT");
      break;
    case DDS_DEADLINE_QOS_POLICY_ID:
      if (dds_qget_deadline(q, &d)) {
        if (d == DDS_INFINITY) snprintf(buf, len, "infinite");
        else snprintf(buf, len, "%lld ms", (long long)(d / DDS_MSECS(1)));
      }
      break;
    case DDS_LIVELINESS_QOS_POLICY_ID:
      if (dds_qget_liveliness(q, &lk, &d)) {
        const char *k = lk == DDS_LIVELINESS_AUTOMATIC ? "AUTOMATIC"
                        : lk == DDS_LIVELINESS_MANUAL_BY_PARTICIPANT ? "MANUAL_BY_PARTICIPANT" : "MANUAL_BY_TOPIC";
        if (d == DDS_INFINITY) snprintf(buf, len, "%s, infinite lease", k);
        else snprintf(buf, len, "%s, %lld ms lease", k, (long long)(d / DDS_MSECS(1)));
      }
      break;
    case DDS_PARTITION_QOS_POLICY_ID: {
      char **ps = NULL;
      uint32_t n_ps = 0;
      if (dds_qget_partition(q, &n_ps, &ps) && n_ps == 1) snprintf(buf, len, "partition %s", ps[0]);
      for (uint32_t i = 0; i < n_ps; i++) dds_free(ps[i]);
      dds_free(ps);
      break;
    }
    case DDS_OWNERSHIP_QOS_POLICY_ID: snprintf(buf, len, "SHARED"); break;
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: snprintf(buf, len, "XCDR1 (@final)"); break;
    default: break;
  }
  dds_delete_qos(q);
}

/* "offers less RELIABILITY than it requests (RELIABLE)", or the policy's own wording. */
static void mismatch_clause(const qos_event_ctx *c, dds_qos_policy_id_t pol, char *buf, size_t len)
{
  const dock_topic_info *t = dock_topic_info_of(c->id);
  char own[64];
  own_policy_text(c->id, c->n->opt.docking_id, pol, own, sizeof own);
  if (pol == DDS_PARTITION_QOS_POLICY_ID)
    snprintf(buf, len, "a %s in another partition (this one is in %s): another docking on this domain, or a "
             "misconfigured peer", c->is_reader ? "writer" : "reader", own);
  else if (pol == DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID || pol == DDS_DATA_REPRESENTATION_QOS_POLICY_ID)
    snprintf(buf, len, "a %s of another type or data representation (this one: %s, XCDR1)", c->is_reader ? "writer" : "reader",
             t->type_name);
  else if (c->is_reader)
    snprintf(buf, len, "a writer that offers less %s than it requests (%s)", dock_qos_policy_name(pol), own);
  else
    snprintf(buf, len, "a reader that requests more %s than it offers (it offers %s)", dock_qos_policy_name(pol), own);
}

/* Another docking on the domain is in another partition by design: say so once per node, not at
 * every endpoint it meets (an operator must tell noise from a fault). */
static bool partition_said(qos_event_ctx *c, dds_qos_policy_id_t pol)
{
  if (pol != DDS_PARTITION_QOS_POLICY_ID) return false;
  bool said = c->n->partition_said;
  c->n->partition_said = true;
  return said;
}

static void on_requested_incompatible(dds_entity_t rd, const dds_requested_incompatible_qos_status_t st, void *arg)
{
  (void)rd;
  qos_event_ctx *c = arg;
  if (partition_said(c, st.last_policy_id)) return;
  const dock_topic_info *t = dock_topic_info_of(c->id);
  char why[192];
  mismatch_clause(c, st.last_policy_id, why, sizeof why);
  dock_node_log_at(c->n, DOCK_LOG_WARNING, "QoS mismatch: the reader of %s ignores %s; %u such writer%s so far (expected writer: %s; see dock-doctor)",
                t->name, why, (unsigned)st.total_count, st.total_count == 1 ? "" : "s", t->writers);
}

static void on_offered_incompatible(dds_entity_t wr, const dds_offered_incompatible_qos_status_t st, void *arg)
{
  (void)wr;
  qos_event_ctx *c = arg;
  if (partition_said(c, st.last_policy_id)) return;
  const dock_topic_info *t = dock_topic_info_of(c->id);
  char why[192];
  mismatch_clause(c, st.last_policy_id, why, sizeof why);
  dock_node_log_at(c->n, DOCK_LOG_WARNING, "QoS mismatch: the writer of %s does not serve %s; %u such reader%s so far (expected readers: %s; "
                      "see dock-doctor)",
                t->name, why, (unsigned)st.total_count, st.total_count == 1 ? "" : "s", t->readers);
}

/* The first miss, then the 10th, 100th, ...: a stalled loop is reported, a long stall does not flood. */
static bool log_this_count(qos_event_ctx *c, uint32_t total)
{
  if (total == 0) return false;
  if (c->logged_deadline == 0 || (uint32_t)c->logged_deadline * 10 <= total) {
    c->logged_deadline = (int)total;
    return true;
  }
  return false;
}

static void on_requested_deadline_missed(dds_entity_t rd, const dds_requested_deadline_missed_status_t st, void *arg)
{
  (void)rd;
  qos_event_ctx *c = arg;
  const dock_topic_info *t = dock_topic_info_of(c->id);
  if (log_this_count(c, st.total_count))
    dock_node_log_at(c->n, DOCK_LOG_NOTICE, "deadline missed: no %s sample from %s within %d ms (%u miss%s so far)", t->name, t->writers,
                  c->n->opt.deadline_ms, (unsigned)st.total_count, st.total_count == 1 ? "" : "es");
}

static dds_listener_t *qos_event_listener(dock_node *n, dock_topic_id id, bool is_reader)
{
  if (n->n_qos_ctx >= DOCK_NODE_MAX_ENDPOINTS) return NULL;
  qos_event_ctx *c = &n->qos_ctx[n->n_qos_ctx++];
  *c = (qos_event_ctx){.n = n, .id = id, .is_reader = is_reader};
  dds_listener_t *l = dds_create_listener(c);
  if (is_reader) {
    dds_lset_requested_incompatible_qos(l, on_requested_incompatible);
    /* Readers only: a writer's offered deadline always "misses" once the run is over and it
     * has nothing left to say; a reader that stops hearing its writer is the real symptom. */
    /* In lockstep the plant paces the loop: its readers fall silent whenever it stops asking
     * (at the end, while it waits for acknowledgements), and a component that stops answering
     * is named by its step timeout. Every other reader, and the plant in real time, reports. */
    bool pacer = n->component == Docking_PLANT && n->opt.time_mode == DOCK_TIME_LOCKSTEP;
    if (dock_topic_info_of(id)->deadline_ms > 0 && !pacer)
      dds_lset_requested_deadline_missed(l, on_requested_deadline_missed);
  } else {
    dds_lset_offered_incompatible_qos(l, on_offered_incompatible);
  }
  return l;
}

/* Runs in Cyclone's receive thread (and on our own writes): no lock, no log, two relaxed stores. */
static bool docking_filter_accepts(const void *sample, void *arg)
{
  dock_docking_filter *f = arg;
  uint32_t docking_id;
  memcpy(&docking_id, sample, sizeof docking_id); /* every type's first member: @key uint32 docking_id */
  if (docking_id == f->docking_id) return true;
  __atomic_fetch_add(&f->foreign, 1, __ATOMIC_RELAXED);
  __atomic_store_n(&f->last_foreign_id, docking_id, __ATOMIC_RELAXED);
  return false;
}

uint64_t dock_node_foreign_samples(const dock_node *n, dock_topic_id id, uint32_t *last_id)
{
  const dock_docking_filter *f = &n->filters[id];
  if (last_id) *last_id = __atomic_load_n(&f->last_foreign_id, __ATOMIC_RELAXED);
  return __atomic_load_n(&f->foreign, __ATOMIC_RELAXED);
}

static dds_entity_t topic_of(dock_node *n, dock_topic_id id)
{
  if (n->topics[id] <= 0) {
    const dock_topic_info *t = dock_topic_info_of(id);
    n->topics[id] = dds_create_topic(n->participant, t->desc, t->name, NULL, NULL);
    if (n->topics[id] < 0) {
      dock_node_log(n, "cannot create topic %s: %s", t->name, dds_strretcode(n->topics[id]));
      return n->topics[id];
    }
    dock_docking_filter *f = &n->filters[id];
    f->docking_id = n->opt.docking_id;
    f->foreign = 0;
    f->last_foreign_id = 0;
    struct dds_topic_filter filter = {.mode = DDS_TOPIC_FILTER_SAMPLE_ARG, .f = {.sample_arg = docking_filter_accepts}, .arg = f};
    dds_return_t rc = dds_set_topic_filter_extended(n->topics[id], &filter);
    if (rc != DDS_RETCODE_OK) {
      dock_node_log(n, "cannot set the docking filter of topic %s: %s", t->name, dds_strretcode(rc));
      return rc;
    }
  }
  return n->topics[id];
}

typedef enum reader_kind {
  READER_DATA,        /* the table's QoS, in the waitset for data */
  READER_UNATTACHED,  /* the table's QoS, read by polling */
  READER_KEEP_ALL,    /* the table's QoS but KEEP_ALL, in the waitset (the recorder's) */
  READER_LIVELINESS   /* BEST_EFFORT, VOLATILE, no listener, not in the waitset: only its writers' liveliness */
} reader_kind;

static dds_entity_t create_reader(dock_node *n, dock_topic_id id, reader_kind kind)
{
  dds_entity_t tp = topic_of(n, id);
  if (tp < 0) return tp;
  dds_qos_t *q = dock_qos_create(id, n->opt.docking_id);
  dock_qos_set_timing(q, id, n->opt.lease_ms, n->opt.deadline_ms);
  dds_qset_userdata(q, n->name, strlen(n->name));
  if (kind == READER_LIVELINESS) {
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  }
  if (kind == READER_KEEP_ALL) dds_qset_history(q, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  dds_listener_t *l = kind == READER_LIVELINESS ? NULL : qos_event_listener(n, id, true);
  dds_entity_t rd = dds_create_reader(n->participant, tp, q, l);
  if (l) dds_delete_listener(l);
  dds_delete_qos(q);
  if (rd < 0) {
    dock_node_log(n, "cannot create a reader of %s: %s", dock_topic_info_of(id)->name, dds_strretcode(rd));
    return rd;
  }
  if (kind == READER_DATA || kind == READER_KEEP_ALL) {
    dds_entity_t cond = dds_create_readcondition(rd, DDS_ANY_STATE);
    dds_waitset_attach(n->waitset, cond, rd);
  }
  return rd;
}

dds_entity_t dock_node_reader(dock_node *n, dock_topic_id id) { return create_reader(n, id, READER_DATA); }
dds_entity_t dock_node_reader_unattached(dock_node *n, dock_topic_id id) { return create_reader(n, id, READER_UNATTACHED); }
dds_entity_t dock_node_reader_liveliness(dock_node *n, dock_topic_id id) { return create_reader(n, id, READER_LIVELINESS); }
dds_entity_t dock_node_reader_keep_all(dock_node *n, dock_topic_id id) { return create_reader(n, id, READER_KEEP_ALL); }

dds_entity_t dock_node_writer(dock_node *n, dock_topic_id id)
{
  dds_entity_t tp = topic_of(n, id);
  if (tp < 0) return tp;
  dds_qos_t *q = dock_qos_create(id, n->opt.docking_id);
  dock_qos_set_timing(q, id, n->opt.lease_ms, n->opt.deadline_ms);
  /* A clean end disposes the instance explicitly; a vanished writer only unregisters it,
   * so readers can tell "run over" from "writer gone". */
  dds_qset_writer_data_lifecycle(q, false);
  dds_qset_userdata(q, n->name, strlen(n->name));
  dds_listener_t *l = qos_event_listener(n, id, false);
  dds_entity_t wr = dds_create_writer(n->participant, tp, q, l);
  if (l) dds_delete_listener(l);
  dds_delete_qos(q);
  if (wr < 0) dock_node_log(n, "cannot create a writer of %s: %s", dock_topic_info_of(id)->name, dds_strretcode(wr));
  else if (dock_topic_info_of(id)->lease_manual && n->n_manual_writers < DOCK_T_COUNT)
    n->manual_writers[n->n_manual_writers++] = wr;
  return wr;
}

void dock_node_wait(dock_node *n, dds_duration_t timeout)
{
  if (timeout < 0) timeout = 0;
  (void)dds_waitset_wait(n->waitset, NULL, 0, timeout);
}

void dock_node_health(dock_node *n, Docking_HealthState state, int64_t step, double t, const char *detail)
{
  Docking_ComponentHealth h;
  memset(&h, 0, sizeof h);
  h.docking_id = n->opt.docking_id;
  h.component = n->component;
  h.step = step;
  h.t = t;
  h.state = state;
  h.rejected_inputs = n->rejected_inputs;
  snprintf(h.detail, sizeof h.detail, "%s", detail ? detail : "");
  if (n->health_writer > 0) (void)dds_write(n->health_writer, &h);
  if (!n->state_published || state != n->state) {
    if (detail && detail[0])
      dock_node_log(n, "%s (step %lld): %s", state_name(state), (long long)step, detail);
    else
      dock_node_log(n, "%s (step %lld)", state_name(state), (long long)step);
  }
  n->state = state;
  n->state_published = true;
}

static bool deadline_passed(int64_t t0, double seconds) { return (double)(dock_now_ns() - t0) * 1e-9 > seconds; }

/* A start-up wait between two looks: the node's writers already exist (declared before the
 * scenario, matched during the gate), so their liveliness is asserted as the loop will: a peer
 * must not see a lease lapse in a node that only waits (a monitor took one for a lost controller
 * at step 0 when the controller had started first). */
static void start_wait_pause(dock_node *n, int ms)
{
  dock_live_assert(n);
  dds_sleepfor(DDS_MSECS(ms));
}

int dock_node_wait_plan(dock_node *n, dds_entity_t reader, uint64_t hash, Docking_ApproachPlan *plan)
{
  int64_t t0 = dock_now_ns();
  for (;;) {
    void *buf[1] = {NULL};
    dds_sample_info_t info;
    int got = dds_take(reader, buf, &info, 1, 1);
    if (got > 0) {
      const Docking_ApproachPlan *p = buf[0];
      bool ok = info.valid_data && dock_node_mine(n, p->docking_id) && p->scenario_hash == hash;
      if (ok) *plan = *p;
      dds_return_loan(reader, buf, got);
      if (ok) return DOCK_OK;
      continue;
    }
    if (dock_node_stopping(n)) return DOCK_ERR_STATE;
    if ((double)(dock_now_ns() - t0) * 1e-9 > n->opt.startup_timeout) {
      dock_node_log(n, "no ApproachPlan for scenario %016llx within %g s (dock-gnc)", (unsigned long long)hash,
                    n->opt.startup_timeout);
      return DOCK_ERR_STATE;
    }
    start_wait_pause(n, 10);
  }
}

int dock_node_wait_scenario(dock_node *n, dds_entity_t reader, const dock_params *local, dock_params *p,
                            uint64_t *hash)
{
  int64_t t0 = dock_now_ns();
  bool warned = false;
  for (;;) {
    if (dock_node_stopping(n)) return DOCK_ERR_STATE;
    void *buf[1] = {NULL};
    dds_sample_info_t info;
    int got = dds_take(reader, buf, &info, 1, 1);
    if (got > 0) {
      const Docking_ScenarioParams *s = buf[0];
      int rc = DOCK_OK;
      if (info.valid_data && dock_node_mine(n, s->docking_id)) {
        dock_error err;
        uint64_t h = dock_scenario_hash(s->ini);
        if (h != s->hash) {
          dock_node_log(n, "ScenarioParams: hash %016llx does not match its text (%016llx)", (unsigned long long)s->hash,
                        (unsigned long long)h);
          rc = DOCK_ERR_BAD_INPUT;
        } else if ((rc = dock_scenario_from_text(s->ini, "ScenarioParams", p, &err)) != DOCK_OK) {
          dock_node_log(n, "%s", err.msg);
        } else if (local != NULL && !dock_scenario_same_values(local, p)) {
          dock_node_log(n, "ScenarioParams %016llx from dock-gnc differs from this process's --scenario/--set",
                        (unsigned long long)h);
          rc = DOCK_ERR_BAD_PARAM;
        } else {
          *hash = h;
          dds_return_loan(reader, buf, got);
          return DOCK_OK;
        }
        dds_return_loan(reader, buf, got);
        return rc;
      }
      dds_return_loan(reader, buf, got);
      continue;
    }
    if (!warned && deadline_passed(t0, dock_node_match_warn_after(n))) {
      char who[256];
      warned = true;
      (void)dock_node_describe_matches(reader, who, sizeof who);
      dock_node_log_at(n, DOCK_LOG_WARNING, "warning: after %g s no ScenarioParams yet (expected from dock-gnc; matched writers: %s); still "
                       "waiting up to %g s (dock-doctor --domain %d explains why)",
                    dock_node_match_warn_after(n), who, n->opt.startup_timeout, n->opt.domain);
    }
    if (deadline_passed(t0, n->opt.startup_timeout)) {
      dds_requested_incompatible_qos_status_t iq;
      if (dds_get_requested_incompatible_qos_status(reader, &iq) == DDS_RETCODE_OK && iq.total_count > 0)
        dock_node_log(n, "no ScenarioParams within %g s on domain %d: a writer appeared but its %s QoS does not match "
                         "(see the QoS mismatch above)",
                      n->opt.startup_timeout, n->opt.domain, dock_qos_policy_name(iq.last_policy_id));
      else
        dock_node_log(n, "no ScenarioParams within %g s: dock-gnc never appeared on domain %d", n->opt.startup_timeout,
                      n->opt.domain);
      return DOCK_ERR_STATE;
    }
    /* Not the waitset: other readers' untaken samples would make it spin. */
    start_wait_pause(n, 20);
  }
}

static int match_count(dds_entity_t e, bool *is_reader)
{
  dds_subscription_matched_status_t rs;
  dds_publication_matched_status_t ws;
  if (dds_get_subscription_matched_status(e, &rs) == DDS_RETCODE_OK) {
    *is_reader = true;
    return (int)rs.current_count;
  }
  if (dds_get_publication_matched_status(e, &ws) == DDS_RETCODE_OK) {
    *is_reader = false;
    return (int)ws.current_count;
  }
  return -1;
}

static const char *entity_topic_name(dds_entity_t e, char *buf, size_t len)
{
  dds_entity_t tp = dds_get_topic(e);
  if (tp < 0 || dds_get_name(tp, buf, len) < 0) snprintf(buf, len, "?");
  return buf;
}

/* The peer's name: the user data every node puts on its endpoints, else its GUID prefix. */
static void peer_name(const dds_builtintopic_endpoint_t *ep, char *buf, size_t len)
{
  void *ud = NULL;
  size_t sz = 0;
  if (ep->qos && dds_qget_userdata(ep->qos, &ud, &sz) && sz > 0 && sz < 64) {
    snprintf(buf, len, "%.*s", (int)sz, (const char *)ud);
  } else {
    const unsigned char *g = ep->participant_key.v;
    snprintf(buf, len, "participant %02x%02x%02x%02x:%02x%02x%02x%02x", g[0], g[1], g[2], g[3], g[4], g[5], g[6], g[7]);
  }
  dds_free(ud);
}

void dock_node_writer_name(dds_entity_t rd, dds_instance_handle_t wr, char *buf, size_t len)
{
  dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(rd, wr);
  if (ep == NULL) {
    snprintf(buf, len, "a writer no longer matched");
    return;
  }
  peer_name(ep, buf, len);
  dds_builtintopic_free_endpoint(ep);
}

int dock_node_describe_matches(dds_entity_t e, char *buf, size_t len)
{
  dds_instance_handle_t ih[16];
  bool is_reader = false;
  if (match_count(e, &is_reader) < 0) {
    snprintf(buf, len, "?");
    return -1;
  }
  dds_return_t k = is_reader ? dds_get_matched_publications(e, ih, 16) : dds_get_matched_subscriptions(e, ih, 16);
  if (k < 0) k = 0;
  if (k > 16) k = 16;
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; i < k; i++) {
    dds_builtintopic_endpoint_t *ep = is_reader ? dds_get_matched_publication_data(e, ih[i])
                                                : dds_get_matched_subscription_data(e, ih[i]);
    char nm[80];
    if (ep) {
      peer_name(ep, nm, sizeof nm);
      dds_builtintopic_free_endpoint(ep);
    } else {
      snprintf(nm, sizeof nm, "(gone)");
    }
    int w = snprintf(buf + used, len - used, "%s%s", i ? ", " : "", nm);
    if (w < 0 || (size_t)w >= len - used) break;
    used += (size_t)w;
  }
  if (k == 0) snprintf(buf, len, "nobody");
  return (int)k;
}

void dock_node_log_matched(const dock_node *n, const dds_entity_t *ents, int n_ents)
{
  for (int i = 0; i < n_ents; i++) {
    bool is_reader = false;
    if (match_count(ents[i], &is_reader) < 0) continue;
    char tn[64], who[512];
    int k = dock_node_describe_matches(ents[i], who, sizeof who);
    dock_node_log(n, "matched: %s %s <-> %d %s%s: %s", entity_topic_name(ents[i], tn, sizeof tn),
                  is_reader ? "reader" : "writer", k, is_reader ? "writer" : "reader", k == 1 ? "" : "s", who);
  }
}

/* The component(s) the table expects at the other end of an endpoint of ours. */
static const char *expected_peer(dds_entity_t e, bool is_reader)
{
  char tn[64];
  entity_topic_name(e, tn, sizeof tn);
  for (int i = 0; i < DOCK_T_COUNT; i++) {
    const dock_topic_info *t = dock_topic_info_of((dock_topic_id)i);
    if (strcmp(t->name, tn) == 0) return is_reader ? t->writers : t->readers;
  }
  return "?";
}

double dock_node_match_warn_after(const dock_node *n)
{
  double w = n->opt.startup_timeout / 2;
  return w > 5.0 ? 5.0 : w;
}

/* [-] health samples read at once: 8 kept per component, and a few components more than ours */
#define START_HEALTH_MAX 64

/* The start's reading of ComponentHealth: read, never taken (the loop or the recorder takes them
 * later), so that a sample judged before its sender's role endpoint had matched is judged again
 * once it has (a console matched by the plant's PlantTruth writer before the recorder was: the
 * recorder's RUNNING was refused once and never sent again). Notes who was heard from, and which
 * peers are RUNNING; a FAILED one ends the wait. */
static int read_start_health(dock_node *n, dds_entity_t health_reader, bool judge, bool running[8], dock_heard *heard)
{
  /* Into our own samples (flat: no strings to free), not a loan: Cyclone 0.10.2 keeps one loan per
   * reader, sized by its largest read, and a later loaned read fills that many pointers into the
   * caller's smaller array (dds_read.c, m_loan_size): the executor takes this reader 8 at a time. */
  Docking_ComponentHealth samples[START_HEALTH_MAX];
  void *buf[START_HEALTH_MAX];
  dds_sample_info_t info[START_HEALTH_MAX];
  memset(samples, 0, sizeof samples);
  for (int i = 0; i < START_HEALTH_MAX; i++) buf[i] = &samples[i];
  int got = dds_read(health_reader, buf, info, START_HEALTH_MAX, START_HEALTH_MAX);
  int rc = DOCK_OK;
  for (int i = 0; i < got && rc == DOCK_OK; i++) {
    const Docking_ComponentHealth *h = buf[i];
    if (!info[i].valid_data || !dock_node_mine(n, h->docking_id)) continue;
    dock_heard_note(heard, health_reader, info[i].publication_handle);
    if (!judge || (int)h->component >= 8) continue;
    /* said once per sample (its first reading), judged again quietly while the matches grow */
    bool say = info[i].sample_state == DDS_SST_NOT_READ;
    if (n->health_sender_ok != NULL && !n->health_sender_ok(n->health_ctx, h, info[i].publication_handle, say)) continue;
    if (h->state == Docking_RUNNING) running[h->component] = true;
    if (h->state == Docking_FAILED) {
      dock_node_log(n, "%s failed before the start: %s", dock_component_name(h->component), h->detail);
      rc = DOCK_ERR_STATE;
    }
  }
  return rc;
}

/* The first of @p ents that has no match yet (-1: none). */
static int first_unmatched(const dds_entity_t *ents, int n_ents, bool *is_reader)
{
  for (int i = 0; i < n_ents; i++)
    if (match_count(ents[i], is_reader) < 1) return i;
  return -1;
}

/* Whether every writer matched with a RELIABLE VOLATILE reader of @p ents has been heard from
 * (dock_heard). One that stays unheard for the warning time (since @p *since_ns, its first sight)
 * publishes no health, which every role does (docs/roles.md): a stranger or a hostile peer must not
 * hold the start, so the start goes on without the proof, said once (@p *waived). */
static bool heard_enough(dock_node *n, const dds_entity_t *ents, int n_ents, const dock_heard *heard, int64_t *since_ns,
                         bool *waived)
{
  char who[96] = "", tn[64];
  int i = -1;
  for (int k = 0; k < n_ents && i < 0 && !*waived; k++)
    if (!dock_heard_vouches(heard, ents[k], who, sizeof who)) i = k;
  if (i < 0) {
    *since_ns = 0;
    return true;
  }
  if (*since_ns == 0) *since_ns = dock_now_ns();
  if (!deadline_passed(*since_ns, dock_node_match_warn_after(n))) return false;
  dock_node_log_at(n, DOCK_LOG_WARNING, "warning: after %g s %s, the writer of %s, has sent no ComponentHealth here: starting "
                   "without knowing that it has matched our reader (what it writes before then is lost to us; every role "
                   "publishes its health, docs/roles.md)", dock_node_match_warn_after(n), who,
                   entity_topic_name(ents[i], tn, sizeof tn));
  *waived = true;
  return true;
}

int dock_node_wait_matched(dock_node *n, const dds_entity_t *ents, int n_ents, dds_entity_t health_reader,
                           const Docking_ComponentId *peers, int n_peers)
{
  int64_t t0 = dock_now_ns(), unheard_since_ns = 0;
  bool running[8] = {false};
  bool warned = false, waived = false;
  for (;;) {
    if (dock_node_stopping(n)) return DOCK_ERR_STATE;
    bool missing_is_reader = false;
    int missing = first_unmatched(ents, n_ents, &missing_is_reader);
    bool heard = true;
    /* health only once every endpoint is matched: a RUNNING sample counts only from a sender
     * already seen in its role (health_sender_ok) */
    if (health_reader > 0 && missing < 0) {
      dock_heard h = {.n = 0};
      if (read_start_health(n, health_reader, n_peers > 0, running, &h) != DOCK_OK) return DOCK_ERR_STATE;
      heard = heard_enough(n, ents, n_ents, &h, &unheard_since_ns, &waived);
    }
    int missing_peer = -1;
    for (int i = 0; i < n_peers && missing < 0 && heard && missing_peer < 0; i++)
      if (!running[peers[i]]) missing_peer = i;
    if (missing < 0 && heard && missing_peer < 0) {
      dock_node_log_matched(n, ents, n_ents);
      return DOCK_OK;
    }
    char tn[64];
    const bool warn_now = !warned && deadline_passed(t0, dock_node_match_warn_after(n));
    if (warn_now && missing_peer >= 0) {
      warned = true;
      dock_node_log_at(n, DOCK_LOG_WARNING, "warning: after %g s %s has not reported RUNNING; still waiting up to %g s",
                       dock_node_match_warn_after(n), dock_component_name(peers[missing_peer]), n->opt.startup_timeout);
    } else if (warn_now && missing >= 0) {
      /* Once: the usual cause of silent non-communication is a peer that exists but does not
       * match (QoS, type, partition, security, domain): say so long before the timeout. */
      warned = true;
      dock_node_log_at(n, DOCK_LOG_WARNING, "warning: after %g s the %s of %s has matched no %s (expected: %s); still waiting up to %g s "
                       "(dock-doctor --domain %d explains why)",
                       dock_node_match_warn_after(n), missing_is_reader ? "reader" : "writer",
                       entity_topic_name(ents[missing], tn, sizeof tn), missing_is_reader ? "writer" : "reader",
                       expected_peer(ents[missing], missing_is_reader), n->opt.startup_timeout, n->opt.domain);
    }
    if (deadline_passed(t0, n->opt.startup_timeout)) {
      if (missing >= 0)
        dock_node_log(n, "no %s of %s appeared within %g s on domain %d", missing_is_reader ? "writer" : "reader",
                      entity_topic_name(ents[missing], tn, sizeof tn), n->opt.startup_timeout, n->opt.domain);
      else if (missing_peer >= 0)
        dock_node_log(n, "%s never became ready within %g s on domain %d", dock_component_name(peers[missing_peer]),
                      n->opt.startup_timeout, n->opt.domain);
      else
        dock_node_log(n, "the writers of our readers were not heard from within %g s on domain %d", n->opt.startup_timeout,
                      n->opt.domain);
      return DOCK_ERR_STATE;
    }
    start_wait_pause(n, 20);
  }
}

int dock_node_finish(dock_node *n, int rc, int64_t step, double t, const char *done_detail)
{
  int status = 0;
  if (rc == DOCK_OK) {
    dock_node_health(n, Docking_DONE, step, t, done_detail);
  } else if (dock_node_stopping(n)) {
    if (dock_node_stop_signal())
      dock_node_log(n, "stopped by signal %d at step %lld", dock_node_stop_signal(), (long long)step);
    else
      dock_node_log(n, "stopped at step %lld", (long long)step);
    status = DOCK_EXIT_STOPPED;
  } else {
    name_expiry(n);
    dock_node_health(n, Docking_FAILED, step, t, "see the log");
    status = rc == DOCK_ERR_BAD_PARAM ? DOCK_EXIT_BAD_INPUT : DOCK_EXIT_FAILURE;
  }
  dock_node_fini(n);
  return status;
}

int dock_node_parse_program_arg(const char *prog, int argc, char **argv, int i, dock_node_opts *o,
                                void (*usage)(void *ctx), void *ctx, int *exit_status)
{
  int w = dock_node_parse_common(prog, argc, argv, i, o);
  if (w < 0) {
    *exit_status = DOCK_EXIT_BAD_INPUT;
    return -1;
  }
  if (w > 0) return w;
  if (strcmp(argv[i], "--version") == 0) {
    dock_version_print(prog);
    *exit_status = DOCK_EXIT_OK;
    return -1;
  }
  if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
    usage(ctx);
    *exit_status = DOCK_EXIT_OK;
    return -1;
  }
  return 0;
}

static void simple_usage(void *ctx)
{
  printf("%s%s%s", (const char *)ctx, dock_cli_scenario_usage(), dock_node_common_usage());
}

static int parse_simple_spelled(const char *prog, int argc, char **argv, const char *usage_text, dock_node_opts *o)
{
  for (int i = 1; i < argc; i++) {
    int st, w = dock_node_parse_program_arg(prog, argc, argv, i, o, simple_usage, (void *)usage_text, &st);
    if (w < 0) return st;
    if (w > 0) {
      i += w - 1;
      continue;
    }
    if (strcmp(argv[i], "--help-params") == 0) {
      dock_params_write_markdown(stdout);
      return 0;
    }
    fprintf(stderr, "%s: unknown option '%s' (see --help)\n", prog, argv[i]);
    return DOCK_EXIT_BAD_INPUT;
  }
  return -1;
}

/* The spelled-out argv of dock_node_parse_simple: the options' values point into it for the life of
 * the process, and it is freed at its exit (a store into a static that is never read again is
 * optimised away, and LeakSanitizer then reports the argv as lost: seen in the sanitizer build). */
static char **simple_spelled;
static void free_simple_spelled(void)
{
  dock_cli_getopt_free(simple_spelled);
  simple_spelled = NULL;
}

int dock_node_parse_simple(const char *prog, int argc, char **argv, const char *usage_text, dock_node_opts *o)
{
  dock_node_opts_defaults(o);
  const struct option *tables[] = {dock_node_common_options, dock_cli_scenario_options, NULL};
  char **spelled = NULL;
  int n = dock_cli_getopt(argc, argv, tables, &spelled);
  if (n < 0) {
    fprintf(stderr, "%s: out of memory\n", prog);
    return DOCK_EXIT_FAILURE;
  }
  if (simple_spelled == NULL) atexit(free_simple_spelled);
  else dock_cli_getopt_free(simple_spelled);
  simple_spelled = spelled;
  return parse_simple_spelled(prog, n, simple_spelled, usage_text, o);
}
