/* Normal modes of the beam about its current state: the tangent stiffness of
 * the last converged equilibrium (the element tangents carry the geometric
 * stiffness of the current internal forces, the applied loads their load
 * stiffness) and a consistent mass matrix, then K phi = omega^2 M phi by
 * LAPACK dsygvx for the lowest modes. FV_BEAM_K_DEFORMED_LINEAR swaps the
 * tangent for the stress-free stiffness of the current shape (what a linear
 * modal analysis of the deformed geometry sees); the mass is the same.
 *
 * Mass model. A section point at arm r from the axis (r = mass_offset e2,
 * or a point mass's arm turned with its node) moves with u + theta x r, so
 * the kinetic energy per length of a section with mass m, c.g. at r and
 * rotary inertia J_cg about its c.g. is
 *   T = 1/2 [u' theta'] [[m I, -m [r]x], [m [r]x, J_cg - m [r]x [r]x]] [u' theta']^T,
 * i.e. T^T diag(m I, J_cg) T with T = [[I, -[r]x], [0, I]]: positive
 * semi-definite for any offset. Along an element the translations normal to
 * the axis are the cubic Hermite fields of the stiffness element (their
 * slopes are the bending rotations), axial translation and twist are
 * linear; the element matrix is integrated exactly by 4-point Gauss in the
 * element's current corotated frame. */
#include "beam_impl.h"

#include "rotation.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int fv_beam_n_dof(const fv_beam *b) { return 6 * (b->n - 1); }

/* C (n x m) += alpha op(A) op(B), row-major, op = transpose when ta/tb:
 * A is n x k (k x n transposed), B k x m (m x k transposed). */
static void gemm(int n, int m, int k, const double *A, int ta, const double *B, int tb, double alpha, double *C)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < m; j++) {
            double s = 0;
            for (int p = 0; p < k; p++)
                s += (ta ? A[p * n + i] : A[i * k + p]) * (tb ? B[j * k + p] : B[p * m + j]);
            C[i * m + j] += alpha * s;
        }
}

/* [r]x (row-major): [r]x v = r x v */
static void skew(const double r[3], double S[9])
{
    S[0] = 0;     S[1] = -r[2]; S[2] = r[1];
    S[3] = r[2];  S[4] = 0;     S[5] = -r[0];
    S[6] = -r[1]; S[7] = r[0];  S[8] = 0;
}

/* The 6x6 section/point mass matrix (row-major) of mass m at arm r with
 * rotary inertia Jcg (3x3 row-major, about its c.g.), in any one frame. */
static void rigid_mass(double m, const double r[3], const double Jcg[9], double Ms[36])
{
    double S[9];
    skew(r, S);
    memset(Ms, 0, sizeof(double) * 36);
    for (int i = 0; i < 3; i++) {
        Ms[6 * i + i] = m;
        for (int j = 0; j < 3; j++) {
            double ss = 0;
            for (int k = 0; k < 3; k++)
                ss += S[3 * i + k] * S[3 * k + j];
            Ms[6 * i + 3 + j] = -m * S[3 * i + j];
            Ms[6 * (3 + i) + j] = m * S[3 * i + j];
            Ms[6 * (3 + i) + 3 + j] = Jcg[3 * i + j] - m * ss;
        }
    }
}

/* N (6 x 12, row-major): section motion (u1, u2, u3, theta1, theta2,
 * theta3) at xi in [0, 1] from the element's local dofs (node a: u, theta;
 * node b: u, theta), length l. v = u2 pairs with theta3 = v', w = u3 with
 * theta2 = -w'. */
