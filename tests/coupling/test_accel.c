/* Accelerators on synthetic fixed-point problems with known answers:
 * - constant relaxation on x -> k x + b contracts the error by exactly
 *   |1 - w (1 - k)| per step (also for a map that diverges unrelaxed);
 * - Aitken on a scalar affine map hits the fixed point on its second update
 *   (w_2 = 1/(1-k)), so it converges in 2-3 evaluations;
 * - IQN-ILS on an affine map of dimension n is exact after n + 1 updates
 *   (the least-squares inverse Jacobian is exact once n independent
 *   differences are known), even when the plain iteration diverges; with
 *   columns reused across increments the next load level takes 1 update. */
#include "fvtest.h"
#include "flexvlm/coupling.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static fv_coupling config(fv_accel kind, double w, int reuse)
{
    fv_coupling k;
    memset(&k, 0, sizeof k);
    k.acceleration = kind;
    k.relaxation = w;
    k.iqn_reuse = reuse;
    return k;
}

static void affine(int n, const double *A, const double *b, const double *x, double *sx)
{
    for (int i = 0; i < n; i++) {
        sx[i] = b[i];
        for (int j = 0; j < n; j++)
            sx[i] += A[i * n + j] * x[j];
    }
}

static double err_norm(int n, const double *x, const double *ref)
{
    double s = 0.0, r = 0.0;
    for (int i = 0; i < n; i++) {
        s += (x[i] - ref[i]) * (x[i] - ref[i]);
        r += ref[i] * ref[i];
    }
    return sqrt(s / (r > 0 ? r : 1));
}

static void test_constant_rate(void)
{
    const double ks[] = { 0.8, -0.5, -3.0, 0.95 };
    const double ws[] = { 1.0, 0.5, 0.4, 0.3 };
    for (int c = 0; c < 4; c++) {
        double k = ks[c], w = ws[c], b = 2.0, xs = b / (1 - k);
        fv_coupling cfg = config(FV_ACCEL_CONSTANT, w, 0);
        fv_accelerator *a = NULL;
        fv_error err;
        FVT_CHECK(fv_accel_create(&cfg, 1, &a, &err) == FV_OK);
        fv_accel_new_increment(a);
        double x = 0.0, e0 = fabs(x - xs);
        for (int it = 0; it < 5; it++) {
            double sx = k * x + b, xn;
            FVT_CHECK(fv_accel_update(a, &x, &sx, &xn, &err) == FV_OK);
            double ratio = fabs(xn - xs) / fabs(x - xs);
            FVT_REL(ratio, fabs(1.0 - w * (1.0 - k)), 1e-9);
            x = xn;
        }
        FVT_REL(fv_accel_omega(a), w, 0);
        printf("constant k=%g w=%g: error %.3e -> %.3e in 5 steps (rate %.3f)\n",
               k, w, e0, fabs(x - xs), fabs(1.0 - w * (1.0 - k)));
        fv_accel_destroy(a);
    }
}

static void test_aitken_scalar(void)
{
    const double ks[] = { 0.8, -0.9, 0.99, 2.5 };
    for (int c = 0; c < 4; c++) {
        double k = ks[c], b = 1.5, xs = b / (1 - k);
        fv_coupling cfg = config(FV_ACCEL_AITKEN, 0.3, 0);
        fv_accelerator *a = NULL;
        fv_error err;
        FVT_CHECK(fv_accel_create(&cfg, 1, &a, &err) == FV_OK);
        fv_accel_new_increment(a);
        double x = 0.0;
        int it;
        for (it = 1; it <= 10; it++) {
            double sx = k * x + b, xn;
            if (fabs(sx - x) <= 1e-12 * fabs(xs))
                break;
            FVT_CHECK(fv_accel_update(a, &x, &sx, &xn, &err) == FV_OK);
            x = xn;
        }
        /* evaluation 3 is at x2 = x*: converged there */
        FVT_CHECK(it <= 3);
        FVT_NEAR(x, xs, 1e-12 * fabs(xs));
        FVT_REL(fv_accel_omega(a), 1.0 / (1.0 - k), 1e-10);
        printf("aitken k=%g: converged at evaluation %d, final w = %.6f (1/(1-k) = %.6f)\n",
               k, it, fv_accel_omega(a), 1.0 / (1.0 - k));
        fv_accel_destroy(a);
    }
}

/* Deterministic pseudo-random numbers in [-1, 1). */
static double lcg(unsigned long *s)
{
    *s = *s * 6364136223846793005UL + 1442695040888963407UL;
    return (double)((*s >> 11) & ((1UL << 52) - 1)) / (double)(1UL << 51) - 1.0;
}

