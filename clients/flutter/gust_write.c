/* See gust_write.h. */
#include "gust_write.h"
#include "fvplot.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int signs(const fv_case *c) { return c->gust.both_signs ? 2 : 1; }

static const char *const QLABEL[FV_GQ_N] = {"root shear [N]", "root bending [N m]", "root torque [N m]",
                                            "tip deflection [m]"};

void fvfl_gust_envelope_of(const fv_case *c, const fv_gust_analysis *g, fvfl_gust_envelope *e)
{
    for (int q = 0; q < FV_GQ_N; q++) {
        e->max[q] = e->min[q] = g->stat[q];
        e->H_max[q] = e->H_min[q] = NAN;
        for (int h = 0; h < g->n_gusts; h++)
            for (int s = 0; s < signs(c); s++) {
                const fv_gust_analysis_one *o = &g->gust[h];
                double hi = g->stat[q] + (s ? -o->min[q] : o->max[q]), lo = g->stat[q] + (s ? -o->max[q] : o->min[q]);
                if (hi > e->max[q] || isnan(e->H_max[q])) {
                    e->max[q] = fmax(hi, e->max[q]);
                    e->H_max[q] = o->H;
                }
                if (lo < e->min[q] || isnan(e->H_min[q])) {
                    e->min[q] = fmin(lo, e->min[q]);
                    e->H_min[q] = o->H;
                }
            }
    }
}

static void add_num(cJSON *o, const char *k, double v)
{
    if (isfinite(v))
        cJSON_AddNumberToObject(o, k, v);
    else
        cJSON_AddNullToObject(o, k);
}

static cJSON *quantities(const double *v)
{
    cJSON *o = cJSON_CreateObject();
    for (int q = 0; q < FV_GQ_N; q++)
        add_num(o, fv_gust_quantity_key[q], v[q]);
    return o;
}

static cJSON *analysis_json(const fv_case *c, const fv_gust_analysis *g)
{
    cJSON *r = cJSON_CreateObject();
    cJSON_AddBoolToObject(r, "deformed", g->deformed);
    cJSON_AddStringToObject(r, "aero", c->gust.aero == FV_FLUTTER_AERO_DLM ? "dlm" : "strip");
    add_num(r, "speed", g->speed);
    add_num(r, "density", g->density);
    add_num(r, "dynamic_pressure", g->q);
    add_num(r, "semichord", g->b_ref);
    add_num(r, "x_ref", g->x_ref);
    cJSON *fr = cJSON_AddArrayToObject(r, "mode_frequencies_hz");
    for (int i = 0; i < g->n_modes; i++)
        cJSON_AddItemToArray(fr, cJSON_CreateNumber(g->freq_hz[i]));
    cJSON *gr = cJSON_AddObjectToObject(r, "grid");
    add_num(gr, "dt", g->dt);
    cJSON_AddNumberToObject(gr, "samples", g->n);
    add_num(gr, "f_max_hz", 0.5 / g->dt);
    add_num(gr, "df_hz", 1.0 / (g->n * g->dt));
    cJSON_AddNumberToObject(gr, "reduced_frequencies", g->n_k);
    if (g->has_continuous)
        add_num(gr, "psd_step_hz", g->d_omega / (2.0 * 3.14159265358979323846));
    cJSON_AddItemToObject(r, "static", quantities(g->stat));
    if (c->gust.has_discrete) {
        cJSON *d = cJSON_AddArrayToObject(r, "discrete");
        for (int h = 0; h < g->n_gusts; h++)
            for (int s = 0; s < signs(c); s++) {
                const fv_gust_analysis_one *o = &g->gust[h];
                cJSON *e = cJSON_CreateObject();
                add_num(e, "H", o->H);
                add_num(e, "U_ds", o->U_ds);
                cJSON_AddNumberToObject(e, "sign", s ? -1 : 1);
                cJSON *inc = cJSON_AddObjectToObject(e, "incremental");
                for (int q = 0; q < FV_GQ_N; q++) {
                    cJSON *v = cJSON_AddObjectToObject(inc, fv_gust_quantity_key[q]);
                    add_num(v, "max", s ? -o->min[q] : o->max[q]);
                    add_num(v, "min", s ? -o->max[q] : o->min[q]);
                }
                cJSON_AddItemToArray(d, e);
            }
        fvfl_gust_envelope en;
        fvfl_gust_envelope_of(c, g, &en);
        cJSON *ej = cJSON_AddObjectToObject(r, "envelope");
        for (int q = 0; q < FV_GQ_N; q++) {
            cJSON *v = cJSON_AddObjectToObject(ej, fv_gust_quantity_key[q]);
            add_num(v, "max", en.max[q]);
            add_num(v, "min", en.min[q]);
            add_num(v, "H_max", en.H_max[q]);
            add_num(v, "H_min", en.H_min[q]);
        }
    }
    if (g->has_continuous) {
        cJSON *t = cJSON_AddObjectToObject(r, "continuous");
        add_num(t, "U_sigma", c->gust.U_sigma);
        add_num(t, "scale_length", c->gust.scale_length);
        cJSON_AddItemToObject(t, "A_bar", quantities(g->A_bar));
        cJSON_AddItemToObject(t, "N0", quantities(g->N0));
        cJSON *ds = cJSON_AddObjectToObject(t, "design");
        for (int q = 0; q < FV_GQ_N; q++) {
            cJSON *v = cJSON_AddObjectToObject(ds, fv_gust_quantity_key[q]);
            add_num(v, "max", g->stat[q] + c->gust.U_sigma * g->A_bar[q]);
            add_num(v, "min", g->stat[q] - c->gust.U_sigma * g->A_bar[q]);
        }
    }
    cJSON *tm = cJSON_AddObjectToObject(r, "seconds");
    add_num(tm, "total", g->seconds);
    add_num(tm, "setup", g->seconds_setup);
    add_num(tm, "table", g->seconds_table);
    add_num(tm, "discrete", g->seconds_discrete);
    add_num(tm, "continuous", g->seconds_continuous);
    return r;
}

