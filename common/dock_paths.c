/* Data lookup relative to the executable. DOCK_REL_DATADIR (CMake: bindir -> datadir/impact_docking,
 * "../share/impact_docking" for the usual layout) is a relative path, not a location. */
#include "dock_paths.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef DOCK_REL_DATADIR
#define DOCK_REL_DATADIR "../share/impact_docking"
#endif

int dock_self_dir(char *dir, size_t n)
{
  char self[PATH_MAX];
  ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) return -1;
  self[len] = '\0';
  char *slash = strrchr(self, '/');
  if (slash == NULL) return -1;
  *slash = '\0';
  if ((size_t)snprintf(dir, n, "%s", self) >= n) return -1;
  return 0;
}

int dock_find_data(const char *name, char *out, size_t n, char *tried, size_t tried_n)
{
  char dir[PATH_MAX];
  if (dock_self_dir(dir, sizeof dir) != 0) {
    snprintf(tried, tried_n, "(its own directory: /proc/self/exe unreadable)");
    return -1;
  }
  char cand[2][PATH_MAX + 64];
  snprintf(cand[0], sizeof cand[0], "%s/%s/%s", dir, DOCK_REL_DATADIR, name); /* installed */
  snprintf(cand[1], sizeof cand[1], "%s/../share/%s", dir, name);             /* build tree */
  for (int i = 0; i < 2; i++) {
    char real[PATH_MAX];
    if (realpath(cand[i], real) != NULL && access(real, R_OK) == 0 && strlen(real) < n) {
      snprintf(out, n, "%s", real);
      return 0;
    }
  }
  snprintf(tried, tried_n, "%s and %s", cand[0], cand[1]);
  return -1;
}
