/**
 * @file study_output.h
 * @brief What the studies' `write` share: CSV numbers, whole files, STUDY.json's common part, the
 *        verdict names and colours, and the figure through the one gnuplot runner.
 */
#ifndef STUDY_OUTPUT_H
#define STUDY_OUTPUT_H

#include <stdbool.h>

#include "dock_explore.h"
#include "explore_util.h"
#include "study.h"

struct cJSON;

/** A run the core libraries refused mid-way (a plant or monitor error): kept as a row, not fatal. */
#define STUDY_VERDICT_RUN_ERROR 6
/** Verdict codes 1..STUDY_N_VERDICTS: dock_latch_verdict's five, then RUN_ERROR. */
#define STUDY_N_VERDICTS 6

/** Name of verdict code @p v (dock_latch_verdict_name, or "RUN_ERROR"). */
const char *study_verdict_name(int v);
/** Colour of verdict code @p v in every figure ("#rrggbb"; 0 is white). */
const char *study_verdict_colour(int v);

/** gnuplot's first lines in every study figure: the terminal (as `term`, without enhanced text:
 *  labels print as written), CSV input, a grid. Every axis label ends with its unit in brackets. */
extern const char STUDY_PLOT_SETUP[];

/** Append ",v" (%.17g: reads back the same double), or "," for NaN (an empty CSV cell). */
void study_csv_num(sbuf *b, double v);
/** How many of @p done[0..n) are set. */
long study_count_done(const unsigned char *done, long n);

/** DIR/FILE from @p b, whole or not at all. */
int study_write_text(const char *dir, const char *file, const sbuf *b, dock_error *err);
/** DIR/STUDY.json from @p root, its numbers exact (dock_json_exact_numbers). */
int study_write_json(const char *dir, const char *study, struct cJSON *root, dock_error *err);
/** DIR/NAME.png from the gnuplot @p script (drawn to NAME.png.tmp): dock_gnuplot_render. */
int study_plot(const char *dir, const char *name, const sbuf *script, dock_error *err);

/** STUDY.json's common part: the study, interrupted, items done, provenance and the scenario. */
struct cJSON *study_json_base(const study_out *o, const char *study, const dock_params *prm, bool interrupted, long done,
                              long total);
/** "dispersions": [each of @p d as dock_dispersion_format writes it], in order. */
void study_json_dispersions(struct cJSON *o, const dock_dispersion *d, int n);
/** {"name", "lo", "hi", "n"} of @p r under @p key. */
void study_json_range(struct cJSON *o, const char *key, const dock_range *r);

/** --OPT LO:HI:N for a study axis named @p bare (values must be positive), into @p r. */
int study_parse_axis(const char *opt, const char *value, const char *bare, dock_range *r, dock_error *err);

#endif
