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
    return fvc_request_loads_lib(a->client, a->handle, increment, iteration, xyz, xyz ? 3 * a->n_nodes : 0, flow,
                                 &a->call, res, &a->last, err);
}
