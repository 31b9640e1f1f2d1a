/* A GafRequest on a worker: admission (gaf_admit.c), then the library's own
 * fv_gaf_fn on the case's mesh with the request's nodes and mode shapes,
 * exactly the call an in-process flutter analysis makes, so the Q(k) a
 * client receives is bit for bit what it would have computed itself. The
 * doublet-lattice context (its cached factorisations) lives with the case,
 * is counted in the server's memory budget (fvs_case_bytes) and is dropped
 * with the steady factorisation when the budget evicts the case. */
#include "server.h"
#include "log.h"
#include "gaf_admit.h"

#include "flexvlm/gust.h"
#include "flexvlm/section_loads.h"
#include "flexvlm/clock.h"

#include <string.h>

static int ensure_dlm(fvs_server *s, fvs_case *cs, fv_error *err)
{
    if (cs->dlm)
        return FV_OK;
    const fv_case *c = fv_solver_case(cs->solver);
    fv_dlm_options o;
    fv_dlm_options_default(&o);
    o.mirror = 1;
    o.y_sym = c->root_gap == FV_ROOT_GAP_OFFSET ? c->y_offset : 0.0;
    o.max_bytes = s->cfg.cache_budget_bytes;
    return fv_dlm_create(&o, &cs->dlm, err);
}

/* Copies n doubles into a reply sequence (dds_alloc'ed, released with the sample). */
static int reply_seq(dds_sequence_double *q, const double *v, size_t n, fv_error *err)
{
    q->_buffer = dds_alloc((n ? n : 1) * sizeof(double));
    if (!q->_buffer)
        return fv_fail(err, FV_ERR_NOMEM, "GafReply: out of memory");
    memcpy(q->_buffer, v, n * sizeof(double));
    q->_length = q->_maximum = (uint32_t)n;
    q->_release = true;
    return FV_OK;
}

/* GafRequest.gust: the gust table (Q, Qg and the section-load rows) with the
 * producers an in-process gust analysis calls (clients/flutter's
 * gust_analysis.c), the same arguments: the strip's elastic axis from the
 * case's structure, the section loads' axis from fv_section_axis_fraction,
 * x_ref the lattice's leading x. */
static int compute_gust(fvs_server *s, fvs_case *cs, const flexvlm_GafRequest *req, fv_flutter_aero aero,
                        const fv_modes *md, flexvlm_GafReply *rep, fv_error *err)
{
    const fv_mesh *m = fv_solver_mesh(cs->solver);
    const fv_case *c = fv_solver_case(cs->solver);
    const double *xyz = req->nodes._length ? req->nodes._buffer : m->xyz;
    int n_modes = md->n_modes, n_k = (int)req->k._length, nl = FV_GUST_N_LOADS(m->nb);
    fv_gust_aero ga;
    memset(&ga, 0, sizeof ga);
    int rc = fv_gust_aero_alloc(&ga, n_modes, n_k, m->nb, err);
    if (rc)
        return rc;
    memcpy(ga.k, req->k._buffer, (size_t)n_k * sizeof *ga.k);
    ga.b_ref = req->semichord;
    ga.mach = req->mach;
    ga.x_ref = fv_gust_x_leading(m, xyz);
    if (aero == FV_FLUTTER_AERO_STRIP)
        rc = fv_gust_strip_aero(m, xyz, md, c->structure.axis_chord_fraction, &ga, err);
    else if (!(rc = ensure_dlm(s, cs, err)))
        rc = fv_gust_dlm_aero(cs->dlm, m, xyz, md, fv_section_axis_fraction(c), &ga, err);
    size_t nq = 2 * (size_t)n_k * (size_t)n_modes * (size_t)n_modes, ng = 2 * (size_t)n_k * (size_t)n_modes;
    size_t na = 2 * (size_t)n_k * (size_t)nl * ((size_t)n_modes + 1);
    if (!rc)
        rc = reply_seq(&rep->Q, ga.Q, nq, err);
    if (!rc)
        rc = reply_seq(&rep->Qg, ga.Qg, ng, err);
    if (!rc)
        rc = reply_seq(&rep->A, ga.A, na, err);
    if (!rc) {
        rep->n_modes = n_modes;
        rep->n_k = n_k;
        rep->n_loads = nl;
        rep->x_ref = ga.x_ref;
    }
    fv_gust_aero_free(&ga);
    return rc;
}

