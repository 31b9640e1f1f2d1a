/* Plots of what the monitor saw, drawn by gnuplot (Debian gnuplot-nox):
 * residual history per run (log scale) and the latest span loading of each
 * run, each as PNG and SVG. */
#ifndef FLEXVLM_MONITOR_PLOT_H
#define FLEXVLM_MONITOR_PLOT_H

#include "monitor_runs.h"

/* Writes DIR/convergence.{dat,gp,png,svg} and DIR/span_load.{dat,gp,png,svg}.
 * Returns 0, 1 when there was nothing to plot, or -1 with a message in msg. */
int mon_write_plots(const mon_runs *runs, const char *dir, const char *gnuplot, char *msg, size_t n);

#endif
