/* Static equilibrium of the beam: Newton-Raphson on the residual
 * r = f_int - f_ext with multiplicative rotation updates, inside a load
 * stepping loop that ramps from the last converged loads to the new ones,
 * halves the step when Newton fails (no convergence in max_iterations, a
 * non-finite value, or an update rotating a node by more than
 * max_rotation_step) and doubles it again after easy steps. From the second
 * step on, Newton starts from the extrapolation of the previous steps'
 * states (predictor.c) rather than from the last one. The tangent is
 * assembled in LAPACK band storage (the beam is a chain: half-bandwidth 11)
 * and includes the load stiffness of the linked-point moments, so Newton
 * stays quadratic for follower-like moment arms. */
#include "beam_impl.h"

#include "rotation.h"

#include <lapacke.h>
#include <math.h>
#include <float.h>
#include <string.h>

#define KL FVB_KL
#define KU FVB_KU
#define LDAB FVB_LDAB

static void path_at(fv_beam *b, double lam)
{
    int n = b->n;
    for (int i = 0; i < 3 * n; i++) {
        b->path.F[i] = b->applied.F[i] + lam * (b->target.F[i] - b->applied.F[i]);
        b->path.M[i] = b->applied.M[i] + lam * (b->target.M[i] - b->applied.M[i]);
    }
    for (int i = 0; i < 9 * n; i++)
        b->path.B[i] = b->applied.B[i] + lam * (b->target.B[i] - b->applied.B[i]);
    b->path.g = b->applied.g + lam * (b->target.g - b->applied.g);
}

static void band_add(double *ab, int i, int j, double v)
{
    ab[(size_t)j * LDAB + KL + KU + i - j] += v;
}

/* Residual into b->rhs (free dofs, node k >= 1 at 6 (k - 1)); returns its
 * infinity norm and the load scale in *scale. */
static double eval_residual(fv_beam *b, double *scale)
{
    int n = b->n;
    memset(b->fint, 0, sizeof(double) * 6 * (size_t)n);
    double f[12];
    for (int e = 0; e < n - 1; e++) {
        fvb_element_force(&b->el[e], &b->u[3 * e], &b->u[3 * e + 3], &b->q[4 * e], &b->q[4 * e + 4], f, NULL);
        for (int i = 0; i < 12; i++)
            b->fint[6 * e + i] += f[i];
    }
    /* consistent end moments of the weight: external, so they enter f_int
     * with a minus sign (r = f_int - f_ext) */
    if (b->path.g != 0.0)
        for (int e = 0; e < n - 1; e++) {
            double ma[3];
            fvb_gravity_end_moment(b, &b->path, e, ma, NULL);
            for (int i = 0; i < 3; i++) {
                b->fint[6 * e + 3 + i] -= ma[i];
                b->fint[6 * e + 9 + i] += ma[i];
            }
        }
    double res = 0, sc = 0;
    for (int k = 1; k < n; k++) {
        double m[3];
        fvb_set_moment(b, &b->path, k, m);
        for (int i = 0; i < 3; i++) {
            double fe = b->path.F[3 * k + i], fi = b->fint[6 * k + i], mi = b->fint[6 * k + 3 + i];
            double r1 = fi - fe, r2 = mi - m[i];
            b->rhs[6 * (k - 1) + i] = -r1;
            b->rhs[6 * (k - 1) + 3 + i] = -r2;
            res = fmax(res, fmax(fabs(r1), fabs(r2)));
            sc = fmax(sc, fmax(fmax(fabs(fe), fabs(m[i])), fmax(fabs(fi), fabs(mi))));
        }
    }
    *scale = sc;
    return res;
}

/* The tangent d r / d (du, dw) into b->ab. Kept apart from the residual
 * because it costs ~25 residuals (a differenced element tangent) and the
 * residual that ends a Newton solve needs none. */
static void eval_tangent(fv_beam *b)
{
    int n = b->n, ndof = 6 * (n - 1);
    memset(b->ab, 0, sizeof(double) * LDAB * (size_t)ndof);
    double K[144];
    for (int e = 0; e < n - 1; e++) {
        fvb_element_tangent(&b->el[e], &b->u[3 * e], &b->u[3 * e + 3], &b->q[4 * e], &b->q[4 * e + 4], K);
        /* band entry (i, j) is ab[j (LDAB - 1) + i + KL + KU] */
        fvb_element_scatter(K, e, b->ab + KL + KU, LDAB - 1);
    }
    if (b->path.g != 0.0)
        for (int e = 0; e < n - 1; e++) {
            double ma[3], dm[9];
            fvb_gravity_end_moment(b, &b->path, e, ma, dm);
            /* d r_wa / d ub = -dm, d r_wa / d ua = +dm; node b the opposite */
            int wa = 6 * e + 3 - 6, wb = 6 * e + 9 - 6, xa = 6 * e - 6, xb = 6 * e;
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) {
                    double v = dm[3 * i + j];
                    if (wa >= 0) {
                        band_add(b->ab, wa + i, xb + j, -v);
                        if (xa >= 0)
                            band_add(b->ab, wa + i, xa + j, v);
                    }
                    band_add(b->ab, wb + i, xb + j, v);
                    if (xa >= 0)
                        band_add(b->ab, wb + i, xa + j, -v);
                }
        }
    for (int k = 1; k < n; k++) {
        /* d r / d w = -d (R B) x / d w = tr(C) I - C, C = R B */
        double R[9], C[9];
        fvb_quat_to_matrix(&b->q[4 * k], R);
        fvb_mat_mul(R, &b->path.B[9 * k], C);
        double tr = C[0] + C[4] + C[8];
        int g = 6 * (k - 1) + 3;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                band_add(b->ab, g + i, g + j, (i == j ? tr : 0.0) - C[3 * i + j]);
    }
}

