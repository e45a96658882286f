#include "dock_opt.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "dock_version.h"

const dock_opt dock_opt_standard[] = {
    {.name = "help", .short_name = 'h', .kind = DOCK_OPT_HELP, .help = "print this help and exit"},
    {.name = "version", .kind = DOCK_OPT_VERSION, .help = "print the version and the git revision, and exit"},
    {0}};

const dock_opt dock_opt_none[] = {{0}};

/* getopt_long's code for option i of the merged list: distinct codes above every short option,
 * because glibc takes an abbreviation that fits several options of the same code for the first
 * of them (--s: --scenario) instead of refusing it as ambiguous */
#define OPT_CODE0 256

/* The options of every table, flattened, with where each came from. */
typedef struct merged {
  int n;
  const dock_opt **opt;
  int *table;
  struct option *lo;
  char shorts[128];
} merged;

static void merged_free(merged *m) { free(m->opt), free(m->table), free(m->lo); }

static int merge(const dock_opt_table *tables, int n, merged *m)
{
  memset(m, 0, sizeof *m);
  int total = 0;
  for (int t = 0; t < n; t++)
    for (const dock_opt *o = tables[t].opts; o->name; o++) total++;
  m->opt = calloc((size_t)total + 1, sizeof *m->opt);
  m->table = calloc((size_t)total + 1, sizeof *m->table);
  m->lo = calloc((size_t)total + 1, sizeof *m->lo);
  if (!m->opt || !m->table || !m->lo) return -1;
  size_t s = 0;
  m->shorts[s++] = '-'; /* operands come back in place (code 1), never moved to the end */
  m->shorts[s++] = ':'; /* a missing value is ':', not '?' */
  for (int t = 0; t < n; t++)
    for (const dock_opt *o = tables[t].opts; o->name; o++, m->n++) {
      m->opt[m->n] = o;
      m->table[m->n] = t;
      m->lo[m->n] = (struct option){o->name, o->arg ? required_argument : no_argument, NULL, OPT_CODE0 + m->n};
      if (o->short_name && s + 3 < sizeof m->shorts) {
        m->shorts[s++] = o->short_name;
        if (o->arg) m->shorts[s++] = ':';
      }
    }
  m->shorts[s] = '\0';
  return 0;
}

static int index_of_short(const merged *m, int c)
{
  for (int i = 0; i < m->n; i++)
    if (m->opt[i]->short_name == c) return i;
  return -1;
}

/* "a, b or c" */
static void words_text(const char *const *w, char *buf, size_t len)
{
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; w && w[i]; i++) {
    const char *sep = i == 0 ? "" : w[i + 1] ? ", " : " or ";
    int k = snprintf(buf + used, len - used, "%s%s", sep, w[i]);
    if (k < 0 || (size_t)k >= len - used) return;
    used += (size_t)k;
  }
}

static int parse_integer(const dock_opt *o, const char *v, long long *x, char *why, size_t len)
{
  char *end = NULL;
  errno = 0;
  *x = strtoll(v, &end, 10);
  bool sign_ok = o->kind != DOCK_OPT_UINT32 || v[0] != '-';
  if (end == v || *end != '\0' || errno != 0 || !sign_ok || (double)*x < o->min || (double)*x > o->max) {
    snprintf(why, len, "expected %s in [%.0f, %.0f]", o->what ? o->what : "an integer", o->min, o->max);
    return -1;
  }
  return 0;
}

static int parse_real(const dock_opt *o, const char *v, double *x, char *why, size_t len)
{
  char *end = NULL;
  *x = strtod(v, &end);
  bool low_ok = (o->flags & DOCK_OPT_MIN_OPEN) ? *x > o->min : *x >= o->min;
  if (end == v || *end != '\0' || !isfinite(*x) || !low_ok || !(*x <= o->max)) {
    snprintf(why, len, "expected %s in %c%.15g, %.15g]", o->what ? o->what : "a number",
             (o->flags & DOCK_OPT_MIN_OPEN) ? '(' : '[', o->min, o->max);
    return -1;
  }
  return 0;
}

static int check_file(const char *v, char *why, size_t len)
{
  struct stat st;
  if (stat(v, &st) != 0 || access(v, R_OK) != 0) {
    snprintf(why, len, "cannot read it (%s)", strerror(errno));
    return -1;
  }
  if (S_ISDIR(st.st_mode)) {
    snprintf(why, len, "is a folder, not a file");
    return -1;
  }
  return 0;
}

static int parse_enum(const dock_opt *o, const char *v, int *x, char *why, size_t len)
{
  for (int i = 0; o->words && o->words[i]; i++)
    if (strcmp(o->words[i], v) == 0) {
      *x = i;
      return 0;
    }
  char w[256];
  words_text(o->words, w, sizeof w);
  snprintf(why, len, "expected %s", w);
  return -1;
}

