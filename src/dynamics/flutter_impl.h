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
} fvf_work;

int fvf_work_alloc(fvf_work *w, int n, fv_error *err);
void fvf_work_free(fvf_work *w);
/* Arguments every solver entry point checks. */
int fvf_check(const fv_modes *md, const fv_gaf *gaf, const fv_flutter_options *o, fv_error *err);
/* The converged root of one branch at speed V, iterated on k from omega0
 * and matched to the eigenvector ref. */
int fvf_branch_root(const fv_modes *md, const fv_gaf *gaf, const fv_flutter_options *o, double V, double omega0,
                    const double complex *ref, fvf_work *w, double complex *p_out, double complex *vec_out,
                    int *converged, fv_error *err);
/* Damping and frequency of a root p at speed V (flutter.h convention). */
void fvf_root_values(double complex p, double b, double V, double *damping, double *omega);

#endif
