/**
 * @file dock_opt.h
 * @brief One declarative option table per program, parsed by getopt_long(3).
 *
 * A program declares its flags once, in const tables (name, value, help, validation, where the
 * value goes), and hands them to dock_opt_parse() with the structs they fill: the common tables
 * (dock_opt_standard, the scenario flags of dock_cli.h, the node flags) and its own, one after
 * the other, so that every flag is defined in one place. The same tables print --help in the form
 * help2man reads (a `Usage:` line, then "  -x, --name ARG   help" lines), so the man page can
 * never disagree with the parser. A bad flag is one line on stderr and exit 2 (DOCK_EXIT_BAD_INPUT).
 * Not thread-safe (getopt_long's state is global): threads serialize their calls.
 */
#ifndef DOCK_OPT_H
#define DOCK_OPT_H

#include <stddef.h>
#include <stdio.h>

#include "dock_exit.h"

#ifdef __cplusplus
extern "C" {
#endif

/** What an option takes, and therefore the type of the field at its offset. */
typedef enum dock_opt_kind {
  DOCK_OPT_FLAG,    /**< no value: the bool at the offset becomes true */
  DOCK_OPT_STRING,  /**< const char *: the value as given (it points into argv) */
  DOCK_OPT_FILE,    /**< const char *: a file this process can read, checked at parse time */
  DOCK_OPT_INT,     /**< int, an integer in [min, max] */
  DOCK_OPT_UINT32,  /**< uint32_t, an integer in [min, max] (no sign allowed) */
  DOCK_OPT_LLONG,   /**< long long, an integer in [min, max] */
  DOCK_OPT_REAL,    /**< double, a finite number in [min, max] ((min, max] with DOCK_OPT_MIN_OPEN) */
  DOCK_OPT_ENUM,    /**< int: the index of the value in the option's words */
  DOCK_OPT_CALL,    /**< the option's check() validates the value and stores it */
  DOCK_OPT_HELP,    /**< print the help of the tables, exit 0 */
  DOCK_OPT_VERSION, /**< print the version and the git revision (dock_version_print), exit 0 */
  DOCK_OPT_ACTION   /**< call the option's action(stdout) (e.g. --help-params), exit 0 */
} dock_opt_kind;

/** Flags of an option. */
enum {
  DOCK_OPT_REPEAT = 1u << 0,  /**< may be given more than once (else "given twice" is bad input) */
  DOCK_OPT_MIN_OPEN = 1u << 1 /**< REAL: min itself is refused (a positive number: min 0) */
};

/** One option of a table; a table ends with an entry whose name is NULL. */
typedef struct dock_opt {
  const char *name; /**< long name without "--" ("scenario") */
  char short_name;  /**< 'h' for -h, or 0 */
  dock_opt_kind kind;
  const char *arg;          /**< the value's name in --help ("FILE", "N"); NULL: takes no value */
  const char *help;         /**< the help text; '\n' starts a continuation line */
  size_t offset;            /**< where the value goes: offsetof(the table's struct, field) */
  double min, max;          /**< INT, UINT32, LLONG, REAL: the valid range (inclusive unless MIN_OPEN) */
  unsigned flags;           /**< DOCK_OPT_REPEAT, DOCK_OPT_MIN_OPEN */
  const char *what;         /**< the error line's name of the value ("seconds"); NULL: "an integer"/"a number" */
  const char *const *words; /**< ENUM: the accepted words, NULL-terminated */
  int (*check)(const char *value, void *dest, char *why, size_t len); /**< CALL: 0, or -1 with why */
  void (*action)(FILE *out);                                          /**< ACTION: print and exit 0 */
} dock_opt;

/** A table and the struct its offsets are in (NULL for a table of HELP, VERSION, ACTION only). */
typedef struct dock_opt_table {
  const dock_opt *opts;
  void *base;
} dock_opt_table;

/** What --help says besides the options. */
typedef struct dock_opt_program {
  const char *name;            /**< "dock-sim": the prefix of every error line */
  const char *synopsis;        /**< the Usage: line after the name ("[--out DIR] [flags]") */
  const char *intro;           /**< lines after the Usage: line, each ending with '\n' (may be NULL) */
  const char *epilog;          /**< lines after the options (exit statuses, ...; may be NULL) */
  int max_args;                /**< how many operands (not options) it takes: 0 none, -1 any number */
  void (*intro_fn)(FILE *out); /**< printed after intro, when a part of the text is computed (may be NULL) */
  /** An option no table has (@p name as given, "--runs", without its =value): print a line of the
   *  program's own on stderr and return nonzero (e.g. "an option of another study"), or return 0
   *  for the usual "unknown option" line. May be NULL. */
  int (*unknown)(const char *name);
} dock_opt_program;

#define DOCK_OPT_MAX_GIVEN 256

/** One option as given, in command-line order. */
typedef struct dock_opt_given {
  const dock_opt *opt;
  int table;         /**< the index of its table in the list given to dock_opt_parse */
  const char *value; /**< NULL for an option that takes none */
} dock_opt_given;

/** What a parse leaves beside the filled structs: the operands and the options given. */
typedef struct dock_opt_result {
  int n_args;
  char *args[DOCK_OPT_MAX_GIVEN]; /**< the operands, in order (they point into argv) */
  int n_given;
  dock_opt_given given[DOCK_OPT_MAX_GIVEN];
} dock_opt_result;

/** The value dock_opt_parse returns when the program goes on (no --help, no bad flag). */
#define DOCK_OPT_GO (-1)

/**
 * Parse argv with @p n tables (in the order --help lists them): `--name value`, `--name=value`,
 * an unambiguous abbreviation of a name, `-h`; operands in place; "--" ends the options.
 * @param res may be NULL when the program takes no operand and needs no record of the options.
 * @return DOCK_OPT_GO to go on; else the exit status: DOCK_EXIT_OK after --help, --version or
 *         an action (printed on stdout), DOCK_EXIT_BAD_INPUT after a bad flag (one line on stderr
 *         naming it: unknown, missing its value, out of range, not one of the words, given twice,
 *         an operand too many), DOCK_EXIT_FAILURE out of memory.
 */
int dock_opt_parse(const dock_opt_program *prog, const dock_opt_table *tables, int n, int argc, char **argv,
                   dock_opt_result *res);

/** The --help text of the tables on @p out. */
void dock_opt_help(const dock_opt_program *prog, const dock_opt_table *tables, int n, FILE *out);

/** Was option @p name given (a parse's record)? */
int dock_opt_was_given(const dock_opt_result *res, const char *name);

/** --help (-h) and --version: every program's first table (base NULL). */
extern const dock_opt dock_opt_standard[];

/** A table of no option (its end only): the place of a program's own table when it has none. */
extern const dock_opt dock_opt_none[];

#ifdef __cplusplus
}
#endif
#endif
