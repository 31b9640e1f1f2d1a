/* Writers of `flexvlm flutter`. The mode series reuse the coupled run's VTK
 * series (one .vtp per frame, a .pvd listing them): a frame is the analysed
 * shape plus the mode's displacement at phase 2 pi t / T, scaled so that its
 * largest displacement is 10 % of the semi-span; the flutter mode is the
 * complex combination sum_j eta_j phi_j of the flutter eigenvector. */
#include "flutter_write.h"

#include "fvplot.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846
#define FRAMES 24

void fvfl_flutter_mode_label(const fv_flutter_result *r, char *buf, size_t n)
{
    buf[0] = '\0';
    size_t len = 0;
    for (int i = 0; r->participation && i < r->n_modes; i++)
        if (r->participation[i] >= 0.10 && len + 8 < n)
            len += (size_t)snprintf(buf + len, n - len, "%s%d", len ? "+" : "", i + 1);
    if (!buf[0])
        snprintf(buf, n, "%d", r->flutter_branch + 1);
}

void fvfl_flutter_criterion(const fv_flutter_result *r, char *buf, size_t n)
{
    if (r->criterion > 0.0)
        snprintf(buf, n, "g crossing %g", r->criterion);
    else if (r->weak_hump_limit > 0.0)
        snprintf(buf, n, "g crossing 0 with structural damping %g, closing humps of peak g < %g apart",
                 r->structural_damping, r->weak_hump_limit);
    else
        snprintf(buf, n, "g crossing 0 with structural damping %g", r->structural_damping);
}

/* The largest damping of branch b at the sweep speeds in [va, vb]. */
static double sampled_peak(const fv_flutter_result *r, int b, double va, double vb)
{
    double g = 0.0;
    for (int s = 0; s < r->n_speeds; s++)
        if (r->speed[s] >= va && r->speed[s] <= vb)
            g = fmax(g, r->damping[(size_t)b * r->n_speeds + s]);
    return g;
}

/* The offset that closes the flutter onset on its branch as a hump, or 0. */
static double flutter_hump_offset(const fv_flutter_result *r)
{
    for (int i = 0; r->has_flutter && i < r->n_crossings; i++) {
        const fv_flutter_crossing *c = &r->crossings[i];
        if (c->branch == r->flutter_branch && !c->rising && c->speed > r->flutter_speed)
            return c->speed;
    }
    return 0.0;
}

void fvfl_flutter_summary(const fv_flutter_analysis *f, char *buf, size_t n)
{
    const fv_flutter_result *r = &f->res;
    size_t len = 0;
    if (r->has_flutter) {
        char lab[64];
        fvfl_flutter_mode_label(r, lab, sizeof lab);
        len = (size_t)snprintf(buf, n, "flutter %.1f m/s, %.1f rad/s (%.2f Hz), mode %s", r->flutter_speed,
                               r->flutter_omega, r->flutter_omega / (2 * PI), lab);
    } else {
        len = (size_t)snprintf(buf, n, "no flutter in %.1f..%.1f m/s", r->speed[0], r->speed[r->n_speeds - 1]);
    }
    if (len < n)
        len += (size_t)snprintf(buf + len, n - len, r->has_divergence ? "; divergence %.1f m/s" : "; no divergence",
                                r->divergence_speed);
    char crit[192];
    fvfl_flutter_criterion(r, crit, sizeof crit);
    if (len < n)
        len += (size_t)snprintf(buf + len, n - len, "; criterion %s", crit);
    double off = r->criterion > 0.0 ? 0.0 : flutter_hump_offset(r);
    double peak = off > 0.0 ? sampled_peak(r, r->flutter_branch, r->flutter_speed, off) : 0.0;
    if (len < n && off > 0.0 && peak < 0.01)
        /* a faint hump taken as flutter by the default criterion: say so, and how to look past it */
        len += (size_t)snprintf(buf + len, n - len,
                                "; that onset is a hump of peak g %.2g closing at %.1f m/s (flutter.weak_hump_limit or "
                                "damping_threshold above it looks past it)",
                                peak, off);
    if (len < n && r->n_weak_humps > 0) {
        /* the lowest one in full: it is the one a reader would have taken for flutter */
        const fv_flutter_hump *h = &r->weak_humps[0];
        snprintf(buf + len, n - len, "; %d weak hump%s below it (mode %d: peak g %.2g at %.1f m/s, %.2f Hz%s)",
                 r->n_weak_humps, r->n_weak_humps > 1 ? "s" : "", h->branch + 1, h->peak_damping, h->speed,
                 h->omega / (2 * PI), r->n_weak_humps > 1 ? "; all in the JSON" : "");
    }
}

static cJSON *array_of(const double *v, int n, size_t stride)
{
    cJSON *a = cJSON_CreateArray();
    for (int i = 0; a && i < n; i++)
        cJSON_AddItemToArray(a, cJSON_CreateNumber(v[(size_t)i * stride]));
    return a;
}

