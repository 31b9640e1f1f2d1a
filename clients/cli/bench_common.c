#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "bench_common.h"
#include "flexvlm/clock.h"

#include <complex.h>
#include <lapacke.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

void cli_bench_random(double *v, size_t n)
{
    unsigned long long x = 88172645463325252ULL;
    for (size_t k = 0; k < n; k++) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        v[k] = (double)(x >> 11) * (1.0 / 9007199254740992.0) - 0.5;
    }
}

void cli_bench_wing(fv_case *c, fv_region *reg, int nb, int npc)
{
    fv_case_init(c);
    memset(reg, 0, sizeof *reg);
    reg->root_te[0] = 1.0;
    reg->tip_le[1] = 8.0;
    reg->tip_te[0] = 1.0;
    reg->tip_te[1] = 8.0;
    reg->n_span = nb;
    c->n_regions = 1;
    c->regions = reg;
    c->n_chord = npc;
    c->s_ref = 16.0;
    c->c_ref = 1.0;
    c->b_ref = 16.0;
    c->flow.speed = 10.0;
    c->flow.density = 1.225;
}

int cli_bench_time_getrf(int n, int complex_values, double *seconds)
{
    size_t values = complex_values ? 2 : 1;
    double *a = malloc(sizeof(double) * values * (size_t)n * (size_t)n);
    lapack_int *ipiv = malloc(sizeof(lapack_int) * (size_t)n);
    if (!a || !ipiv) {
        free(a);
        free(ipiv);
        return 1;
    }
    cli_bench_random(a, values * (size_t)n * (size_t)n); /* complex: re, im pairs */
    for (int k = 0; k < n; k++)
        a[values * (k + (size_t)k * n)] += 2.0;  /* the real part */
    double t0 = fv_monotonic_seconds();
    lapack_int info = complex_values ? LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, (double complex *)a, n, ipiv)
                                     : LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, a, n, ipiv);
    *seconds = fv_monotonic_seconds() - t0;
    free(a);
    free(ipiv);
    return info != 0;
}