double fvb_tangent_at_state(fv_beam *b)
{
    int n = b->n;
    memcpy(b->path.F, b->applied.F, sizeof(double) * 3 * (size_t)n);
    memcpy(b->path.M, b->applied.M, sizeof(double) * 3 * (size_t)n);
    memcpy(b->path.B, b->applied.B, sizeof(double) * 9 * (size_t)n);
    b->path.g = b->applied.g;
    double sc, res = eval_residual(b, &sc);
    eval_tangent(b);
    return res;
}

/* Newton at fixed loads b->path; 0 on convergence, -1 on failure. */
static int newton(fv_beam *b, int *iterations, double *residual)
{
    int n = b->n, ndof = 6 * (n - 1);
    const fv_beam_options *o = &b->opt;
    int inc_small = 0;
    for (int it = 0;; it++) {
        double scale, res = eval_residual(b, &scale);
        *residual = res;
        if (!isfinite(res))
            return -1;
        /* a displacement is only known to eps |u|, so the bar forces, and
         * with them the residual, to ~eps (EA / l) |u|: below that no
         * iteration can improve it */
        double umax = 0;
        for (int i = 0; i < 3 * n; i++)
            umax = fmax(umax, fabs(b->u[i]));
        double floor = 4.0 * DBL_EPSILON * b->k_axial_max * umax;
        if (res <= fmax(o->tolerance * scale, floor) || res == 0.0 || inc_small)
            return 0;
        if (it == o->max_iterations)
            return -1;
        ++*iterations;
        eval_tangent(b);
        lapack_int info = LAPACKE_dgbsv(LAPACK_COL_MAJOR, ndof, KL, KU, 1, b->ab, LDAB, b->ipiv, b->rhs, ndof);
        if (info != 0)
            return -1;
        double du = 0, dw = 0;
        for (int k = 1; k < n; k++)
            for (int i = 0; i < 3; i++) {
                double a = b->rhs[6 * (k - 1) + i], w = b->rhs[6 * (k - 1) + 3 + i];
                if (!isfinite(a) || !isfinite(w))
                    return -1;
                du = fmax(du, fabs(a));
                dw = fmax(dw, fabs(w));
            }
        if (dw > o->max_rotation_step)
            return -1;
        for (int k = 1; k < n; k++) {
            for (int i = 0; i < 3; i++)
                b->u[3 * k + i] += b->rhs[6 * (k - 1) + i];
            fvb_quat_spin(&b->q[4 * k], &b->rhs[6 * (k - 1) + 3]);
        }
        inc_small = du <= o->increment_tolerance * b->length && dw <= o->increment_tolerance;
    }
}

int fv_beam_solve(fv_beam *b, const fv_beam_loads *loads, fv_error *err)
{
    int rc = fvb_loads_reduce(b, loads, &b->target, err);
    if (rc)
        return rc;
    fv_beam_report *rep = &b->report;
    memset(rep, 0, sizeof *rep);
    int n = b->n;
    double lam = 0.0, dlam = 1.0 / b->opt.initial_steps, res = 0.0;
    fvb_history_clear(b);
    while (lam < 1.0) {
        double trial = lam + dlam >= 1.0 - 1e-12 ? 1.0 : lam + dlam;
        memcpy(b->u_save, b->u, sizeof(double) * 3 * (size_t)n);
        memcpy(b->q_save, b->q, sizeof(double) * 4 * (size_t)n);
        path_at(b, trial);
        if (b->opt.predictor)
            fvb_predict(b, lam, trial);
        int its = 0;
        if (newton(b, &its, &res) == 0) {
            rep->iterations += its;
            rep->steps++;
            if (b->opt.predictor)
                fvb_history_push(b, lam);
            lam = trial;
            if (its <= 4)
                dlam *= 2.0;
            continue;
        }
        rep->iterations += its;
        memcpy(b->u, b->u_save, sizeof(double) * 3 * (size_t)n);
        memcpy(b->q, b->q_save, sizeof(double) * 4 * (size_t)n);
        dlam *= 0.5;
        if (++rep->cutbacks > b->opt.max_cutbacks) {
            /* keep the loads of the state we stay in, for the next warm start */
            path_at(b, lam);
            double sc;
            rep->residual = eval_residual(b, &sc);
            fvb_nodal_set tmp = b->applied;
            b->applied = b->path;
            b->path = tmp;
            rep->load_reached = lam;
            return fv_fail(err, FV_ERR_CONVERGENCE,
                           "beam: Newton failed after %d step halvings; load level reached %.6g of this "
                           "load change (residual %.3g at the failed step)",
                           rep->cutbacks, lam, res);
        }
    }
    fvb_nodal_set tmp = b->applied;
    b->applied = b->target;
    b->target = tmp;
    rep->load_reached = 1.0;
    rep->residual = res;
    return FV_OK;
}