static void shape(double xi, double l, double N[72])
{
    double x2 = xi * xi, x3 = x2 * xi;
    double h1 = 1 - 3 * x2 + 2 * x3, h2 = l * (xi - 2 * x2 + x3), h3 = 3 * x2 - 2 * x3, h4 = l * (x3 - x2);
    double d1 = (-6 * xi + 6 * x2) / l, d2 = 1 - 4 * xi + 3 * x2, d3 = (6 * xi - 6 * x2) / l, d4 = 3 * x2 - 2 * xi;
    memset(N, 0, sizeof(double) * 72);
    /* u1, theta1: linear */
    N[12 * 0 + 0] = 1 - xi;
    N[12 * 0 + 6] = xi;
    N[12 * 3 + 3] = 1 - xi;
    N[12 * 3 + 9] = xi;
    /* v = u2 with theta3 */
    N[12 * 1 + 1] = h1;
    N[12 * 1 + 5] = h2;
    N[12 * 1 + 7] = h3;
    N[12 * 1 + 11] = h4;
    N[12 * 5 + 1] = d1;
    N[12 * 5 + 5] = d2;
    N[12 * 5 + 7] = d3;
    N[12 * 5 + 11] = d4;
    /* w = u3 with theta2 = -w' */
    N[12 * 2 + 2] = h1;
    N[12 * 2 + 4] = -h2;
    N[12 * 2 + 8] = h3;
    N[12 * 2 + 10] = -h4;
    N[12 * 4 + 2] = -d1;
    N[12 * 4 + 4] = d2;
    N[12 * 4 + 8] = -d3;
    N[12 * 4 + 10] = d4;
}

/* Consistent mass of element e in global axes (12 x 12 row-major). */
static void element_mass(const fv_beam *b, int e, double Mg[144])
{
    const fvb_element *el = &b->el[e];
    const double *ji = &b->einertia[4 * e];
    double m = b->emass[e], l = el->l0, r[3] = {0, ji[0], 0};
    double J[9] = {ji[1], 0, 0, 0, ji[2], 0, 0, 0, ji[3]}, Ms[36], N[72], Ml[144] = {0};
    rigid_mass(m, r, J, Ms);
    static const double gx[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263};
    static const double gw[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731, 0.1739274225687269};
    for (int g = 0; g < 4; g++) {
        shape(gx[g], l, N);
        double MN[72];
        memset(MN, 0, sizeof MN);
        gemm(6, 12, 6, Ms, 0, N, 0, 1.0, MN);
        gemm(12, 12, 6, N, 1, MN, 0, gw[g] * l, Ml);
    }
    /* global = blockdiag(Rr) local blockdiag(Rr)^T */
    double Rr[9];
    fvb_element_frame(el, &b->u[3 * e], &b->u[3 * e + 3], &b->q[4 * e], &b->q[4 * e + 4], Rr);
    double T[144] = {0}, TM[144] = {0};
    for (int blk = 0; blk < 4; blk++)
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                T[12 * (3 * blk + i) + 3 * blk + j] = Rr[3 * i + j];
    gemm(12, 12, 12, T, 0, Ml, 0, 1.0, TM);
    memset(Mg, 0, sizeof(double) * 144);
    gemm(12, 12, 12, TM, 0, T, 1, 1.0, Mg);
}

/* Point mass p in global axes at its node's current rotation (6 x 6). */
static void point_mass(const fv_beam *b, int p, double Ms[36])
{
    const fv_beam_point_mass *pm = &b->pm[p];
    double R[9], r[3], J[9], RJ[9];
    fvb_quat_to_matrix(&b->q[4 * pm->node], R);
    fv_m3_vec(R, pm->arm, r);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            RJ[3 * i + j] = R[3 * i + j] * pm->inertia[j];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double s = 0;
            for (int k = 0; k < 3; k++)
                s += RJ[3 * i + k] * R[3 * j + k];
            J[3 * i + j] = s;
        }
    rigid_mass(pm->mass, r, J, Ms);
}

/* The stress-free stiffness of the current shape: every element rebuilt
 * straight between its current end points in its corotated frame (the
 * chord of the deformed beam, as a mesh exported in that shape would be),
 * unstrained, and its tangent taken there. With no internal forces and no
 * applied loads the tangent is the linear material stiffness alone: no
 * geometric stiffness of the preload, no load stiffness. */
