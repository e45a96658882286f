/* One run per DDS domain and docking on this host (dock_domain_lock.h). */
#include "dock_domain_lock.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

static void lock_dir(char *buf, size_t len)
{
  const char *base = getenv("XDG_RUNTIME_DIR");
  snprintf(buf, len, "%s/dock-launch", base != NULL && base[0] != '\0' ? base : "/tmp");
}

static void lock_path(char *buf, size_t len, const char *dir, int d, unsigned docking_id)
{
  snprintf(buf, len, "%s/domain-%d-docking-%u.lock", dir, d, docking_id);
}

/* @return the fd holding domain @p d for @p docking_id, -1 if another run holds it (its record in
 * @p holder), -2 on an error. */
static int try_domain(const char *dir, int d, unsigned docking_id, const char *who, char *holder, size_t holder_len)
{
  char path[PATH_MAX];
  lock_path(path, sizeof path, dir, d, docking_id);
  int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) return -2;
  /* every user of the host locks the same files: 0666 whatever our umask (only the owner can
   * change it: someone else's file is left as it is) */
  (void)fchmod(fd, 0666);
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ssize_t n = read(fd, holder, holder_len - 1);
    holder[n > 0 ? n : 0] = '\0';
    holder[strcspn(holder, "\n")] = '\0';
    close(fd);
    return -1;
  }
  char rec[PATH_MAX + 64];
  int n = snprintf(rec, sizeof rec, "dock-launch pid %ld, %s\n", (long)getpid(), who);
  if (ftruncate(fd, 0) != 0 || write(fd, rec, (size_t)n) != n) {
    close(fd);
    return -2;
  }
  return fd;
}

int dock_domain_claim(int domain, unsigned docking_id, const char *who, int *claimed, char *why, size_t why_len)
{
  char dir[PATH_MAX - 64], holder[PATH_MAX + 64];
  lock_dir(dir, sizeof dir);
  if (mkdir(dir, 01777) == 0) {
    (void)chmod(dir, 01777); /* mkdir's mode is cut by the umask: 1755 under 022 kept other users out */
  } else if (errno != EEXIST) {
    snprintf(why, why_len, "cannot create %s: %s", dir, strerror(errno));
    return -1;
  }
  int lo = domain >= 0 ? domain : 0, hi = domain >= 0 ? domain : DOCK_AUTO_DOMAINS - 1;
  for (int d = lo; d <= hi; d++) {
    int fd = try_domain(dir, d, docking_id, who, holder, sizeof holder);
    if (fd >= 0) {
      *claimed = d;
      return fd;
    }
    if (fd == -2) {
      char path[PATH_MAX];
      lock_path(path, sizeof path, dir, d, docking_id);
      snprintf(why, why_len, "cannot lock %s: %s", path, strerror(errno));
      return -1;
    }
    if (domain >= 0) {
      snprintf(why, why_len,
               "domain %d is in use by another run of docking %u on this host (%s); give another "
               "--domain or --docking-id",
               d, docking_id, holder[0] ? holder : "its lock holder");
      return -1;
    }
  }
  snprintf(why, why_len,
           "no domain in 0-%d free for docking %u on this host (each run of dock-launch holds one); "
           "give --domain",
           DOCK_AUTO_DOMAINS - 1, docking_id);
  return -1;
}
