/* The changed-geometry step of fv_solver_solve: the influence matrix, the two
 * basis solutions and the basis fields of new nodes (docs/PERFORMANCE.md).
 *
 * "refactor": assemble into the factor buffer, dgetrf, dgetrs, as LAPACK's
 * dgesv would.
 * "auto" and "krylov": assemble into the matrix buffer and solve by GMRES
 * on that matrix, preconditioned by factors of the last factorised
 * geometry, starting from the last solutions. Nodes that moved a little (a
 * late coupling iteration) cost an O(N^2) assembly and a few O(N^2) steps
 * instead of an O(N^3) factorisation. When there are no factors yet, or
 * "auto" finds them stale, or GMRES on them fails, the matrix is factorised
 * in single precision (sgetrf, half of dgetrf's time) and GMRES refines to
 * the same 1e-14 residual in a few steps: mixed-precision iterative
 * refinement (the idea of LAPACK's dsgesv, with GMRES as the refinement).
 * A matrix single precision cannot handle (sgetrf fails, or the refinement
 * does not converge within FV_REFINE_STEPS) gets a double dgetrf, and the
 * handle stays with double factors. "auto" takes the Krylov way while it
 * pays; "krylov" insists. The choice depends only on the numbers, never on
 * timings, so that the same sequence of solves gives the same bits in every
 * process (client and server). */
#define _DEFAULT_SOURCE /* madvise */
#include "solver_internal.h"
#include "krylov.h"
#include "parallel.h"
#include "flexvlm/clock.h"

#include <lapacke.h>
#include <sys/mman.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* GMRES stops at this relative true residual: two orders below the promised
 * 1e-12 so that coefficients match a fresh factorisation's to ~1e-10 even
 * for ill-conditioned lattices. */
#define FV_KRYLOV_RTOL 1e-14
#define FV_KRYLOV_RESTART 30

/* The N x N buffers: first touching 8 N^2 bytes of fresh 4 KiB pages costs
 * as much as the whole assembly here, so ask for transparent huge pages
 * (Linux; elsewhere, or if refused, this is a plain aligned allocation). */
static void *alloc_matrix(size_t bytes)
{
    void *p = NULL;
    if (posix_memalign(&p, (size_t)2 << 20, bytes) != 0)
        return NULL;
#ifdef MADV_HUGEPAGE
    madvise(p, bytes, MADV_HUGEPAGE);
#endif
    return p;
}

/* A factor buffer of elem-byte entries and its pivots, kept if present. */
static int alloc_factors(void **a, int **ipiv, int n, size_t elem, const char *what, fv_error *err)
{
    if (*a && *ipiv)
        return FV_OK;
    free(*a);
    free(*ipiv);
    *a = alloc_matrix((size_t)n * (size_t)n * elem);
    *ipiv = malloc(sizeof(int) * (size_t)n);
    if (!*a || !*ipiv) {
        free(*a);
        free(*ipiv);
        *a = NULL;
        *ipiv = NULL;
        return fv_fail(err, FV_ERR_NOMEM, "%s %d x %d", what, n, n);
    }
    return FV_OK;
}

static void free_single(fv_solver *s)
{
    free(s->lu32);
    free(s->ipiv32);
    s->lu32 = NULL;
    s->ipiv32 = NULL;
    s->lu32_valid = 0;
}

void fv_solver_free_matrices(fv_solver *s)
{
    free(s->lu);
    free(s->ipiv);
    free(s->amat);
    free_single(s);
    s->lu = s->amat = NULL;
    s->ipiv = NULL;
    s->lu_valid = 0;
    s->krylov_stale = 0;
}

size_t fv_solver_matrix_bytes(const fv_solver *s)
{
    size_t n = (size_t)s->g.n_sys, nn = n * n;
    return (s->lu ? nn * sizeof(double) + n * sizeof(int) : 0) + (s->amat ? nn * sizeof(double) : 0) +
           (s->lu32 ? nn * sizeof(float) + n * sizeof(int) : 0);
}

static void factors_fresh(fv_solver *s)
{
    s->krylov_stale = 0;
    s->krylov_first = -1;
}

