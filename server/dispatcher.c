/* The dispatcher thread (the main thread): waits on the DDS readers, takes
 * every sample, validates what can be checked without a case's solver
 * (handshake, limits, sizes, known case, owner), answers repeated sequence
 * numbers from the reply cache and queues the rest on their case. It never
 * solves, so a slow factorisation never delays the intake of requests. It also
 * follows client liveliness and publishes ServerStatus. */
#include "server.h"
#include "log.h"
#include "flexvlm/clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- Clients: handshake and liveliness ----------------------------------- */

static void send_hello_reply(fvs_client *c, int status, const char *msg, const char *server_id)
{
    flexvlm_HelloReply r;
    memset(&r, 0, sizeof r);
    memcpy(r.client_id, c->id, 16);
    r.session = c->session;  /* a restarted client must not take its predecessor's answer */
    r.status = status;
    r.message = (char *)msg;
    r.protocol_version = flexvlm_PROTOCOL_VERSION;
    r.server_id = (char *)server_id;
    dds_return_t rc = dds_write(c->w_hello, &r);
    if (rc < 0)
        fvs_log(FVS_LOG_WARN, "client %.8s: HelloReply write failed: %s", c->hex, dds_strretcode(rc));
}

static void on_client_gone(fvs_server *s, dds_instance_handle_t ih, const uint8_t *id);

/* The participant of the writer of a sample taken from rd. */
static int writer_participant(dds_entity_t rd, dds_instance_handle_t pub, dds_guid_t *out)
{
    dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(rd, pub);
    if (!ep)
        return 0;
    *out = ep->participant_key;
    dds_builtintopic_free_endpoint(ep);
    return 1;
}

typedef struct {
    int accepted, rejected;  /* records of accepted clients, and kept only to deliver a rejection */
    int process, host;       /* accepted clients of the hello's process and host */
} client_counts;

/* (lock held) */
static void count_clients(fvs_server *s, const fvs_origin *o, client_counts *n)
{
    memset(n, 0, sizeof *n);
    for (fvs_client *k = s->clients; k; k = k->next)
        if (!k->gone) {
            n->accepted += k->accepted;
            n->rejected += !k->accepted;
            n->process += k->accepted && !strcmp(k->origin.process, o->process);
            n->host += k->accepted && !strcmp(k->origin.host, o->host);
        }
}

/* A hello is judged before anything is allocated for it: a rejected client
 * gets a light record (one HelloReply writer) that is reaped after
 * FVS_REJECT_LINGER_SEC, and at most FVS_MAX_REJECTED of those exist, so a
 * flood of hellos with fresh ids costs bounded memory and no more. legacy:
 * the hello came in the service partition, where protocol-1 clients write
 * it (ours address one server). */
