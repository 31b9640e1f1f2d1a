/* Finite-rotation helpers of the beam: rotation vectors, unit quaternions and
 * 3x3 matrices (row-major). Nodal rotations are stored as quaternions and
 * updated multiplicatively (R <- exp(dw) R, dw a spatial spin), because
 * rotation vectors do not add; the corotational element needs the log map and
 * the inverse of its tangent (left Jacobian) to turn spins into variations of
 * its local rotations. Internal to src/beam. */
#ifndef FLEXVLM_BEAM_ROTATION_H
#define FLEXVLM_BEAM_ROTATION_H

#include <math.h>

#include "../core/vec3.h"

/* q = (w, x, y, z), unit. */
void fvb_quat_from_rotvec(const double th[3], double q[4]);
/* q <- exp(dw) q, renormalised. */
void fvb_quat_spin(double q[4], const double dw[3]);
/* Rotation vector of q (angle in [0, pi]). */
void fvb_quat_to_rotvec(const double q[4], double th[3]);

/* Rotation vector of a rotation matrix (angle in [0, pi]). */
void fvb_matrix_to_rotvec(const double R[9], double th[3]);

/* out = J^{-T}(th) m, J the left Jacobian of exp: exp(th + d) = exp(J d) exp(th). */
void fvb_jinv_t(const double th[3], const double m[3], double out[3]);

/* The quaternion and matrix (row-major 3x3) helpers are inline (the
 * vector ones are in core/vec3.h): the element calls them tens of times per force evaluation, and a
 * call costs about as much as the arithmetic. */
static inline void fvb_quat_mul(const double a[4], const double b[4], double out[4])
{
    double w = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    double x = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    double y = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    double z = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
    out[0] = w;
    out[1] = x;
    out[2] = y;
    out[3] = z;
}

static inline void fvb_quat_to_matrix(const double q[4], double R[9])
{
    double w = q[0], x = q[1], y = q[2], z = q[3];
    R[0] = 1 - 2 * (y * y + z * z);
    R[1] = 2 * (x * y - w * z);
    R[2] = 2 * (x * z + w * y);
    R[3] = 2 * (x * y + w * z);
    R[4] = 1 - 2 * (x * x + z * z);
    R[5] = 2 * (y * z - w * x);
    R[6] = 2 * (x * z - w * y);
    R[7] = 2 * (y * z + w * x);
    R[8] = 1 - 2 * (x * x + y * y);
}

/* C = A B */
static inline void fvb_mat_mul(const double A[9], const double B[9], double C[9])
{
    double T[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            T[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
    for (int k = 0; k < 9; k++)
        C[k] = T[k];
}

/* C = A^T B */
static inline void fvb_mat_tmul(const double A[9], const double B[9], double C[9])
{
    double T[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            T[3 * i + j] = A[i] * B[j] + A[3 + i] * B[3 + j] + A[6 + i] * B[6 + j];
    for (int k = 0; k < 9; k++)
        C[k] = T[k];
}

#endif
