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
static const double laschka_c[LASCHKA_N] = {
    1 * LASCHKA_C, 2 * LASCHKA_C, 3 * LASCHKA_C, 4 * LASCHKA_C, 5 * LASCHKA_C, 6 * LASCHKA_C,
    7 * LASCHKA_C, 8 * LASCHKA_C, 9 * LASCHKA_C, 10 * LASCHKA_C, 11 * LASCHKA_C};
static const double laschka_a[LASCHKA_N] = {
    0.24186198, -2.7918027, 24.991079, -111.59196, 271.43549, -305.75288,
    -41.183630, 545.98537, -644.78155, 328.72755, -64.279511};

/* I1 and 3 I2 at u1 with e1 = e^{-i k1 u1} given (the caller needs it too).
 * Written in real arithmetic: the n-terms share 1/(n c + i k1), and for
 * u1 < 0 the sums at 0 and at -u1 are taken in the same loop. */
static void i1_i2(double u1, double s, double k1, double c1, double s1, double complex *i1,
                  double complex *i2x3)
{
    const double a = fabs(u1);
    const double F = 1.0 / (s * (s + a)); /* 1 - a/s without cancellation */
    const double q = exp(-LASCHKA_C * a);
    /* 1 / (n c + i k1) for all n first: independent divisions, which the
     * compiler vectorises; the sums below are then divisions-free */
    double zr[LASCHKA_N], zi[LASCHKA_N], qn[LASCHKA_N];
    const double k1s = k1 * k1;
    for (int n = 0; n < LASCHKA_N; n++) {
        const double cn = laschka_c[n], d = 1.0 / (cn * cn + k1s);
        zr[n] = cn * d;
        zi[n] = -k1 * d;
    }
    qn[0] = q;
    for (int n = 1; n < LASCHKA_N; n++)
        qn[n] = qn[n - 1] * q;
    double s0r = 0.0, s0i = 0.0, s1r = 0.0, s1i = 0.0; /* sums at a */
    double z0i = 0.0, z1r = 0.0;                       /* sums at 0 */
    for (int n = 0; n < LASCHKA_N; n++) {
        const double an = laschka_a[n];
        const double wr = an * qn[n] * zr[n], wi = an * qn[n] * zi[n];
        s0r += wr;
        s0i += wi;
        /* w (a + 1/z) */
        const double tr = a + zr[n], ti = zi[n];
        s1r += wr * tr - wi * ti;
        s1i += wr * ti + wi * tr;
        z0i += an * zi[n];
        z1r += an * (zr[n] * zr[n] - zi[n] * zi[n]);
    }
    /* at u = a: e_a = e^{-i k1 a} = (ca, -sa) */
    const double ca = c1, sa = u1 >= 0.0 ? s1 : -s1;
    /* I1(a) = e_a (F - i k1 S0) */
    double br = F + k1 * s0i, bi = -k1 * s0r;
    double i1r = ca * br + sa * bi, i1i = ca * bi - sa * br;
    /* 3 I2(a) = e_a [(2 + i k1 a) F - a/s^3 - i k1 S0 + k1^2 S1] */
    double gr = 2.0 * F - a / (s * s * s) + k1 * s0i + k1 * k1 * s1r;
    double gi = k1 * a * F - k1 * s0r + k1 * k1 * s1i;
    double i2r = ca * gr + sa * gi, i2i = ca * gi - sa * gr;
    if (u1 < 0.0) {
        /* I(u1) = 2 Re I(0) - Re I(a) + i Im I(a); at 0: F = 1, e = 1 */
        double r1 = 1.0 + k1 * z0i;
        double r2 = 2.0 + k1 * z0i + k1 * k1 * z1r;
        i1r = 2.0 * r1 - i1r;
        i2r = 2.0 * r2 - i2r;
    }
    *i1 = i1r + I * i1i;
    *i2x3 = i2r + I * i2i;
}

void fv_dlm_i1_i2(double u1, double k1, double complex *i1, double complex *i2x3)
{
    i1_i2(u1, sqrt(1.0 + u1 * u1), k1, cos(k1 * u1), sin(k1 * u1), i1, i2x3);
}

void fv_dlm_kernel(double x0, double r1, double kb, double mach, double complex *d1,
                   double complex *d2)
{
    fv_dlm_kernel_e(x0, r1, kb, mach, cos(kb * x0) - I * sin(kb * x0), d1, d2);
}

void fv_dlm_kernel_e(double x0, double r1, double kb, double mach, double complex E,
                     double complex *d1, double complex *d2)
{
    const double beta2 = 1.0 - mach * mach;
    const double R = sqrt(x0 * x0 + beta2 * r1 * r1);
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
    const double c1 = cos(k1 * u1), s1 = sin(k1 * u1);
    const double s2 = 1.0 + u1 * u1, s = sqrt(s2);
    i1_i2(u1, s, k1, c1, s1, &i1, &i2x3);
    const double complex e1 = c1 - I * s1;
    const double mr = mach * r1 / R;
    double complex K1 = i1 + mr * e1 / s;
    double complex K2 = -i2x3 - I * k1 * mr * mr * e1 / s
                        - mr * (s2 * beta2 * r1 * r1 / (R * R) + 2.0 + mr * u1) * e1 / (s2 * s);
    *d1 = K1 * E - k10;
    *d2 = K2 * E - k20;
}
