/* The solver handle's cache (resolve "refactor"): same nodes -> one
 * factorisation, a flow change -> none, changed nodes -> a new one in the
 * same single N x N buffer (the Krylov modes are tests/core/test_krylov.c),
 * geometry tolerance, release; and deformed-geometry validation (NaN node,
 * collapsed panel) failing with FV_ERR_GEOMETRY naming the panel while the
 * handle stays usable. */
#include "fvtest.h"
#include "wing_cases.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static fv_solver_stats stats(const fv_solver *s)
{
    fv_solver_stats st;
    fv_solver_get_stats(s, &st);
    return st;
}

static int all_finite(const fv_results *r)
{
    int ok = isfinite(r->CL) && isfinite(r->CDi) && isfinite(r->lift);
    for (int p = 0; p < r->n_panels; p++)
        ok &= isfinite(r->panel_dp[p]) && isfinite(r->panel_force[3 * p + 2]);
    for (int k = 0; k < 3 * r->n_nodes; k++)
        ok &= isfinite(r->node_force[k]);
    return ok;
}

int main(void)
{
    fv_case c;
    wc_ae249(&c, 4, 10);
    c.solver.resolve = FV_RESOLVE_REFACTOR;
    fv_mesh m;
    fv_error err;
    fv_solver *s;
    fv_results r;
    FVT_CHECK(fv_mesh_build(&c, &m, &err) == FV_OK);
    FVT_CHECK(fv_solver_create(&c, &m, &s, &err) == FV_OK);
    FVT_CHECK(fv_solver_results_alloc(s, &r, &err) == FV_OK);
    size_t nx = 3 * (size_t)m.n_nodes;
    double *x = malloc(nx * sizeof *x);
    memcpy(x, m.xyz, nx * sizeof *x);

    FVT_CHECK(fv_solver_solve(s, NULL, NULL, &r, &err) == FV_OK);
    FVT_CHECK(r.refactorised == 1);
    double cl0 = r.CL;
    FVT_CHECK(fv_solver_solve(s, x, NULL, &r, &err) == FV_OK); /* same nodes, a copy */
    fv_solver_stats st = stats(s);
    FVT_CHECK(st.n_factorise == 1 && st.n_assemble == 1 && st.n_geometry == 1);
    FVT_CHECK(r.refactorised == 0);
    FVT_NEAR(r.CL, cl0, 0.0);

    /* Flow only: no factorisation, and CL scales as sin(alpha) (planar). */
    fv_flow f = c.flow;
    f.alpha_deg = 2.0;
    f.speed = 25.0;
    FVT_CHECK(fv_solver_solve(s, x, &f, &r, &err) == FV_OK);
    st = stats(s);
    FVT_CHECK(st.n_factorise == 1 && st.n_solve == 1);
    FVT_REL(r.CL, cl0 * sin(2.0 * 3.14159265358979 / 180) / sin(7.90194 * 3.14159265358979 / 180), 1e-12);

    /* Changed nodes: a new factorisation, and only one N x N buffer held. */
    size_t bytes_before = fv_solver_bytes(s);
    for (int k = 0; k < m.n_nodes; k++)
        x[3 * k + 2] += 0.01 * x[3 * k + 1] * x[3 * k + 1];
    FVT_CHECK(fv_solver_solve(s, x, NULL, &r, &err) == FV_OK);
    st = stats(s);
    FVT_CHECK(st.n_factorise == 2 && st.n_geometry == 2 && r.refactorised == 1);
    FVT_CHECK(fv_solver_bytes(s) == bytes_before);
    FVT_CHECK(fv_solver_peak_bytes(s) == fv_solver_bytes(s));

    /* Within the geometry tolerance: reused. */
    fv_solver *t;
    c.solver.geometry_tolerance = 1e-9;
    FVT_CHECK(fv_solver_create(&c, &m, &t, &err) == FV_OK);
    FVT_CHECK(fv_solver_solve(t, NULL, NULL, &r, &err) == FV_OK);
    double *y = malloc(nx * sizeof *y);
    memcpy(y, m.xyz, nx * sizeof *y);
    y[5] += 5e-10;
    FVT_CHECK(fv_solver_solve(t, y, NULL, &r, &err) == FV_OK);
    FVT_CHECK(stats(t).n_factorise == 1);
    y[5] += 5e-9;
    FVT_CHECK(fv_solver_solve(t, y, NULL, &r, &err) == FV_OK);
    FVT_CHECK(stats(t).n_factorise == 2);

    /* Release drops the matrices; the next solve rebuilds them. */
    size_t held = fv_solver_bytes(t);
    fv_solver_release(t);
    FVT_CHECK(fv_solver_bytes(t) + (size_t)m.n_panels * m.n_panels * 8 <= held);
    FVT_CHECK(fv_solver_solve(t, y, NULL, &r, &err) == FV_OK);
    FVT_CHECK(stats(t).n_factorise == 3 && r.refactorised == 1);
    fv_solver_destroy(t);

    /* Bad deformed geometry: a NaN node, then a collapsed panel. */
    memcpy(y, m.xyz, nx * sizeof *y);
    int node = 3 + 2 * (m.nb + 1); /* node (3, 2) */
    y[3 * node + 2] = NAN;
    int rc = fv_solver_solve(s, y, NULL, &r, &err);
    FVT_CHECK(rc == FV_ERR_GEOMETRY);
    FVT_CHECK(strstr(err.msg, "panel 23") && strstr(err.msg, "non-finite"));
    printf("NaN node: %s\n", err.msg);
    memcpy(y, m.xyz, nx * sizeof *y);
    int le_b = 10 + 1 * (m.nb + 1), te_b = 10 + 2 * (m.nb + 1); /* tip edge of panel (9, 1) */
    memcpy(y + 3 * te_b, y + 3 * le_b, 3 * sizeof *y);
    rc = fv_solver_solve(s, y, NULL, &r, &err);
    FVT_CHECK(rc == FV_ERR_GEOMETRY);
    FVT_CHECK(strstr(err.msg, "panel 19 ") && strstr(err.msg, "zero chord"));
    printf("collapsed edge: %s\n", err.msg);
    memcpy(y, m.xyz, nx * sizeof *y);
    for (int j = 0; j <= m.npc; j++) /* tip strip folded flat onto its inboard edge */
        memcpy(y + 3 * (10 + j * (m.nb + 1)), y + 3 * (9 + j * (m.nb + 1)), 3 * sizeof *y);
    rc = fv_solver_solve(s, y, NULL, &r, &err);
    FVT_CHECK(rc == FV_ERR_GEOMETRY);
    FVT_CHECK(strstr(err.msg, "panel 9 ") && strstr(err.msg, "collapsed"));
    printf("collapsed strip: %s\n", err.msg);
    /* Still usable afterwards, and the results of a good solve are finite. */
    FVT_CHECK(fv_solver_solve(s, NULL, NULL, &r, &err) == FV_OK);
    FVT_REL(r.CL, cl0, 1e-14);
    FVT_CHECK(all_finite(&r));

    /* Wrongly sized results are refused. */
    fv_results small;
    FVT_CHECK(fv_results_alloc(&small, 3, 3, 3, &err) == FV_OK);
    FVT_CHECK(fv_solver_solve(s, NULL, NULL, &small, &err) == FV_ERR_INVALID);
    fv_results_free(&small);

    free(x);
    free(y);
    fv_results_free(&r);
    fv_solver_destroy(s);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return fvt_finish("solver_cache");
}
