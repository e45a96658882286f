/*
 * dock-doctor: why does (or doesn't) the docking stack talk? Joins a domain with the
 * components' configuration flags, listens to the built-in discovery topics (DCPSParticipant,
 * DCPSPublication, DCPSSubscription), and prints the participants, the topics with their
 * types and keys (from the discovered type information), every writer and reader, which
 * writer-reader pairs match, and for each pair that does not, the reason in one sentence.
 * The documented endpoints are the rows of the one QoS table (dds/dock_qos.c).
 *
 * Exit: 0 every documented endpoint is present, as documented and matched; 1 one is missing,
 * differs from the table or matches nobody; 2 bad flags.
 */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_doctor.h"
#include "dock_exit.h"
#include "dock_fault.h"
#include "dock_node.h"
#include "dock_node_flags.h"
#include "dock_opt.h"
#include "dock_scenario_text.h"

#define NAME "dock-doctor"
#define MAX_PP 64
#define MAX_EP 512

typedef struct participant {
  dds_guid_t key;
  char name[64];
  bool named; /* by its own QoS (a secure node's participant carries no name: issue 16, item 6) */
} participant;

typedef struct endpoint {
  bool is_writer;
  char topic[64];
  char type[96];
  char who[64]; /* participant name */
  dds_guid_t key, pp;
  doctor_qos q;
  bool matched; /* with at least one counterpart */
} endpoint;

typedef struct topic_types {
  char topic[64];
  bool have_desc;
  char keys[128];
  const char *ext;
} topic_types;

typedef struct doctor {
  dds_entity_t pp;
  dds_guid_t self;
  participant p[MAX_PP];
  int n_p;
  endpoint e[MAX_EP];
  int n_e;
  topic_types tt[MAX_EP];
  int n_tt;
  int problems;
  int guided;                                          /* -1 unknown, else the scenario's approach is guided */
  Docking_FaultReport faults[Docking_INPUT_FLOOD + 1]; /* the docking's newest FaultReport of each kind */
  bool fault_seen[Docking_INPUT_FLOOD + 1];
  const char *only; /* --only COMPONENT: expect only that component's endpoints */
  const char *as;   /* --as NAME: the participant named NAME takes --only's role (a candidate) */
} doctor;

static bool guid_eq(const dds_guid_t *a, const dds_guid_t *b) { return memcmp(a->v, b->v, 12) == 0; }

/* HISTORY is optional in an RTPS announcement and not matched; Fast DDS 2.9 sends none, and
 * what is not sent reads as the default KEEP_LAST 1. Only Cyclone (GUID prefix 01.10, the vendor
 * id by RTPS convention) is known to announce it, so another vendor's "KEEP_LAST 1" against the
 * table is what was not said, not a fault (the kit judges such a writer by its behaviour). */
static bool history_unannounced(const endpoint *e, const char *why)
{
  bool cyclone = e->key.v[0] == 0x01 && e->key.v[1] == 0x10;
  return e->is_writer && !cyclone && strncmp(why, "keeps HISTORY KEEP_LAST 1;", 26) == 0;
}

static void guid_text(const dds_guid_t *g, char *buf, size_t len)
{
  snprintf(buf, len, "%02x%02x%02x%02x:%02x%02x%02x%02x:%02x%02x%02x%02x", g->v[0], g->v[1], g->v[2], g->v[3], g->v[4], g->v[5],
           g->v[6], g->v[7], g->v[8], g->v[9], g->v[10], g->v[11]);
}

static void qos_name(const dds_qos_t *q, char *buf, size_t len)
{
  char *nm = NULL;
  void *ud = NULL;
  size_t sz = 0;
  buf[0] = '\0';
  if (q && dds_qget_entity_name(q, &nm) && nm && nm[0])
    snprintf(buf, len, "%s", nm);
  else if (q && dds_qget_userdata(q, &ud, &sz) && sz > 0 && sz < 64)
    snprintf(buf, len, "%.*s", (int)sz, (const char *)ud);
  dds_free(nm);
  dds_free(ud);
}

