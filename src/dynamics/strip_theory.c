/* Theodorsen strip theory as an fv_gaf_fn (flutter.h). Every lattice strip
 * is a typical section in its own frame of the geometry given: the modes'
 * normal displacements along its chord are fitted by a line (plunge at the
 * elastic axis, pitch = minus its slope), Theodorsen's unsteady lift and
 * moment about the strip's elastic axis follow (per unit span, divided by
 * q_inf), and the virtual work of mode j's loads on mode i's motion summed
 * over the strips gives Q_ij. */
#include "flexvlm/flutter.h"
#include "strip_internal.h"
#include "../core/vec3.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* PI is POSIX, not C11. */
#define PI 3.14159265358979323846



/* Mid-span point of chord row j of strip s. */
static void row_point(const fv_mesh *m, const double *xyz, int s, int j, double p[3])
{
    const double *pa = xyz + 3 * fv_mesh_node(m, s, j), *pb = xyz + 3 * fv_mesh_node(m, s + 1, j);
    for (int d = 0; d < 3; d++)
        p[d] = 0.5 * (pa[d] + pb[d]);
}

/* Frame of strip s: chord direction t, normal n, the chordwise coordinate
 * xi_j of every node row from the leading edge, and the section data. */
int fv_strip_geometry(const fv_mesh *m, const double *xyz, int s, double ea_fraction, double t[3],
                          double n[3], double *xi, fv_strip_frame *f, fv_error *err)
{
    double le[3], te[3], c[3], e[3];
    row_point(m, xyz, s, 0, le);
    row_point(m, xyz, s, m->npc, te);
    fv_v3_sub(te, le, c);
    double chord = sqrt(fv_v3_dot(c, c));
    const double *la = xyz + 3 * fv_mesh_node(m, s, 0), *lb = xyz + 3 * fv_mesh_node(m, s + 1, 0);
    const double *ta = xyz + 3 * fv_mesh_node(m, s, m->npc), *tb = xyz + 3 * fv_mesh_node(m, s + 1, m->npc);
    for (int d = 0; d < 3; d++)
        e[d] = 0.5 * ((lb[d] + tb[d]) - (la[d] + ta[d]));
    if (!(chord > 0.0))
        return fv_fail(err, FV_ERR_GEOMETRY, "strip theory: strip %d has a zero chord", s);
    for (int d = 0; d < 3; d++)
        t[d] = c[d] / chord;
    double et = fv_v3_dot(e, t);
    double w[3] = { e[0] - et * t[0], e[1] - et * t[1], e[2] - et * t[2] };
    f->width = sqrt(fv_v3_dot(w, w));
    if (!(f->width > 0.0))
        return fv_fail(err, FV_ERR_GEOMETRY, "strip theory: strip %d has a zero width", s);
    fv_v3_cross(t, w, n);
    double nn = sqrt(fv_v3_dot(n, n));
    for (int d = 0; d < 3; d++)
        n[d] /= nn;
    for (int j = 0; j <= m->npc; j++) {
        double p[3], r[3];
        row_point(m, xyz, s, j, p);
        fv_v3_sub(p, le, r);
        xi[j] = fv_v3_dot(r, t);
    }
    double xi_ea = m->ea_row >= 0 ? xi[m->ea_row] : ea_fraction * chord;
    f->b = 0.5 * chord;
    f->a = (xi_ea - f->b) / f->b;
    return FV_OK;
}

/* Plunge h (positive down, at the elastic axis) and pitch alpha (nose up)
 * of one mode on strip s: least-squares line through the normal
 * displacements of its chord rows. */
void fv_strip_motion(const fv_mesh *m, const fv_modes *md, int mode, int s, const double n[3],
                         const double *xi, double xi_ea, double *h, double *alpha)
{
    double sx = 0, sw = 0, sxx = 0, sxw = 0;
    int cnt = m->npc + 1;
    for (int j = 0; j <= m->npc; j++) {
        const double *pa = md->shape + 3 * ((size_t)mode * md->n_nodes + fv_mesh_node(m, s, j));
        const double *pb = md->shape + 3 * ((size_t)mode * md->n_nodes + fv_mesh_node(m, s + 1, j));
        double u[3] = { 0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2]) };
        double w = fv_v3_dot(u, n);
        sx += xi[j];
        sw += w;
        sxx += xi[j] * xi[j];
        sxw += xi[j] * w;
    }
    double det = cnt * sxx - sx * sx;
    double slope = det > 0.0 ? (cnt * sxw - sx * sw) / det : 0.0;
    double w0 = (sw - slope * sx) / cnt;
    *h = -(w0 + slope * xi_ea);
    *alpha = -slope;
}

/* Theodorsen lift (up) and moment (nose up, about the elastic axis) per
 * unit span and per q_inf for unit plunge (h, down) and unit pitch, as
 * complex pairs: L_h, L_a, M_h, M_a [m or m^2 per m of motion or per rad]. */
