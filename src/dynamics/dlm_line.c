/* The quartic line integral of the doublet-lattice method: the planar and
 * nonplanar incremental kernels are evaluated at the five points
 * eta = -e, -e/2, 0, e/2, e of a doublet line, each fitted by a quartic
 * P(eta) = C + B eta + A eta^2 + D eta^3 + E eta^4 (Rodden, Taylor &
 * McIntosh 1998), and
 *   D1 = int P1(eta) / ((ybar - eta)^2 + zbar^2) deta,
 *   D2 = int P2(eta) / ((ybar - eta)^2 + zbar^2)^2 deta
 * are integrated exactly from the moments of eta^n (n = 0..4) against the
 * two denominators, by recurrence from the two elementary ones. ybar, zbar
 * are the receiving point's coordinates in the line's own y-z frame.
 * A receiving point in the plane of the line (|zbar| <= 1e-3 e) takes
 * Mangler's finite part for the planar integral, and D2 = 0: there the
 * pi/|zbar| parts of D1 and D2 cancel exactly and the nonplanar numerator
 * vanishes with zbar.
 * Two variants exist for validation only: the parabolic fit (three points,
 * Albano & Rodden 1969) and the total kernel (steady part included, no
 * vortex-lattice D0), which together are the formulation of Blair's
 * published example. */
#include "dlm_internal.h"

#include <math.h>

#define INV8PI 0.039788735772973836 /* 1 / (8 pi) */
#define COPLANAR 1e-3

double complex fv_dlm_line_integral(const fv_dlm_line *L, const double c[3], double nry,
                                    double nrz, double kb, double mach, int variant)
{
    const int total = variant & FV_DLM_TOTAL_KERNEL, parabolic = variant & FV_DLM_PARABOLIC;
    static const double t[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
    double complex p1[5], p2[5];
    const double T1 = nry * L->ny + nrz * L->nz;
    for (int q = 0; q < 5; q++) {
        double sx = L->a[0] + t[q] * (L->b[0] - L->a[0]);
        double sy = L->a[1] + t[q] * (L->b[1] - L->a[1]);
        double sz = L->a[2] + t[q] * (L->b[2] - L->a[2]);
        double x0 = c[0] - sx, y0 = c[1] - sy, z0 = c[2] - sz;
        double r1 = sqrt(y0 * y0 + z0 * z0);
        double complex d1, d2;
        fv_dlm_kernel(x0, r1, kb, mach, &d1, &d2);
        if (total) { /* add the steady kernel back */
            double b2 = 1.0 - mach * mach, R = sqrt(x0 * x0 + b2 * r1 * r1);
            d1 += 1.0 + x0 / R;
            d2 += -2.0 - (x0 / R) * (2.0 + b2 * r1 * r1 / (R * R));
        }
        double T2 = (nry * y0 + nrz * z0) * (L->ny * y0 + L->nz * z0);
        p1[q] = d1 * T1;
        p2[q] = d2 * T2;
    }
    const double e = L->e, e2 = e * e;
    double my = 0.5 * (L->a[1] + L->b[1]), mz = 0.5 * (L->a[2] + L->b[2]);
    double dy = c[1] - my, dz = c[2] - mz;
    double yb = dy * L->nz - dz * L->ny, zb = dy * L->ny + dz * L->nz;
    double r2 = yb * yb + zb * zb;
    int coplanar = fabs(zb) <= COPLANAR * e;
    double F = coplanar ? 2.0 * e / (r2 - e2) : atan2(2.0 * e * fabs(zb), r2 - e2) / fabs(zb);
    double Qp = (e - yb) * (e - yb) + zb * zb, Qm = (e + yb) * (e + yb) + zb * zb;
    double In[5];
    In[0] = F;
    In[1] = 0.5 * log(Qp / Qm) + yb * F;
    In[2] = 2.0 * e + 2.0 * yb * In[1] - r2 * In[0];
    In[3] = 2.0 * yb * In[2] - r2 * In[1];
    In[4] = 2.0 * e * e2 / 3.0 + 2.0 * yb * In[3] - r2 * In[2];

    /* quartic coefficients by power: c[0] = C, c[1] = B, c[2] = A, c[3] = D, c[4] = E */
    double complex sum = 0.0;
    for (int f = 0; f < (coplanar ? 1 : 2); f++) {
        const double complex *p = f ? p2 : p1;
        double complex cf[5];
        cf[0] = p[2];
        if (parabolic) { /* through eta = -e, 0, e */
            cf[1] = (p[4] - p[0]) / (2.0 * e);
            cf[2] = (p[0] - 2.0 * p[2] + p[4]) / (2.0 * e2);
            cf[3] = cf[4] = 0.0;
        } else {
            cf[1] = (p[0] - 8.0 * p[1] + 8.0 * p[3] - p[4]) / (6.0 * e);
            cf[2] = (-p[0] + 16.0 * p[1] - 30.0 * p[2] + 16.0 * p[3] - p[4]) / (6.0 * e2);
            cf[3] = 2.0 * (-p[0] + 2.0 * p[1] - 2.0 * p[3] + p[4]) / (3.0 * e2 * e);
            cf[4] = 2.0 * (p[0] - 4.0 * p[1] + 6.0 * p[2] - 4.0 * p[3] + p[4]) / (3.0 * e2 * e2);
        }
        double Mn[5];
        if (!f) {
            for (int n = 0; n < 5; n++)
                Mn[n] = In[n];
        } else {
            Mn[0] = ((e - yb) / Qp + (e + yb) / Qm + F) / (2.0 * zb * zb);
            Mn[1] = 0.5 * (1.0 / Qm - 1.0 / Qp) + yb * Mn[0];
            for (int n = 2; n < 5; n++)
                Mn[n] = In[n - 2] + 2.0 * yb * Mn[n - 1] - r2 * Mn[n - 2];
        }
        for (int n = 0; n < 5; n++)
            sum += cf[n] * Mn[n];
    }
    return INV8PI * sum;
}
