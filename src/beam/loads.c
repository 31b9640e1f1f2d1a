/* Reduction of the beam's loads to its nodes. Forces at linked points and
 * the weight of the offset mass enter through B = sum arm F^T, so that the
 * moment they exert, sum (R arm) x F, is evaluated with the section's current
 * finite rotation: the transfer is exactly force- and moment-conservative in
 * the deformed shape (the point really sits at x + u + R arm). */
#include "beam_impl.h"

#include "rotation.h"

#include <math.h>

int fvb_loads_reduce(const fv_beam *b, const fv_beam_loads *loads, fvb_nodal_set *out, fv_error *err)
{
    int n = b->n;
    fvb_nodal_set_zero(out, n);
    if (!loads)
        return FV_OK;
    for (int i = 0; i < 3 * n; i++) {
        double f = loads->node_force ? loads->node_force[i] : 0.0;
        double m = loads->node_moment ? loads->node_moment[i] : 0.0;
        if (!isfinite(f) || !isfinite(m))
            return fv_fail(err, FV_ERR_INVALID, "beam loads node_force/node_moment[%d]: not finite", i / 3);
        out->F[i] = f;
        out->M[i] = m;
    }
    if (loads->n_points < 0 || (loads->n_points > 0 && (!loads->point_node || !loads->point_arm || !loads->point_force)))
        return fv_fail(err, FV_ERR_INVALID, "beam loads: n_points > 0 needs point_node, point_arm, point_force");
    for (int p = 0; p < loads->n_points; p++) {
        int k = loads->point_node[p];
        if (k < 0 || k >= n)
            return fv_fail(err, FV_ERR_INVALID, "beam loads point_node[%d]: %d is not a beam node", p, k);
        const double *a = &loads->point_arm[3 * p], *f = &loads->point_force[3 * p];
        for (int i = 0; i < 3; i++)
            if (!isfinite(a[i]) || !isfinite(f[i]))
                return fv_fail(err, FV_ERR_INVALID, "beam loads point %d: arm or force not finite", p);
        for (int i = 0; i < 3; i++) {
            out->F[3 * k + i] += f[i];
            for (int j = 0; j < 3; j++)
                out->B[9 * k + 3 * i + j] += a[i] * f[j];
        }
    }
    double g = b->gravity * loads->gravity_scale;
    if (!isfinite(g))
        return fv_fail(err, FV_ERR_INVALID, "beam loads gravity_scale: not finite");
    out->g = g;
    if (g != 0.0)
        for (int k = 0; k < n; k++) {
            out->F[3 * k + 2] -= b->gmass[k] * g;
            for (int i = 0; i < 3; i++)
                out->B[9 * k + 3 * i + 2] -= b->gmarm[3 * k + i] * g;
        }
    return FV_OK;
}

void fvb_set_moment(const fv_beam *b, const fvb_nodal_set *s, int k, double m[3])
{
    double R[9], C[9];
    fvb_quat_to_matrix(&b->q[4 * k], R);
    fvb_mat_mul(R, &s->B[9 * k], C);
    m[0] = s->M[3 * k] + C[5] - C[7];
    m[1] = s->M[3 * k + 1] + C[6] - C[2];
    m[2] = s->M[3 * k + 2] + C[1] - C[3];
}

void fvb_gravity_end_moment(const fv_beam *b, const fvb_nodal_set *s, int e, double ma[3], double dm[9])
{
    const fvb_element *el = &b->el[e];
    double d[3], qz = -b->emass[e] * s->g, c = el->l0 * el->l0 / 12.0;
    for (int i = 0; i < 3; i++)
        d[i] = el->D0[i] + b->u[3 * e + 3 + i] - b->u[3 * e + i];
    double l = fv_v3_norm(d), e1[3] = {d[0] / l, d[1] / l, d[2] / l};
    /* e1 x (0, 0, qz) */
    ma[0] = c * e1[1] * qz;
    ma[1] = -c * e1[0] * qz;
    ma[2] = 0.0;
    if (dm) {
        /* d(e1 x q) = -[q]x (I - e1 e1^T) dd / l, [q]x rows (0 -qz 0; qz 0 0; 0 0 0) */
        double P[9];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                P[3 * i + j] = ((i == j) - e1[i] * e1[j]) / l;
        for (int j = 0; j < 3; j++) {
            dm[j] = c * qz * P[3 + j];
            dm[3 + j] = -c * qz * P[j];
            dm[6 + j] = 0.0;
        }
    }
}

int fv_beam_nodal_loads(const fv_beam *b, const fv_beam_loads *loads, double *force, double *moment, fv_error *err)
{
    fvb_nodal_set s;
    if (fvb_nodal_set_alloc(&s, b->n)) {
        fvb_nodal_set_free(&s);
        return fv_fail(err, FV_ERR_NOMEM, "beam nodal loads");
    }
    int rc = fvb_loads_reduce(b, loads, &s, err);
    if (!rc) {
        for (int k = 0; k < b->n; k++) {
            for (int i = 0; i < 3; i++)
                force[3 * k + i] = s.F[3 * k + i];
            fvb_set_moment(b, &s, k, &moment[3 * k]);
        }
        if (s.g != 0.0)
            for (int e = 0; e < b->n - 1; e++) {
                double ma[3];
                fvb_gravity_end_moment(b, &s, e, ma, NULL);
                for (int i = 0; i < 3; i++) {
                    moment[3 * e + i] += ma[i];
                    moment[3 * e + 3 + i] -= ma[i];
                }
            }
    }
    fvb_nodal_set_free(&s);
    return rc;
}