void fv_strip_section_coefficients(double ks, double b, double a, double L[2][2], double M[2][2])
{
    double Cr, Ci;
    fv_theodorsen(ks, &Cr, &Ci);
    double k2 = ks * ks;
    /* L/q = 2 pi [ -k^2 h + ik b alpha + a k^2 b alpha ]
     *     + 4 pi b C [ alpha + i k h / b + (1/2 - a) i k alpha ] */
    /* plunge: 2 pi (-k^2) h + 4 pi C i k h */
    L[0][0] = -2.0 * PI * k2 - 4.0 * PI * ks * Ci;
    L[0][1] = 4.0 * PI * ks * Cr;
    /* pitch: 2 pi b (a k^2 + i k) + 4 pi b C (1 + (1/2 - a) i k) */
    double pr = 1.0, pi_ = (0.5 - a) * ks; /* 1 + (1/2 - a) i k */
    L[1][0] = 2.0 * PI * b * a * k2 + 4.0 * PI * b * (Cr * pr - Ci * pi_);
    L[1][1] = 2.0 * PI * b * ks + 4.0 * PI * b * (Cr * pi_ + Ci * pr);
    /* M/q = 2 pi b^2 [ -a k^2 h / b - (1/2 - a) i k alpha + (1/8 + a^2) k^2 alpha ]
     *     + 4 pi b^2 (a + 1/2) C [ alpha + i k h / b + (1/2 - a) i k alpha ] */
    double e = 4.0 * PI * b * b * (a + 0.5);
    M[0][0] = -2.0 * PI * b * a * k2 + e * (-Ci * ks / b);
    M[0][1] = e * (Cr * ks / b);
    M[1][0] = 2.0 * PI * b * b * (0.125 + a * a) * k2 + e * (Cr * pr - Ci * pi_);
    M[1][1] = -2.0 * PI * b * b * (0.5 - a) * ks + e * (Cr * pi_ + Ci * pr);
}

int fv_strip_gaf(void *ctx, const fv_mesh *m, const double *xyz, const fv_modes *modes, fv_gaf *gaf,
                 fv_error *err)
{
    const fv_strip_options *o = ctx;
    double ea_fraction = o ? o->axis_chord_fraction : 0.5;
    if (!m || !xyz || !modes || !gaf || !gaf->Q || !gaf->k)
        return fv_fail(err, FV_ERR_INVALID, "strip theory: NULL argument");
    if (modes->n_nodes != m->n_nodes)
        return fv_fail(err, FV_ERR_INVALID, "strip theory: modes on %d nodes, the mesh has %d", modes->n_nodes,
                       m->n_nodes);
    if (gaf->n_modes != modes->n_modes)
        return fv_fail(err, FV_ERR_INVALID, "strip theory: gaf for %d modes, %d given", gaf->n_modes, modes->n_modes);
    if (!(gaf->b_ref > 0.0))
        return fv_fail(err, FV_ERR_INVALID, "strip theory: reference semichord must be > 0 (got %g)", gaf->b_ref);
    if (!(ea_fraction >= 0.0 && ea_fraction <= 1.0))
        return fv_fail(err, FV_ERR_INVALID, "strip theory: axis_chord_fraction must lie in [0, 1] (got %g)", ea_fraction);
    int n = modes->n_modes;
    double *xi = malloc((size_t)(m->npc + 1) * sizeof *xi);
    double *motion = malloc(2 * (size_t)n * sizeof *motion); /* h, alpha per mode */
    if (!xi || !motion) {
        free(xi);
        free(motion);
        return fv_fail(err, FV_ERR_NOMEM, "strip theory: %d modes", n);
    }
    memset(gaf->Q, 0, 2 * (size_t)gaf->n_k * n * n * sizeof *gaf->Q);
    int rc = FV_OK;
    for (int s = 0; s < m->nb && rc == FV_OK; s++) {
        double t[3] = { 0 }, nrm[3] = { 0 };
        fv_strip_frame f = { 0 };
        rc = fv_strip_geometry(m, xyz, s, ea_fraction, t, nrm, xi, &f, err);
        if (rc)
            break;
        double xi_ea = f.b * (1.0 + f.a);
        for (int i = 0; i < n; i++)
            fv_strip_motion(m, modes, i, s, nrm, xi, xi_ea, &motion[2 * i], &motion[2 * i + 1]);
        for (int l = 0; l < gaf->n_k; l++) {
            double L[2][2], M[2][2];
            fv_strip_section_coefficients(gaf->k[l] * f.b / gaf->b_ref, f.b, f.a, L, M);
            double *Q = gaf->Q + 2 * (size_t)l * n * n;
            for (int j = 0; j < n; j++) {
                double hj = motion[2 * j], aj = motion[2 * j + 1];
                double Lr = L[0][0] * hj + L[1][0] * aj, Li = L[0][1] * hj + L[1][1] * aj;
                double Mr = M[0][0] * hj + M[1][0] * aj, Mi = M[0][1] * hj + M[1][1] * aj;
                for (int i = 0; i < n; i++) {
                    /* work on mode i: lift up through -h_i, moment through alpha_i */
                    double hi = motion[2 * i], ai = motion[2 * i + 1];
                    Q[2 * (i + n * j)] += f.width * (-Lr * hi + Mr * ai);
                    Q[2 * (i + n * j) + 1] += f.width * (-Li * hi + Mi * ai);
                }
            }
        }
    }
    free(xi);
    free(motion);
    /* Q grows like k^2 and with the shapes: an absurd k (1e300) or shape
     * overflows to inf and NaN, which must not pass as a result. */
    for (int l = 0; rc == FV_OK && l < gaf->n_k; l++)
        for (size_t q = 0; q < 2 * (size_t)n * n; q++)
            if (!isfinite(gaf->Q[2 * (size_t)l * n * n + q])) {
                rc = fv_fail(err, FV_ERR_INVALID, "strip theory: Q at k[%d] = %g is not finite (k, semichord or "
                             "mode shapes out of range)", l, gaf->k[l]);
                break;
            }
    return rc;
}
