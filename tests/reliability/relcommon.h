/* Shared pieces of the reliability tests (tests/reliability): generated
 * plate cases of a chosen size, deterministic deformations, a bitwise
 * comparison of two fv_results and latency percentiles. The process helpers
 * (spawn, wait, server start) come from tests/server (proc.h, driver.h). */
#ifndef FVREL_COMMON_H
#define FVREL_COMMON_H

#include <stddef.h>
#include "flexvlm/flexvlm.h"
#include "flexvlm/clock.h"

/* Re-executes this program with OPENBLAS_NUM_THREADS=1 unless it is set so:
 * OpenBLAS reads it when it loads, and only single-threaded BLAS gives the
 * same bits as the (single-threaded) server, so a driver that compares with
 * an in-process solve calls this first thing in main. */
void rel_single_thread_blas(char **argv);
char *rel_read_file(const char *path);
/* A flat rectangular plate (AE-249-like: chord 0.04 m, semi-span 0.35 m,
 * 10 m/s, alpha 5 deg) with n_chord x n_span panels; malloc'ed JSON.
 * solver.resolve "refactor": its answers depend on the nodes alone, so they
 * stay bitwise equal to an in-process solve after the server evicted the
 * case (the Krylov modes' last bits depend on which factors were kept). */
char *rel_plate_json(const char *name, int n_chord, int n_span);
/* Deformed nodes number k of a run tagged seed: a small bend and twist that
 * differs for every (k, seed), bitwise reproducible in every process. */
void rel_deform(const double *x0, int n_nodes, int k, int seed, double *x);
/* NULL if a and b hold the same numbers bit for bit (refactorised is not
 * compared: an evicted server case refactorises where a local one reuses),
 * else the name of the first field that differs. */
const char *rel_results_differ(const fv_results *a, const fv_results *b);
/* 1 if every number in r is finite. */
int rel_results_finite(const fv_results *r);
/* p-th percentile (0..100) of v[0..n) (sorts v in place). */
double rel_percentile(double *v, int n, double p);

#endif
