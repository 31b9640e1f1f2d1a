/* Restarted GMRES for the influence system of a changed geometry,
 * right-preconditioned by the LU factors of a nearby (the last factorised)
 * geometry (internal header; docs/PERFORMANCE.md).
 *
 * Right preconditioning (solve A M^-1 y = b, x = M^-1 y) makes the residual
 * GMRES minimises the true residual of A x = b, so the stopping test is the
 * one we promise: ||b - A x|| <= rtol ||b||, checked at the end of every
 * cycle on a residual made of matrix products, never on the Hessenberg
 * recurrence alone: r0 = b - A x0 is computed (or given: the assembly can
 * form A x0 on the way, krylov.h ax0), and a cycle's correction u = Z y
 * updates it by A u = sum_j y_j (A z_j), the products the Arnoldi steps
 * computed (kept before orthogonalisation). That is the residual of the new
 * iterate up to the rounding of the correction (small: late corrections are
 * small), and saves the product A x of every cycle.
 * Arnoldi by modified Gram-Schmidt, Givens rotations on the Hessenberg
 * matrix. Up to two right-hand sides (the two basis solutions) run in
 * lockstep so that each matrix product and each dgetrs reads the N x N
 * arrays once for both. Every operation has a fixed order: the result is a
 * function of the inputs alone (the products are partitioned by row over
 * fv_parallel_for, so not even the thread count matters; dgetrs is
 * OpenBLAS's, deterministic for a fixed OPENBLAS_NUM_THREADS). */
#ifndef FV_KRYLOV_H
#define FV_KRYLOV_H

#include "flexvlm/error.h"

typedef struct {
    int n;
    const double *a;    /* n x n, column-major: the matrix */
    const double *lu;   /* dgetrf factors of the preconditioning matrix, or NULL: */
    const int *ipiv;
    int n_threads;      /* of the matrix products */
    const double *ax0;  /* A x for the initial guess (n x nrhs), or NULL: computed */
    const float *lu32;  /* sgetrf factors instead (used when lu is NULL) */
    const int *ipiv32;
} fv_gmres_system;

typedef struct {
    double rtol;        /* relative true residual to reach */
    int restart;        /* Arnoldi steps per cycle (>= 1) */
    int max_steps;      /* lockstep steps in all (each: one M^-1 and one A product) */
    /* > 0: give up early once the observed rate of residual reduction could
     * not reach rtol within max_steps (the caller refactorises instead). */
    int abandon_early;
} fv_gmres_options;

typedef struct {
    int steps;          /* lockstep steps taken */
    int converged;      /* every right-hand side reached rtol */
    double rel_residual[2]; /* final ||b - A x|| / ||b|| */
} fv_gmres_report;

/* Solves A x_k = b_k for k < nrhs (1 or 2; b and x are n x nrhs,
 * column-major). x holds the initial guess on entry and the last iterate on
 * return. Returns FV_OK (see rep->converged), FV_ERR_NOMEM, or
 * FV_ERR_SINGULAR if dgetrs fails. */
int fv_gmres(const fv_gmres_system *S, const fv_gmres_options *o, int nrhs, const double *b,
             double *x, fv_gmres_report *rep, fv_error *err);

/* b := A^-1 b for nrhs vectors (n x nrhs) with dgetrf factors; returns
 * dgetrs' info (0: done). */
int fv_lu_solve(const double *lu, const int *ipiv, int n, int nrhs, double *b);

/* The same with sgetrf factors: each vector is rounded to single
 * precision, solved, and widened back (work: n floats). */
int fv_lu32_solve(const float *lu, const int *ipiv, int n, int nrhs, double *b, float *work);

/* y = A z for nrhs vectors (n x nrhs each), rows split over the threads. */
void fv_matvec(const double *a, int n, int nrhs, const double *z, double *y, int n_threads);

#endif