static void add_nullable(cJSON *o, const char *key, int has, double v)
{
    if (has)
        cJSON_AddNumberToObject(o, key, v);
    else
        cJSON_AddNullToObject(o, key);
}

/* Every hump: an onset and the next offset of its branch, with the peak
 * damping sampled between them. */
static cJSON *humps_json(const fv_flutter_result *r)
{
    cJSON *hm = cJSON_CreateArray();
    for (int i = 0; i < r->n_crossings; i++) {
        const fv_flutter_crossing *c = &r->crossings[i];
        if (!c->rising)
            continue;
        for (int j = 0; j < r->n_crossings; j++) {
            const fv_flutter_crossing *d = &r->crossings[j];
            if (d->branch == c->branch && !d->rising && d->speed > c->speed) {
                cJSON *e = cJSON_CreateObject();
                cJSON_AddNumberToObject(e, "mode", c->branch + 1);
                cJSON_AddNumberToObject(e, "onset", c->speed);
                cJSON_AddNumberToObject(e, "offset", d->speed);
                cJSON_AddNumberToObject(e, "peak_damping", sampled_peak(r, c->branch, c->speed, d->speed));
                cJSON_AddItemToArray(hm, e);
                break;
            }
        }
    }
    return hm;
}

static cJSON *analysis_json(const fv_flutter_analysis *f)
{
    const fv_flutter_result *r = &f->res;
    cJSON *o = cJSON_CreateObject();
    char lab[64];
    fvfl_flutter_mode_label(r, lab, sizeof lab);
    add_nullable(o, "flutter_speed", r->has_flutter, r->flutter_speed);
    add_nullable(o, "flutter_frequency", r->has_flutter, r->flutter_omega);
    add_nullable(o, "flutter_frequency_hz", r->has_flutter, r->flutter_omega / (2 * PI));
    add_nullable(o, "flutter_mode", r->has_flutter, r->flutter_branch + 1);
    if (r->has_flutter) {
        cJSON_AddStringToObject(o, "flutter_mode_label", lab);
        cJSON_AddItemToObject(o, "flutter_participation", array_of(r->participation, r->n_modes, 1));
    } else {
        cJSON_AddNullToObject(o, "flutter_mode_label");
        cJSON_AddNullToObject(o, "flutter_participation");
    }
    add_nullable(o, "flutter_reduced_frequency", r->has_flutter, r->flutter_k);
    add_nullable(o, "flutter_dynamic_pressure", r->has_flutter, r->flutter_q);
    add_nullable(o, "divergence_speed", r->has_divergence, r->divergence_speed);
    add_nullable(o, "divergence_dynamic_pressure", r->has_divergence, r->divergence_q);
    cJSON *modes = cJSON_AddArrayToObject(o, "modes");
    for (int i = 0; i < f->modes.n_modes; i++) {
        cJSON *e = cJSON_CreateObject();
        cJSON_AddNumberToObject(e, "frequency_rad_s", f->modes.omega[i]);
        cJSON_AddNumberToObject(e, "frequency_hz", f->modes.omega[i] / (2 * PI));
        cJSON_AddNumberToObject(e, "generalized_mass", f->modes.gen_mass[i]);
        cJSON_AddItemToArray(modes, e);
    }
    cJSON *br = cJSON_AddArrayToObject(o, "branches");
    for (int b = 0; b < r->n_modes; b++) {
        cJSON *e = cJSON_CreateObject();
        cJSON_AddNumberToObject(e, "mode", b + 1);
        cJSON_AddItemToObject(e, "speed", array_of(r->speed, r->n_speeds, 1));
        cJSON_AddItemToObject(e, "damping", array_of(r->damping + (size_t)b * r->n_speeds, r->n_speeds, 1));
        cJSON_AddItemToObject(e, "frequency", array_of(r->omega + (size_t)b * r->n_speeds, r->n_speeds, 1));
        cJSON *hz = cJSON_CreateArray();
        for (int s = 0; s < r->n_speeds; s++)
            cJSON_AddItemToArray(hz, cJSON_CreateNumber(r->omega[(size_t)b * r->n_speeds + s] / (2 * PI)));
        cJSON_AddItemToObject(e, "frequency_hz", hz);
        cJSON_AddItemToArray(br, e);
    }
    /* every damping zero crossing; a hump is an onset followed by an offset */
    cJSON *cr = cJSON_AddArrayToObject(o, "crossings");
    for (int i = 0; i < r->n_crossings; i++) {
        const fv_flutter_crossing *c = &r->crossings[i];
        cJSON *e = cJSON_CreateObject();
        cJSON_AddNumberToObject(e, "mode", c->branch + 1);
        cJSON_AddStringToObject(e, "type", c->rising ? "onset" : "offset");
        cJSON_AddNumberToObject(e, "speed", c->speed);
        cJSON_AddNumberToObject(e, "frequency", c->omega);
        cJSON_AddNumberToObject(e, "frequency_hz", c->omega / (2 * PI));
        cJSON_AddItemToArray(cr, e);
    }
    char crit[192];
    fvfl_flutter_criterion(r, crit, sizeof crit);
    cJSON_AddStringToObject(o, "criterion", crit);
    cJSON_AddNumberToObject(o, "criterion_damping", r->criterion);
    /* humps whose damping turned positive but peaked below the criterion */
    cJSON *wh = cJSON_AddArrayToObject(o, "weak_humps");
    for (int i = 0; i < r->n_weak_humps; i++) {
        const fv_flutter_hump *h = &r->weak_humps[i];
        cJSON *e = cJSON_CreateObject();
        cJSON_AddNumberToObject(e, "mode", h->branch + 1);
        cJSON_AddNumberToObject(e, "peak_damping", h->peak_damping);
        cJSON_AddNumberToObject(e, "speed", h->speed);
        cJSON_AddNumberToObject(e, "frequency", h->omega);
        cJSON_AddNumberToObject(e, "frequency_hz", h->omega / (2 * PI));
        add_nullable(e, "onset", h->onset > 0.0, h->onset);
        add_nullable(e, "offset", h->offset > 0.0, h->offset);
        cJSON_AddItemToArray(wh, e);
    }
    cJSON_AddItemToObject(o, "humps", humps_json(r));
    if (f->has_static) {
        cJSON *st = cJSON_AddObjectToObject(o, "static");
        cJSON_AddNumberToObject(st, "speed", f->static_speed);
        cJSON_AddItemToObject(st, "tip_displacement", array_of(f->tip, 3, 1));
        cJSON_AddNumberToObject(st, "CL", f->CL);
    }
    cJSON_AddNumberToObject(o, "unconverged_roots", r->unconverged_roots);
    cJSON_AddNumberToObject(o, "repaired_roots", r->repaired_roots);
    cJSON_AddNumberToObject(o, "seconds", f->seconds);
    return o;
}

