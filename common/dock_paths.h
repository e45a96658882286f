/**
 * @file dock_paths.h
 * @brief Where a program finds its data and its sibling programs: relative to its own
 *        executable, never a path compiled in, so an install works wherever it is moved.
 */
#ifndef DOCK_PATHS_H
#define DOCK_PATHS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/** The directory of the running executable (from /proc/self/exe). @return 0, or -1. */
int dock_self_dir(char *dir, size_t n);

/**
 * Find the data file NAME (e.g. "cyclonedds-loopback.xml"): first in the installed layout,
 * EXE_DIR/<bindir to datadir>/impact_docking/NAME (bin/../share/impact_docking), then in the
 * build tree, EXE_DIR/../share/NAME. An explicit flag, when the program has one, comes before
 * both and is the caller's. @return 0 with the real path in @p out, or -1 with the places
 * looked at in @p tried.
 */
int dock_find_data(const char *name, char *out, size_t n, char *tried, size_t tried_n);

#ifdef __cplusplus
}
#endif
#endif
