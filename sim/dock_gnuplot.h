/**
 * @file dock_gnuplot.h
 * @brief The one gnuplot runner: dock-sim's figures and dock-explore's studies both render here.
 *
 * gnuplot runs as a child process (fork/execvp, never a shell) with DIR as its working directory,
 * so a script names only fixed relative file names and no path ever needs quoting. The script
 * draws each figure NAME.png to NAME.png.tmp; the figures are renamed into place only after
 * gnuplot exited 0 and every one of them is a non-empty file. Otherwise the temporaries are
 * removed and the previous figures stay as they were: a reader never sees a half-drawn figure,
 * nor a mix of old and new ones.
 */
#ifndef DOCK_GNUPLOT_H
#define DOCK_GNUPLOT_H

#include "dock_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * gnuplot commands that choose the terminal into the gnuplot variable `term` (`set terminal
 * @term size W,H` uses it): pngcairo (antialiased lines, scalable fonts) when this gnuplot has it,
 * the plain gd png otherwise. DOCK_GNUPLOT_TERM keeps gnuplot's enhanced text (`x_2` is x with a
 * subscript 2); DOCK_GNUPLOT_TERM_PLAIN prints every label as written, so that a parameter's name
 * such as `k_ty` or `e_star` reads as the name the user typed.
 */
#define DOCK_GNUPLOT_TERM                                                                                   \
  "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n  term = \"pngcairo enhanced font 'sans,11' linewidth " \
  "1.5\"\n} else {\n  term = 'png enhanced'\n}\n"
#define DOCK_GNUPLOT_TERM_PLAIN                                                                               \
  "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n  term = \"pngcairo noenhanced font 'sans,11' linewidth " \
  "1.5\"\n} else {\n  term = 'png noenhanced'\n}\n"

/**
 * Render @p figures (@p n_figures names, without ".png") in @p dir from @p script, which must set
 * each figure's output to 'NAME.png.tmp'. The script is written to a file of its own in @p dir
 * (mkstemp: concurrent renders in one folder do not share it) and removed afterwards.
 * @return DOCK_OK; DOCK_ERR_BAD_PARAM (no folder, a path too long); DOCK_ERR_IO with @p err naming
 *         what failed: gnuplot not installed, its exit status or signal with its last line of
 *         output, a figure missing or empty, a file that could not be written or renamed.
 */
int dock_gnuplot_render(const char *dir, const char *script, const char *const *figures, int n_figures, dock_error *err);

#ifdef __cplusplus
}
#endif
#endif
