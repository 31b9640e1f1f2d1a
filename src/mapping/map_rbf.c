/* Radial-basis-function operators of the mapping (map_internal.h): the
 * principal frame of the structural points, the dense thin-plate and
 * infinite-plate splines (LU of the saddle-point system, H made explicit) and
 * the Wendland C2 spline (CHOLMOD factor of the SPD kernel matrix, the
 * polynomial part through its Schur complement, the kernel part rescaled,
 * H applied by solves). */
#include "map_internal.h"
#include "map_grid.h"

#include <cholmod.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int fv_map_frame_build(const double *x, int n, fv_map_frame *f, fv_error *err)
{
    double lo[3], hi[3], C[9] = {0}, w[3];
    memset(f, 0, sizeof *f);
    for (int d = 0; d < 3; d++) {
        lo[d] = hi[d] = x[d];
        for (int i = 0; i < n; i++) {
            f->c[d] += x[3 * i + d];
            lo[d] = fmin(lo[d], x[3 * i + d]);
            hi[d] = fmax(hi[d], x[3 * i + d]);
        }
        f->c[d] /= n;
    }
    f->L = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                (hi[2] - lo[2]) * (hi[2] - lo[2]));
    if (!(f->L > 0))
        return fv_fail(err, FV_ERR_GEOMETRY, "mapping: all structural points coincide");
    /* covariance of the centred, scaled points: its eigenvectors are the
     * principal axes, its eigenvalues the squared spreads */
    for (int i = 0; i < n; i++) {
        double y[3];
        for (int d = 0; d < 3; d++)
            y[d] = (x[3 * i + d] - f->c[d]) / f->L;
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                C[a + 3 * b] += y[a] * y[b] / n;
    }
    lapack_int info = LAPACKE_dsyev(LAPACK_COL_MAJOR, 'V', 'U', 3, C, 3, w);
    if (info)
        return fv_fail(err, FV_ERR_SINGULAR, "mapping: principal axes of the structural points (dsyev info %d)",
                       (int)info);
    for (int k = 0; k < 3; k++) { /* ascending eigenvalues: largest first */
        f->sig[k] = sqrt(fmax(0.0, w[2 - k])) * f->L;
        for (int d = 0; d < 3; d++)
            f->Q[3 * k + d] = C[d + 3 * (2 - k)];
    }
    f->rank = 0;
    for (int k = 0; k < 3; k++)
        if (f->sig[k] > FV_MAP_RANK_TOL * f->sig[0])
            f->rank++;
    return FV_OK;
}

void fv_map_frame_apply(const fv_map_frame *f, const double x[3], double y[3])
{
    double d[3] = {(x[0] - f->c[0]) / f->L, (x[1] - f->c[1]) / f->L, (x[2] - f->c[2]) / f->L};
    for (int k = 0; k < 3; k++)
        y[k] = f->Q[3 * k] * d[0] + f->Q[3 * k + 1] * d[1] + f->Q[3 * k + 2] * d[2];
}

static double dense_kernel(int kernel, const double *a, const double *b)
{
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = kernel == 0 ? a[2] - b[2] : 0.0;
    double r2 = dx * dx + dy * dy + dz * dz;
    if (!(r2 > 0))
        return 0.0;
    /* r^2 log r = r^2 log(r^2) / 2 (3-D); the plate spline is r^2 ln r^2 */
    return kernel == 0 ? 0.5 * r2 * log(r2) : r2 * log(r2);
}

static double poly(int k, const double *y)
{
    return k == 0 ? 1.0 : y[k - 1];
}

