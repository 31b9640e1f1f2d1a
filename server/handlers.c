/* What a worker does with one job: open a case (parse, mesh, solver),
 * compute loads, close; and how replies are built, written to the client's
 * partition and kept in its reply cache. Runs without the server lock: the
 * case is marked busy, so its solver is this thread's alone. */
#include "server.h"
#include "log.h"
#include "flexvlm_results_map.h"
#include "flexvlm_intree/validated.h"
#include "flexvlm_open_reply_map.h"
#include "loads_admit.h"
#include "flexvlm/clock.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static char *dup_string(const char *s)
{
    return dds_string_dup(s ? s : "");
}

void fvs_reply_send(fvs_server *s, fvs_client *c, fvs_job_kind kind, uint64_t seq, void *reply)
{
    fvs_reply_send_opt(s, c, kind, seq, reply, 1);
}

void fvs_reply_send_opt(fvs_server *s, fvs_client *c, fvs_job_kind kind, uint64_t seq, void *reply, int cache)
{
    /* Every reply type starts with the client id; set it here once. */
    memcpy(reply, c->id, 16);
    /* Write, cache and leave the in-flight set in one step under the lock: a
     * client that resends seq right after this reply arrived must find it
     * in the cache (not in flight, which would drop the resend; writing
     * first and caching after lost exactly that race in test_server_interleaved).
     * Writes are KEEP_LAST: test_rel_stalled_reader shows a frozen reader's
     * writes do not hold up another client. */
    pthread_mutex_lock(&s->lock);
    if (!c->gone) {
        dds_return_t r = dds_write(fvs_reply_writer(c, kind), reply);
        if (r < 0)
            fvs_log(FVS_LOG_WARN, "client %.8s seq %llu: reply write failed: %s", c->hex,
                    (unsigned long long)seq, dds_strretcode(r));
    }
    if (cache)
        fvs_client_cache_put(s, c, seq, kind, reply);
    else
        fvs_reply_free(kind, reply);
    fvs_client_inflight_remove(c, seq);
    pthread_mutex_unlock(&s->lock);
}

void fvs_reply_error(fvs_server *s, fvs_client *c, fvs_job_kind kind, uint64_t seq,
                     uint64_t handle, int status, const char *msg)
{
    fvs_reply_error_opt(s, c, kind, seq, handle, status, msg, 1);
}

void fvs_reply_error_opt(fvs_server *s, fvs_client *c, fvs_job_kind kind, uint64_t seq,
                         uint64_t handle, int status, const char *msg, int cache)
{
    const fvs_kind *k = fvs_kind_of(kind);
    char *reply = k ? dds_alloc(k->reply_size) : NULL;
    if (!reply)
        return;
    *(uint64_t *)(reply + k->reply_seq) = seq;
    if (k->reply_handle)
        *(uint64_t *)(reply + k->reply_handle) = handle;
    *(int32_t *)(reply + k->reply_status) = status;
    *(char **)(reply + k->reply_message) = dup_string(msg);
    if (k->reply_case_name)
        *(char **)(reply + k->reply_case_name) = dup_string("");
    fvs_reply_send_opt(s, c, kind, seq, reply, cache);
}

void fvs_answer_dropped(fvs_server *s)
{
    for (;;) {
        pthread_mutex_lock(&s->lock);
        fvs_job *j = s->dropped;
        if (j)
            s->dropped = j->next;
        pthread_mutex_unlock(&s->lock);
        if (!j)
            return;
        char msg[256];
        snprintf(msg, sizeof msg, "case_handle %016llx: %s", (unsigned long long)j->handle, j->dropped_why);
        fvs_log(FVS_LOG_INFO, "%-5s client=%.8s seq=%llu case=%016llx status=%d error: %s", fvs_kind_name(j->kind),
                j->client->hex, (unsigned long long)j->seq, (unsigned long long)j->handle,
                flexvlm_STATUS_UNKNOWN_CASE, msg);
        fvs_reply_error(s, j->client, j->kind, j->seq, j->handle, flexvlm_STATUS_UNKNOWN_CASE, msg);
        fvs_client *graveyard = NULL;
        pthread_mutex_lock(&s->lock);
        s->count.errors++;
        fvs_client_inflight_remove(j->client, j->seq);  /* if the reply could not be built */
        fvs_client_unref(s, j->client, &graveyard);
        pthread_mutex_unlock(&s->lock);
        fvs_client_bury(s, graveyard);
        fvs_job_free(j);
    }
}