static void solve_fixed_point(int n, const double *A, const double *b, double *xs)
{
    double *M = malloc(sizeof(double) * (size_t)(n * n));
    lapack_int *ipiv = malloc(sizeof(lapack_int) * (size_t)n);
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            M[i * n + j] = (i == j) - A[i * n + j];
        xs[i] = b[i];
    }
    FVT_CHECK(LAPACKE_dgesv(LAPACK_ROW_MAJOR, n, 1, M, n, ipiv, xs, 1) == 0);
    free(M);
    free(ipiv);
}

/* Runs IQN-ILS on x -> A x + b from x0, returns updates until exact. */
static int iqn_affine(fv_accelerator *a, int n, const double *A, const double *b,
                      const double *xs, double *x, int max_updates, double *final_err)
{
    double *sx = malloc(sizeof(double) * (size_t)n);
    double *xn = malloc(sizeof(double) * (size_t)n);
    fv_error err;
    int updates = 0;
    fv_accel_new_increment(a);
    for (; updates < max_updates; updates++) {
        if (err_norm(n, x, xs) < 1e-10)
            break;
        affine(n, A, b, x, sx);
        FVT_CHECK(fv_accel_update(a, x, sx, xn, &err) == FV_OK);
        memcpy(x, xn, sizeof(double) * (size_t)n);
    }
    *final_err = err_norm(n, x, xs);
    free(sx);
    free(xn);
    return updates;
}

static void test_iqn_affine(int n, double scale, unsigned long seed)
{
    unsigned long s = seed;
    double *A = malloc(sizeof(double) * (size_t)(n * n));
    double *b = malloc(sizeof(double) * (size_t)n);
    double *b2 = malloc(sizeof(double) * (size_t)n);
    double *xs = malloc(sizeof(double) * (size_t)n);
    double *x = calloc((size_t)n, sizeof(double));
    for (int i = 0; i < n * n; i++)
        A[i] = scale * lcg(&s) / sqrt((double)n);
    for (int i = 0; i < n; i++)
        b[i] = lcg(&s);
    solve_fixed_point(n, A, b, xs);

    fv_coupling cfg = config(FV_ACCEL_IQN_ILS, 0.5, 1);
    fv_accelerator *a = NULL;
    fv_error err;
    FVT_CHECK(fv_accel_create(&cfg, n, &a, &err) == FV_OK);
    double e;
    int updates = iqn_affine(a, n, A, b, xs, x, 3 * n, &e);
    printf("iqn-ils affine n=%d scale=%g: exact after %d updates (bound n+1 = %d), error %.2e\n",
           n, scale, updates, n + 1, e);
    FVT_CHECK(updates <= n + 1);
    FVT_CHECK(e < 1e-10);

    /* Next load level, same Jacobian: the reused columns make it exact in
     * one update. */
    for (int i = 0; i < n; i++)
        b2[i] = 2.0 * b[i];
    solve_fixed_point(n, A, b2, xs);
    updates = iqn_affine(a, n, A, b2, xs, x, 3 * n, &e);
    printf("iqn-ils reuse, second increment: %d update(s), error %.2e\n", updates, e);
    FVT_CHECK(updates == 1);
    FVT_CHECK(e < 1e-9);
    fv_accel_destroy(a);

    /* Without reuse the second increment starts from scratch again. */
    cfg.iqn_reuse = 0;
    FVT_CHECK(fv_accel_create(&cfg, n, &a, &err) == FV_OK);
    memset(x, 0, sizeof(double) * (size_t)n);
    solve_fixed_point(n, A, b, xs);
    iqn_affine(a, n, A, b, xs, x, 3 * n, &e);
    solve_fixed_point(n, A, b2, xs);
    updates = iqn_affine(a, n, A, b2, xs, x, 3 * n, &e);
    FVT_CHECK(updates > 1 && updates <= n + 1);
    FVT_CHECK(e < 1e-10);
    fv_accel_destroy(a);
    free(A);
    free(b);
    free(b2);
    free(xs);
    free(x);
}

static void test_bad_config(void)
{
    fv_coupling cfg = config(FV_ACCEL_AITKEN, 0.0, 0);
    fv_accelerator *a = (fv_accelerator *)&cfg;
    fv_error err;
    FVT_CHECK(fv_accel_create(&cfg, 3, &a, &err) == FV_ERR_INVALID);
    FVT_CHECK(a == NULL);
    FVT_CHECK(strstr(err.msg, "coupling.relaxation") != NULL);
    cfg = config((fv_accel)42, 0.5, 0);
    FVT_CHECK(fv_accel_create(&cfg, 3, &a, &err) == FV_ERR_INVALID);
    FVT_CHECK(strstr(err.msg, "coupling.acceleration") != NULL);
}

int main(void)
{
    test_constant_rate();
    test_aitken_scalar();
    test_iqn_affine(6, 0.5, 1);    /* contraction */
    test_iqn_affine(8, 2.0, 7);    /* plain iteration diverges */
    test_iqn_affine(40, 0.9, 3);
    test_bad_config();
    return fvt_finish("coupling/accel");
}
