/* Theodorsen's lift deficiency function from the Bessel functions of libm
 * (POSIX j0, j1, y0, y1): C(k) = H1(k) / (H1(k) + i H0(k)) with the Hankel
 * functions of the second kind H_n = J_n - i Y_n. */
#define _XOPEN_SOURCE 700
#include "flexvlm/flutter.h"

#include <math.h>

void fv_theodorsen(double k, double *re, double *im)
{
    /* Below this J/Y lose meaning in double precision; C -> 1 as k -> 0
     * (the error there is O(k ln k), below 1e-10). */
    if (!(k > 1e-12)) {
        *re = 1.0;
        *im = 0.0;
        return;
    }
    double J0 = j0(k), J1 = j1(k), Y0 = y0(k), Y1 = y1(k);
    /* H1 = J1 - i Y1; H1 + i H0 = (J1 + Y0) + i (J0 - Y1). */
    double ar = J1, ai = -Y1;
    double br = J1 + Y0, bi = J0 - Y1;
    double d = br * br + bi * bi;
    *re = (ar * br + ai * bi) / d;
    *im = (ai * br - ar * bi) / d;
}