int fvfl_flutter_json(const fv_case *c, const fv_flutter_analysis *f, const fv_flutter_analysis *und, char **out,
                        fv_error *err)
{
    *out = NULL;
    cJSON *o = analysis_json(f);
    if (!o)
        return fv_fail(err, FV_ERR_NOMEM, "flutter JSON");
    cJSON_AddStringToObject(o, "case", c->name);
    cJSON_AddStringToObject(o, "aero", c->flutter.aero == FV_FLUTTER_AERO_DLM ? "dlm" : "strip");
    cJSON_AddStringToObject(o, "method", c->flutter.method == 1 ? "g" : "pk");
    cJSON_AddBoolToObject(o, "deformed", f->deformed);
    cJSON_AddBoolToObject(o, "matched", f->matched);
    cJSON_AddBoolToObject(o, "prestress", c->flutter.prestress);
    cJSON_AddNumberToObject(o, "density", c->flutter.density > 0 ? c->flutter.density : c->flow.density);
    cJSON_AddNumberToObject(o, "semichord", f->gaf.b_ref);
    cJSON_AddNumberToObject(o, "mach", f->gaf.mach);
    cJSON_AddNumberToObject(o, "structural_damping", c->flutter.structural_damping);
    cJSON_AddNumberToObject(o, "damping_threshold", c->flutter.damping_threshold);
    cJSON_AddNumberToObject(o, "weak_hump_limit", c->flutter.weak_hump_limit);
    cJSON_AddItemToObject(o, "reduced_frequencies", array_of(f->gaf.k, f->gaf.n_k, 1));
    char line[512];
    fvfl_flutter_summary(f, line, sizeof line);
    cJSON_AddStringToObject(o, "summary", line);
    if (und) {
        cJSON *u = analysis_json(und);
        fvfl_flutter_summary(und, line, sizeof line);
        cJSON_AddStringToObject(u, "summary", line);
        cJSON_AddItemToObject(o, "undeformed", u);
    }
    *out = cJSON_Print(o);
    cJSON_Delete(o);
    return *out ? FV_OK : fv_fail(err, FV_ERR_NOMEM, "flutter JSON");
}

int fvfl_flutter_write_json(const char *path, const fv_case *c, const fv_flutter_analysis *f, const fv_flutter_analysis *und,
                              fv_error *err)
{
    char *text;
    int rc = fvfl_flutter_json(c, f, und, &text, err);
    if (rc == FV_OK)
        rc = fv_output_text(path, text, err);
    free(text);
    return rc;
}

static int write_table(const char *path, const fv_flutter_result *r, int hz, fv_error *err)
{
    FILE *f;
    int rc = fv_output_open(path, &f, err);
    if (rc)
        return rc;
    fprintf(f, "speed");
    for (int b = 0; b < r->n_modes; b++)
        fprintf(f, hz ? ",mode%d_frequency_hz" : ",mode%d_damping", b + 1);
    fputc('\n', f);
    for (int s = 0; s < r->n_speeds; s++) {
        fprintf(f, "%.9g", r->speed[s]);
        for (int b = 0; b < r->n_modes; b++) {
            double v = hz ? r->omega[(size_t)b * r->n_speeds + s] / (2 * PI) : r->damping[(size_t)b * r->n_speeds + s];
            fprintf(f, ",%.9g", v);
        }
        fputc('\n', f);
    }
    return fv_output_close(f, path, err);
}