int fvfl_gust_write_json(const char *path, const fv_case *c, const fv_gust_analysis *g, const fv_gust_analysis *und, fv_error *err)
{
    cJSON *root = analysis_json(c, g);
    cJSON_AddStringToObject(root, "case", c->name);
    cJSON_AddNumberToObject(root, "panels", g->n_panels);
    if (und)
        cJSON_AddItemToObject(root, "undeformed", analysis_json(c, und));
    char *text = cJSON_Print(root);
    cJSON_Delete(root);
    if (!text)
        return fv_fail(err, FV_ERR_NOMEM, "gust: JSON");
    size_t len = strlen(text);
    char *t2 = realloc(text, len + 2);
    int rc;
    if (!t2) {
        free(text);
        return fv_fail(err, FV_ERR_NOMEM, "gust: JSON");
    }
    t2[len] = '\n';
    t2[len + 1] = '\0';
    if (!strcmp(path, "-")) {
        fputs(t2, stdout);
        rc = fflush(stdout) ? fv_fail(err, FV_ERR_IO, "--json -: standard output") : FV_OK;
    } else
        rc = fv_output_text(path, t2, err);
    free(t2);
    return rc;
}


/* ---- files -------------------------------------------------------------------- */

static int write_csvs(const char *dir, const char *name, const fv_case *c, const fv_gust_analysis *g, fv_error *err)
{
    char path[1200];
    FILE *f;
    int rc;
    snprintf(path, sizeof path, "%s/%s_gust_time.csv", dir, name);
    if ((rc = fv_output_open(path, &f, err)))
        return rc;
    fprintf(f, "gust,H,sign,t,w");
    for (int q = 0; q < FV_GQ_N; q++)
        fprintf(f, ",d_%s", fv_gust_quantity_key[q]);
    for (int q = 0; q < FV_GQ_N; q++)
        fprintf(f, ",%s", fv_gust_quantity_key[q]);
    fputc('\n', f);
    for (int h = 0; h < g->n_gusts; h++)
        for (int s = 0; s < signs(c); s++) {
            const fv_gust_analysis_one *o = &g->gust[h];
            double sg = s ? -1.0 : 1.0;
            for (int t = 0; t < g->n_write; t++) {
                fprintf(f, "%d,%.6g,%d,%.9g,%.9g", h, o->H, (int)sg, t * g->dt, sg * o->w[t]);
                for (int q = 0; q < FV_GQ_N; q++)
                    fprintf(f, ",%.9g", sg * o->y[(size_t)t * FV_GQ_N + q]);
                for (int q = 0; q < FV_GQ_N; q++)
                    fprintf(f, ",%.9g", g->stat[q] + sg * o->y[(size_t)t * FV_GQ_N + q]);
                fputc('\n', f);
            }
        }
    if ((rc = fv_output_close(f, path, err)))
        return rc;
    snprintf(path, sizeof path, "%s/%s_gust_envelope.csv", dir, name);
    if ((rc = fv_output_open(path, &f, err)))
        return rc;
    fprintf(f, "H,U_ds");
    for (int q = 0; q < FV_GQ_N; q++)
        fprintf(f, ",%s_max,%s_min", fv_gust_quantity_key[q], fv_gust_quantity_key[q]);
    fputc('\n', f);
    for (int h = 0; h < g->n_gusts; h++) {
        const fv_gust_analysis_one *o = &g->gust[h];
        fprintf(f, "%.9g,%.9g", o->H, o->U_ds);
        for (int q = 0; q < FV_GQ_N; q++) {
            double hi = c->gust.both_signs ? fmax(o->max[q], -o->min[q]) : o->max[q];
            double lo = c->gust.both_signs ? fmin(o->min[q], -o->max[q]) : o->min[q];
            fprintf(f, ",%.9g,%.9g", g->stat[q] + hi, g->stat[q] + lo);
        }
        fputc('\n', f);
    }
    if ((rc = fv_output_close(f, path, err)))
        return rc;
    snprintf(path, sizeof path, "%s/%s_gust_stations.csv", dir, name);
    if ((rc = fv_output_open(path, &f, err)))
        return rc;
    fprintf(f, "station,y,shear_1g,bending_1g,torque_1g,shear_max,shear_min,bending_max,bending_min,torque_max,"
               "torque_min\n");
    for (int i = 0; i <= g->nb; i++) {
        fprintf(f, "%d,%.9g", i, g->station_y[i]);
        for (int q = 0; q < 3; q++)
            fprintf(f, ",%.9g", g->station_static[3 * i + q]);
        for (int q = 0; q < 3; q++) {
            double hi = 0.0, lo = 0.0;
            for (int h = 0; h < g->n_gusts; h++) {
                double mx = g->gust[h].station_max[3 * i + q], mn = g->gust[h].station_min[3 * i + q];
                hi = fmax(hi, c->gust.both_signs ? fmax(mx, -mn) : mx);
                lo = fmin(lo, c->gust.both_signs ? fmin(mn, -mx) : mn);
            }
            fprintf(f, ",%.9g,%.9g", g->station_static[3 * i + q] + hi, g->station_static[3 * i + q] + lo);
        }
        fputc('\n', f);
    }
    return fv_output_close(f, path, err);
}

