/* GafRequest: Q(k) of given modes from the server, and the fv_gaf_fn
 * adapter that lets a flutter analysis take its aerodynamics from the
 * service. The request is built once per call (modes and k lists are
 * small next to a flutter sweep); a retry resends it with the same seq. */
#include "client_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int check_args(int n_values, const double *xyz, const fv_modes *modes, int n_modes, fv_error *err)
{
    if (n_values < 0 || (n_values > 0 && !xyz))
        return fv_fail(err, FV_ERR_INVALID, "gaf: n_values = %d with %s xyz", n_values, xyz ? "a" : "no");
    if (!modes || modes->n_modes != n_modes)
        return fv_fail(err, FV_ERR_INVALID, "gaf: the table is not allocated for the modes' count");
    return FV_OK;
}

/* The arguments checked against the table's n_modes, one GafRequest and
 * its reply (rep: free with dds_sample_free when the call returned FV_OK);
 * a server error reply is returned as the error of `what` (gaf, gust). */
static int call_gaf(fvc_client *c, uint64_t handle, const char *aero, const double *xyz, int n_values,
                    const fv_modes *modes, int n_modes, double mach, double *k, int n_k, double b_ref, int gust,
                    const char *what, const fvc_call *cl, fvc_gaf_info *info, flexvlm_GafReply *rep, fv_error *err)
{
    int rc = check_args(n_values, xyz, modes, n_modes, err);
    if (rc)
        return rc;
    fvc_gaf_info local;
    if (!info)
        info = &local;
    memset(info, 0, sizeof *info);
    flexvlm_GafRequest req;
    memset(&req, 0, sizeof req);
    memcpy(req.client_id, c->id, 16);
    req.seq = c->next_seq++;
    req.case_handle = handle;
    /* The sample only borrows the caller's arrays: the writer serialises
     * them before dds_write returns. */
    req.nodes._buffer = (double *)xyz;
    req.nodes._length = req.nodes._maximum = (uint32_t)n_values;
    req.n_modes = modes->n_modes;
    req.shapes._buffer = modes->shape;
    req.shapes._length = req.shapes._maximum = (uint32_t)(3 * (size_t)modes->n_nodes * (size_t)modes->n_modes);
    req.aero = (char *)(aero ? aero : "strip");
    req.mach = mach;
    req.k._buffer = k;
    req.k._length = req.k._maximum = (uint32_t)n_k;
    req.semichord = b_ref;
    req.gust = gust != 0;
    info->seq = req.seq;
    memset(rep, 0, sizeof *rep);
    rc = fvc_call_reply(c, c->w_gaf, &req, req.seq, c->r_gaf_reply, &flexvlm_GafReply_desc, rep, cl, "GafRequest",
                        &info->attempts, &info->t_round_trip, err);
    if (rc)
        return rc;
    info->status = rep->status;
    info->from_cache = rep->from_cache;
    info->t_queue = rep->t_queue;
    info->t_gaf = rep->t_gaf;
    info->t_server = rep->t_total;
    if (rep->status) {
        rc = fvc_status_error(rep->status, rep->message, what, err);
        dds_sample_free(rep, &flexvlm_GafReply_desc, DDS_FREE_CONTENTS);
    }
    return rc;
}

/* A reply array of the expected length and finite values (a reply is
 * outside input: no NaN into the analyses) copied into out. */
static int reply_array(const dds_sequence_double *q, size_t n, const char *field, double *out, fv_error *err)
{
    if (q->_length != n)
        return fv_fail(err, FV_ERR_IO, "gaf: reply %s has %u values, %zu expected", field, q->_length, n);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(q->_buffer[i]))
            return fv_fail(err, FV_ERR_IO, "gaf: reply value %s[%zu] is not finite", field, i);
    memcpy(out, q->_buffer, n * sizeof *out);
    return FV_OK;
}

