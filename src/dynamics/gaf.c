/* fv_gaf: ownership of tabulated generalized aerodynamic forces Q(k). */
#include "flexvlm/dynamics.h"

#include <stdlib.h>
#include <string.h>

int fv_gaf_alloc(fv_gaf *g, int n_modes, int n_k, fv_error *err)
{
    if (!g || n_modes < 1 || n_k < 1)
        return fv_fail(err, FV_ERR_INVALID, "gaf: need n_modes >= 1 and n_k >= 1 (got %d, %d)", n_modes, n_k);
    memset(g, 0, sizeof *g);
    g->k = calloc((size_t)n_k, sizeof *g->k);
    g->Q = calloc(2 * (size_t)n_k * (size_t)n_modes * (size_t)n_modes, sizeof *g->Q);
    if (!g->k || !g->Q) {
        fv_gaf_free(g);
        return fv_fail(err, FV_ERR_NOMEM, "gaf: %d modes x %d reduced frequencies", n_modes, n_k);
    }
    g->n_modes = n_modes;
    g->n_k = n_k;
    return FV_OK;
}

void fv_gaf_free(fv_gaf *g)
{
    if (!g)
        return;
    free(g->k);
    free(g->Q);
    memset(g, 0, sizeof *g);
}