static int render(const char *gnuplot, const char *path, fv_error *err)
{
    int rc = fvplot_run_gnuplot(gnuplot, path);
    if (rc != 0)
        return fv_fail(err, FV_ERR_EXTERNAL, "%s failed on %s (exit %d)%s", gnuplot, path, rc,
                       rc == 127 ? ": is gnuplot installed?" : "");
    return FV_OK;
}

/* The plots' data as gnuplot datablocks in the script ($G<h>: t and the
 * four incremental quantities of the positive gust, $C<h>: total root torque
 * and bending of both signs), at most about 400 points a gust: the CSV holds
 * every sample. */
static void datablocks(FILE *f, const fv_case *c, const fv_gust_analysis *g)
{
    int stride = g->n_write > 400 ? g->n_write / 400 : 1;
    for (int h = 0; h < g->n_gusts; h++) {
        const fv_gust_analysis_one *o = &g->gust[h];
        fprintf(f, "$G%d << EOD\n", h);
        for (int t = 0; t < g->n_write; t += stride) {
            fprintf(f, "%.6g", t * g->dt);
            for (int q = 0; q < FV_GQ_N; q++)
                fprintf(f, " %.6g", o->y[(size_t)t * FV_GQ_N + q]);
            fputc('\n', f);
        }
        fprintf(f, "EOD\n$C%d << EOD\n", h);
        for (int s = 0; s < signs(c); s++) {
            double sg = s ? -1.0 : 1.0;
            for (int t = 0; t < g->n_write; t += stride)
                fprintf(f, "%.6g %.6g\n", g->stat[FV_GQ_TORQUE] + sg * o->y[(size_t)t * FV_GQ_N + FV_GQ_TORQUE],
                        g->stat[FV_GQ_BENDING] + sg * o->y[(size_t)t * FV_GQ_N + FV_GQ_BENDING]);
            fputc('\n', f);
        }
        fprintf(f, "EOD\n");
    }
}

/* Gusts are ordered by H, so a graded colour (short: blue, long: red) lets
   the reader follow the gradient across curves; gnuplot's default cycle
   repeats after eight colours and gave two gusts one colour. */
