/* The span-load plot shows cl c / c_ref (the normalised load times the CL of
 * its iteration) so that rigid and flexible curves compare in magnitude:
 * the strip's lift per unit of its width (not its normal force, which a bent
 * strip has larger than its lift), against the spanwise station of the
 * undeformed wing, i.e. the strip's distance along the wing, so the area
 * under a curve is the semi-wing's lift / (q c_ref): a wing bent upwards
 * has its strips at smaller y, and plotted there the outer wing would seem
 * cut off next to the rigid curve. Both axes start at 0 so the whole
 * distribution down to the tip is in the frame, the legend sits inside the
 * frame where the loads are not (low, near the root), and runs with the same
 * rigid loading (several clients of one case) share one rigid curve.
 * gnuplot drives the drawing; we write the data blocks (one per run, with an
 * index gnuplot selects) and a script per plot, then run gnuplot on it. A
 * missing gnuplot is reported, not fatal for the monitor. */
#include "monitor_plot.h"

#include "fvplot.h"
#include "flexvlm/io.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *run_title(const mon_run *r, char *buf, size_t n)
{
    char raw[512];
    snprintf(raw, sizeof raw, "%s / %s", r->case_name, r->client_name);
    return fvplot_title(raw, buf, n);
}

/* Writes blocks(f, runs) to path: 0, or -1 when the file could not be
 * written. */
static int write_data(const mon_runs *runs, const char *path, void (*blocks)(FILE *f, const mon_runs *runs))
{
    FILE *f;
    fv_error err;
    if (fv_output_open(path, &f, &err) != FV_OK)
        return -1;
    blocks(f, runs);
    return fv_output_close(f, path, &err) == FV_OK ? 0 : -1;
}

/* Ends a gnuplot data block (two blank lines); a block of no rows gets the
 * row `empty` so that block indices stay aligned with the runs. */
static void end_block(FILE *f, int rows, const char *empty)
{
    if (rows == 0)
        fputs(empty, f);
    fprintf(f, "\n\n");
}

static void convergence_blocks(FILE *f, const mon_runs *runs)
{
    for (int i = 0; i < runs->n_runs; i++) {
        const mon_run *r = &runs->runs[i];
        fprintf(f, "# run %d: %s/%s\n# global_iteration increment iteration residual CL tip\n", i,
                r->case_name, r->client_name);
        int k = 0;
        for (int p = 0; p < r->n_points; p++) {
            const mon_point *pt = &r->points[p];
            if (pt->increment == 0 || !isfinite(pt->residual) || pt->residual <= 0)
                continue;
            fprintf(f, "%d %d %d %.9e %.9e %.9e\n", ++k, pt->increment, pt->iteration, pt->residual, pt->CL,
                    pt->tip_deflection);
        }
        end_block(f, k, "0 0 0 NaN NaN NaN\n");
    }
}

/* Index of the first run whose rigid span loading equals run i's (itself if
 * none before it does): identical rigid curves are drawn once. */
static int rigid_leader(const mon_runs *runs, int i)
{
    const mon_run *r = &runs->runs[i];
    for (int j = 0; j < i; j++) {
        const mon_run *q = &runs->runs[j];
        if (q->n_rigid != r->n_rigid || r->n_rigid == 0)
            continue;
        int same = 1;
        for (int s = 0; same && s < r->n_rigid; s++) {
            double a = r->rigid_load[s] * r->CL_rigid, b = q->rigid_load[s] * q->CL_rigid;
            same = fabs(r->rigid_y[s] - q->rigid_y[s]) <= 1e-9 * fabs(r->rigid_y[s]) + 1e-12 &&
                   fabs(a - b) <= 1e-9 * fabs(a) + 1e-12;
        }
        if (same)
            return j;
    }
    return i;
}

static void span_blocks(FILE *f, const mon_runs *runs)
{
    for (int i = 0; i < runs->n_runs; i++) {
        const mon_run *r = &runs->runs[i];
        /* The undeformed station of each strip, when the rigid solve of the
         * same run (same strips) was seen; else where the strip is now. */
        const double *y = r->n_rigid == r->n_strips ? r->rigid_y : r->strip_y;
        fprintf(f, "# run %d: %s/%s\n# y_undeformed cl*c/c_ref\n", i, r->case_name, r->client_name);
        for (int s = 0; s < r->n_strips; s++)
            fprintf(f, "%.9e %.9e\n", y[s], r->strip_load[s] * r->span_CL);
        end_block(f, r->n_strips, "NaN NaN\n");
    }
    /* Blocks n_runs.. hold the rigid span loading of each run (drawn only
     * for the first run of each group of equal ones). */
    for (int i = 0; i < runs->n_runs; i++) {
        const mon_run *r = &runs->runs[i];
        fprintf(f, "# run %d rigid\n", i);
        for (int s = 0; s < r->n_rigid; s++)
            fprintf(f, "%.9e %.9e\n", r->rigid_y[s], r->rigid_load[s] * r->CL_rigid);
        end_block(f, r->n_rigid, "NaN NaN\n");
    }
}

