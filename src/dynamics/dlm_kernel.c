/* The incremental oscillatory kernel of the doublet-lattice method
 * (Rodden, Taylor & McIntosh 1998, with the notation of Albano & Rodden):
 *   K1 = I1 + M r1 e^{-i k1 u1} / (R sqrt(1 + u1^2))
 *   K2 = -3 I2 - i k1 M^2 r1^2 e^{-i k1 u1} / (R^2 sqrt(1 + u1^2))
 *        - (M r1 / R) [(1 + u1^2) beta^2 r1^2 / R^2 + 2 + M r1 u1 / R]
 *          e^{-i k1 u1} / (1 + u1^2)^{3/2}
 * with R = sqrt(x0^2 + beta^2 r1^2), k1 = omega r1 / U,
 * u1 = (M R - x0) / (beta^2 r1), I1 = int_u1^inf e^{-i k1 u} (1+u^2)^{-3/2} du,
 * 3 I2 = int_u1^inf 3 e^{-i k1 u} (1+u^2)^{-5/2} du, and their steady values
 * K10 = 1 + x0/R, K20 = -2 - (x0/R)(2 + beta^2 r1^2 / R^2), which are what
 * the vortex-lattice horseshoes already carry and are subtracted here.
 *
 * I1 and I2 by parts in terms of F(u) = 1 - u/sqrt(1+u^2):
 *   I1 = e^{-i k1 u1} F(u1) - i k1 I0,
 *   3 I2 = e^{-i k1 u1} [(2 + i k1 u1) F(u1) - u1 (1+u1^2)^{-3/2}] - i k1 I0 + k1^2 J0,
 * I0 = int_u1^inf F e^{-i k1 u} du, J0 = int_u1^inf u F e^{-i k1 u} du, with
 * F ~ sum a_n e^{-n c u} (Laschka 1963, 11 terms, c = 0.372) so that I0 and
 * J0 are closed forms. For u1 < 0 the even integrands give
 * I(u1) = 2 Re I(0) - Re I(-u1) + i Im I(-u1). */
#include "dlm_internal.h"

#include <math.h>

#define LASCHKA_N 11
#define LASCHKA_C 0.372
static const double laschka_a[LASCHKA_N] = {
    0.24186198, -2.7918027, 24.991079, -111.59196, 271.43549, -305.75288,
    -41.183630, 545.98537, -644.78155, 328.72755, -64.279511};

/* I1 and 3 I2 for u >= 0. */
static void i_pos(double u, double k1, double complex *i1, double complex *i2x3)
{
    double s = sqrt(1.0 + u * u);
    double F = 1.0 / (s * (s + u)); /* 1 - u/s without cancellation */
    double q = exp(-LASCHKA_C * u), qn = 1.0;
    double complex S0 = 0.0, S1 = 0.0;
    for (int n = 0; n < LASCHKA_N; n++) {
        qn *= q;
        double complex z = (n + 1) * LASCHKA_C + I * k1;
        double complex w = laschka_a[n] * qn / z;
        S0 += w;
        S1 += w * (u + 1.0 / z);
    }
    double complex e1 = cos(k1 * u) - I * sin(k1 * u);
    *i1 = e1 * F - I * k1 * e1 * S0;
    *i2x3 = e1 * ((2.0 + I * k1 * u) * F - u / (s * s * s)) + e1 * (-I * k1 * S0 + k1 * k1 * S1);
}

void fv_dlm_i1_i2(double u1, double k1, double complex *i1, double complex *i2x3)
{
    if (u1 >= 0.0) {
        i_pos(u1, k1, i1, i2x3);
        return;
    }
    double complex a1, a2, b1, b2;
    i_pos(0.0, k1, &a1, &a2);
    i_pos(-u1, k1, &b1, &b2);
    *i1 = 2.0 * creal(a1) - creal(b1) + I * cimag(b1);
    *i2x3 = 2.0 * creal(a2) - creal(b2) + I * cimag(b2);
}

void fv_dlm_kernel(double x0, double r1, double kb, double mach, double complex *d1,
                   double complex *d2)
{
    const double beta2 = 1.0 - mach * mach;
    const double R = sqrt(x0 * x0 + beta2 * r1 * r1);
    const double complex E = cos(kb * x0) - I * sin(kb * x0);
    /* On the line through the sending point along x (r1 -> 0): u1 -> -inf
     * downstream, where I1 -> 2, 3 I2 -> 4 and the M terms vanish; nothing
     * upstream. The kernel is continuous there, this avoids 0/0. */
    if (!(r1 > 1e-12 * R)) {
        double complex f = x0 > 0.0 ? E - 1.0 : 0.0;
        *d1 = 2.0 * f;
        *d2 = -4.0 * f;
        return;
    }
    const double k10 = 1.0 + x0 / R;
    const double k20 = -2.0 - (x0 / R) * (2.0 + beta2 * r1 * r1 / (R * R));
    const double k1 = kb * r1;
    const double u1 = (mach * R - x0) / (beta2 * r1);
    double complex i1, i2x3;
    fv_dlm_i1_i2(u1, k1, &i1, &i2x3);
    const double s2 = 1.0 + u1 * u1, s = sqrt(s2);
    const double complex e1 = cos(k1 * u1) - I * sin(k1 * u1);
    const double mr = mach * r1 / R;
    double complex K1 = i1 + mr * e1 / s;
    double complex K2 = -i2x3 - I * k1 * mr * mr * e1 / s
                        - mr * (s2 * beta2 * r1 * r1 / (R * R) + 2.0 + mr * u1) * e1 / (s2 * s);
    *d1 = K1 * E - k10;
    *d2 = K2 * E - k20;
}