static int deformed_linear_stiffness(const fv_beam *b, double *K, fv_error *err)
{
    int n = b->n, nd = 6 * (n - 1);
    static const double zero[3] = {0, 0, 0}, id[4] = {1, 0, 0, 0};
    double Ke[144];
    for (int e = 0; e < n - 1; e++) {
        const fvb_element *el = &b->el[e];
        double xa[3], xb[3], Rr[9];
        for (int i = 0; i < 3; i++) {
            xa[i] = b->X[3 * e + i] + b->u[3 * e + i];
            xb[i] = b->X[3 * e + 3 + i] + b->u[3 * e + 3 + i];
        }
        fvb_element_frame(el, &b->u[3 * e], &b->u[3 * e + 3], &b->q[4 * e], &b->q[4 * e + 4], Rr);
        double chord[3] = {Rr[1], Rr[4], Rr[7]};
        fvb_element fresh;
        if (fvb_element_init(&fresh, xa, xb, chord))
            return fv_fail(err, FV_ERR_INVALID, "beam modes: element %d has collapsed in the current state", e + 1);
        fresh.EA = el->EA;
        fresh.GJ = el->GJ;
        fresh.EI2 = el->EI2;
        fresh.EI3 = el->EI3;
        fvb_element_tangent(&fresh, zero, zero, id, id, Ke);
        fvb_element_scatter(Ke, e, K, (size_t)nd);
    }
    return FV_OK;
}

int fv_beam_modal_matrices(fv_beam *b, double *K, double *M, fv_error *err)
{
    return fv_beam_modal_matrices_kind(b, FV_BEAM_K_TANGENT, K, M, err);
}

int fv_beam_modal_matrices_kind(fv_beam *b, fv_beam_modal_stiffness kind, double *K, double *M, fv_error *err)
{
    int n = b->n, nd = 6 * (n - 1);
    size_t nn = (size_t)nd * (size_t)nd;
    if (kind != FV_BEAM_K_TANGENT && kind != FV_BEAM_K_DEFORMED_LINEAR)
        return fv_fail(err, FV_ERR_INVALID, "beam modes: unknown stiffness kind %d", (int)kind);
    if (K && kind == FV_BEAM_K_DEFORMED_LINEAR) {
        memset(K, 0, sizeof(double) * nn);
        int rc = deformed_linear_stiffness(b, K, err);
        if (rc)
            return rc;
        /* symmetric up to the finite-difference error of the element tangent */
        for (int j = 0; j < nd; j++)
            for (int i = 0; i < j; i++) {
                double s = 0.5 * (K[(size_t)j * nd + i] + K[(size_t)i * nd + j]);
                K[(size_t)j * nd + i] = K[(size_t)i * nd + j] = s;
            }
    } else if (K) {
        double res = fvb_tangent_at_state(b);
        if (!isfinite(res))
            return fv_fail(err, FV_ERR_INVALID, "beam modes: the current state is not finite");
        memset(K, 0, sizeof(double) * nn);
        for (int j = 0; j < nd; j++)
            for (int i = j - FVB_KU < 0 ? 0 : j - FVB_KU; i <= j + FVB_KL && i < nd; i++)
                K[(size_t)j * nd + i] = b->ab[(size_t)j * FVB_LDAB + FVB_KL + FVB_KU + i - j];
        /* the spin-parametrised tangent is symmetric at equilibrium up to the
         * residual and the finite-difference error: keep the symmetric part */
        for (int j = 0; j < nd; j++)
            for (int i = 0; i < j; i++) {
                double s = 0.5 * (K[(size_t)j * nd + i] + K[(size_t)i * nd + j]);
                K[(size_t)j * nd + i] = K[(size_t)i * nd + j] = s;
            }
    }
    if (M) {
        memset(M, 0, sizeof(double) * nn);
        double Me[144];
        for (int e = 0; e < n - 1; e++) {
            element_mass(b, e, Me);
            fvb_element_scatter(Me, e, M, (size_t)nd);
        }
        for (int p = 0; p < b->n_pm; p++) {
            int k = b->pm[p].node;
            if (k == 0)
                continue; /* on the clamped root */
            double Ms[36];
            point_mass(b, p, Ms);
            for (int i = 0; i < 6; i++)
                for (int j = 0; j < 6; j++)
                    M[(size_t)(6 * (k - 1) + j) * nd + 6 * (k - 1) + i] += Ms[6 * i + j];
        }
    }
    return FV_OK;
}

