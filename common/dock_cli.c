#include "dock_cli.h"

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

const char *dock_cli_scenario_usage(void)
{
  return "  --scenario FILE     INI scenario (sections chaser, target, contact, impedance, approach, run)\n"
         "  --set NAME=VALUE    override one parameter (applied after the file, in order)\n"
         "  --help-params       list every parameter with unit, default and valid range\n";
}
