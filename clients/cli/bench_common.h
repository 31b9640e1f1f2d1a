/* What the two benchmarks of `flexvlm bench` share: the wing, and the
 * random matrices that LAPACK is timed on alone. */
#ifndef FV_CLI_BENCH_COMMON_H
#define FV_CLI_BENCH_COMMON_H

#include "flexvlm/flexvlm.h"
#include "flexvlm/clock.h"

#include <stddef.h>

/* n values uniform in [-0.5, 0.5) from a fixed xorshift64 seed: the same
 * matrix in every run (a complex matrix takes 2 n of them, re, im). */
void cli_bench_random(double *v, size_t n);

/* LAPACK's LU factorisation alone (dgetrf, or zgetrf with complex_values)
 * on a random, diagonally weighted n x n matrix: the reference the
 * benchmarks' times are divided by. *seconds is the factorisation's wall
 * time; 1 if memory ran out or LAPACK failed. */
int cli_bench_time_getrf(int n, int complex_values, double *seconds);

/* The benchmark wing: rectangular, chord 1 m, semi-span 8 m, nb x npc
 * panels, 10 m/s; reg (the caller's) becomes its one region, so the case
 * needs no fv_case_free. */
void cli_bench_wing(fv_case *c, fv_region *reg, int nb, int npc);

#endif