/* gnuplot on the script at path, its failure said */
static int render(const char *gnuplot, const char *path, fv_error *err)
{
    char msg[FV_ERROR_MSG_LEN];
    return fvplot_render(gnuplot, path, msg, sizeof msg) ? fv_fail(err, FV_ERR_EXTERNAL, "%s", msg) : FV_OK;
}

static int write_plot(const char *dir, const char *name, const fv_flutter_result *r, int hz, const char *gnuplot,
                      fv_error *err)
{
    char stem[256], path[1100], title[160];
    snprintf(stem, sizeof stem, "%s_%s", name, hz ? "vf" : "vg");
    snprintf(path, sizeof path, "%s/%s.gp", dir, stem);
    FILE *f;
    int rc = fv_output_open(path, &f, err);
    if (rc)
        return rc;
    fvplot_title(name, title, sizeof title);
    for (int t = 0; t < 2; t++) {
        fvplot_terminal(f, t, dir, stem, 1000, 600);
        fprintf(f, "set datafile separator ','\nset title \"%s: %s\"\nset xlabel 'speed [m/s]'\nset ylabel '%s'\n"
                   "set grid\nset key outside right\nunset arrow\nunset label\n",
                title, hz ? "V-f" : "V-g", hz ? "frequency [Hz]" : "damping g");
        if (!hz)
            fprintf(f, "set yrange [*:*]\n");
        if (r->has_flutter) {
            double y = hz ? r->flutter_omega / (2 * PI) : 0.0;
            fprintf(f, "set label 1 'flutter %.4g m/s' at %.9g,%.9g offset 1,1\n", r->flutter_speed, r->flutter_speed, y);
            fprintf(f, "set arrow 1 from %.9g, graph 0 to %.9g, graph 1 nohead dashtype 2 lc rgb 'red'\n",
                    r->flutter_speed, r->flutter_speed);
        }
        fprintf(f, "plot ");
        for (int b = 0; b < r->n_modes; b++)
            fprintf(f, "%s'%s/%s.csv' using 1:%d every ::1 with linespoints title 'mode %d'", b ? ", \\\n     " : "", dir,
                    stem, b + 2, b + 1);
        if (r->has_flutter)
            fprintf(f, ", \\\n     '-' using 1:2 with points pointtype 7 pointsize 2 lc rgb 'red' title 'flutter'\n"
                       "%.9g,%.9g\ne\n",
                    r->flutter_speed, hz ? r->flutter_omega / (2 * PI) : 0.0);
        else
            fputc('\n', f);
    }
    if ((rc = fv_output_close(f, path, err)))
        return rc;
    return render(gnuplot, path, err);
}

/* ---- The V-g / V-f figure ------------------------------------------------
 * What a flutter engineer reads: V-g above V-f on one speed axis, every
 * branch in one colour on both panels and named by its mode and wind-off
 * frequency, the criterion line, the flutter point (marker on its branch and
 * a line through both panels) and the divergence speed (a line, or a note
 * when it lies beyond the sweep). Damping and frequency axes are zoomed to
 * the useful band unless the case gives flutter.plot_damping /
 * plot_frequency_hz: large negative g of well-damped modes and high modes
 * far above the flutter frequency would squash the crossing into a line. */

static const char *const COLOURS[] = { "#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b",
                                       "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#000080" };
#define N_COLOURS (int)(sizeof COLOURS / sizeof COLOURS[0])

/* a sample of a branch that oscillates (zero-frequency roots have no g on
 * the V-g scale of the others) */
static int oscillating(const fv_flutter_result *r, int b, int s)
{
    return r->k[(size_t)b * r->n_speeds + s] > 1e-6;
}

/* Damping band: up to the largest g (at most 0.5, at least 1.5 x the
 * criterion), down to 1.5 x that (at least 0.1) or the lowest g. */
static void damping_band(const fv_flutter_result *const *rs, int nr, double *lo, double *hi)
{
    double gmin = INFINITY, gmax = -INFINITY;
    for (int a = 0; a < nr; a++)
        for (int b = 0; b < rs[a]->n_modes; b++)
            for (int s = 0; s < rs[a]->n_speeds; s++)
                if (oscillating(rs[a], b, s)) {
                    double g = rs[a]->damping[(size_t)b * rs[a]->n_speeds + s];
                    gmin = fmin(gmin, g);
                    gmax = fmax(gmax, g);
                }
    if (!isfinite(gmin)) {
        *lo = -0.1;
        *hi = 0.1;
        return;
    }
    double h = fmin(gmax, 0.5), crit = 0.0;
    for (int a = 0; a < nr; a++)
        crit = fmax(crit, rs[a]->criterion);
    h = fmax(h, 1.5 * crit);
    double l = fmax(gmin, -fmax(0.1, 1.5 * fabs(h)));
    if (h <= 0.0)
        h = 0.1 * fabs(l); /* all stable: keep g = 0 in view */
    double pad = 0.06 * (h - l);
    *lo = l - pad;
    *hi = h + pad;
}

