/**
 * @file dock_plot.c
 * @brief The run's figures (paper figs. 5, 8, 9), rendered from DIR/trajectory.csv by gnuplot
 *        through the one runner (dock_gnuplot.h): each figure is published whole or not at all.
 */
#include "dock_output.h"

#include "dock_gnuplot.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/** Figures written, as NAME.png. */
static const char *const FIGURES[] = {"positions", "relative", "impact_force", "actuator_force"};
#define N_FIGURES ((int)(sizeof FIGURES / sizeof FIGURES[0]))

/** Contact episodes shaded one by one; a chattering run's later episodes are merged into the last. */
#define MAX_SHADED 64

/** Shading colour of a contact episode (light orange, drawn behind the curves). */
#define CONTACT_STYLE "fillcolor rgb '#ffd8a8' fillstyle solid 0.6 noborder"

/** What the figures need to know about the trajectory beyond what gnuplot reads itself. */
typedef struct plot_scan {
  long rows;                     /**< [-] data rows */
  int n_shaded;                  /**< [-] episodes in @c episode */
  double episode[MAX_SHADED][2]; /**< [s] start and end of each contact episode */
  bool captured;
  double t_capture; /**< [s] first CAPTURED sample */
} plot_scan;

/**
 * Check the header and every row, and find the contact episodes and the capture. Checking here
 * gives a clear message for a bad file instead of a gnuplot diagnostic, and an empty file would
 * otherwise make gnuplot fail on an undefined range.
 */
static int scan_trajectory(const char *path, plot_scan *scan, dock_error *err)
{
  FILE *fp = fopen(path, "r");
  if (fp == NULL) return dock_fail(err, DOCK_ERR_IO, "cannot open %s: %s", path, strerror(errno));

  int rc = DOCK_OK;
  char *line = NULL;
  size_t cap = 0;
  ssize_t n;
  bool in_contact = false;
  double t = 0.0, t_prev = 0.0;
  memset(scan, 0, sizeof *scan);

  n = getline(&line, &cap, fp);
  if (n > 0 && line[n - 1] == '\n') line[--n] = '\0';
  if (n < 0 || strcmp(line, DOCK_TRAJECTORY_HEADER) != 0) {
    rc = dock_fail(err, DOCK_ERR_BAD_INPUT, "%s: header is not \"%s\"", path, DOCK_TRAJECTORY_HEADER);
    goto out;
  }
  while ((n = getline(&line, &cap, fp)) > 0) {
    double v[14];
    char *p = line, *end;
    if (line[n - 1] == '\n') line[--n] = '\0';
    for (int i = 0; i < 14; i++) {
      v[i] = strtod(p, &end);
      if (end == p || *end != ',') {
        rc = dock_fail(err, DOCK_ERR_BAD_INPUT, "%s line %ld: column %d is not a number", path, scan->rows + 2, i + 1);
        goto out;
      }
      p = end + 1;
    }
    size_t mode_len = strcspn(p, ","); /* cmd_step follows the mode */
    bool free_mode = mode_len == 4 && strncmp(p, "FREE", 4) == 0;
    if (!free_mode && !(mode_len == 8 && strncmp(p, "CAPTURED", 8) == 0)) {
      rc = dock_fail(err, DOCK_ERR_BAD_INPUT, "%s line %ld: mode is neither FREE nor CAPTURED", path, scan->rows + 2);
      goto out;
    }
    t_prev = t;
    t = v[0];
    /* The contact gate of docs/model.md, section 3: tip past A (x2 > x3) while the pawl blocks (y3 < 0). */
    bool contact = free_mode && v[3] > v[5] && v[9] < 0.0;
    /* From the last sample before to the first after: the shading covers the located episode. */
    if (contact && !in_contact) {
      if (scan->n_shaded < MAX_SHADED)
        scan->episode[scan->n_shaded][0] = scan->rows > 0 ? t_prev : t;
      else
        scan->n_shaded--; /* too many to draw one by one: the last span absorbs the rest */
    }
    if (!contact && in_contact) scan->episode[scan->n_shaded++][1] = t;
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
        /* enhanced text: the labels below write subscripts as x_2 and F_{ix} */
        DOCK_GNUPLOT_TERM "set grid\n"
        /* Below the plot the legend never hides a curve; the fixed bottom margin keeps it clear of the
           t label, which gnuplot 5.4's automatic margin does not. xfix ends the t axis at the run's end. */
        "set key below horizontal box\n"
        "set bmargin 7\n"
        "set autoscale xfix\n"
        "set xlabel 't [s]'\n",
        fp);
  /* Shading and the capture marker are objects of the t axis: they appear in every figure below. */
  for (int i = 0; i < scan->n_shaded; i++)
    fprintf(fp, "set object %d rect from %.17g, graph 0 to %.17g, graph 1 behind " CONTACT_STYLE "\n", i + 1, scan->episode[i][0],
            scan->episode[i][1]);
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

int dock_plot_render(const char *dir, dock_error *err)
{
  if (dir == NULL || dir[0] == '\0') return dock_fail(err, DOCK_ERR_BAD_PARAM, "plot: no output directory given");
  if (strlen(dir) > 1000) /* leaves room in the buffer below for the file name */
    return dock_fail(err, DOCK_ERR_BAD_PARAM, "plot: directory path too long: %.200s...", dir);
  char path[1100];
  snprintf(path, sizeof path, "%s/trajectory.csv", dir);
  plot_scan scan;
  int rc = scan_trajectory(path, &scan, err);
  if (rc != DOCK_OK) return rc;

  char *script = NULL;
  size_t len = 0;
  FILE *fp = open_memstream(&script, &len);
  if (fp == NULL) return dock_fail(err, DOCK_ERR_IO, "plot: out of memory");
  write_script(fp, &scan);
  bool bad = ferror(fp) != 0;
  if (fclose(fp) != 0 || bad) {
    free(script);
    return dock_fail(err, DOCK_ERR_IO, "plot: out of memory building the gnuplot script");
  }
  rc = dock_gnuplot_render(dir, script, FIGURES, N_FIGURES, err);
  free(script);
  return rc;
}
