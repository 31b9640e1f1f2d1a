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

/* Points per line by distance: the quartic near the line; farther out the
 * kernel is smooth along it and a parabola (beyond 6 half-spans) or its
 * centre value (beyond 20 half-spans, when omega/U times the line's extent
 * is below 0.3) integrates it to the same accuracy at 3/5 or 1/5 of the
 * cost. Depends on geometry and k only: deterministic. */
#define FAR3_RHO2 36.0
#define FAR1_RHO2 400.0
#define FAR1_KAPPA 0.3

double complex fv_dlm_line_integral(const fv_dlm_line *L, const double c[3], double nry,
                                    double nrz, double kb, double mach, int variant)
{
    const int total = variant & FV_DLM_TOTAL_KERNEL;
    const double e = L->e, e2 = e * e;
    const double my = 0.5 * (L->a[1] + L->b[1]), mz = 0.5 * (L->a[2] + L->b[2]);
    const double dy = c[1] - my, dz = c[2] - mz;
    const double yb = dy * L->nz - dz * L->ny, zb = dy * L->ny + dz * L->nz;
    const double r2 = yb * yb + zb * zb;
    int npt = 5;
    if (variant & FV_DLM_PARABOLIC) {
        npt = 3;
    } else if (!variant) {
        double kappa = kb * (e + 0.5 * fabs(L->b[0] - L->a[0]));
        npt = r2 > FAR1_RHO2 * e2 && kappa < FAR1_KAPPA ? 1 : r2 > FAR3_RHO2 * e2 ? 3 : 5;
    }
    /* node q at eta = (t - 1/2) 2e: p[0] -e, p[1] -e/2, p[2] 0, p[3] e/2, p[4] e */
    static const double t5[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
    static const int use3[3] = {0, 2, 4}, use1[1] = {2};
    const int *use = npt == 5 ? (const int[5]){0, 1, 2, 3, 4} : npt == 3 ? use3 : use1;
    double complex p1[5] = {0}, p2[5] = {0};
    const double T1 = nry * L->ny + nrz * L->nz;
    /* e^{-i kb x0} at the first node used, and its step between nodes
     * (x0 is linear along the line) */
    const double dxl = L->b[0] - L->a[0], step = (npt == 5 ? 0.25 : 0.5) * dxl;
    const double x00 = c[0] - (L->a[0] + t5[use[0]] * dxl);
    double complex E = cos(kb * x00) - I * sin(kb * x00);
    const double complex Es = npt > 1 ? cos(kb * step) + I * sin(kb * step) : 1.0;
    for (int qi = 0; qi < npt; qi++, E *= Es) {
        const int q = use[qi];
        double sx = L->a[0] + t5[q] * (L->b[0] - L->a[0]);
        double sy = L->a[1] + t5[q] * (L->b[1] - L->a[1]);
        double sz = L->a[2] + t5[q] * (L->b[2] - L->a[2]);
        double x0 = c[0] - sx, y0 = c[1] - sy, z0 = c[2] - sz;
        double r1 = sqrt(y0 * y0 + z0 * z0);
        double complex d1, d2;
        fv_dlm_kernel_e(x0, r1, kb, mach, E, &d1, &d2);
        if (total) { /* add the steady kernel back */
            double b2 = 1.0 - mach * mach, R = sqrt(x0 * x0 + b2 * r1 * r1);
            d1 += 1.0 + x0 / R;
            d2 += -2.0 - (x0 / R) * (2.0 + b2 * r1 * r1 / (R * R));
        }
        double T2 = (nry * y0 + nrz * z0) * (L->ny * y0 + L->nz * z0);
        p1[q] = d1 * T1;
        p2[q] = d2 * T2;
    }
    const int coplanar = fabs(zb) <= COPLANAR * e;
    const double F = coplanar ? 2.0 * e / (r2 - e2) : atan2(2.0 * e * fabs(zb), r2 - e2) / fabs(zb);
    const double Qp = (e - yb) * (e - yb) + zb * zb, Qm = (e + yb) * (e + yb) + zb * zb;
    const int nmom = npt; /* moments needed: eta^0 .. eta^(npt-1) */
    double In[5] = {F, 0.0, 0.0, 0.0, 0.0};
    if (nmom > 1) {
        In[1] = 0.5 * log(Qp / Qm) + yb * F;
        In[2] = 2.0 * e + 2.0 * yb * In[1] - r2 * In[0];
        In[3] = 2.0 * yb * In[2] - r2 * In[1];
        In[4] = 2.0 * e * e2 / 3.0 + 2.0 * yb * In[3] - r2 * In[2];
    }

    /* fit coefficients by power: cf[0] = C, cf[1] = B, cf[2] = A, cf[3] = D, cf[4] = E */
    double complex sum = 0.0;
    for (int f = 0; f < (coplanar ? 1 : 2); f++) {
        const double complex *p = f ? p2 : p1;
        double complex cf[5] = {p[2], 0.0, 0.0, 0.0, 0.0};
        if (npt == 3) { /* through eta = -e, 0, e */
            cf[1] = (p[4] - p[0]) / (2.0 * e);
            cf[2] = (p[0] - 2.0 * p[2] + p[4]) / (2.0 * e2);
        } else if (npt == 5) {
            cf[1] = (p[0] - 8.0 * p[1] + 8.0 * p[3] - p[4]) / (6.0 * e);
            cf[2] = (-p[0] + 16.0 * p[1] - 30.0 * p[2] + 16.0 * p[3] - p[4]) / (6.0 * e2);
            cf[3] = 2.0 * (-p[0] + 2.0 * p[1] - 2.0 * p[3] + p[4]) / (3.0 * e2 * e);
            cf[4] = 2.0 * (p[0] - 4.0 * p[1] + 6.0 * p[2] - 4.0 * p[3] + p[4]) / (3.0 * e2 * e2);
        }
        double Mn[5];
        if (!f) {
            for (int n = 0; n < nmom; n++)
                Mn[n] = In[n];
        } else {
            Mn[0] = ((e - yb) / Qp + (e + yb) / Qm + F) / (2.0 * zb * zb);
            Mn[1] = 0.5 * (1.0 / Qm - 1.0 / Qp) + yb * Mn[0];
            for (int n = 2; n < nmom; n++)
                Mn[n] = In[n - 2] + 2.0 * yb * Mn[n - 1] - r2 * Mn[n - 2];
        }
        for (int n = 0; n < nmom; n++)
            sum += cf[n] * Mn[n];
    }
    return INV8PI * sum;
}
