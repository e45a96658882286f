#include "dock_cli.h"

#include <getopt.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int dock_cli_scenario_flag_width(int argc, char **argv, int i)
{
  if (strcmp(argv[i], "--scenario") == 0 || strcmp(argv[i], "--set") == 0) return (i + 1 < argc) ? 2 : 1;
  return 0;
}

int dock_cli_load_scenario(int argc, char **argv, dock_params *p, dock_error *err)
{
  const char *scenario = NULL;
  dock_params_defaults(p);
  for (int i = 1; i < argc; i++) {
    int w = dock_cli_scenario_flag_width(argc, argv, i);
    if (w == 0) continue;
    if (w == 1) return dock_fail(err, DOCK_ERR_BAD_PARAM, "%s: missing its value", argv[i]);
    if (strcmp(argv[i], "--scenario") == 0) {
      if (scenario != NULL)
        return dock_fail(err, DOCK_ERR_BAD_PARAM, "--scenario given twice ('%s' and '%s')", scenario, argv[i + 1]);
      scenario = argv[i + 1];
    }
    i++;
  }
  int rc;
  if (scenario != NULL && (rc = dock_params_load_file(p, scenario, err)) != DOCK_OK) return rc;
  for (int i = 1; i < argc; i++) {
    int w = dock_cli_scenario_flag_width(argc, argv, i);
    if (w == 0) continue;
    if (strcmp(argv[i], "--set") == 0 && (rc = dock_params_set_assignment(p, argv[i + 1], err)) != DOCK_OK)
      return rc;
    i++;
  }
  return dock_params_finalize(p, err);
}

static int add_set(const char *value, void *dest, char *why, size_t len)
{
  dock_cli_scenario *s = dest;
  if (s->n_sets >= DOCK_CLI_MAX_SETS) {
    snprintf(why, len, "more than %d --set", DOCK_CLI_MAX_SETS);
    return -1;
  }
  s->sets[s->n_sets++] = value;
  return 0;
}

const dock_opt dock_cli_scenario_opts[] = {
    {.name = "scenario", .kind = DOCK_OPT_STRING, .arg = "FILE", .offset = offsetof(dock_cli_scenario, file),
     .help = "INI scenario (sections chaser, target, contact, impedance, approach, run)"},
    {.name = "set", .kind = DOCK_OPT_CALL, .arg = "NAME=VALUE", .flags = DOCK_OPT_REPEAT, .check = add_set,
     .help = "override one parameter (applied after the file, in order)"},
    {.name = "help-params", .kind = DOCK_OPT_ACTION, .action = dock_params_write_markdown,
     .help = "list every parameter with unit, default and valid range"},
    {0}};

int dock_cli_scenario_given(const dock_cli_scenario *s) { return s->file != NULL || s->n_sets > 0; }

int dock_cli_scenario_load(const dock_cli_scenario *s, dock_params *p, dock_error *err)
{
  int rc;
  dock_params_defaults(p);
  if (s->file != NULL && (rc = dock_params_load_file(p, s->file, err)) != DOCK_OK) return rc;
  for (int i = 0; i < s->n_sets; i++)
    if ((rc = dock_params_set_assignment(p, s->sets[i], err)) != DOCK_OK) return rc;
  return dock_params_finalize(p, err);
}

const char *dock_cli_scenario_usage(void)
{
  return "  --scenario FILE     INI scenario (sections chaser, target, contact, impedance, approach, run)\n"
         "  --set NAME=VALUE    override one parameter (applied after the file, in order)\n"
         "  --help-params       list every parameter with unit, default and valid range\n";
}

const struct option dock_cli_scenario_options[] = {
    {"scenario", required_argument, NULL, 0}, {"set", required_argument, NULL, 0}, {"help-params", no_argument, NULL, 0},
    {"help", no_argument, NULL, 0},           {"version", no_argument, NULL, 0},   {NULL, 0, NULL, 0}};

/* getopt_long's code for option i of the merged table: distinct codes, because glibc takes an
 * abbreviation that fits several options of the same code for the first of them (--s: --scenario)
 * instead of refusing it as ambiguous */
