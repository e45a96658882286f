/* The option library: every error path (one line, exit 2), every way of writing a value, and the
 * help text help2man reads. Each parse runs with stdout and stderr captured. */
#include <CUnit/Basic.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "dock_cli.h"
#include "dock_opt.h"
#include "test_util.h" /* tests/core: run_suite */

typedef struct t_opts {
  bool flag;
  const char *name;
  int count;      /* [-] */
  double seconds; /* [s] */
  int mode;       /* index in modes */
  const char *file;
  unsigned id; /* uint32 */
} t_opts;

static const char *const modes[] = {"lockstep", "realtime", NULL};

static const dock_opt t_table[] = {
    {.name = "flag", .kind = DOCK_OPT_FLAG, .offset = offsetof(t_opts, flag), .help = "a flag"},
    {.name = "name", .kind = DOCK_OPT_STRING, .arg = "TEXT", .offset = offsetof(t_opts, name), .help = "a text"},
    {.name = "count",
     .kind = DOCK_OPT_INT,
     .arg = "N",
     .offset = offsetof(t_opts, count),
     .min = 1,
     .max = 10,
     .help = "a count\nits second line"},
    {.name = "seconds",
     .kind = DOCK_OPT_REAL,
     .arg = "S",
     .offset = offsetof(t_opts, seconds),
     .min = 0,
     .max = 600,
     .flags = DOCK_OPT_MIN_OPEN,
     .what = "seconds",
     .help = "a duration"},
    {.name = "time",
     .kind = DOCK_OPT_ENUM,
     .arg = "MODE",
     .offset = offsetof(t_opts, mode),
     .words = modes,
     .help = "lockstep or realtime"},
    {.name = "file", .kind = DOCK_OPT_FILE, .arg = "FILE", .offset = offsetof(t_opts, file), .help = "a file"},
    {.name = "docking-identifier-long",
     .kind = DOCK_OPT_UINT32,
     .arg = "NUMBER",
     .offset = offsetof(t_opts, id),
     .min = 0,
     .max = 4294967295.0,
     .help = "a long name"},
    {0}};

static t_opts o;
static dock_cli_scenario sc;
static dock_opt_result res;
static char out[8192], err[8192];
static const dock_opt_program prog = {
    .name = "prog", .synopsis = "[flags] ARG...", .intro = "Does things.\n", .epilog = "Exit status: 0 or 2.\n", .max_args = -1};
static const dock_opt_program no_args = {.name = "prog", .max_args = 0};

static void slurp(FILE *f, char *buf, size_t len)
{
  fflush(f);
  rewind(f);
  size_t n = fread(buf, 1, len - 1, f);
  buf[n] = '\0';
  fclose(f);
}

/* Parse the NULL-terminated arguments after argv[0] with the test tables, outputs captured. */
static int parse_with(const dock_opt_program *p, const char *first, ...)
{
  char *argv[32] = {"prog"};
  int argc = 1;
  va_list ap;
  va_start(ap, first);
  for (const char *a = first; a != NULL && argc < 31; a = va_arg(ap, const char *)) argv[argc++] = (char *)a;
  va_end(ap);
  memset(&o, 0, sizeof o);
  memset(&sc, 0, sizeof sc);
  const dock_opt_table tables[] = {{dock_opt_standard, NULL}, {dock_cli_scenario_opts, &sc}, {t_table, &o}};
  FILE *fo = tmpfile(), *fe = tmpfile();
  CU_ASSERT_FATAL(fo != NULL && fe != NULL);
  fflush(stdout), fflush(stderr);
  int so = dup(1), se = dup(2);
  dup2(fileno(fo), 1), dup2(fileno(fe), 2);
  int st = dock_opt_parse(p, tables, 3, argc, argv, &res);
  fflush(stdout), fflush(stderr);
  dup2(so, 1), dup2(se, 2);
  close(so), close(se);
  slurp(fo, out, sizeof out);
  slurp(fe, err, sizeof err);
  return st;
}

#define PARSE(...) parse_with(&prog, __VA_ARGS__, (const char *)NULL)

static void expect_bad(int st, const char *line)
{
  CU_ASSERT_EQUAL(st, DOCK_EXIT_BAD_INPUT);
  if (strcmp(err, line) != 0) fprintf(stderr, "\n  expected '%s'\n  got      '%s'\n", line, err);
  CU_ASSERT_STRING_EQUAL(err, line);
  CU_ASSERT_STRING_EQUAL(out, "");
}

