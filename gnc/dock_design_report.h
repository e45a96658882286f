/* dock-design's report of a plan: the table, or one JSON object (dock_design_main.c decides). */
#ifndef DOCK_DESIGN_REPORT_H
#define DOCK_DESIGN_REPORT_H

#include <stdbool.h>

#include "dock_design.h"
#include "dock_explore.h"
#include "dock_latch_monitor.h"
#include "dock_limits.h"
#include "dock_refine.h"

#define PROG "dock-design"

/* The simulation-verified plan (--refine / --robust), filled when asked for. */
typedef struct refine_report {
  bool asked, robust;
  dock_refine_opts o;
  dock_dispersion disp[DOCK_MAX_DISPERSIONS];
  dock_refine_result r;
} refine_report;

/* The planned velocity checked by simulation: one run at U_planned for the user's limits and, when
 * a search was asked for, the search's own judge there (the 3rd requirement). */
typedef struct plan_check {
  bool simulated;             /* the run at U_planned was made */
  char why_not[320];          /* why it was not (the simulator refused the scenario) */
  dock_latch_verdict verdict; /* of that run */
  int contacts;
  dock_limit lim[DOCK_N_LIMITS];
  bool req3_ok;          /* --refine: that run latches at impact 1; --robust: P there >= P wanted */
  double P_at_U_planned; /* --robust: the first-impact latch fraction at U_planned (NaN otherwise) */
  bool feasible;         /* every requirement and every limit */
} plan_check;

/* The table on stdout. */
void design_print_table(const dock_params *prm, const dock_design *d, const refine_report *rr, const plan_check *pc);
/* One JSON object on stdout. @return 0, or -1 (out of memory, said on stderr). */
int design_print_json(const dock_params *prm, const dock_design *d, const refine_report *rr, const plan_check *pc);

#endif
