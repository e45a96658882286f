#include "dock_cli.h"

#include <stddef.h>
#include <stdio.h>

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

const dock_opt dock_cli_scenario_opts[] = {{.name = "scenario",
                                            .kind = DOCK_OPT_STRING,
                                            .arg = "FILE",
                                            .offset = offsetof(dock_cli_scenario, file),
                                            .help = "INI scenario (sections chaser, target, contact, impedance, approach, run)"},
                                           {.name = "set",
                                            .kind = DOCK_OPT_CALL,
                                            .arg = "NAME=VALUE",
                                            .flags = DOCK_OPT_REPEAT,
                                            .check = add_set,
                                            .help = "override one parameter (applied after the file, in order)"},
                                           {.name = "help-params",
                                            .kind = DOCK_OPT_ACTION,
                                            .action = dock_params_write_markdown,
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