static const char *participant_name(const doctor *d, const dds_guid_t *pp)
{
  for (int i = 0; i < d->n_p; i++)
    if (guid_eq(&d->p[i].key, pp)) return d->p[i].name;
  return NULL;
}

static void collect_participants(doctor *d)
{
  dds_entity_t rd = dds_create_reader(d->pp, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, NULL, NULL);
  void *buf[MAX_PP] = {NULL};
  dds_sample_info_t info[MAX_PP];
  int n = dds_read(rd, buf, info, MAX_PP, MAX_PP);
  for (int i = 0; i < n && d->n_p < MAX_PP; i++) {
    const dds_builtintopic_participant_t *s = buf[i];
    if (!info[i].valid_data || info[i].instance_state != DDS_IST_ALIVE || guid_eq(&s->key, &d->self)) continue;
    participant *p = &d->p[d->n_p++];
    p->key = s->key;
    qos_name(s->qos, p->name, sizeof p->name);
    p->named = p->name[0] != '\0';
    if (!p->named) guid_text(&s->key, p->name, sizeof p->name);
  }
  if (n > 0) dds_return_loan(rd, buf, n);
  dds_delete(rd);
}

/* A participant without a name of its own (a secure node's) takes its endpoints' name: they
 * travel in (encrypted) discovery, which this doctor reads when its identity is granted that. */
static void name_participants_by_endpoints(doctor *d)
{
  for (int i = 0; i < d->n_p; i++) {
    participant *p = &d->p[i];
    for (int j = 0; j < d->n_e && !p->named; j++) {
      const endpoint *e = &d->e[j];
      if (!guid_eq(&e->pp, &p->key) || strncmp(e->who, "dock-", 5) != 0) continue;
      memcpy(p->name, e->who, sizeof p->name); /* both 64 bytes */
      p->named = true;
    }
  }
}

static topic_types *types_of(doctor *d, const char *topic)
{
  for (int i = 0; i < d->n_tt; i++)
    if (strcmp(d->tt[i].topic, topic) == 0) return &d->tt[i];
  return NULL;
}

/* The key fields and extensibility of a discovered type, from its XTypes type information
 * (dds_create_topic_descriptor resolves it with the type lookup service). */
static void learn_type(doctor *d, dds_builtintopic_endpoint_t *s)
{
  if (types_of(d, s->topic_name) != NULL || d->n_tt >= MAX_EP) return;
  const dds_typeinfo_t *ti = NULL;
  topic_types *t = &d->tt[d->n_tt];
  memset(t, 0, sizeof *t);
  snprintf(t->topic, sizeof t->topic, "%s", s->topic_name);
  dds_topic_descriptor_t *desc = NULL;
  if (dds_builtintopic_get_endpoint_type_info(s, &ti) == DDS_RETCODE_OK && ti != NULL &&
      dds_create_topic_descriptor(DDS_FIND_SCOPE_GLOBAL, d->pp, ti, DDS_SECS(2), &desc) == DDS_RETCODE_OK) {
    t->have_desc = true;
    doctor_keys_text(desc, t->keys, sizeof t->keys);
    t->ext = doctor_extensibility(desc);
    dds_delete_topic_descriptor(desc);
    d->n_tt++;
  }
  /* no type information (e.g. a vendor that does not send it): ask the next endpoint */
}

