/* Finite-rotation helpers of the beam: rotation vectors, unit quaternions and
 * 3x3 matrices (row-major). Nodal rotations are stored as quaternions and
 * updated multiplicatively (R <- exp(dw) R, dw a spatial spin), because
 * rotation vectors do not add; the corotational element needs the log map and
 * the inverse of its tangent (left Jacobian) to turn spins into variations of
 * its local rotations. Internal to src/beam. */
#ifndef FLEXVLM_BEAM_ROTATION_H
#define FLEXVLM_BEAM_ROTATION_H

void fvb_cross(const double a[3], const double b[3], double out[3]);
double fvb_dot(const double a[3], const double b[3]);
double fvb_norm(const double a[3]);

/* q = (w, x, y, z), unit. */
void fvb_quat_from_rotvec(const double th[3], double q[4]);
void fvb_quat_mul(const double a[4], const double b[4], double out[4]);
void fvb_quat_to_matrix(const double q[4], double R[9]);
/* q <- exp(dw) q, renormalised. */
void fvb_quat_spin(double q[4], const double dw[3]);
/* Rotation vector of q (angle in [0, pi]). */
void fvb_quat_to_rotvec(const double q[4], double th[3]);

/* Rotation vector of a rotation matrix (angle in [0, pi]). */
void fvb_matrix_to_rotvec(const double R[9], double th[3]);

/* out = J^{-T}(th) m, J the left Jacobian of exp: exp(th + d) = exp(J d) exp(th). */
void fvb_jinv_t(const double th[3], const double m[3], double out[3]);

/* Matrix helpers (row-major 3x3). */
void fvb_mat_mul(const double A[9], const double B[9], double C[9]);     /* C = A B */
void fvb_mat_tmul(const double A[9], const double B[9], double C[9]);    /* C = A^T B */
void fvb_mat_vec(const double A[9], const double v[3], double out[3]);   /* A v */
void fvb_mat_tvec(const double A[9], const double v[3], double out[3]);  /* A^T v */

#endif
