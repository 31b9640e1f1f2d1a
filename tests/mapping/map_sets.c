/* Point sets and checks shared by the mapping tests (map_sets.h). */
#include "map_sets.h"

#include <math.h>

double ms_rand(unsigned *seed)
{
    *seed = *seed * 1103515245u + 12345u;
    return ((*seed >> 8) & 0xffffff) / 16777216.0;
}

void ms_plate(int nx, int ny, double a, double b, double dih, double z0, double *x)
{
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            double *p = &x[3 * (i + nx * j)];
            double u = a * i / (nx - 1), v = b * j / (ny - 1);
            p[0] = u;
            p[1] = v * cos(dih);
            p[2] = z0 + v * sin(dih);
        }
}

int ms_box(int nx, int ny, int nz, double a, double b, double t, double *x)
{
    int n = 0;
    for (int s = 0; s < 2; s++)
        for (int j = 0; j < ny; j++)
            for (int i = 0; i < nx; i++, n++)
                if (x) {
                    x[3 * n] = a * i / (nx - 1);
                    x[3 * n + 1] = b * j / (ny - 1);
                    x[3 * n + 2] = s ? -0.5 * t : 0.5 * t;
                }
    for (int s = 0; s < 2; s++)
        for (int k = 1; k < nz - 1; k++)
            for (int i = 0; i < nx; i++, n++)
                if (x) {
                    x[3 * n] = a * i / (nx - 1);
                    x[3 * n + 1] = s ? 0.8 * b : 0.2 * b;
                    x[3 * n + 2] = -0.5 * t + t * k / (nz - 1);
                }
    return n;
}

void ms_rigid(int n, const double *x, const double t[3], const double th[3], const double x0[3], int stride,
              double *u)
{
    for (int i = 0; i < n; i++) {
        double r[3] = {x[3 * i] - x0[0], x[3 * i + 1] - x0[1], x[3 * i + 2] - x0[2]};
        double *v = &u[stride * i];
        v[0] = t[0] + th[1] * r[2] - th[2] * r[1];
        v[1] = t[1] + th[2] * r[0] - th[0] * r[2];
        v[2] = t[2] + th[0] * r[1] - th[1] * r[0];
        if (stride == 6)
            for (int k = 0; k < 3; k++)
                v[3 + k] = th[k];
    }
}

double ms_maxdiff(int n, const double *a, const double *b)
{
    double w = 0;
    for (int i = 0; i < n; i++)
        w = fmax(w, fabs(a[i] - b[i]));
    return w;
}

void ms_resultant(int n, const double *x, const double *f, int stride, const double P[3], double F[3], double M[3])
{
    for (int k = 0; k < 3; k++)
        F[k] = M[k] = 0;
    for (int i = 0; i < n; i++) {
        const double *g = &f[stride * i];
        double r[3] = {x[3 * i] - P[0], x[3 * i + 1] - P[1], x[3 * i + 2] - P[2]};
        for (int k = 0; k < 3; k++)
            F[k] += g[k];
        M[0] += r[1] * g[2] - r[2] * g[1];
        M[1] += r[2] * g[0] - r[0] * g[2];
        M[2] += r[0] * g[1] - r[1] * g[0];
        if (stride == 6)
            for (int k = 0; k < 3; k++)
                M[k] += g[3 + k];
    }
}