/* "rigid: A / x, B / y" for the runs sharing run i's rigid curve. */
static const char *rigid_title(const mon_runs *runs, int i, char *buf, size_t n)
{
    char raw[1024], one[512];
    size_t used = (size_t)snprintf(raw, sizeof raw, "rigid:");
    int k = 0;
    for (int j = i; j < runs->n_runs && used < sizeof raw; j++)
        if (rigid_leader(runs, j) == i) {
            snprintf(one, sizeof one, "%s / %s", runs->runs[j].case_name, runs->runs[j].client_name);
            used += (size_t)snprintf(raw + used, sizeof raw - used, "%s %s", k++ ? "," : "", one);
        }
    return fvplot_title(raw, buf, n);
}

static int write_script(const mon_runs *runs, const char *dir, const char *stem, const char *title,
                        const char *xlabel, const char *ylabel, int logy, const char *columns, int with_rigid)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.gp", dir, stem);
    FILE *f;
    fv_error err;
    if (fv_output_open(path, &f, &err) != FV_OK)
        return -1;
    for (int t = 0; t < 2; t++) {
        fvplot_terminal(f, t, dir, stem, 1000, 600);
        fprintf(f, "set title '%s'\nset xlabel '%s'\nset ylabel '%s'\nset grid\n", title, xlabel, ylabel);
        /* The span load is high at the root and falls to the tip: the
         * bottom left of the frame is free for the legend. */
        fprintf(f, with_rigid ? "set key inside left bottom opaque box\nset xrange [0:*]\nset yrange [0:*]\n"
                              : "set key outside right\n");
        fprintf(f, logy ? "set logscale y\nset format y '%%.0e'\n" : "unset logscale y\n");
        fprintf(f, "plot ");
        for (int i = 0; i < runs->n_runs; i++) {
            char buf[1024];
            fprintf(f, "%s'%s/%s.dat' index %d using %s with linespoints title \"%s\"", i ? ", \\\n     " : "",
                    dir, stem, i, columns, run_title(&runs->runs[i], buf, sizeof buf));
            if (with_rigid && runs->runs[i].n_rigid > 0 && rigid_leader(runs, i) == i)
                fprintf(f, ", \\\n     '%s/%s.dat' index %d using %s with lines dashtype 2 lw 2 title \"%s\"", dir,
                        stem, runs->n_runs + i, columns, rigid_title(runs, i, buf, sizeof buf));
        }
        fprintf(f, "\n");
    }
    return fv_output_close(f, path, &err) == FV_OK ? 0 : -1;
}

int mon_write_plots(const mon_runs *runs, const char *dir, const char *gnuplot, char *msg, size_t n)
{
    char path[1024];
    if (runs->n_runs == 0) {
        snprintf(msg, n, "no runs seen: nothing to plot");
        return 1;
    }
    snprintf(path, sizeof path, "%s/convergence.dat", dir);
    if (write_data(runs, path, convergence_blocks) != 0) {
        snprintf(msg, n, "cannot write %s", path);
        return -1;
    }
    snprintf(path, sizeof path, "%s/span_load.dat", dir);
    if (write_data(runs, path, span_blocks) != 0) {
        snprintf(msg, n, "cannot write %s", path);
        return -1;
    }
    if (write_script(runs, dir, "convergence", "Coupling residual", "iteration (all increments)",
                     "displacement residual [m]", 1, "1:4", 0) != 0 ||
        write_script(runs, dir, "span_load", "Span loading (latest iteration)", "y of the undeformed wing [m]",
                     "cl c / c_ref", 0, "1:2", 1) != 0) {
        snprintf(msg, n, "cannot write gnuplot scripts in %s", dir);
        return -1;
    }
    const char *stems[] = {"convergence", "span_load"};
    for (int i = 0; i < 2; i++) {
        snprintf(path, sizeof path, "%s/%s.gp", dir, stems[i]);
        if (fvplot_render(gnuplot, path, msg, n) != 0)
            return -1;
    }
    return 0;
}
