/* The server's DDS entities that all clients share: participant, topics,
 * request readers, hello reader, status writer and the waitset the
 * dispatcher sleeps on. Per-client reply writers live in clients.c. */
#include "server.h"
#include "log.h"
#include "flexvlm/clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int dds_check(dds_entity_t e, const char *what, fv_error *err)
{
    if (e < 0)
        return fv_fail(err, FV_ERR_EXTERNAL, "dds: %s failed: %s", what, dds_strretcode(e));
    return FV_OK;
}

/* The domain (with the configured DDS XML) and the participant. */
static int open_participant(fvs_server *s, fv_error *err)
{
    dds_domainid_t dom;
    if (fvw_domain_id(s->cfg.domain_id, "domain_id (--domain)", &dom, err))
        return err->code;
    if (s->cfg.dds_config[0]) {
        if (dom == DDS_DOMAIN_DEFAULT)
            dom = 0;
        s->domain = dds_create_domain(dom, s->cfg.dds_config);
        if (dds_check(s->domain, "create_domain (dds_config)", err))
            return err->code;
    }
    s->participant = dds_create_participant(dom, NULL, NULL);
    if (s->participant < 0)
        return fvw_participant_error(dom, s->participant, err);
    dds_get_domainid(s->participant, &s->domain_id);
    return FV_OK;
}

/* Every topic of the protocol, each with its QoS. */
static int create_topics(fvs_server *s, fv_error *err)
{
    struct topic { dds_entity_t *t; const dds_topic_descriptor_t *d; const char *name; dds_qos_t *(*qos)(void); };
    /* the hellos, each job kind's request and reply (from its row of
     * kinds.c, in kind order), then the presence topics */
    struct topic topics[2 + 2 * FVS_JOB_KINDS + 2] = {
        { &s->t_hello, &flexvlm_ClientHello_desc, FVW_TOPIC_HELLO, fvw_qos_presence },
        { &s->t_hello_reply, &flexvlm_HelloReply_desc, FVW_TOPIC_HELLO_REPLY, fvw_qos_reply },
    };
    size_t n = 2;
    for (int kind = 0; kind < FVS_JOB_KINDS; kind++) {
        const fvs_kind *k = fvs_kind_of((fvs_job_kind)kind);
        topics[n++] = (struct topic){fvs_entity_at(s, k->request_topic), k->request_type, k->request_topic_name,
                                     fvw_qos_request};
        topics[n++] = (struct topic){fvs_entity_at(s, k->reply_topic), k->reply_type, k->reply_topic_name,
                                     fvw_qos_reply};
    }
    topics[n++] = (struct topic){&s->t_status, &flexvlm_ServerStatus_desc, FVW_TOPIC_STATUS, fvw_qos_presence};
    topics[n++] = (struct topic){&s->t_peers, &flexvlm_ServerPeers_desc, FVW_TOPIC_PEERS, fvw_qos_presence};
    for (size_t i = 0; i < n; i++) {
        dds_qos_t *q = topics[i].qos();
        *topics[i].t = dds_create_topic(s->participant, topics[i].d, topics[i].name, q, NULL);
        dds_delete_qos(q);
        int rc = dds_check(*topics[i].t, topics[i].name, err);
        if (rc)
            return rc;
    }
    return FV_OK;
}

/* Readers of the requests and hellos, status and peers endpoints, and the
 * origin (host:pid) reader. */
static int create_endpoints(fvs_server *s, fv_error *err)
{
    dds_entity_t p = s->participant;
    /* Hellos and requests addressed to this server (its own partition: the
     * pool's addressing); the service partition for what every member
     * shares (status, peers) and for the hellos of protocol-1 clients, which
     * are only answered with STATUS_VERSION. */
    fvw_server_partition(s->cfg.server_id, s->request_partition);
    dds_entity_t sub_mine = fvw_subscriber(p, s->request_partition);
    dds_entity_t sub = fvw_subscriber(p, fvw_service()), pub = fvw_publisher(p, fvw_service());
    if (dds_check(sub_mine, "subscriber (server partition)", err) || dds_check(sub, "subscriber (service partition)", err) ||
        dds_check(pub, "publisher (service partition)", err))
        return err->code;
    dds_qos_t *qreq = fvw_qos_request(), *qpres = fvw_qos_presence();
    for (int kind = 0; kind < FVS_JOB_KINDS; kind++) {
        const fvs_kind *k = fvs_kind_of((fvs_job_kind)kind);
        *fvs_entity_at(s, k->reader) = dds_create_reader(sub_mine, *fvs_entity_at(s, k->request_topic), qreq, NULL);
    }
    s->r_hello = dds_create_reader(sub_mine, s->t_hello, qpres, NULL);
    s->r_hello_legacy = dds_create_reader(sub, s->t_hello, qpres, NULL);
    s->r_status = dds_create_reader(sub, s->t_status, qpres, NULL);
    /* No auto-dispose: a server that stops (or a duplicate id that stops
     * itself) must not dispose an instance another live writer of the same
     * key still holds; readers see NOT_ALIVE_NO_WRITERS when the last goes. */
    dds_qset_writer_data_lifecycle(qpres, false);
    s->w_status = dds_create_writer(pub, s->t_status, qpres, NULL);
    s->w_peers = dds_create_writer(pub, s->t_peers, qpres, NULL);
    dds_delete_qos(qreq);
    dds_delete_qos(qpres);
    for (int kind = 0; kind < FVS_JOB_KINDS; kind++) {
        char what[64];
        snprintf(what, sizeof what, "reader %s", fvs_kind_of((fvs_job_kind)kind)->request_name);
        if (dds_check(fvs_request_reader(s, (fvs_job_kind)kind), what, err))
            return err->code;
    }
    if (dds_check(s->r_hello, "reader ClientHello", err) ||
        dds_check(s->r_hello_legacy, "reader ClientHello (service partition)", err) ||
        dds_check(s->r_status, "reader ServerStatus", err) || dds_check(s->w_status, "writer ServerStatus", err) ||
        dds_check(s->w_peers, "writer ServerPeers", err))
        return err->code;
    dds_get_instance_handle(s->w_status, &s->own_status_writer);
    if (fvs_origin_open(s, err))
        return err->code;
    return FV_OK;
}

