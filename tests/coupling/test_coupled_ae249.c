/* The coupled loop with the real vortex-lattice solver and the built-in beam
 * on the flexible AE-249/B case (examples/ae249_flexible.json):
 * - rigid-wing limit: with every stiffness x 1e6 the coupled CL equals the
 *   rigid CL within 1e-6 relative, the rest shrinks as 1/stiffness (x 1e8),
 *   and CL_rigid is exactly the solve on the undeformed mesh;
 * - aeroelastic equilibrium: the final shape, checked by fresh solver and
 *   beam objects (nothing carried over from the run), maps onto itself within
 *   the coupling tolerance, and the reported loads are those of that shape;
 * - two accelerators (Aitken, IQN-ILS) reach the same equilibrium;
 * - the wing bends up and loses lift (CL < CL_rigid). */
#include "fvtest.h"
#include "flexvlm/beam.h"
#include "flexvlm/flexvlm.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double dist(int n, const double *a, const double *b)
{
    double s = 0.0;
    for (int i = 0; i < n; i++)
        s += (a[i] - b[i]) * (a[i] - b[i]);
    return sqrt(s);
}

static int load_case(fv_case *c, fv_mesh *m)
{
    char path[1024];
    fv_error err;
    fvt_source_path("examples/ae249_flexible.json", path, sizeof path);
    if (fv_case_load_file(path, c, &err) != FV_OK) {
        fprintf(stderr, "%s: %s\n", path, err.msg);
        return 1;
    }
    if (fv_mesh_build(c, m, &err) != FV_OK) {
        fprintf(stderr, "mesh: %s\n", err.msg);
        fv_case_free(c);
        return 1;
    }
    return 0;
}

/* Runs the coupled case in process; returns the fv_code. */
static int run(const fv_case *c, const fv_mesh *m, fv_coupled_result *r, fv_error *err)
{
    fv_solver *s = NULL;
    fv_structure_solver st;
    memset(&st, 0, sizeof st);
    memset(r, 0, sizeof *r);
    int rc = fv_solver_create(c, m, &s, err);
    if (rc == FV_OK)
        rc = fv_beam_structure_create(c, m, NULL, &st, err);
    if (rc == FV_OK)
        rc = fv_coupled_run(c, m, fv_aero_solver_fn, s, &st, NULL, r, err);
    if (st.destroy)
        st.destroy(st.ctx);
    if (s)
        fv_solver_destroy(s);
    return rc;
}

/* CL of the coupled run with every stiffness scaled by f. */
static double stiff_run(const fv_case *c0, const fv_mesh *m, double f, double *tip_dz, double *cl_rigid)
{
    fv_case c;
    fv_error err;
    FVT_CHECK(fv_case_copy(&c, c0, &err) == FV_OK);
    for (int r = 0; r < c.n_regions; r++) {
        fv_section *s = &c.structure.sections[r];
        s->EA *= f;
        s->GJ *= f;
        s->EI_flap *= f;
        s->EI_chord *= f;
    }
    c.coupling.acceleration = FV_ACCEL_AITKEN;
    fv_coupled_result r;
    int rc = run(&c, m, &r, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc != FV_OK)
        fprintf(stderr, "stiffness x %g: %s\n", f, err.msg);
    double cl = r.CL;
    *tip_dz = r.tip_displacement[2];
    *cl_rigid = r.CL_rigid;
    fv_coupled_result_free(&r);
    fv_case_free(&c);
    return cl;
}

static void test_rigid_limit(const fv_case *c, const fv_mesh *m)
{
    fv_error err;
    fv_solver *s = NULL;
    fv_results res;
    memset(&res, 0, sizeof res);
    FVT_CHECK(fv_solver_create(c, m, &s, &err) == FV_OK);
    FVT_CHECK(fv_solver_results_alloc(s, &res, &err) == FV_OK);
    FVT_CHECK(fv_solver_solve(s, NULL, NULL, &res, &err) == FV_OK);

    double tip6, tip8, rig6, rig8;
    double cl6 = stiff_run(c, m, 1e6, &tip6, &rig6);
    double cl8 = stiff_run(c, m, 1e8, &tip8, &rig8);
    FVT_REL(rig6, res.CL, 1e-14);
    FVT_REL(rig8, res.CL, 1e-14);
    FVT_REL(cl6, res.CL, 1e-6);
    FVT_CHECK(fabs(tip6) < 1e-5);
    /* the remaining difference is the physical 1/stiffness effect: 100 x
     * stiffer, ~100 x smaller (the bound leaves room for round-off) */
    double d6 = fabs(cl6 / res.CL - 1.0), d8 = fabs(cl8 / res.CL - 1.0);
    FVT_CHECK(d8 < d6 / 30.0);
    FVT_REL(tip6 / tip8, 100.0, 0.01);
    printf("rigid limit: stiffness x 1e6: CL %.9f vs rigid %.9f (rel %.2e), tip dz %.3e m; "
           "x 1e8: rel %.2e, tip dz %.3e m\n", cl6, res.CL, d6, tip6, d8, tip8);
    fv_results_free(&res);
    fv_solver_destroy(s);
}

