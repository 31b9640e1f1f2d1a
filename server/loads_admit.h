/* The server's admission of a LoadsRequest before it is solved: the node
 * array is empty or holds 3 values per node of the case, every value is
 * finite, and the flow an override makes (the case's with the request's
 * alpha, speed, density and Mach: idl/flexvlm_flow_map.c) passes
 * fv_flow_check, the library's one flow rule (an override carries the whole
 * flow, so an override without Mach is Mach 0, not the case's). Kept apart from the DDS handlers so the fuzzer
 * (tests/fuzz/fuzz_loads.c) links and exercises this very function. */
#ifndef FVS_LOADS_ADMIT_H
#define FVS_LOADS_ADMIT_H

#include "flexvlm/flexvlm.h"
#include "flexvlm_types.h"

#include <stdint.h>

/* case_flow: the open case's flow; *flow: the flow to solve at (the case's
 * or the override). Errors name the field ("nodes[7] (node 2, y): not
 * finite", "flow.speed: ..."). */
int fvs_admit_loads(const flexvlm_LoadsRequest *req, int n_nodes, uint64_t case_handle, const fv_flow *case_flow,
                    fv_flow *flow, fv_error *err);

#endif
