/* The doublet-lattice kernel against independent quadrature:
 * - I1 and 3 I2 (Laschka's exponential approximation) against the
 *   integrals by quadrature: the approximation's known error level;
 * - the incremental kernel vanishes at k = 0 for any Mach number (K1, K2
 *   reduce to the steady K10, K20 exactly);
 * - the steady nonplanar kernel (K10 T1 / r^2 + K20 T2 / r^4) integrated
 *   along a skewed doublet line equals the normalwash of our Biot-Savart
 *   horseshoe on that line (the signs and the T2 convention of the
 *   nonplanar terms);
 * - the quartic line integral against quadrature of the same kernel at
 *   nonplanar points. */
#include "fvtest.h"
#include "dlm_internal.h"
#include "biot_savart.h"

#include <math.h>

static void quad_i(double u1, double k1, double complex *i1, double complex *i2)
{
    /* u = sinh t, trapezoid on t in [asinh u1, asinh 1e5] */
    double t0 = asinh(u1), t1 = asinh(1e5);
    int n = 40000;
    double h = (t1 - t0) / n;
    *i1 = *i2 = 0.0;
    for (int i = 0; i <= n; i++) {
        double t = t0 + i * h, u = sinh(t), c = cosh(t), w = (i == 0 || i == n) ? 0.5 : 1.0;
        double complex e = cos(k1 * u) - I * sin(k1 * u);
        *i1 += w * h * e / (c * c);
        *i2 += w * h * 3.0 * e / (c * c * c * c);
    }
}

int main(void)
{
    const double us[] = {-5.0, -1.0, -0.2, 0.0, 0.3, 1.0, 4.0}, ks[] = {0.1, 1.0, 5.0};
    double e1 = 0.0, e2 = 0.0;
    for (int a = 0; a < 7; a++)
        for (int b = 0; b < 3; b++) {
            double complex i1, i2, q1, q2;
            fv_dlm_i1_i2(us[a], ks[b], &i1, &i2);
            quad_i(us[a], ks[b], &q1, &q2);
            e1 = fmax(e1, cabs(i1 - q1));
            e2 = fmax(e2, cabs(i2 - q2));
        }
    printf("Laschka vs quadrature: max |I1 err| %.2e, max |3 I2 err| %.2e\n", e1, e2);
    FVT_CHECK(e1 < 2.5e-3);
    FVT_CHECK(e2 < 1.2e-2);

    const double pts[][2] = {{1.0, 0.5}, {-1.0, 0.3}, {0.2, 2.0}, {3.0, 0.1}};
    double es = 0.0;
    for (int m = 0; m < 3; m++)
        for (int p = 0; p < 4; p++) {
            double complex d1, d2;
            fv_dlm_kernel(pts[p][0], pts[p][1], 0.0, 0.3 * m, &d1, &d2);
            es = fmax(es, fmax(cabs(d1), cabs(d2)));
        }
    printf("incremental kernel at k = 0: max |d1|, |d2| = %.2e\n", es);
    FVT_CHECK(es < 1e-14);

    /* a skewed, swept doublet line and receiving points around it */
    fv_dlm_line L = {{0.0, -0.5, 0.0}, {0.2, 0.5, 0.3}, 0.0, 0.0, 0.0};
    double len = sqrt(1.0 + 0.09);
    L.e = 0.5 * len;
    L.ny = -0.3 / len;
    L.nz = 1.0 / len;
    const double cs[][3] = {{0.5, 0.1, 0.4}, {1.0, 1.5, -0.2}, {-0.7, 0.2, 0.5}, {2.0, 0.0, 0.05}};
    const double nry = -0.5, nrz = sqrt(0.75);
    double eh = 0.0, eq = 0.0;
    for (int q = 0; q < 4; q++) {
        const double *c = cs[q];
        const int n = 20000;
        for (int mm = 0; mm < 2; mm++) {
            double mach = 0.5 * mm, b2 = 1.0 - mach * mach, kb = 2.0;
            double steady = 0.0;
            double complex incr = 0.0;
            for (int i = 0; i < n; i++) {
                double t = (i + 0.5) / n;
                double x0 = c[0] - (L.a[0] + t * (L.b[0] - L.a[0]));
                double y0 = c[1] - (L.a[1] + t * (L.b[1] - L.a[1]));
                double z0 = c[2] - (L.a[2] + t * (L.b[2] - L.a[2]));
                double r2 = y0 * y0 + z0 * z0, R = sqrt(x0 * x0 + b2 * r2);
                double T1 = nry * L.ny + nrz * L.nz, T2 = (nry * y0 + nrz * z0) * (L.ny * y0 + L.nz * z0);
                double k10 = 1.0 + x0 / R, k20 = -2.0 - (x0 / R) * (2.0 + b2 * r2 / (R * R));
                steady += (k10 * T1 / r2 + k20 * T2 / (r2 * r2)) * (2.0 * L.e / n);
                double complex d1, d2;
                fv_dlm_kernel(x0, sqrt(r2), kb, mach, &d1, &d2);
                incr += (d1 * T1 / r2 + d2 * T2 / (r2 * r2)) * (2.0 * L.e / n);
            }
            steady /= 8.0 * 3.14159265358979323846;
            incr /= 8.0 * 3.14159265358979323846;
            if (mm == 0) {
                double v[3] = {0.0, 0.0, 0.0};
                fv_bs_horseshoe(c, L.a, L.b, 0, 0.0, 1e-20, v);
                double hs = 0.5 * (v[1] * nry + v[2] * nrz); /* Gamma = U dx dCp / 2 */
                eh = fmax(eh, fabs(steady - hs) / fabs(hs));
            }
            double complex ql = fv_dlm_line_integral(&L, c, nry, nrz, kb, mach, 0);
            eq = fmax(eq, cabs(ql - incr) / fmax(cabs(incr), 0.01));
        }
    }
    printf("steady nonplanar kernel vs horseshoe: max rel %.2e; quartic vs quadrature (incremental): max rel %.2e\n",
           eh, eq);
    FVT_CHECK(eh < 1e-6);
    FVT_CHECK(eq < 0.03);
    return fvt_finish("dlm_kernel");
}
