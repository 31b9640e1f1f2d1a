/* Helpers of the reliability tests (relcommon.h). The comparison walks a
 * table of the result arrays so that a new array in fv_results needs one
 * line here, not a new block of code. */
#include "relcommon.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

void rel_single_thread_blas(char **argv)
{
    const char *v = getenv("OPENBLAS_NUM_THREADS");
    if (v && strcmp(v, "1") == 0)
        return;
    setenv("OPENBLAS_NUM_THREADS", "1", 1);
    execv("/proc/self/exe", argv);
}

char *rel_read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 1 << 14, len = 0;
    char *t = malloc(cap);
    size_t got;
    while (t && (got = fread(t + len, 1, cap - len - 1, f)) > 0) {
        len += got;
        if (len + 1 >= cap) {
            char *u = realloc(t, cap *= 2);
            if (!u) {
                free(t);
                t = NULL;
            }
            t = u;
        }
    }
    fclose(f);
    if (t)
        t[len] = '\0';
    return t;
}

char *rel_plate_json(const char *name, int n_chord, int n_span)
{
    const char *fmt =
        "{\n"
        "  \"name\": \"%s\",\n"
        "  \"wing\": {\n"
        "    \"regions\": [ { \"root_le\": [0.0, 0.0, 0.0], \"root_te\": [0.04, 0.0, 0.0],\n"
        "                   \"tip_le\": [0.0, 0.35, 0.0], \"tip_te\": [0.04, 0.35, 0.0],\n"
        "                   \"n_span\": %d } ],\n"
        "    \"n_chord\": %d\n"
        "  },\n"
        "  \"reference\": { \"area\": 0.028, \"chord\": 0.04, \"span\": 0.7 },\n"
        "  \"flow\": { \"speed\": 10.0, \"density\": 1.225, \"alpha_deg\": 5.0 },\n"
        "  \"solver\": { \"resolve\": \"refactor\" }\n"
        "}\n";
    size_t n = strlen(fmt) + strlen(name) + 64;
    char *s = malloc(n);
    if (s)
        snprintf(s, n, fmt, name, n_span, n_chord);
    return s;
}

void rel_deform(const double *x0, int n_nodes, int k, int seed, double *x)
{
    double amp = 1e-3 * (double)(1 + (k * 7 + seed * 13) % 97);
    double twist = 1e-3 * (double)((k * 3 + seed) % 11 - 5);
    for (int i = 0; i < n_nodes; i++) {
        double eta = x0[3 * i + 1] / 0.35;
        x[3 * i] = x0[3 * i];
        x[3 * i + 1] = x0[3 * i + 1];
        x[3 * i + 2] = x0[3 * i + 2] + amp * 0.35 * eta * eta + twist * (x0[3 * i] - 0.01) * eta;
    }
}

typedef struct {
    const char *name;
    size_t off;       /* offset of the double* in fv_results */
    int per;          /* 0 panels, 1 strips, 2 nodes */
    int width;
} array_field;

#define AF(f, per, w) { #f, offsetof(fv_results, f), per, w }
static const array_field arrays[] = {
    AF(gamma, 0, 1), AF(strip_y, 1, 1), AF(strip_chord, 1, 1), AF(strip_cl, 1, 1), AF(strip_cl_span, 1, 1),
    AF(strip_cl_chord, 1, 1), AF(strip_load, 1, 1), AF(strip_cdi, 1, 1), AF(strip_alpha_i_deg, 1, 1),
    AF(strip_alpha_eff_deg, 1, 1), AF(panel_dp, 0, 1), AF(panel_dcp, 0, 1), AF(panel_force, 0, 3),
    AF(panel_point, 0, 3), AF(panel_normal, 0, 3), AF(node_force, 2, 3),
};
#undef AF

#define SF(f) { #f, offsetof(fv_results, f), 0, 1 }
static const array_field scalars[] = {
    SF(CL), SF(CL_alpha), SF(CL_spanwise), SF(CL_chordwise), SF(CDi), SF(CDi_CL2), SF(CDi_tip_corrected),
    SF(lift), SF(induced_drag), SF(nz), SF(q), { "force", offsetof(fv_results, force), 0, 3 },
    { "moment", offsetof(fv_results, moment), 0, 3 },
};
#undef SF

static size_t count_of(const fv_results *r, const array_field *f)
{
    int n = f->per == 0 ? r->n_panels : f->per == 1 ? r->n_strips : r->n_nodes;
    return (size_t)n * (size_t)f->width;
}

const char *rel_results_differ(const fv_results *a, const fv_results *b)
{
    if (a->n_panels != b->n_panels || a->n_strips != b->n_strips || a->n_nodes != b->n_nodes)
        return "sizes";
    for (size_t i = 0; i < sizeof scalars / sizeof scalars[0]; i++)
        if (memcmp((const char *)a + scalars[i].off, (const char *)b + scalars[i].off,
                   sizeof(double) * (size_t)scalars[i].width))
            return scalars[i].name;
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++) {
        const double *pa = *(double *const *)((const char *)a + arrays[i].off);
        const double *pb = *(double *const *)((const char *)b + arrays[i].off);
        size_t n = count_of(a, &arrays[i]);
        if (n && (!pa || !pb || memcmp(pa, pb, n * sizeof(double))))
            return arrays[i].name;
    }
    return NULL;
}

int rel_results_finite(const fv_results *r)
{
    for (size_t i = 0; i < sizeof scalars / sizeof scalars[0]; i++) {
        const double *p = (const double *)((const char *)r + scalars[i].off);
        for (int k = 0; k < scalars[i].width; k++)
            if (!isfinite(p[k]))
                return 0;
    }
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++) {
        const double *p = *(double *const *)((const char *)r + arrays[i].off);
        size_t n = count_of(r, &arrays[i]);
        for (size_t k = 0; k < n; k++)
            if (!isfinite(p[k]))
                return 0;
    }
    return 1;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double rel_percentile(double *v, int n, double p)
{
    if (n <= 0)
        return 0;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    int k = (int)ceil(p / 100.0 * n) - 1;
    return v[k < 0 ? 0 : k >= n ? n - 1 : k];
}
