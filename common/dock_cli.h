/**
 * @file dock_cli.h
 * @brief The scenario flags every program shares: `--scenario FILE`, `--set NAME=VALUE`.
 *
 * The file is read first, then every --set in command-line order, then the result is
 * finalized: so an override always wins whatever its position.
 */
#ifndef DOCK_CLI_H
#define DOCK_CLI_H

#include <getopt.h>

#include "dock_exit.h"
#include "dock_opt.h"
#include "dock_params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- The scenario flags as a dock_opt table (common/dock_opt.h): what every program uses. */

#define DOCK_CLI_MAX_SETS 128

/** What the scenario flags gave, filled by dock_opt_parse() with dock_cli_scenario_opts. */
typedef struct dock_cli_scenario {
  const char *file;                     /**< --scenario FILE (NULL: the defaults, case F) */
  int n_sets;                           /**< [-] how many --set */
  const char *sets[DOCK_CLI_MAX_SETS];  /**< --set NAME=VALUE, in command-line order */
} dock_cli_scenario;

/** --scenario FILE, --set NAME=VALUE (repeatable), --help-params; base: a dock_cli_scenario. */
extern const dock_opt dock_cli_scenario_opts[];

/** Did the command line give a scenario (a --scenario or a --set)? */
int dock_cli_scenario_given(const dock_cli_scenario *s);

/**
 * The scenario @p s names: defaults (case F), the file, every --set in order, then
 * dock_params_finalize(): so an override always wins whatever its position.
 * @return DOCK_OK or a negative status with @p err set.
 */
int dock_cli_scenario_load(const dock_cli_scenario *s, dock_params *p, dock_error *err);

/* ---- The argv scanners below are the getopt front end the dds/ side still uses (dock_node.c):
 * they go once it declares its flags in dock_opt tables (docs/framework.md, "Options"). */

/**
 * How many argv slots the scenario flag at argv[i] takes (2), or 0 if argv[i] is not one.
 * Programs call this in their own option loop to skip scenario flags.
 */
int dock_cli_scenario_flag_width(int argc, char **argv, int i);

/**
 * Build the scenario from argv: defaults (case F), the --scenario file, the --set overrides,
 * then dock_params_finalize().
 * @return DOCK_OK or a negative status with @p err set.
 */
int dock_cli_load_scenario(int argc, char **argv, dock_params *p, dock_error *err);

/** The options of dock_cli_scenario_usage() and --help, --version, for dock_cli_getopt(). */
extern const struct option dock_cli_scenario_options[];

/**
 * argv through getopt_long(3), spelled out for the program's own loop: every option the tables
 * name as "--name" or "--name" "value", whatever way it was written (`--opt=value`, `--opt value`,
 * an unambiguous abbreviation), in order, the other arguments in place. What getopt_long refuses
 * (an unknown option, a value missing) is kept as written (an unknown --name=value split at '='),
 * so that the program's loop prints its own message and exits 2 as before.
 * Not thread-safe (getopt_long's state is global): threads serialize their calls.
 * @param tables NULL-terminated list of option tables, each ending with a zero entry (only
 *        name and has_arg are read).
 * @param spelled the new argv (NULL-terminated), freed with dock_cli_getopt_free().
 * @return its argc, or -1 out of memory.
 */
int dock_cli_getopt(int argc, char **argv, const struct option *const *tables, char ***spelled);
void dock_cli_getopt_free(char **spelled);

/** A program's main through getopt_long: @p run on the spelled-out argv (dock_cli_getopt), which
 *  lives until it returns. @return @p run's status (1 out of memory). */
int dock_cli_main(const char *prog, int argc, char **argv, const struct option *const *tables, int (*run)(int, char **));

/** Text for `--help` listing the scenario flags. */
const char *dock_cli_scenario_usage(void);

#ifdef __cplusplus
}
#endif
#endif
