/* fv_gmres (krylov.h): lockstep restarted GMRES, right-preconditioned by
 * LU factors, modified Gram-Schmidt, Givens rotations. */
#include "krylov.h"
#include "parallel.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Rows per chunk: 512 rows of y (4 KiB per vector) stay in L1 while eight
 * column streams of A pass by; smaller chunks start a prefetch stream per
 * 2 KiB segment and ran at a third of the speed (docs/PERFORMANCE.md). */
#define FV_MATVEC_ROWS 512
#define FV_MATVEC_MIN_PER_THREAD (1 << 18) /* matrix entries: ~0.3 ms of streaming */
#define FV_MATVEC_GROUP 8

typedef struct {
    const double *a;
    size_t n;
    int nrhs;
    const double *z;
    double *y;
} matvec_job;

/* Row block [b, e) of y = A z: each y[r] sums its row in column order, so
 * the bits depend neither on the block nor on the grouping. Columns go
 * eight at a time (one load and store of y per eight columns instead of
 * per column) and two vectors share one pass over A. */
static void matvec_rows(void *p, int b, int e, int worker)
{
    (void)worker;
    const matvec_job *J = p;
    const size_t n = J->n;
    const int two = J->nrhs == 2;
    double *restrict y0 = J->y, *restrict y1 = J->y + n;
    const double *z0 = J->z, *z1 = J->z + n;
    for (int r = b; r < e; r++)
        y0[r] = 0.0;
    if (two)
        for (int r = b; r < e; r++)
            y1[r] = 0.0;
    size_t c = 0;
    for (; c + FV_MATVEC_GROUP <= n; c += FV_MATVEC_GROUP) {
        const double *restrict ac[FV_MATVEC_GROUP];
        double s0[FV_MATVEC_GROUP], s1[FV_MATVEC_GROUP];
        for (int k = 0; k < FV_MATVEC_GROUP; k++) {
            ac[k] = J->a + (c + (size_t)k) * n;
            s0[k] = z0[c + (size_t)k];
            s1[k] = two ? z1[c + (size_t)k] : 0.0;
        }
        if (two) {
            for (int r = b; r < e; r++) {
                double u = y0[r], v = y1[r];
                for (int k = 0; k < FV_MATVEC_GROUP; k++) {
                    u += ac[k][r] * s0[k];
                    v += ac[k][r] * s1[k];
                }
                y0[r] = u;
                y1[r] = v;
            }
        } else {
            for (int r = b; r < e; r++) {
                double u = y0[r];
                for (int k = 0; k < FV_MATVEC_GROUP; k++)
                    u += ac[k][r] * s0[k];
                y0[r] = u;
            }
        }
    }
    for (; c < n; c++) {
        const double *restrict ac = J->a + c * n;
        const double s0 = z0[c], s1 = two ? z1[c] : 0.0;
        for (int r = b; r < e; r++)
            y0[r] += ac[r] * s0;
        if (two)
            for (int r = b; r < e; r++)
                y1[r] += ac[r] * s1;
    }
}

void fv_matvec(const double *a, int n, int nrhs, const double *z, double *y, int n_threads)
{
    matvec_job J = {a, (size_t)n, nrhs, z, y};
    int nt = fv_parallel_threads_for(n_threads, (double)n * (double)n, FV_MATVEC_MIN_PER_THREAD);
    fv_parallel_for(n, FV_MATVEC_ROWS, nt, matvec_rows, &J);
}

static double dot(const double *u, const double *v, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++)
        s += u[i] * v[i];
    return s;
}

static double norm2(const double *u, int n)
{
    return sqrt(dot(u, u, n));
}

/* One right-hand side's Krylov state within a cycle. */
typedef struct {
    double *v;        /* n x (m + 1) Arnoldi basis */
    double *zp;       /* n x m: M^-1 v_j, kept so that x += Z y needs no dgetrs */
    double *az;       /* n x m: A M^-1 v_j before orthogonalisation: A (Z y) needs no product */
    double *h;        /* (m + 1) x m Hessenberg, column-major */
    double *cs, *sn;  /* m Givens rotations */
    double *g;        /* m + 1: rotated residual vector */
    int steps;        /* basis vectors added in this cycle */
    int inner;        /* still extending its basis in this cycle */
    int done;         /* true residual <= rtol ||b|| */
    double bnorm, res0, res;
} rhs_state;

/* One dgetrs per vector: with one right-hand side OpenBLAS takes the
 * triangular-solve path that streams the factors once, with two it packs
 * them for dtrsm, which cost more than the two streams (4096: 6 ms per
 * vector against 15 ms for the pair). The _work entry skips LAPACKE's
 * scan of the whole N x N array for NaNs on every call (7 ms at 4096):
 * the factors are ours, made by a dgetrf that succeeded. */
