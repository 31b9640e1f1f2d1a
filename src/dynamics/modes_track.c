/* Mode tracking between two states (load levels, speeds of a matched sweep):
 * modes reorder and couple, so they are matched by the modal assurance
 * criterion, not by index. The assignment takes the pair with the largest
 * MAC first, then the largest among the rest, and so on (the usual practice;
 * it is the optimal assignment whenever each mode has one clear partner,
 * and the MAC values it returns show when it has not). */
#include "flexvlm/dynamics.h"

#include <stdlib.h>
#include <string.h>

int fv_modes_track(const fv_modes *ref, const fv_modes *cur, int *perm, double *mac_matched, fv_error *err)
{
    if (!ref || !cur || !perm)
        return fv_fail(err, FV_ERR_INVALID, "fv_modes_track: NULL argument");
    if (cur->n_modes < ref->n_modes)
        return fv_fail(err, FV_ERR_INVALID, "fv_modes_track: %d modes cannot match %d reference modes", cur->n_modes,
                       ref->n_modes);
    int na = ref->n_modes, nb = cur->n_modes;
    double *mac = malloc(sizeof(double) * (size_t)na * (size_t)nb);
    char *used_a = calloc((size_t)na, 1), *used_b = calloc((size_t)nb, 1);
    int rc = !mac || !used_a || !used_b ? fv_fail(err, FV_ERR_NOMEM, "fv_modes_track") : FV_OK;
    if (!rc)
        rc = fv_modes_mac(ref, cur, mac, err);
    for (int step = 0; !rc && step < na; step++) {
        int bi = -1, bj = -1;
        double best = -1.0;
        for (int j = 0; j < nb; j++) {
            if (used_b[j])
                continue;
            for (int i = 0; i < na; i++)
                if (!used_a[i] && mac[i + (size_t)na * j] > best) {
                    best = mac[i + (size_t)na * j];
                    bi = i;
                    bj = j;
                }
        }
        used_a[bi] = used_b[bj] = 1;
        perm[bi] = bj;
        if (mac_matched)
            mac_matched[bi] = best;
    }
    free(mac);
    free(used_a);
    free(used_b);
    return rc;
}

int fv_modes_select(const fv_modes *ref, const fv_modes *cur, const int *perm, fv_modes *out, fv_error *err)
{
    if (!cur || !perm || !out)
        return fv_fail(err, FV_ERR_INVALID, "fv_modes_select: NULL argument");
    int n = ref ? ref->n_modes : cur->n_modes;
    if (ref && ref->n_nodes != cur->n_nodes)
        return fv_fail(err, FV_ERR_INVALID, "fv_modes_select: shapes on %d and %d nodes", ref->n_nodes, cur->n_nodes);
    for (int i = 0; i < n; i++)
        if (perm[i] < 0 || perm[i] >= cur->n_modes)
            return fv_fail(err, FV_ERR_INVALID, "fv_modes_select: perm[%d] = %d is not a mode of %d", i, perm[i],
                           cur->n_modes);
    int rc = fv_modes_alloc(out, n, cur->n_nodes, err);
    if (rc)
        return rc;
    size_t len = 3 * (size_t)cur->n_nodes;
    for (int i = 0; i < n; i++) {
        const double *src = cur->shape + len * (size_t)perm[i];
        double sg = 1.0;
        if (ref) {
            const double *r = ref->shape + len * (size_t)i;
            double d = 0.0;
            for (size_t k = 0; k < len; k++)
                d += r[k] * src[k];
            sg = d < 0.0 ? -1.0 : 1.0;
        }
        out->omega[i] = cur->omega[perm[i]];
        out->gen_mass[i] = cur->gen_mass[perm[i]];
        for (size_t k = 0; k < len; k++)
            out->shape[len * (size_t)i + k] = sg * src[k];
    }
    return FV_OK;
}
