/* Connecting to a server: a random 128-bit identity, the DDS entities (reply
 * readers in the client's own partition, request writers on the shared
 * topics), waiting for a ServerStatus, the hello handshake, and waiting until
 * the server's request readers have matched ours so the first request is not
 * sent into the void. */
#include "client_internal.h"
#include "flexvlm/clock.h"

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/random.h>
#include <time.h>
#include <unistd.h>

void fvc_options_init(fvc_options *o)
{
    memset(o, 0, sizeof *o);
    o->name = "client";
    o->domain_id = -1;
    o->connect_timeout = 10.0;
}

static int random_id(uint8_t id[16])
{
    if (getrandom(id, 16, 0) == 16)
        return 1;
    int fd = open("/dev/urandom", O_RDONLY);
    if (fd < 0)
        return 0;
    ssize_t n = read(fd, id, 16);
    close(fd);
    return n == 16;
}

/* A fixed id from FLEXVLM_CLIENT_ID (32 hex digits): with DDS Security the
 * client's permissions name its reply partition flexvlm.client.<id>, so the
 * id must be known when they are signed (docs/SECURITY.md). */
static int fixed_id(const char *hex, uint8_t id[16])
{
    if (strlen(hex) != 32)
        return 0;
    for (int i = 0; i < 32; i++) {
        char ch = hex[i];
        int v = ch >= '0' && ch <= '9' ? ch - '0' : ch >= 'a' && ch <= 'f' ? ch - 'a' + 10
              : ch >= 'A' && ch <= 'F' ? ch - 'A' + 10 : -1;
        if (v < 0)
            return 0;
        id[i / 2] = (uint8_t)(i % 2 ? (id[i / 2] | v) : v << 4);
    }
    return 1;
}

const char *fvc_client_id_hex(const fvc_client *c) { return c->hex; }
const char *fvc_server_id(const fvc_client *c) { return c->server_id; }

static int accept_my_hello(const void *sample, void *arg)
{
    const flexvlm_HelloReply *r = sample;
    const fvc_client *c = arg;
    /* The session check matters with a fixed id: the previous process's
     * reply writers may still hold its (TRANSIENT_LOCAL) HelloReply. */
    return memcmp(r->client_id, c->id, 16) == 0 && r->session == c->session;
}

static int wait_matched(dds_entity_t w, double deadline)
{
    for (;;) {
        dds_publication_matched_status_t st;
        if (dds_get_publication_matched_status(w, &st) >= 0 && st.current_count > 0)
            return 1;
        if (fv_monotonic_seconds() > deadline)
            return 0;
        dds_sleepfor(DDS_MSECS(5));
    }
}

/* Our reply readers see the server's per-client writers (created when it
 * got our hello): without this the first reply of each kind would wait for
 * that discovery (~0.3 s on loopback). Replies are TRANSIENT_LOCAL, so this
 * is about latency, not correctness. */
static int wait_reader_matched(dds_entity_t r, double deadline)
{
    for (;;) {
        dds_subscription_matched_status_t st;
        if (dds_get_subscription_matched_status(r, &st) >= 0 && st.current_count > 0)
            return 1;
        if (fv_monotonic_seconds() > deadline)
            return 0;
        dds_sleepfor(DDS_MSECS(2));
    }
}