int fvc_request_gaf(fvc_client *c, uint64_t handle, const char *aero, const double *xyz, int n_values,
                    const fv_modes *modes, fv_gaf *gaf, const fvc_call *cl, fvc_gaf_info *info, fv_error *err)
{
    if (!gaf)
        return fv_fail(err, FV_ERR_INVALID, "gaf: no fv_gaf");
    flexvlm_GafReply rep;
    int rc = call_gaf(c, handle, aero, xyz, n_values, modes, gaf->n_modes, gaf->mach, gaf->k, gaf->n_k, gaf->b_ref, 0,
                      "gaf", cl, info, &rep, err);
    if (rc)
        return rc;
    size_t nq = 2 * (size_t)gaf->n_k * (size_t)gaf->n_modes * (size_t)gaf->n_modes;
    if (rep.n_modes != gaf->n_modes || rep.n_k != gaf->n_k)
        rc = fv_fail(err, FV_ERR_IO, "gaf: reply of %d modes x %d k, %d x %d asked", (int)rep.n_modes, (int)rep.n_k,
                     gaf->n_modes, gaf->n_k);
    if (rc == FV_OK)
        rc = reply_array(&rep.Q, nq, "Q", gaf->Q, err);
    dds_sample_free(&rep, &flexvlm_GafReply_desc, DDS_FREE_CONTENTS);
    return rc;
}

int fvc_request_gust(fvc_client *c, uint64_t handle, const char *aero, const double *xyz, int n_values,
                     const fv_modes *modes, fv_gust_aero *ga, const fvc_call *cl, fvc_gaf_info *info,
                     fv_error *err)
{
    if (!ga)
        return fv_fail(err, FV_ERR_INVALID, "gust: no fv_gust_aero");
    flexvlm_GafReply rep;
    int rc = call_gaf(c, handle, aero, xyz, n_values, modes, ga->n_modes, ga->mach, ga->k, ga->n_k, ga->b_ref, 1,
                      "gust", cl, info, &rep, err);
    if (rc)
        return rc;
    size_t n = (size_t)ga->n_modes, nk = (size_t)ga->n_k, nl = (size_t)FV_GUST_N_LOADS(ga->nb);
    if (rep.n_modes != ga->n_modes || rep.n_k != ga->n_k || rep.n_loads != (int32_t)nl)
        rc = fv_fail(err, FV_ERR_IO, "gust: reply of %d modes x %d k x %d load rows, %d x %d x %zu asked",
                     (int)rep.n_modes, (int)rep.n_k, (int)rep.n_loads, ga->n_modes, ga->n_k, nl);
    else if (!isfinite(rep.x_ref))
        rc = fv_fail(err, FV_ERR_IO, "gust: reply x_ref is not finite");
    if (rc == FV_OK)
        rc = reply_array(&rep.Q, 2 * nk * n * n, "Q", ga->Q, err);
    if (rc == FV_OK)
        rc = reply_array(&rep.Qg, 2 * nk * n, "Qg", ga->Qg, err);
    if (rc == FV_OK)
        rc = reply_array(&rep.A, 2 * nk * nl * (n + 1), "A", ga->A, err);
    if (rc == FV_OK)
        ga->x_ref = rep.x_ref;
    dds_sample_free(&rep, &flexvlm_GafReply_desc, DDS_FREE_CONTENTS);
    return rc ? rc : fv_gust_aero_finish(ga, err);
}

int fvc_gaf_eval(void *ctx, const fv_mesh *m, const double *xyz, const fv_modes *modes, fv_gaf *gaf, fv_error *err)
{
    fvc_gaf_ctx *g = ctx;
    return fvc_request_gaf(g->client, g->handle, g->aero, xyz, xyz ? 3 * m->n_nodes : 0, modes, gaf, &g->call,
                           &g->last, err);
}

int fvc_gust_eval(void *ctx, const fv_mesh *m, const double *xyz, const fv_modes *modes, fv_gust_aero *ga,
                  fv_error *err)
{
    fvc_gaf_ctx *g = ctx;
    return fvc_request_gust(g->client, g->handle, g->aero, xyz, xyz ? 3 * m->n_nodes : 0, modes, ga, &g->call,
                            &g->last, err);
}