/* The frequency a branch is named by: its structural mode's (wind-off); in
 * a matched sweep the structure changes with speed and the mode is the one
 * the branch starts from at the first speed, so its frequency there. */
static double wind_off_hz(const fv_flutter_analysis *f, int b)
{
    if (f->matched)
        return f->res.omega[(size_t)b * f->res.n_speeds] / (2 * PI);
    return b < f->modes.n_modes ? f->modes.omega[b] / (2 * PI) : 0.0;
}

/* Frequency band [Hz]: from 0 to the larger of 2.5 x the flutter frequency
 * and 1.15 x the wind-off frequency of the mode above those taking part in
 * it (all branches without flutter), at most the highest branch. */
static void frequency_band(const fv_flutter_analysis *const *fs, int nr, double *lo, double *hi)
{
    double fmax_all = 0.0, top = 0.0;
    int any = 0;
    for (int a = 0; a < nr; a++) {
        const fv_flutter_result *r = &fs[a]->res;
        for (size_t e = 0; e < (size_t)r->n_modes * r->n_speeds; e++)
            fmax_all = fmax(fmax_all, r->omega[e] / (2 * PI));
        if (!r->has_flutter)
            continue;
        any = 1;
        top = fmax(top, 2.5 * r->flutter_omega / (2 * PI));
        int last = r->flutter_branch;
        for (int i = 0; i < r->n_modes; i++)
            if (r->participation && r->participation[i] >= 0.10 && i > last)
                last = i;
        /* the next mode above those that flutter, so that a reader sees what
         * the flutter frequency lies between */
        if (last + 1 < r->n_modes)
            top = fmax(top, 1.15 * wind_off_hz(fs[a], last + 1));
    }
    *lo = 0.0;
    *hi = 1.04 * (any ? fmin(top, fmax_all) : fmax_all);
    if (!(*hi > 0.0))
        *hi = 1.0;
}

/* marks of one analysis on the current panel: flutter line, label, divergence */
static void marks(FILE *f, const fv_flutter_result *r, int panel, double x1, const char *tag, const char *dt, int a)
{
    int id = 10 + 10 * a;
    char lab[64];
    fvfl_flutter_mode_label(r, lab, sizeof lab);
    if (r->has_flutter) {
        fprintf(f, "set arrow %d from %.9g, graph 0 to %.9g, graph 1 nohead dashtype %s lw 1.5 lc rgb '#d62728'\n", id,
                r->flutter_speed, r->flutter_speed, dt);
        if (panel == 0)
            fprintf(f, "set label %d \"%sflutter %.1f m/s, %.2f Hz\\nbranch %d, mode%s %s\" at %.9g, graph %.2f "
                       "offset 0.6,0 tc rgb '#d62728'\n",
                    id, tag, r->flutter_speed, r->flutter_omega / (2 * PI), r->flutter_branch + 1,
                    strchr(lab, '+') ? "s" : "", lab, r->flutter_speed,
                    0.94 - 0.13 * a);
    }
    if (r->has_divergence && r->divergence_speed <= x1) {
        fprintf(f, "set arrow %d from %.9g, graph 0 to %.9g, graph 1 nohead dashtype 3 lw 1.5 lc rgb '#6a3d9a'\n",
                id + 1, r->divergence_speed, r->divergence_speed);
        if (panel == 0)
            fprintf(f, "set label %d \"%sdivergence %.1f m/s\" at %.9g, graph %.2f right offset -0.6,0 tc rgb '#6a3d9a'\n",
                    id + 1, tag, r->divergence_speed, r->divergence_speed, 0.05 + 0.07 * a);
    } else if (panel == 0) {
        char what[96];
        if (r->has_divergence)
            snprintf(what, sizeof what, "divergence %.1f m/s, beyond the range", r->divergence_speed);
        else
            snprintf(what, sizeof what, "no divergence");
        fprintf(f, "set label %d \"%s%s\" at graph 0.99, graph %.2f right tc rgb '#6a3d9a'\n", id + 1, tag, what,
                0.05 + 0.07 * a);
    }
}

/* Analysis a as the datablock $Ra: speed, the n dampings (NaN where the root
 * does not oscillate: a zero-frequency root's rate is not a g), the n
 * frequencies [Hz]. */
static void datablock(FILE *f, int a, const fv_flutter_result *r)
{
    fprintf(f, "$R%d << EOD\n", a);
    for (int s = 0; s < r->n_speeds; s++) {
        fprintf(f, "%.9g", r->speed[s]);
        for (int b = 0; b < r->n_modes; b++) {
            if (oscillating(r, b, s))
                fprintf(f, " %.9g", r->damping[(size_t)b * r->n_speeds + s]);
            else
                fprintf(f, " NaN");
        }
        for (int b = 0; b < r->n_modes; b++)
            fprintf(f, " %.9g", r->omega[(size_t)b * r->n_speeds + s] / (2 * PI));
        fputc('\n', f);
    }
    fprintf(f, "EOD\n");
}