static void on_hello(fvs_server *s, const flexvlm_ClientHello *h, dds_instance_handle_t ih,
                     dds_instance_handle_t pub, int legacy)
{
    dds_entity_t rd = legacy ? s->r_hello_legacy : s->r_hello;
    pthread_mutex_lock(&s->lock);
    fvs_client *c = fvs_client_find(s, h->client_id);
    int same = c && c->session == h->session, restarted = c && !same;
    pthread_mutex_unlock(&s->lock);
    if (same)
        return;  /* the same hello again (a second sample of its instance): answered already */
    if (restarted) {
        /* Same id, new connection (a restarted client with a fixed id): the
         * old one is gone even though the hello instance never lost its
         * writer. */
        fvs_log(FVS_LOG_INFO, "client %.8s reconnected with a new session", c->hex);
        on_client_gone(s, 0, h->client_id);
    }
    char hex[33], msg[640];
    fvw_id_hex(h->client_id, hex);
    int status = FV_OK;
    fvs_origin origin;
    int known_writer = fvs_origin_of(s, rd, pub, &origin);
    client_counts n;
    pthread_mutex_lock(&s->lock);
    count_clients(s, &origin, &n);
    pthread_mutex_unlock(&s->lock);
    int accepted = n.accepted, rejected = n.rejected;
    if (h->protocol_version != flexvlm_PROTOCOL_VERSION) {
        status = flexvlm_STATUS_VERSION;
        snprintf(msg, sizeof msg,
                 "protocol version mismatch: client speaks %u, server %s speaks %u; upgrade the %s",
                 h->protocol_version, s->cfg.server_id, flexvlm_PROTOCOL_VERSION,
                 h->protocol_version < flexvlm_PROTOCOL_VERSION ? "client" : "server");
    } else if (legacy) {
        status = flexvlm_STATUS_VERSION;
        snprintf(msg, sizeof msg, "server %s: protocol %u hellos are addressed to one server (its partition %s)",
                 s->cfg.server_id, flexvlm_PROTOCOL_VERSION, s->request_partition);
    } else if (!known_writer) {
        /* Requests are checked against the participant that said hello;
         * without it any participant could use this client's id. */
        status = flexvlm_STATUS_HANDSHAKE;
        snprintf(msg, sizeof msg, "server %s: the participant that wrote this hello is not known (discovery)",
                 s->cfg.server_id);
    } else if (accepted >= s->cfg.max_clients) {
        status = FV_ERR_LIMIT;
        snprintf(msg, sizeof msg, "server %s already serves max_clients = %d clients", s->cfg.server_id,
                 s->cfg.max_clients);
    } else if (n.process >= s->cfg.max_clients_per_process) {
        /* One program connecting again and again must not take every slot
         * (issue 23): other processes still get theirs. */
        status = FV_ERR_LIMIT;
        snprintf(msg, sizeof msg,
                 "server %s already serves max_clients_per_process = %d clients of your process (%s); "
                 "disconnect one, or another process may connect", s->cfg.server_id,
                 s->cfg.max_clients_per_process, origin.process);
    } else if (s->cfg.max_clients_per_host > 0 && n.host >= s->cfg.max_clients_per_host) {
        status = FV_ERR_LIMIT;
        snprintf(msg, sizeof msg, "server %s already serves max_clients_per_host = %d clients of host %s",
                 s->cfg.server_id, s->cfg.max_clients_per_host, origin.host);
    } else {
        snprintf(msg, sizeof msg, "welcome %s", h->name ? h->name : "");
    }
    if (status != FV_OK && rejected >= FVS_MAX_REJECTED) {
        double now = fv_monotonic_seconds();
        s->count.hellos_dropped++;
        if (now - s->t_flood_log >= 1.0) {
            s->t_flood_log = now;
            fvs_log(FVS_LOG_WARN,
                    "hello flood: %d rejected clients are waiting to be reaped; hello of %.8s dropped without a "
                    "reply (%llu dropped so far)", rejected, hex, (unsigned long long)s->count.hellos_dropped);
        }
        return;
    }
    fv_error err;
    c = fvs_client_create(s, h->client_id, h->name, status == FV_OK, &err);
    if (!c) {
        fvs_log(FVS_LOG_ERROR, "%s", err.msg);
        return;
    }
    c->hello_ih = ih;
    c->session = h->session;
    c->has_participant = known_writer;
    if (known_writer)
        c->participant = origin.participant;
    c->origin = origin;
    c->accepted = status == FV_OK;
    c->reap_at = c->accepted ? 0 : fv_monotonic_seconds() + FVS_REJECT_LINGER_SEC;
    pthread_mutex_lock(&s->lock);
    c->next = s->clients;
    s->clients = c;
    s->n_clients++;
    pthread_mutex_unlock(&s->lock);
    fvs_log(status ? FVS_LOG_WARN : FVS_LOG_INFO, "hello client=%.8s name=%s pid=%lld from=%s version=%u status=%d%s%s",
            c->hex, h->name ? h->name : "", (long long)h->pid, origin.process, h->protocol_version, status,
            status ? " error: " : "", status ? msg : "");
    send_hello_reply(c, status, msg, s->cfg.server_id);
    if (c->accepted)
        s->status_dirty = 1;  /* placement reads our client count: publish it now */
}

/* Rejected records have delivered their answer by now (lock NOT held). */
static void reap_rejected(fvs_server *s)
{
    double now = fv_monotonic_seconds();
    for (;;) {
        uint8_t id[16];
        int found = 0;
        pthread_mutex_lock(&s->lock);
        for (fvs_client *k = s->clients; k; k = k->next)
            if (!k->gone && !k->accepted && k->reap_at > 0 && now >= k->reap_at) {
                memcpy(id, k->id, 16);
                found = 1;
                break;
            }
        pthread_mutex_unlock(&s->lock);
        if (!found)
            return;
        on_client_gone(s, 0, id);
    }
}

/* The client's hello instance lost its writer (process died, lease expired)
 * or was disposed (clean disconnect): free its cases. Busy cases are freed by
 * their worker when the running job ends. */
