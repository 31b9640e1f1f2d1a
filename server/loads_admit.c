/* See loads_admit.h. */
#include "loads_admit.h"
#include "flexvlm_flow_map.h"

#include <math.h>

int fvs_admit_loads(const flexvlm_LoadsRequest *req, int n_nodes, uint64_t case_handle, const fv_flow *case_flow,
                    fv_flow *flow, fv_error *err)
{
    uint32_t n = req->nodes._length;
    if (n != 0 && n != 3u * (uint32_t)n_nodes)
        return fv_fail(err, FV_ERR_INVALID, "nodes: %u values, case %016llx has %d nodes (%d values expected)", n,
                       (unsigned long long)case_handle, n_nodes, 3 * n_nodes);
    for (uint32_t i = 0; i < n; i++)
        if (!isfinite(req->nodes._buffer[i]))
            return fv_fail(err, FV_ERR_INVALID, "nodes[%u] (node %u, %c): not finite", i, i / 3, "xyz"[i % 3]);
    fvw_flow_from_request(req, case_flow, flow);
    /* The case's own flow passed with the case; an override is outside input. */
    return req->flow_override ? fv_flow_check(flow, "flow", err) : FV_OK;
}
