/* Internals of the flutter solvers shared by flutter_roots.c and
 * flutter_sweep.c (not part of the library's interface). */
#ifndef FLEXVLM_DYNAMICS_FLUTTER_IMPL_H
#define FLEXVLM_DYNAMICS_FLUTTER_IMPL_H

#include "flexvlm/flutter.h"

#include <complex.h>

typedef struct {
    int n;
    double *Q, *dQ;                 /* 2 n^2: one interpolated block and dQ/dk */
    double *A;                      /* p-k: 2n x 2n real state matrix */
    double complex *Ac;             /* g: 2n x 2n complex state matrix */
    double *vr;                     /* dgeev eigenvectors */
    double complex *vrc;            /* zgeev eigenvectors */
    double complex *p;              /* 2n eigenvalues [1/s] */
    double *wr, *wi;
    double complex *vec;            /* modal part of the 2n eigenvectors (n x 2n) */
    int *cand, *row_col;            /* 2n candidate roots, n assignment */
    double *cost;                   /* n x 2n assignment costs */
    double *norm2;                  /* 3n: squared norms of the n references and 2n eigenvectors */
} fvf_work;

/* What every branch looked like at the previous speed, so that the roots
 * at the next one are assigned one-to-one (each root to one branch). */
typedef struct {
    int n;                          /* branches */
    const double *omega;            /* n: frequency [rad/s] of each branch */
    const double complex *vec;      /* n x n: eigenvector of branch b at n b */
    /* Roots held by other branches that a repaired branch may not take
     * (n_taken of them, eigenvalue and eigenvector); 0 = normal solve. */
    int n_taken;
    const double complex *taken_p, *taken_vec;
} fvf_track;

int fvf_work_alloc(fvf_work *w, int n, fv_error *err);
void fvf_work_free(fvf_work *w);
/* Arguments every solver entry point checks (flutter_check.c). */
int fvf_check(const fv_modes *md, const fv_gaf *gaf, const fv_flutter_options *o, fv_error *err);
/* The converged root of branch b at speed V, k iterated from omega0 (the
 * frequency of the start); at every k the roots are assigned to all branches
 * of tr at once (optimal assignment on 1 - MAC, frequency as tie-breaker)
 * and branch b takes its own. */
int fvf_branch_root(const fv_modes *md, const fv_gaf *gaf, const fv_flutter_options *o, double V, int b,
                    double omega0, const fvf_track *tr, fvf_work *w, double complex *p_out, double complex *vec_out,
                    int *converged, fv_error *err);
/* The roots of all n = tr->n branches at speed V (p, vec n x n, conv), one
 * root per branch: a pair of branches left on one root after their k
 * iterations has the one that matches its past worse solved again without
 * the roots the others hold (*repaired counts those solves). */
int fvf_roots_all(const fv_modes *md, const fv_gaf *gaf, const fv_flutter_options *o, double V, const fvf_track *tr,
                  fvf_work *w, double complex *p, double complex *vec, int *conv, int *repaired, fv_error *err);
/* Complex modal assurance criterion of two n-vectors. */
double fvf_cmac(const double complex *a, const double complex *b, int n);
/* Two branches on one root: same eigenvalue and the same eigenvector. */
int fvf_same_root(double complex pa, const double complex *va, double complex pb, const double complex *vb, int n);
/* Damping and frequency of a root p at speed V (flutter.h convention). */
void fvf_root_values(double complex p, double b, double V, double *damping, double *omega);

#endif