static void test_values_stored(void)
{
  int st = PARSE("--flag", "--name", "x y", "--count", "10", "--seconds", "600", "--time", "realtime", "--file", "/dev/null",
                 "--docking-identifier-long", "4294967295");
  CU_ASSERT_EQUAL(st, DOCK_OPT_GO);
  CU_ASSERT_STRING_EQUAL(err, "");
  CU_ASSERT(o.flag);
  CU_ASSERT_STRING_EQUAL(o.name, "x y");
  CU_ASSERT_EQUAL(o.count, 10);
  CU_ASSERT_EQUAL(o.seconds, 600.0);
  CU_ASSERT_EQUAL(o.mode, 1);
  CU_ASSERT_STRING_EQUAL(o.file, "/dev/null");
  CU_ASSERT_EQUAL(o.id, 4294967295u);
  CU_ASSERT_EQUAL(res.n_given, 7); /* the flag is recorded too */
}

static void test_equals_same_as_space(void)
{
  CU_ASSERT_EQUAL(PARSE("--count=7", "--name=a=b"), DOCK_OPT_GO);
  CU_ASSERT_EQUAL(o.count, 7);
  CU_ASSERT_STRING_EQUAL(o.name, "a=b");
  CU_ASSERT_EQUAL(PARSE("--cou", "3"), DOCK_OPT_GO); /* an unambiguous abbreviation */
  CU_ASSERT_EQUAL(o.count, 3);
  int st = PARSE("--count=0");
  expect_bad(st, "prog: --count '0': expected an integer in [1, 10]\n");
}

static void test_unknown_flag(void)
{
  expect_bad(PARSE("--bogus"), "prog: unknown option '--bogus' (see --help)\n");
  expect_bad(PARSE("--bogus=1"), "prog: unknown option '--bogus' (see --help)\n");
  expect_bad(PARSE("-x"), "prog: unknown option '-x' (see --help)\n");
  expect_bad(PARSE("--s", "a"), "prog: unknown option '--s' (see --help)\n"); /* ambiguous: --scenario, --set, --seconds */
}

static void test_missing_argument(void)
{
  expect_bad(PARSE("--count"), "prog: --count: missing its value\n");
  expect_bad(PARSE("--flag", "--set"), "prog: --set: missing its value\n");
}

static void test_out_of_range(void)
{
  expect_bad(PARSE("--count", "11"), "prog: --count '11': expected an integer in [1, 10]\n");
  expect_bad(PARSE("--count", "1.5"), "prog: --count '1.5': expected an integer in [1, 10]\n");
  expect_bad(PARSE("--count", ""), "prog: --count '': expected an integer in [1, 10]\n");
  expect_bad(PARSE("--seconds", "0"), "prog: --seconds '0': expected seconds in (0, 600]\n");
  expect_bad(PARSE("--seconds", "600.5"), "prog: --seconds '600.5': expected seconds in (0, 600]\n");
  expect_bad(PARSE("--seconds", "nan"), "prog: --seconds 'nan': expected seconds in (0, 600]\n");
  expect_bad(PARSE("--docking-identifier-long", "-1"),
             "prog: --docking-identifier-long '-1': expected an integer in [0, 4294967295]\n");
  expect_bad(PARSE("--docking-identifier-long", "4294967296"),
             "prog: --docking-identifier-long '4294967296': expected an integer in [0, 4294967295]\n");
  CU_ASSERT_EQUAL(PARSE("--seconds", "1e-9"), DOCK_OPT_GO);
}

static void test_bad_enum_word(void)
{
  expect_bad(PARSE("--time", "fast"), "prog: --time 'fast': expected lockstep or realtime\n");
  expect_bad(PARSE("--time", "Lockstep"), "prog: --time 'Lockstep': expected lockstep or realtime\n");
}

static void test_file_checked(void)
{
  int st = PARSE("--file", "/nonexistent/x.ini");
  expect_bad(st, "prog: --file '/nonexistent/x.ini': cannot read it (No such file or directory)\n");
  expect_bad(PARSE("--file", "/"), "prog: --file '/': is a folder, not a file\n");
}

