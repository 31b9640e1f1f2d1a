/* Accuracy of the spline mappings on a wing-like plate (4 m x 1 m, in
 * z = 0): a smooth displacement field sampled on structural grids of
 * spacing 0.25, 0.125 and 0.0625 m, interpolated to 600 aero points of a
 * lattice that shares no node with any of them; the error table is printed
 * and the observed order asserted > 1.8 (over the whole plate for the last
 * refinement, at least 0.25 m inside the edges for every one) for the
 * thin-plate and the infinite-plate spline (the same interpolant on a flat
 * set: they must agree to round-off) and the Wendland spline with a fixed
 * 1.5 m support (non-stationary). With the automatic radius (three
 * spacings: stationary; rescaled) one level more (h = 0.03125 m, 4257
 * points): order > 0.9 over the whole plate and > 1.5 inside at every
 * refinement. Then the
 * absence of oscillation: a step sampled on a sparse 5 x 3 set stays within
 * a stated overshoot of the data range between the points, and a linear
 * field on it is reproduced to round-off. First: every spline interpolates
 * (aero points on the structural points get the structural values). */
#include "fvtest.h"
#include "map_sets.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { AX = 40, AY = 15, NA = AX * AY, LEVELS = 4 };

static void field(const double *x, double *u)
{
    u[0] = 0.02 * cos(0.9 * x[0]) * x[1];
    u[1] = 0.01 * sin(x[0] + x[1]);
    u[2] = 0.1 * sin(1.2 * x[0]) * cos(2.0 * x[1]) + 0.05 * x[0] * x[1];
}

/* largest error over the aero points: all (e[0]) and those at least 0.25 m
 * inside the plate's edges (e[1]), relative to the field's largest value */
static int errors(const fv_mapping_options *o, int nx, int ny, const double *xa, double *ua_out, double e[2],
                  fv_mapping_info *info)
{
    int ns = nx * ny;
    double *xs = malloc(sizeof(double) * 3 * ns), *us = malloc(sizeof(double) * 3 * ns), ua[3 * NA];
    ms_plate(nx, ny, 4.0, 1.0, 0.0, 0.0, xs);
    for (int i = 0; i < ns; i++)
        field(&xs[3 * i], &us[3 * i]);
    fv_mapping *m;
    fv_error err;
    int rc = fv_mapping_create(o, ns, xs, NA, xa, &m, &err);
    if (rc)
        printf("create: %s\n", err.msg);
    else {
        rc = fv_mapping_displace(m, us, ua, &err);
        fv_mapping_get_info(m, info);
        fv_mapping_destroy(m);
    }
    e[0] = e[1] = 0;
    double scale = 0;
    for (int j = 0; !rc && j < NA; j++) {
        double w[3];
        field(&xa[3 * j], w);
        const double *p = &xa[3 * j];
        int inner = p[0] > 0.25 && p[0] < 3.75 && p[1] > 0.25 && p[1] < 0.75;
        for (int k = 0; k < 3; k++) {
            double d = fabs(ua[3 * j + k] - w[k]);
            e[0] = fmax(e[0], d);
            if (inner)
                e[1] = fmax(e[1], d);
            scale = fmax(scale, fabs(w[k]));
        }
    }
    e[0] /= scale;
    e[1] /= scale;
    if (ua_out && !rc)
        memcpy(ua_out, ua, sizeof ua);
    free(xs);
    free(us);
    return rc;
}

