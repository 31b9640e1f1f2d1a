/* What the two benchmarks of `flexvlm bench` share: the wing, the clock and
 * the random matrices that LAPACK is timed on alone. */
#ifndef FV_CLI_BENCH_COMMON_H
#define FV_CLI_BENCH_COMMON_H

#include "flexvlm/flexvlm.h"
#include "flexvlm/clock.h"

#include <stddef.h>

/* Monotonic wall clock in seconds. */

/* n values uniform in [-0.5, 0.5) from a fixed xorshift64 seed: the same
 * matrix in every run (a complex matrix takes 2 n of them, re, im). */
void fv_bench_random(double *v, size_t n);

/* The benchmark wing: rectangular, chord 1 m, semi-span 8 m, nb x npc
 * panels, 10 m/s; reg (the caller's) becomes its one region, so the case
 * needs no fv_case_free. */
void fv_bench_wing(fv_case *c, fv_region *reg, int nb, int npc);

#endif
