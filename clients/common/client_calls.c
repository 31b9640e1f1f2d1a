/* The synchronous calls: a request is written with the next sequence number,
 * then the client waits for the reply carrying that number in its own
 * partition; on timeout the SAME request (same seq) is written again, up to
 * `retries` times, so the server either answers from its reply cache or, if
 * the original is still running, ignores the duplicate. Replies with other
 * sequence numbers (late duplicates of earlier answers) are dropped. */
#include "client_internal.h"
#include "flexvlm_results_map.h"
#include "flexvlm_flow_map.h"
#include "flexvlm_open_reply_map.h"
#include "flexvlm/clock.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const uint8_t *id;
    uint64_t seq;
} reply_key;

/* Every reply type starts with client_id then seq (see the IDL). */
typedef struct {
    flexvlm_ClientId client_id;
    uint64_t seq;
} reply_head;

static int accept_reply(const void *sample, void *arg)
{
    const reply_key *k = arg;
    const reply_head *h = sample;
    return memcmp(h->client_id, k->id, 16) == 0 && h->seq == k->seq;
}

int fvc_call_reply(fvc_client *c, dds_entity_t w, const void *request, uint64_t seq, dds_entity_t rd,
                   const dds_topic_descriptor_t *desc, void *reply, const fvc_call *call_in, const char *what,
                   int *attempts, double *t_last, fv_error *err)
{
    fvc_call cl;
    fvc_call_defaults(call_in, &cl);
    reply_key k = { c->id, seq };
    for (int a = 0; a <= cl.retries; a++) {
        double t0 = fv_monotonic_seconds(), until = t0 + cl.timeout;
        dds_return_t r = dds_write(w, request);
        if (attempts)
            *attempts = a + 1;
        /* A reliable write blocks while a matched reader has not taken
         * earlier requests: a server killed but not yet expired (its
         * participant lease) keeps its readers matched. The write then times
         * out although a live server is there: retry (same seq) and, with
         * none left, report it as no answer, which callers fail over on. */
        if (r == DDS_RETCODE_TIMEOUT) {
            if (a < cl.retries)
                continue;
            return fv_fail(err, FV_ERR_IO, "%s seq %llu: not taken by the readers within the writer's blocking time "
                           "(a server gone but not yet expired?)", what, (unsigned long long)seq);
        }
        if (r < 0)
            return fvc_dds_fail(err, r, what);
        /* Wait in slices, watching our server's liveliness: a dead server
         * is noticed within its lease, not after every attempt's timeout. */
        for (;;) {
            double left = until - fv_monotonic_seconds();
            if (left <= 0)
                break;
            if (fvc_wait_sample(c, rd, desc, reply, accept_reply, &k, left < 0.25 ? left : 0.25) == FV_OK) {
                if (t_last)
                    *t_last = fv_monotonic_seconds() - t0;
                return FV_OK;
            }
            if (!fvc_server_alive(c))
                return fv_fail(err, FV_ERR_IO, "%s seq %llu: server %s is gone (its liveliness lapsed)", what,
                               (unsigned long long)seq, c->server_id);
        }
    }
    return fv_fail(err, FV_ERR_IO, "%s seq %llu: no reply from %s after %d attempt(s) of %.1f s%s", what,
                   (unsigned long long)seq, c->server_id, cl.retries + 1, cl.timeout,
                   fvc_server_alive(c) ? "" : " (server not alive)");
}

void fvc_case_info_free(fvc_case_info *ci)
{
    if (!ci)
        return;
    free(ci->nodes);
    free(ci->connectivity);
    free(ci->root_nodes);
    memset(ci, 0, sizeof *ci);
}