/* The value of a valued option into its field. @return 0, or -1 with why. */
static int store(const dock_opt *o, void *base, const char *v, char *why, size_t len)
{
  char *dest = (char *)base + o->offset;
  long long i = 0;
  double r = 0;
  int e = 0;
  switch (o->kind) {
    case DOCK_OPT_FILE:
      if (check_file(v, why, len) != 0) return -1;
      /* fall through */
    case DOCK_OPT_STRING: *(const char **)(void *)dest = v; return 0;
    case DOCK_OPT_INT:
      if (parse_integer(o, v, &i, why, len)) return -1;
      *(int *)(void *)dest = (int)i;
      return 0;
    case DOCK_OPT_UINT32:
      if (parse_integer(o, v, &i, why, len)) return -1;
      *(uint32_t *)(void *)dest = (uint32_t)i;
      return 0;
    case DOCK_OPT_LLONG:
      if (parse_integer(o, v, &i, why, len)) return -1;
      *(long long *)(void *)dest = i;
      return 0;
    case DOCK_OPT_REAL:
      if (parse_real(o, v, &r, why, len)) return -1;
      *(double *)(void *)dest = r;
      return 0;
    case DOCK_OPT_ENUM:
      if (parse_enum(o, v, &e, why, len)) return -1;
      *(int *)(void *)dest = e;
      return 0;
    case DOCK_OPT_CALL: return o->check(v, dest, why, len) == 0 ? 0 : -1;
    default: snprintf(why, len, "takes no value"); return -1;
  }
}

/* The options a parse has seen, for "given twice". */
typedef struct seen {
  const dock_opt *opt;
  const char *value;
} seen;

static int bad(const dock_opt_program *p, const char *fmt, const char *a, const char *b, const char *c)
{
  fprintf(stderr, "%s: ", p->name);
  fprintf(stderr, fmt, a, b, c);
  fprintf(stderr, "\n");
  return DOCK_EXIT_BAD_INPUT;
}

typedef struct parse_state {
  const dock_opt_program *prog;
  const dock_opt_table *tables;
  int n_tables;
  merged m;
  dock_opt_result *res;
  seen *seen;
  int n_seen;
} parse_state;

static int record(parse_state *s, int i, const char *value)
{
  dock_opt_result *r = s->res;
  if (r == NULL) return 0;
  if (r->n_given >= DOCK_OPT_MAX_GIVEN) return bad(s->prog, "too many options (at most %d)%s%s", "256", "", "");
  r->given[r->n_given++] = (dock_opt_given){s->m.opt[i], s->m.table[i], value};
  return 0;
}

/* Option i of the merged list, with its value. @return DOCK_OPT_GO or the exit status. */
static int take(parse_state *s, int i, const char *value)
{
  const dock_opt *o = s->m.opt[i];
  const dock_opt_program *p = s->prog;
  for (int k = 0; k < s->n_seen && !(o->flags & DOCK_OPT_REPEAT); k++) {
    if (s->seen[k].opt != o) continue;
    if (o->arg) return bad(p, "--%s given twice ('%s' and '%s')", o->name, s->seen[k].value, value);
    return bad(p, "--%s given twice%s%s", o->name, "", "");
  }
  s->seen[s->n_seen++] = (seen){o, value};
  switch (o->kind) {
    case DOCK_OPT_HELP: dock_opt_help(p, s->tables, s->n_tables, stdout); return DOCK_EXIT_OK;
    case DOCK_OPT_VERSION: dock_version_print(p->name); return DOCK_EXIT_OK;
    case DOCK_OPT_ACTION: o->action(stdout); return DOCK_EXIT_OK;
    case DOCK_OPT_FLAG: *(bool *)(void *)((char *)s->tables[s->m.table[i]].base + o->offset) = true; break;
    default: {
      char why[300];
      if (store(o, s->tables[s->m.table[i]].base, value, why, sizeof why) != 0)
        return bad(p, "--%s '%s': %s", o->name, value, why);
    }
  }
  return record(s, i, value) == 0 ? DOCK_OPT_GO : DOCK_EXIT_BAD_INPUT;
}

static int operand(parse_state *s, char *arg)
{
  dock_opt_result *r = s->res;
  int max = s->prog->max_args < 0 ? DOCK_OPT_MAX_GIVEN : s->prog->max_args;
  if (r == NULL || r->n_args >= max) {
    if (arg[0] == '-' && arg[1] != '\0') return bad(s->prog, "unknown option '%s' (see --help)", arg, "", "");
    return bad(s->prog, "unexpected argument '%s' (see --help)", arg, "", "");
  }
  r->args[r->n_args++] = arg;
  return DOCK_OPT_GO;
}

