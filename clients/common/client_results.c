/* LoadsReply -> fv_results, and the coupling-loop adapter (fv_aero_fn) that
 * turns a server behind DDS into just another aerodynamic evaluator. The
 * copy is element for element, so a client sees bit for bit what the
 * server's fv_solver_solve produced. */
#include "client_internal.h"

#include <string.h>

static int copy_seq(double *dst, const dds_sequence_double *src, size_t want, const char *field, fv_error *err)
{
    if (src->_length != want)
        return fv_fail(err, FV_ERR_INVALID, "LoadsReply.%s: %u values, expected %zu", field, src->_length, want);
    if (want)
        memcpy(dst, src->_buffer, want * sizeof(double));
    return FV_OK;
}

int fvc_reply_to_results(const flexvlm_LoadsReply *r, fv_results *res, fv_error *err)
{
    int np = (int)r->panel_dp._length, ns = (int)r->strip_y._length, nn = (int)(r->node_force._length / 3);
    if (!res->gamma) {
        int rc = fv_results_alloc(res, np, ns, nn, err);
        if (rc)
            return rc;
    }
    if (res->n_panels != np || res->n_strips != ns || res->n_nodes != nn)
        return fv_fail(err, FV_ERR_INVALID,
                       "loads reply: %d panels, %d strips, %d nodes but results are sized %d, %d, %d", np, ns, nn,
                       res->n_panels, res->n_strips, res->n_nodes);
    res->refactorised = r->refactorised;
    res->CL = r->CL;
    res->CL_alpha = r->CL_alpha;
    res->CL_spanwise = r->CL_spanwise;
    res->CL_chordwise = r->CL_chordwise;
    res->CDi = r->CDi;
    res->CDi_CL2 = r->CDi_CL2;
    res->CDi_tip_corrected = r->CDi_tip_corrected;
    res->lift = r->lift;
    res->induced_drag = r->induced_drag;
    res->nz = r->nz;
    res->q = r->q;
    memcpy(res->force, r->force, sizeof res->force);
    memcpy(res->moment, r->moment, sizeof res->moment);
    size_t p = (size_t)np, s = (size_t)ns, n = (size_t)nn;
    int rc = FV_OK;
#define COPY(f, k) if (!rc) rc = copy_seq(res->f, &r->f, k, #f, err)
    COPY(gamma, p);
    COPY(strip_y, s);
    COPY(strip_chord, s);
    COPY(strip_cl, s);
    COPY(strip_cl_span, s);
    COPY(strip_cl_chord, s);
    COPY(strip_load, s);
    COPY(strip_cdi, s);
    COPY(strip_alpha_i_deg, s);
    COPY(strip_alpha_eff_deg, s);
    COPY(panel_dp, p);
    COPY(panel_dcp, p);
    COPY(panel_force, 3 * p);
    COPY(panel_point, 3 * p);
    COPY(panel_normal, 3 * p);
    COPY(node_force, 3 * n);
#undef COPY
    return rc;
}

int fvc_aero_eval(void *ctx, const double *xyz, const fv_flow *flow, int increment, int iteration,
                  fv_results *res, fv_error *err)
{
    fvc_aero_ctx *a = ctx;
    fvc_flow f, *fp = NULL;
    if (flow) {
        f.alpha_deg = flow->alpha_deg;
        f.speed = flow->speed;
        f.density = flow->density;
        fp = &f;
    }
    int rc = fvc_request_loads(a->client, a->handle, increment, iteration, xyz, xyz ? 3 * a->n_nodes : 0, fp,
                               &a->call, res, &a->last, err);
    /* The reply carries coefficients, not the flow: keep the one asked for
     * (the server solves at the case's Mach number). */
    if (rc == FV_OK && flow) {
        res->alpha_deg = flow->alpha_deg;
        res->mach = flow->mach;
    }
    return rc;
}