static int compute(fvs_server *s, fvs_case *cs, const flexvlm_GafRequest *req, flexvlm_GafReply *rep,
                   fv_error *err)
{
    fvs_gaf_limits lim = { s->cfg.max_modes, s->cfg.max_reduced_frequencies };
    fv_flutter_aero aero;
    int rc = fvs_admit_gaf(req, cs->n_nodes, cs->handle, &lim, &aero, err);
    if (!rc)
        rc = fvs_admit_gaf_gust(req, fv_solver_mesh(cs->solver)->nb, err);
    if (rc)
        return rc;
    const fv_mesh *m = fv_solver_mesh(cs->solver);
    int n_modes = req->n_modes, n_k = (int)req->k._length;
    /* The shapes are used in place: the fv_gaf_fn only reads them. */
    fv_modes md = { .n_modes = n_modes, .n_nodes = cs->n_nodes, .shape = req->shapes._buffer };
    if (req->gust)
        return compute_gust(s, cs, req, aero, &md, rep, err);
    fv_gaf g;
    memset(&g, 0, sizeof g);
    if ((rc = fv_gaf_alloc(&g, n_modes, n_k, err)))
        return rc;
    memcpy(g.k, req->k._buffer, (size_t)n_k * sizeof *g.k);
    g.b_ref = req->semichord;
    g.mach = req->mach;
    const double *xyz = req->nodes._length ? req->nodes._buffer : m->xyz;
    if (aero == FV_FLUTTER_AERO_STRIP) {
        fv_strip_options so = { .axis_chord_fraction = fv_solver_case(cs->solver)->structure.axis_chord_fraction };
        rc = fv_strip_gaf(&so, m, xyz, &md, &g, err);
    } else {
        rc = ensure_dlm(s, cs, err);
        if (!rc)
            rc = fv_dlm_gaf(cs->dlm, m, xyz, &md, &g, err);
    }
    size_t nq = 2 * (size_t)n_k * (size_t)n_modes * (size_t)n_modes;
    if (!rc)
        rc = reply_seq(&rep->Q, g.Q, nq, err);
    if (!rc) {
        rep->n_modes = n_modes;
        rep->n_k = n_k;
    }
    fv_gaf_free(&g);
    return rc;
}

void fvs_run_gaf(fvs_server *s, fvs_case *cs, fvs_job *j)
{
    const flexvlm_GafRequest *req = j->request;
    flexvlm_GafReply *rep = flexvlm_GafReply__alloc();
    if (!rep)
        return;
    double t0 = fv_monotonic_seconds();
    rep->seq = j->seq;
    rep->case_handle = cs->handle;
    rep->t_queue = t0 - j->t_taken;
    fv_error err;
    fv_error_clear(&err);
    int rc = compute(s, cs, req, rep, &err);
    rep->t_gaf = fv_monotonic_seconds() - t0;
    rep->status = rc;
    rep->message = dds_string_dup(rc ? err.msg : "ok");
    if (rc) {
        pthread_mutex_lock(&s->lock);
        s->count.errors++;
        pthread_mutex_unlock(&s->lock);
    }
    rep->t_total = fv_monotonic_seconds() - j->t_taken;
    fvs_log(FVS_LOG_INFO, "gaf   client=%.8s seq=%llu case=%016llx aero=%s%s modes=%d k=%u status=%d t=%.2fms%s%s",
            j->client->hex, (unsigned long long)j->seq, (unsigned long long)cs->handle,
            req->aero ? req->aero : "", req->gust ? " gust" : "", (int)req->n_modes, req->k._length, rc, 1e3 * rep->t_total,
            rc ? " error: " : "", rc ? err.msg : "");
    fvs_settle_cache(s, cs);
    fvs_reply_send(s, j->client, FVS_JOB_GAF, j->seq, rep);
}
