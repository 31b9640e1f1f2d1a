/* Geometry the symmetric lattice cannot solve is refused with a message
 * naming the region, never answered with absurd finite numbers:
 * - a vertical wing rooted on the symmetry plane (exactly, and with its tip
 *   1e-9 m off it: it was CDi 2.7e13 with rc 0, and "singular (dgetrf info 1)");
 * - a vertical wing off the plane: the lift problem is fine but the
 *   Trefftz-plane (KGR) drag has no span, refused naming the projected span.
 * A wing at 60 deg dihedral still solves (the checks are not too eager). */
#include "fvtest.h"
#include "wing_cases.h"

#include <math.h>
#include <string.h>

static int solve(const fv_case *c, fv_error *e, double *cdi)
{
    fv_mesh m;
    fv_solver *s = NULL;
    fv_results r;
    memset(&r, 0, sizeof r);
    int rc = fv_mesh_build(c, &m, e);
    if (rc)
        return rc;
    rc = fv_solver_create(c, &m, &s, e);
    if (!rc)
        rc = fv_solver_results_alloc(s, &r, e);
    if (!rc)
        rc = fv_solver_solve(s, NULL, NULL, &r, e);
    *cdi = r.CDi;
    fv_results_free(&r);
    fv_solver_destroy(s);
    fv_mesh_free(&m);
    return rc;
}

static void vertical_on_plane(double tip_y)
{
    fv_case c;
    wc_rect(&c, 1.0, 1.0, 0.0, 4, 8, 2.0, 2.0, 1.0, 2.0);
    c.regions[0].tip_le[1] = c.regions[0].tip_te[1] = tip_y;
    c.regions[0].tip_le[2] = c.regions[0].tip_te[2] = 1.0;
    fv_error e = {0, ""};
    double cdi = 0.0;
    int rc = solve(&c, &e, &cdi);
    printf("vertical wing, tip y = %g: rc %d: %s\n", tip_y, rc, e.msg);
    FVT_CHECK(rc == FV_ERR_GEOMETRY && strstr(e.msg, "wing.regions[0]") && strstr(e.msg, "symmetry plane"));
    fv_case_free(&c);
}

static void vertical_off_plane(void)
{
    fv_case c;
    wc_rect(&c, 1.0, 1.0, 0.0, 4, 8, 2.0, 2.0, 1.0, 2.0);
    fv_region *g = &c.regions[0];
    g->root_le[1] = g->root_te[1] = g->tip_le[1] = g->tip_te[1] = 1.0;
    g->tip_le[2] = g->tip_te[2] = 1.0;
    fv_error e = {0, ""};
    double cdi = 0.0;
    int rc = solve(&c, &e, &cdi);
    printf("vertical wing at y = 1: rc %d: %s\n", rc, e.msg);
    FVT_CHECK(rc == FV_ERR_GEOMETRY && strstr(e.msg, "projected semi-span"));
    fv_case_free(&c);
}

static void steep_dihedral_solves(void)
{
    fv_case c;
    wc_rect(&c, 1.0, 1.0, 60.0, 4, 8, 2.0, 2.0, 1.0, 2.0);
    fv_error e = {0, ""};
    double cdi = 0.0;
    int rc = solve(&c, &e, &cdi);
    printf("60 deg dihedral: rc %d, CDi %g\n", rc, cdi);
    FVT_CHECK(rc == FV_OK && isfinite(cdi) && cdi > 0.0 && cdi < 0.01);
    fv_case_free(&c);
}

int main(void)
{
    vertical_on_plane(0.0);
    vertical_on_plane(1e-9);
    vertical_off_plane();
    steep_dihedral_solves();
    return fvt_finish("core_degenerate_geometry");
}
