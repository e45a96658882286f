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
#include "dock_params.h"

#ifdef __cplusplus
extern "C" {
#endif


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

/** Text for `--help` listing the scenario flags. */
const char *dock_cli_scenario_usage(void);

#ifdef __cplusplus
}
#endif
#endif
