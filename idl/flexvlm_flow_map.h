/* The one mapping between fv_flow (the library's flow) and the flow fields
 * a LoadsRequest overrides (alpha, speed, density, Mach; sideslip and cd0
 * stay the case's). The client packs a request from it, the server unpacks
 * the request from it, so a flow field added to the request is added in one
 * table. (The OpenCaseReply reports the case's flow through its own field
 * list, flexvlm_open_reply_map.h, one mapping per wire type.) */
#ifndef FLEXVLM_FLOW_MAP_H
#define FLEXVLM_FLOW_MAP_H

#include "flexvlm/case.h"
#include "flexvlm_types.h"

/* flow NULL: no override (flow_override FALSE, the fields 0); else the
 * override with flow's mapped fields. */
void fvw_flow_to_request(const fv_flow *flow, flexvlm_LoadsRequest *req);
/* The flow a request solves at: case_flow, with the mapped fields of the
 * request when it overrides. Not checked here (fv_flow_check is). */
void fvw_flow_from_request(const flexvlm_LoadsRequest *req, const fv_flow *case_flow, fv_flow *flow);

#endif
