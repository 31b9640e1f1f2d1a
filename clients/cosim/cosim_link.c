/* The service link of a structural client (cosim_link.h): one failover rule
 * for every request kind. */
#include "cosim_link.h"
#include "flexvlm_types.h"
#include "flexvlm_wire.h"
#include "flexvlm/clock.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

static int stopped(const fvcosim_link *l)
{
    return l->stop && l->stop();
}

/* The server meshes the same JSON with the same library: anything but an
 * identical node set means the two sides disagree about the wing. */
static int check_server_mesh(const fvc_case_info *ci, const fv_mesh *m, fv_error *err)
{
    if (ci->n_nodes != m->n_nodes || ci->n_panels != m->n_panels || ci->nb != m->nb || ci->npc != m->npc)
        return fv_fail(err, FV_ERR_INVALID,
                       "server mesh %d x %d (%d nodes) differs from the local mesh %d x %d (%d nodes)", ci->npc,
                       ci->nb, ci->n_nodes, m->npc, m->nb, m->n_nodes);
    for (int k = 0; k < 3 * m->n_nodes; k++)
        if (ci->nodes[k] != m->xyz[k])
            return fv_fail(err, FV_ERR_INVALID,
                           "server node %d differs from the local mesh (%.17g vs %.17g): different flexvlm builds?",
                           k / 3 + 1, ci->nodes[k], m->xyz[k]);
    return FV_OK;
}

static int link_open(fvcosim_link *l, fv_error *err)
{
    fvc_case_info_free(&l->ci);
    memset(&l->ci, 0, sizeof l->ci);
    int rc = fvc_open_case(l->client, l->case_json, &l->call, &l->ci, err);
    if (!rc)
        rc = check_server_mesh(&l->ci, l->mesh, err);
    if (!rc) {
        l->aero = (fvc_aero_ctx){.client = l->client, .handle = l->ci.handle, .n_nodes = l->mesh->n_nodes,
                                 .call = l->call};
        l->gaf = (fvc_gaf_ctx){.client = l->client, .handle = l->ci.handle, .aero = l->gaf_aero,
                               .call = l->gaf_call.timeout > 0 ? l->gaf_call : l->call};
    }
    return rc;
}

int fvcosim_link_open(fvcosim_link *l, fv_error *err)
{
    if (!l->client) {
        int rc = fvc_connect(&l->copts, &l->client, err);
        if (rc)
            return rc;
        snprintf(l->first_server, sizeof l->first_server, "%s", fvc_server_id(l->client));
    }
    return link_open(l, err);
}

/* Our server is gone: connect to a live one of the pool (another server, or
 * the same id back after a restart), re-open the case there. */
static int link_reconnect(fvcosim_link *l, fv_error *err)
{
    double deadline = fv_monotonic_seconds() + l->reconnect_timeout;
    char lost[128];
    snprintf(lost, sizeof lost, "%s", l->client ? fvc_server_id(l->client) : "?");
    fvc_disconnect(l->client);
    l->client = NULL;
    fprintf(stderr, "%s: server %s died (liveliness lost); looking for a live server for up to %.0f s\n", l->program,
            lost, l->reconnect_timeout);
    int rc = FV_ERR_IO;
    while (fv_monotonic_seconds() < deadline && !stopped(l)) {
        fvc_options o = l->copts;
        double left = deadline - fv_monotonic_seconds();
        o.connect_timeout = left < 5.0 ? (left > 0.5 ? left : 0.5) : 5.0;
        rc = fvc_connect(&o, &l->client, err);
        if (!rc)
            break;
    }
    if (rc) {
        char last[FV_ERROR_MSG_LEN];
        snprintf(last, sizeof last, "%s", err->msg);
        return fv_fail(err, FV_ERR_IO, "server %s died and no live flexvlm-server took over within %.0f s (%.300s)",
                       lost, l->reconnect_timeout, last);
    }
    rc = link_open(l, err);
    if (!rc) {
        const char *now_on = fvc_server_id(l->client);
        if (strcmp(now_on, lost) == 0) {
            l->restarts++;
            fprintf(stderr, "%s: server %s restarted; case re-opened (handle %llu)\n", l->program, now_on,
                    (unsigned long long)l->ci.handle);
        } else {
            l->moves++;
            snprintf(l->moved_from, sizeof l->moved_from, "%s", lost);
            fprintf(stderr, "%s: server %s died, moved to %s; case re-opened (handle %llu)\n", l->program, lost,
                    now_on, (unsigned long long)l->ci.handle);
        }
    }
    return rc;
}

/* One request of either kind; *status is the server's reply status. */
typedef int (*request_fn)(fvcosim_link *l, void *arg, int *status, fv_error *err);