int fvc_open_case(fvc_client *c, const char *case_json, const fvc_call *cl, fvc_case_info *out, fv_error *err)
{
    memset(out, 0, sizeof *out);
    flexvlm_OpenCaseRequest req;
    memset(&req, 0, sizeof req);
    memcpy(req.client_id, c->id, 16);
    req.seq = c->next_seq++;
    req.case_json = (char *)(case_json ? case_json : "");
    flexvlm_OpenCaseReply rep;
    memset(&rep, 0, sizeof rep);
    int rc = fvc_call_reply(c, c->w_open, &req, req.seq, c->r_open_reply, &flexvlm_OpenCaseReply_desc, &rep, cl,
                  "OpenCaseRequest", NULL, NULL, err);
    if (rc)
        return rc;
    if (rep.status) {
        rc = fvc_status_error(rep.status, rep.message, "open case", err);
    } else {
        out->handle = rep.case_handle;
        snprintf(out->name, sizeof out->name, "%s", rep.case_name ? rep.case_name : "");
#define UNPACK(field, value) out->field = rep.field;
        FVW_OPEN_REPLY_SCALARS(UNPACK)
#undef UNPACK
        out->n_nodes = (int)(rep.nodes._length / 3);
        out->n_panels = (int)(rep.connectivity._length / 4);
        out->n_root = (int)rep.root_nodes._length;
        out->nodes = malloc(sizeof(double) * (rep.nodes._length + 1));
        out->connectivity = malloc(sizeof(int) * (rep.connectivity._length + 1));
        out->root_nodes = malloc(sizeof(int) * (rep.root_nodes._length + 1));
        if (!out->nodes || !out->connectivity || !out->root_nodes) {
            fvc_case_info_free(out);
            rc = fv_fail(err, FV_ERR_NOMEM, "open case: out of memory");
        } else {
            if (rep.nodes._length)
                memcpy(out->nodes, rep.nodes._buffer, sizeof(double) * rep.nodes._length);
            for (uint32_t i = 0; i < rep.connectivity._length; i++)
                out->connectivity[i] = rep.connectivity._buffer[i];
            for (uint32_t i = 0; i < rep.root_nodes._length; i++)
                out->root_nodes[i] = rep.root_nodes._buffer[i];
        }
    }
    dds_sample_free(&rep, &flexvlm_OpenCaseReply_desc, DDS_FREE_CONTENTS);
    return rc;
}

int fvc_close_case(fvc_client *c, uint64_t handle, const fvc_call *cl, fv_error *err)
{
    flexvlm_CloseCaseRequest req;
    memset(&req, 0, sizeof req);
    memcpy(req.client_id, c->id, 16);
    req.seq = c->next_seq++;
    req.case_handle = handle;
    flexvlm_CloseCaseReply rep;
    memset(&rep, 0, sizeof rep);
    int rc = fvc_call_reply(c, c->w_close, &req, req.seq, c->r_close_reply, &flexvlm_CloseCaseReply_desc, &rep, cl,
                  "CloseCaseRequest", NULL, NULL, err);
    if (!rc && rep.status)
        rc = fvc_status_error(rep.status, rep.message, "close case", err);
    dds_sample_free(&rep, &flexvlm_CloseCaseReply_desc, DDS_FREE_CONTENTS);
    return rc;
}

int fvc_loads_unpack(const flexvlm_LoadsReply *r, fv_results *res, fvc_loads_info *info, fv_error *err)
{
    const flexvlm_LoadsReply rep = *r;
    int rc;
    info->status = rep.status;
    info->from_cache = rep.from_cache;
    info->n_geometry = (long)rep.n_geometry;
    info->n_assemble = (long)rep.n_assemble;
    info->n_factorise = (long)rep.n_factorise;
    info->n_solve = (long)rep.n_solve;
    info->n_krylov = (long)rep.n_krylov;
    info->krylov_steps = (long)rep.krylov_steps;
    info->t_queue = rep.t_queue;
    info->t_solve = rep.t_solve;
    info->t_assemble = rep.t_assemble;
    info->t_factorise = rep.t_factorise;
    info->t_server = rep.t_total;
    if (rep.status)
        rc = fvc_status_error(rep.status, rep.message, "loads", err);
    else
        rc = fvw_reply_to_results(&rep, res, err);
    if (rc == FV_OK) {  /* checked by the map */
        info->path = res->path;
        info->refactorised = res->refactorised;
        info->krylov_iterations = res->krylov_iterations;
    }
    return rc;
}

static int loads_call(fvc_client *c, const fvc_call *cl, fv_results *res, fvc_loads_info *info, fv_error *err)
{
    flexvlm_LoadsRequest *req = c->last_loads;
    flexvlm_LoadsReply rep;
    memset(&rep, 0, sizeof rep);
    fvc_loads_info local;
    if (!info)
        info = &local;
    memset(info, 0, sizeof *info);
    info->seq = req->seq;
    int rc = fvc_call_reply(c, c->w_loads, req, req->seq, c->r_loads_reply, &flexvlm_LoadsReply_desc, &rep, cl,
                  "LoadsRequest", &info->attempts, &info->t_round_trip, err);
    if (rc)
        return rc;
    rc = fvc_loads_unpack(&rep, res, info, err);
    dds_sample_free(&rep, &flexvlm_LoadsReply_desc, DDS_FREE_CONTENTS);
    return rc;
}

const fv_flow *fvc_flow_as_lib(const fvc_flow *f, fv_flow *lib)
{
    if (!f)
        return NULL;
    memset(lib, 0, sizeof *lib);
    lib->alpha_deg = f->alpha_deg;
    lib->speed = f->speed;
    lib->density = f->density;
    lib->mach = f->mach;
    return lib;
}

