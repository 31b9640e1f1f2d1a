/* The pool of servers as a client sees it: every live server publishes a
 * ServerStatus (KEEP_LAST 1, TRANSIENT_LOCAL, liveliness), so reading the
 * status reader gives the current pool. Placement (docs/SERVER.md): a named
 * server (fvc_options.server / FLEXVLM_SERVER), else the least loaded live
 * server of our protocol version: fewest clients, then shortest queue
 * (queued + busy workers), then fewest cached bytes, ties at random. The
 * status samples are only ever read, never taken, so that every caller sees
 * every server. */
#include "client_internal.h"
#include "flexvlm/clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/random.h>

/* Every loaned read of the status reader passes a buffer of POOL_MAX
 * pointers: Cyclone 0.10 re-initialises a loan to the size of the reader's
 * cached loan buffer (the largest maxs seen), not to maxs, so a one-pointer
 * buffer after a POOL_MAX read is overrun (it smashed the stack). */
#define POOL_MAX 64

typedef struct {
    fvc_server_info info;
    dds_instance_handle_t ih;
    dds_time_t stamp;
} pool_entry;

static void to_info(const flexvlm_ServerStatus *st, fvc_server_info *out)
{
    memset(out, 0, sizeof *out);
    snprintf(out->server_id, sizeof out->server_id, "%s", st->server_id ? st->server_id : "");
    snprintf(out->version, sizeof out->version, "%s", st->version ? st->version : "");
    out->protocol_version = st->protocol_version;
    out->workers = st->workers;
    out->busy_workers = st->busy_workers;
    out->queued = st->queued;
    out->clients = st->clients;
    out->cases = st->cases;
    out->requests = st->requests;
    out->solves = st->solves;
    out->cache_hits = st->cache_hits;
    out->evictions = st->evictions;
    out->cache_bytes = st->cache_bytes;
    out->cache_budget = st->cache_budget;
    out->uptime = st->uptime;
}

/* The latest status of every live server (at most max). */
static int read_pool(fvc_client *c, pool_entry *out, int max)
{
    void *buf[POOL_MAX] = { NULL };
    dds_sample_info_t info[POOL_MAX];
    dds_return_t n = dds_read_mask(c->r_status, buf, info, POOL_MAX, POOL_MAX,
                                   DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE);
    if (n <= 0)
        return 0;
    int k = 0;
    for (int i = 0; i < n && k < max; i++) {
        if (!info[i].valid_data)
            continue;
        /* A server whose id is no valid partition name cannot be addressed
         * without reaching other servers too ("*"), nor one whose id the
         * copy would truncate into someone else's: it is not in the pool. */
        const flexvlm_ServerStatus *st = buf[i];
        fv_error ignored;
        if (fvw_name_check("ServerStatus.server_id", st->server_id ? st->server_id : "", 0, &ignored))
            continue;
        to_info(st, &out[k].info);
        out[k].ih = info[i].instance_handle;
        out[k].stamp = info[i].source_timestamp;
        k++;
    }
    dds_return_loan(c->r_status, buf, n);
    return k;
}

static void list_ids(const pool_entry *p, int n, char *buf, size_t len)
{
    buf[0] = '\0';
    size_t k = 0;
    for (int i = 0; i < n && k + 2 < len; i++)
        k += (size_t)snprintf(buf + k, len - k, "%s%s", i ? ", " : "", p[i].info.server_id);
    if (!n)
        snprintf(buf, len, "none");
}

/* -1 if a is the better placement than b. */
static int load_cmp(const fvc_server_info *a, const fvc_server_info *b)
{
    if (a->clients != b->clients)
        return a->clients < b->clients ? -1 : 1;
    int qa = a->queued + a->busy_workers, qb = b->queued + b->busy_workers;
    if (qa != qb)
        return qa < qb ? -1 : 1;
    if (a->cache_bytes != b->cache_bytes)
        return a->cache_bytes < b->cache_bytes ? -1 : 1;
    return 0;
}