static void convergence(void)
{
    double xa[3 * NA];
    unsigned seed = 5;
    for (int j = 0; j < AY; j++)
        for (int i = 0; i < AX; i++) {
            double *p = &xa[3 * (i + AX * j)];
            p[0] = 4.0 * (i + 0.3 + 0.4 * ms_rand(&seed)) / AX;
            p[1] = 1.0 * (j + 0.3 + 0.4 * ms_rand(&seed)) / AY;
            p[2] = 0.0;
        }
    struct {
        const char *name;
        fv_map_method method;
        fv_rbf_kernel kernel;
        double radius, min_order; /* 0: the stationary bounds below */
        int levels;
    } cases[] = {
        {"rbf tps", FV_MAP_RBF, FV_RBF_TPS, 0, 1.8, 3},
        {"ips", FV_MAP_IPS, FV_RBF_AUTO, 0, 1.8, 3},
        {"rbf wendland R 1.5 m", FV_MAP_RBF, FV_RBF_WENDLAND_C2, 1.5, 1.8, 3},
        {"rbf wendland auto R", FV_MAP_RBF, FV_RBF_WENDLAND_C2, 0, 0, 4},
    };
    const int nx[LEVELS] = {17, 33, 65, 129}, ny[LEVELS] = {5, 9, 17, 33};
    static double ua_tps[LEVELS][3 * NA], ua_ips[LEVELS][3 * NA];
    printf("relative max error at %d aero points (all | at least 0.25 m inside), observed order\n", NA);
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        fv_mapping_options o;
        fv_mapping_options_default(&o);
        o.method = cases[c].method;
        o.kernel = cases[c].kernel;
        o.support_radius = cases[c].radius;
        double e[LEVELS][2];
        const int nl = cases[c].levels;
        for (int l = 0; l < nl; l++) {
            fv_mapping_info info;
            double *keep = c == 0 ? ua_tps[l] : c == 1 ? ua_ips[l] : NULL;
            int rc = errors(&o, nx[l], ny[l], xa, keep, e[l], &info);
            FVT_CHECK(rc == FV_OK);
            if (rc)
                return;
            if (cases[c].kernel == FV_RBF_WENDLAND_C2 && cases[c].radius == 0) /* the rule: 3 spacings */
                FVT_NEAR(info.support_radius, 3.0 * 4.0 / (nx[l] - 1), 1e-12);
            printf("  %-22s h %.4f  n %4d  R %.3f cond %.2e  error %.3e | %.3e", cases[c].name, 4.0 / (nx[l] - 1),
                   nx[l] * ny[l], info.support_radius, info.condition, e[l][0], e[l][1]);
            if (l > 0)
                printf("  order %.2f | %.2f", log2(e[l - 1][0] / e[l][0]), log2(e[l - 1][1] / e[l][1]));
            printf("\n");
        }
        /* whole plate: the last refinement (the edges converge last);
         * inside: every refinement */
        double order = log2(e[nl - 2][0] / e[nl - 1][0]);
        if (cases[c].min_order > 0) {
            FVT_CHECK(order > cases[c].min_order);
            for (int l = 1; l < nl; l++)
                FVT_CHECK(log2(e[l - 1][1] / e[l][1]) > cases[c].min_order);
        } else {
            /* stationary (R three spacings, rescaled): the error still
             * converges, about as h^1.1-1.4 over the whole plate (the
             * edges) and faster than h^1.5 inside */
            for (int l = 1; l < nl; l++) {
                FVT_CHECK(log2(e[l - 1][0] / e[l][0]) > 0.9);
                FVT_CHECK(log2(e[l - 1][1] / e[l][1]) > 1.5);
            }
            FVT_CHECK(e[nl - 1][0] < 5e-3);
        }
    }
    double d = 0;
    for (int l = 0; l < 3; l++)
        d = fmax(d, ms_maxdiff(3 * NA, ua_tps[l], ua_ips[l]));
    printf("rbf tps vs ips on the flat plate: largest difference %.2e m\n", d);
    FVT_CHECK(d < 1e-12);
}

/* a step 0 | 1 at x = 2 on 5 x 3 points 1 m x 0.5 m apart, read on a fine
 * lattice between them; the overshoot bounds below are this test's claim */