int fv_lu_solve(const double *lu, const int *ipiv, int n, int nrhs, double *b)
{
    for (int c = 0; c < nrhs; c++) {
        lapack_int info = LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', n, 1, lu, n, ipiv, b + (size_t)c * n, n);
        if (info != 0)
            return (int)info;
    }
    return 0;
}

/* Single-precision factors stream half the bytes of double ones (4096:
 * 2.6 ms per vector against 6 ms). A preconditioner applied in single
 * precision is a slightly different operator on every vector; GMRES here
 * keeps every M^-1 v_j it used (rhs_state.zp) and the exact products
 * A M^-1 v_j, so the iterate and its true residual are exact whatever M^-1
 * did (the flexible form of GMRES): rounding M^-1 costs convergence speed
 * (cond(M) x 6e-8 per step), never accuracy. */
int fv_lu32_solve(const float *lu, const int *ipiv, int n, int nrhs, double *b, float *work)
{
    for (int c = 0; c < nrhs; c++) {
        double *bc = b + (size_t)c * n;
        for (int i = 0; i < n; i++)
            work[i] = (float)bc[i];
        lapack_int info = LAPACKE_sgetrs_work(LAPACK_COL_MAJOR, 'N', n, 1, lu, n, ipiv, work, n);
        if (info != 0)
            return (int)info;
        for (int i = 0; i < n; i++)
            bc[i] = (double)work[i];
    }
    return 0;
}

static int precondition(const fv_gmres_system *S, int ncols, double *w, float *work, fv_error *err)
{
    int info = S->lu ? fv_lu_solve(S->lu, S->ipiv, S->n, ncols, w)
                     : fv_lu32_solve(S->lu32, S->ipiv32, S->n, ncols, w, work);
    if (info != 0)
        return fv_fail(err, FV_ERR_SINGULAR, "GMRES preconditioner: dgetrs info %d", info);
    return FV_OK;
}

/* Relative residual of right-hand side k from r (its n entries). */
static void residual_norm(const fv_gmres_options *o, const double *rk, int n, rhs_state *st)
{
    double rn = norm2(rk, n);
    st->res = st->bnorm > 0.0 ? rn / st->bnorm : 0.0;
    st->done = st->res <= o->rtol;
}

/* r = b - A x for every right-hand side (A x given or computed). */
static void true_residuals(const fv_gmres_system *S, const fv_gmres_options *o, int nrhs,
                           const double *b, const double *x, double *r, rhs_state *st)
{
    const int n = S->n;
    if (S->ax0) {
        memcpy(r, S->ax0, sizeof(double) * (size_t)n * nrhs);
        for (int k = 0; k < nrhs; k++)
            if (st[k].bnorm == 0.0) /* its guess was zeroed: A x = 0 */
                memset(r + (size_t)k * n, 0, sizeof(double) * (size_t)n);
    } else
        fv_matvec(S->a, n, nrhs, x, r, S->n_threads);
    for (int k = 0; k < nrhs; k++) {
        double *rk = r + (size_t)k * n;
        const double *bk = b + (size_t)k * n;
        for (int i = 0; i < n; i++)
            rk[i] = bk[i] - rk[i];
        residual_norm(o, rk, n, &st[k]);
    }
}

/* Adds the new vector w = A M^-1 v_j to the basis of st; updates the
 * rotated residual. Returns 0, or -1 if a number is not finite. */
static int arnoldi_step(rhs_state *st, int n, int m, double *w, double rtol)
{
    const int j = st->steps;
    double *hj = st->h + (size_t)j * (m + 1);
    for (int i = 0; i <= j; i++) {
        const double *vi = st->v + (size_t)i * n;
        double hij = dot(w, vi, n);
        for (int l = 0; l < n; l++)
            w[l] -= hij * vi[l];
        hj[i] = hij;
    }
    double hn = norm2(w, n);
    hj[j + 1] = hn;
    if (!isfinite(hn))
        return -1;
    double *vn = st->v + (size_t)(j + 1) * n;
    if (hn > 0.0)
        for (int l = 0; l < n; l++)
            vn[l] = w[l] / hn;
    for (int i = 0; i < j; i++) {
        double t = st->cs[i] * hj[i] + st->sn[i] * hj[i + 1];
        hj[i + 1] = -st->sn[i] * hj[i] + st->cs[i] * hj[i + 1];
        hj[i] = t;
    }
    double d = hypot(hj[j], hj[j + 1]);
    double c = d > 0.0 ? hj[j] / d : 1.0, s = d > 0.0 ? hj[j + 1] / d : 0.0;
    st->cs[j] = c;
    st->sn[j] = s;
    hj[j] = d;
    hj[j + 1] = 0.0;
    st->g[j + 1] = -s * st->g[j];
    st->g[j] = c * st->g[j];
    st->steps = j + 1;
    double est = fabs(st->g[j + 1]) / st->bnorm;
    if (!isfinite(est))
        return -1;
    st->res = est;
    if (est <= rtol || hn == 0.0 || st->steps == m)
        st->inner = 0;
    return 0;
}

