/* Fixed point with constant under-relaxation: x+ = x + w (S(x) - x). The
 * error of a linear map with contraction k shrinks by |1 - w (1 - k)| per
 * step, which the tests check. Stateless. */
#include "accel_impl.h"

static int constant_update(fv_accelerator *a, const double *x, const double *sx,
                           double *x_next, fv_error *err)
{
    (void)err;
    double w = a->relaxation;
    for (int i = 0; i < a->n; i++)
        x_next[i] = x[i] + w * (sx[i] - x[i]);
    a->omega = w;
    return FV_OK;
}

static const fv_accel_ops constant_ops = { NULL, constant_update, NULL };

int fv_accel_constant_init(fv_accelerator *a, fv_error *err)
{
    (void)err;
    a->ops = &constant_ops;
    return FV_OK;
}
