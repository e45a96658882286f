/**
 * @file dock_plot.c
 * @brief The run's figures (paper figs. 5, 8, 9), rendered from DIR/trajectory.csv by gnuplot.
 *
 * gnuplot runs as a child process (fork/execvp, never a shell) with DIR as its working
 * directory, so the script names only fixed relative file names and no path ever needs
 * quoting. Each figure is drawn to NAME.png.tmp and renamed to NAME.png only after gnuplot
 * exited 0 and every figure is non-empty; otherwise the temporaries are removed, so a
 * reader never sees a half-drawn figure.
 */
#include "dock_output.h"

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

/** Figures written, as NAME.png. */
static const char *const FIGURES[] = {"positions", "relative", "impact_force", "actuator_force"};
#define N_FIGURES ((int)(sizeof FIGURES / sizeof FIGURES[0]))

/** Contact episodes shaded one by one; a chattering run's later episodes are merged into the last. */
#define MAX_SHADED 64

/** Shading colour of a contact episode (light orange, drawn behind the curves). */
#define CONTACT_STYLE "fillcolor rgb '#ffd8a8' fillstyle solid 0.6 noborder"

/** What the figures need to know about the trajectory beyond what gnuplot reads itself. */
typedef struct plot_scan {
  long rows;                         /**< [-] data rows */
  int n_shaded;                      /**< [-] episodes in @c episode */
  double episode[MAX_SHADED][2];     /**< [s] start and end of each contact episode */
  bool captured;
  double t_capture;                  /**< [s] first CAPTURED sample */
} plot_scan;

/**
 * Check the header and every row, and find the contact episodes and the capture. Checking here
 * gives a clear message for a bad file instead of a gnuplot diagnostic, and an empty file would
 * otherwise make gnuplot fail on an undefined range.
 */
static int scan_trajectory(const char *path, plot_scan *scan, dock_error *err)
{
  FILE *fp = fopen(path, "r");
  if (fp == NULL)
    return dock_fail(err, DOCK_ERR_IO, "cannot open %s: %s", path, strerror(errno));

  int rc = DOCK_OK;
  char *line = NULL;
  size_t cap = 0;
  ssize_t n;
  bool in_contact = false;
  double t = 0.0, t_prev = 0.0;
  memset(scan, 0, sizeof *scan);

  n = getline(&line, &cap, fp);
  if (n > 0 && line[n - 1] == '\n')
    line[--n] = '\0';
  if (n < 0 || strcmp(line, DOCK_TRAJECTORY_HEADER) != 0) {
    rc = dock_fail(err, DOCK_ERR_BAD_INPUT, "%s: header is not \"%s\"", path, DOCK_TRAJECTORY_HEADER);
    goto out;
  }
  while ((n = getline(&line, &cap, fp)) > 0) {
    double v[14];
    char *p = line, *end;
    if (line[n - 1] == '\n')
      line[--n] = '\0';
    for (int i = 0; i < 14; i++) {
      v[i] = strtod(p, &end);
      if (end == p || *end != ',') {
        rc = dock_fail(err, DOCK_ERR_BAD_INPUT, "%s line %ld: column %d is not a number", path,
                       scan->rows + 2, i + 1);
        goto out;
      }
      p = end + 1;
    }
    size_t mode_len = strcspn(p, ","); /* cmd_step follows the mode */
    bool free_mode = mode_len == 4 && strncmp(p, "FREE", 4) == 0;
    if (!free_mode && !(mode_len == 8 && strncmp(p, "CAPTURED", 8) == 0)) {
      rc = dock_fail(err, DOCK_ERR_BAD_INPUT, "%s line %ld: mode is neither FREE nor CAPTURED", path,
                     scan->rows + 2);
      goto out;
    }
    t_prev = t;
    t = v[0];
    /* The contact gate of plant-model.md section 3: tip past A (x2 > x3) while the pawl blocks (y3 < 0). */
    bool contact = free_mode && v[3] > v[5] && v[9] < 0.0;
    /* From the last sample before to the first after: the shading covers the located episode. */
    if (contact && !in_contact) {
      if (scan->n_shaded < MAX_SHADED)
        scan->episode[scan->n_shaded][0] = scan->rows > 0 ? t_prev : t;
      else
        scan->n_shaded--; /* too many to draw one by one: the last span absorbs the rest */
    }
    if (!contact && in_contact)
      scan->episode[scan->n_shaded++][1] = t;
    in_contact = contact;
    if (!free_mode && !scan->captured) {
      scan->captured = true;
      scan->t_capture = t;
    }
    scan->rows++;
  }
  if (ferror(fp)) {
    rc = dock_fail(err, DOCK_ERR_IO, "cannot read %s: %s", path, strerror(errno));
    goto out;
  }
  if (scan->rows == 0) {
    rc = dock_fail(err, DOCK_ERR_BAD_INPUT, "%s has no data rows", path);
    goto out;
  }
  if (in_contact) /* the run ended inside an episode */
    scan->episode[scan->n_shaded++][1] = t;
out:
  free(line);
  fclose(fp);
  return rc;
}