static void collect_endpoints(doctor *d, dds_entity_t topic, bool is_writer)
{
  dds_entity_t rd = dds_create_reader(d->pp, topic, NULL, NULL);
  static void *buf[MAX_EP];
  static dds_sample_info_t info[MAX_EP];
  memset(buf, 0, sizeof buf);
  int n = dds_read(rd, buf, info, MAX_EP, MAX_EP);
  for (int i = 0; i < n && d->n_e < MAX_EP; i++) {
    dds_builtintopic_endpoint_t *s = buf[i];
    if (!info[i].valid_data || info[i].instance_state != DDS_IST_ALIVE || guid_eq(&s->participant_key, &d->self)) continue;
    endpoint *e = &d->e[d->n_e++];
    memset(e, 0, sizeof *e);
    e->is_writer = is_writer;
    snprintf(e->topic, sizeof e->topic, "%s", s->topic_name);
    snprintf(e->type, sizeof e->type, "%s", s->type_name);
    e->key = s->key;
    e->pp = s->participant_key;
    const char *pn = participant_name(d, &s->participant_key);
    char ud[64];
    qos_name(s->qos, ud, sizeof ud);
    if (ud[0])
      snprintf(e->who, sizeof e->who, "%s", ud);
    else if (pn)
      memcpy(e->who, pn, strlen(pn) + 1); /* both 64 bytes */
    else
      guid_text(&s->participant_key, e->who, sizeof e->who);
    /* a candidate in the role, under its own name (dock-conformance): judged as the role */
    if (d->as != NULL && d->only != NULL && strcmp(e->who, d->as) == 0) snprintf(e->who, sizeof e->who, "%s", d->only);
    doctor_qos_from(&e->q, s->qos, is_writer);
    learn_type(d, s);
  }
  if (n > 0) dds_return_loan(rd, buf, n);
  dds_delete(rd);
}

static const dock_topic_info *documented(const char *topic, dock_topic_id *id)
{
  for (int i = 0; i < DOCK_T_COUNT; i++) {
    const dock_topic_info *t = dock_topic_info_of((dock_topic_id)i);
    if (strcmp(t->name, topic) == 0) {
      if (id) *id = (dock_topic_id)i;
      return t;
    }
  }
  return NULL;
}

static void problem(doctor *d, const char *fmt, const char *a, const char *b, const char *c, const char *e)
{
  printf("  PROBLEM: ");
  printf(fmt, a, b, c, e);
  printf("\n");
  d->problems++;
}

/* Every topic that anyone or the table has, in the table's order, then the undocumented ones. */
static int topic_list(const doctor *d, const char **names, int max)
{
  int n = 0;
  for (int i = 0; i < DOCK_T_COUNT && n < max; i++) names[n++] = dock_topic_info_of((dock_topic_id)i)->name;
  for (int i = 0; i < d->n_e && n < max; i++) {
    bool seen = false;
    for (int k = 0; k < n; k++) seen = seen || strcmp(names[k], d->e[i].topic) == 0;
    if (!seen) names[n++] = d->e[i].topic;
  }
  return n;
}

static bool expected_here(const doctor *d, const char *component) { return d->only == NULL || strcmp(d->only, component) == 0; }

/* The topic's line, and whether its discovered type agrees with the IDL. */
static void report_type(doctor *d, const char *topic, const dock_topic_info *t)
{
  const topic_types *ty = types_of(d, topic);
  printf("\n%s", topic);
  if (t)
    printf("  (documented: %s)", t->type_name);
  else
    printf("  (NOT in the table of dds/dock_qos.c)");
  if (ty) printf("  keys: %s; %s", ty->keys, ty->ext);
  printf("\n");
  if (t && ty) {
    char keys[128];
    doctor_keys_text(t->desc, keys, sizeof keys);
    if (strcmp(keys, ty->keys) != 0) problem(d, "the discovered type has keys %s; the IDL says %s%s%s", ty->keys, keys, "", "");
    if (strcmp(ty->ext, doctor_extensibility(t->desc)) != 0)
      problem(d, "the discovered type is %s; the IDL says %s%s%s", ty->ext, doctor_extensibility(t->desc), "", "");
  }
}

/* Endpoint @p e's counterparts that match it, named in @p names; each mismatched pair printed once
 * (from the writer's line). @return how many match. */