/* u = Z y = M^-1 V y, y solving the leading triangle of H: the cycle's
 * correction. A zero pivot (breakdown on a singular system) gives 0. */
static void correction(const rhs_state *st, int n, int m, double *u, double *y)
{
    const int k = st->steps;
    for (int i = k - 1; i >= 0; i--) {
        double s = st->g[i];
        for (int l = i + 1; l < k; l++)
            s -= st->h[i + (size_t)l * (m + 1)] * y[l];
        double d = st->h[i + (size_t)i * (m + 1)];
        y[i] = d != 0.0 ? s / d : 0.0;
    }
    memset(u, 0, sizeof(double) * (size_t)n);
    for (int i = 0; i < k; i++) {
        const double *zi = st->zp + (size_t)i * n;
        for (int l = 0; l < n; l++)
            u[l] += y[i] * zi[l];
    }
}

/* r -= A u = sum_i y_i (A z_i), with the y of correction(); au: n scratch. */
static void update_residual(const rhs_state *st, int n, const double *y, double *au, double *r)
{
    memset(au, 0, sizeof(double) * (size_t)n);
    for (int i = 0; i < st->steps; i++) {
        const double *ai = st->az + (size_t)i * n;
        for (int l = 0; l < n; l++)
            au[l] += y[i] * ai[l];
    }
    for (int l = 0; l < n; l++)
        r[l] -= au[l];
}

/* Could the residual observed so far reach rtol within the step budget? */
static int hopeless(const rhs_state *st, int taken, int max_steps, double rtol)
{
    if (taken < 3 || st->res <= rtol)
        return 0;
    if (!(st->res < st->res0))
        return 1;
    double rate = log(st->res / st->res0) / taken; /* < 0 */
    double need = log(rtol / st->res0) / rate;
    return need > max_steps;
}

/* The work arrays of one fv_gmres call, cut from one allocation: each
 * right-hand side's Krylov state, then the residuals r, the block w of
 * vectors in flight, their products z, the small solve y and the
 * single-precision scratch of the preconditioner. */
typedef struct {
    double *mem;
    rhs_state st[2];
    double *r, *w, *z, *y;
    float *work32;
} gmres_work;

static int work_open(gmres_work *wk, int n, int m, int nrhs, const double *b)
{
    size_t per = (size_t)n * (3 * m + 1) + (size_t)(m + 1) * m + 3 * (size_t)m + 1;
    size_t nf = (size_t)n / 2 + 1; /* n floats of single-precision scratch */
    double *mem = malloc(sizeof(double) * (per * nrhs + 3 * (size_t)n * nrhs + (size_t)m + nf));
    if (!mem)
        return 0;
    wk->mem = mem;
    rhs_state *st = wk->st;
    memset(st, 0, sizeof wk->st);
    double *p = mem;
    for (int k = 0; k < nrhs; k++) {
        st[k].v = p; p += (size_t)n * (m + 1);
        st[k].zp = p; p += (size_t)n * m;
        st[k].az = p; p += (size_t)n * m;
        st[k].h = p; p += (size_t)(m + 1) * m;
        st[k].cs = p; p += m;
        st[k].sn = p; p += m;
        st[k].g = p; p += m + 1;
        st[k].bnorm = norm2(b + (size_t)k * n, n);
    }
    wk->r = p, wk->w = p + (size_t)n * nrhs, wk->z = p + 2 * (size_t)n * nrhs;
    wk->y = p + 3 * (size_t)n * nrhs;
    wk->work32 = (float *)(wk->y + m);
    return 1;
}

/* A new cycle: every open right-hand side restarts its basis from its
 * current residual. */
static void cycle_start(gmres_work *wk, int nrhs, int n, int m)
{
    for (int k = 0; k < nrhs; k++) {
        rhs_state *s = &wk->st[k];
        s->steps = 0;
        s->inner = !s->done;
        if (s->done)
            continue;
        double beta = s->res * s->bnorm;
        const double *rk = wk->r + (size_t)k * n;
        for (int l = 0; l < n; l++)
            s->v[l] = rk[l] / beta;
        memset(s->g, 0, sizeof(double) * (size_t)(m + 1));
        s->g[0] = beta;
    }
}

