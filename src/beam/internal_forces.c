/* What the beam carries, for the section loads: the internal force and
 * moment at every node from the elements' own internal forces (the exact
 * gradient of the strain energy), and the beam's weight and point masses as
 * concentrated loads at their mass centres (src/core/section_loads.c sums
 * those with the aerodynamic loads). */
#include "beam_impl.h"

#include "rotation.h"

#include <string.h>

int fv_beam_internal_forces(const fv_beam *b, double *force, double *moment, fv_error *err)
{
    if (!b || !force || !moment)
        return fv_fail(err, FV_ERR_INVALID, "fv_beam_internal_forces: NULL argument");
    double f[12];
    /* cut just inboard of node k: the element k - 1 holds node k (and all
     * outboard of it) with its end force there, about node k */
    for (int k = 1; k < b->n; k++) {
        int e = k - 1;
        fvb_element_force(&b->el[e], &b->u[3 * e], &b->u[3 * k], &b->q[4 * e], &b->q[4 * k], f, NULL);
        memcpy(&force[3 * k], &f[6], sizeof(double) * 3);
        memcpy(&moment[3 * k], &f[9], sizeof(double) * 3);
    }
    /* the root: the loads at the clamped node (with the first element's
     * weight end moment) plus what the first element brings to it */
    double m0[3], ma[3] = {0.0, 0.0, 0.0}, d[3], dxf[3];
    fvb_set_moment(b, &b->applied, 0, m0);
    if (b->applied.g != 0.0 && b->n > 1)
        fvb_gravity_end_moment(b, &b->applied, 0, ma, NULL);
    for (int i = 0; i < 3; i++)
        d[i] = b->X[3 + i] + b->u[3 + i] - b->X[i] - b->u[i];
    const double *fb = &force[3], *mb = &moment[3];
    fv_v3_cross(d, fb, dxf);
    for (int i = 0; i < 3; i++) {
        force[i] = b->applied.F[i] + fb[i];
        moment[i] = m0[i] + ma[i] + mb[i] + dxf[i];
    }
    return FV_OK;
}

static void position(const fv_beam *b, int k, int deformed, const double arm[3], double out[3])
{
    if (deformed) {
        fv_beam_point_position(b, k, arm, out);
        return;
    }
    for (int i = 0; i < 3; i++)
        out[i] = b->X[3 * k + i] + arm[i];
}

int fv_beam_weight_items(const fv_beam *b, int deformed, double gravity_scale, fv_section_item *items, int cap,
                         int *n, fv_error *err)
{
    if (!b || !n)
        return fv_fail(err, FV_ERR_INVALID, "fv_beam_weight_items: NULL argument");
    int need = b->n - 1 + b->n_pm;
    *n = need;
    if (!items || cap < need)
        return FV_OK;
    double g = b->gravity * gravity_scale;
    /* an element's weight at the mean of its two lumped halves (each at the
     * offset turned with its end's section): the same resultant about any
     * point as the nodal weight the Newton solver balances; the consistent
     * end moments cancel within the element */
    for (int e = 0; e < b->n - 1; e++) {
        const double *E0 = b->el[e].E0;
        double off = b->einertia[4 * e], arm[3] = {off * E0[1], off * E0[4], off * E0[7]}, pa[3], pb[3];
        position(b, e, deformed, arm, pa);
        position(b, e + 1, deformed, arm, pb);
        fv_section_item *it = &items[e];
        memset(it, 0, sizeof *it);
        it->station = e + 0.5;
        for (int i = 0; i < 3; i++)
            it->point[i] = 0.5 * (pa[i] + pb[i]);
        it->force[2] = -b->emass[e] * b->el[e].l0 * g;
    }
    for (int p = 0; p < b->n_pm; p++) {
        fv_section_item *it = &items[b->n - 1 + p];
        memset(it, 0, sizeof *it);
        it->station = b->pm[p].node;
        position(b, b->pm[p].node, deformed, b->pm[p].arm, it->point);
        it->force[2] = -b->pm[p].mass * g;
    }
    return FV_OK;
}