/* dgetrf of s->lu (already assembled); a failure leaves no valid factor. */
static int factorise(fv_solver *s, fv_error *err)
{
    const int n = s->g.n_sys;
    double t0 = fv_monotonic_seconds();
    s->lu_valid = 0;
    lapack_int info = LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, n, n, s->lu, n, s->ipiv);
    s->st.n_factorise++;
    s->st.t_factorise += fv_monotonic_seconds() - t0;
    if (info != 0)
        return fv_fail(err, FV_ERR_SINGULAR, "influence matrix: singular (dgetrf info %d)", (int)info);
    s->lu_valid = 1;
    factors_fresh(s);
    return FV_OK;
}

static void basis_rhs(const fv_panels *g, double *b)
{
    const int n = g->n_sys;
    for (int m = 0; m < n; m++) {
        b[m] = -g->nx[m];
        b[n + m] = -g->nz[m];
    }
}

static int direct_solve(fv_solver *s, fv_error *err)
{
    const int n = s->g.n_sys;
    double t0 = fv_monotonic_seconds();
    basis_rhs(&s->g, s->g_basis);
    int info = fv_lu_solve(s->lu, s->ipiv, n, 2, s->g_basis);
    s->st.n_solve++;
    s->st.t_solve += fv_monotonic_seconds() - t0;
    if (info != 0)
        return fv_fail(err, FV_ERR_SINGULAR, "influence system: dgetrs info %d", info);
    return FV_OK;
}

static int refactorise(fv_solver *s, fv_error *err)
{
    int rc = alloc_factors((void **)&s->lu, &s->ipiv, s->g.n_sys, sizeof(double), "influence matrix", err);
    if (rc)
        return rc;
    s->lu_valid = 0;
    double t0 = fv_monotonic_seconds();
    fv_influence_assemble(&s->g, s->lu, s->n_threads);
    s->st.n_assemble++;
    s->st.t_assemble += fv_monotonic_seconds() - t0;
    if (!(rc = factorise(s, err)))
        rc = direct_solve(s, err);
    s->st.last_path = FV_PATH_REFACTORISED;
    return rc;
}

/* Steps a Krylov solve may take in "auto" before a factorisation is the
 * cheaper way. A step reads the N x N matrix and the single-precision
 * factors once (memory-bound passes), a factorisation does 2/3 N^3 flops:
 * their cost ratio grows like N. Measured on the reference machine
 * (docs/PERFORMANCE.md) one step costs about a 1/100 N-th of an sgetrf
 * with its refinement; half of that budget is allowed, so a failed attempt
 * costs at most half a factorisation. */
static int auto_step_budget(int n)
{
    int k = n / 200;
    return k < 4 ? 4 : (k > 60 ? 60 : k);
}

/* GMRES steps allowed on fresh single-precision factors of the matrix
 * itself: each step gains a factor of about cond(A) x 6e-8 (3 steps for
 * the lattices measured, 4096 panels included); a matrix that needs more
 * is too ill-conditioned for single precision and gets double factors. */
#define FV_REFINE_STEPS 12

/* The right-hand sides and the start of the GMRES solves of one change. */
typedef struct {
    double *b;   /* 2n basis right-hand sides */
    double *x0;  /* 2n initial guess (the last solutions, or 0) */
    double *ax0; /* 2n: A x0 */
} krylov_start;

/* GMRES on s->amat from k->x0 into g_basis, with the factors held. */
static int gmres_solve(fv_solver *s, const krylov_start *k, int max_steps, int abandon, fv_gmres_report *rep,
                       int *ok, fv_error *err)
{
    const int n = s->g.n_sys;
    fv_gmres_system S = {.n = n, .a = s->amat, .lu = s->lu_valid ? s->lu : NULL, .ipiv = s->ipiv,
                         .n_threads = s->n_threads, .ax0 = k->ax0,
                         .lu32 = s->lu32_valid ? s->lu32 : NULL, .ipiv32 = s->ipiv32};
    fv_gmres_options o = {.rtol = FV_KRYLOV_RTOL, .restart = FV_KRYLOV_RESTART, .max_steps = max_steps,
                          .abandon_early = abandon};
    memcpy(s->g_basis, k->x0, sizeof(double) * 2 * (size_t)n);
    double t0 = fv_monotonic_seconds();
    int rc = fv_gmres(&S, &o, 2, k->b, s->g_basis, rep, err);
    s->st.t_krylov += fv_monotonic_seconds() - t0;
    s->st.last_krylov_steps += rep->steps;
    s->st.last_residual = fmax(rep->rel_residual[0], rep->rel_residual[1]);
    *ok = 0;
    if (rc || !rep->converged)
        return rc;
    for (int m = 0; m < 2 * n; m++)
        if (!isfinite(s->g_basis[m]))
            return FV_OK;
    *ok = 1;
    return FV_OK;
}

