/* fv_accelerator: validates the configuration and routes calls to the method
 * chosen in the case (accel_constant.c, accel_aitken.c, accel_iqn_ils.c). */
#include "accel_impl.h"

#include <math.h>
#include <stdlib.h>

double fv_accel_dot(int n, const double *a, const double *b)
{
    double s = 0.0;
    for (int i = 0; i < n; i++)
        s += a[i] * b[i];
    return s;
}

const char *fv_accel_name(fv_accel kind)
{
    switch (kind) {
    case FV_ACCEL_CONSTANT: return "constant";
    case FV_ACCEL_AITKEN: return "aitken";
    case FV_ACCEL_IQN_ILS: return "iqn-ils";
    default: return "unknown";
    }
}

int fv_accel_create(const fv_coupling *cfg, int n, fv_accelerator **out, fv_error *err)
{
    if (!cfg || !out)
        return fv_fail(err, FV_ERR_INVALID, "fv_accel_create: NULL argument");
    *out = NULL;
    if (n < 1)
        return fv_fail(err, FV_ERR_INVALID, "fv_accel_create: vector size %d must be >= 1", n);
    if (!(cfg->relaxation > 0.0) || !isfinite(cfg->relaxation))
        return fv_fail(err, FV_ERR_INVALID, "coupling.relaxation: %g must be > 0", cfg->relaxation);
    if (cfg->iqn_reuse < 0)
        return fv_fail(err, FV_ERR_INVALID, "coupling.iqn_reuse: %d must be >= 0", cfg->iqn_reuse);
    fv_accelerator *a = calloc(1, sizeof *a);
    if (!a)
        return fv_fail(err, FV_ERR_NOMEM, "fv_accel_create: accelerator");
    a->n = n;
    a->relaxation = cfg->relaxation;
    a->omega = cfg->relaxation;
    a->iqn_reuse = cfg->iqn_reuse;
    int rc;
    switch (cfg->acceleration) {
    case FV_ACCEL_CONSTANT: rc = fv_accel_constant_init(a, err); break;
    case FV_ACCEL_AITKEN: rc = fv_accel_aitken_init(a, err); break;
    case FV_ACCEL_IQN_ILS: rc = fv_accel_iqn_ils_init(a, err); break;
    default:
        rc = fv_fail(err, FV_ERR_INVALID, "coupling.acceleration: unknown method %d",
                     (int)cfg->acceleration);
    }
    if (rc != FV_OK) {
        free(a);
        return rc;
    }
    *out = a;
    return FV_OK;
}

void fv_accel_destroy(fv_accelerator *a)
{
    if (!a)
        return;
    if (a->ops && a->ops->destroy)
        a->ops->destroy(a);
    free(a);
}

void fv_accel_new_increment(fv_accelerator *a)
{
    if (a && a->ops->new_increment)
        a->ops->new_increment(a);
}

int fv_accel_update(fv_accelerator *a, const double *x, const double *sx,
                    double *x_next, fv_error *err)
{
    if (!a || !x || !sx || !x_next)
        return fv_fail(err, FV_ERR_INVALID, "fv_accel_update: NULL argument");
    return a->ops->update(a, x, sx, x_next, err);
}

double fv_accel_omega(const fv_accelerator *a)
{
    return a ? a->omega : 0.0;
}