/* One waitset over every reader and the wake-up guard condition. */
static int create_waitset(fvs_server *s, fv_error *err)
{
    dds_entity_t p = s->participant;
    s->waitset = dds_create_waitset(p);
    s->gc_wake = dds_create_guardcondition(p);
    if (dds_check(s->waitset, "waitset", err) || dds_check(s->gc_wake, "guard condition", err))
        return err->code;
    dds_entity_t readers[FVS_JOB_KINDS + 3];
    size_t n_readers = 0;
    readers[n_readers++] = s->r_hello;
    for (int kind = 0; kind < FVS_JOB_KINDS; kind++)
        readers[n_readers++] = fvs_request_reader(s, (fvs_job_kind)kind);
    readers[n_readers++] = s->r_hello_legacy;
    readers[n_readers++] = s->r_status;
    for (size_t i = 0; i < n_readers; i++) {
        dds_entity_t rc_ = dds_create_readcondition(readers[i], DDS_ANY_STATE);
        if (dds_check(rc_, "read condition", err))
            return err->code;
        dds_return_t r = dds_waitset_attach(s->waitset, rc_, readers[i]);
        if (r < 0)
            return fv_fail(err, FV_ERR_EXTERNAL, "dds: waitset_attach: %s", dds_strretcode(r));
    }
    dds_return_t r = dds_waitset_attach(s->waitset, s->gc_wake, 0);
    if (r < 0)
        return fv_fail(err, FV_ERR_EXTERNAL, "dds: waitset_attach: %s", dds_strretcode(r));
    return FV_OK;
}


int fvs_dds_open(fvs_server *s, fv_error *err)
{
    int rc;
    if ((rc = open_participant(s, err)) || (rc = create_topics(s, err)) || (rc = create_endpoints(s, err)) ||
        (rc = create_waitset(s, err)))
        return rc;
    return FV_OK;
}

void fvs_dds_close(fvs_server *s)
{
    if (s->w_status > 0) {
        flexvlm_ServerStatus st;
        memset(&st, 0, sizeof st);
        st.server_id = s->cfg.server_id;
        dds_unregister_instance(s->w_status, &st);
    }
    if (s->w_peers > 0) {
        flexvlm_ServerPeers pe;
        memset(&pe, 0, sizeof pe);
        pe.server_id = s->cfg.server_id;
        dds_unregister_instance(s->w_peers, &pe);
    }
    if (s->participant > 0)
        dds_delete(s->participant);
    if (s->domain > 0)
        dds_delete(s->domain);
    s->participant = s->domain = 0;
}

void fvs_publish_status(fvs_server *s)
{
    flexvlm_ServerStatus st;
    memset(&st, 0, sizeof st);
    st.server_id = s->cfg.server_id;
    st.version = FLEXVLM_VERSION_STRING;
    st.protocol_version = flexvlm_PROTOCOL_VERSION;
    pthread_mutex_lock(&s->lock);
    st.workers = s->n_threads;
    st.busy_workers = s->busy_workers;
    long queued = 0;
    for (fvs_case *c = s->cases; c; c = c->next)
        for (fvs_job *j = c->head; j; j = j->next)
            queued++;
    st.queued = (int32_t)queued;
    int clients = 0;
    for (fvs_client *c = s->clients; c; c = c->next)
        clients += c->accepted && !c->gone;
    st.clients = clients;
    st.cases = s->n_cases;
    st.requests = s->count.requests;
    st.solves = s->count.solves;
    st.cache_hits = s->count.cache_hits;
    st.evictions = s->count.evictions;
    st.cache_bytes = s->cache_bytes;
    st.cache_budget = (uint64_t)s->cfg.cache_budget_bytes;
    pthread_mutex_unlock(&s->lock);
    st.uptime = fv_monotonic_seconds() - s->t_start;
    dds_return_t r = dds_write(s->w_status, &st);
    if (r < 0)
        fvs_log(FVS_LOG_WARN, "ServerStatus write failed: %s", dds_strretcode(r));
}