static const char *const dof_name[6] = {"x translation", "y translation", "z translation",
                                        "x rotation", "y rotation", "z rotation"};

int fv_beam_modes(fv_beam *b, int n_modes, double *omega, double *phi, fv_error *err)
{
    return fv_beam_modes_kind(b, FV_BEAM_K_TANGENT, n_modes, omega, phi, err);
}

int fv_beam_modes_kind(fv_beam *b, fv_beam_modal_stiffness kind, int n_modes, double *omega, double *phi,
                       fv_error *err)
{
    int n = b->n, nd = 6 * (n - 1);
    if (n_modes < 1 || n_modes > nd)
        return fv_fail(err, FV_ERR_INVALID, "beam modes: n_modes %d must be in 1..%d (the beam's degrees of freedom)",
                       n_modes, nd);
    size_t nn = (size_t)nd * (size_t)nd;
    double *K = malloc(sizeof(double) * nn), *M = malloc(sizeof(double) * nn);
    double *w = malloc(sizeof(double) * (size_t)nd), *Z = malloc(sizeof(double) * (size_t)nd * (size_t)n_modes);
    lapack_int *ifail = malloc(sizeof(lapack_int) * (size_t)nd);
    int rc = FV_OK;
    if (!K || !M || !w || !Z || !ifail) {
        rc = fv_fail(err, FV_ERR_NOMEM, "beam modes: %d dof", nd);
        goto done;
    }
    if ((rc = fv_beam_modal_matrices_kind(b, kind, K, M, err)))
        goto done;
    lapack_int found = 0;
    double abstol = 2.0 * LAPACKE_dlamch('S');
    lapack_int info = LAPACKE_dsygvx(LAPACK_COL_MAJOR, 1, 'V', 'I', 'U', nd, K, nd, M, nd, 0.0, 0.0, 1, n_modes,
                                     abstol, &found, w, Z, nd, ifail);
    if (info > nd) {
        int d = (int)(info - nd) - 1;
        rc = fv_fail(err, FV_ERR_SINGULAR,
                     "beam modes: the mass matrix is singular (no mass on the %s of beam node %d): give "
                     "mass_per_length > 0, torsional_inertia > 0 (structure keys) or point masses",
                     dof_name[d % 6], d / 6 + 1);
        goto done;
    }
    if (info != 0 || found != n_modes) {
        rc = fv_fail(err, FV_ERR_CONVERGENCE, "beam modes: LAPACK dsygvx failed (info %d, %d of %d modes)", (int)info,
                     (int)found, n_modes);
        goto done;
    }
    for (int m = 0; m < n_modes; m++) {
        omega[m] = w[m] >= 0 ? sqrt(w[m]) : -sqrt(-w[m]);
        const double *z = &Z[(size_t)m * nd];
        int imax = 0;
        for (int i = 1; i < nd; i++)
            if (fabs(z[i]) > fabs(z[imax]) * (1.0 + 1e-9))
                imax = i;
        double sg = z[imax] < 0 ? -1.0 : 1.0;
        double *p = &phi[(size_t)m * 6 * n];
        memset(p, 0, sizeof(double) * 6);
        for (int i = 0; i < nd; i++)
            p[6 + i] = sg * z[i];
    }
done:
    free(K);
    free(M);
    free(w);
    free(Z);
    free(ifail);
    return rc;
}
