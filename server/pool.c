/* The pool: the other servers of this service as their ServerStatus shows
 * them. Each server logs who joins and who goes and publishes the list in
 * ServerPeers, so that an operator sees the pool from any member. A second
 * live server with our own id would read the same request partition and
 * solve every request twice: the younger of the two stops. Runs on the
 * dispatcher thread only, so the list needs no lock. */
#include "server.h"
#include "log.h"
#include "flexvlm/clock.h"

#include <stdlib.h>
#include <string.h>

static fvs_peer *find_peer(fvs_server *s, const char *id)
{
    for (fvs_peer *p = s->peers; p; p = p->next)
        if (strcmp(p->id, id) == 0)
            return p;
    return NULL;
}

static void drop_peer(fvs_server *s, const char *id, const char *why)
{
    for (fvs_peer **pp = &s->peers; *pp; pp = &(*pp)->next)
        if (strcmp((*pp)->id, id) == 0) {
            fvs_peer *p = *pp;
            *pp = p->next;
            s->n_peers--;
            s->peers_changed = 1;
            fvs_log(FVS_LOG_INFO, "pool: server %s gone (%s); %d other server(s) in the pool", p->id, why,
                    s->n_peers);
            free(p);
            return;
        }
}

static void on_status(fvs_server *s, const flexvlm_ServerStatus *st, const dds_sample_info_t *info)
{
    const char *id = st->server_id ? st->server_id : "";
    if (strcmp(id, s->cfg.server_id) == 0) {
        if (info->publication_handle == s->own_status_writer || s->duplicate_id)
            return;
        double mine = fv_monotonic_seconds() - s->t_start;
        if (st->uptime >= mine) {
            fvs_log(FVS_LOG_ERROR,
                    "pool: another live server already uses server_id %s (up %.1f s, this one %.1f s): "
                    "both would take the same requests; stopping this one (give every server its own --id)",
                    id, st->uptime, mine);
            s->duplicate_id = 1;
        } else {
            fvs_log(FVS_LOG_WARN, "pool: a newer server also calls itself %s; it will stop", id);
        }
        return;
    }
    fvs_peer *p = find_peer(s, id);
    if (!p) {
        p = calloc(1, sizeof *p);
        if (!p)
            return;
        snprintf(p->id, sizeof p->id, "%s", id);
        p->next = s->peers;
        s->peers = p;
        s->n_peers++;
        s->peers_changed = 1;
        fvs_log(FVS_LOG_INFO, "pool: server %s joined (protocol %u, %d client(s)); %d other server(s) in the pool",
                p->id, st->protocol_version, st->clients, s->n_peers);
        if (st->protocol_version != flexvlm_PROTOCOL_VERSION)
            fvs_log(FVS_LOG_WARN, "pool: server %s speaks protocol %u, this one %u: a client can use only the "
                    "servers of its own version", p->id, st->protocol_version, flexvlm_PROTOCOL_VERSION);
    }
    p->ih = info->instance_handle;
    p->protocol = st->protocol_version;
    p->clients = st->clients;
}

void fvs_pool_take(fvs_server *s)
{
    for (;;) {
        void *buf[1] = { NULL };
        dds_sample_info_t info;
        dds_return_t n = dds_take(s->r_status, buf, &info, 1, 1);
        if (n <= 0)
            return;
        const flexvlm_ServerStatus *st = buf[0];
        if (info.valid_data && info.instance_state == DDS_IST_ALIVE) {
            on_status(s, st, &info);
        } else if (info.instance_state != DDS_IST_ALIVE) {
            /* By instance handle: the reader may drop an instance without
             * writers as soon as its last sample is taken, key and all. */
            char id[128] = "";
            for (fvs_peer *p = s->peers; p; p = p->next)
                if (p->ih == info.instance_handle)
                    snprintf(id, sizeof id, "%s", p->id);
            if (id[0])
                drop_peer(s, id, info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED ? "stopped" : "liveliness lost");
        }
        dds_return_loan(s->r_status, buf, n);
    }
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

void fvs_pool_publish(fvs_server *s)
{
    flexvlm_ServerPeers pe;
    memset(&pe, 0, sizeof pe);
    pe.server_id = s->cfg.server_id;
    pe.request_partition = s->request_partition;
    char **ids = s->n_peers ? calloc((size_t)s->n_peers, sizeof *ids) : NULL;
    if (s->n_peers && !ids)
        return;
    int n = 0;
    for (fvs_peer *p = s->peers; p && n < s->n_peers; p = p->next)
        ids[n++] = p->id;
    if (n > 1)
        qsort(ids, (size_t)n, sizeof *ids, cmp_str);
    pe.peers._buffer = ids;
    pe.peers._length = pe.peers._maximum = (uint32_t)n;
    pthread_mutex_lock(&s->lock);
    pe.factorisations = s->count.factorisations;
    pe.krylov_solves = s->count.krylov_solves;
    pe.krylov_steps = s->count.krylov_steps;
    pe.flow_only = s->count.flow_only;
    pe.same_geometry = s->count.same_geometry;
    pthread_mutex_unlock(&s->lock);
    dds_return_t r = dds_write(s->w_peers, &pe);
    if (r < 0)
        fvs_log(FVS_LOG_WARN, "ServerPeers write failed: %s", dds_strretcode(r));
    free(ids);
    s->peers_changed = 0;
}

void fvs_pool_free(fvs_server *s)
{
    while (s->peers) {
        fvs_peer *p = s->peers;
        s->peers = p->next;
        free(p);
    }
    s->n_peers = 0;
}
