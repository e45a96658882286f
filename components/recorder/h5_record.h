/**
 * @file h5_record.h
 * @brief recording.h5: one table (a chunked, extendible HDF5 dataset of a compound type) per
 *        recorded topic, one row per sample received: what the writer's middleware stamped, when
 *        and from whom it arrived, then every IDL field (dock_idl_fields.h gives their offsets and
 *        units; a sequence is NAME_length and NAME, an array of its bound). Rows are buffered and appended H5_RECORD_CHUNK_ROWS at a time, each append
 *        flushed, in the recorder's process only: the real-time loop of the others never waits
 *        on a disk. Written as recording.h5.tmp, renamed into place when closed.
 */
#ifndef H5_RECORD_H
#define H5_RECORD_H

#include <stdbool.h>
#include <stdint.h>

#include <hdf5.h>

#include "dock_idl_fields.h"
#include "dock_qos.h"
#include "dock_status.h"

/** [rows] buffered per table before an append (and the datasets' chunk). */
#define H5_RECORD_CHUNK_ROWS 512

/** The columns every row starts with: how it arrived. */
typedef struct h5_rx {
  int64_t src_ns;       /**< [ns] source timestamp: the writer's middleware stamped it (its CLOCK_REALTIME) */
  int64_t rx_ns;        /**< [ns] CLOCK_REALTIME here when the recorder took it */
  int64_t rx_mono_ns;   /**< [ns] CLOCK_MONOTONIC here when taken (the clock of truth_rx.csv, commands.csv) */
  char writer_guid[33]; /**< [-] the writer's GUID, 32 hex digits */
  uint8_t refused;      /**< [-] 1: the sample check of its topic refused it (dds/dock_check.c) */
} h5_rx;

typedef struct h5_table {
  const dock_idl_struct *st;
  hid_t ds, mtype;
  size_t head;         /**< [bytes] offset of the sample in a row */
  size_t row_size;     /**< [bytes] */
  unsigned char *rows; /**< rows buffered (until the file is attached, as many as come) */
  int n_buf, cap;
  bool skip_replayed; /**< resumed: rows of a step the file has are a durable history's replay */
  size_t step_off;    /**< [bytes] offset of the sample's step */
  int64_t written;    /**< [-] rows in the file */
  int64_t last_step;  /**< [-] step of the newest row in the file when resumed (-1: none) */
} h5_table;

typedef struct h5_record {
  hid_t file;
  char path[1100], tmp_path[1110];
  bool on[DOCK_T_COUNT]; /**< the topics recorded */
  h5_table t[DOCK_T_COUNT];
} h5_record;

/** What the file's attributes say about the run. */
typedef struct h5_run_info {
  const char *scenario_ini; /**< the scenario's INI text */
  uint64_t scenario_hash;
  uint32_t docking_id;
} h5_run_info;

/** The tables of the topics in @p on, in memory: rows are buffered until a file is attached. */
int h5_record_init(h5_record *h, const bool on[DOCK_T_COUNT], dock_error *err);
/** Attach DIR/recording.h5.tmp, created with a table per topic and the run's attributes. */
int h5_record_create(h5_record *h, const char *dir, const h5_run_info *info, dock_error *err);
/** Attach a predecessor's DIR/recording.h5.tmp (or DIR/recording.h5, a clean stop) to append to it:
 *  every table must be there; rows of steps it already has are not appended again (a durable
 *  topic's history replayed to the new reader), except ComponentHealth and FaultReport rows, whose
 *  step is no sequence. Fails, the file left as it is, if it cannot be opened (DOCK_ERR_IO) or a
 *  table is not the type map's (DOCK_ERR_BAD_INPUT: rank or columns, h5_types_check). */
int h5_record_reopen(h5_record *h, const char *dir, dock_error *err);
/** Before a resume: every table of @p on that DIR/recording.h5.tmp (or DIR/recording.h5) has must be
 *  the type map's (h5_types_check). DOCK_OK (also for no file, or one HDF5 cannot open: the kill's
 *  damage, which h5_record_reopen handles), else DOCK_ERR_BAD_INPUT naming the file and the table. */
int h5_record_check(const char *dir, const bool on[DOCK_T_COUNT], dock_error *err);
/** One sample of @p topic (its C struct from idlc) with how it arrived; appended when the buffer is full. */
int h5_record_add(h5_record *h, dock_topic_id topic, const void *sample, const h5_rx *rx, dock_error *err);
/** Append what is buffered, close, rename into DIR/recording.h5. */
int h5_record_close(h5_record *h, dock_error *err);
/** Close without renaming (the .tmp stays for a restarted recorder); nothing buffered is written. */
void h5_record_abandon(h5_record *h);
/** [-] rows of @p topic in the file (after close). */
int64_t h5_record_rows(const h5_record *h, dock_topic_id topic);

/** One table of a recording read back whole, with the very memory type h5_record_add writes
 *  (HDF5 converts by column name): each row is an h5_rx, then the topic's C sample (idlc's struct)
 *  at @c head, then its sequences' elements. */
typedef struct h5_rows {
  const dock_idl_struct *st; /**< the topic's IDL struct */
  size_t head, row_size;     /**< [bytes] */
  int64_t n;                 /**< [-] rows */
  unsigned char *rows;
} h5_rows;

/** Read the table of @p topic from DIR/recording.h5 into @p r (h5_rows_free it). @return DOCK_OK,
 *  DOCK_ERR_IO naming the file or the table that is missing or unreadable, or DOCK_ERR_BAD_INPUT
 *  naming a table whose rank is not 1 or whose columns are not the type map's (checked first). */
int h5_record_read(const char *dir, dock_topic_id topic, h5_rows *r, dock_error *err);
/** How row @p i arrived. */
const h5_rx *h5_rows_rx(const h5_rows *r, int64_t i);
/** Row @p i as its C sample, ready to write on DDS: its sequences point into the row (valid while
 *  @p r lives). */
void *h5_rows_sample(h5_rows *r, int64_t i);
void h5_rows_free(h5_rows *r);

#endif