static void gust_colour(int h, int n, char out[8])
{
    static const double stop[4][3] = {{0.13, 0.30, 0.72}, {0.10, 0.62, 0.62}, {0.90, 0.60, 0.10}, {0.75, 0.12, 0.12}};
    double s = n > 1 ? 3.0 * h / (n - 1) : 0.0;
    int i = s >= 3.0 ? 2 : (int)s;
    double w = s - i, rgb[3];
    for (int j = 0; j < 3; j++)
        rgb[j] = (1.0 - w) * stop[i][j] + w * stop[i + 1][j];
    snprintf(out, 8, "#%02x%02x%02x", (unsigned)(255 * rgb[0] + 0.5) & 255u, (unsigned)(255 * rgb[1] + 0.5) & 255u,
             (unsigned)(255 * rgb[2] + 0.5) & 255u);
}

/* time histories (positive gusts), envelope against H, root bending against torque */
static int write_plots(const char *dir, const char *name, const fv_case *c, const fv_gust_analysis *g, const char *gnuplot,
                       fv_error *err)
{
    char stem[300], path[1200], title[200];
    fvplot_title(name, title, sizeof title);
    const char *kinds[3] = {"time", "envelope", "correlated"};
    for (int p = 0; p < 3; p++) {
        snprintf(stem, sizeof stem, "%s_gust_%s", name, kinds[p]);
        snprintf(path, sizeof path, "%s/%s.gp", dir, stem);
        FILE *f;
        int rc = fv_output_open(path, &f, err);
        if (rc)
            return rc;
        if (p != 1)
            datablocks(f, c, g);
        for (int t = 0; t < 2; t++) {
            fvplot_terminal(f, t, dir, stem, 1200, p == 2 ? 800 : 900);
            fprintf(f, "set grid\nset key outside right\n");
            if (p < 2) {
                /* equal margins, so the four panels align */
                fprintf(f, "set lmargin 11\nset rmargin 3\nset multiplot layout 2,2 title \"%s: %s\"\n", title,
                        p ? "totals (1 g + gust) against the gust gradient" : "incremental loads, positive gusts");
                for (int q = 0; q < FV_GQ_N; q++) {
                    /* one legend, on the first panel */
                    fprintf(f, "%s", q == 0 ? (p ? "set key at graph 0.98, graph 0.8 right top\n" : "set key inside right top font ',9'\n")
                                            : q == 1 ? "unset key\n" : "");
                    fprintf(f, "set xlabel '%s'\nset ylabel '%s'\n", p ? "gradient H [m]" : "time [s]", QLABEL[q]);
                    if (p == 0) {
                        fprintf(f, "set datafile separator whitespace\nplot ");
                        for (int h = 0; h < g->n_gusts; h++) {
                            char col[8];
                            gust_colour(h, g->n_gusts, col);
                            fprintf(f, "%s$G%d using 1:%d with lines lw 1.5 lc rgb '%s' title 'H %.3g m'",
                                    h ? ", \\\n     " : "", h, 2 + q, col, g->gust[h].H);
                        }
                        fputc('\n', f);
                    } else
                        fprintf(f, "set datafile separator ','\nplot '%s/%s_gust_envelope.csv' every ::1 using 1:%d "
                                   "with linespoints title 'max', '' every ::1 using 1:%d with linespoints title 'min', "
                                   "%.9g with lines dashtype 2 title '1 g'\n",
                                dir, name, 3 + 2 * q, 4 + 2 * q, g->stat[q]);
                }
                fprintf(f, "unset multiplot\n");
            } else {
                fprintf(f, "set datafile separator whitespace\nset title \"%s: root bending against torque, every "
                           "gust (1 g + gust)\"\nset xlabel 'root torque [N m]'\nset ylabel 'root bending [N m]'\nplot ",
                        title);
                for (int h = 0; h < g->n_gusts; h++) {
                    char col[8];
                    gust_colour(h, g->n_gusts, col);
                    fprintf(f, "$C%d using 1:2 with lines lw 1.5 lc rgb '%s' title 'H %.3g m', \\\n     ", h, col,
                            g->gust[h].H);
                }
                fprintf(f, "'-' using 1:2 with points pointtype 7 pointsize 2 lc rgb 'black' title '1 g'\n%.9g %.9g\ne\n",
                        g->stat[FV_GQ_TORQUE], g->stat[FV_GQ_BENDING]);
            }
        }
        if ((rc = fv_output_close(f, path, err)) || (rc = render(gnuplot, path, err)))
            return rc;
    }
    return FV_OK;
}

