/* Trim (src/coupling/trim.c, fv_coupled_run with c->trim).
 * Rigid: the lift at the trimmed alpha equals nz x weight to the stated
 * tolerance, the solve at that alpha gives the same lift again (an
 * independent solve), and the whole trim is flow-only: one geometry, one
 * factorisation, one basis solve however many secant steps. An unreachable
 * target is an error naming trim.alpha_max_deg.
 * Flexible (AE-249/B beam case): the converged flexible wing is trimmed
 * (a fresh solve of its nodes at alpha_trim gives the target lift), its alpha
 * differs from the rigid trim, and the rigid trim equals the standalone one. */
#include "fvtest.h"
#include "flexvlm/beam.h"
#include "flexvlm/flexvlm.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void rigid(void)
{
    fv_case c;
    fv_error e = {0, ""};
    char path[1024];
    FVT_CHECK(fv_case_load_file(fvt_source_path("examples/garner.json", path, sizeof path), &c, &e) == FV_OK);
    c.weight = 20.0;
    c.trim.kind = FV_TRIM_NZ;
    c.trim.nz = 2.5;
    FVT_CHECK(fv_case_validate(&c, &e) == FV_OK);
    fv_mesh m;
    fv_solver *s = NULL;
    fv_results r;
    FVT_CHECK(fv_mesh_build(&c, &m, &e) == FV_OK);
    FVT_CHECK(fv_solver_create(&c, &m, &s, &e) == FV_OK);
    FVT_CHECK(fv_solver_results_alloc(s, &r, &e) == FV_OK);
    double target = 0.0;
    FVT_CHECK(fv_trim_target(&c, &target, &e) == FV_OK);
    FVT_NEAR(target, 50.0, 0.0);
    fv_trim_result tr;
    int rc = fv_trim_solve(&c.trim, target, fv_aero_solver_fn, s, NULL, &c.flow, c.flow.alpha_deg, 0, 0, &r, &tr, &e);
    FVT_CHECK(rc == FV_OK);
    printf("rigid trim: nz 2.5 x 20 N -> alpha %.9f deg, lift %.12g N (%d secant steps, %d solves), CL %.6f\n",
           tr.alpha_deg, tr.lift, tr.iterations, tr.evaluations, r.CL);
    FVT_REL(r.lift, target, c.trim.tolerance);
    FVT_REL(r.nz, 2.5, c.trim.tolerance);
    FVT_NEAR(r.alpha_deg, tr.alpha_deg, 0.0);
    fv_solver_stats st;
    fv_solver_get_stats(s, &st);
    FVT_CHECK(st.n_geometry == 1 && st.n_assemble == 1 && st.n_factorise == 1 && st.n_solve + st.n_refine == 1);
    FVT_CHECK(tr.evaluations >= 3 && tr.evaluations <= 8);
    /* An independent solve at the trimmed alpha on a fresh handle. */
    fv_solver *s2 = NULL;
    fv_results r2;
    fv_flow f = c.flow;
    f.alpha_deg = tr.alpha_deg;
    FVT_CHECK(fv_solver_create(&c, &m, &s2, &e) == FV_OK);
    FVT_CHECK(fv_solver_results_alloc(s2, &r2, &e) == FV_OK);
    FVT_CHECK(fv_solver_solve(s2, NULL, &f, &r2, &e) == FV_OK);
    FVT_REL(r2.lift, target, 2.0 * c.trim.tolerance);
    /* Against the published Garner solve (CL 0.088114 at 2 deg): the planar
     * lattice's lift goes with sin(alpha) (the right-hand side), so
     * sin(alpha_trim) = sin(2 deg) CL_trim / 0.088114, to 1e-4 (the
     * published value's digits and the small induced-velocity terms). */
    double q = 0.5 * c.flow.density * c.flow.speed * c.flow.speed, d2r = 3.14159265358979323846 / 180.0;
    double alpha_pub = asin(sin(2.0 * d2r) * target / (q * c.s_ref) / 0.088114) / d2r;
    printf("alpha from the published CL: %.6f deg\n", alpha_pub);
    FVT_REL(tr.alpha_deg, alpha_pub, 1e-4);
    /* Unreachable: 1000 g. */
    c.trim.nz = 1000.0;
    FVT_CHECK(fv_trim_target(&c, &target, &e) == FV_OK);
    rc = fv_trim_solve(&c.trim, target, fv_aero_solver_fn, s, NULL, &c.flow, 0.0, 0, 0, &r, &tr, &e);
    printf("1000 g: rc %d: %s\n", rc, e.msg);
    FVT_CHECK(rc == FV_ERR_CONVERGENCE && strstr(e.msg, "trim.alpha_max_deg") && strstr(e.msg, "not reachable"));
    fv_results_free(&r);
    fv_results_free(&r2);
    fv_solver_destroy(s);
    fv_solver_destroy(s2);
    fv_mesh_free(&m);
    fv_case_free(&c);
}

