/* Elastica by shooting (see elastica.h). With s the arc length / L and theta
 * the slope, the moment balance of the tip load gives theta'' = -alpha cos
 * theta, theta(0) = 0 (clamped), theta'(1) = 0 (free tip); the root
 * curvature k0 = theta'(0) lies in (0, alpha] and is found by bisection.
 * 4000 RK4 steps give ~1e-13 on the tip values. */
#include "elastica.h"

#include <math.h>

static void rhs(double alpha, const double y[4], double d[4])
{
    d[0] = y[1];
    d[1] = -alpha * cos(y[0]);
    d[2] = cos(y[0]);
    d[3] = sin(y[0]);
}

static void shoot(double alpha, double k0, double out[4])
{
    const int n = 4000;
    double h = 1.0 / n, y[4] = {0.0, k0, 0.0, 0.0}, k1[4], k2[4], k3[4], k4[4], t[4];
    for (int s = 0; s < n; s++) {
        rhs(alpha, y, k1);
        for (int i = 0; i < 4; i++) t[i] = y[i] + 0.5 * h * k1[i];
        rhs(alpha, t, k2);
        for (int i = 0; i < 4; i++) t[i] = y[i] + 0.5 * h * k2[i];
        rhs(alpha, t, k3);
        for (int i = 0; i < 4; i++) t[i] = y[i] + h * k3[i];
        rhs(alpha, t, k4);
        for (int i = 0; i < 4; i++) y[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    for (int i = 0; i < 4; i++) out[i] = y[i];
}

void elastica_tip(double alpha, double *v, double *h, double *theta)
{
    double lo = 0.0, hi = alpha, y[4];
    for (int it = 0; it < 200 && hi - lo > 1e-15 * alpha; it++) {
        double mid = 0.5 * (lo + hi);
        shoot(alpha, mid, y);
        if (y[1] < 0.0)
            lo = mid;
        else
            hi = mid;
    }
    shoot(alpha, 0.5 * (lo + hi), y);
    *v = y[3];
    *h = 1.0 - y[2];
    *theta = y[0];
}
