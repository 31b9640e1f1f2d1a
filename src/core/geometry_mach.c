/* The lattice of a compressible solve. Linearised subsonic flow obeys
 * beta^2 phi_xx + phi_yy + phi_zz = 0 (beta = sqrt(1 - M^2)); with
 * x' = x / beta it becomes Laplace's equation, so the compressible flow about
 * the wing is the incompressible flow about the wing stretched by 1/beta in
 * x (Goethert's rule) at the same local incidences: the influence system is
 * assembled on the stretched lattice, but the boundary condition keeps the
 * real wing's normals (stretching the nodes alone would flatten every slope
 * by beta). The potential is the same function of the mapped point, so the
 * circulation of every bound vortex and the lift of every panel equal those
 * of the stretched incompressible problem; chords, areas, points of action
 * and angles of the loads come from the real wing (g_real). Induced drag is
 * a Trefftz-plane quantity of the spanwise circulation and needs nothing
 * more. M = 0 builds the real lattice only. */
#include "solver_internal.h"

#include <stdlib.h>
#include <string.h>

int fv_solver_build_geometry(fv_solver *s, const double *nodes, double mach, fv_error *err)
{
    s->stretched = 0;
    if (mach == 0.0)
        return fv_panels_build(&s->g, &s->c, &s->m, nodes, err);
    int rc = fv_check_mach(mach, "flow.mach", err);
    if (rc)
        return rc;
    size_t n = 3 * (size_t)s->m.n_nodes;
    if (!s->pg_xyz && !(s->pg_xyz = malloc(sizeof(double) * n)))
        return fv_fail(err, FV_ERR_NOMEM, "stretched nodes (%d)", s->m.n_nodes);
    double beta = fv_mach_beta(mach);
    for (size_t k = 0; k < n; k += 3) {
        s->pg_xyz[k] = nodes[k] / beta;
        s->pg_xyz[k + 1] = nodes[k + 1];
        s->pg_xyz[k + 2] = nodes[k + 2];
    }
    if ((rc = fv_panels_build(&s->g_real, &s->c, &s->m, nodes, err)) ||
        (rc = fv_panels_build(&s->g, &s->c, &s->m, s->pg_xyz, err)))
        return rc;
    size_t ns = (size_t)s->g.n_sys, nw = (size_t)s->g.n_wing;
    memcpy(s->g.nx, s->g_real.nx, ns * sizeof(double));
    memcpy(s->g.ny, s->g_real.ny, ns * sizeof(double));
    memcpy(s->g.nz, s->g_real.nz, ns * sizeof(double));
    memcpy(s->g.pnx, s->g_real.pnx, nw * sizeof(double));
    memcpy(s->g.pny, s->g_real.pny, nw * sizeof(double));
    memcpy(s->g.pnz, s->g_real.pnz, nw * sizeof(double));
    s->stretched = 1;
    return FV_OK;
}

void fv_solver_free_geometry(fv_solver *s)
{
    fv_panels_free(&s->g);
    fv_panels_free(&s->g_real);
    free(s->pg_xyz);
    s->pg_xyz = NULL;
    s->stretched = 0;
}

size_t fv_solver_geometry_bytes(const fv_solver *s)
{
    size_t b = fv_panels_bytes(&s->g) + fv_panels_bytes(&s->g_real);
    if (s->pg_xyz)
        b += 3 * sizeof(double) * (size_t)s->m.n_nodes;
    return b;
}
