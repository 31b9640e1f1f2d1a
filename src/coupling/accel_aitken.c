/* Aitken dynamic relaxation in the vector form of Irons and Tuck (1969) as
 * used by Kuettler and Wall (2008):
 *     w_k = -w_{k-1} r_{k-1}.(r_k - r_{k-1}) / |r_k - r_{k-1}|^2,
 *     x+ = x + w_k r_k,   r = S(x) - x.
 * Each increment starts again from the configured relaxation factor, because
 * the previous increment's last factor belongs to another load level. On a
 * scalar linear map the second factor is exactly 1 / (1 - k). */
#include "accel_impl.h"

#include <math.h>
#include <stdlib.h>

typedef struct {
    double *r_prev;
    int has_prev;
} aitken_state;

static void aitken_new_increment(fv_accelerator *a)
{
    aitken_state *s = a->state;
    s->has_prev = 0;
    a->omega = a->relaxation;
}

static int aitken_update(fv_accelerator *a, const double *x, const double *sx,
                         double *x_next, fv_error *err)
{
    aitken_state *s = a->state;
    int n = a->n;
    double w = a->relaxation;
    if (s->has_prev) {
        double num = 0.0, den = 0.0;
        for (int i = 0; i < n; i++) {
            double r = sx[i] - x[i];
            double dr = r - s->r_prev[i];
            num += s->r_prev[i] * dr;
            den += dr * dr;
        }
        /* dr = 0 means the residual did not change: no new information,
         * keep the last factor. */
        w = den > 0.0 ? -a->omega * num / den : a->omega;
        if (!isfinite(w))
            return fv_fail(err, FV_ERR_CONVERGENCE, "aitken: non-finite relaxation factor");
    }
    for (int i = 0; i < n; i++) {
        double r = sx[i] - x[i];
        s->r_prev[i] = r;
        x_next[i] = x[i] + w * r;
    }
    s->has_prev = 1;
    a->omega = w;
    return FV_OK;
}

static void aitken_destroy(fv_accelerator *a)
{
    aitken_state *s = a->state;
    if (s) {
        free(s->r_prev);
        free(s);
    }
    a->state = NULL;
}

static const fv_accel_ops aitken_ops = { aitken_new_increment, aitken_update, aitken_destroy };

int fv_accel_aitken_init(fv_accelerator *a, fv_error *err)
{
    aitken_state *s = calloc(1, sizeof *s);
    if (s)
        s->r_prev = calloc((size_t)a->n, sizeof *s->r_prev);
    if (!s || !s->r_prev) {
        if (s)
            free(s);
        return fv_fail(err, FV_ERR_NOMEM, "aitken: residual history of %d entries", a->n);
    }
    a->state = s;
    a->ops = &aitken_ops;
    return FV_OK;
}
