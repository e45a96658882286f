/**
 * @file study.h
 * @brief One study of dock-explore: its options, a pure `run` and a `write` (issue 15, item 6).
 *
 * dock-explore STUDY looks STUDY up in the table (study_table.c) and drives it:
 *   defaults -> parse (each of its options) -> check   (before MPI exists: bad input ends early)
 *   run      (every rank: the computation; no files, no printing, no clock)
 *   write    (rank 0: the CSV, STUDY.json, the figure and the lines on stdout)
 *   release
 * A study keeps its options and its results in one state struct of @c size bytes, which the
 * driver allocates zeroed. Adding a study is one new file in explore/studies/ (the build takes
 * every file there) with its `dock_study`, and one row in the table.
 */
#ifndef STUDY_H
#define STUDY_H

#include <getopt.h>
#include <stdbool.h>
#include <stddef.h>

#include "dock_cli.h"
#include "dock_explore.h"
#include "dock_params.h"
#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** What a study's run gets from the driver. */
typedef struct study_run_env {
  const dock_params *scenario; /**< the base scenario, finalized */
  dock_parallel par;           /**< threads, this rank's share, the exchange, the stop flag, progress */
  /** A phase begins (label) or ends (NULL): the driver's progress line. May be NULL. */
  void (*phase)(void *user, const char *label);
  void *phase_user;
  /** The scenario flags as given (--scenario FILE, every --set in order), for a study that reads
   *  scenarios of its own and applies the same --set overrides to each (compare). */
  const dock_cli_scenario *flags;
} study_run_env;

/** What a study's write gets from the driver (rank 0 only). */
typedef struct study_out {
  const char *prog;            /**< program name, for the lines on stderr */
  const char *dir;             /**< --out: the study's folder (it exists) */
  const dock_params *scenario; /**< as in study_run_env */
  int argc;                    /**< the command line, for STUDY.json's provenance */
  char *const *argv;
  double wall_s; /**< [s] wall time of run */
} study_out;

typedef struct dock_study {
  const char *name;
  const char *usage;            /**< its lines of --help */
  const struct option *options; /**< its own options, each "--name VALUE"; ends with a zero entry */
  size_t size;                  /**< bytes of its state */
  void (*defaults)(void *st);
  /** One of its options (@p opt without the leading "--"). DOCK_ERR_BAD_PARAM: one line in @p err. */
  int (*parse)(void *st, const char *opt, const char *value, dock_error *err);
  /** What the options must agree on, once they are all read (may be NULL). */
  int (*check)(void *st, dock_error *err);
  /** The computation. DOCK_OK; DOCK_STOPPED with the finished part valid; or a failure. */
  int (*run)(void *st, const study_run_env *env, dock_error *err);
  /** Files and report of a run that returned DOCK_OK or DOCK_STOPPED (@p stopped). */
  int (*write)(const void *st, const study_out *out, bool stopped, dock_error *err);
  /** Free what run allocated (may be NULL). */
  void (*release)(void *st);
  /** The files it writes into --out, NULL-terminated: a folder that holds any of them is refused
   *  before anything runs (exit 2: a study's output is never overwritten, as dock-sim's run folders
   *  are not). NULL: the files are replaced, each whole (the studies before this rule). */
  const char *const *outputs;
} dock_study;

/** The studies, NULL-terminated (study_table.c). */
extern const dock_study *const dock_studies[];
/** The study called @p name, or NULL. */
const dock_study *dock_study_find(const char *name);

#ifdef __cplusplus
}
#endif
#endif
