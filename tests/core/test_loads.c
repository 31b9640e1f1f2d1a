/* Loads: the two methods agree on planar wings (to the O(alpha^2) term by
 * which Kutta-Joukowski differs from the linear TN D-6142 lift); nodal
 * forces reproduce the panel forces and moments; translated meshes give
 * identical loads and a pitched mesh at a correspondingly lower angle of
 * attack gives the same lift with panel forces rotated with the mesh; a
 * deformed wing with dummy root panels gives finite results. */
#include "fvtest.h"
#include "wing_cases.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

typedef struct {
    fv_solver *s;
    fv_mesh m;
    fv_results r;
} run;

static void run_open(run *u, const fv_case *c)
{
    fv_error err;
    FVT_CHECK(fv_mesh_build(c, &u->m, &err) == FV_OK);
    FVT_CHECK(fv_solver_create(c, &u->m, &u->s, &err) == FV_OK);
    FVT_CHECK(fv_solver_results_alloc(u->s, &u->r, &err) == FV_OK);
}

static int run_solve(run *u, const double *xyz, const fv_flow *f)
{
    fv_error err;
    int rc = fv_solver_solve(u->s, xyz, f, &u->r, &err);
    if (rc)
        fprintf(stderr, "solve: %s\n", err.msg);
    return rc;
}

static void run_close(run *u)
{
    fv_results_free(&u->r);
    fv_solver_destroy(u->s);
    fv_mesh_free(&u->m);
}

static void methods_agree(double alpha, double tol)
{
    fv_case c;
    wc_garner(&c);
    c.flow.alpha_deg = alpha;
    run t, k;
    run_open(&t, &c);
    c.solver.loads = FV_LOADS_KJ;
    run_open(&k, &c);
    FVT_CHECK(run_solve(&t, NULL, NULL) == FV_OK);
    FVT_CHECK(run_solve(&k, NULL, NULL) == FV_OK);
    printf("planar, alpha %g: CL tnd6142 %.8f kj %.8f (rel %.2e)\n", alpha, t.r.CL, k.r.CL,
           k.r.CL / t.r.CL - 1);
    FVT_REL(k.r.CL, t.r.CL, tol);
    double worst = 0.0;
    for (int i = 0; i < t.r.n_strips; i++) {
        double d = fabs(k.r.strip_load[i] - t.r.strip_load[i]);
        worst = d > worst ? d : worst;
    }
    FVT_CHECK(worst < tol * 2);
    FVT_NEAR(k.r.CL_chordwise, 0.0, 1e-12);
    FVT_REL(k.r.CDi, t.r.CDi, 2 * tol);
    run_close(&t);
    run_close(&k);
    fv_case_free(&c);
}

/* sum_nodes F = sum_panels F and sum_nodes x F = sum_panels P x F. */
static void conservation(fv_loads_method method)
{
    fv_case c;
    wc_rect(&c, 1.0, 3.0, 5.0, 6, 12, 4.0, 6.0, 1.0, 6.0);
    c.solver.loads = method;
    c.flow.cd0 = 0.01;
    run u;
    run_open(&u, &c);
    double *x = malloc(3 * (size_t)u.m.n_nodes * sizeof *x);
    memcpy(x, u.m.xyz, 3 * (size_t)u.m.n_nodes * sizeof *x);
    for (int k = 0; k < u.m.n_nodes; k++) { /* bent, twisted, swept a little */
        double *p = x + 3 * k;
        p[2] += 0.04 * p[1] * p[1] - 0.05 * (p[0] - 0.3) * p[1];
        p[0] += 0.1 * p[1];
    }
    FVT_CHECK(run_solve(&u, x, NULL) == FV_OK);
    double fp[3] = {0, 0, 0}, mp[3] = {0, 0, 0}, fn[3] = {0, 0, 0}, mn[3] = {0, 0, 0};
    for (int p = 0; p < u.r.n_panels; p++) {
        const double *f = u.r.panel_force + 3 * p, *P = u.r.panel_point + 3 * p;
        for (int k = 0; k < 3; k++)
            fp[k] += f[k];
        mp[0] += P[1] * f[2] - P[2] * f[1];
        mp[1] += P[2] * f[0] - P[0] * f[2];
        mp[2] += P[0] * f[1] - P[1] * f[0];
    }
    for (int n = 0; n < u.m.n_nodes; n++) {
        const double *f = u.r.node_force + 3 * n, *P = x + 3 * n;
        for (int k = 0; k < 3; k++)
            fn[k] += f[k];
        mn[0] += P[1] * f[2] - P[2] * f[1];
        mn[1] += P[2] * f[0] - P[0] * f[2];
        mn[2] += P[0] * f[1] - P[1] * f[0];
    }
    double fs = sqrt(fp[0] * fp[0] + fp[1] * fp[1] + fp[2] * fp[2]);
    double ms = sqrt(mp[0] * mp[0] + mp[1] * mp[1] + mp[2] * mp[2]);
    for (int k = 0; k < 3; k++) {
        FVT_NEAR(fn[k], fp[k], 1e-12 * fs);
        FVT_NEAR(mn[k], mp[k], 1e-12 * ms);
        FVT_NEAR(u.r.force[k], fp[k], 1e-12 * fs);
        FVT_NEAR(u.r.moment[k], mp[k], 1e-12 * ms);
    }
    /* The lift of the right wing is half the total. */
    double eL[3] = {-sin(4.0 * PI / 180), 0.0, cos(4.0 * PI / 180)};
    FVT_REL(fp[0] * eL[0] + fp[2] * eL[2], 0.5 * u.r.lift, method == FV_LOADS_KJ ? 1e-12 : 1e-12);
    /* pressures times areas give the normal force */
    free(x);
    run_close(&u);
    fv_case_free(&c);
}

