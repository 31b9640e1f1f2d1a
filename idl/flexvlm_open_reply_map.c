/* See flexvlm_open_reply_map.h. The scalars come from the shared list; the
 * three sequences are the mesh's arrays, the connectivity reordered from the
 * mesh's corner order to the wire's (a quadrilateral walked LE_A, TE_A,
 * TE_B, LE_B, as the structural clients and post-processors read it). */
#include "flexvlm_open_reply_map.h"

#include <string.h>

static int copy_doubles(dds_sequence_double *seq, const double *src, size_t n)
{
    seq->_buffer = n ? dds_alloc(n * sizeof(double)) : NULL;
    if (n && !seq->_buffer)
        return 0;
    if (n)
        memcpy(seq->_buffer, src, n * sizeof(double));
    seq->_length = seq->_maximum = (uint32_t)n;
    seq->_release = true;
    return 1;
}

static int alloc_longs(dds_sequence_long *seq, size_t n)
{
    seq->_buffer = n ? dds_alloc(n * sizeof(int32_t)) : NULL;
    if (n && !seq->_buffer)
        return 0;
    seq->_length = seq->_maximum = (uint32_t)n;
    seq->_release = true;
    return 1;
}

int fvw_open_reply_pack(const fv_case *c, const fv_mesh *m, uint64_t handle, flexvlm_OpenCaseReply *rep,
                        fv_error *err)
{
    rep->case_handle = handle;
#define PACK(field, value) rep->field = value;
    FVW_OPEN_REPLY_SCALARS(PACK)
#undef PACK
    if (!copy_doubles(&rep->nodes, m->xyz, 3 * (size_t)m->n_nodes) ||
        !alloc_longs(&rep->connectivity, 4 * (size_t)m->n_panels) ||
        !alloc_longs(&rep->root_nodes, (size_t)m->n_root))
        return fv_fail(err, FV_ERR_NOMEM, "OpenCaseReply: out of memory");
    for (int p = 0; p < m->n_panels; p++) {
        int k[4]; /* LE_A, LE_B, TE_A, TE_B */
        fv_mesh_panel_corners(m, p, k);
        int32_t *o = rep->connectivity._buffer + 4 * p;
        o[0] = k[0]; o[1] = k[2]; o[2] = k[3]; o[3] = k[1];
    }
    for (int i = 0; i < m->n_root; i++)
        rep->root_nodes._buffer[i] = m->root_nodes[i];
    return FV_OK;
}
