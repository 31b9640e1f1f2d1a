/* Section loads from the panel forces: at every node line the force and the
 * moment (about the station's reference point) of all panels outboard of it,
 * accumulated strip by strip from the tip inward, in body axes. Because each
 * panel force acts at its point of action, the moment is exact for the
 * discrete loads whatever the shape of the wing (deformed, swept, with
 * dihedral), and the root values equal the solver's totals. */
#include "flexvlm/section_loads.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int fv_section_loads(const fv_mesh *m, const double *xyz, const fv_results *r, double axis_fraction,
                     fv_section_load *out, fv_error *err)
{
    if (!m || !r || !out || !r->panel_force || !r->panel_point)
        return fv_fail(err, FV_ERR_INVALID, "fv_section_loads: NULL argument");
    if (r->n_panels != m->n_panels || r->n_strips != m->nb)
        return fv_fail(err, FV_ERR_INVALID, "fv_section_loads: results of %d panels for a mesh of %d",
                       r->n_panels, m->n_panels);
    if (!(axis_fraction >= 0.0 && axis_fraction <= 1.0))
        return fv_fail(err, FV_ERR_INVALID, "section loads: axis chord fraction %g not in [0, 1]", axis_fraction);
    const double *x = xyz ? xyz : m->xyz;
    const int nb = m->nb, npc = m->npc;
    double F[3] = {0.0, 0.0, 0.0}, Mo[3] = {0.0, 0.0, 0.0}; /* force, moment about the origin */
    for (int i = nb; i >= 0; i--) {
        if (i < nb)
            for (int j = 0; j < npc; j++) {
                int p = i + j * nb;
                const double *f = r->panel_force + 3 * (size_t)p, *P = r->panel_point + 3 * (size_t)p;
                for (int k = 0; k < 3; k++)
                    F[k] += f[k];
                Mo[0] += P[1] * f[2] - P[2] * f[1];
                Mo[1] += P[2] * f[0] - P[0] * f[2];
                Mo[2] += P[0] * f[1] - P[1] * f[0];
            }
        double R[3];
        if (m->ea_row >= 0 && m->ea_row <= npc) {
            memcpy(R, x + 3 * (size_t)fv_mesh_node(m, i, m->ea_row), sizeof R);
        } else {
            const double *le = x + 3 * (size_t)fv_mesh_node(m, i, 0), *te = x + 3 * (size_t)fv_mesh_node(m, i, npc);
            for (int k = 0; k < 3; k++)
                R[k] = le[k] + axis_fraction * (te[k] - le[k]);
        }
        /* M about R = M about the origin - R x F */
        double M[3] = {Mo[0] - (R[1] * F[2] - R[2] * F[1]), Mo[1] - (R[2] * F[0] - R[0] * F[2]),
                       Mo[2] - (R[0] * F[1] - R[1] * F[0])};
        out[i].y = R[1];
        out[i].shear = F[2];
        out[i].bending = M[0];
        out[i].torque = M[1];
        if (!isfinite(out[i].shear) || !isfinite(out[i].bending) || !isfinite(out[i].torque))
            return fv_fail(err, FV_ERR_GEOMETRY, "section loads: station %d not finite", i);
    }
    return FV_OK;
}

double fv_section_axis_fraction(const fv_case *c)
{
    if (c && c->has_structure && c->structure.model == FV_STRUCT_BEAM)
        return c->structure.axis_chord_fraction;
    return 0.25;
}