static void on_client_gone(fvs_server *s, dds_instance_handle_t ih, const uint8_t *id)
{
    fvs_client *graveyard = NULL;
    pthread_mutex_lock(&s->lock);
    fvs_client *c = NULL;
    for (fvs_client *k = s->clients; k; k = k->next)
        if (!k->gone && ((ih && k->hello_ih == ih) || (id && memcmp(k->id, id, 16) == 0))) {
            c = k;
            break;
        }
    if (!c || c->gone) {
        pthread_mutex_unlock(&s->lock);
        return;
    }
    c->gone = 1;
    int freed = 0;
    fvs_case *next;
    for (fvs_case *cs = s->cases; cs; cs = next) {
        next = cs->next;
        if (cs->owner != c)
            continue;
        cs->doomed = 1;
        cs->doomed_why = "the client is gone";
        freed++;
        if (!cs->busy) {
            fvs_case_unlink(s, cs, &graveyard);
            fvs_case_free(cs);
        }
    }
    if (c->accepted) {
        fvs_log(FVS_LOG_INFO, "gone  client=%.8s name=%s cases freed=%d", c->hex, c->name, freed);
        s->status_dirty = 1;
    } else {
        fvs_log(FVS_LOG_DEBUG, "reaped rejected client=%.8s name=%s", c->hex, c->name);
    }
    fvs_client_unref(s, c, &graveyard);  /* the registry's reference */
    pthread_mutex_unlock(&s->lock);
    fvs_answer_dropped(s);  /* to a gone client: not written, but the records are released */
    fvs_client_bury(s, graveyard);
}

static void take_hellos(fvs_server *s, int legacy)
{
    dds_entity_t rd = legacy ? s->r_hello_legacy : s->r_hello;
    for (;;) {
        void *buf[1] = { NULL };
        dds_sample_info_t info;
        dds_return_t n = dds_take(rd, buf, &info, 1, 1);
        if (n <= 0)
            return;
        const flexvlm_ClientHello *h = buf[0];
        if (info.valid_data && info.instance_state == DDS_IST_ALIVE)
            on_hello(s, h, info.instance_handle, info.publication_handle, legacy);
        else if (info.instance_state != DDS_IST_ALIVE)
            on_client_gone(s, info.instance_handle, info.valid_data ? h->client_id : NULL);
        dds_return_loan(rd, buf, n);
    }
}

/* ---- Requests ----------------------------------------------------------- */

typedef struct {
    const uint8_t *client_id;
    uint64_t seq, handle;
    size_t payload_bytes;
    dds_entity_t reader;          /* the request came from here... */
    dds_instance_handle_t pub;    /* ...written by this writer */
    double t_taken;               /* set by on_request */
} request_head;

/* 1 if the request's writer belongs to the participant that made the
 * client's handshake (lock held). */
static int sender_is_client(fvs_client *c, fvs_job_kind kind, const request_head *h)
{
    if (!c->has_participant)
        return 0;  /* no participant to compare with: an unverifiable claim (hellos without one are refused) */
    if (c->verified_pub[kind] == h->pub)
        return 1;
    dds_guid_t p;
    if (!writer_participant(h->reader, h->pub, &p) || memcmp(&p, &c->participant, sizeof p) != 0)
        return 0;
    c->verified_pub[kind] = h->pub;
    return 1;
}

/* Token bucket: max_request_rate tokens per second, at most one second's
 * worth saved up (lock held). */
static int within_rate(fvs_server *s, fvs_client *c, double now)
{
    double rate = s->cfg.max_request_rate;
    if (rate <= 0)
        return 1;
    if (c->rate_time == 0) {
        c->rate_tokens = rate;
    } else {
        c->rate_tokens += (now - c->rate_time) * rate;
        if (c->rate_tokens > rate)
            c->rate_tokens = rate;
    }
    c->rate_time = now;
    if (c->rate_tokens < 1.0)
        return 0;
    c->rate_tokens -= 1.0;
    return 1;
}

/* Checks common to every request; on success returns the client with a
 * reference taken (lock held by caller), else replies and returns NULL. */