/* S(x) by fresh objects: a new solver and a new beam loaded from scratch. */
static void check_equilibrium(const fv_case *c, const fv_mesh *m, const fv_coupled_result *r)
{
    fv_error err;
    fv_solver *s = NULL;
    fv_structure_solver st;
    fv_results res;
    memset(&st, 0, sizeof st);
    memset(&res, 0, sizeof res);
    int n = 3 * m->n_nodes;
    double *sx = calloc((size_t)n, sizeof *sx);
    FVT_CHECK(fv_solver_create(c, m, &s, &err) == FV_OK);
    FVT_CHECK(fv_solver_results_alloc(s, &res, &err) == FV_OK);
    FVT_CHECK(fv_beam_structure_create(c, m, NULL, &st, &err) == FV_OK);
    FVT_CHECK(fv_solver_solve(s, r->xyz, NULL, &res, &err) == FV_OK);
    FVT_REL(res.CL, r->CL, 1e-12);
    FVT_REL(res.lift, r->lift, 1e-12);
    fv_struct_loads loads = { m->n_nodes, m->n_panels, r->xyz, res.node_force, res.panel_dp, 1.0 };
    int rc = st.solve(st.ctx, &loads, sx, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc != FV_OK)
        fprintf(stderr, "beam: %s\n", err.msg);
    double resid = dist(n, sx, r->xyz), defl = dist(n, sx, m->xyz);
    /* the loop stopped at ||r|| <= tol ||S(x) - x0||; the fresh beam agrees
     * with the warm-started one to its Newton tolerance */
    FVT_CHECK(resid <= 1.01 * c->coupling.tolerance * defl + 1e-9);
    printf("equilibrium check with fresh objects: ||S(x) - x|| = %.3e m, ||S(x) - x0|| = %.4f m "
           "(rel %.2e, tolerance %.1e)\n", resid, defl, resid / defl, c->coupling.tolerance);
    free(sx);
    st.destroy(st.ctx);
    fv_results_free(&res);
    fv_solver_destroy(s);
}

static void test_flexible(const fv_case *c0, const fv_mesh *m)
{
    fv_case c;
    fv_error err;
    FVT_CHECK(fv_case_copy(&c, c0, &err) == FV_OK);
    fv_coupled_result a, q;
    c.coupling.acceleration = FV_ACCEL_IQN_ILS;
    int rc = run(&c, m, &q, &err);
    FVT_CHECK(rc == FV_OK && q.converged);
    if (rc != FV_OK)
        fprintf(stderr, "iqn-ils: %s\n", err.msg);
    c.coupling.acceleration = FV_ACCEL_AITKEN;
    rc = run(&c, m, &a, &err);
    FVT_CHECK(rc == FV_OK && a.converged);
    if (rc != FV_OK)
        fprintf(stderr, "aitken: %s\n", err.msg);
    if (q.converged) {
        check_equilibrium(&c, m, &q);
        FVT_CHECK(q.CL < q.CL_rigid);
        FVT_CHECK(q.tip_displacement[2] > 0.05);
        FVT_CHECK(q.tip_displacement[2] < 0.35);
        printf("flexible AE-249/B: CL_rigid %.6f, CL %.6f, tip [%.5f %.5f %.5f] m, "
               "iterations iqn-ils %d, aitken %d\n", q.CL_rigid, q.CL, q.tip_displacement[0],
               q.tip_displacement[1], q.tip_displacement[2], q.total_iterations, a.total_iterations);
    }
    if (q.converged && a.converged) {
        /* both stop within tol 1e-6 of the fixed point */
        FVT_REL(a.CL, q.CL, 2e-5);
        FVT_REL(a.tip_displacement[2], q.tip_displacement[2], 2e-5);
    }
    fv_coupled_result_free(&a);
    fv_coupled_result_free(&q);
    fv_case_free(&c);
}

int main(void)
{
    fv_case c;
    fv_mesh m;
    if (load_case(&c, &m)) {
        FVT_CHECK(0);
        return fvt_finish("coupling/ae249");
    }
    test_rigid_limit(&c, &m);
    test_flexible(&c, &m);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return fvt_finish("coupling/ae249");
}