/** The gnuplot script: all four figures in one gnuplot run. Columns are those of DOCK_TRAJECTORY_HEADER. */
static void write_script(FILE *fp, const plot_scan *scan)
{
  /* A legend entry for the shading, appended to the plots against t when there is any. */
  const char *contact_key = scan->n_shaded > 0 ? ", keyentry with boxes " CONTACT_STYLE " title 'contact'" : "";

  fputs("set datafile separator ','\n"
        "data = 'trajectory.csv'\n"
        /* pngcairo draws antialiased lines and scalable fonts; the plain gd png is the fallback. */
        "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
        "  term = \"pngcairo enhanced font 'sans,11' linewidth 1.5\"\n"
        "} else {\n"
        "  term = 'png enhanced'\n"
        "}\n"
        "set grid\n"
        /* Below the plot the legend never hides a curve; the fixed bottom margin keeps it clear of the
           t label, which gnuplot 5.4's automatic margin does not. xfix ends the t axis at the run's end. */
        "set key below horizontal box\n"
        "set bmargin 7\n"
        "set autoscale xfix\n"
        "set xlabel 't [s]'\n",
        fp);
  /* Shading and the capture marker are objects of the t axis: they appear in every figure below. */
  for (int i = 0; i < scan->n_shaded; i++)
    fprintf(fp, "set object %d rect from %.17g, graph 0 to %.17g, graph 1 behind " CONTACT_STYLE "\n", i + 1,
            scan->episode[i][0], scan->episode[i][1]);
  if (scan->captured)
    fprintf(fp,
            "set arrow 1 from %.17g, graph 0 to %.17g, graph 1 nohead dashtype 2 linecolor rgb '#c0392b'\n"
            "set label 1 'capture' at %.17g, graph 0.94 offset character 0.5, 0 textcolor rgb '#c0392b'\n",
            scan->t_capture, scan->t_capture, scan->t_capture);

  /* Fig. 5a / 9a. The bases are thin: they only show that m1, m4 hardly oscillate. */
  fprintf(fp,
          "set terminal @term size 1000,600\n"
          "set output 'positions.png.tmp'\n"
          "set title 'Positions: probe tip (Chaser) and drogue latch point (Target)'\n"
          "set ylabel 'position [m]'\n"
          "plot data skip 1 using 1:4 with lines linewidth 2 title 'x_2 probe tip C', \\\n"
          "     data skip 1 using 1:6 with lines linewidth 2 title 'x_3 latch point A', \\\n"
          "     data skip 1 using 1:2 with lines linewidth 0.5 title 'x_1 Chaser base', \\\n"
          "     data skip 1 using 1:8 with lines linewidth 0.5 title 'x_4 Target base'%s\n"
          "unset output\n",
          contact_key);

  /* Fig. 8a and 8b. */
  fprintf(fp,
          "set output 'impact_force.png.tmp'\n"
          "set title 'Impact force between probe tip and latch'\n"
          "set ylabel 'force [N]'\n"
          "plot data skip 1 using 1:12 with lines linewidth 2 title 'F_{ix} (x-axis; after capture, the link force)', \\\n"
          "     data skip 1 using 1:13 with lines linewidth 2 title 'F_{iy} (on the pawl)'%s\n"
          "unset output\n"
          "set output 'actuator_force.png.tmp'\n"
          "set title 'Actuator force acting on the probe'\n"
          "set ylabel 'F_c [N]'\n"
          "plot data skip 1 using 1:14 with lines linewidth 2 title 'F_c (command, held 1 sample)'%s\n"
          "unset output\n",
          contact_key, contact_key);

  /* Fig. 9b, c: latching needs both relative positions at zero, hence one figure with two panels. */
  fprintf(fp,
          "set terminal @term size 1000,800\n"
          "set output 'relative.png.tmp'\n"
          "set multiplot layout 2,1 title 'Relative position of probe tip C and latch point A'\n"
          /* The same margins in both panels, so that their t axes line up. */
          "set lmargin 10\n"
          "set rmargin 4\n"
          "set bmargin 6\n" /* one row of legend per panel */
          "set title 'x-axis'\n"
          "set ylabel 'x_2 - x_3 [m]'\n"
          "plot data skip 1 using 1:($4-$6) with lines linewidth 2 title 'x_2 - x_3 (> 0: tip past A)', \\\n"
          "     0 with lines dashtype 2 linecolor rgb 'black' title 'tip at A'%s\n"
          "set title 'y-axis'\n"
          "set ylabel 'y_3 [m]'\n"
          "plot data skip 1 using 1:10 with lines linewidth 2 title 'y_3 pawl position', \\\n"
          "     0 with lines dashtype 2 linecolor rgb 'black' title 'y_3 = 0: pawl open'%s\n"
          "unset multiplot\n"
          "unset output\n",
          contact_key, contact_key);
}