/* ---- OpenCase ------------------------------------------------------------ */

static int open_case(fvs_server *s, fvs_case *cs, const flexvlm_OpenCaseRequest *req,
                     flexvlm_OpenCaseReply *rep, fv_error *err)
{
    fv_case c;
    fv_mesh m;
    fv_case_init(&c);
    memset(&m, 0, sizeof m);
    /* The wire boundary: parsing validates the case, once; below it holds. */
    int rc = fv_case_parse_json(req->case_json ? req->case_json : "", &c, err);
    if (!rc)
        rc = fv_mesh_build_validated(&c, &m, err);
    if (!rc && m.n_panels > s->cfg.max_panels)
        rc = fv_fail(err, FV_ERR_LIMIT, "case: %d panels exceed the server limit max_panels = %d",
                     m.n_panels, s->cfg.max_panels);
    if (!rc)
        rc = fv_solver_create_validated(&c, &m, &cs->solver, err);
    if (!rc) {
        /* Every case must fit the budget alone (others can be evicted for
         * it): a case that cannot is refused now, not thrashed at each solve. */
        size_t need = fv_solver_peak_bytes(cs->solver);
        size_t budget = s->cfg.cache_budget_bytes;
        if (need > budget) {
            rc = fv_fail(err, FV_ERR_LIMIT,
                         "case: %d panels need %zu bytes (%.2f MB) of solver memory, more than the server's cache "
                         "budget cache_budget_mb (--cache-mb) = %g MB (%zu bytes)",
                         m.n_panels, need, need / 1048576.0, s->cfg.cache_budget_mb, budget);
            fv_solver_destroy(cs->solver);
            cs->solver = NULL;
        }
    }
    if (!rc)
        rc = fv_solver_results_alloc(cs->solver, &cs->res, err);
    if (!rc) {
        snprintf(cs->name, sizeof cs->name, "%s", c.name);
        cs->n_nodes = m.n_nodes;
        cs->n_panels = m.n_panels;
        rc = fvw_open_reply_pack(&c, &m, cs->handle, rep, err);
    }
    rep->case_name = dup_string(rc ? "" : c.name);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return rc;
}

void fvs_run_open(fvs_server *s, fvs_case *cs, fvs_job *j)
{
    const flexvlm_OpenCaseRequest *req = j->request;
    flexvlm_OpenCaseReply *rep = flexvlm_OpenCaseReply__alloc();
    if (!rep)
        return;
    rep->seq = j->seq;
    fv_error err;
    fv_error_clear(&err);
    double t0 = fv_monotonic_seconds();
    int rc = open_case(s, cs, req, rep, &err);
    rep->status = rc;
    rep->message = dup_string(rc ? err.msg : "ok");
    if (rc) {
        pthread_mutex_lock(&s->lock);
        cs->doomed = 1;
        cs->doomed_why = "the case failed to open while this request was queued";
        s->count.errors++;
        pthread_mutex_unlock(&s->lock);
        rep->case_handle = 0;
    }
    fvs_log(FVS_LOG_INFO, "open  client=%.8s seq=%llu case=%016llx status=%d panels=%d t=%.1fms%s%s",
            j->client->hex, (unsigned long long)j->seq, (unsigned long long)cs->handle, rc,
            cs->n_panels, 1e3 * (fv_monotonic_seconds() - t0), rc ? " error: " : "", rc ? err.msg : "");
    fvs_reply_send(s, j->client, FVS_JOB_OPEN, j->seq, rep);
}