/* GMRES on the factors of an earlier geometry ("auto" and "krylov"). */
static int krylov_attempt(fv_solver *s, const krylov_start *k, int *ok, fv_error *err)
{
    const int n = s->g.n_sys, forced = s->c.solver.resolve == FV_RESOLVE_KRYLOV;
    const int budget = forced ? 10 * FV_KRYLOV_RESTART : auto_step_budget(n);
    fv_gmres_report rep;
    int rc = gmres_solve(s, k, budget, !forced, &rep, ok, err);
    s->st.n_krylov++;
    s->st.krylov_steps += rep.steps;
    if (rc || !*ok)
        return rc;
    /* The first solve on new factors says what a change costs with fresh
     * factors; steps beyond that are what the factors' age costs. Once that
     * excess passes half the budget (a quarter of a factorisation per
     * solve), refactorising pays back within about four more solves: the
     * next change of geometry refactorises. The steps of the first solve
     * alone say nothing about age (a coupling iteration's large first
     * moves need many steps with fresh factors too), and a solve that would
     * exceed the budget has already given up above. */
    if (s->krylov_first < 0)
        s->krylov_first = rep.steps;
    if (!forced && 2 * (rep.steps - s->krylov_first) > budget)
        s->krylov_stale = 1;
    return FV_OK;
}

typedef struct {
    const double *a;
    float *f;
    size_t n;
} round_job;

/* Columns [b, e) of the matrix rounded to single precision. */
static void round_columns(void *p, int b, int e, int worker)
{
    (void)worker;
    const round_job *J = p;
    for (size_t i = (size_t)b * J->n, end = (size_t)e * J->n; i < end; i++)
        J->f[i] = (float)J->a[i];
}

/* sgetrf of the assembled matrix and GMRES refinement to full accuracy.
 * *ok = 0 (and the handle turned to double factors) if single precision
 * cannot do it. */
static int refactorise_single(fv_solver *s, const krylov_start *k, int *ok, fv_error *err)
{
    const int n = s->g.n_sys;
    *ok = 0;
    int rc = alloc_factors((void **)&s->lu32, &s->ipiv32, n, sizeof(float), "influence factors (single)", err);
    if (rc)
        return rc;
    double t0 = fv_monotonic_seconds();
    /* threaded: the first pass over a fresh buffer is mostly page faults,
     * which this machine's hypervisor serves about as fast per thread */
    round_job J = {s->amat, s->lu32, (size_t)n};
    fv_parallel_for(n, 256, fv_parallel_threads_for(s->n_threads, (double)n * (double)n, 1 << 18),
                    round_columns, &J);
    lapack_int info = LAPACKE_sgetrf_work(LAPACK_COL_MAJOR, n, n, s->lu32, n, s->ipiv32);
    s->st.n_factorise++;
    s->st.n_factorise_single++;
    s->st.t_factorise += fv_monotonic_seconds() - t0;
    s->lu32_valid = info == 0;
    if (s->lu32_valid) {
        factors_fresh(s);
        fv_gmres_report rep;
        rc = gmres_solve(s, k, FV_REFINE_STEPS, 1, &rep, ok, err);
        s->st.n_refine++;
        s->st.refine_steps += rep.steps;
        if (rc)
            return rc;
    }
    if (!*ok) {
        s->single_refused = 1;
        free_single(s);
    }
    return FV_OK;
}

