/**
 * @file dock_version.h
 * @brief The project version and the git revision every program was built from (`--version`,
 *        summary.json), so a result or a bug report names the exact build.
 */
#ifndef DOCK_VERSION_H
#define DOCK_VERSION_H

#ifdef __cplusplus
extern "C" {
#endif

/** The project version, e.g. "0.1.0" (CMakeLists.txt's project()). */
const char *dock_version(void);

/** The git revision of the sources, e.g. "94dd5c0" or "94dd5c0-dirty"; DOCK_GIT_REVISION (default
 *  "unknown") when built outside a git checkout, e.g. from a source tarball. */
const char *dock_git_revision(void);

/** Print "PROG VERSION (git REV)" on stdout: the answer to `--version`. */
void dock_version_print(const char *prog);

#ifdef __cplusplus
}
#endif
#endif