static int create_entities(fvc_client *c, dds_domainid_t dom, fv_error *err)
{
    c->participant = dds_create_participant(dom, NULL, NULL);
    if (c->participant < 0)
        return fvw_participant_error(dom, c->participant, err);
    dds_entity_t p = c->participant;
    struct { dds_entity_t *t; const dds_topic_descriptor_t *d; const char *name; dds_qos_t *q; } topics[] = {
        { &c->t_hello, &flexvlm_ClientHello_desc, FVW_TOPIC_HELLO, fvw_qos_presence() },
        { &c->t_hello_reply, &flexvlm_HelloReply_desc, FVW_TOPIC_HELLO_REPLY, fvw_qos_reply() },
        { &c->t_open, &flexvlm_OpenCaseRequest_desc, FVW_TOPIC_OPEN, fvw_qos_request() },
        { &c->t_open_reply, &flexvlm_OpenCaseReply_desc, FVW_TOPIC_OPEN_REPLY, fvw_qos_reply() },
        { &c->t_loads, &flexvlm_LoadsRequest_desc, FVW_TOPIC_LOADS, fvw_qos_request() },
        { &c->t_loads_reply, &flexvlm_LoadsReply_desc, FVW_TOPIC_LOADS_REPLY, fvw_qos_reply() },
        { &c->t_close, &flexvlm_CloseCaseRequest_desc, FVW_TOPIC_CLOSE, fvw_qos_request() },
        { &c->t_close_reply, &flexvlm_CloseCaseReply_desc, FVW_TOPIC_CLOSE_REPLY, fvw_qos_reply() },
        { &c->t_gaf, &flexvlm_GafRequest_desc, FVW_TOPIC_GAF, fvw_qos_request() },
        { &c->t_gaf_reply, &flexvlm_GafReply_desc, FVW_TOPIC_GAF_REPLY, fvw_qos_reply() },
        { &c->t_iteration, &flexvlm_IterationStatus_desc, FVW_TOPIC_ITERATION, fvw_qos_iteration() },
        { &c->t_flutter, &flexvlm_FlutterStatus_desc, FVW_TOPIC_FLUTTER, fvw_qos_flutter() },
        { &c->t_status, &flexvlm_ServerStatus_desc, FVW_TOPIC_STATUS, fvw_qos_presence() },
        { &c->t_peers, &flexvlm_ServerPeers_desc, FVW_TOPIC_PEERS, fvw_qos_presence() },
    };
    int rc = FV_OK;
    for (size_t i = 0; i < sizeof topics / sizeof topics[0]; i++) {
        if (!rc) {
            *topics[i].t = dds_create_topic(p, topics[i].d, topics[i].name, topics[i].q, NULL);
            if (*topics[i].t < 0)
                rc = fvc_dds_fail(err, *topics[i].t, topics[i].name);
        }
        dds_delete_qos(topics[i].q);
    }
    if (rc)
        return rc;

    char part[FVW_PARTITION_LEN];
    fvw_client_partition(c->id, part);
    dds_entity_t sub_mine = fvw_subscriber(p, part);
    if (sub_mine < 0)
        return fvc_dds_fail(err, sub_mine, "subscriber in the client partition");
    dds_qos_t *qrep = fvw_qos_reply(), *qreq = fvw_qos_request(), *qpres = fvw_qos_presence(),
              *qit = fvw_qos_iteration(), *qfl = fvw_qos_flutter();
    c->r_hello_reply = dds_create_reader(sub_mine, c->t_hello_reply, qrep, NULL);
    c->r_open_reply = dds_create_reader(sub_mine, c->t_open_reply, qrep, NULL);
    c->r_loads_reply = dds_create_reader(sub_mine, c->t_loads_reply, qrep, NULL);
    c->r_close_reply = dds_create_reader(sub_mine, c->t_close_reply, qrep, NULL);
    c->r_gaf_reply = dds_create_reader(sub_mine, c->t_gaf_reply, qrep, NULL);
    /* Shared topics live in the service partition (default: none). The
     * hello and request writers are made once a server is chosen
     * (open_server_writers): they are in that server's partition. */
    dds_entity_t sub = fvw_subscriber(p, fvw_service()), pub = fvw_publisher(p, fvw_service());
    c->r_status = dds_create_reader(sub, c->t_status, qpres, NULL);
    c->r_peers = dds_create_reader(sub, c->t_peers, qpres, NULL);
    c->w_iteration = dds_create_writer(pub, c->t_iteration, qit, NULL);
    c->w_flutter = dds_create_writer(pub, c->t_flutter, qfl, NULL);
    dds_delete_qos(qrep);
    dds_delete_qos(qreq);
    dds_delete_qos(qpres);
    dds_delete_qos(qit);
    dds_delete_qos(qfl);
    dds_entity_t all[] = { c->r_hello_reply, c->r_open_reply, c->r_loads_reply, c->r_close_reply, c->r_gaf_reply,
                           c->r_status, c->r_peers, c->w_iteration, c->w_flutter };
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (all[i] < 0)
            return fvc_dds_fail(err, all[i], "reader/writer creation");
    c->ws = dds_create_waitset(p);
    if (c->ws < 0)
        return fvc_dds_fail(err, c->ws, "waitset");
    dds_entity_t waited[] = { c->r_hello_reply, c->r_open_reply, c->r_loads_reply, c->r_close_reply, c->r_gaf_reply };
    for (size_t i = 0; i < sizeof waited / sizeof waited[0]; i++) {
        dds_entity_t ws = dds_create_waitset(p);
        dds_entity_t cond = ws < 0 ? ws : dds_create_readcondition(waited[i], DDS_ANY_STATE);
        dds_return_t r = cond < 0 ? cond : dds_waitset_attach(ws, cond, 0);
        if (r < 0)
            return fvc_dds_fail(err, r, "reply waitset");
        c->wait_rd[c->n_wait] = waited[i];
        c->wait_ws[c->n_wait++] = ws;
    }
    return FV_OK;
}

