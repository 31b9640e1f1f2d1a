/* Corotational frame element (see element.h for the formulation). The
 * corotated frame: e1 along the current chord, e3 normal to e1 and to the mean
 * q of the two nodal chord vectors, e2 = e3 x e1. The local nodal rotations
 * are the rotation vectors of Rr^T R_node E0; their variation follows from the
 * spins of the nodes and of the frame (derived in the comments below), which
 * gives the internal force as the exact gradient of the strain energy. */
#include "element.h"

#include "rotation.h"

#include <math.h>
#include <string.h>

int fvb_element_init(fvb_element *e, const double xa[3], const double xb[3], const double ref[3])
{
    double d[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
    double l = fv_v3_norm(d);
    if (!(l > 0))
        return 1;
    double e1[3] = {d[0] / l, d[1] / l, d[2] / l}, e2[3], e3[3];
    double r = fv_v3_dot(ref, e1);
    for (int k = 0; k < 3; k++)
        e2[k] = ref[k] - r * e1[k];
    double n2 = fv_v3_norm(e2);
    if (!(n2 > 1e-9 * fv_v3_norm(ref)))
        return 2;
    for (int k = 0; k < 3; k++)
        e2[k] /= n2;
    fv_v3_cross(e1, e2, e3);
    e->l0 = l;
    for (int k = 0; k < 3; k++)
        e->D0[k] = d[k];
    for (int k = 0; k < 3; k++) {
        e->E0[3 * k + 0] = e1[k];
        e->E0[3 * k + 1] = e2[k];
        e->E0[3 * k + 2] = e3[k];
    }
    return 0;
}

/* What the element needs of one node's rotation: its matrix R and its turned
 * chord vector p = R e2(0). Kept apart so that the differenced tangent
 * builds it once for the node it does not perturb. */
typedef struct {
    double R[9], p[3];
} node_frame;

static void node_frame_of(const fvb_element *e, const double qn[4], node_frame *nf)
{
    double e20[3] = {e->E0[1], e->E0[4], e->E0[7]};
    fvb_quat_to_matrix(qn, nf->R);
    fv_m3_vec(nf->R, e20, nf->p);
}

/* The corotated frame Rr (columns e1, e2, e3), the mean q of the nodal chord
 * vectors and the current length l, at the translation difference du = ub - ua. */
static void frame(const fvb_element *e, const double du[3], const node_frame *A, const node_frame *B, double q[3],
                  double Rr[9], double *l)
{
    double d[3] = {e->D0[0] + du[0], e->D0[1] + du[1], e->D0[2] + du[2]};
    *l = fv_v3_norm(d);
    double e1[3], e2[3], e3[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = d[k] / *l;
        q[k] = 0.5 * (A->p[k] + B->p[k]);
    }
    fv_v3_cross(e1, q, e3);
    double nc = fv_v3_norm(e3);
    for (int k = 0; k < 3; k++)
        e3[k] /= nc;
    fv_v3_cross(e3, e1, e2);
    for (int k = 0; k < 3; k++) {
        Rr[3 * k + 0] = e1[k];
        Rr[3 * k + 1] = e2[k];
        Rr[3 * k + 2] = e3[k];
    }
}

void fvb_element_frame(const fvb_element *e, const double ua[3], const double ub[3], const double qa[4],
                       const double qb[4], double Rr[9])
{
    double du[3] = {ub[0] - ua[0], ub[1] - ua[1], ub[2] - ua[2]}, q[3], l;
    node_frame A, B;
    node_frame_of(e, qa, &A);
    node_frame_of(e, qb, &B);
    frame(e, du, &A, &B, q, Rr, &l);
}

/* The force depends on the translations only through du = ub - ua.
 * with_axial = 0 leaves out the bar force N e1, whose tangent is added in
 * closed form (see fvb_element_tangent) */
static void force_parts(const fvb_element *e, const double du[3], const node_frame *A, const node_frame *B,
                        double f[12], double *energy, int with_axial)
{
    double q[3], Rr[9], l;
    frame(e, du, A, B, q, Rr, &l);
    const double *pa = A->p, *pb = B->p;
    double e1[3] = {Rr[0], Rr[3], Rr[6]}, e2[3] = {Rr[1], Rr[4], Rr[7]}, e3[3] = {Rr[2], Rr[5], Rr[8]};
    double q1 = fv_v3_dot(q, e1), q2 = fv_v3_dot(q, e2); /* q2 = |e1 x q| > 0 */
    /* local rotations: rotation vectors of Rr^T R E0 */
    double Qa[9], Qb[9], ta[3], tb[3];
    fvb_mat_tmul(Rr, A->R, Qa);
    fvb_mat_mul(Qa, e->E0, Qa);
    fvb_mat_tmul(Rr, B->R, Qb);
    fvb_mat_mul(Qb, e->E0, Qb);
    fvb_matrix_to_rotvec(Qa, ta);
    fvb_matrix_to_rotvec(Qb, tb);

    /* l - l0 = (2 D0.du + du.du) / (l + l0), free of cancellation */
    double L0 = e->l0, u = (2.0 * fv_v3_dot(e->D0, du) + fv_v3_dot(du, du)) / (l + L0);
    double N = with_axial ? e->EA / L0 * u : 0.0;
    double mt = e->GJ / L0 * (tb[0] - ta[0]);
    double ma[3] = {-mt, e->EI2 / L0 * (4 * ta[1] + 2 * tb[1]), e->EI3 / L0 * (4 * ta[2] + 2 * tb[2])};
    double mb[3] = {mt, e->EI2 / L0 * (2 * ta[1] + 4 * tb[1]), e->EI3 / L0 * (2 * ta[2] + 4 * tb[2])};
    if (energy)
        *energy = 0.5 * e->EA / L0 * u * u + 0.5 * mt * (tb[0] - ta[0]) +
                  0.5 * (ma[1] * ta[1] + mb[1] * tb[1] + ma[2] * ta[2] + mb[2] * tb[2]);

    /* d theta = J^{-1}(theta) (Rr^T dw_node - omega): moments conjugate to spins */
    double Sa[3], Sb[3], S[3];
    fvb_jinv_t(ta, ma, Sa);
    fvb_jinv_t(tb, mb, Sb);
    for (int k = 0; k < 3; k++)
        S[k] = Sa[k] + Sb[k];
    /* frame spin omega (local components):
     *   omega3 = e2.dd / l, omega2 = -e3.dd / l,
     *   omega1 = -(q1 e3.dd / l - (dwa.(pa x e3) + dwb.(pb x e3)) / 2) / q2 */
    double h[3], ca[3], cb[3], ma_g[3], mb_g[3];
    for (int k = 0; k < 3; k++)
        h[k] = (-S[2] * e2[k] + S[1] * e3[k] + S[0] * q1 / q2 * e3[k]) / l;
    fv_v3_cross(pa, e3, ca);
    fv_v3_cross(pb, e3, cb);
    fv_m3_vec(Rr, Sa, ma_g);
    fv_m3_vec(Rr, Sb, mb_g);
    double s1 = S[0] / (2 * q2);
    for (int k = 0; k < 3; k++) {
        f[k] = -N * e1[k] - h[k];
        f[3 + k] = ma_g[k] - s1 * ca[k];
        f[6 + k] = N * e1[k] + h[k];
        f[9 + k] = mb_g[k] - s1 * cb[k];
    }
}

void fvb_element_force(const fvb_element *e, const double ua[3], const double ub[3],
                       const double qa[4], const double qb[4], double f[12], double *energy)
{
    double du[3] = {ub[0] - ua[0], ub[1] - ua[1], ub[2] - ua[2]};
    node_frame A, B;
    node_frame_of(e, qa, &A);
    node_frame_of(e, qb, &B);
    force_parts(e, du, &A, &B, f, energy, 1);
}

void fvb_element_tangent(const fvb_element *e, const double ua[3], const double ub[3],
                         const double qa[4], const double qb[4], double K[144])
{
    /* Bar part in closed form: K = EA/l0 e1 e1^T + N/l (I - e1 e1^T) on the
     * translations. Differencing it instead would put its truncation error,
     * ~EA (h/l)^2, into the far softer bending modes and stall Newton. */
    double du[3] = {ub[0] - ua[0], ub[1] - ua[1], ub[2] - ua[2]};
    double d[3] = {e->D0[0] + du[0], e->D0[1] + du[1], e->D0[2] + du[2]};
    double l = fv_v3_norm(d), e1[3] = {d[0] / l, d[1] / l, d[2] / l};
    double N = e->EA / e->l0 * (2.0 * fv_v3_dot(e->D0, du) + fv_v3_dot(du, du)) / (l + e->l0);
    /* step of the rest: relative to the element length for translations,
     * absolute (radians) for spins. The translation columns come from
     * differencing in du = ub - ua, on which alone the force depends: the
     * columns of ua are minus those of ub. */
    const double hr = 1e-6;
    double fp[12], fm[12];
    node_frame A, B;
    node_frame_of(e, qa, &A);
    node_frame_of(e, qb, &B);
    double ht = hr * e->l0;
    for (int c = 0; c < 3; c++) {
        double dp[3] = {du[0], du[1], du[2]}, dm[3] = {du[0], du[1], du[2]};
        dp[c] += ht;
        dm[c] -= ht;
        force_parts(e, dp, &A, &B, fp, NULL, 0);
        force_parts(e, dm, &A, &B, fm, NULL, 0);
        for (int i = 0; i < 12; i++) {
            double k = (fp[i] - fm[i]) / (2 * ht);
            K[12 * i + 6 + c] = k;
            K[12 * i + c] = -k;
        }
    }
    for (int side = 0; side < 2; side++)
        for (int c = 0; c < 3; c++) {
            double qp[4], qm[4], w[3] = {0, 0, 0};
            memcpy(qp, side ? qb : qa, sizeof qp);
            memcpy(qm, qp, sizeof qm);
            w[c] = hr;
            fvb_quat_spin(qp, w);
            w[c] = -hr;
            fvb_quat_spin(qm, w);
            node_frame P, M;
            node_frame_of(e, qp, &P);
            node_frame_of(e, qm, &M);
            force_parts(e, du, side ? &A : &P, side ? &P : &B, fp, NULL, 0);
            force_parts(e, du, side ? &A : &M, side ? &M : &B, fm, NULL, 0);
            int j = 6 * side + 3 + c;
            for (int i = 0; i < 12; i++)
                K[12 * i + j] = (fp[i] - fm[i]) / (2 * hr);
        }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double k = e->EA / e->l0 * e1[i] * e1[j] + N / l * ((i == j) - e1[i] * e1[j]);
            K[12 * i + j] += k;
            K[12 * (i + 6) + j + 6] += k;
            K[12 * i + j + 6] -= k;
            K[12 * (i + 6) + j] -= k;
        }
}

void fvb_element_scatter(const double Ke[144], int e, double *G, size_t col_stride)
{
    for (int i = 0; i < 12; i++) {
        int gi = 6 * e + i - 6;
        if (gi < 0)
            continue;
        for (int j = 0; j < 12; j++) {
            int gj = 6 * e + j - 6;
            if (gj >= 0)
                G[(size_t)gj * col_stride + gi] += Ke[12 * i + j];
        }
    }
}
