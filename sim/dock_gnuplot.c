/* The one gnuplot runner (dock_gnuplot.h). */
#include "dock_gnuplot.h"

#include <errno.h>
#include <fcntl.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "dock_exit.h"

/** Longest folder path: leaves room in the fixed buffers below for every file name. */
#define MAX_DIR_LEN 1000
#define PATH_LEN 1100

/** Where the child failed before gnuplot ran, sent back through a close-on-exec pipe. */
typedef struct child_failure {
  int in_chdir; /**< 1: entering DIR failed, 0: execvp failed */
  int errnum;
} child_failure;

/** Copy the @p n bytes of @p src to @p dst (of @p len bytes), truncated and terminated. */
static void keep_line(char *dst, size_t len, const char *src, size_t n)
{
  if (n >= len) n = len - 1;
  memcpy(dst, src, n);
  dst[n] = '\0';
}

/** Read @p fd to end of file, keeping the last line that is not blank (gnuplot's error comes last). */
static void read_last_line(int fd, char *last, size_t len)
{
  char buf[512], cur[320];
  size_t n_cur = 0;
  ssize_t n;
  last[0] = '\0';
  while ((n = read(fd, buf, sizeof buf)) != 0) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (ssize_t i = 0; i < n; i++) {
      if (buf[i] == '\n') {
        if (n_cur > 0) keep_line(last, len, cur, n_cur);
        n_cur = 0;
      } else if (n_cur < sizeof cur && (n_cur > 0 || buf[i] != ' ')) {
        cur[n_cur++] = buf[i];
      }
    }
  }
  if (n_cur > 0) keep_line(last, len, cur, n_cur);
}

/** The child: only async-signal-safe calls until exec. stdin is /dev/null so gnuplot never waits on a terminal. */
static void exec_gnuplot(const char *dir, const char *script, int out, int report)
{
  child_failure f = {1, 0};
  int devnull = open("/dev/null", O_RDONLY);
  if (devnull >= 0) dup2(devnull, STDIN_FILENO);
  dup2(out, STDOUT_FILENO);
  dup2(out, STDERR_FILENO);
  if (chdir(dir) == 0) {
    char *argv[] = {(char *)"gnuplot", (char *)script, NULL};
    f.in_chdir = 0;
    execvp(argv[0], argv);
  }
  f.errnum = errno;
  ssize_t w = write(report, &f, sizeof f);
  (void)w;
  _exit(DOCK_EXIT_EXEC_FAILED);
}

/** Why the child's run failed, from its report, its exit status and its last line of output. */
static int judge_child(const char *dir, ssize_t n_report, const child_failure *f, int status, const char *last, dock_error *err)
{
  if (n_report == (ssize_t)sizeof *f) {
    if (f->in_chdir) return dock_fail(err, DOCK_ERR_IO, "cannot enter %s: %s", dir, strerror(f->errnum));
    if (f->errnum == ENOENT) return dock_fail(err, DOCK_ERR_IO, "gnuplot not found: install gnuplot-nox");
    return dock_fail(err, DOCK_ERR_IO, "cannot run gnuplot: %s", strerror(f->errnum));
  }
  if (WIFSIGNALED(status))
    return dock_fail(err, DOCK_ERR_IO, "gnuplot killed by signal %d rendering in %s", WTERMSIG(status), dir);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return dock_fail(err, DOCK_ERR_IO, "gnuplot failed (exit %d) rendering in %s: %s", WEXITSTATUS(status), dir,
                     last[0] != '\0' ? last : "no message");
  return DOCK_OK;
}