int fvc_choose_server(fvc_client *c, const char *wanted, int domain, double timeout, fv_error *err)
{
    pool_entry pool[POOL_MAX];
    double t0 = fv_monotonic_seconds(), deadline = t0 + timeout, t_first = -1;
    int n = 0;
    /* Discovery brings the servers one by one: after the first status, wait
     * until every matched status writer has delivered its sample (and at
     * least a short settle time, at most one second), so the choice is made
     * over the whole pool and not over whoever was discovered first. */
    for (;;) {
        n = read_pool(c, pool, POOL_MAX);
        double now = fv_monotonic_seconds();
        if (n > 0 && t_first < 0)
            t_first = now;
        int found_wanted = 0;
        for (int i = 0; wanted && i < n; i++)
            found_wanted |= strcmp(pool[i].info.server_id, wanted) == 0;
        if (wanted && found_wanted)
            break;
        if (!wanted && t_first >= 0) {
            dds_subscription_matched_status_t ms;
            int matched = dds_get_subscription_matched_status(c->r_status, &ms) >= 0 ? (int)ms.current_count : n;
            if ((n >= matched && now - t_first >= 0.1) || now - t_first >= 1.0)
                break;
        }
        if (now > deadline)
            break;
        dds_sleepfor(DDS_MSECS(10));
    }
    char live[512];
    list_ids(pool, n, live, sizeof live);
    if (n == 0)
        return fv_fail(err, FV_ERR_IO, "no flexvlm-server answered within %.1f s (domain %d, service %s, ServerStatus)",
                       timeout, domain, fvw_service() ? fvw_service() : "(default partition)");
    int best = -1;
    if (wanted) {
        for (int i = 0; i < n; i++)
            if (strcmp(pool[i].info.server_id, wanted) == 0)
                best = i;
        if (best < 0)
            return fv_fail(err, FV_ERR_IO, "server '%s' (FLEXVLM_SERVER / --server) is not in the pool within %.1f s; "
                           "live servers: %s", wanted, timeout, live);
        if (pool[best].info.protocol_version != flexvlm_PROTOCOL_VERSION)
            return fv_fail(err, FV_ERR_INVALID, "server %s speaks protocol %u, this client %u: upgrade the %s", wanted,
                           pool[best].info.protocol_version, flexvlm_PROTOCOL_VERSION,
                           pool[best].info.protocol_version < flexvlm_PROTOCOL_VERSION ? "server" : "client");
    } else {
        uint32_t rnd = 0;
        if (getrandom(&rnd, sizeof rnd, 0) != (ssize_t)sizeof rnd)
            rnd = (uint32_t)(fv_monotonic_seconds() * 1e6);
        int ties = 0;
        for (int i = 0; i < n; i++) {
            if (pool[i].info.protocol_version != flexvlm_PROTOCOL_VERSION)
                continue;
            int cmp = best < 0 ? -1 : load_cmp(&pool[i].info, &pool[best].info);
            if (cmp < 0) {
                best = i;
                ties = 1;
            } else if (cmp == 0) {
                /* Reservoir choice among equals: simultaneous connects spread. */
                ties++;
                rnd = rnd * 1664525u + 1013904223u;
                if ((rnd >> 8) % (uint32_t)ties == 0)
                    best = i;
            }
        }
        if (best < 0)
            return fv_fail(err, FV_ERR_INVALID, "no server speaks protocol %u (live: %s; first speaks %u): upgrade the %s",
                           flexvlm_PROTOCOL_VERSION, live, pool[0].info.protocol_version,
                           pool[0].info.protocol_version < flexvlm_PROTOCOL_VERSION ? "servers" : "client");
    }
    snprintf(c->server_id, sizeof c->server_id, "%s", pool[best].info.server_id);
    c->server_ih = pool[best].ih;
    return FV_OK;
}

