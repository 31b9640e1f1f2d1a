/* `flexvlm bench --dlm`: the doublet lattice's Q(k) for 12 reduced
 * frequencies on a rectangular wing (chord 1 m, semi-span 8 m, 16 chordwise
 * panels, M 0.5, four analytic modes) against 12 complex LU factorisations
 * (zgetrf) of the same N alone in the same run, with the split of the
 * Q(k) time: steady part (once per geometry and Mach), incremental kernel
 * assembly, factorisation, and the downwash/solve/GAF products. The
 * factorisation cache is off so that every k is assembled and factorised. */
#define _POSIX_C_SOURCE 200809L /* sysconf */
#include "commands.h"
#include "bench_common.h"
#include "flexvlm/flexvlm.h"
#include "flexvlm/clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define BENCH_NK 12

/* plunge, pitch about mid-chord, first bending (y/s)^2, torsion (y/s) pitch */
static void analytic_modes(const fv_mesh *m, fv_modes *md)
{
    for (int q = 0; q < m->n_nodes; q++) {
        double x = m->xyz[3 * q] - 0.5, y = m->xyz[3 * q + 1] / 8.0;
        double z[4] = {1.0, -x, y * y, -x * y};
        for (int j = 0; j < 4; j++)
            md->shape[3 * ((size_t)j * m->n_nodes + q) + 2] = z[j];
    }
    for (int j = 0; j < 4; j++)
        md->omega[j] = md->gen_mass[j] = 1.0;
}

int cli_bench_dlm(int n_panels, int threads, const char *json)
{
    const int npc = n_panels >= 64 ? 16 : 4, nb = n_panels / npc;
    if (threads < 1) {
        long nc = sysconf(_SC_NPROCESSORS_ONLN);
        threads = nc > 0 ? (int)nc : 1;
    }
    if (nb < 1 || nb * npc != n_panels) {
        fprintf(stderr, "flexvlm bench --dlm: --panels %d is not a multiple of the %d chordwise panels\n",
                n_panels, npc);
        return 2;
    }
    fv_case c;
    fv_region reg;
    cli_bench_wing(&c, &reg, nb, npc);
    fv_mesh m;
    fv_modes md;
    fv_gaf gaf;
    fv_error err = {0, ""};
    fv_dlm *d = NULL;
    memset(&md, 0, sizeof md);
    memset(&gaf, 0, sizeof gaf);
    memset(&m, 0, sizeof m);
    fv_dlm_options o;
    fv_dlm_options_default(&o);
    o.threads = threads;
    o.max_bytes = 0;
    int rc = fv_mesh_build(&c, &m, &err);
    if (!rc)
        rc = fv_modes_alloc(&md, 4, m.n_nodes, &err);
    if (!rc)
        rc = fv_gaf_alloc(&gaf, 4, BENCH_NK, &err);
    if (!rc)
        rc = fv_dlm_create(&o, &d, &err);
    double t_q = 0.0;
    if (!rc) {
        analytic_modes(&m, &md);
        gaf.b_ref = 0.5;
        gaf.mach = 0.5;
        static const double ks[BENCH_NK] = {0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0};
        memcpy(gaf.k, ks, sizeof ks); /* a flutter k list, on the semichord 0.5 m */
        double t0 = fv_monotonic_seconds();
        rc = fv_dlm_gaf(d, &m, NULL, &md, &gaf, &err);
        t_q = fv_monotonic_seconds() - t0;
    }
    if (rc) {
        fprintf(stderr, "flexvlm bench --dlm: %s\n", err.msg);
        fv_dlm_destroy(d);
        fv_gaf_free(&gaf);
        fv_modes_free(&md);
        fv_mesh_free(&m);
        return 1;
    }
    fv_dlm_stats st;
    fv_dlm_get_stats(d, &st);
    double t_z = 0.0;
    for (int l = 0; l < BENCH_NK && !rc; l++) {
        double t = 0.0;
        rc = cli_bench_time_getrf(m.n_panels, 1, &t);
        t_z += t;
    }
    double t_rest = t_q - st.t_steady - st.t_kernel - st.t_factor;
    printf("doublet lattice, %d panels (%d x %d), M 0.5, %d reduced frequencies, 4 modes, %d thread(s)\n",
           m.n_panels, npc, nb, BENCH_NK, threads);
    printf("Q(k) total        %9.3f s\n", t_q);
    printf("  steady part     %9.3f s  (once per geometry and Mach)\n", st.t_steady);
    /* thread-seconds per evaluation: the wall time times the threads */
    const double ns_eval = st.n_kernel > 0 ? 1e9 * st.t_kernel * threads / (double)st.n_kernel : 0.0;
    printf("  kernel assembly %9.3f s  (%.3f s per k; %.1f M kernel evaluations, %.1f ns each x %d thread(s))\n",
           st.t_kernel, st.t_kernel / BENCH_NK, 1e-6 * (double)st.n_kernel, ns_eval, threads);
    printf("  factorisation   %9.3f s\n", st.t_factor);
    printf("  downwash, solves, GAF products %9.3f s\n", t_rest);
    printf("%d x zgetrf alone %9.3f s\n", BENCH_NK, t_z);
    printf("Q(k) / zgetrf     %9.3f  (target <= 2)\n", t_q / t_z);
    printf("Q(k = 0.01) plunge-plunge %.6e %+.6ei\n", gaf.Q[2 * 16], gaf.Q[2 * 16 + 1]);
    if (json) {
        FILE *f = !strcmp(json, "-") ? stdout : NULL;
        if (!f && fv_output_open(json, &f, &err) != FV_OK) {
            fprintf(stderr, "flexvlm bench --dlm: %s\n", err.msg);
            rc = 1;
        } else {
            fprintf(f,
                    "{\"benchmark\": \"doublet lattice Q(k)\", \"n_panels\": %d, \"n_chord\": %d, \"n_span\": %d, "
                    "\"mach\": 0.5, \"n_k\": %d, \"n_modes\": 4, \"threads\": %d, \"q_total_s\": %.6f, "
                    "\"steady_s\": %.6f, \"kernel_s\": %.6f, \"factorisation_s\": %.6f, \"gaf_s\": %.6f, "
                    "\"zgetrf_x12_s\": %.6f, \"q_over_zgetrf\": %.4f, \"kernel_evaluations\": %ld, "
                    "\"kernel_thread_ns\": %.2f}\n",
                    m.n_panels, npc, nb, BENCH_NK, threads, t_q, st.t_steady, st.t_kernel, st.t_factor,
                    t_rest, t_z, t_q / t_z, st.n_kernel, ns_eval);
            if (f != stdout && fv_output_close(f, json, &err) != FV_OK) {
                fprintf(stderr, "flexvlm bench --dlm: %s\n", err.msg);
                rc = 1;
            }
        }
    }
    fv_dlm_destroy(d);
    fv_gaf_free(&gaf);
    fv_modes_free(&md);
    fv_mesh_free(&m);
    return rc;
}
