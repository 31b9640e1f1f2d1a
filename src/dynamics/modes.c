/* fv_modes: ownership helpers and the modal assurance criterion used to
 * track modes that reorder and couple between load states and speeds. */
#include "flexvlm/dynamics.h"

#include <stdlib.h>
#include <string.h>

int fv_modes_alloc(fv_modes *m, int n_modes, int n_nodes, fv_error *err)
{
    if (!m || n_modes < 1 || n_nodes < 1)
        return fv_fail(err, FV_ERR_INVALID, "modes: need n_modes >= 1 and n_nodes >= 1 (got %d, %d)",
                       n_modes, n_nodes);
    memset(m, 0, sizeof *m);
    m->omega = calloc((size_t)n_modes, sizeof *m->omega);
    m->gen_mass = calloc((size_t)n_modes, sizeof *m->gen_mass);
    m->shape = calloc((size_t)n_modes * 3 * (size_t)n_nodes, sizeof *m->shape);
    if (!m->omega || !m->gen_mass || !m->shape) {
        fv_modes_free(m);
        return fv_fail(err, FV_ERR_NOMEM, "modes: %d modes on %d nodes", n_modes, n_nodes);
    }
    m->n_modes = n_modes;
    m->n_nodes = n_nodes;
    return FV_OK;
}

void fv_modes_free(fv_modes *m)
{
    if (!m)
        return;
    free(m->omega);
    free(m->gen_mass);
    free(m->shape);
    memset(m, 0, sizeof *m);
}

int fv_modes_copy(fv_modes *dst, const fv_modes *src, fv_error *err)
{
    if (!dst || !src)
        return fv_fail(err, FV_ERR_INVALID, "fv_modes_copy: NULL argument");
    int rc = fv_modes_alloc(dst, src->n_modes, src->n_nodes, err);
    if (rc)
        return rc;
    memcpy(dst->omega, src->omega, (size_t)src->n_modes * sizeof *dst->omega);
    memcpy(dst->gen_mass, src->gen_mass, (size_t)src->n_modes * sizeof *dst->gen_mass);
    memcpy(dst->shape, src->shape, (size_t)src->n_modes * 3 * (size_t)src->n_nodes * sizeof *dst->shape);
    return FV_OK;
}

static double dot(const double *a, const double *b, size_t n)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++)
        s += a[i] * b[i];
    return s;
}

int fv_modes_mac(const fv_modes *a, const fv_modes *b, double *mac, fv_error *err)
{
    if (!a || !b || !mac)
        return fv_fail(err, FV_ERR_INVALID, "fv_modes_mac: NULL argument");
    if (a->n_nodes != b->n_nodes)
        return fv_fail(err, FV_ERR_INVALID, "fv_modes_mac: shapes on %d and %d nodes", a->n_nodes, b->n_nodes);
    size_t len = 3 * (size_t)a->n_nodes;
    for (int j = 0; j < b->n_modes; j++) {
        const double *bj = b->shape + len * (size_t)j;
        double bb = dot(bj, bj, len);
        for (int i = 0; i < a->n_modes; i++) {
            const double *ai = a->shape + len * (size_t)i;
            double aa = dot(ai, ai, len), ab = dot(ai, bj, len);
            mac[i + a->n_modes * j] = (aa > 0.0 && bb > 0.0) ? ab * ab / (aa * bb) : 0.0;
        }
    }
    return FV_OK;
}
