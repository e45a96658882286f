/**
 * @file rec_policy.h
 * @brief dock-recorder's file policy, without DDS (docs/recording.md, "The recorder's policy"):
 *        what a run's folder holds from a predecessor and whether this run resumes it, the
 *        predecessor's trajectory taken over (whole rows kept, an unfinished last line cut) and
 *        row k of it verified against the row received, the sequence gaps of a topic, and how
 *        the run ended (the first reason wins) with the summary's additions for a run that did
 *        not complete. The node (dock_recorder_node.c) maps DDS samples onto these calls.
 */
#ifndef REC_POLICY_H
#define REC_POLICY_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "dock_status.h"

struct cJSON;

/* ---- Gaps: the steps of a topic that never arrived, as ranges */

/** [-] ranges listed; more are counted in @c missing only. */
#define REC_GAPS_RANGES 16

typedef struct rec_gaps {
  const char *topic;
  int64_t next;                       /**< [-] the step due next (-1: none seen yet, any first step is no gap) */
  int64_t missing;                    /**< [-] samples missing */
  int64_t ranges[REC_GAPS_RANGES][2]; /**< [-] the first missing ranges, first and last step */
  int n_ranges;
  int64_t received; /**< [-] samples seen */
} rec_gaps;

/** A topic whose step due first is @p first (-1: none expected). */
rec_gaps rec_gaps_start(const char *topic, int64_t first);
/** One sample of step @p step: counted; a step past the one due makes a gap; an older one (a
 *  duplicate) moves nothing; a negative step or INT64_MAX has no place in a sequence. */
void rec_gaps_see(rec_gaps *g, int64_t step);
/** {"received", "missing", "ranges": [[a, b], ...], "ranges_truncated"} (caller deletes it). */
struct cJSON *rec_gaps_json(const rec_gaps *g);

/* ---- The run's folder: a predecessor's recording, and whether this run resumes it */

typedef struct rec_prev {
  char path[1100]; /**< its trajectory: DIR/trajectory.csv.tmp (killed) or DIR/trajectory.csv (stopped); "" if none */
  char end[32];    /**< "killed" (no recording.json end), or its run_end */
  char run[128];   /**< its recording.run: "PLANT-WRITER-GUID SCENARIO-HASH" ("" if none) */
} rec_prev;

/** What DIR holds of a predecessor: a trajectory.csv.tmp, or a trajectory.csv with a recording.json
 *  whose run_end is not "complete"; and its recording.run. Always DOCK_OK (nothing there: empty). */
int rec_prev_find(const char *dir, rec_prev *p);
/** Whether the predecessor's recording.run names another scenario than @p hash (16 hex digits). */
bool rec_prev_other_scenario(const rec_prev *p, const char *hash);

typedef enum rec_decision {
  REC_FRESH,          /**< nothing to resume: a new recording (recording.run written first) */
  REC_FRESH_REPLACED, /**< a trajectory no recording.run claims (a killed dock-sim's): replaced */
  REC_RESUME,         /**< this run's unfinished recording: appended to */
  REC_REFUSE          /**< another run's unfinished recording: never overwritten, the recorder ends */
} rec_decision;

/** At the first row: what to do with @p p, this run being @p run_id. */
rec_decision rec_decide(const rec_prev *p, const char *run_id);

/* ---- Resume: the predecessor's trajectory taken over, row k verified */

typedef struct rec_disk {
  char *text;       /**< the file's text: the header and whole rows */
  size_t len;       /**< [bytes] */
  size_t *line_off; /**< [bytes] offset of row i's line in text */
  int64_t rows;     /**< [-] whole rows on disk */
  long long cut;    /**< [bytes] an unfinished last line cut off (0: none) */
} rec_disk;

/** Read @p path, which must start with the line @p header, index its whole rows and cut an
 *  unfinished last line off the file. DOCK_OK; DOCK_ERR_STATE (another header: not a trajectory,
 *  left as it is) or DOCK_ERR_IO, with @p err. */
int rec_disk_load(rec_disk *d, const char *path, const char *header, dock_error *err);
/** Row @p k received as @p line (@p n bytes, with its newline) against the one on disk: DOCK_OK if
 *  byte-identical, DOCK_ERR_STATE if it differs or row @p k is not on disk. */
int rec_disk_verify(const rec_disk *d, int64_t k, const char *line, size_t n);
void rec_disk_free(rec_disk *d);
/** [-] the step a resumed recording goes on from when the durable history began at @p first_step
 *  (rows before it are on disk unverified, or missing): min(first_step, rows on disk). */
int64_t rec_resume_from(int64_t disk_rows, int64_t first_step);

/* ---- How the run ended */

typedef struct rec_end {
  const char *how; /**< "complete", "plant_lost", "monitor_lost", "stopped_by_signal", ... (NULL: not yet) */
  char detail[256];
} rec_end;

/** The run ended @p how: the first reason given is kept, later ones are consequences. */
void rec_end_as(rec_end *e, const char *how, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
bool rec_end_complete(const rec_end *e);
/** What summary.json gets beyond dock-sim's: NULL for a complete run (byte-identical to dock-sim's),
 *  else {"run_end", "run_end_detail", "verdict_final", "missing_samples": a copy of @p missing}. */
struct cJSON *rec_end_summary_extra(const rec_end *e, bool verdict_final, const struct cJSON *missing);

#endif
