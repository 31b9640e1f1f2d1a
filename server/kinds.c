/* The job kinds (open, loads, close, GAF) as one table: for each, its wire
 * types, where the sequence number, case handle and payload sit in its
 * request, which reader takes it and which writer answers it, the fields an
 * error reply fills and its name in logs. The dispatcher, the reply writers
 * and the frees read the table instead of switching on the kind, so a new
 * kind is one row here, plus the entity fields the row names (server.h)
 * and its runner (workers.c); its topics are made from the row
 * (server_dds.c); the offsets
 * follow idl/flexvlm_results_map.c. The runners are not in the table: they
 * reply through code that reads it (handlers.c, clients.c, cases.c), so a
 * table naming them would tie every server file to every other; this file
 * depends on the wire types alone. */
#include "server.h"

#include <stddef.h>
#include <string.h>

static size_t open_payload(const void *request)
{
    const flexvlm_OpenCaseRequest *r = request;
    return r->case_json ? strlen(r->case_json) : 0;
}

static size_t loads_payload(const void *request)
{
    const flexvlm_LoadsRequest *r = request;
    return (size_t)r->nodes._length * sizeof(double);
}

static size_t gaf_payload(const void *request)
{
    const flexvlm_GafRequest *r = request;
    size_t n = (size_t)r->nodes._length + r->shapes._length + r->k._length;
    return n * sizeof(double);
}

/* What every request and reply type has: a client id, a seq, and (replies)
 * a status and a message. */
#define WIRE(req, rep)                                                                                          \
    .request_type = &flexvlm_##req##_desc, .request_size = sizeof(flexvlm_##req), .request_name = #req,         \
    .request_client = offsetof(flexvlm_##req, client_id), .request_seq = offsetof(flexvlm_##req, seq),          \
    .reply_type = &flexvlm_##rep##_desc, .reply_size = sizeof(flexvlm_##rep),                                   \
    .reply_seq = offsetof(flexvlm_##rep, seq), .reply_status = offsetof(flexvlm_##rep, status),                \
    .reply_message = offsetof(flexvlm_##rep, message)

/* Its topics (names FVW_TOPIC_X, FVW_TOPIC_X_REPLY; entities t_x,
 * t_x_reply), reader r_x and reply writer w_x. */
#define ENTITIES(x, X)                                                                                          \
    .request_topic_name = FVW_TOPIC_##X, .reply_topic_name = FVW_TOPIC_##X##_REPLY,                           \
    .request_topic = offsetof(fvs_server, t_##x), .reply_topic = offsetof(fvs_server, t_##x##_reply),         \
    .reader = offsetof(fvs_server, r_##x), .writer = offsetof(fvs_client, w_##x)

static const fvs_kind KINDS[FVS_JOB_KINDS] = {
    [FVS_JOB_OPEN] = {WIRE(OpenCaseRequest, OpenCaseReply), ENTITIES(open, OPEN), .name = "open",
                      .payload = "case_json", .payload_bytes = open_payload, .opens_case = 1,
                      .reply_case_name = offsetof(flexvlm_OpenCaseReply, case_name)},
    [FVS_JOB_LOADS] = {WIRE(LoadsRequest, LoadsReply), ENTITIES(loads, LOADS), .name = "loads",
                       .payload = "nodes", .payload_bytes = loads_payload, .needs_solver = 1,
                       .request_handle = offsetof(flexvlm_LoadsRequest, case_handle),
                       .reply_handle = offsetof(flexvlm_LoadsReply, case_handle),
                       .reply_from_cache = offsetof(flexvlm_LoadsReply, from_cache)},
    /* A close carries no payload; "nodes" is what the size refusal would
     * name, as it always has. */
    [FVS_JOB_CLOSE] = {WIRE(CloseCaseRequest, CloseCaseReply), ENTITIES(close, CLOSE), .name = "close",
                       .payload = "nodes",
                       .request_handle = offsetof(flexvlm_CloseCaseRequest, case_handle),
                       .reply_handle = offsetof(flexvlm_CloseCaseReply, case_handle)},
    [FVS_JOB_GAF] = {WIRE(GafRequest, GafReply), ENTITIES(gaf, GAF), .name = "gaf",
                     .payload = "nodes + shapes + k", .payload_bytes = gaf_payload, .needs_solver = 1,
                     .request_handle = offsetof(flexvlm_GafRequest, case_handle),
                     .reply_handle = offsetof(flexvlm_GafReply, case_handle),
                     .reply_from_cache = offsetof(flexvlm_GafReply, from_cache)},
};
#undef ENTITIES
#undef WIRE

const fvs_kind *fvs_kind_of(fvs_job_kind kind)
{
    return kind >= 0 && kind < FVS_JOB_KINDS ? &KINDS[kind] : NULL;
}

const char *fvs_kind_name(fvs_job_kind kind)
{
    const fvs_kind *k = fvs_kind_of(kind);
    return k ? k->name : "?";
}

dds_entity_t fvs_reply_writer(const fvs_client *c, fvs_job_kind kind)
{
    const fvs_kind *k = fvs_kind_of(kind);
    return k ? *fvs_entity_at((void *)c, k->writer) : 0;
}

dds_entity_t fvs_request_reader(const fvs_server *s, fvs_job_kind kind)
{
    const fvs_kind *k = fvs_kind_of(kind);
    return k ? *fvs_entity_at((void *)s, k->reader) : 0;
}

void *fvs_request_alloc(fvs_job_kind kind)
{
    const fvs_kind *k = fvs_kind_of(kind);
    return k ? dds_alloc(k->request_size) : NULL;
}

void fvs_request_free(fvs_job_kind kind, void *request)
{
    const fvs_kind *k = fvs_kind_of(kind);
    if (request && k)
        dds_sample_free(request, k->request_type, DDS_FREE_ALL);
}

void fvs_reply_free(fvs_job_kind kind, void *reply)
{
    const fvs_kind *k = fvs_kind_of(kind);
    if (reply && k)
        dds_sample_free(reply, k->reply_type, DDS_FREE_ALL);
}