static int count_matches(const doctor *d, const endpoint *e, char *names, size_t len)
{
  int matched = 0;
  size_t used = 0;
  char why[400];
  names[0] = '\0';
  for (int k = 0; k < d->n_e; k++) {
    const endpoint *o = &d->e[k];
    if (o->is_writer == e->is_writer || strcmp(o->topic, e->topic) != 0) continue;
    const endpoint *w = e->is_writer ? e : o, *r = e->is_writer ? o : e;
    if (doctor_explain_match(w->who, w->type, &w->q, r->who, r->type, &r->q, why, sizeof why)) {
      matched++;
      int n = snprintf(names + used, len - used, "%s%s", used ? ", " : "", o->who);
      if (n > 0 && (size_t)n < len - used) used += (size_t)n;
    } else if (e->is_writer) {
      printf("    no match: %s\n", why);
    }
  }
  return matched;
}

/* An endpoint whose QoS differs from the table's row @p tid: a problem, or a note when it is
 * compatible anyway. */
static void judge_documented(doctor *d, const endpoint *e, dock_topic_id tid, const dock_topic_info *t)
{
  char why[400];
  if (strcmp(e->type, t->type_name) != 0) {
    problem(d, "the %s of %s has type %s; the table says %s", e->is_writer ? "writer" : "reader", e->who, e->type, t->type_name);
    return;
  }
  if (doctor_check_documented(tid, &e->q, e->is_writer, why, sizeof why)) return;
  /* The table documents what the writer offers; a reader may ask for less (the monitor's
   * liveliness-only BEST_EFFORT reader): that is a note, unless it cannot match the table. */
  char why2[400];
  dds_qos_t *tq = dock_qos_create(tid, 1);
  doctor_qos doc;
  doctor_qos_from(&doc, tq, true);
  dds_delete_qos(tq);
  bool fits = !e->is_writer && doctor_explain_match("the table", t->type_name, &doc, e->who, e->type, &e->q, why2, sizeof why2);
  doctor_qos_fini(&doc);
  if (fits)
    printf("    note: the reader of %s %s (it asks for less than the table offers: compatible)\n", e->who, why);
  else if (history_unannounced(e, why))
    printf("    note: the writer of %s announces no HISTORY (RTPS leaves it out; its vendor's GUID prefix is not "
           "Cyclone's): the table's %s is not judged here\n",
           e->who, strstr(why, "the table says ") + 15);
  else
    problem(d, "the %s of %s %s%s", e->is_writer ? "writer" : "reader", e->who, why, "");
}

/* One endpoint's line: its QoS, its matches, and what the table says of it. */
static void report_endpoint(doctor *d, endpoint *e, dock_topic_id tid, const dock_topic_info *t, int nw, int nr)
{
  char qt[160], names[400];
  doctor_qos_text(&e->q, e->is_writer, qt, sizeof qt);
  int matched = count_matches(d, e, names, sizeof names);
  e->matched = matched > 0;
  printf("  %s %-19s %-26s %s; matched with %d%s%s%s\n", e->is_writer ? "writer" : "reader", e->who, e->type, qt, matched,
         matched ? " (" : "", names, matched ? ")" : "");
  if (t) judge_documented(d, e, tid, t);
  if (!e->matched && (e->is_writer ? nr : nw) > 0)
    problem(d, "the %s of %s matches none of the %s%s (see 'no match' above)", e->is_writer ? "writer" : "reader", e->who,
            e->is_writer ? "readers" : "writers", "");
}

static bool has_endpoint(const doctor *d, bool is_writer, const char *topic, const char *who)
{
  for (int i = 0; i < d->n_e; i++)
    if (d->e[i].is_writer == is_writer && strcmp(d->e[i].topic, topic) == 0 && strcmp(d->e[i].who, who) == 0) return true;
  return false;
}

