/* Trim to a lift: the angle of attack at which the lift of both semi-wings
 * equals the target, found by secant steps on alpha through any fv_aero_fn
 * (the in-process solver or the server). On one node set every step is a
 * flow-only re-solve: the circulations are linear in (cos a, sin a), so the
 * factorisation is reused and each step costs O(N). Lift is a smooth,
 * nearly sine-shaped function of alpha in the range the lattice is valid for,
 * so the secant converges in a few steps; a target that needs
 * |alpha| > trim.alpha_max_deg, or a lift that does not change with alpha, is
 * "trim not reachable" and an error naming it. */
#include "flexvlm/coupling.h"

#include <math.h>
#include <string.h>

int fv_trim_target(const fv_case *c, double *target, fv_error *err)
{
    switch (c->trim.kind) {
    case FV_TRIM_NZ:
        if (!(c->weight > 0.0))
            return fv_fail(err, FV_ERR_INVALID, "trim.nz: needs the aircraft weight (\"weight\" > 0)");
        *target = c->trim.nz * c->weight;
        return FV_OK;
    case FV_TRIM_LIFT:
        *target = c->trim.lift;
        return FV_OK;
    default:
        return fv_fail(err, FV_ERR_INVALID, "trim: the case has no trim");
    }
}

double fv_trim_load_factor(const fv_case *c)
{
    if (c->trim.kind == FV_TRIM_NZ)
        return c->trim.nz;
    if (c->trim.kind == FV_TRIM_LIFT && c->weight > 0.0)
        return c->trim.lift / c->weight;
    return 1.0;
}

static int eval(fv_aero_fn aero, void *ctx, const double *xyz, fv_flow *f, double alpha, int inc, int it,
                fv_results *res, fv_trim_result *out, double *lift, fv_error *err)
{
    f->alpha_deg = alpha;
    int rc = aero(ctx, xyz, f, inc, it, res, err);
    out->evaluations++;
    if (rc)
        return rc;
    *lift = res->lift;
    return FV_OK;
}

int fv_trim_solve(const fv_trim *t, double target, fv_aero_fn aero, void *ctx, const double *xyz,
                  const fv_flow *flow, double alpha_start_deg, int increment, int iteration,
                  fv_results *res, fv_trim_result *out, fv_error *err)
{
    memset(out, 0, sizeof *out);
    out->target = target;
    if (!isfinite(target) || target == 0.0)
        return fv_fail(err, FV_ERR_INVALID, "trim: target lift %g N must be finite and non-zero", target);
    const double amax = t->alpha_max_deg, tol = t->tolerance * fabs(target);
    fv_flow f = *flow;
    double a0 = fmax(-amax, fmin(amax, alpha_start_deg)), L0, L1;
    int rc = eval(aero, ctx, xyz, &f, a0, increment, iteration, res, out, &L0, err);
    if (rc)
        return rc;
    /* Second point one degree towards the target (the lift grows with alpha). */
    double a1 = a0 + (L0 < target ? 1.0 : -1.0);
    if (fabs(a1) > amax)
        a1 = a0 - (a1 - a0);
    int clamped = 0;
    if (fabs(L0 - target) <= tol) {
        out->alpha_deg = a0;
        out->lift = L0;
        return FV_OK;
    }
    for (int k = 0; k < t->max_iterations; k++) {
        rc = eval(aero, ctx, xyz, &f, a1, increment, iteration, res, out, &L1, err);
        if (rc)
            return rc;
        if (fabs(L1 - target) <= tol) {
            out->alpha_deg = a1;
            out->lift = L1;
            out->iterations = k + 1;
            return FV_OK;
        }
        if (!(fabs(L1 - L0) > 1e-14 * (fabs(L1) + fabs(L0))))
            return fv_fail(err, FV_ERR_CONVERGENCE,
                           "trim: lift %g N does not change with alpha near %g deg; target %g N not reachable",
                           L1, a1, target);
        double a2 = a1 + (target - L1) * (a1 - a0) / (L1 - L0);
        if (!isfinite(a2))
            return fv_fail(err, FV_ERR_CONVERGENCE, "trim: secant step not finite at alpha %g deg", a1);
        if (fabs(a2) > amax) {
            /* One try at the limit: if the lift there still falls short, the
             * target is out of reach. */
            if (clamped)
                return fv_fail(err, FV_ERR_CONVERGENCE,
                               "trim: target lift %g N not reachable within |alpha| <= %g deg "
                               "(trim.alpha_max_deg): lift at %g deg is %g N",
                               target, amax, a1, L1);
            a2 = a2 > 0 ? amax : -amax;
            clamped = 1;
        }
        a0 = a1;
        L0 = L1;
        a1 = a2;
    }
    return fv_fail(err, FV_ERR_CONVERGENCE,
                   "trim: not converged after %d steps (trim.max_iterations): alpha %g deg, lift %g N, target %g N",
                   t->max_iterations, a1, L0, target);
}
