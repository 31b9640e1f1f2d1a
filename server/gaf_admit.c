/* See gaf_admit.h. */
#include "gaf_admit.h"

#include <math.h>
#include <string.h>

static int finite_array(const double *v, uint32_t n, const char *field, fv_error *err)
{
    for (uint32_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return fv_fail(err, FV_ERR_INVALID, "%s[%u]: not finite", field, i);
    return FV_OK;
}

int fvs_admit_gaf(const flexvlm_GafRequest *req, int n_nodes, uint64_t case_handle, const fvs_gaf_limits *lim,
                  fv_flutter_aero *aero, fv_error *err)
{
    const char *a = req->aero ? req->aero : "";
    if (!strcmp(a, "strip"))
        *aero = FV_FLUTTER_AERO_STRIP;
    else if (!strcmp(a, "dlm"))
        *aero = FV_FLUTTER_AERO_DLM;
    else
        return fv_fail(err, FV_ERR_INVALID, "aero: \"%.40s\" is not a model of this server (\"strip\" or \"dlm\")", a);
    if (req->n_modes < 1)
        return fv_fail(err, FV_ERR_INVALID, "n_modes: %d, at least 1", (int)req->n_modes);
    if (req->n_modes > lim->max_modes)
        return fv_fail(err, FV_ERR_LIMIT, "n_modes: %d modes exceed the server limit max_modes = %d",
                       (int)req->n_modes, lim->max_modes);
    uint32_t nk = req->k._length;
    if (nk < 1)
        return fv_fail(err, FV_ERR_INVALID, "k: no reduced frequencies");
    if (nk > (uint32_t)lim->max_reduced_frequencies)
        return fv_fail(err, FV_ERR_LIMIT, "k: %u reduced frequencies exceed the server limit max_reduced_frequencies = %d",
                       nk, lim->max_reduced_frequencies);
    uint32_t nv = req->nodes._length;
    if (nv != 0 && nv != 3u * (uint32_t)n_nodes)
        return fv_fail(err, FV_ERR_INVALID, "nodes: %u values, case %016llx has %d nodes (%d values expected)", nv,
                       (unsigned long long)case_handle, n_nodes, 3 * n_nodes);
    uint64_t want = 3ull * (uint64_t)n_nodes * (uint64_t)req->n_modes;
    if (req->shapes._length != want)
        return fv_fail(err, FV_ERR_INVALID, "shapes: %u values, %d modes x 3 x %d nodes = %llu expected",
                       req->shapes._length, (int)req->n_modes, n_nodes, (unsigned long long)want);
    int rc = finite_array(req->nodes._buffer, nv, "nodes", err);
    if (!rc)
        rc = finite_array(req->shapes._buffer, req->shapes._length, "shapes", err);
    if (!rc)
        rc = finite_array(req->k._buffer, nk, "k", err);
    if (rc)
        return rc;
    for (uint32_t i = 0; i < nk; i++) {
        if (req->k._buffer[i] < 0)
            return fv_fail(err, FV_ERR_INVALID, "k[%u]: %g is negative (reduced frequencies are >= 0)", i,
                           req->k._buffer[i]);
        if (i && !(req->k._buffer[i] > req->k._buffer[i - 1]))
            return fv_fail(err, FV_ERR_INVALID, "k[%u]: %g, the list must be strictly ascending", i, req->k._buffer[i]);
    }
    if ((rc = fv_check_mach(req->mach, "mach", err)))
        return rc;
    if (*aero == FV_FLUTTER_AERO_STRIP && req->mach != 0)
        return fv_fail(err, FV_ERR_INVALID, "mach: %g, strip theory (Theodorsen) is incompressible: 0 only", req->mach);
    if (!isfinite(req->semichord) || !(req->semichord > 0))
        return fv_fail(err, FV_ERR_INVALID, "semichord: %g, must be finite and > 0", req->semichord);
    return FV_OK;
}

int fvs_admit_gaf_gust(const flexvlm_GafRequest *req, int nb, fv_error *err)
{
    if (!req->gust)
        return FV_OK;
    if (nb < 1)
        return fv_fail(err, FV_ERR_INVALID, "gust: the case's lattice has no strips for the section-load rows");
    /* the reply's largest sequence, the section-load rows A: 2 n_k 3 (nb + 1) (n_modes + 1) values */
    uint64_t na = 2ull * req->k._length * 3ull * ((uint64_t)nb + 1) * ((uint64_t)req->n_modes + 1);
    if (na > FVS_GAF_GUST_MAX_VALUES)
        return fv_fail(err, FV_ERR_LIMIT,
                       "gust: the section-load rows of %u k x %d stations x %d columns (%llu values) exceed the "
                       "reply limit of %llu values",
                       req->k._length, nb + 1, (int)req->n_modes + 1, (unsigned long long)na,
                       (unsigned long long)FVS_GAF_GUST_MAX_VALUES);
    return FV_OK;
}