/* What getopt_long refused: an unknown option (named without its =value), a value missing. */
static int refused(parse_state *s, int c, const char *arg)
{
  const dock_opt_program *p = s->prog;
  if (c == ':') {
    int i = optopt >= OPT_CODE0 ? optopt - OPT_CODE0 : index_of_short(&s->m, optopt);
    if (i >= 0 && optopt >= OPT_CODE0) return bad(p, "--%s: missing its value%s%s", s->m.opt[i]->name, "", "");
    char sh[2] = {(char)optopt, '\0'};
    return bad(p, "-%s: missing its value%s%s", sh, "", "");
  }
  if (optopt != 0 && optopt < OPT_CODE0) {
    char sh[2] = {(char)optopt, '\0'};
    return bad(p, "unknown option '-%s' (see --help)%s%s", sh, "", "");
  }
  const char *eq = strchr(arg, '=');
  int len = eq ? (int)(eq - arg) : (int)strlen(arg);
  char name[128];
  snprintf(name, sizeof name, "%.*s", len, arg);
  if (p->unknown != NULL && p->unknown(name)) return DOCK_EXIT_BAD_INPUT;
  return bad(p, "unknown option '%s' (see --help)%s%s", name, "", "");
}

static int parse_loop(parse_state *s, int argc, char **copy)
{
  int c, st = DOCK_OPT_GO;
  opterr = 0;
  optind = 0; /* glibc: a full reset, so that a parse can run again (composed executors, tests) */
  while (st == DOCK_OPT_GO && (c = getopt_long(argc, copy, s->m.shorts, s->m.lo, NULL)) != -1) {
    if (c == 1)
      st = operand(s, optarg);
    else if (c >= OPT_CODE0)
      st = take(s, c - OPT_CODE0, optarg);
    else if (c != '?' && c != ':' && index_of_short(&s->m, c) >= 0)
      st = take(s, index_of_short(&s->m, c), optarg);
    else
      st = refused(s, c, copy[optind - 1]);
  }
  for (int i = optind; st == DOCK_OPT_GO && i < argc; i++) st = operand(s, copy[i]); /* after "--" */
  return st;
}

int dock_opt_parse(const dock_opt_program *prog, const dock_opt_table *tables, int n, int argc, char **argv, dock_opt_result *res)
{
  parse_state s = {.prog = prog, .tables = tables, .n_tables = n, .res = res};
  if (res) memset(res, 0, sizeof *res);
  char **copy = calloc((size_t)argc + 1, sizeof *copy); /* getopt_long may permute what it parses */
  s.seen = calloc((size_t)argc + 1, sizeof *s.seen);
  int st = DOCK_EXIT_FAILURE;
  if (copy && s.seen && merge(tables, n, &s.m) == 0) {
    memcpy(copy, argv, sizeof *copy * (size_t)argc);
    st = parse_loop(&s, argc, copy);
  } else {
    fprintf(stderr, "%s: out of memory\n", prog->name);
  }
  merged_free(&s.m);
  free(copy);
  free(s.seen);
  return st;
}

int dock_opt_was_given(const dock_opt_result *res, const char *name)
{
  for (int i = 0; res && i < res->n_given; i++)
    if (strcmp(res->given[i].opt->name, name) == 0) return 1;
  return 0;
}

/* The help column: option names left, text from column 28, as GNU programs (help2man reads it). */
#define HELP_COL 28

static void help_line(const dock_opt *o, FILE *out)
{
  char left[128];
  char sh[8] = "    ";
  if (o->short_name) snprintf(sh, sizeof sh, "-%c, ", o->short_name);
  int n = snprintf(left, sizeof left, "  %s--%s%s%s", sh, o->name, o->arg ? " " : "", o->arg ? o->arg : "");
  if (n + 2 > HELP_COL)
    fprintf(out, "%s\n%*s", left, HELP_COL, "");
  else
    fprintf(out, "%-*s", HELP_COL, left);
  for (const char *h = o->help ? o->help : ""; *h; h++) {
    fputc(*h, out);
    if (*h == '\n') fprintf(out, "%*s", HELP_COL, "");
  }
  fputc('\n', out);
}

void dock_opt_help(const dock_opt_program *prog, const dock_opt_table *tables, int n, FILE *out)
{
  fprintf(out, "Usage: %s %s\n", prog->name, prog->synopsis ? prog->synopsis : "[OPTION]...");
  if (prog->intro) fputs(prog->intro, out);
  if (prog->intro_fn) prog->intro_fn(out);
  fprintf(out, "\nOptions:\n");
  for (int t = 0; t < n; t++)
    for (const dock_opt *o = tables[t].opts; o->name; o++) help_line(o, out);
  if (prog->epilog) fprintf(out, "\n%s", prog->epilog);
}
