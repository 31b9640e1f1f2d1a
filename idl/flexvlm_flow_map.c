/* See flexvlm_flow_map.h. One table: each entry a flow field's name and its
 * offset in fv_flow and in the LoadsRequest (the wire uses the library's
 * field names); the copies are loops over it, value for
 * value, so the server solves at the bits the client sent. */
#include "flexvlm_flow_map.h"

#include <stddef.h>
#include <string.h>

typedef struct {
    size_t lib, request;
} flow_field;

#define FIELD(f) {offsetof(fv_flow, f), offsetof(flexvlm_LoadsRequest, f)}
static const flow_field FIELDS[] = {FIELD(alpha_deg), FIELD(speed), FIELD(density), FIELD(mach)};
#undef FIELD

/* The copies move doubles: a mapped field of another type on either side
 * would not compile. */
#define DOUBLE_EVERYWHERE(f) (sizeof(((fv_flow *)0)->f) == sizeof(double) && \
                              sizeof(((flexvlm_LoadsRequest *)0)->f) == sizeof(double))
_Static_assert(DOUBLE_EVERYWHERE(alpha_deg) && DOUBLE_EVERYWHERE(speed) && DOUBLE_EVERYWHERE(density) &&
                   DOUBLE_EVERYWHERE(mach),
               "the mapped flow fields are doubles in fv_flow and on the wire");
#undef DOUBLE_EVERYWHERE

enum { N_FIELDS = sizeof FIELDS / sizeof *FIELDS };

static void copy(void *dst, size_t dst_off, const void *src, size_t src_off)
{
    memcpy((char *)dst + dst_off, (const char *)src + src_off, sizeof(double));
}

void fvw_flow_to_request(const fv_flow *flow, flexvlm_LoadsRequest *req)
{
    static const fv_flow none;
    req->flow_override = flow != NULL;
    for (int i = 0; i < N_FIELDS; i++)
        copy(req, FIELDS[i].request, flow ? flow : &none, FIELDS[i].lib);
}

void fvw_flow_from_request(const flexvlm_LoadsRequest *req, const fv_flow *case_flow, fv_flow *flow)
{
    *flow = *case_flow;
    if (req->flow_override)
        for (int i = 0; i < N_FIELDS; i++)
            copy(flow, FIELDS[i].lib, req, FIELDS[i].request);
}