/* The documented endpoints of topic @p t that are missing. */
static void report_missing(doctor *d, const dock_topic_info *t)
{
  const char *want[8];
  int nwant = doctor_components_in(t->writers, NULL, want, 8);
  for (int k = 0; k < nwant; k++) {
    if (!expected_here(d, want[k])) continue;
    if (strcmp(t->name, "ThrustCommand") == 0 && d->guided == 0) continue; /* gnc thrusts only in a guided approach */
    if (!has_endpoint(d, true, t->name, want[k]))
      problem(d, "MISSING: no writer of %s from %s (the table says %s writes it)", t->name, want[k], t->writers, "");
  }
  const char *writer1[1];
  int nwr = doctor_components_in(t->writers, NULL, writer1, 1);
  nwant = doctor_components_in(t->readers, nwr == 1 && strcmp(t->readers, "all") == 0 ? writer1[0] : NULL, want, 8);
  for (int k = 0; k < nwant; k++) {
    if (expected_here(d, want[k]) && !has_endpoint(d, false, t->name, want[k]))
      problem(d, "MISSING: no reader of %s in %s (the table says it is read by %s)", t->name, want[k], t->readers, "");
  }
}

static void report_topic(doctor *d, const char *topic)
{
  dock_topic_id tid = DOCK_T_COUNT;
  const dock_topic_info *t = documented(topic, &tid);
  int nw = 0, nr = 0;
  for (int i = 0; i < d->n_e; i++)
    if (strcmp(d->e[i].topic, topic) == 0) (*(d->e[i].is_writer ? &nw : &nr))++;
  report_type(d, topic, t);
  /* the endpoints, each with its QoS and its matches */
  for (int i = 0; i < d->n_e; i++)
    if (strcmp(d->e[i].topic, topic) == 0) report_endpoint(d, &d->e[i], tid, t, nw, nr);
  if (t != NULL) report_missing(d, t);
}

/* The scenario (TRANSIENT_LOCAL) says whether the approach is guided, i.e. whether dock-gnc
 * writes ThrustCommand. */
static void learn_approach(doctor *d, dds_entity_t rd)
{
  void *buf[4] = {NULL};
  dds_sample_info_t info[4];
  int n = dds_read(rd, buf, info, 4, 4);
  for (int i = 0; i < n; i++) {
    const Docking_ScenarioParams *s = buf[i];
    dock_params p;
    dock_error err;
    if (info[i].valid_data && dock_scenario_from_text(s->ini, "ScenarioParams", &p, &err) == DOCK_OK)
      d->guided = p.approach == DOCK_APPROACH_GUIDED;
  }
  if (n > 0) dds_return_loan(rd, buf, n);
}

/* The docking's FaultReports (TRANSIENT_LOCAL, the newest of each kind: a doctor that joins late
 * gets them), into our own copies. */
static void learn_faults(doctor *d, dds_entity_t rd, uint32_t docking_id)
{
  enum { MAX = 16 };
  Docking_FaultReport f[MAX];
  dds_sample_info_t info[MAX];
  void *buf[MAX];
  memset(f, 0, sizeof f);
  for (int i = 0; i < MAX; i++) buf[i] = &f[i];
  int n = dds_read(rd, buf, info, MAX, MAX);
  for (int i = 0; i < n; i++) {
    int k = (int)f[i].kind;
    if (!info[i].valid_data || f[i].docking_id != docking_id || k < 0 || k > Docking_INPUT_FLOOD) continue;
    if (d->fault_seen[k] && d->faults[k].step > f[i].step) continue; /* two reporters: the newer */
    d->faults[k] = f[i];
    d->fault_seen[k] = true;
  }
}

/* The active faults, each a problem. */
static void report_faults(doctor *d)
{
  int active = 0;
  for (int k = 0; k <= Docking_INPUT_FLOOD; k++) active += d->fault_seen[k] && d->faults[k].active;
  printf("\nfaults (%d active):\n", active);
  for (int k = 0; k <= Docking_INPUT_FLOOD; k++) {
    const Docking_FaultReport *f = &d->faults[k];
    if (!d->fault_seen[k]) continue;
    printf("  %s %s: %s, reported by %s at step %lld (t = %.3f s%s): %s\n", dock_fault_kind_name(f->kind),
           f->active ? "ACTIVE" : "cleared", dock_component_name((Docking_ComponentId)f->component),
           dock_component_name((Docking_ComponentId)f->reporter), (long long)f->step, f->t,
           f->contact_begun ? ", contact had begun" : "", f->detail);
    if (f->active) {
      printf("PROBLEM: %s is active: %s\n", dock_fault_kind_name(f->kind), f->detail);
      d->problems++;
    }
  }
}