/* The hello and request writers in the chosen server's partition; with
 * legacy (tests: a protocol-1 client) the hello goes to the service
 * partition, where every server reads it. */
static int open_server_writers(fvc_client *c, int legacy, fv_error *err)
{
    char part[FVW_PARTITION_LEN];
    fvw_server_partition(c->server_id, part);
    dds_entity_t pub = fvw_publisher(c->participant, part);
    if (pub < 0)
        return fvc_dds_fail(err, pub, "publisher in the server partition");
    dds_entity_t pub_hello = legacy ? fvw_publisher(c->participant, fvw_service()) : pub;
    dds_qos_t *qreq = fvw_qos_request(), *qpres = fvw_qos_presence();
    c->w_open = dds_create_writer(pub, c->t_open, qreq, NULL);
    c->w_loads = dds_create_writer(pub, c->t_loads, qreq, NULL);
    c->w_close = dds_create_writer(pub, c->t_close, qreq, NULL);
    c->w_gaf = dds_create_writer(pub, c->t_gaf, qreq, NULL);
    /* Keep the hello alive only as long as this process: no autodispose on
     * a crash is needed, the lease runs out by itself. */
    c->w_hello = pub_hello < 0 ? pub_hello : dds_create_writer(pub_hello, c->t_hello, qpres, NULL);
    dds_delete_qos(qreq);
    dds_delete_qos(qpres);
    dds_entity_t all[] = { c->w_open, c->w_loads, c->w_close, c->w_gaf, c->w_hello };
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (all[i] < 0)
            return fvc_dds_fail(err, all[i], "request writer creation");
    return FV_OK;
}

/* A new handle with its identity: the fixed (FLEXVLM_CLIENT_ID) or random
 * id, the name, a random session and seq base. */
static int new_client(const fvc_options *opts, fvc_client **out, fv_error *err)
{
    fvc_client *c = calloc(1, sizeof *c);
    if (!c)
        return fv_fail(err, FV_ERR_NOMEM, "client: out of memory");
    const char *fixed = getenv("FLEXVLM_CLIENT_ID");
    if (fixed && *fixed) {
        if (!fixed_id(fixed, c->id)) {
            free(c);
            return fv_fail(err, FV_ERR_INVALID, "FLEXVLM_CLIENT_ID: \"%.40s\" is not 32 hex digits", fixed);
        }
    } else if (!random_id(c->id)) {
        free(c);
        return fv_fail(err, FV_ERR_IO, "client id: no random source (getrandom, /dev/urandom)");
    }
    fvw_id_hex(c->id, c->hex);
    snprintf(c->name, sizeof c->name, "%s", opts->name ? opts->name : "client");
    /* A random session and seq base: replies meant for an earlier process
     * with the same (fixed) id can never match this one's requests. */
    uint64_t rnd[2] = { 0, 0 };
    if (getrandom(rnd, sizeof rnd, 0) != (ssize_t)sizeof rnd) {
        rnd[0] = (uint64_t)getpid() ^ (uint64_t)(fv_monotonic_seconds() * 1e9);
        rnd[1] = rnd[0] * 0x9e3779b97f4a7c15ULL;
    }
    c->session = rnd[0] | 1;
    c->next_seq = ((rnd[1] & 0x7fffffffULL) << 20) + 1;
    if (fixed && *fixed) {
        /* A fixed id outlives this process: a restart within the server's
         * lease would otherwise reuse seq 1, 2, ... and be handed the previous
         * session's replies (reply cache, transient-local reply history).
         * Start each session at a random 48-bit offset instead. */
        uint8_t r[16];
        if (random_id(r)) {
            uint64_t s48 = 0;
            for (int i = 0; i < 6; i++)
                s48 = (s48 << 8) | r[i];
            c->next_seq = s48 | 1;
        }
    }
    *out = c;
    return FV_OK;
}

