/*
 * libFuzzer target for the scenario parser, on the path a node takes with a received
 * ScenarioParams.ini (dock_scenario_from_text: the project's one parser, dock_params_load_file,
 * through a pipe, then dock_params_finalize), and for one `--set NAME=VALUE` (the first line).
 * Properties (abort on violation):
 *   - no crash, no sanitizer report, no leak;
 *   - every refusal carries a message;
 *   - a scenario that is accepted has only finite, in-range values, and its canonical text
 *     (dock_scenario_to_text) reads back to the same bits (what dock-gnc relies on).
 * `TARGET --write-seed FILE` writes scenarios/case_F-like text and exits.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dock_exit.h"
#include "dock_params.h"
#include "dock_scenario_text.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void die(const char *what, const char *msg)
{
  fprintf(stderr, "fuzz_scenario: %s: %s\n", what, msg);
  abort();
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
  for (int i = 1; i + 1 < *argc; i++) {
    if (strcmp((*argv)[i], "--write-seed") == 0) {
      static char text[8192];
      dock_params p;
      dock_error err;
      dock_params_defaults(&p);
      const char *sets[] = {"approach=guided", "F_c_max=100", "contact=hc", "t_imp=0.05", "U=0.7"};
      for (size_t k = 0; k < sizeof sets / sizeof sets[0]; k++) (void)dock_params_set_assignment(&p, sets[k], &err);
      if (dock_params_finalize(&p, &err) != DOCK_OK || dock_scenario_to_text(&p, text, sizeof text, &err) != DOCK_OK)
        die("seed", err.msg);
      FILE *f = fopen((*argv)[i + 1], "w");
      if (f == NULL) die("seed", (*argv)[i + 1]);
      fputs("# a scenario\n", f);
      fputs(text, f);
      fclose(f);
      exit(DOCK_EXIT_OK);
    }
  }
  return 0;
}

static void check_accepted(const dock_params *p)
{
  for (int i = 0; i < DOCK_DP_COUNT; i++) {
    const dock_param_info *in = dock_param_info_of((dock_param_id)i);
    double v = dock_params_get(p, (dock_param_id)i);
    if (in->kind == DOCK_PARAM_ENUM) continue;
    if (!p->given[i]) continue; /* defaults: F_c_max is +inf unless given */
    if (!isfinite(v) || v < in->min || v > in->max) die("accepted a value out of its range", in->name);
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  if (size > 60000) return 0;
  char *text = malloc(size + 1);
  memcpy(text, data, size);
  text[size] = '\0';
  dock_params p;
  dock_error err = {{0}};
  int rc = dock_scenario_from_text(text, "fuzz", &p, &err);
  if (rc != DOCK_OK && err.msg[0] == '\0') die("refusal", "no message");
  if (rc == DOCK_OK) {
    check_accepted(&p);
    static char canon[8192];
    dock_params back;
    if (dock_scenario_to_text(&p, canon, sizeof canon, &err) != DOCK_OK) die("to_text", err.msg);
    if (dock_scenario_from_text(canon, "canonical", &back, &err) != DOCK_OK) die("canonical text refused", err.msg);
    if (!dock_scenario_same_values(&p, &back)) die("round trip", "the canonical text does not read back bit-exact");
  }
  /* the first line as a --set NAME=VALUE */
  char *nl = strchr(text, '\n');
  if (nl) *nl = '\0';
  dock_params_defaults(&p);
  memset(&err, 0, sizeof err);
  rc = dock_params_set_assignment(&p, text, &err);
  if (rc != DOCK_OK && err.msg[0] == '\0') die("--set refusal", "no message");
  if (rc == DOCK_OK && dock_params_finalize(&p, &err) == DOCK_OK) check_accepted(&p);
  free(text);
  return 0;
}