/** Where the child failed before gnuplot ran, sent back through a close-on-exec pipe. */
typedef struct child_failure {
  int in_chdir;  /**< 1: entering DIR failed, 0: execvp failed */
  int errnum;
} child_failure;

/** Copy the @p n bytes of @p src to @p dst (of @p len bytes), truncated and terminated. */
static void keep_line(char *dst, size_t len, const char *src, size_t n)
{
  if (n >= len)
    n = len - 1;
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
      if (errno == EINTR)
        continue;
      break;
    }
    for (ssize_t i = 0; i < n; i++) {
      if (buf[i] == '\n') {
        if (n_cur > 0)
          keep_line(last, len, cur, n_cur);
        n_cur = 0;
      } else if (n_cur < sizeof cur && (n_cur > 0 || buf[i] != ' ')) {
        cur[n_cur++] = buf[i];
      }
    }
  }
  if (n_cur > 0)
    keep_line(last, len, cur, n_cur);
}

/** Run `gnuplot SCRIPT` in @p dir; its output is captured so that a failure can quote it. */
static int run_gnuplot(const char *dir, const char *script, dock_error *err)
{
  int out[2], report[2];
  if (pipe(out) != 0)
    return dock_fail(err, DOCK_ERR_IO, "cannot run gnuplot: pipe: %s", strerror(errno));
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
  if (pid == 0) {
    /* Child: only async-signal-safe calls until exec. stdin is /dev/null so gnuplot never waits on a terminal. */
    child_failure f = {1, 0};
    int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0)
      dup2(devnull, STDIN_FILENO);
    dup2(out[1], STDOUT_FILENO);
    dup2(out[1], STDERR_FILENO);
    if (chdir(dir) == 0) {
      char *argv[] = {(char *)"gnuplot", (char *)script, NULL};
      f.in_chdir = 0;
      execvp(argv[0], argv);
    }
    f.errnum = errno;
    ssize_t w = write(report[1], &f, sizeof f);
    (void)w;
    _exit(127);
  }

  close(out[1]);
  close(report[1]);
  child_failure f;
  ssize_t n;
  while ((n = read(report[0], &f, sizeof f)) < 0 && errno == EINTR) {
  }
  close(report[0]);
  char last[240];
  read_last_line(out[0], last, sizeof last);
  close(out[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      return dock_fail(err, DOCK_ERR_IO, "cannot run gnuplot: waitpid: %s", strerror(errno));
  }

  if (n == (ssize_t)sizeof f) {
    if (f.in_chdir)
      return dock_fail(err, DOCK_ERR_IO, "cannot enter %s: %s", dir, strerror(f.errnum));
    if (f.errnum == ENOENT)
      return dock_fail(err, DOCK_ERR_IO, "gnuplot not found: install gnuplot-nox");
    return dock_fail(err, DOCK_ERR_IO, "cannot run gnuplot: %s", strerror(f.errnum));
  }
  if (WIFSIGNALED(status))
    return dock_fail(err, DOCK_ERR_IO, "gnuplot killed by signal %d rendering %s", WTERMSIG(status), dir);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return dock_fail(err, DOCK_ERR_IO, "gnuplot failed (exit %d) rendering %s: %s", WEXITSTATUS(status), dir,
                     last[0] != '\0' ? last : "no message");
  return DOCK_OK;
}