int fvc_server_alive(fvc_client *c)
{
    if (!c || !c->server_ih)
        return 0;
    void *buf[POOL_MAX] = { NULL };
    dds_sample_info_t info;
    dds_return_t n = dds_read_instance_mask(c->r_status, buf, &info, 1, 1, c->server_ih, DDS_ANY_STATE);
    if (n <= 0)
        return 0;
    int alive = info.instance_state == DDS_IST_ALIVE;
    dds_return_loan(c->r_status, buf, n);
    return alive;
}

static void peers_of(fvc_client *c, fvc_server_info *out);

/* The chosen server's latest status sample; 0 if none. */
static int read_mine(fvc_client *c, fvc_server_info *out, dds_time_t *stamp)
{
    void *buf[POOL_MAX] = { NULL };
    dds_sample_info_t info;
    dds_return_t n = dds_read_instance_mask(c->r_status, buf, &info, 1, 1, c->server_ih, DDS_ANY_STATE);
    if (n <= 0)
        return 0;
    int ok = info.valid_data;
    if (ok) {
        to_info(buf[0], out);
        *stamp = info.source_timestamp;
    }
    dds_return_loan(c->r_status, buf, n);
    return ok;
}

int fvc_server_status(fvc_client *c, fvc_server_info *out, int wait_newer, double timeout, fv_error *err)
{
    memset(out, 0, sizeof *out);
    fvc_server_info tmp;
    dds_time_t stamp = 0, seen = (dds_time_t)c->status_seen;
    if (wait_newer && read_mine(c, &tmp, &stamp) && stamp > seen)
        seen = stamp;  /* only a sample published from now on */
    double deadline = fv_monotonic_seconds() + timeout;
    for (;;) {
        if (read_mine(c, &tmp, &stamp) && (!wait_newer || stamp > seen)) {
            peers_of(c, &tmp);
            *out = tmp;
            c->status_seen = (uint64_t)stamp;
            return FV_OK;
        }
        if (fv_monotonic_seconds() > deadline)
            return fv_fail(err, FV_ERR_IO, "no ServerStatus from %s within %.1f s", c->server_id, timeout);
        dds_sleepfor(DDS_MSECS(5));
    }
}

/* What one server reports in ServerPeers: its peers, comma-separated, and
 * its solve counters. */
static void peers_of(fvc_client *c, fvc_server_info *out)
{
    const char *id = out->server_id;
    char *buf = out->peers;
    size_t len = sizeof out->peers;
    buf[0] = '\0';
    void *smp[POOL_MAX] = { NULL };
    dds_sample_info_t info[POOL_MAX];
    dds_return_t n = dds_read_mask(c->r_peers, smp, info, POOL_MAX, POOL_MAX,
                                   DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE);
    for (int i = 0; i < n; i++) {
        const flexvlm_ServerPeers *p = smp[i];
        if (!info[i].valid_data || !p->server_id || strcmp(p->server_id, id) != 0)
            continue;
        out->factorisations = p->factorisations;
        out->krylov_solves = p->krylov_solves;
        out->krylov_steps = p->krylov_steps;
        out->flow_only = p->flow_only;
        out->same_geometry = p->same_geometry;
        size_t k = 0;
        for (uint32_t j = 0; j < p->peers._length && k + 2 < len; j++)
            k += (size_t)snprintf(buf + k, len - k, "%s%s", j ? "," : "", p->peers._buffer[j]);
    }
    if (n > 0)
        dds_return_loan(c->r_peers, smp, n);
}

int fvc_pool_list(fvc_client *c, fvc_server_info *out, int max, int *n_out)
{
    pool_entry pool[POOL_MAX];
    int n = read_pool(c, pool, POOL_MAX);
    int k = 0;
    for (int i = 0; i < n && k < max; i++) {
        out[k] = pool[i].info;
        peers_of(c, &out[k]);
        k++;
    }
    *n_out = k;
    return FV_OK;
}