/* The figure DIR/STEM.png|.svg (script DIR/STEM.gp, data inside it) of nr
 * analyses: 1, or 2 (fs[0] solid, fs[1] dashed, both in the mode colours; the
 * key gives both wind-off frequencies), tags naming them in labels. */
/* The labels of a panel (0 damping, 1 frequency) beside the branches of
 * r: its weak humps, the branches above the frequency range, the mode
 * numbers at the right end where they are in view. */
static void branch_labels(FILE *f, const fv_flutter_result *r, int panel, int n, double x0, double x1, double glo,
                          double ghi, double flo, double fhi)
{
    /* weak humps: an open triangle at the peak, its g written */
    for (int h = 0; panel == 0 && h < r->n_weak_humps; h++) {
        const fv_flutter_hump *wh = &r->weak_humps[h];
        /* written towards the middle of the panel, where it has room */
        int left = wh->speed > 0.5 * (x0 + x1);
        fprintf(f, "set label %d 'weak hump, mode %d: peak g %.2g' at %.9g, %.9g %s point pt 8 ps 1.5 offset %s,0.8 "
                   "tc rgb '%s'\n",
                60 + h, wh->branch + 1, wh->peak_damping, wh->speed, wh->peak_damping, left ? "right" : "left",
                left ? "-0.8" : "0.8", COLOURS[wh->branch % N_COLOURS]);
    }
    if (panel == 1) {
        int above = 0;
        for (int b = 0; b < n; b++) {
            int all = 1;
            for (int s2 = 0; s2 < r->n_speeds; s2++)
                all &= r->omega[(size_t)b * r->n_speeds + s2] / (2 * PI) > fhi;
            above += all;
        }
        if (above)
            fprintf(f, "set label 3 '%d branch%s above %.3g Hz not shown (flutter.plot_frequency_hz)' at graph 0.99, "
                       "graph 0.96 right tc rgb '#555555'\n",
                    above, above > 1 ? "es" : "", fhi);
    }
    /* mode numbers at the right end of each branch, where it is in view */
    for (int b = 0; b < n; b++) {
        int s = r->n_speeds - 1;
        double y = panel == 0 ? r->damping[(size_t)b * r->n_speeds + s]
                              : r->omega[(size_t)b * r->n_speeds + s] / (2 * PI);
        if (y > (panel ? flo : glo) && y < (panel ? fhi : ghi) && (panel || oscillating(r, b, s)))
            fprintf(f, "set label %d '%d' at %.9g, %.9g offset 0.5,0 tc rgb '%s'\n", 100 + b, b + 1, x1, y,
                    COLOURS[b % N_COLOURS]);
    }
}

/* The plot command of a panel: every branch of the nr runs (the first
 * solid, the undeformed one dashed) and their flutter points. */
static void plot_branches(FILE *f, const fv_flutter_analysis *const *fs, const fv_flutter_result *const *rs, int nr,
                          int panel, int n)
{
    fprintf(f, "plot ");
    for (int a = nr - 1; a >= 0; a--)
        for (int b = 0; b < n; b++) {
            int hot = rs[a]->has_flutter && rs[a]->flutter_branch == b;
            char key[96];
            if (a == 0 && nr > 1)
                snprintf(key, sizeof key, "mode %d (%.3g / %.3g Hz)%s", b + 1, wind_off_hz(fs[0], b),
                         wind_off_hz(fs[1], b), hot ? ", flutters" : "");
            else if (a == 0)
                snprintf(key, sizeof key, "mode %d (%.3g Hz)%s", b + 1, wind_off_hz(fs[0], b),
                         hot ? ", flutters" : "");
            else
                snprintf(key, sizeof key, "%s", b == 0 ? "undeformed (dashed)" : "");
            fprintf(f, "%s$R%d using 1:%d with linespoints lw %g pt 7 ps %g dashtype %s lc rgb '%s' title '%s'",
                    a == nr - 1 && b == 0 ? "" : ", \\\n     ", a, 2 + b + (panel ? n : 0), hot ? 3.0 : 1.5,
                    a ? 0.3 : 0.45, a ? "(8,6)" : "1", COLOURS[b % N_COLOURS], key);
        }
    /* the flutter points */
    for (int a = 0; a < nr; a++)
        if (rs[a]->has_flutter)
            fprintf(f, ", \\\n     '+' using (%.9g):(%.9g) every ::0::0 with points pt %d ps 2.2 lw 2 lc rgb "
                       "'#d62728' title '%s'",
                    rs[a]->flutter_speed, panel ? rs[a]->flutter_omega / (2 * PI) : rs[a]->criterion,
                    a ? 6 : 7, a ? "" : "flutter point");
    fputc('\n', f);
}