int fvc_fill_loads(fvc_client *c, uint64_t handle, int increment, int iteration, const double *xyz,
                   int n_values, const fv_flow *flow, fv_error *err)
{
    if (n_values < 0 || (n_values > 0 && !xyz))
        return fv_fail(err, FV_ERR_INVALID, "loads: n_values = %d with %s xyz", n_values, xyz ? "a" : "no");
    flexvlm_LoadsRequest *req = c->last_loads;
    if (!req) {
        req = c->last_loads = flexvlm_LoadsRequest__alloc();
        if (!req)
            return fv_fail(err, FV_ERR_NOMEM, "loads request: out of memory");
    }
    /* The request keeps its own copy of the nodes so that a resend sends
     * exactly what the first attempt sent. */
    if (req->nodes._maximum < (uint32_t)n_values) {
        dds_free(req->nodes._buffer);
        req->nodes._buffer = dds_alloc(sizeof(double) * (size_t)n_values);
        if (!req->nodes._buffer) {
            req->nodes._maximum = req->nodes._length = 0;
            return fv_fail(err, FV_ERR_NOMEM, "loads request: out of memory");
        }
        req->nodes._maximum = (uint32_t)n_values;
        req->nodes._release = true;
    }
    if (n_values)
        memcpy(req->nodes._buffer, xyz, sizeof(double) * (size_t)n_values);
    req->nodes._length = (uint32_t)n_values;
    memcpy(req->client_id, c->id, 16);
    req->seq = c->next_seq++;
    req->case_handle = handle;
    req->increment = increment;
    req->iteration = iteration;
    fvw_flow_to_request(flow, req);
    return FV_OK;
}

int fvc_request_loads(fvc_client *c, uint64_t handle, int increment, int iteration, const double *xyz,
                      int n_values, const fvc_flow *flow, const fvc_call *cl, fv_results *res,
                      fvc_loads_info *info, fv_error *err)
{
    fv_flow lib;
    return fvc_request_loads_lib(c, handle, increment, iteration, xyz, n_values, fvc_flow_as_lib(flow, &lib), cl,
                                 res, info, err);
}

int fvc_request_loads_lib(fvc_client *c, uint64_t handle, int increment, int iteration, const double *xyz,
                          int n_values, const fv_flow *flow, const fvc_call *cl, fv_results *res,
                          fvc_loads_info *info, fv_error *err)
{
    /* A synchronous call drops every reply that is not its own. */
    if (info)
        memset(info, 0, sizeof *info); /* no stale status from an earlier call on a refusal */
    if (c->n_pending)
        return fv_fail(err, FV_ERR_INVALID,
                       "loads: %d pipelined request(s) outstanding (fvc_send_loads): receive them first",
                       c->n_pending);
    int rc = fvc_fill_loads(c, handle, increment, iteration, xyz, n_values, flow, err);
    return rc ? rc : loads_call(c, cl, res, info, err);
}

int fvc_resend_last_loads(fvc_client *c, const fvc_call *cl, fv_results *res, fvc_loads_info *info,
                          fv_error *err)
{
    if (!c->last_loads)
        return fv_fail(err, FV_ERR_INVALID, "resend: no loads request sent yet");
    return loads_call(c, cl, res, info, err);
}

int fvc_publish_iteration(fvc_client *c, const fvc_iteration *it, fv_error *err)
{
    int rc = fvw_path_check((int32_t)it->path, "iteration.path", err);
    if (rc)
        return rc;
    flexvlm_IterationStatus s;
    memset(&s, 0, sizeof s);
    memcpy(s.client_id, c->id, 16);
    s.case_handle = it->case_handle;
    s.client_name = c->name;
    s.case_name = (char *)(it->case_name ? it->case_name : "");
    s.increment = it->increment;
    s.n_increments = it->n_increments;
    s.iteration = it->iteration;
    s.residual = it->residual;
    s.CL = it->CL;
    s.CDi = it->CDi;
    s.tip_deflection = it->tip_deflection;
    s.solve_path = (flexvlm_SolvePath)it->path;
    s.krylov_iterations = it->krylov_iterations;
    s.solve_time = it->solve_time;
    s.converged = it->converged != 0;
    if (it->n_strips > 0 && it->strip_y && it->strip_load) {
        s.strip_y._length = s.strip_y._maximum = (uint32_t)it->n_strips;
        s.strip_y._buffer = (double *)it->strip_y;
        s.strip_load._length = s.strip_load._maximum = (uint32_t)it->n_strips;
        s.strip_load._buffer = (double *)it->strip_load;
    }
    dds_return_t r = dds_write(c->w_iteration, &s);
    return r < 0 ? fvc_dds_fail(err, r, "IterationStatus write") : FV_OK;
}