/* The hello and the server's HelloReply (accepting or rejecting us). */
static int handshake(fvc_client *c, const fvc_options *opts, double deadline, double timeout, fv_error *err)
{
    flexvlm_ClientHello h;
    memset(&h, 0, sizeof h);
    memcpy(h.client_id, c->id, 16);
    h.protocol_version = opts->protocol_version ? opts->protocol_version : flexvlm_PROTOCOL_VERSION;
    h.name = c->name;
    h.pid = (long long)getpid();
    h.session = c->session;
    dds_return_t w = dds_write(c->w_hello, &h);
    if (w < 0)
        return fvc_dds_fail(err, w, "ClientHello write");
    flexvlm_HelloReply hr;
    memset(&hr, 0, sizeof hr);
    double left = deadline - fv_monotonic_seconds();
    int rc = fvc_wait_sample(c, c->r_hello_reply, &flexvlm_HelloReply_desc, &hr, accept_my_hello, c,
                             left > 0.1 ? left : 0.1);
    if (rc)
        return fv_fail(err, FV_ERR_IO, "handshake: no HelloReply within %.1f s", timeout);
    snprintf(c->server_id, sizeof c->server_id, "%s", hr.server_id ? hr.server_id : "");
    if (hr.status != 0)
        rc = fv_fail(err, hr.status < 100 ? hr.status : FV_ERR_INVALID, "handshake rejected by %s: %s",
                     c->server_id, hr.message ? hr.message : "");
    dds_sample_free(&hr, &flexvlm_HelloReply_desc, DDS_FREE_CONTENTS);
    return rc;
}

int fvc_connect(const fvc_options *opts, fvc_client **out, fv_error *err)
{
    *out = NULL;
    fvc_options def;
    if (!opts) {
        fvc_options_init(&def);
        opts = &def;
    }
    /* Every name that goes into a partition passes the one check
     * (fvw_name_check) before any DDS entity exists: FLEXVLM_SERVICE='*'
     * would otherwise reach the servers and clients of every service. */
    const char *wanted = opts->server && *opts->server ? opts->server : getenv("FLEXVLM_SERVER");
    if (fvw_service_check(err) ||
        (wanted && *wanted &&
         fvw_name_check(opts->server && *opts->server ? "server (fvc_options.server, --server)" : "FLEXVLM_SERVER",
                        wanted, 0, err)))
        return err->code;
    fvc_client *c = NULL;
    int rc = new_client(opts, &c, err);
    if (rc)
        return rc;
    dds_domainid_t dom;
    int drc = fvw_domain_id(opts->domain_id, "domain_id", &dom, err);
    if (drc) {
        free(c);
        return drc;
    }
    double timeout = opts->connect_timeout > 0 ? opts->connect_timeout : 10.0;
    double deadline = fv_monotonic_seconds() + timeout;

    rc = create_entities(c, dom, err);
    if (!rc)
        rc = fvc_choose_server(c, wanted && *wanted ? wanted : NULL, (int)dom, timeout, err);
    if (!rc)
        rc = open_server_writers(c, opts->legacy_hello, err);
    if (!rc)
        rc = handshake(c, opts, deadline, timeout, err);
    if (rc) {
        fvc_disconnect(c);
        return rc;
    }
    if (!wait_matched(c->w_open, deadline) || !wait_matched(c->w_loads, deadline) ||
        !wait_matched(c->w_close, deadline) || !wait_reader_matched(c->r_open_reply, deadline) ||
        !wait_reader_matched(c->r_loads_reply, deadline) || !wait_reader_matched(c->r_close_reply, deadline) ||
        !wait_matched(c->w_gaf, deadline) || !wait_reader_matched(c->r_gaf_reply, deadline)) {
        fvc_disconnect(c);
        return fv_fail(err, FV_ERR_IO, "server %s did not match the request writers within %.1f s",
                       c->server_id, timeout);
    }
    *out = c;
    return FV_OK;
}

void fvc_disconnect(fvc_client *c)
{
    if (!c)
        return;
    if (c->w_hello > 0) {
        flexvlm_ClientHello h;
        memset(&h, 0, sizeof h);
        memcpy(h.client_id, c->id, 16);
        h.name = c->name;
        dds_dispose(c->w_hello, &h);  /* the server frees our cases now */
    }
    if (c->participant > 0)
        dds_delete(c->participant);
    if (c->last_loads)
        flexvlm_LoadsRequest_free(c->last_loads, DDS_FREE_ALL);
    fvc_pending_free(c);
    free(c);
}