/* The Arnoldi steps of one cycle, one block product for all right-hand
 * sides still extending their basis, until none is, *taken reaches
 * max_steps or one gives up (*gave_up). */
static int cycle_steps(const fv_gmres_system *S, const fv_gmres_options *o, int nrhs, int m, gmres_work *wk,
                       int *taken, int *gave_up, fv_error *err)
{
    const int n = S->n;
    rhs_state *st = wk->st;
    double *w = wk->w, *z = wk->z;
    int slot[2];
    for (;;) {
        int nc = 0;
        for (int k = 0; k < nrhs; k++)
            if (st[k].inner) {
                memcpy(w + (size_t)nc * n, st[k].v + (size_t)st[k].steps * n, sizeof(double) * (size_t)n);
                slot[nc++] = k;
            }
        if (!nc || *taken >= o->max_steps)
            break;
        int rc = precondition(S, nc, w, wk->work32, err);
        if (rc)
            return rc;
        for (int c = 0; c < nc; c++)
            memcpy(st[slot[c]].zp + (size_t)st[slot[c]].steps * n, w + (size_t)c * n,
                   sizeof(double) * (size_t)n);
        fv_matvec(S->a, n, nc, w, z, S->n_threads);
        (*taken)++;
        for (int c = 0; c < nc; c++) {
            rhs_state *s = &st[slot[c]];
            memcpy(s->az + (size_t)s->steps * n, z + (size_t)c * n, sizeof(double) * (size_t)n);
            if (arnoldi_step(s, n, m, z + (size_t)c * n, o->rtol)) {
                s->inner = 0;
                *gave_up = 1; /* not finite: the system is (numerically) singular */
            }
            if (o->abandon_early && s->inner && hopeless(s, *taken, o->max_steps, o->rtol))
                *gave_up = 1;
        }
        if (*gave_up)
            break;
    }
    return FV_OK;
}

/* x += Z y and r -= A Z y for every right-hand side that moved */
static void cycle_end(const fv_gmres_options *o, int nrhs, int n, int m, gmres_work *wk, double *x)
{
    double *w = wk->w;
    for (int k = 0; k < nrhs; k++)
        if (!wk->st[k].done && wk->st[k].steps > 0) {
            correction(&wk->st[k], n, m, w, wk->y);
            double *xk = x + (size_t)k * n, *rk = wk->r + (size_t)k * n;
            for (int l = 0; l < n; l++)
                xk[l] += w[l];
            update_residual(&wk->st[k], n, wk->y, w, rk);
            residual_norm(o, rk, n, &wk->st[k]);
        }
}

int fv_gmres(const fv_gmres_system *S, const fv_gmres_options *o, int nrhs, const double *b,
             double *x, fv_gmres_report *rep, fv_error *err)
{
    const int n = S->n, m = o->restart < 1 ? 1 : o->restart;
    memset(rep, 0, sizeof *rep);
    if (nrhs < 1 || nrhs > 2 || n < 1)
        return fv_fail(err, FV_ERR_INVALID, "fv_gmres: %d right-hand sides of size %d", nrhs, n);
    if (!S->lu && !S->lu32)
        return fv_fail(err, FV_ERR_INVALID, "fv_gmres: no preconditioning factors");
    gmres_work wk;
    if (!work_open(&wk, n, m, nrhs, b))
        return fv_fail(err, FV_ERR_NOMEM, "GMRES work arrays (%d x %d)", n, m + 1);
    rhs_state *st = wk.st;
    int rc = FV_OK, taken = 0, gave_up = 0;

    for (int k = 0; k < nrhs; k++)
        if (st[k].bnorm == 0.0)
            memset(x + (size_t)k * n, 0, sizeof(double) * (size_t)n);
    true_residuals(S, o, nrhs, b, x, wk.r, st);
    for (int k = 0; k < nrhs; k++)
        st[k].res0 = st[k].res;
    for (;;) {
        int open = 0;
        for (int k = 0; k < nrhs; k++)
            open += !st[k].done;
        if (!open || taken >= o->max_steps || gave_up)
            break;
        cycle_start(&wk, nrhs, n, m);
        if ((rc = cycle_steps(S, o, nrhs, m, &wk, &taken, &gave_up, err)) || gave_up)
            break;
        cycle_end(o, nrhs, n, m, &wk, x);
    }
    if (!rc) {
        rep->converged = 1;
        for (int k = 0; k < nrhs; k++) {
            rep->converged &= st[k].done && !gave_up;
            rep->rel_residual[k] = st[k].res;
        }
    }
    rep->steps = taken;
    free(wk.mem);
    return rc;
}
