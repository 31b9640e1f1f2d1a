/* bench_mapping: what the lattice <-> structure mapping costs at the size of
 * a real structural model. A wing-box-like surface of 20 000 structural
 * points (upper and lower skins, 400 x 25 nodes each, of a 16 m x 1 m
 * plate 0.1 m deep) and 4 096 aerodynamic points (128 spanwise x 32
 * chordwise panel centres on the mid-plane, on no structural node), mapped
 * with the Wendland C2 spline (auto support radius, CHOLMOD). Prints the
 * build time, the apply times (displace: H u; forces: H^T f; medians of 21
 * runs each), each by the wall clock and by the process's CPU time (on a
 * shared machine the wall clock also counts waiting), the support radius,
 * the factor's nonzeros and the condition estimate; and, as a sanity
 * figure, the relative force and moment errors of one transfer. --tps also
 * times the dense thin-plate spline on one skin of 4 000 points (80 x 50);
 * --radius R sets the Wendland support radius [m] instead of the automatic
 * one. Nothing is asserted on time.
 *
 *   build-dir/bench/bench_mapping [--tps] [--radius R]
 */
#include "flexvlm/clock.h"

#include <flexvlm/mapping.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* process CPU time (all threads): less disturbed than the wall clock by
 * other work on a shared machine */
static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void skins(int nx, int ny, int n_skins, double a, double b, double t, double *x)
{
    int n = 0;
    for (int s = 0; s < n_skins; s++)
        for (int j = 0; j < ny; j++)
            for (int i = 0; i < nx; i++, n++) {
                x[3 * n] = a * i / (nx - 1);
                x[3 * n + 1] = b * j / (ny - 1);
                x[3 * n + 2] = n_skins == 1 ? 0.0 : s ? -0.5 * t : 0.5 * t;
            }
}