int dock_plot_render(const char *dir, dock_error *err)
{
  char path[1100], script[1100], tmp[N_FIGURES][1100];
  plot_scan scan;
  int rc;

  if (dir == NULL || dir[0] == '\0')
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "plot: no output directory given");
  if (strlen(dir) > 1000) /* leaves room in the buffers below for every file name */
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "plot: directory path too long: %.200s...", dir);
  snprintf(path, sizeof path, "%s/trajectory.csv", dir);
  snprintf(script, sizeof script, "%s/.dock_plot_XXXXXX", dir);
  for (int i = 0; i < N_FIGURES; i++)
    snprintf(tmp[i], sizeof tmp[i], "%s/%s.png.tmp", dir, FIGURES[i]);

  rc = scan_trajectory(path, &scan, err);
  if (rc != DOCK_OK)
    return rc;

  /* The script lives in DIR beside the data; mkstemp gives it a name no concurrent run shares. */
  int fd = mkstemp(script);
  if (fd < 0)
    return dock_fail(err, DOCK_ERR_IO, "cannot create the gnuplot script in %s: %s", dir, strerror(errno));
  FILE *fp = fdopen(fd, "w");
  if (fp == NULL) {
    rc = dock_fail(err, DOCK_ERR_IO, "cannot write %s: %s", script, strerror(errno));
    close(fd);
    goto out;
  }
  write_script(fp, &scan);
  bool bad = ferror(fp) != 0;
  if (fclose(fp) != 0 || bad) {
    rc = dock_fail(err, DOCK_ERR_IO, "cannot write %s: %s", script, strerror(errno));
    goto out;
  }

  rc = run_gnuplot(dir, strrchr(script, '/') + 1, err);
  if (rc != DOCK_OK)
    goto out;

  /* Check every figure before publishing any, so a failure does not leave a mix of old and new. */
  for (int i = 0; i < N_FIGURES; i++) {
    struct stat st;
    if (stat(tmp[i], &st) != 0 || !S_ISREG(st.st_mode) || st.st_size == 0) {
      rc = dock_fail(err, DOCK_ERR_IO, "gnuplot left %s missing or empty", tmp[i]);
      goto out;
    }
  }
  for (int i = 0; i < N_FIGURES; i++) {
    char final_path[1100];
    snprintf(final_path, sizeof final_path, "%s/%s.png", dir, FIGURES[i]);
    if (rename(tmp[i], final_path) != 0) {
      rc = dock_fail(err, DOCK_ERR_IO, "cannot rename %s to %s: %s", tmp[i], final_path, strerror(errno));
      goto out;
    }
  }

out:
  unlink(script);
  if (rc != DOCK_OK)
    for (int i = 0; i < N_FIGURES; i++)
      unlink(tmp[i]);
  return rc;
}
