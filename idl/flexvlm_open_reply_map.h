/* The one mapping between a case (the library's fv_case and its fv_mesh)
 * and the OpenCaseReply on the wire: which case or mesh value travels in
 * which reply field. The server packs a reply with it, the client library
 * unpacks one into its fvc_case_info by the same list, so a geometry or flow
 * value added to the reply is added once for both sides (as the results map
 * does for the LoadsReply). */
#ifndef FLEXVLM_OPEN_REPLY_MAP_H
#define FLEXVLM_OPEN_REPLY_MAP_H

#include "flexvlm/flexvlm.h"
#include "flexvlm_types.h"

#include <stdint.h>

/* The scalars of an OpenCaseReply: X(field, value) with field the name in
 * the reply and in fvc_case_info, value what the server sends, written in
 * terms of `c` (the fv_case) and `m` (its fv_mesh). Expand it with an X
 * that uses what its side needs. */
#define FVW_OPEN_REPLY_SCALARS(X) \
    X(nb, m->nb) X(npc, m->npc) X(ea_row, m->ea_row) \
    X(s_ref, c->s_ref) X(c_ref, c->c_ref) X(b_ref, c->b_ref) \
    X(speed, c->flow.speed) X(density, c->flow.density) X(alpha_deg, c->flow.alpha_deg) X(mach, c->flow.mach)

/* Fills rep from the opened case: case_handle, every scalar of the list,
 * the undeformed nodes, the panels' corners (LE_A, TE_A, TE_B, LE_B) and
 * the root nodes (sequences allocated with dds_alloc, released with the
 * sample). case_name, status and message are the caller's. 0 on success,
 * FV_ERR_NOMEM. */
int fvw_open_reply_pack(const fv_case *c, const fv_mesh *m, uint64_t handle, flexvlm_OpenCaseReply *rep,
                        fv_error *err);

#endif