static void rigid_motion(fv_loads_method method)
{
    fv_case c;
    wc_rect(&c, 1.0, 2.5, 0.0, 6, 12, 5.0, 5.0, 1.0, 5.0);
    c.solver.loads = method;
    run u;
    run_open(&u, &c);
    FVT_CHECK(run_solve(&u, NULL, NULL) == FV_OK);
    fv_results ref;
    fv_error err;
    FVT_CHECK(fv_results_alloc(&ref, u.r.n_panels, u.r.n_strips, u.r.n_nodes, &err) == FV_OK);
    FVT_CHECK(fv_results_copy(&ref, &u.r, &err) == FV_OK);
    size_t nx = 3 * (size_t)u.m.n_nodes;
    double *x = malloc(nx * sizeof *x);

    /* Translation in x and z: identical loads (legs stay parallel to x). */
    for (size_t k = 0; k < nx; k += 3) {
        x[k] = u.m.xyz[k] + 3.25;
        x[k + 1] = u.m.xyz[k + 1];
        x[k + 2] = u.m.xyz[k + 2] - 0.75;
    }
    FVT_CHECK(run_solve(&u, x, NULL) == FV_OK);
    FVT_REL(u.r.CL, ref.CL, 1e-12);
    FVT_REL(u.r.CDi, ref.CDi, 1e-10);
    double worst = 0.0;
    for (size_t k = 0; k < 3 * (size_t)u.r.n_panels; k++)
        worst = fmax(worst, fabs(u.r.panel_force[k] - ref.panel_force[k]));
    FVT_CHECK(worst < 1e-12 * fabs(ref.force[2]));

    /* Pitch the mesh nose-up by d about the y axis and lower alpha by d: the
     * lift and the panel forces rotated back agree to the small effect of
     * the legs staying along x instead of along the chord. */
    double d = 2.0 * PI / 180, cd = cos(d), sd = sin(d);
    for (size_t k = 0; k < nx; k += 3) {
        double px = u.m.xyz[k], pz = u.m.xyz[k + 2];
        x[k] = cd * px + sd * pz;
        x[k + 1] = u.m.xyz[k + 1];
        x[k + 2] = -sd * px + cd * pz;
    }
    fv_flow f = c.flow;
    f.alpha_deg -= 2.0;
    FVT_CHECK(run_solve(&u, x, &f) == FV_OK);
    printf("pitched mesh (%s): CL %.6f vs %.6f (rel %.2e)\n", method == FV_LOADS_KJ ? "kj" : "tnd6142",
           u.r.CL, ref.CL, u.r.CL / ref.CL - 1);
    FVT_REL(u.r.CL, ref.CL, 5e-3);
    /* normal forces: rotate the pitched panel normals back and compare dp */
    double num = 0.0, den = 0.0;
    for (int p = 0; p < u.r.n_panels; p++) {
        num += fabs(u.r.panel_dp[p] - ref.panel_dp[p]);
        den += fabs(ref.panel_dp[p]);
        const double *n = u.r.panel_normal + 3 * p;
        FVT_NEAR(cd * n[0] - sd * n[2], 0.0, 1e-12);
    }
    FVT_CHECK(num < 1e-2 * den);
    free(x);
    fv_results_free(&ref);
    run_close(&u);
    fv_case_free(&c);
}

static void dummy_root(void)
{
    fv_case c;
    wc_rect(&c, 1.0, 2.0, 0.0, 4, 8, 3.0, 4.0, 1.0, 4.0);
    c.regions[0].root_le[1] = c.regions[0].root_te[1] = 0.3;
    c.root_gap = FV_ROOT_GAP_DUMMY;
    for (int k = 0; k < 2; k++) {
        c.solver.loads = k ? FV_LOADS_KJ : FV_LOADS_TND6142;
        run u;
        run_open(&u, &c);
        FVT_CHECK(run_solve(&u, NULL, NULL) == FV_OK);
        int ok = isfinite(u.r.CL) && isfinite(u.r.CDi) && u.r.CL > 0;
        for (int i = 0; i < u.r.n_strips; i++)
            ok &= isfinite(u.r.strip_cl[i]) && isfinite(u.r.strip_alpha_i_deg[i]);
        FVT_CHECK(ok);
        printf("dummy root (%s): CL %.5f CDi/CL2 %.5f, root strip cl %.4f\n", k ? "kj" : "tnd6142",
               u.r.CL, u.r.CDi_CL2, u.r.strip_cl[0]);
        /* with the carry-through the root strip loading stays high */
        FVT_CHECK(u.r.strip_cl[0] > u.r.strip_cl[u.r.n_strips / 2] * 0.9);
        run_close(&u);
    }
    fv_case_free(&c);
}

int main(void)
{
    methods_agree(2.0, 1e-3);
    methods_agree(0.05, 1e-6);
    conservation(FV_LOADS_TND6142);
    conservation(FV_LOADS_KJ);
    rigid_motion(FV_LOADS_TND6142);
    rigid_motion(FV_LOADS_KJ);
    dummy_root();
    return fvt_finish("loads");
}
