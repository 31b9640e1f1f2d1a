/* The coupling-loop adapter (fv_aero_fn) that turns a server behind DDS into
 * just another aerodynamic evaluator. (LoadsReply -> fv_results, the map of
 * idl/flexvlm_results_map.c shared with the server, is in client_base.c:
 * the calls use it, and this file calls them.) */
#include "client_internal.h"

#include <string.h>

int fvc_aero_eval(void *ctx, const double *xyz, const fv_flow *flow, int increment, int iteration,
                  fv_results *res, fv_error *err)
{
    fvc_aero_ctx *a = ctx;
    fvc_flow f, *fp = NULL;
    if (flow) {
        f.alpha_deg = flow->alpha_deg;
        f.speed = flow->speed;
        f.density = flow->density;
        f.mach = flow->mach;
        fp = &f;
    }
    return fvc_request_loads(a->client, a->handle, increment, iteration, xyz, xyz ? 3 * a->n_nodes : 0, fp,
                             &a->call, res, &a->last, err);
}