static void flexible(void)
{
    fv_case c;
    fv_error e = {0, ""};
    char path[1024];
    FVT_CHECK(fv_case_load_file(fvt_source_path("examples/ae249_flexible.json", path, sizeof path), &c, &e) == FV_OK);
    /* Trim to the rigid wing's lift at 5 deg (16.37 N): weight 8 N, nz given. */
    c.weight = 8.0;
    c.trim.kind = FV_TRIM_NZ;
    c.trim.nz = 1.5;
    c.coupling.increments = 2;
    fv_mesh m;
    fv_solver *s = NULL;
    fv_structure_solver st;
    memset(&st, 0, sizeof st);
    FVT_CHECK(fv_mesh_build(&c, &m, &e) == FV_OK);
    FVT_CHECK(fv_solver_create(&c, &m, &s, &e) == FV_OK);
    FVT_CHECK(fv_beam_structure_create(&c, &m, NULL, &st, &e) == FV_OK);
    fv_coupled_result res;
    int rc = fv_coupled_run(&c, &m, fv_aero_solver_fn, s, &st, NULL, &res, &e);
    if (rc)
        fprintf(stderr, "coupled: %s\n", e.msg);
    FVT_CHECK(rc == FV_OK && res.converged && res.trimmed);
    printf("flexible trim nz 1.5 x 8 N: alpha %.6f deg flexible, %.6f deg rigid; lift %.9g N; tip dz %.5f m; "
           "%d iterations, %d trim solves\n", res.alpha_deg, res.alpha_rigid_deg, res.lift, res.tip_displacement[2],
           res.total_iterations, res.trim_evaluations);
    FVT_REL(res.lift, 12.0, c.trim.tolerance);
    FVT_REL(res.rigid.lift, 12.0, c.trim.tolerance);
    FVT_REL(res.nz, 1.5, c.trim.tolerance);
    FVT_NEAR(res.load_factor, 1.5, 0.0);
    FVT_CHECK(res.alpha_deg > res.alpha_rigid_deg + 0.5); /* the flexible wing washes out */
    /* The converged flexible shape is trimmed: a fresh solve at its alpha. */
    fv_solver *s2 = NULL;
    fv_results r2;
    fv_flow f = c.flow;
    f.alpha_deg = res.alpha_deg;
    FVT_CHECK(fv_solver_create(&c, &m, &s2, &e) == FV_OK);
    FVT_CHECK(fv_solver_results_alloc(s2, &r2, &e) == FV_OK);
    FVT_CHECK(fv_solver_solve(s2, res.xyz, &f, &r2, &e) == FV_OK);
    FVT_REL(r2.lift, 12.0, 2.0 * c.trim.tolerance);
    /* Rigid trim inside the run = standalone rigid trim. */
    fv_trim_result tr;
    double target = 12.0;
    FVT_CHECK(fv_trim_solve(&c.trim, target, fv_aero_solver_fn, s2, NULL, &c.flow, 0.0, 0, 0, &r2, &tr, &e) == FV_OK);
    FVT_NEAR(tr.alpha_deg, res.alpha_rigid_deg, 1e-6);
    fv_results_free(&r2);
    fv_solver_destroy(s2);
    fv_coupled_result_free(&res);
    st.destroy(st.ctx);
    fv_solver_destroy(s);
    fv_mesh_free(&m);
    fv_case_free(&c);
}

int main(void)
{
    rigid();
    flexible();
    return fvt_finish("test_coupling_trim");
}