static void summary(FILE *f, const char *label, const fv_case *c, const fv_gust_analysis *g)
{
    fprintf(f, "%s%s, %d modes (%.3g-%.3g Hz), %d panels, %s: %.2f s\n", label,
            g->deformed ? "about the static equilibrium" : "undeformed", g->n_modes, g->freq_hz[0],
            g->freq_hz[g->n_modes - 1], g->n_panels, c->gust.aero == FV_FLUTTER_AERO_DLM ? "doublet lattice" : "strip theory",
            g->seconds);
    if (c->gust.has_discrete) {
        fvfl_gust_envelope e;
        fvfl_gust_envelope_of(c, g, &e);
        for (int q = 0; q < FV_GQ_N; q++)
            fprintf(f, "  %-19s 1 g %+.5g, envelope %+.5g (H %.4g m) .. %+.5g (H %.4g m)\n", QLABEL[q], g->stat[q],
                    e.max[q], e.H_max[q], e.min[q], e.H_min[q]);
    }
    if (g->has_continuous)
        for (int q = 0; q < FV_GQ_N; q++)
            fprintf(f, "  %-19s A-bar %.5g per m/s, N0 %.4g Hz, design 1 g +- %.4g\n", QLABEL[q], g->A_bar[q],
                    g->N0[q], c->gust.U_sigma * g->A_bar[q]);
}

int fvfl_gust_plan_outputs(fv_output_plan *p, const char *out_dir, const fv_case *c, fv_error *err)
{
    static const char *const files[] = {"_gust_time.csv", "_gust_envelope.csv", "_gust_stations.csv",
                                        "_gust_time.gp", "_gust_time.png", "_gust_time.svg", "_gust_envelope.gp",
                                        "_gust_envelope.png", "_gust_envelope.svg", "_gust_correlated.gp",
                                        "_gust_correlated.png", "_gust_correlated.svg", NULL};
    char und[300];
    snprintf(und, sizeof und, "%s_undeformed", c->name);
    int rc = FV_OK;
    if (!(rc = fv_output_plan_add_dir(p, "--out", out_dir, err)) &&
        !(rc = fv_output_plan_add_files(p, "--out", out_dir, c->name, files, err)))
        rc = fv_output_plan_add_files(p, "--out", out_dir, und, files, err);
    return rc;
}

int fvfl_gust_deliver(const fvfl_gust_outputs *w, FILE *say, const fv_case *c, const fv_gust_analysis *g,
                        const fv_gust_analysis *und, fv_error *err)
{
    int rc = FV_OK, json_stdout = w->json_path && !strcmp(w->json_path, "-");
    if (rc == FV_OK) {
        summary(say, "", c, g);
        if (und) {
            summary(say, "", c, und);
            if (c->gust.has_discrete) {
                fvfl_gust_envelope a, b;
                fvfl_gust_envelope_of(c, g, &a);
                fvfl_gust_envelope_of(c, und, &b);
                fprintf(say, "  peak root bending deformed vs undeformed %+.2f %%\n", 100.0 * (a.max[1] / b.max[1] - 1.0));
            }
        }
    }
    if (rc == FV_OK && w->out_dir) {
        rc = write_csvs(w->out_dir, c->name, c, g, err);
        char name[200];
        snprintf(name, sizeof name, "%s_undeformed", c->name);
        if (rc == FV_OK && und)
            rc = write_csvs(w->out_dir, name, c, und, err);
        if (rc == FV_OK && c->gust.has_discrete) {
            fv_error pe;
            if (write_plots(w->out_dir, c->name, c, g, w->gnuplot, &pe) != FV_OK ||
                (und && write_plots(w->out_dir, name, c, und, w->gnuplot, &pe) != FV_OK))
                fprintf(stderr, "%s: warning: plots not made: %s\n", w->program, pe.msg);
        }
        if (rc == FV_OK && !w->quiet)
            fprintf(say, "  wrote %s/%s_gust_{time,envelope,stations}.csv and _gust_{time,envelope,correlated}.{png,svg}\n",
                    w->out_dir, c->name);
    }
    if (rc == FV_OK && w->json_path) {
        rc = fvfl_gust_write_json(w->json_path, c, g, und, err);
        if (rc == FV_OK && !w->quiet && !json_stdout)
            fprintf(say, "  wrote %s\n", w->json_path);
    }
    return rc;
}