static int write_vgf(const char *dir, const char *stem, const char *title, const fv_case *c,
                     const fv_flutter_analysis *const *fs, const char *const *tags, int nr, const char *gnuplot,
                     fv_error *err)
{
    char path[1100];
    snprintf(path, sizeof path, "%s/%s.gp", dir, stem);
    FILE *f;
    int rc = fv_output_open(path, &f, err);
    if (rc)
        return rc;
    const fv_flutter_result *rs[2] = { &fs[0]->res, nr > 1 ? &fs[1]->res : NULL };
    double glo, ghi, flo, fhi, x0 = rs[0]->speed[0], x1 = rs[0]->speed[rs[0]->n_speeds - 1];
    damping_band(rs, nr, &glo, &ghi);
    frequency_band(fs, nr, &flo, &fhi);
    if (c->flutter.plot_damping[0] < c->flutter.plot_damping[1]) {
        glo = c->flutter.plot_damping[0];
        ghi = c->flutter.plot_damping[1];
    }
    if (c->flutter.plot_frequency_hz[0] < c->flutter.plot_frequency_hz[1]) {
        flo = c->flutter.plot_frequency_hz[0];
        fhi = c->flutter.plot_frequency_hz[1];
    }
    for (int a = 0; a < nr; a++)
        datablock(f, a, rs[a]);
    int n = rs[0]->n_modes;
    for (int t = 0; t < 2; t++) {
        fvplot_terminal(f, t, dir, stem, 1350, 1000);
        fprintf(f, "set multiplot title \"%s\"\nset grid\nset lmargin at screen 0.075\nset rmargin at screen 0.72\n"
                   "set xrange [%.9g:%.9g]\nset key at screen 0.745, screen 0.93 left top Left reverse samplen 2.5\n",
                title, x0, x1);
        for (int panel = 0; panel < 2; panel++) {
            fprintf(f, "unset arrow\nunset label\n");
            if (panel == 0)
                fprintf(f, "set tmargin at screen 0.93\nset bmargin at screen 0.52\nset format x ''\nunset xlabel\n"
                           "set ylabel 'damping g'\nset yrange [%.9g:%.9g]\n"
                           "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lw 1 lc rgb 'black'\n",
                        glo, ghi);
            else
                fprintf(f, "set tmargin at screen 0.50\nset bmargin at screen 0.08\nset format x '%%g'\n"
                           "set xlabel 'speed [m/s]'\nset ylabel 'frequency [Hz]'\nset yrange [%.9g:%.9g]\nunset key\n",
                        flo, fhi);
            if (panel == 0 && rs[0]->criterion > 0.0)
                fprintf(f, "set arrow 2 from graph 0, first %.9g to graph 1, first %.9g nohead dashtype 2 lc rgb "
                           "'#d62728'\nset label 2 'criterion g = %g' at graph 0.01, first %.9g offset 0,0.6 "
                           "tc rgb '#d62728'\n",
                        rs[0]->criterion, rs[0]->criterion, rs[0]->criterion, rs[0]->criterion);
            for (int a = 0; a < nr; a++)
                marks(f, rs[a], panel, x1, nr > 1 ? tags[a] : "", a ? "4" : "2", a);
            branch_labels(f, rs[0], panel, n, x0, x1, glo, ghi, flo, fhi);
            plot_branches(f, fs, rs, nr, panel, n);
        }
        fprintf(f, "unset multiplot\n");
    }
    if ((rc = fv_output_close(f, path, err)))
        return rc;
    return render(gnuplot, path, err);
}

static void figure_title(const fv_case *c, const fv_flutter_analysis *f, const char *what, char *buf, size_t n)
{
    char name[160], crit[192];
    fvplot_title(c->name, name, sizeof name);
    fvfl_flutter_criterion(&f->res, crit, sizeof crit);
    /* a title longer than the figure's width is cut, not refused */
    if (snprintf(buf, n, "%s: %s\\n%s, %s; criterion %s", name, what, c->flutter.method == 1 ? "g-method" : "p-k",
                 c->flutter.aero == FV_FLUTTER_AERO_DLM ? "doublet lattice" : "strip theory", crit) >= (int)n)
        buf[n - 1] = '\0';
}

int fvfl_flutter_write_figure(const char *dir, const char *name, const fv_case *c, const fv_flutter_analysis *f,
                                const char *gnuplot, fv_error *err)
{
    char stem[300], title[400];
    snprintf(stem, sizeof stem, "%s_vgf", name);
    figure_title(c, f, f->matched ? "matched V-g / V-f" : f->deformed ? "deformed V-g / V-f" : "V-g / V-f", title,
                 sizeof title);
    const fv_flutter_analysis *fs[1] = { f };
    const char *tags[1] = { "" };
    return write_vgf(dir, stem, title, c, fs, tags, 1, gnuplot, err);
}