static fvs_client *admit(fvs_server *s, fvs_job_kind kind, const request_head *h, int *cached, int *limited)
{
    *cached = *limited = 0;
    fvs_client *c = fvs_client_find(s, h->client_id);
    if (!c || c->gone) {
        char hex[33];
        fvw_id_hex(h->client_id, hex);
        fvs_log(FVS_LOG_WARN, "request from unknown client %.8s seq=%llu dropped (no ClientHello)", hex,
                (unsigned long long)h->seq);
        return NULL;
    }
    if (!sender_is_client(c, kind, h)) {
        fvs_log(FVS_LOG_WARN, "request claiming client %.8s seq=%llu from another participant dropped", c->hex,
                (unsigned long long)h->seq);
        s->count.errors++;
        return NULL;
    }
    if (!c->accepted) {
        /* Its rejection was answered in the HelloReply; the record has no
         * reply writers for requests. */
        fvs_log(FVS_LOG_DEBUG, "request from rejected client %.8s seq=%llu dropped", c->hex,
                (unsigned long long)h->seq);
        return NULL;
    }
    /* The rate limit comes before the reply cache: a tiny resend of one seq
     * must not buy unlimited multi-MB cached replies. */
    if (!within_rate(s, c, h->t_taken)) {
        *limited = 1;
        fvs_client_ref(c);
        return c;
    }
    const fvs_cached_reply *hit = fvs_client_cache_find(c, h->seq);
    if (hit && hit->kind == kind) {
        size_t from_cache = fvs_kind_of(kind)->reply_from_cache;
        if (from_cache)
            *(bool *)((char *)hit->reply + from_cache) = true;
        dds_write(fvs_reply_writer(c, kind), hit->reply);
        s->count.cache_hits++;
        *cached = 1;
        fvs_log(FVS_LOG_INFO, "cache client=%.8s seq=%llu answered from the reply cache", c->hex,
                (unsigned long long)h->seq);
        return NULL;
    }
    if (fvs_client_inflight_has(c, h->seq)) {
        fvs_log(FVS_LOG_DEBUG, "client %.8s seq=%llu: retry of a request in progress, dropped", c->hex,
                (unsigned long long)h->seq);
        *cached = 1;
        return NULL;
    }
    fvs_client_ref(c);
    return c;
}

static void reject(fvs_server *s, fvs_client *c, fvs_job_kind kind, const request_head *h, int status,
                   const char *msg, int transient)
{
    fvs_log(FVS_LOG_INFO, "%-5s client=%.8s seq=%llu case=%016llx status=%d error: %s", fvs_kind_name(kind), c->hex,
            (unsigned long long)h->seq, (unsigned long long)h->handle, status, msg);
    fvs_reply_error_opt(s, c, kind, h->seq, h->handle, status, msg, !transient);
    fvs_client *graveyard = NULL;
    pthread_mutex_lock(&s->lock);
    s->count.errors++;
    fvs_client_unref(s, c, &graveyard);
    pthread_mutex_unlock(&s->lock);
    fvs_client_bury(s, graveyard);
}

