/* Finite-rotation helpers (see rotation.h). Quaternions avoid the drift of
 * repeatedly multiplied matrices; conversions use the branch that is best
 * conditioned (Shepperd's choice of the largest quaternion component), and
 * every small-angle series is switched on below an angle where the closed
 * form loses digits. */
#include "rotation.h"

#include <math.h>

void fvb_quat_from_rotvec(const double th[3], double q[4])
{
    double phi = fv_v3_norm(th);
    /* sin(phi/2)/phi, series below 1e-4 where the quotient loses digits */
    double s = phi < 1e-4 ? 0.5 - phi * phi / 48.0 : sin(0.5 * phi) / phi;
    q[0] = cos(0.5 * phi);
    q[1] = s * th[0];
    q[2] = s * th[1];
    q[3] = s * th[2];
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
    double s = fv_v3_norm(v);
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
    double phi2 = fv_v3_dot(th, th), phi = sqrt(phi2);
    double c = phi < 1e-3 ? 1.0 / 12.0 + phi2 / 720.0
                          : 1.0 / phi2 - (1.0 + cos(phi)) / (2.0 * phi * sin(phi));
    double a[3], b[3];
    fv_v3_cross(th, m, a);
    fv_v3_cross(th, a, b);
    for (int k = 0; k < 3; k++)
        out[k] = m[k] + 0.5 * a[k] + c * b[k];
}

