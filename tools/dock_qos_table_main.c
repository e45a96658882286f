/* dock-qos-table: print the QoS table as Markdown (docs/dds-topics.md is checked against it). */
#include <stdio.h>

#include "dock_opt.h"
#include "dock_qos.h"
#include "dock_version.h"

static const dock_opt_program prog = {
    .name = "dock-qos-table", .synopsis = "[--version]", .intro = "Print the QoS of every docking topic as Markdown.\n"};

int main(int argc, char **argv)
{
  const dock_opt_table tables[] = {{dock_opt_standard, NULL}};
  int st = dock_opt_parse(&prog, tables, 1, argc, argv, NULL);
  if (st != DOCK_OPT_GO) return st;
  dock_qos_write_markdown(stdout);
  return ferror(stdout) ? DOCK_EXIT_FAILURE : DOCK_EXIT_OK;
}