/* dgetrf of a copy of the assembled matrix (kept for the next changes). */
static int refactorise_double(fv_solver *s, fv_error *err)
{
    const int n = s->g.n_sys;
    int rc = alloc_factors((void **)&s->lu, &s->ipiv, n, sizeof(double), "influence matrix", err);
    if (rc)
        return rc;
    free_single(s);
    memcpy(s->lu, s->amat, sizeof(double) * (size_t)n * (size_t)n);
    if (!(rc = factorise(s, err)))
        rc = direct_solve(s, err);
    s->st.last_residual = 0.0; /* a direct solve, as in "refactor" */
    return rc;
}

/* "auto" and "krylov": every change is solved on the assembled matrix. */
static int resolve_on_matrix(fv_solver *s, fv_error *err)
{
    const int n = s->g.n_sys;
    const size_t n2 = 2 * (size_t)n;
    if (!s->amat && !(s->amat = alloc_matrix((size_t)n * (size_t)n * sizeof(double))))
        return fv_fail(err, FV_ERR_NOMEM, "influence matrix (Krylov) %d x %d", n, n);
    krylov_start k;
    double *mem = malloc(sizeof(double) * 3 * n2);
    if (!mem)
        return fv_fail(err, FV_ERR_NOMEM, "Krylov right-hand sides (%d)", n);
    k.b = mem;
    k.x0 = mem + n2;
    k.ax0 = mem + 2 * n2;
    basis_rhs(&s->g, k.b);
    /* the initial residual's product A x0 is formed by the assembly */
    double t0 = fv_monotonic_seconds();
    if (s->have_solution) {
        memcpy(k.x0, s->g_basis, sizeof(double) * n2);
        fv_influence_assemble_product(&s->g, s->amat, k.x0, k.ax0, s->n_threads);
    } else {
        memset(k.x0, 0, sizeof(double) * n2);
        memset(k.ax0, 0, sizeof(double) * n2);
        fv_influence_assemble(&s->g, s->amat, s->n_threads);
    }
    s->st.n_assemble++;
    s->st.t_assemble += fv_monotonic_seconds() - t0;

    int have_factors = s->lu_valid || s->lu32_valid;
    int attempt = have_factors && s->have_solution &&
                  !(s->c.solver.resolve == FV_RESOLVE_AUTO && s->krylov_stale);
    int ok = 0, rc = FV_OK;
    if (attempt && (rc = krylov_attempt(s, &k, &ok, err)))
        goto out;
    if (ok) {
        s->st.last_path = FV_PATH_KRYLOV;
        goto out;
    }
    s->st.last_path = attempt ? FV_PATH_KRYLOV_REFACTORISED : FV_PATH_REFACTORISED;
    s->lu_valid = 0;
    s->lu32_valid = 0;
    if (!s->single_refused && (rc = refactorise_single(s, &k, &ok, err)))
        goto out;
    if (!ok)
        rc = refactorise_double(s, err);
out:
    free(mem);
    return rc;
}

int fv_solver_update_basis(fv_solver *s, fv_error *err)
{
    const fv_panels *g = &s->g;
    s->st.last_path = FV_PATH_REUSED;
    s->st.last_krylov_steps = 0;
    s->st.last_residual = 0.0;
    int rc = s->c.solver.resolve == FV_RESOLVE_REFACTOR ? refactorise(s, err) : resolve_on_matrix(s, err);
    s->have_solution = 0;
    if (rc)
        return rc;
    const int n = g->n_sys;
    for (int m = 0; m < 2 * n; m++)
        if (!isfinite(s->g_basis[m]))
            return fv_fail(err, FV_ERR_SINGULAR, "influence system: non-finite circulation at panel %d",
                           m % n);
    s->have_solution = 1;
    double t1 = fv_monotonic_seconds();
    const double *gx = s->g_basis, *gz = s->g_basis + n;
    int kj = s->c.solver.loads == FV_LOADS_KJ;
    fv_influence_field(g, kj ? FV_FIELD_BOUND_MID : FV_FIELD_BACKWASH, gx, gz, s->field_a, s->n_threads);
    fv_influence_field(g, kj ? FV_FIELD_PIECES : FV_FIELD_SIDEWASH, gx, gz, s->field_b, s->n_threads);
    s->st.t_loads = fv_monotonic_seconds() - t1; /* the O(N^2) part of the loads; loads.c adds its O(N) part */
    s->basis_valid = 1;
    return FV_OK;
}