static void test_repeated_flag(void)
{
  expect_bad(PARSE("--count", "1", "--count=2"), "prog: --count given twice ('1' and '2')\n");
  expect_bad(PARSE("--flag", "--flag"), "prog: --flag given twice\n");
  expect_bad(PARSE("--scenario", "a.ini", "--scenario", "b.ini"), "prog: --scenario given twice ('a.ini' and 'b.ini')\n");
  /* --set is repeatable, kept in order */
  CU_ASSERT_EQUAL(PARSE("--set", "m1=1", "--set=m2=2"), DOCK_OPT_GO);
  CU_ASSERT_EQUAL(sc.n_sets, 2);
  CU_ASSERT_STRING_EQUAL(sc.sets[0], "m1=1");
  CU_ASSERT_STRING_EQUAL(sc.sets[1], "m2=2");
}

static void test_operands(void)
{
  CU_ASSERT_EQUAL(PARSE("a", "--flag", "b", "--", "--count"), DOCK_OPT_GO);
  CU_ASSERT_EQUAL(res.n_args, 3);
  CU_ASSERT_STRING_EQUAL(res.args[0], "a");
  CU_ASSERT_STRING_EQUAL(res.args[1], "b");
  CU_ASSERT_STRING_EQUAL(res.args[2], "--count");
  CU_ASSERT(o.flag);
  expect_bad(parse_with(&no_args, "extra", (const char *)NULL), "prog: unexpected argument 'extra' (see --help)\n");
}

static void test_help_output(void)
{
  CU_ASSERT_EQUAL(PARSE("--help"), DOCK_EXIT_OK);
  CU_ASSERT_STRING_EQUAL(err, "");
  CU_ASSERT(strncmp(out, "Usage: prog [flags] ARG...\nDoes things.\n\nOptions:\n", 48) == 0);
  CU_ASSERT(strstr(out, "\n  -h, --help                print this help and exit\n") != NULL);
  CU_ASSERT(strstr(out, "\n      --version             print the version") != NULL);
  CU_ASSERT(strstr(out, "\n      --count N             a count\n                            its second line\n") != NULL);
  CU_ASSERT(strstr(out, "\n      --scenario FILE       INI scenario") != NULL);
  /* a name too long for the column: the text on the next line */
  CU_ASSERT(strstr(out, "\n      --docking-identifier-long NUMBER\n                            a long name\n") != NULL);
  CU_ASSERT(strstr(out, "\nExit status: 0 or 2.\n") != NULL);
  CU_ASSERT_EQUAL(PARSE("-h"), DOCK_EXIT_OK);
  CU_ASSERT(strncmp(out, "Usage: prog", 11) == 0);
  /* the first action wins; a bad flag before it is reported */
  CU_ASSERT_EQUAL(PARSE("--help", "--bogus"), DOCK_EXIT_OK);
  expect_bad(PARSE("--bogus", "--help"), "prog: unknown option '--bogus' (see --help)\n");
  CU_ASSERT_EQUAL(PARSE("--help-params"), DOCK_EXIT_OK);
  CU_ASSERT(strstr(out, "| name |") != NULL);
}

static void test_scenario_load(void)
{
  CU_ASSERT_EQUAL(PARSE("--set", "m1=1000", "--set", "m1=2000"), DOCK_OPT_GO);
  CU_ASSERT(dock_cli_scenario_given(&sc));
  dock_params p;
  dock_error e = {{0}};
  CU_ASSERT_EQUAL(dock_cli_scenario_load(&sc, &p, &e), DOCK_OK);
  CU_ASSERT_EQUAL(p.m1, 2000.0); /* the last --set wins */
  CU_ASSERT_EQUAL(PARSE("--set", "m1=-5"), DOCK_OPT_GO);
  CU_ASSERT_EQUAL(dock_cli_scenario_load(&sc, &p, &e), DOCK_ERR_BAD_PARAM);
  CU_ASSERT(strstr(e.msg, "m1") != NULL);
}

int main(void)
{
#define T(f) \
  {          \
#f, f    \
  }
  static const test_entry tests[] = {T(test_values_stored),    T(test_equals_same_as_space), T(test_unknown_flag),
                                     T(test_missing_argument), T(test_out_of_range),         T(test_bad_enum_word),
                                     T(test_file_checked),     T(test_repeated_flag),        T(test_operands),
                                     T(test_help_output),      T(test_scenario_load),        {NULL, NULL}};
#undef T
  return run_suite("dock_opt", tests);
}
