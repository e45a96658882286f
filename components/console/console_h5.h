/**
 * @file console_h5.h
 * @brief A finished run's recording.h5 (dock-recorder's, components/recorder/h5_record.h) as the
 *        console's history: every row of every topic table, with its source stamp, read into the
 *        store by the IDL field names. recording.h5 rather than trajectory.csv because its tables
 *        are the topics themselves, so a recorded point has the very key it has live.
 */
#ifndef CONSOLE_H5_H
#define CONSOLE_H5_H

#include "console_dict.h"
#include "console_store.h"

/** Rows of each topic in DIR/recording.h5 (0 for a topic it lacks). @return DOCK_OK or DOCK_ERR_IO. */
int console_h5_count(const char *dir, int64_t rows[CONSOLE_N_TOPICS], dock_error *err);
/** Add every row of DIR/recording.h5 to @p s (sized by console_h5_count). @return DOCK_OK or DOCK_ERR_IO. */
int console_h5_load(const char *dir, const console_dict *d, console_store *s, dock_error *err);

#endif