/** Run `gnuplot SCRIPT` in @p dir; its output is captured so that a failure can quote it. */
static int run_gnuplot(const char *dir, const char *script, dock_error *err)
{
  int out[2], report[2];
  if (pipe(out) != 0) return dock_fail(err, DOCK_ERR_IO, "cannot run gnuplot: pipe: %s", strerror(errno));
  if (pipe(report) != 0) {
    int e = errno;
    close(out[0]);
    close(out[1]);
    return dock_fail(err, DOCK_ERR_IO, "cannot run gnuplot: pipe: %s", strerror(e));
  }
  /* Closed by a successful exec, so the parent reads end of file exactly when gnuplot started. */
  fcntl(report[1], F_SETFD, FD_CLOEXEC);

  pid_t pid = fork();
  if (pid < 0) {
    int e = errno;
    close(out[0]);
    close(out[1]);
    close(report[0]);
    close(report[1]);
    return dock_fail(err, DOCK_ERR_IO, "cannot run gnuplot: fork: %s", strerror(e));
  }
  if (pid == 0) exec_gnuplot(dir, script, out[1], report[1]);

  close(out[1]);
  close(report[1]);
  child_failure f;
  ssize_t n;
  while ((n = read(report[0], &f, sizeof f)) < 0 && errno == EINTR) {}
  close(report[0]);
  char last[240];
  read_last_line(out[0], last, sizeof last);
  close(out[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return dock_fail(err, DOCK_ERR_IO, "cannot run gnuplot: waitpid: %s", strerror(errno));
  }
  return judge_child(dir, n, &f, status, last, err);
}

/** Write @p script to a new file in @p dir; @p path (PATH_LEN bytes) gets its name. */
static int write_script(const char *dir, const char *script, char *path, dock_error *err)
{
  snprintf(path, PATH_LEN, "%s/.dock_plot_XXXXXX", dir);
  int fd = mkstemp(path);
  if (fd < 0) return dock_fail(err, DOCK_ERR_IO, "cannot create the gnuplot script in %s: %s", dir, strerror(errno));
  FILE *fp = fdopen(fd, "w");
  if (fp == NULL) {
    int e = errno;
    close(fd);
    return dock_fail(err, DOCK_ERR_IO, "cannot write %s: %s", path, strerror(e));
  }
  fputs(script, fp);
  bool bad = ferror(fp) != 0;
  if (fclose(fp) != 0 || bad) return dock_fail(err, DOCK_ERR_IO, "cannot write %s: %s", path, strerror(errno));
  return DOCK_OK;
}

/** Every figure a non-empty file, then each renamed into place: all or none are new. */
static int publish(const char *dir, const char *const *figures, int n, dock_error *err)
{
  char tmp[PATH_LEN], fin[PATH_LEN];
  for (int i = 0; i < n; i++) {
    struct stat st;
    snprintf(tmp, sizeof tmp, "%s/%s.png.tmp", dir, figures[i]);
    if (stat(tmp, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size == 0)
      return dock_fail(err, DOCK_ERR_IO, "gnuplot left %s missing or empty", tmp);
  }
  for (int i = 0; i < n; i++) {
    snprintf(tmp, sizeof tmp, "%s/%s.png.tmp", dir, figures[i]);
    snprintf(fin, sizeof fin, "%s/%s.png", dir, figures[i]);
    if (rename(tmp, fin) != 0) return dock_fail(err, DOCK_ERR_IO, "cannot rename %s to %s: %s", tmp, fin, strerror(errno));
  }
  return DOCK_OK;
}

int dock_gnuplot_render(const char *dir, const char *script, const char *const *figures, int n_figures, dock_error *err)
{
  if (dir == NULL || dir[0] == '\0') return dock_fail(err, DOCK_ERR_BAD_PARAM, "plot: no output directory given");
  if (strlen(dir) > MAX_DIR_LEN) return dock_fail(err, DOCK_ERR_BAD_PARAM, "plot: directory path too long: %.200s...", dir);
  for (int i = 0; i < n_figures; i++)
    if (strlen(figures[i]) > 64) return dock_fail(err, DOCK_ERR_BAD_PARAM, "plot: figure name too long: %.64s...", figures[i]);
  char path[PATH_LEN];
  int rc = write_script(dir, script, path, err);
  if (rc == DOCK_OK) rc = run_gnuplot(dir, strrchr(path, '/') + 1, err);
  if (rc == DOCK_OK) rc = publish(dir, figures, n_figures, err);
  if (path[0] != '\0') unlink(path);
  if (rc != DOCK_OK)
    for (int i = 0; i < n_figures; i++) {
      char tmp[PATH_LEN];
      snprintf(tmp, sizeof tmp, "%s/%s.png.tmp", dir, figures[i]);
      unlink(tmp);
    }
  return rc;
}