static void on_request(fvs_server *s, fvs_job_kind kind, void *sample, const request_head *h)
{
    double t_taken = fv_monotonic_seconds();
    char msg[FV_ERROR_MSG_LEN];
    int status = FV_OK, cached, limited;
    size_t limit = s->cfg.max_message_bytes;
    request_head hh = *h;
    hh.t_taken = t_taken;
    h = &hh;
    const fvs_kind *k = fvs_kind_of(kind);
    pthread_mutex_lock(&s->lock);
    s->count.requests++;
    fvs_client *c = admit(s, kind, h, &cached, &limited);
    if (!c) {
        pthread_mutex_unlock(&s->lock);
        fvs_request_free(kind, sample);
        return;
    }
    fvs_case *cs = NULL;
    int transient = 0;
    if (limited) {
        transient = 1;
        status = FV_ERR_LIMIT;
        snprintf(msg, sizeof msg, "client %.8s exceeds max_request_rate = %g requests/s", c->hex,
                 s->cfg.max_request_rate);
    } else if (h->payload_bytes > limit) {
        status = FV_ERR_LIMIT;
        snprintf(msg, sizeof msg, "%s: %zu bytes exceed the server limit max_message_kb = %g",
                 k->payload, h->payload_bytes, s->cfg.max_message_kb);
    } else if (k->opens_case) {
        if (c->n_cases >= s->cfg.max_cases_per_client) {
            status = FV_ERR_LIMIT;
            snprintf(msg, sizeof msg, "client %.8s already holds max_cases_per_client = %d cases", c->hex,
                     s->cfg.max_cases_per_client);
        } else if (!(cs = fvs_case_new(s, c))) {
            status = FV_ERR_NOMEM;
            snprintf(msg, sizeof msg, "case registry: out of memory");
        }
    } else {
        cs = fvs_case_find(s, h->handle);
        if (!cs || cs->owner != c) {
            status = flexvlm_STATUS_UNKNOWN_CASE;
            if ((h->handle >> 48) != (s->handle_epoch >> 48))
                snprintf(msg, sizeof msg,
                         "case_handle %016llx: unknown case, issued by another server instance "
                         "(server restarted?): open the case again", (unsigned long long)h->handle);
            else
                snprintf(msg, sizeof msg, "case_handle %016llx: unknown case (never opened, closed, or not yours)",
                         (unsigned long long)h->handle);
            cs = NULL;
        }
    }
    if (!status && !fvs_client_inflight_add(s, c, h->seq)) {
        status = FV_ERR_LIMIT;
        transient = 1;
        snprintf(msg, sizeof msg, "client %.8s has max_inflight = %d requests outstanding", c->hex,
                 s->cfg.max_inflight);
        if (k->opens_case && cs) {
            cs->doomed = 1;
            fvs_case_unlink(s, cs, NULL);  /* owner still referenced: no graveyard */
            fvs_case_free(cs);
        }
        cs = NULL;
    }
    if (status) {
        pthread_mutex_unlock(&s->lock);
        fvs_request_free(kind, sample);
        reject(s, c, kind, h, status, msg, transient);
        return;
    }
    fvs_job *j = calloc(1, sizeof *j);
    if (!j) {
        fvs_client_inflight_remove(c, h->seq);
        pthread_mutex_unlock(&s->lock);
        fvs_request_free(kind, sample);
        reject(s, c, kind, h, FV_ERR_NOMEM, "job: out of memory", 1);
        return;
    }
    j->kind = kind;
    j->client = c;  /* admit() took the reference */
    j->seq = h->seq;
    j->request = sample;
    j->t_taken = t_taken;
    fvs_case_push(s, cs, j);
    pthread_mutex_unlock(&s->lock);
}

/* The kind's table row says where a request keeps its client id, seq, case
 * handle and payload. */
static void take_requests(fvs_server *s, fvs_job_kind kind)
{
    const fvs_kind *k = fvs_kind_of(kind);
    dds_entity_t rd = fvs_request_reader(s, kind);
    for (;;) {
        char *sample = fvs_request_alloc(kind);
        if (!sample)
            return;
        void *buf[1] = { sample };
        dds_sample_info_t info;
        dds_return_t n = dds_take(rd, buf, &info, 1, 1);
        if (n <= 0 || !info.valid_data) {
            fvs_request_free(kind, sample);
            if (n <= 0)
                return;
            continue;
        }
        request_head h = { (const uint8_t *)(sample + k->request_client), *(const uint64_t *)(sample + k->request_seq),
                           k->request_handle ? *(const uint64_t *)(sample + k->request_handle) : 0,
                           k->payload_bytes ? k->payload_bytes(sample) : 0, rd, info.publication_handle, 0 };
        on_request(s, kind, sample, &h);
    }
}

void fvs_dispatch(fvs_server *s, volatile sig_atomic_t *stop_flag)
{
    double period = 1e-3 * s->cfg.status_period_ms, next_status = 0, last_status = 0;
    while (!*stop_flag) {
        /* Short waits so that a signal (which only sets *stop_flag) is seen. */
        dds_waitset_wait(s->waitset, NULL, 0, DDS_MSECS(100));
        bool woken = false;
        dds_read_guardcondition(s->gc_wake, &woken);
        if (woken)
            dds_take_guardcondition(s->gc_wake, &woken);
        take_hellos(s, 0);
        take_hellos(s, 1);
        for (int kind = 0; kind < FVS_JOB_KINDS; kind++)
            take_requests(s, (fvs_job_kind)kind);
        fvs_pool_take(s);
        fvs_origin_forget(s);
        if (s->duplicate_id)
            break;
        reap_rejected(s);
        double now = fv_monotonic_seconds();
        /* Changes (a case opened or freed) are published promptly, but at
         * most every 50 ms so that a busy server does not flood monitors; a
         * client joining or leaving at once, because clients choose their
         * server by this count. */
        if (s->status_dirty || (woken && now - last_status >= 0.05) || now >= next_status) {
            s->status_dirty = 0;
            fvs_publish_status(s);
            last_status = now;
            next_status = now + period;
            fvs_pool_publish(s);
        } else if (s->peers_changed) {
            fvs_pool_publish(s);
        }
    }
}