static int with_failover(fvcosim_link *l, request_fn request, void *arg, fv_error *err)
{
    for (int attempt = 0;; attempt++) {
        if (stopped(l))
            return fv_fail(err, FV_ERR_IO, "interrupted by %s", l->stop_name ? l->stop_name(l->stop()) : "a signal");
        int status = 0;
        int rc = request(l, arg, &status, err);
        /* A server restarted faster than its lease runs out answers with
         * "unknown case" (handles carry a per-start prefix): open it again
         * on that server and repeat. */
        if (rc == FV_ERR_INVALID && status == flexvlm_STATUS_UNKNOWN_CASE && attempt < 3 && l->reconnect_timeout > 0) {
            fv_error oerr;
            if (link_open(l, &oerr) == FV_OK) {
                l->restarts++;
                fprintf(stderr, "%s: server %s restarted (it no longer knows the case); case re-opened (handle %llu)\n",
                        l->program, fvc_server_id(l->client), (unsigned long long)l->ci.handle);
                continue;
            }
        }
        /* Calls shorter than the server's lease can time out before its
         * liveliness lapses: give it one lease to show whether it is gone. */
        if (rc == FV_ERR_IO && attempt < 3 && l->reconnect_timeout > 0) {
            double until = fv_monotonic_seconds() + FVW_LEASE_SEC + 1.0;
            while (fvc_server_alive(l->client) && fv_monotonic_seconds() < until) {
                struct timespec pause = {0, 50000000};
                nanosleep(&pause, NULL);
            }
        }
        /* Only a transport failure with the server's liveliness gone means
         * "server lost"; an error reply is the answer and stands. */
        if (rc != FV_ERR_IO || attempt >= 3 || l->reconnect_timeout <= 0 || fvc_server_alive(l->client))
            return rc;
        fv_error rerr;
        if (link_reconnect(l, &rerr) != FV_OK) {
            fv_error first = *err;
            return fv_fail(err, rerr.code, "%.200s; %.200s", first.msg, rerr.msg);
        }
    }
}

typedef struct {
    const double *xyz;
    const fv_flow *flow;
    int increment, iteration;
    fv_results *res;
} aero_args;

static int aero_request(fvcosim_link *l, void *arg, int *status, fv_error *err)
{
    aero_args *a = arg;
    int rc = fvc_aero_eval(&l->aero, a->xyz, a->flow, a->increment, a->iteration, a->res, err);
    if (rc == FV_OK)
        l->last = a->res;
    *status = l->aero.last.status;
    return rc;
}

int fvcosim_link_aero(void *ctx, const double *xyz, const fv_flow *flow, int increment, int iteration,
                      fv_results *res, fv_error *err)
{
    aero_args a = {xyz, flow, increment, iteration, res};
    return with_failover(ctx, aero_request, &a, err);
}

typedef struct {
    const fv_mesh *m;
    const double *xyz;
    const fv_modes *modes;
    fv_gaf *gaf;
    fv_gust_aero *gust;         /* the gust table instead of Q(k) */
} gaf_args;

static int gaf_request(fvcosim_link *l, void *arg, int *status, fv_error *err)
{
    gaf_args *a = arg;
    l->gaf.last.status = 0;
    int rc = a->gust ? fvc_gust_eval(&l->gaf, a->m, a->xyz, a->modes, a->gust, err)
                     : fvc_gaf_eval(&l->gaf, a->m, a->xyz, a->modes, a->gaf, err);
    *status = l->gaf.last.status;
    return rc;
}

int fvcosim_link_gaf(void *ctx, const fv_mesh *m, const double *xyz, const fv_modes *modes, fv_gaf *gaf,
                     fv_error *err)
{
    gaf_args a = {m, xyz, modes, gaf, NULL};
    return with_failover(ctx, gaf_request, &a, err);
}

int fvcosim_link_gust(void *ctx, const fv_mesh *m, const double *xyz, const fv_modes *modes, fv_gust_aero *ga,
                      fv_error *err)
{
    gaf_args a = {m, xyz, modes, NULL, ga};
    return with_failover(ctx, gaf_request, &a, err);
}

static void close_case(fvcosim_link *l)
{
    if (l->client && l->ci.handle) {
        /* Short and without retries: a server gone by now must not make the
         * exit wait, and it frees the case of a vanished client anyway. */
        fvc_call quick = {.timeout = 2.0, .retries = 0};
        fv_error cerr;
        fvc_close_case(l->client, l->ci.handle, &quick, &cerr);
    }
}

static int reopen_request(fvcosim_link *l, void *arg, int *status, fv_error *err)
{
    (void)arg;
    *status = 0;
    return link_open(l, err);
}

int fvcosim_link_reopen(fvcosim_link *l, fv_error *err)
{
    close_case(l);
    return with_failover(l, reopen_request, NULL, err);
}

void fvcosim_link_close_case(fvcosim_link *l)
{
    close_case(l);
    fvc_case_info_free(&l->ci);
    memset(&l->ci, 0, sizeof l->ci);
}

void fvcosim_link_close(fvcosim_link *l)
{
    fvcosim_link_close_case(l);
    fvc_disconnect(l->client);
    l->client = NULL;
}
