/* What `flexvlm flutter` leaves behind: the results JSON (the contract of
 * docs/FLUTTER.md), V-g / V-f CSV tables, gnuplot plots (PNG + SVG), the
 * mode shapes and the flutter mode as ParaView series over one period, and
 * the one-line summary. */
#ifndef FLEXVLM_CLI_FLUTTER_WRITE_H
#define FLEXVLM_CLI_FLUTTER_WRITE_H

#include "flexvlm/flutter_analysis.h"

#include <stdio.h>

/* "flutter 137.2 m/s, 70.7 rad/s (11.25 Hz), mode 1+2; divergence 252.1 m/s;
 * criterion g crossing 0 with structural damping 0" and, when some humps
 * stayed below the criterion, the count and the lowest of them. */
void fvfl_flutter_summary(const fv_flutter_analysis *f, char *buf, size_t n);
/* The criterion the flutter point crossed: "g crossing 0.001" or "g crossing
 * 0 with structural damping 0.02". */
void fvfl_flutter_criterion(const fv_flutter_result *r, char *buf, size_t n);
/* Modes taking part in the flutter eigenvector with at least 10 % of its
 * kinetic energy, 1-based, ascending: "1+2". */
void fvfl_flutter_mode_label(const fv_flutter_result *r, char *buf, size_t n);
/* und may be NULL (no compare). Never half-written (fv_output_text); "-" = stdout. */
int fvfl_flutter_write_json(const char *path, const fv_case *c, const fv_flutter_analysis *f, const fv_flutter_analysis *und,
                              fv_error *err);
/* The same document as text (malloc'ed, free with free()). */
int fvfl_flutter_json(const fv_case *c, const fv_flutter_analysis *f, const fv_flutter_analysis *und, char **out,
                        fv_error *err);
/* DIR/<name>_vg.csv, _vf.csv, the plots DIR/<name>_vg.{png,svg}, _vf.{png,svg}
 * (gnuplot program given), the series DIR/<name>_mode<N>.pvd and
 * DIR/<name>_flutter_mode.pvd. */
int fvfl_flutter_write_files(const char *dir, const char *name, const fv_case *c, const fv_mesh *m,
                               const fv_flutter_analysis *f, const char *gnuplot, fv_error *err);

/* The V-g / V-f figure DIR/<name>_vgf.{png,svg} (script .gp beside it): V-g
 * above V-f on one speed axis, branches labelled by mode and wind-off
 * frequency, criterion, flutter point, divergence, weak humps; axes zoomed
 * to the useful band unless flutter.plot_damping / plot_frequency_hz. Also
 * written by fvfl_flutter_write_files. */
int fvfl_flutter_write_figure(const char *dir, const char *name, const fv_case *c, const fv_flutter_analysis *f,
                                const char *gnuplot, fv_error *err);
/* DIR/<name>_compare.{png,svg}: the deformed (or matched) analysis solid and
 * the undeformed one dashed on the same two panels, both flutter points. */
int fvfl_flutter_write_compare(const char *dir, const char *name, const fv_case *c, const fv_flutter_analysis *f,
                                 const fv_flutter_analysis *und, const char *gnuplot, fv_error *err);

#endif
