/* Client records: identity, reply writers in the client's own partition, the
 * reply cache that answers repeated (client, seq) pairs and the set of
 * sequence numbers in flight (a retry of a request still being solved is
 * dropped: the original's reply is on its way). */
#include "server.h"
#include "log.h"

#include <stdlib.h>
#include <string.h>

fvs_client *fvs_client_find(fvs_server *s, const uint8_t id[16])
{
    /* A gone record may linger while its last job finishes; a client with
     * the same id after it is a different record. */
    for (fvs_client *c = s->clients; c; c = c->next)
        if (!c->gone && memcmp(c->id, id, 16) == 0)
            return c;
    return NULL;
}

static void cache_free(fvs_client *c)
{
    if (!c->cache)
        return;
    for (int i = 0; i < c->cache_size; i++)
        if (c->cache[i].reply)
            fvs_reply_free(c->cache[i].kind, c->cache[i].reply);
    free(c->cache);
    c->cache = NULL;
}

static void client_destroy(fvs_client *c)
{
    if (!c)
        return;
    if (c->publisher > 0)
        dds_delete(c->publisher);  /* and its writers */
    cache_free(c);
    free(c->inflight);
    free(c);
}

fvs_client *fvs_client_create(fvs_server *s, const uint8_t id[16], const char *name, int full, fv_error *err)
{
    fvs_client *c = calloc(1, sizeof *c);
    if (!c) {
        fv_fail(err, FV_ERR_NOMEM, "client record: out of memory");
        return NULL;
    }
    memcpy(c->id, id, 16);
    fvw_id_hex(id, c->hex);
    snprintf(c->name, sizeof c->name, "%s", name ? name : "");
    c->cache_size = full ? s->cfg.reply_cache : 0;
    c->cache = full ? calloc((size_t)c->cache_size, sizeof *c->cache) : NULL;
    c->inflight = full ? calloc((size_t)s->cfg.max_inflight, sizeof *c->inflight) : NULL;
    if (full && (!c->cache || !c->inflight)) {
        free(c->cache);
        free(c->inflight);
        free(c);
        fv_fail(err, FV_ERR_NOMEM, "client record: out of memory");
        return NULL;
    }
    char part[FVW_PARTITION_LEN];
    fvw_client_partition(id, part);
    c->publisher = fvw_publisher(s->participant, part);
    dds_qos_t *q = fvw_qos_reply();
    if (c->publisher > 0) {
        c->w_hello = dds_create_writer(c->publisher, s->t_hello_reply, q, NULL);
        for (int kind = 0; full && kind < FVS_JOB_KINDS; kind++) {
            const fvs_kind *k = fvs_kind_of((fvs_job_kind)kind);
            *fvs_entity_at(c, k->writer) = dds_create_writer(c->publisher, *fvs_entity_at(s, k->reply_topic), q, NULL);
        }
    }
    dds_delete_qos(q);
    int failed = c->publisher < 0 || c->w_hello < 0;
    for (int kind = 0; kind < FVS_JOB_KINDS; kind++)
        failed |= fvs_reply_writer(c, (fvs_job_kind)kind) < 0;
    if (failed) {
        fv_fail(err, FV_ERR_EXTERNAL, "dds: reply writers for client %s could not be created", c->hex);
        if (c->publisher > 0)
            dds_delete(c->publisher);
        free(c->cache);
        free(c->inflight);
        free(c);
        return NULL;
    }
    c->refs = 1; /* the registry's */
    return c;
}

void fvs_client_ref(fvs_client *c) { c->refs++; }

void fvs_client_unref(fvs_server *s, fvs_client *c, fvs_client **graveyard)
{
    if (--c->refs > 0)
        return;
    for (fvs_client **pp = &s->clients; *pp; pp = &(*pp)->next)
        if (*pp == c) {
            *pp = c->next;
            s->n_clients--;
            break;
        }
    cache_free(c);
    c->next = *graveyard;
    *graveyard = c;
}

static void destroy_list(fvs_client *list)
{
    while (list) {
        fvs_client *n = list->next;
        client_destroy(list);
        list = n;
    }
}

void fvs_client_bury(fvs_server *s, fvs_client *list)
{
    if (!list)
        return;
    pthread_mutex_lock(&s->lock);
    if (s->reaper_running) {
        fvs_client *tail = list;
        while (tail->next)
            tail = tail->next;
        tail->next = s->reap_list;
        s->reap_list = list;
        pthread_cond_signal(&s->reap_wake);
        list = NULL;
    }
    pthread_mutex_unlock(&s->lock);
    destroy_list(list);
}

static void *reaper_main(void *arg)
{
    fvs_server *s = arg;
    pthread_mutex_lock(&s->lock);
    for (;;) {
        while (!s->reap_list && !s->reaper_stop)
            pthread_cond_wait(&s->reap_wake, &s->lock);
        fvs_client *list = s->reap_list;
        s->reap_list = NULL;
        int stop = s->reaper_stop;
        pthread_mutex_unlock(&s->lock);
        destroy_list(list);
        pthread_mutex_lock(&s->lock);
        if (stop && !s->reap_list)
            break;
    }
    pthread_mutex_unlock(&s->lock);
    return NULL;
}

int fvs_reaper_start(fvs_server *s, fv_error *err)
{
    pthread_cond_init(&s->reap_wake, NULL);
    if (pthread_create(&s->reaper, NULL, reaper_main, s) != 0)
        return fv_fail(err, FV_ERR_EXTERNAL, "reaper thread could not be started");
    s->reaper_running = 1;
    return FV_OK;
}

void fvs_reaper_stop(fvs_server *s)
{
    if (!s->reaper_running)
        return;
    pthread_mutex_lock(&s->lock);
    s->reaper_stop = 1;
    pthread_cond_signal(&s->reap_wake);
    pthread_mutex_unlock(&s->lock);
    pthread_join(s->reaper, NULL);
    s->reaper_running = 0;
    pthread_cond_destroy(&s->reap_wake);
}

int fvs_client_inflight_has(const fvs_client *c, uint64_t seq)
{
    for (int i = 0; i < c->n_inflight; i++)
        if (c->inflight[i] == seq)
            return 1;
    return 0;
}

int fvs_client_inflight_add(fvs_server *s, fvs_client *c, uint64_t seq)
{
    if (c->n_inflight >= s->cfg.max_inflight)
        return 0;
    c->inflight[c->n_inflight++] = seq;
    return 1;
}

void fvs_client_inflight_remove(fvs_client *c, uint64_t seq)
{
    for (int i = 0; i < c->n_inflight; i++)
        if (c->inflight[i] == seq) {
            c->inflight[i] = c->inflight[--c->n_inflight];
            return;
        }
}

const fvs_cached_reply *fvs_client_cache_find(const fvs_client *c, uint64_t seq)
{
    if (!c->cache)
        return NULL;
    /* The ring is small (reply_cache entries); a linear scan is enough. */
    for (int i = 0; i < c->cache_size; i++)
        if (c->cache[i].reply && c->cache[i].seq == seq)
            return &c->cache[i];
    return NULL;
}

void fvs_client_cache_put(fvs_server *s, fvs_client *c, uint64_t seq, fvs_job_kind kind, void *reply)
{
    if (!c->cache || c->gone) {
        fvs_reply_free(kind, reply);
        return;
    }
    fvs_cached_reply *e = &c->cache[c->cache_next];
    if (e->reply)
        fvs_reply_free(e->kind, e->reply);
    e->seq = seq;
    e->kind = kind;
    e->reply = reply;
    c->cache_next = (c->cache_next + 1) % c->cache_size;
    (void)s;
}
