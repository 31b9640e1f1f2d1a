/* Pipelined loads requests (flexvlm_client.h): fvc_send_loads writes without
 * waiting, fvc_receive_loads collects a reply by its seq. Replies to the
 * other outstanding requests taken meanwhile are kept in their slot until
 * asked for, so replies may be collected in any order; anything else (a
 * late duplicate, another session's) is dropped. The reply histories hold
 * FVW_REPLY_DEPTH replies, at least FVC_MAX_PIPELINE, so none of a full
 * pipeline is pushed out before it is taken. */
#include "client_internal.h"
#include "flexvlm/clock.h"

#include <stdlib.h>
#include <string.h>

_Static_assert(FVC_MAX_PIPELINE <= FVW_REPLY_DEPTH,
              "a full pipeline's replies must fit the reply history (FVW_REPLY_DEPTH)");

static int find(const fvc_client *c, uint64_t seq)
{
    for (int i = 0; i < c->n_pending; i++)
        if (c->pending[i].seq == seq)
            return i;
    return -1;
}

int fvc_loads_outstanding(const fvc_client *c)
{
    return c ? c->n_pending : 0;
}

int fvc_send_loads(fvc_client *c, uint64_t handle, int increment, int iteration, const double *xyz,
                   int n_values, const fvc_flow *flow, uint64_t *seq, fv_error *err)
{
    if (c->n_pending >= FVC_MAX_PIPELINE)
        return fv_fail(err, FV_ERR_LIMIT,
                       "loads: %d pipelined requests outstanding, the most one client keeps (FVC_MAX_PIPELINE, "
                       "the depth of the reply history): receive one first",
                       c->n_pending);
    fv_flow lib;
    int rc = fvc_fill_loads(c, handle, increment, iteration, xyz, n_values, fvc_flow_as_lib(flow, &lib), err);
    if (rc)
        return rc;
    dds_return_t w = dds_write(c->w_loads, c->last_loads);
    if (w < 0)
        return fvc_dds_fail(err, w, "LoadsRequest");
    struct fvc_pending *p = &c->pending[c->n_pending++];
    p->seq = c->last_loads->seq;
    p->t_sent = fv_monotonic_seconds();
    p->reply = NULL;
    if (seq)
        *seq = p->seq;
    return FV_OK;
}

typedef struct {
    const fvc_client *c;
} pending_key;

/* A reply of ours to an outstanding request not yet taken. */
static int accept_pending(const void *sample, void *arg)
{
    const fvc_client *c = ((const pending_key *)arg)->c;
    const flexvlm_LoadsReply *r = sample;
    if (memcmp(r->client_id, c->id, 16) != 0)
        return 0;
    int i = find(c, r->seq);
    return i >= 0 && !c->pending[i].reply;
}

int fvc_receive_loads(fvc_client *c, uint64_t seq, double timeout, fv_results *res, fvc_loads_info *info,
                      fv_error *err)
{
    int at = find(c, seq);
    if (at < 0)
        return fv_fail(err, FV_ERR_INVALID, "loads seq %llu: not an outstanding pipelined request",
                       (unsigned long long)seq);
    fvc_loads_info local;
    if (!info)
        info = &local;
    memset(info, 0, sizeof *info);
    info->seq = seq;
    info->attempts = 1;
    double until = fv_monotonic_seconds() + (timeout > 0 ? timeout : 30.0);
    pending_key key = { c };
    while (!c->pending[at].reply) {
        double left = until - fv_monotonic_seconds();
        if (left <= 0)
            return fv_fail(err, FV_ERR_IO, "LoadsRequest seq %llu: no reply from %s within %.1f s%s",
                           (unsigned long long)seq, c->server_id, timeout > 0 ? timeout : 30.0,
                           fvc_server_alive(c) ? "" : " (server not alive)");
        flexvlm_LoadsReply *rep = flexvlm_LoadsReply__alloc();
        if (!rep)
            return fv_fail(err, FV_ERR_NOMEM, "loads reply: out of memory");
        if (fvc_wait_sample(c, c->r_loads_reply, &flexvlm_LoadsReply_desc, rep, accept_pending, &key,
                            left < 0.25 ? left : 0.25) == FV_OK) {
            c->pending[find(c, rep->seq)].reply = rep;
            continue;
        }
        flexvlm_LoadsReply_free(rep, DDS_FREE_ALL);
        if (!fvc_server_alive(c))
            return fv_fail(err, FV_ERR_IO, "LoadsRequest seq %llu: server %s is gone (its liveliness lapsed)",
                           (unsigned long long)seq, c->server_id);
    }
    struct fvc_pending p = c->pending[at];
    memmove(&c->pending[at], &c->pending[at + 1], sizeof p * (size_t)(c->n_pending - at - 1));
    c->n_pending--;
    info->t_round_trip = fv_monotonic_seconds() - p.t_sent;
    int rc = fvc_loads_unpack(p.reply, res, info, err);
    dds_sample_free(p.reply, &flexvlm_LoadsReply_desc, DDS_FREE_ALL);
    return rc;
}

void fvc_pending_free(fvc_client *c)
{
    for (int i = 0; i < c->n_pending; i++)
        if (c->pending[i].reply)
            dds_sample_free(c->pending[i].reply, &flexvlm_LoadsReply_desc, DDS_FREE_ALL);
    c->n_pending = 0;
}
