/**
 * @file dock_output.h
 * @brief The run's files: trajectory.csv, summary.json, and the gnuplot figures.
 *
 * Shared by dock-sim (in-process) and dock-recorder (over DDS), so that both write
 * byte-identical files from the same rows. Every file is written to NAME.tmp and renamed
 * into place when complete, so a reader never sees a half-written file.
 */
#ifndef DOCK_OUTPUT_H
#define DOCK_OUTPUT_H

#include <stdio.h>

#include "dock_limits.h"
#include "dock_run_result.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The CSV header line (without newline). Columns are only ever appended (readers use their numbers:
 *  tests/deploy/outage.sh); their units are in DOCK_TRAJECTORY_UNITS, trajectory.units.csv. */
#define DOCK_TRAJECTORY_HEADER "t,x1,v1,x2,v2,x3,v3,x4,v4,y3,vy3,F_ix,F_iy,F_c,mode,cmd_step,F_thr,F_c_applied"
/** [unit] of each column of DOCK_TRAJECTORY_HEADER, in its order (trajectory.units.csv's second line). */
#define DOCK_TRAJECTORY_UNITS "s,m,m/s,m,m/s,m,m/s,m,m/s,m,m/s,N,N,N,-,-,N,N"

typedef struct dock_trajectory_writer {
  FILE *fp;
  char path[1024];     /**< final path */
  char tmp_path[1040]; /**< path being written */
} dock_trajectory_writer;

/** Create DIR if needed (one level, as the writers do). */
int dock_make_dir(const char *dir, dock_error *err);
/** Create DIR if needed and open DIR/trajectory.csv.tmp; writes the header. */
int dock_trajectory_open(dock_trajectory_writer *w, const char *dir, dock_error *err);
/** One row, numbers as %.17g so they read back bit-exact. */
int dock_trajectory_write(dock_trajectory_writer *w, const dock_row *row, dock_error *err);
/** Flush, close and rename into place. */
int dock_trajectory_close(dock_trajectory_writer *w, dock_error *err);
/** Close and remove the temporary file (a failed run leaves no partial trajectory). */
void dock_trajectory_abort(dock_trajectory_writer *w);

/** What dock-sim keeps of a run (dock-explore --rerun too): its rows written to a trajectory (when
 *  @c traj is set) and its located events, for summary.json. */
typedef struct dock_run_collector {
  dock_trajectory_writer *traj; /**< NULL: rows are not written */
  dock_plant_event *events;     /**< grown as events come; dock_run_collector_free releases it */
  int n_events, cap_events;
  dock_error err; /**< why a row could not be written */
} dock_run_collector;
/** The sink of dock_run() that fills @p c. */
dock_run_sink dock_run_collector_sink(dock_run_collector *c);
void dock_run_collector_free(dock_run_collector *c);

/** Format one row as the CSV line (with newline) into @p buf. Returns the length. */
int dock_trajectory_format_row(const dock_row *row, char *buf, size_t len);

/**
 * Write DIR/summary.json: the latch summary, the run facts and the located events.
 * @p events may be NULL with @p n_events 0; @p extra (a cJSON object, may be NULL) is merged in.
 */
struct cJSON;
int dock_summary_write(const char *dir, const dock_params *prm, const dock_run_result *res, const dock_plant_event *events,
                       int n_events, const struct cJSON *extra, dock_error *err);

/** The user's limits as {"U_max": {quantity, unit, value, limit, verdict}, ...} (caller deletes it). */
struct cJSON *dock_limits_json(const dock_limit l[DOCK_N_LIMITS]);

/** Build the summary JSON object (caller deletes it). */
struct cJSON *dock_summary_json(const dock_params *prm, const dock_run_result *res, const dock_plant_event *events, int n_events);

/** Render the figures from DIR/trajectory.csv (and summary.json) with gnuplot into PNG files in DIR. */
int dock_plot_render(const char *dir, dock_error *err);

/** What a run folder holds (docs/recording.md, "Where runs go"). */
typedef enum dock_run_dir_state {
  DOCK_RUN_DIR_FREE,       /**< no run's files (or only a trajectory.csv.tmp no recorder claims: a killed dock-sim's) */
  DOCK_RUN_DIR_UNFINISHED, /**< a recorder's recording that did not end: recording.run, and trajectory.csv.tmp or a
                                recording.json whose run_end is not "complete"; only a recorder of that run resumes it */
  DOCK_RUN_DIR_FINISHED    /**< a run that ended: recording.json says "complete", or dock-sim's summary.json or
                                trajectory.csv; never written again */
} dock_run_dir_state;
/** What @p dir holds; @p what (may be NULL) gets a few words naming the files that say so. */
dock_run_dir_state dock_run_dir_check(const char *dir, char *what, size_t what_n);
/** The name of a run's own folder: its start instant @p utc_ns (ns since the epoch, UTC, to the
 *  millisecond) and its docking id, e.g. "20261217T012345.123Z-dock1". @return DOCK_OK or DOCK_ERR_IO. */
int dock_run_dir_name(long long utc_ns, unsigned docking_id, char *buf, size_t n);
/** Create @p dir exclusively (its parent must exist): DOCK_OK; DOCK_ERR_STATE if it exists already
 *  (never reused here: the caller decides), DOCK_ERR_IO otherwise (in @p err). */
int dock_run_dir_create(const char *dir, dock_error *err);

/** Write @p text to @p path atomically (tmp + rename). */
int dock_write_file_atomic(const char *path, const char *text, dock_error *err);
/** Every finite number under @p node printed as the shortest text that reads back the same double
 *  (cJSON's own printing may not: it accepts a near miss). */
void dock_json_exact_numbers(struct cJSON *node);

#ifdef __cplusplus
}
#endif
#endif
