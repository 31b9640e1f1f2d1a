/* Start of a load step extrapolated from the converged states of the
 * previous steps of the same solve (the loads are linear in the load level
 * lam, so those states lie on one path). Newton from the last converged
 * state spends its first iteration on what amounts to the tangent predictor,
 * error ~ x'' dlam^2 / 2, and the short, nearly inextensible elements turn
 * that error into residuals ~1e6 times the loads; quadratic extrapolation
 * through the last three states starts with an error ~ x''' dlam^3, and the
 * last two give the secant, ~ x'' dlam^2, at no tangent. Only the start
 * changes: Newton, its convergence test and the step halving are the same.
 * Rotations are extrapolated as spins relative to the last state, the way
 * Newton updates them. */
#include "beam_impl.h"

#include "rotation.h"

#include <string.h>

void fvb_history_clear(fv_beam *b) { b->n_hist = 0; }

void fvb_history_push(fv_beam *b, double lam)
{
    int n = b->n;
    /* hist 0 is the newest */
    double *u1 = b->hist_u[1], *q1 = b->hist_q[1];
    b->hist_u[1] = b->hist_u[0];
    b->hist_q[1] = b->hist_q[0];
    b->hist_lam[1] = b->hist_lam[0];
    b->hist_u[0] = u1;
    b->hist_q[0] = q1;
    b->hist_lam[0] = lam;
    memcpy(u1, b->u_save, sizeof(double) * 3 * (size_t)n);
    memcpy(q1, b->q_save, sizeof(double) * 4 * (size_t)n);
    if (b->n_hist < 2)
        b->n_hist++;
}

/* spin w with exp(w) q0 = q (the rotation from q0 to q, spatial) */
static void spin_between(const double q0[4], const double q[4], double w[3])
{
    double c[4] = {q0[0], -q0[1], -q0[2], -q0[3]}, r[4];
    fvb_quat_mul(q, c, r);
    fvb_quat_to_rotvec(r, w);
}

void fvb_predict(fv_beam *b, double lam, double trial)
{
    if (b->n_hist == 0)
        return;
    /* Lagrange weights for the value at trial of the states at hist 0 and
     * hist 1; the current state (at lam) is the origin of the spins, so its
     * weight is not needed */
    int quad = b->n_hist == 2;
    double l0 = lam, l1 = b->hist_lam[0], l2 = b->hist_lam[1], t = trial;
    double c1 = quad ? (t - l0) * (t - l2) / ((l1 - l0) * (l1 - l2)) : (t - l0) / (l1 - l0);
    double c2 = quad ? (t - l0) * (t - l1) / ((l2 - l0) * (l2 - l1)) : 0.0;
    const double *u1 = b->hist_u[0], *u2 = b->hist_u[1], *q1 = b->hist_q[0], *q2 = b->hist_q[1];
    for (int k = 1; k < b->n; k++) {
        double w1[3], w2[3] = {0, 0, 0}, w[3];
        spin_between(&b->q[4 * k], &q1[4 * k], w1);
        if (quad)
            spin_between(&b->q[4 * k], &q2[4 * k], w2);
        for (int i = 0; i < 3; i++) {
            double *u = &b->u[3 * k + i], u0 = *u;
            *u = u0 + c1 * (u1[3 * k + i] - u0) + (quad ? c2 * (u2[3 * k + i] - u0) : 0.0);
            w[i] = c1 * w1[i] + c2 * w2[i];
        }
        fvb_quat_spin(&b->q[4 * k], w);
    }
}