#define OPT_CODE0 256

/* The tables one after the other, for getopt_long (caller frees). */
static struct option *merge_tables(const struct option *const *tables)
{
  int n = 0;
  for (int t = 0; tables[t]; t++)
    for (const struct option *o = tables[t]; o->name; o++) n++;
  struct option *all = calloc((size_t)n + 1, sizeof *all);
  for (int t = 0, i = 0; all && tables[t]; t++)
    for (const struct option *o = tables[t]; o->name; o++, i++)
      all[i] = (struct option){o->name, o->has_arg, NULL, OPT_CODE0 + i};
  return all;
}

/* One argument getopt_long did not take as an option: an unknown --name=value is split (the
 * program's own loop names --name); anything else is kept as written. */
static int keep_unknown(char **out, int k, const char *arg)
{
  const char *eq = strncmp(arg, "--", 2) == 0 ? strchr(arg, '=') : NULL;
  if (eq == NULL) {
    out[k++] = strdup(arg);
    return k;
  }
  out[k++] = strndup(arg, (size_t)(eq - arg));
  out[k++] = strdup(eq + 1);
  return k;
}

static char *long_name(const char *name)
{
  char *s = malloc(strlen(name) + 3);
  if (s) sprintf(s, "--%s", name);
  return s;
}

void dock_cli_getopt_free(char **spelled)
{
  for (int i = 0; spelled && spelled[i]; i++) free(spelled[i]);
  free(spelled);
}

int dock_cli_getopt(int argc, char **argv, const struct option *const *tables, char ***spelled)
{
  struct option *opts = merge_tables(tables);
  char **copy = calloc((size_t)argc + 1, sizeof *copy); /* getopt_long permutes what it parses */
  char **out = calloc(2 * (size_t)argc + 2, sizeof *out); /* at worst every argument split in two */
  if (opts == NULL || copy == NULL || out == NULL) {
    free(opts), free(copy), free(out);
    return -1;
  }
  memcpy(copy, argv, sizeof *copy * (size_t)argc);
  int k = 0, c;
  out[k++] = strdup(argv[0]);
  opterr = 0;
  optind = 0; /* glibc: a full reset, so that a parse can run again (composed executors) */
  /* "-": non-options come back in place (code 1), not moved to the end; ":": a missing value is ':' */
  while ((c = getopt_long(argc, copy, "-:h", opts, NULL)) != -1) {
    if (c == 1) {
      out[k++] = strdup(optarg);
    } else if (c == 'h') {
      out[k++] = strdup("-h");
    } else if (c >= OPT_CODE0) {
      const struct option *o = &opts[c - OPT_CODE0];
      out[k++] = long_name(o->name);
      if (o->has_arg == required_argument) out[k++] = strdup(optarg);
    } else if (c == '?' && optopt != 0) { /* an unknown short option, -x (of -xy: x, then y) */
      char s[3] = {'-', (char)optopt, '\0'};
      out[k++] = strdup(s);
    } else { /* ':' a valued option last, '?' an unknown long one: as written, for the program to name */
      k = keep_unknown(out, k, copy[optind - 1]);
    }
  }
  /* "--" ended the options (unless it was the last option's value): kept, the program decides */
  if (optind > 1 && strcmp(copy[optind - 1], "--") == 0 && strcmp(out[k - 1], "--") != 0)
    out[k++] = strdup("--");
  for (int i = optind; i < argc; i++) out[k++] = strdup(copy[i]);
  free(opts);
  free(copy);
  for (int i = 0; i < k; i++)
    if (out[i] == NULL) {
      dock_cli_getopt_free(out);
      return -1;
    }
  *spelled = out;
  return k;
}

int dock_cli_main(const char *prog, int argc, char **argv, const struct option *const *tables, int (*run)(int, char **))
{
  char **spelled = NULL;
  int n = dock_cli_getopt(argc, argv, tables, &spelled);
  if (n < 0) {
    fprintf(stderr, "%s: out of memory\n", prog);
    return DOCK_EXIT_FAILURE;
  }
  int status = run(n, spelled);
  dock_cli_getopt_free(spelled);
  return status;
}
