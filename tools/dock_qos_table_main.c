/* dock-qos-table: print the QoS table as Markdown (docs/dds-topics.md is checked against it). */
#include <stdio.h>
#include <string.h>

#include "dock_cli.h"
#include "dock_qos.h"
#include "dock_version.h"

static int run(int argc, char **argv)
{
  if (argc > 1 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
    printf("usage: dock-qos-table [--version]\nPrint the QoS of every docking topic as Markdown.\n");
    return 0;
  }
  if (argc == 2 && strcmp(argv[1], "--version") == 0) {
    dock_version_print("dock-qos-table");
    return 0;
  }
  if (argc > 1) {
    fprintf(stderr, "dock-qos-table: unexpected argument '%s'\n", argv[1]);
    return 2;
  }
  dock_qos_write_markdown(stdout);
  return ferror(stdout) ? 1 : 0;
}

/* getopt_long first (common/dock_cli.h): --opt=value is --opt value */
int main(int argc, char **argv)
{
  static const struct option own[] = {
      {"help", no_argument, NULL, 0}, {"version", no_argument, NULL, 0}, {NULL, 0, NULL, 0}};
  const struct option *const tables[] = {own, NULL};
  return dock_cli_main("dock-qos-table", argc, argv, tables, run);
}