int fv_map_dense_build(fv_mapping *m, int kernel, const double *ys, const double *ya, int np, fv_error *err)
{
    const int n = m->ns, na = m->na, N = n + np;
    double gb = 8.0 * N * ((double)N + na) / 1e9;
    if (gb > FV_MAP_DENSE_MAX_GB)
        return fv_fail(err, FV_ERR_LIMIT,
                       "%s: the dense %s of %d structural and %d aero points needs %.1f GB (limit %.0f); use method "
                       "rbf with the Wendland kernel",
                       kernel == 0 ? "mapping.kernel" : "mapping.method",
                       kernel == 0 ? "thin-plate spline" : "infinite-plate spline", n, na, gb, FV_MAP_DENSE_MAX_GB);
    double *M = malloc(sizeof(double) * (size_t)N * (size_t)N);
    double *B = malloc(sizeof(double) * (size_t)N * (size_t)na);
    lapack_int *ipiv = malloc(sizeof(lapack_int) * (size_t)N);
    if (!M || !B || !ipiv) {
        free(M);
        free(B);
        free(ipiv);
        return fv_fail(err, FV_ERR_NOMEM, "mapping: dense spline system of %d unknowns", N);
    }
    /* [Phi P; P^T 0], symmetric */
    for (int j = 0; j < n; j++) {
        for (int i = 0; i < n; i++)
            M[i + (size_t)j * N] = dense_kernel(kernel, &ys[3 * i], &ys[3 * j]);
        for (int k = 0; k < np; k++) {
            M[n + k + (size_t)j * N] = poly(k, &ys[3 * j]);
            M[j + (size_t)(n + k) * N] = poly(k, &ys[3 * j]);
        }
    }
    for (int k = 0; k < np; k++)
        for (int l = 0; l < np; l++)
            M[n + k + (size_t)(n + l) * N] = 0.0;
    /* one right-hand side per aero point: its kernel row and polynomial */
    for (int j = 0; j < na; j++) {
        double *b = &B[(size_t)j * N];
        for (int i = 0; i < n; i++)
            b[i] = dense_kernel(kernel, &ya[3 * j], &ys[3 * i]);
        for (int k = 0; k < np; k++)
            b[n + k] = poly(k, &ya[3 * j]);
    }
    double anorm = LAPACKE_dlange(LAPACK_COL_MAJOR, '1', N, N, M, N), rcond = 0;
    lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, N, N, M, N, ipiv);
    int rc = FV_OK;
    if (info)
        rc = fv_fail(err, FV_ERR_SINGULAR, "mapping: %s system of %d structural points is singular (dgetrf info %d)",
                     kernel == 0 ? "thin-plate spline" : "infinite-plate spline", n, (int)info);
    if (!rc && LAPACKE_dgecon(LAPACK_COL_MAJOR, '1', N, M, N, anorm, &rcond) == 0)
        m->condition = rcond > 0 ? 1.0 / rcond : INFINITY;
    /* factored, but H would be noise: points closer than the duplicate
     * test catches, or a nearly straight set */
    if (!rc && !(m->condition < FV_MAP_COND_MAX))
        rc = fv_fail(err, FV_ERR_SINGULAR,
                     "mapping: %s system of %d structural points is numerically singular (condition %.2g): nearly "
                     "coincident or nearly collinear points?",
                     kernel == 0 ? "thin-plate spline" : "infinite-plate spline", n, m->condition);
    /* The system is symmetric, so the columns of M^-1 B are the rows of
     * H = B^T M^-1 [I; 0]: H stays in B, aero point j's row at column j. */
    if (!rc && (info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', N, na, M, N, ipiv, B, N)))
        rc = fv_fail(err, FV_ERR_SINGULAR, "mapping: dense spline solve (dgetrs info %d)", (int)info);
    free(M);
    free(ipiv);
    if (rc) {
        free(B);
        return rc;
    }
    m->H = B;
    m->ldh = N;
    m->nnz = (long)N * N;
    return FV_OK;
}

/* ---- Wendland C2 ---- */

struct fv_map_wendland {
    cholmod_common cc;
    cholmod_factor *L;
    int n, np;
    double *W;      /* Phi^-1 P, n x np column-major */
    double S[16];   /* Cholesky factor (lower) of P^T Phi^-1 P, np x np */
    int *erow;      /* aero rows of E: CSR */
    int *ecol;
    double *eval;
    double *Pa;     /* na x np */
    double *ginv;   /* 1 / (E Phi^-1 1) per aero point: the rescaling of the kernel part */
    cholmod_dense *B, *X, *Y, *E; /* solve right-hand side and workspaces */
};

static double wendland(double q)
{
    if (q >= 1.0)
        return 0.0;
    double s = 1.0 - q, s2 = s * s;
    return s2 * s2 * (4.0 * q + 1.0);
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

void fv_map_wendland_free(fv_map_wendland *w)
{
    if (!w)
        return;
    cholmod_free_factor(&w->L, &w->cc);
    cholmod_free_dense(&w->B, &w->cc);
    cholmod_free_dense(&w->X, &w->cc);
    cholmod_free_dense(&w->Y, &w->cc);
    cholmod_free_dense(&w->E, &w->cc);
    cholmod_finish(&w->cc);
    free(w->W);
    free(w->erow);
    free(w->ecol);
    free(w->eval);
    free(w->Pa);
    free(w->ginv);
    free(w);
}

/* v (np x nc, column-major, leading dimension np) = S^-1 v */
static void s_solve(const fv_map_wendland *w, double *v, int nc)
{
    const int np = w->np;
    for (int c = 0; c < nc; c++) {
        double *x = &v[np * c];
        for (int i = 0; i < np; i++) {
            for (int k = 0; k < i; k++)
                x[i] -= w->S[i + np * k] * x[k];
            x[i] /= w->S[i + np * i];
        }
        for (int i = np - 1; i >= 0; i--) {
            for (int k = i + 1; k < np; k++)
                x[i] -= w->S[k + np * i] * x[k];
            x[i] /= w->S[i + np * i];
        }
    }
}

/* The structural points within the support radius of a point: the grid
 * and the list it fills, reused from point to point. */
typedef struct {
    fv_map_grid g;
    int *nb, nnb, cap;
} neighbours;

/* Sorted indices of the structural points within r of x in nh->nb. */
static int neighbours_of(neighbours *nh, const double x[3], double r, fv_error *err)
{
    nh->nnb = 0;
    if (fv_map_grid_range(&nh->g, x, r, &nh->nb, &nh->nnb, &nh->cap))
        return fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland neighbours");
    qsort(nh->nb, (size_t)nh->nnb, sizeof(int), cmp_int);
    return FV_OK;
}

static double kernel_at(const double *a, const double *b, double r)
{
    double d = sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                    (a[2] - b[2]) * (a[2] - b[2]));
    return wendland(d / r);
}

/* Phi's upper triangle, column by column (rows i <= j within the support),
 * into the CSC arrays *Ap, *Ai, *Ax (the caller frees them) with nz entries. */
static int kernel_matrix(const double *ys, int n, double r, neighbours *nh, int **Ap, int **Ai, double **Ax,
                         size_t *nz_out, fv_error *err)
{
    size_t nz = 0, zcap = (size_t)n * 16;
    int rc = FV_OK;
    *Ap = malloc(sizeof(int) * ((size_t)n + 1)), *Ai = malloc(sizeof(int) * zcap);
    *Ax = malloc(sizeof(double) * zcap);
    if (!*Ap || !*Ai || !*Ax)
        rc = fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland matrix");
    for (int j = 0; !rc && j < n; j++) {
        (*Ap)[j] = (int)nz;
        if ((rc = neighbours_of(nh, &ys[3 * j], r, err)))
            break;
        for (int s = 0; s < nh->nnb && nh->nb[s] <= j; s++) {
            if (nz == zcap) {
                size_t nc = 2 * zcap;
                int *pi = realloc(*Ai, sizeof(int) * nc);
                if (pi)
                    *Ai = pi;
                double *px = pi ? realloc(*Ax, sizeof(double) * nc) : NULL;
                if (!px) {
                    rc = fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland matrix of %zu nonzeros", nc);
                    break;
                }
                *Ax = px;
                zcap = nc;
            }
            (*Ai)[nz] = nh->nb[s];
            (*Ax)[nz++] = kernel_at(&ys[3 * nh->nb[s]], &ys[3 * j], r);
        }
    }
    if (!rc && nz > (size_t)0x7fffffff)
        rc = fv_fail(err, FV_ERR_LIMIT, "mapping.support_radius: %zu nonzeros in the Wendland matrix", nz);
    if (!rc)
        (*Ap)[n] = (int)nz;
    *nz_out = nz;
    return rc;
}

/* The CHOLMOD factor w->L of Phi, and its condition into m. */
static int kernel_factor(fv_mapping *m, fv_map_wendland *w, const double *ys, double r, neighbours *nh,
                         fv_error *err)
{
    const int n = w->n;
    int *Ap = NULL, *Ai = NULL;
    double *Ax = NULL;
    size_t nz = 0;
    int rc = kernel_matrix(ys, n, r, nh, &Ap, &Ai, &Ax, &nz, err);
    cholmod_sparse *A = NULL;
    if (!rc) {
        A = cholmod_allocate_sparse((size_t)n, (size_t)n, nz, 1, 1, 1, CHOLMOD_REAL, &w->cc);
        if (!A)
            rc = fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland matrix");
    }
    if (!rc) {
        memcpy(A->p, Ap, sizeof(int) * ((size_t)n + 1));
        memcpy(A->i, Ai, sizeof(int) * nz);
        memcpy(A->x, Ax, sizeof(double) * nz);
        w->L = cholmod_analyze(A, &w->cc);
        if (!w->L)
            rc = fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland matrix ordering (CHOLMOD status %d)", w->cc.status);
    }
    if (!rc && (!cholmod_factorize(A, w->L, &w->cc) || w->cc.status != CHOLMOD_OK || w->L->minor < (size_t)n))
        rc = fv_fail(err, FV_ERR_SINGULAR,
                     "mapping: Wendland matrix not positive definite at column %zu of %d (CHOLMOD status %d)",
                     w->L->minor, n, w->cc.status);
    if (!rc) {
        double rcond = cholmod_rcond(w->L, &w->cc);
        m->condition = rcond > 0 ? 1.0 / rcond : INFINITY;
        m->nnz = (long)w->cc.lnz;
        if (!(m->condition < FV_MAP_COND_MAX_SPARSE))
            rc = fv_fail(err, FV_ERR_SINGULAR,
                         "mapping: Wendland matrix of %d structural points is numerically singular (condition "
                         "estimate %.2g): nearly coincident points?",
                         n, m->condition);
    }
    cholmod_free_sparse(&A, &w->cc);
    free(Ap);
    free(Ai);
    free(Ax);
    return rc;
}

/* W = Phi^-1 P and the Cholesky factor of the Schur complement S = P^T W. */
static int polynomial_part(fv_map_wendland *w, const double *ys, fv_error *err)
{
    const int n = w->n, np = w->np;
    int rc = FV_OK;
    cholmod_dense *P = NULL, *Wd = NULL;
    if (!(P = cholmod_allocate_dense((size_t)n, (size_t)np, (size_t)n, CHOLMOD_REAL, &w->cc)))
        rc = fv_fail(err, FV_ERR_NOMEM, "mapping: polynomial columns");
    if (!rc) {
        double *px = P->x;
        for (int i = 0; i < n; i++)
            for (int k = 0; k < np; k++)
                px[i + (size_t)n * k] = poly(k, &ys[3 * i]);
        if (!(Wd = cholmod_solve(CHOLMOD_A, w->L, P, &w->cc)))
            rc = fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland solve (CHOLMOD status %d)", w->cc.status);
    }
    if (!rc && !(w->W = malloc(sizeof(double) * (size_t)n * (size_t)np)))
        rc = fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland polynomial solve");
    if (!rc) {
        memcpy(w->W, Wd->x, sizeof(double) * (size_t)n * (size_t)np);
        const double *px = P->x;
        for (int k = 0; k < np; k++)
            for (int l = 0; l < np; l++) {
                double s = 0;
                for (int i = 0; i < n; i++)
                    s += px[i + (size_t)n * k] * w->W[i + (size_t)n * l];
                w->S[k + np * l] = s;
            }
        if (LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', np, w->S, np))
            rc = fv_fail(err, FV_ERR_SINGULAR, "mapping: polynomial part of the Wendland spline is singular");
    }
    cholmod_free_dense(&P, &w->cc);
    cholmod_free_dense(&Wd, &w->cc);
    return rc;
}

/* E: the kernel rows of the aero points (CSR), and their polynomial rows. */
static int aero_rows(fv_map_wendland *w, const double *ys, const double *ya, int na, double r, neighbours *nh,
                     fv_error *err)
{
    const int np = w->np;
    int rc = FV_OK;
    w->erow = malloc(sizeof(int) * ((size_t)na + 1));
    w->Pa = malloc(sizeof(double) * (size_t)na * (size_t)np);
    w->B = cholmod_allocate_dense((size_t)w->n, 3, (size_t)w->n, CHOLMOD_REAL, &w->cc);
    if (!w->erow || !w->Pa || !w->B)
        rc = fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland aero rows");
    size_t ecap = 0, nz = 0;
    for (int j = 0; !rc && j < na; j++) {
        w->erow[j] = (int)nz;
        for (int k = 0; k < np; k++)
            w->Pa[(size_t)j * np + k] = poly(k, &ya[3 * j]);
        if ((rc = neighbours_of(nh, &ya[3 * j], r, err)))
            break;
        if (nz + (size_t)nh->nnb > ecap) {
            size_t nc = 2 * (nz + (size_t)nh->nnb) + 64;
            int *pi = realloc(w->ecol, sizeof(int) * nc);
            if (pi)
                w->ecol = pi;
            double *px = pi ? realloc(w->eval, sizeof(double) * nc) : NULL;
            if (!px) {
                rc = fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland aero rows");
                break;
            }
            w->eval = px;
            ecap = nc;
        }
        for (int s = 0; s < nh->nnb; s++) {
            w->ecol[nz] = nh->nb[s];
            w->eval[nz++] = kernel_at(&ys[3 * nh->nb[s]], &ya[3 * j], r);
        }
    }
    if (!rc)
        w->erow[na] = (int)nz;
    return rc;
}

/* Rescaling (Deparis, Forti & Quarteroni, SIAM J. Sci. Comput. 36,
 * 2014): g = E Phi^-1 1 is the kernel part's interpolant of the constant
 * 1, which sags between the points of a compact support (at edges
 * most); the kernel part of the displacement is divided by it at each
 * aero point. H stays linear, its rows at the structural points are
 * unchanged (g = 1 there), and linear fields stay exact (their kernel
 * part is zero); with a fixed number of neighbours per support the
 * error then still converges instead of saturating (docs/MAPPING.md). */
static int rescaling(fv_map_wendland *w, int na, fv_error *err)
{
    const int n = w->n;
    int rc = FV_OK;
    if (!(w->ginv = malloc(sizeof(double) * (size_t)na)))
        rc = fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland rescaling");
    if (!rc) {
        double *b = w->B->x;
        for (int i = 0; i < 3 * n; i++)
            b[i] = i < n ? 1.0 : 0.0;
        if (!cholmod_solve2(CHOLMOD_A, w->L, w->B, NULL, &w->X, NULL, &w->Y, &w->E, &w->cc))
            rc = fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland solve (CHOLMOD status %d)", w->cc.status);
    }
    for (int j = 0; !rc && j < na; j++) {
        const double *al = w->X->x;
        double g = 0;
        for (int e = w->erow[j]; e < w->erow[j + 1]; e++)
            g += w->eval[e] * al[w->ecol[e]];
        /* an aero point its supports barely reach (g far below 1: not
         * with the auto radius) is left unscaled rather than amplified */
        w->ginv[j] = g > 0.1 ? 1.0 / g : 1.0;
    }
    return rc;
}

int fv_map_wendland_build(fv_mapping *m, const double *ys, const double *ya, int np, double r, fv_error *err)
{
    const int n = m->ns, na = m->na;
    fv_map_wendland *w = calloc(1, sizeof *w);
    if (!w)
        return fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland operator");
    m->w = w;
    w->n = n;
    w->np = np;
    cholmod_start(&w->cc);
    w->cc.print = 0; /* the library never prints: failures come back as fv_error */
    neighbours nh = {.nb = NULL, .nnb = 0, .cap = 0};
    if (fv_map_grid_build(&nh.g, ys, n))
        return fv_fail(err, FV_ERR_NOMEM, "mapping: neighbour grid");
    int rc = kernel_factor(m, w, ys, r, &nh, err);
    if (!rc)
        rc = polynomial_part(w, ys, err);
    if (!rc)
        rc = aero_rows(w, ys, ya, na, r, &nh, err);
    if (!rc)
        rc = rescaling(w, na, err);
    free(nh.nb);
    fv_map_grid_free(&nh.g);
    return rc;
}

static int w_solve(const fv_map_wendland *cw, fv_error *err)
{
    fv_map_wendland *w = (fv_map_wendland *)cw; /* scratch only: handles are not shared between threads */
    if (!cholmod_solve2(CHOLMOD_A, w->L, w->B, NULL, &w->X, NULL, &w->Y, &w->E, &w->cc))
        return fv_fail(err, FV_ERR_NOMEM, "mapping: Wendland solve (CHOLMOD status %d)", w->cc.status);
    return FV_OK;
}

/* (W^T b)_kc: column k of W against column c of the n x 3 b */
static double wt_b(const fv_map_wendland *w, const double *b, int k, int c)
{
    const int n = w->n;
    double s = 0;
    const double *wk = &w->W[(size_t)n * k];
    for (int i = 0; i < n; i++)
        s += wk[i] * b[i + (size_t)n * c];
    return s;
}

int fv_map_wendland_displace(const fv_mapping *m, const double *us, double *ua, fv_error *err)
{
    const fv_map_wendland *w = m->w;
    const int n = w->n, np = w->np;
    double *b = w->B->x;
    for (int i = 0; i < n; i++)
        for (int c = 0; c < 3; c++)
            b[i + (size_t)n * c] = us[3 * i + c];
    /* beta = S^-1 W^T u, gamma = Phi^-1 u - W beta */
    double beta[12] = {0};
    for (int k = 0; k < np; k++)
        for (int c = 0; c < 3; c++)
            beta[k + np * c] = wt_b(w, b, k, c);
    s_solve(w, beta, 3);
    int rc = w_solve(w, err);
    if (rc)
        return rc;
    double *gam = w->X->x;
    for (int c = 0; c < 3; c++)
        for (int k = 0; k < np; k++) {
            const double *wk = &w->W[(size_t)n * k];
            double bk = beta[k + np * c];
            for (int i = 0; i < n; i++)
                gam[i + (size_t)n * c] -= wk[i] * bk;
        }
    for (int j = 0; j < m->na; j++) {
        double u[3] = {0, 0, 0};
        for (int e = w->erow[j]; e < w->erow[j + 1]; e++) {
            const double v = w->eval[e];
            const int i = w->ecol[e];
            for (int c = 0; c < 3; c++)
                u[c] += v * gam[i + (size_t)n * c];
        }
        for (int c = 0; c < 3; c++)
            u[c] *= w->ginv[j];
        for (int c = 0; c < 3; c++)
            for (int k = 0; k < np; k++)
                u[c] += w->Pa[(size_t)j * np + k] * beta[k + np * c];
        for (int c = 0; c < 3; c++)
            ua[3 * j + c] = u[c];
    }
    return FV_OK;
}

int fv_map_wendland_forces(const fv_mapping *m, const double *fa, double *fs, fv_error *err)
{
    const fv_map_wendland *w = m->w;
    const int n = w->n, np = w->np;
    double *b = w->B->x;
    memset(b, 0, sizeof(double) * 3 * (size_t)n);
    /* g = E^T f, q = Pa^T f */
    double q[12] = {0};
    for (int j = 0; j < m->na; j++) {
        const double *f = &fa[3 * j];
        for (int e = w->erow[j]; e < w->erow[j + 1]; e++) {
            const double v = w->eval[e] * w->ginv[j];
            const int i = w->ecol[e];
            for (int c = 0; c < 3; c++)
                b[i + (size_t)n * c] += v * f[c];
        }
        for (int c = 0; c < 3; c++)
            for (int k = 0; k < np; k++)
                q[k + np * c] += w->Pa[(size_t)j * np + k] * f[c];
    }
    /* z = S^-1 (q - W^T g); f_s = Phi^-1 g + W z */
    for (int k = 0; k < np; k++)
        for (int c = 0; c < 3; c++)
            q[k + np * c] -= wt_b(w, b, k, c);
    s_solve(w, q, 3);
    int rc = w_solve(w, err);
    if (rc)
        return rc;
    const double *h = w->X->x;
    for (int i = 0; i < n; i++)
        for (int c = 0; c < 3; c++) {
            double s = h[i + (size_t)n * c];
            for (int k = 0; k < np; k++)
                s += w->W[i + (size_t)n * k] * q[k + np * c];
            fs[3 * i + c] = s;
        }
    return FV_OK;
}