/* What the flags give besides the node's. */
typedef struct doctor_flags {
  double listen; /* [s] --listen S */
  const char *only, *as;
} doctor_flags;

static const dock_opt doctor_flag_opts[] = {{.name = "listen",
                                             .kind = DOCK_OPT_REAL,
                                             .arg = "S",
                                             .offset = offsetof(doctor_flags, listen),
                                             .min = 0,
                                             .max = 600,
                                             .flags = DOCK_OPT_MIN_OPEN,
                                             .what = "seconds",
                                             .help = "listen to discovery for S seconds (default 2)"},
                                            {.name = "only",
                                             .kind = DOCK_OPT_STRING,
                                             .arg = "COMPONENT",
                                             .offset = offsetof(doctor_flags, only),
                                             .help = "expect only the endpoints of COMPONENT (e.g. dock-impedance)"},
                                            {.name = "as",
                                             .kind = DOCK_OPT_STRING,
                                             .arg = "NAME",
                                             .offset = offsetof(doctor_flags, as),
                                             .help = "with --only: the participant named NAME (its user data) is COMPONENT, a\n"
                                                     "candidate in that role under its own name"},
                                            {.name = "markdown",
                                             .kind = DOCK_OPT_ACTION,
                                             .action = doctor_write_conformance_markdown,
                                             .help = "print the conformance table (docs/conformance.md) and exit"},
                                            {0}};

static const dock_opt_program doctor_prog = {
    .name = NAME,
    .synopsis = "[flags]",
    .intro = "Joins the domain, listens to discovery and explains who talks to whom and, when two endpoints\n"
             "do not match, why, and lists the docking's faults (FaultReport). Exits 1 when a documented endpoint\n"
             "(dds/dock_qos.c) is missing, differs from the table or matches nobody, or a fault is active.\n",
    .epilog = "Exit status: 0 every documented endpoint is present, as documented and matched, and no fault of\n"
              "the docking (--docking-id) is active; 1 one is missing, differs from the table or matches nobody, or a\n"
              "FaultReport is active; 2 bad flags.\n"};

/* The participant, after the configuration rule of every node; a secure one only when its
 * credentials have started. @return DOCK_OK or the exit status. */
static int open_participant(doctor *d, const dock_node_opts *opt, char *desc, size_t len)
{
  if (dock_node_choose_config(NAME, opt, desc, len) != DOCK_OK) return DOCK_EXIT_FAILURE;
  dock_credentials cred;
  char why[4200];
  if (dock_credentials_read(getenv("CYCLONEDDS_URI"), &cred, why, sizeof why) != 0)
    fprintf(stderr, NAME ": warning: %s\n", why);
  else if (cred.secure && dock_credentials_started(&cred, time(NULL), why, sizeof why) != 0) {
    fprintf(stderr, NAME ": %s\n", why); /* as every node says it (dock_node_open) */
    return DOCK_EXIT_FAILURE;
  }
  dds_qos_t *pq = dock_node_participant_qos(NAME, cred.secure);
  d->pp = dds_create_participant((dds_domainid_t)opt->domain, pq, NULL);
  dds_delete_qos(pq);
  if (d->pp < 0) {
    fprintf(stderr, NAME ": cannot create the DDS participant on domain %d with %s: %s\n", opt->domain, desc,
            dds_strretcode(d->pp));
    return DOCK_EXIT_FAILURE;
  }
  dds_get_guid(d->pp, &d->self);
  return DOCK_OK;
}