int fvfl_flutter_write_compare(const char *dir, const char *name, const fv_case *c, const fv_flutter_analysis *f,
                                 const fv_flutter_analysis *und, const char *gnuplot, fv_error *err)
{
    char stem[300], title[400], what[160];
    snprintf(stem, sizeof stem, "%s_compare", name);
    const char *state = f->matched ? "matched" : "deformed";
    if (f->res.has_flutter && und->res.has_flutter)
        snprintf(what, sizeof what, "%s (solid) vs undeformed (dashed): flutter %.1f -> %.1f m/s (%+.1f %%)", state,
                 und->res.flutter_speed, f->res.flutter_speed,
                 100.0 * (f->res.flutter_speed / und->res.flutter_speed - 1.0));
    else
        snprintf(what, sizeof what, "%s (solid) vs undeformed (dashed)", state);
    figure_title(c, f, what, title, sizeof title);
    const fv_flutter_analysis *fs[2] = { f, und };
    const char *tags[2] = { "", "undeformed: " };
    char tag0[32];
    snprintf(tag0, sizeof tag0, "%s: ", state);
    tags[0] = tag0;
    return write_vgf(dir, stem, title, c, fs, tags, 2, gnuplot, err);
}

/* One period of a (complex) nodal displacement field as a VTK series. */
static int write_series(const char *dir, const char *base, const fv_mesh *m, const double *xyz0, const double *re,
                        const double *im, double semi_span, fv_error *err)
{
    int nn = m->n_nodes;
    double amp = 0.0;
    for (int k = 0; k < nn; k++)
        amp = fmax(amp, sqrt(re[3 * k] * re[3 * k] + re[3 * k + 1] * re[3 * k + 1] + re[3 * k + 2] * re[3 * k + 2] +
                             (im ? im[3 * k] * im[3 * k] + im[3 * k + 1] * im[3 * k + 1] + im[3 * k + 2] * im[3 * k + 2]
                                 : 0.0)));
    double scale = amp > 0.0 ? 0.1 * semi_span / amp : 0.0;
    fv_vtk_series *vs = NULL;
    double *xyz = malloc(3 * (size_t)nn * sizeof *xyz);
    fv_results res;
    memset(&res, 0, sizeof res);
    fv_mesh base_mesh = *m;
    base_mesh.xyz = (double *)xyz0; /* displacement arrays relative to the analysed shape */
    int rc = xyz ? fv_vtk_series_create(dir, base, &vs, err) : fv_fail(err, FV_ERR_NOMEM, "mode series");
    for (int fr = 0; rc == FV_OK && fr < FRAMES; fr++) {
        double ph = 2 * PI * fr / FRAMES, c = cos(ph), s = sin(ph);
        for (int e = 0; e < 3 * nn; e++)
            xyz[e] = xyz0[e] + scale * (re[e] * c - (im ? im[e] * s : 0.0));
        fv_increment_info inc;
        memset(&inc, 0, sizeof inc);
        inc.increment = fr + 1;
        inc.ramp = (double)fr / FRAMES;
        inc.mesh = &base_mesh;
        inc.xyz = xyz;
        inc.res = &res;
        rc = fv_vtk_series_hook(vs, &inc, err);
    }
    fv_vtk_series_destroy(vs);
    free(xyz);
    return rc;
}

int fvfl_flutter_write_files(const char *dir, const char *name, const fv_case *c, const fv_mesh *m,
                               const fv_flutter_analysis *f, const char *gnuplot, fv_error *err)
{
    char path[1100], base[300];
    int rc;
    snprintf(path, sizeof path, "%s/%s_vg.csv", dir, name);
    if ((rc = write_table(path, &f->res, 0, err)))
        return rc;
    snprintf(path, sizeof path, "%s/%s_vf.csv", dir, name);
    if ((rc = write_table(path, &f->res, 1, err)))
        return rc;
    double semi = 0.5 * c->b_ref;
    const fv_modes *md = &f->modes;
    size_t len = 3 * (size_t)md->n_nodes;
    for (int i = 0; i < md->n_modes; i++) {
        snprintf(base, sizeof base, "%s_mode%d", name, i + 1);
        if ((rc = write_series(dir, base, m, f->xyz, md->shape + len * (size_t)i, NULL, semi, err)))
            return rc;
    }
    if (f->res.has_flutter && f->res.flutter_vec) {
        double *re = calloc(len, sizeof *re), *im = calloc(len, sizeof *im);
        if (!re || !im) {
            free(re);
            free(im);
            return fv_fail(err, FV_ERR_NOMEM, "flutter mode");
        }
        for (int j = 0; j < md->n_modes; j++)
            for (size_t e = 0; e < len; e++) {
                re[e] += f->res.flutter_vec[2 * j] * md->shape[len * (size_t)j + e];
                im[e] += f->res.flutter_vec[2 * j + 1] * md->shape[len * (size_t)j + e];
            }
        snprintf(base, sizeof base, "%s_flutter_mode", name);
        rc = write_series(dir, base, m, f->xyz, re, im, semi, err);
        free(re);
        free(im);
        if (rc)
            return rc;
    }
    if ((rc = write_plot(dir, name, &f->res, 0, gnuplot, err)) || (rc = write_plot(dir, name, &f->res, 1, gnuplot, err)) ||
        (rc = fvfl_flutter_write_figure(dir, name, c, f, gnuplot, err)))
        return rc;
    return FV_OK;
}
