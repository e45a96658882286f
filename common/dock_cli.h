/**
 * @file dock_cli.h
 * @brief The scenario flags every program shares: `--scenario FILE`, `--set NAME=VALUE`.
 *
 * The file is read first, then every --set in command-line order, then the result is
 * finalized: so an override always wins whatever its position.
 */
#ifndef DOCK_CLI_H
#define DOCK_CLI_H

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
  const char *file;                    /**< --scenario FILE (NULL: the defaults, case F) */
  int n_sets;                          /**< [-] how many --set */
  const char *sets[DOCK_CLI_MAX_SETS]; /**< --set NAME=VALUE, in command-line order */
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

#ifdef __cplusplus
}
#endif
#endif