/* Listen for @p listen seconds, then read what discovery (and the scenario) says. */
static void listen_and_collect(doctor *d, uint32_t docking_id, double listen)
{
  const dock_topic_info *sp = dock_topic_info_of(DOCK_T_SCENARIO_PARAMS);
  dds_entity_t tp = dds_create_topic(d->pp, sp->desc, sp->name, NULL, NULL);
  dds_qos_t *q = dock_qos_create(DOCK_T_SCENARIO_PARAMS, docking_id);
  dds_entity_t rd_scn = dds_create_reader(d->pp, tp, q, NULL);
  dds_delete_qos(q);
  const dock_topic_info *fr = dock_topic_info_of(DOCK_T_FAULT_REPORT);
  dds_entity_t tf = dds_create_topic(d->pp, fr->desc, fr->name, NULL, NULL);
  q = dock_qos_create(DOCK_T_FAULT_REPORT, docking_id);
  dds_entity_t rd_fault = dds_create_reader(d->pp, tf, q, NULL);
  dds_delete_qos(q);
  dds_sleepfor((dds_duration_t)(listen * 1e9));
  learn_approach(d, rd_scn);
  learn_faults(d, rd_fault, docking_id);
  dds_delete(rd_scn);
  dds_delete(rd_fault);
  collect_participants(d);
  collect_endpoints(d, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, true);
  collect_endpoints(d, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, false);
  name_participants_by_endpoints(d);
}

static void print_participants(const doctor *d)
{
  printf("participants (%d):\n", d->n_p);
  for (int i = 0; i < d->n_p; i++) {
    char g[40];
    int nw = 0, nr = 0;
    guid_text(&d->p[i].key, g, sizeof g);
    for (int k = 0; k < d->n_e; k++)
      if (guid_eq(&d->e[k].pp, &d->p[i].key)) (*(d->e[k].is_writer ? &nw : &nr))++;
    printf("  %-19s %s  %d writers, %d readers\n", d->p[i].name, g, nw, nr);
  }
}

int main(int argc, char **argv)
{
  static doctor d;
  dock_node_opts opt;
  dock_node_opts_defaults(&opt);
  doctor_flags f = {.listen = 2.0};
  const dock_opt_table tables[] = {{dock_node_flag_opts, &opt}, {doctor_flag_opts, &f}, {dock_opt_standard, NULL}};
  int st = dock_opt_parse(&doctor_prog, tables, 3, argc, argv, NULL);
  if (st != DOCK_OPT_GO) return st;
  d.guided = -1;
  d.only = f.only;
  d.as = f.as;
  char desc[4200];
  if ((st = open_participant(&d, &opt, desc, sizeof desc)) != DOCK_OK) return st;
  listen_and_collect(&d, opt.docking_id, f.listen);
  printf("dock-doctor: domain %d, %s, listened %g s\n", opt.domain, desc, f.listen);
  print_participants(&d);
  const char *names[MAX_EP];
  int nt = topic_list(&d, names, MAX_EP);
  printf("topics (%d documented; approach %s):", DOCK_T_COUNT,
         d.guided < 0 ? "unknown (no ScenarioParams)"
         : d.guided   ? "guided"
                      : "coast");
  for (int i = 0; i < nt; i++) report_topic(&d, names[i]);
  report_faults(&d);
  if (d.n_p == 0)
    printf("\nPROBLEM: no participant at all on domain %d: the stack is not running, runs on another domain or "
           "network configuration, or uses DDS Security while this doctor does not (a secure and a plain participant "
           "do not see each other)\n",
           opt.domain);
  printf("\n%s: %d problem%s\n", d.problems || d.n_p == 0 ? "UNHEALTHY" : "HEALTHY", d.problems, d.problems == 1 ? "" : "s");
  for (int i = 0; i < d.n_e; i++) doctor_qos_fini(&d.e[i].q);
  dds_delete(d.pp);
  return d.problems || d.n_p == 0 ? DOCK_EXIT_FAILURE : DOCK_EXIT_OK;
}