/* ---- Loads --------------------------------------------------------------- */

void fvs_run_loads(fvs_server *s, fvs_case *cs, fvs_job *j)
{
    const flexvlm_LoadsRequest *req = j->request;
    flexvlm_LoadsReply *rep = flexvlm_LoadsReply__alloc();
    if (!rep)
        return;
    double t0 = fv_monotonic_seconds();
    rep->seq = j->seq;
    rep->case_handle = cs->handle;
    rep->increment = req->increment;
    rep->iteration = req->iteration;
    rep->t_queue = t0 - j->t_taken;
    fv_error err;
    fv_error_clear(&err);
    fv_flow flow;
    int rc = fvs_admit_loads(req, cs->n_nodes, cs->handle, &fv_solver_case(cs->solver)->flow, &flow, &err);
    if (!rc) {
        const double *xyz = req->nodes._length ? req->nodes._buffer : NULL;
        rc = fv_solver_solve(cs->solver, xyz, &flow, &cs->res, &err);
        pthread_mutex_lock(&s->lock);
        s->count.solves++;
        pthread_mutex_unlock(&s->lock);
    }
    double t1 = fv_monotonic_seconds();
    fv_solver_stats st;
    fv_solver_get_stats(cs->solver, &st);
    rep->n_geometry = st.n_geometry;
    rep->n_assemble = st.n_assemble;
    rep->n_factorise = st.n_factorise;
    rep->n_solve = st.n_solve;
    rep->n_krylov = st.n_krylov;
    rep->krylov_steps = st.krylov_steps;
    rep->t_solve = t1 - t0;
    rep->t_assemble = rc ? 0 : st.t_assemble;
    rep->t_factorise = rc ? 0 : st.t_factorise;
    if (!rc)
        rc = fvw_results_to_reply(&cs->res, rep, &err);
    rep->status = rc;
    rep->message = dup_string(rc ? err.msg : "ok");
    pthread_mutex_lock(&s->lock);
    if (rc)
        s->count.errors++;
    else
        fvs_count_path(&s->count, &cs->res);
    pthread_mutex_unlock(&s->lock);
    rep->t_total = fv_monotonic_seconds() - j->t_taken;
    fvs_log(FVS_LOG_INFO,
            "loads client=%.8s seq=%llu case=%016llx inc=%d it=%d status=%d path=%s krylov_it=%d M=%g CL=%.6f "
            "t=%.2fms%s%s",
            j->client->hex, (unsigned long long)j->seq, (unsigned long long)cs->handle, req->increment,
            req->iteration, rc, rc ? "none" : fv_solve_path_name(cs->res.path), rc ? 0 : cs->res.krylov_iterations,
            rc ? 0.0 : cs->res.mach, rc ? 0.0 : cs->res.CL, 1e3 * rep->t_total, rc ? " error: " : "",
            rc ? err.msg : "");
    fvs_settle_cache(s, cs);
    fvs_reply_send(s, j->client, FVS_JOB_LOADS, j->seq, rep);
}

/* ---- Close --------------------------------------------------------------- */

void fvs_run_close(fvs_server *s, fvs_case *cs, fvs_job *j)
{
    flexvlm_CloseCaseReply *rep = flexvlm_CloseCaseReply__alloc();
    if (!rep)
        return;
    rep->seq = j->seq;
    rep->case_handle = cs->handle;
    rep->status = FV_OK;
    rep->message = dup_string("ok");
    pthread_mutex_lock(&s->lock);
    cs->doomed = 1;
    cs->doomed_why = "case closed while this request was queued";
    pthread_mutex_unlock(&s->lock);
    fvs_log(FVS_LOG_INFO, "close client=%.8s seq=%llu case=%016llx status=0", j->client->hex,
            (unsigned long long)j->seq, (unsigned long long)cs->handle);
    fvs_reply_send(s, j->client, FVS_JOB_CLOSE, j->seq, rep);
}
