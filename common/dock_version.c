/* The version text; the revision comes from a file regenerated at every build
 * (cmake/dock_revision.cmake), so it cannot go stale as a configure-time value would. */
#include "dock_version.h"

#include <stdio.h>

extern const char dock_git_revision_text[];

const char *dock_version(void) { return DOCK_VERSION; }

const char *dock_git_revision(void) { return dock_git_revision_text; }

void dock_version_print(const char *prog) { printf("%s %s (git %s)\n", prog, dock_version(), dock_git_revision()); }