static void no_oscillation(void)
{
    enum { SX = 5, SY = 3, NS = SX * SY, FX = 81, FY = 21, NF = FX * FY };
    double xs[3 * NS], us[3 * NS], xf[3 * NF], uf[3 * NF];
    ms_plate(SX, SY, 4.0, 1.0, 0.0, 0.0, xs);
    ms_plate(FX, FY, 4.0, 1.0, 0.0, 0.0, xf);
    struct {
        const char *name;
        fv_map_method method;
        fv_rbf_kernel kernel;
        double overshoot;
    } cases[] = {{"rbf tps", FV_MAP_RBF, FV_RBF_TPS, 0.15},
                 {"ips", FV_MAP_IPS, FV_RBF_AUTO, 0.15},
                 {"rbf wendland auto R", FV_MAP_RBF, FV_RBF_WENDLAND_C2, 0.15},
                 {"nearest", FV_MAP_NEAREST, FV_RBF_AUTO, 0.0}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        fv_mapping_options o;
        fv_mapping_options_default(&o);
        o.method = cases[c].method;
        o.kernel = cases[c].kernel;
        o.max_distance = -1;
        fv_mapping *m;
        fv_error err;
        int rc = fv_mapping_create(&o, NS, xs, NF, xf, &m, &err);
        FVT_CHECK(rc == FV_OK);
        if (rc) {
            printf("%s: %s\n", cases[c].name, err.msg);
            continue;
        }
        for (int i = 0; i < NS; i++) {
            us[3 * i] = 0;
            us[3 * i + 1] = 0;
            us[3 * i + 2] = xs[3 * i] >= 2.0 ? 1.0 : 0.0;
        }
        FVT_CHECK(fv_mapping_displace(m, us, uf, &err) == FV_OK);
        double lo = INFINITY, hi = -INFINITY;
        for (int j = 0; j < NF; j++) {
            lo = fmin(lo, uf[3 * j + 2]);
            hi = fmax(hi, uf[3 * j + 2]);
        }
        double over = fmax(-lo, hi - 1.0);
        /* a linear field on the same sparse set: exact between the points */
        for (int i = 0; i < NS; i++) {
            us[3 * i] = 0.1 * xs[3 * i];
            us[3 * i + 1] = 0;
            us[3 * i + 2] = 0.3 - 0.2 * xs[3 * i] + 0.5 * xs[3 * i + 1];
        }
        FVT_CHECK(fv_mapping_displace(m, us, uf, &err) == FV_OK);
        double lin = 0;
        for (int j = 0; j < NF; j++) {
            lin = fmax(lin, fabs(uf[3 * j] - 0.1 * xf[3 * j]));
            lin = fmax(lin, fabs(uf[3 * j + 2] - (0.3 - 0.2 * xf[3 * j] + 0.5 * xf[3 * j + 1])));
        }
        printf("step on 5 x 3 points, %-20s: interpolant in [%.4f, %.4f], overshoot %.4f of the range (bound "
               "%.2f); linear field error %.1e\n",
               cases[c].name, lo, hi, over, cases[c].overshoot, lin);
        FVT_CHECK(over <= cases[c].overshoot);
        if (cases[c].method != FV_MAP_NEAREST)
            FVT_CHECK(lin < 1e-13);
        fv_mapping_destroy(m);
    }
}

/* the splines interpolate: aero points on the structural points get the
 * structural values (random data), the rescaled Wendland included */
static void interpolation(void)
{
    enum { IX = 21, IY = 8, NI = IX * IY };
    double xs[3 * NI], us[3 * NI], ua[3 * NI];
    ms_plate(IX, IY, 4.0, 1.0, 0.2, 0.1, xs);
    unsigned seed = 31;
    for (int p = 0; p < 3 * NI; p++)
        us[p] = 2 * ms_rand(&seed) - 1;
    const fv_map_method meth[4] = {FV_MAP_RBF, FV_MAP_IPS, FV_MAP_RBF, FV_MAP_RBF};
    const fv_rbf_kernel kern[4] = {FV_RBF_TPS, FV_RBF_AUTO, FV_RBF_WENDLAND_C2, FV_RBF_WENDLAND_C2};
    const double rad[4] = {0, 0, 0, 1.5};
    for (int c = 0; c < 4; c++) {
        fv_mapping_options o;
        fv_mapping_options_default(&o);
        o.method = meth[c];
        o.kernel = kern[c];
        o.support_radius = rad[c];
        fv_mapping *m;
        fv_error err;
        int rc = fv_mapping_create(&o, NI, xs, NI, xs, &m, &err);
        FVT_CHECK(rc == FV_OK);
        if (rc) {
            printf("interpolation: %s\n", err.msg);
            continue;
        }
        FVT_CHECK(fv_mapping_displace(m, us, ua, &err) == FV_OK);
        double d = ms_maxdiff(3 * NI, ua, us);
        printf("interpolation at the structural points, %s %s R %.1f: largest error %.1e (data in [-1, 1])\n",
               fv_map_method_name(meth[c]), fv_rbf_kernel_name(kern[c]), rad[c], d);
        FVT_CHECK(d < 1e-11); /* dense systems of condition ~1e5: 7.7e-13 seen */
        fv_mapping_destroy(m);
    }
}

int main(void)
{
    interpolation();
    convergence();
    no_oscillation();
    return fvt_finish("mapping accuracy");
}
