/* Finite-rotation helpers (see rotation.h). Quaternions avoid the drift of
 * repeatedly multiplied matrices; conversions use the branch that is best
 * conditioned (Shepperd's choice of the largest quaternion component), and
 * every small-angle series is switched on below an angle where the closed
 * form loses digits. */
#include "rotation.h"

#include <math.h>

void fvb_cross(const double a[3], const double b[3], double out[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

double fvb_dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

double fvb_norm(const double a[3]) { return sqrt(fvb_dot(a, a)); }

void fvb_quat_from_rotvec(const double th[3], double q[4])
{
    double phi = fvb_norm(th);
    /* sin(phi/2)/phi, series below 1e-4 where the quotient loses digits */
    double s = phi < 1e-4 ? 0.5 - phi * phi / 48.0 : sin(0.5 * phi) / phi;
    q[0] = cos(0.5 * phi);
    q[1] = s * th[0];
    q[2] = s * th[1];
    q[3] = s * th[2];
}

void fvb_quat_mul(const double a[4], const double b[4], double out[4])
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

void fvb_quat_to_matrix(const double q[4], double R[9])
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

void fvb_quat_spin(double q[4], const double dw[3])
{
    double dq[4], r[4];
    fvb_quat_from_rotvec(dw, dq);
    fvb_quat_mul(dq, q, r);
    double n = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    for (int k = 0; k < 4; k++)
        q[k] = r[k] / n;
}

void fvb_quat_to_rotvec(const double q[4], double th[3])
{
    double w = q[0], v[3] = {q[1], q[2], q[3]};
    if (w < 0) { /* same rotation, angle <= pi */
        w = -w;
        v[0] = -v[0];
        v[1] = -v[1];
        v[2] = -v[2];
    }
    double s = fvb_norm(v);
    double phi = 2.0 * atan2(s, w);
    /* phi / sin(phi/2) with sin(phi/2) = s; series for tiny s */
    double f = s < 1e-8 ? 2.0 / (w > 0 ? w : 1.0) : phi / s;
    th[0] = f * v[0];
    th[1] = f * v[1];
    th[2] = f * v[2];
}

void fvb_matrix_to_rotvec(const double R[9], double th[3])
{
    double q[4];
    double tr = R[0] + R[4] + R[8];
    if (tr >= R[0] && tr >= R[4] && tr >= R[8]) {
        double w = 0.5 * sqrt(1.0 + tr);
        q[0] = w;
        q[1] = (R[7] - R[5]) / (4 * w);
        q[2] = (R[2] - R[6]) / (4 * w);
        q[3] = (R[3] - R[1]) / (4 * w);
    } else if (R[0] >= R[4] && R[0] >= R[8]) {
        double x = 0.5 * sqrt(1.0 + R[0] - R[4] - R[8]);
        q[1] = x;
        q[0] = (R[7] - R[5]) / (4 * x);
        q[2] = (R[1] + R[3]) / (4 * x);
        q[3] = (R[2] + R[6]) / (4 * x);
    } else if (R[4] >= R[8]) {
        double y = 0.5 * sqrt(1.0 - R[0] + R[4] - R[8]);
        q[2] = y;
        q[0] = (R[2] - R[6]) / (4 * y);
        q[1] = (R[1] + R[3]) / (4 * y);
        q[3] = (R[5] + R[7]) / (4 * y);
    } else {
        double z = 0.5 * sqrt(1.0 - R[0] - R[4] + R[8]);
        q[3] = z;
        q[0] = (R[3] - R[1]) / (4 * z);
        q[1] = (R[2] + R[6]) / (4 * z);
        q[2] = (R[5] + R[7]) / (4 * z);
    }
    fvb_quat_to_rotvec(q, th);
}

void fvb_jinv_t(const double th[3], const double m[3], double out[3])
{
    /* J^{-1} = I - [th]/2 + c [th]^2, so J^{-T} m = m + th x m / 2 + c th x (th x m),
     * c = 1/phi^2 - (1 + cos phi) / (2 phi sin phi) -> 1/12 + phi^2/720 */
    double phi2 = fvb_dot(th, th), phi = sqrt(phi2);
    double c = phi < 1e-3 ? 1.0 / 12.0 + phi2 / 720.0
                          : 1.0 / phi2 - (1.0 + cos(phi)) / (2.0 * phi * sin(phi));
    double a[3], b[3];
    fvb_cross(th, m, a);
    fvb_cross(th, a, b);
    for (int k = 0; k < 3; k++)
        out[k] = m[k] + 0.5 * a[k] + c * b[k];
}

void fvb_mat_mul(const double A[9], const double B[9], double C[9])
{
    double T[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            T[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
    for (int k = 0; k < 9; k++)
        C[k] = T[k];
}

void fvb_mat_tmul(const double A[9], const double B[9], double C[9])
{
    double T[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            T[3 * i + j] = A[i] * B[j] + A[3 + i] * B[3 + j] + A[6 + i] * B[6 + j];
    for (int k = 0; k < 9; k++)
        C[k] = T[k];
}

void fvb_mat_vec(const double A[9], const double v[3], double out[3])
{
    double x = A[0] * v[0] + A[1] * v[1] + A[2] * v[2];
    double y = A[3] * v[0] + A[4] * v[1] + A[5] * v[2];
    double z = A[6] * v[0] + A[7] * v[1] + A[8] * v[2];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

void fvb_mat_tvec(const double A[9], const double v[3], double out[3])
{
    double x = A[0] * v[0] + A[3] * v[1] + A[6] * v[2];
    double y = A[1] * v[0] + A[4] * v[1] + A[7] * v[2];
    double z = A[2] * v[0] + A[5] * v[1] + A[8] * v[2];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}