static int run(const char *name, fv_rbf_kernel kernel, double radius, int ns, const double *xs, int na, const double *xa)
{
    fv_mapping_options o;
    fv_mapping_options_default(&o);
    o.kernel = kernel;
    o.support_radius = radius;
    fv_mapping *m;
    fv_error err;
    double t0 = fv_monotonic_seconds(), c0 = cpu_s();
    if (fv_mapping_create(&o, ns, xs, na, xa, &m, &err)) {
        fprintf(stderr, "bench_mapping: %s\n", err.msg);
        return 1;
    }
    double t_build = fv_monotonic_seconds() - t0, c_build = cpu_s() - c0;
    fv_mapping_info info;
    fv_mapping_get_info(m, &info);
    double *us = malloc(sizeof(double) * 3 * ns), *fs = malloc(sizeof(double) * 3 * ns);
    double *ua = malloc(sizeof(double) * 3 * na), *fa = malloc(sizeof(double) * 3 * na);
    for (int i = 0; i < ns; i++) {
        us[3 * i] = 0.01 * sin(xs[3 * i]);
        us[3 * i + 1] = 0.0;
        us[3 * i + 2] = 0.02 * xs[3 * i] * xs[3 * i] / 256.0;
    }
    for (int j = 0; j < na; j++) {
        fa[3 * j] = 0.1;
        fa[3 * j + 1] = -0.05 * xa[3 * j + 1];
        fa[3 * j + 2] = 10.0 * (1.0 - xa[3 * j + 1]);
    }
    enum { REP = 21 };
    double td[REP], tf[REP], cd[REP], cf[REP];
    for (int r = 0; r < REP; r++) {
        double a = fv_monotonic_seconds(), ca = cpu_s();
        fv_mapping_displace(m, us, ua, &err);
        double b = fv_monotonic_seconds(), cb = cpu_s();
        fv_mapping_forces(m, fa, fs, &err);
        td[r] = b - a;
        tf[r] = fv_monotonic_seconds() - b;
        cd[r] = cb - ca;
        cf[r] = cpu_s() - cb;
    }
    qsort(td, REP, sizeof(double), cmp_d);
    qsort(tf, REP, sizeof(double), cmp_d);
    qsort(cd, REP, sizeof(double), cmp_d);
    qsort(cf, REP, sizeof(double), cmp_d);
    double Fa[3] = {0}, Fs[3] = {0}, Ma[3] = {0}, Ms[3] = {0}, fsc = 0, msc = 0;
    for (int pass = 0; pass < 2; pass++) {
        int n = pass ? ns : na;
        const double *x = pass ? xs : xa, *f = pass ? fs : fa;
        double *F = pass ? Fs : Fa, *M = pass ? Ms : Ma;
        for (int i = 0; i < n; i++) {
            const double *p = &x[3 * i], *g = &f[3 * i];
            for (int k = 0; k < 3; k++)
                F[k] += g[k];
            M[0] += p[1] * g[2] - p[2] * g[1];
            M[1] += p[2] * g[0] - p[0] * g[2];
            M[2] += p[0] * g[1] - p[1] * g[0];
            if (!pass) {
                double fn = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
                fsc += fn;
                msc += fn * sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            }
        }
    }
    double ef = 0, em = 0;
    for (int k = 0; k < 3; k++) {
        ef = fmax(ef, fabs(Fs[k] - Fa[k]) / fsc);
        em = fmax(em, fabs(Ms[k] - Ma[k]) / msc);
    }
    printf("%s: %d structural, %d aero points, kernel %s\n", name, ns, na, fv_rbf_kernel_name(info.kernel));
    printf("  build_s %.3f (info.t_build %.3f, cpu %.3f)\n", t_build, info.t_build, c_build);
    printf("  displace_ms %.2f  forces_ms %.2f  apply_ms %.2f (medians of %d; cpu %.2f %.2f %.2f)\n",
           1e3 * td[REP / 2], 1e3 * tf[REP / 2], 1e3 * (td[REP / 2] + tf[REP / 2]), REP, 1e3 * cd[REP / 2],
           1e3 * cf[REP / 2], 1e3 * (cd[REP / 2] + cf[REP / 2]));
    printf("  support_radius_m %.4f  factor_nnz %ld  condition %.3e  max_aero_distance_m %.4f\n",
           info.support_radius, info.nnz, info.condition, info.max_distance);
    printf("  force_error %.1e  moment_error %.1e (relative)\n", ef, em);
    free(us);
    free(fs);
    free(ua);
    free(fa);
    fv_mapping_destroy(m);
    return 0;
}

int main(int argc, char **argv)
{
    int tps = 0;
    double radius = 0;
    for (int a = 1; a < argc; a++) {
        if (strcmp(argv[a], "--tps") == 0)
            tps = 1;
        else if (strcmp(argv[a], "--radius") == 0 && a + 1 < argc)
            radius = atof(argv[++a]);
        else {
            fprintf(stderr, "usage: bench_mapping [--tps] [--radius R]\n");
            return 2;
        }
    }
    enum { NX = 400, NY = 25, NS = 2 * NX * NY, NAS = 128, NAC = 32, NA = NAS * NAC };
    double *xs = malloc(sizeof(double) * 3 * NS), *xa = malloc(sizeof(double) * 3 * NA);
    skins(NX, NY, 2, 16.0, 1.0, 0.1, xs);
    for (int j = 0; j < NAS; j++)
        for (int i = 0; i < NAC; i++) {
            double *p = &xa[3 * (i + NAC * j)];
            p[0] = 16.0 * (j + 0.5) / NAS;
            p[1] = 1.0 * (i + 0.5) / NAC;
            p[2] = 0.0;
        }
    int rc = run("wing box, Wendland C2", FV_RBF_WENDLAND_C2, radius, NS, xs, NA, xa);
    if (!rc && tps) {
        skins(80, 50, 1, 16.0, 1.0, 0.0, xs);
        rc = run("one skin, thin-plate spline", FV_RBF_TPS, 0, 4000, xs, NA, xa);
    }
    free(xs);
    free(xa);
    return rc;
}
