/* The monitor's DDS side (flexvlm_monitor.h): subscriptions only. Samples are
 * copied into plain structs so that the monitor program never sees DDS
 * types. */
#include "flexvlm_monitor.h"
#include "client_internal.h"
#include "flexvlm_results_map.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct fvc_monitor {
    dds_entity_t participant, t_iteration, t_status, r_iteration, r_status, ws, rc;
    dds_entity_t t_flutter, r_flutter, rc_flutter;    /* 0 when the flutter topic is not available */
    char warning[FV_ERROR_MSG_LEN];
    long rejected;
    fv_error why;                /* of the last rejected sample */
};

/* The flutter reader is optional: a monitor whose DDS Security permissions
 * predate the topic still follows the iterations. */
static void open_flutter(fvc_monitor *m)
{
    dds_qos_t *q = fvw_qos_flutter();
    dds_entity_t t = dds_create_topic(m->participant, &flexvlm_FlutterStatus_desc, FVW_TOPIC_FLUTTER, q, NULL);
    dds_entity_t r = t < 0 ? t : dds_create_reader(fvw_subscriber(m->participant, fvw_service()), t, q, NULL);
    dds_entity_t c = r < 0 ? r : dds_create_readcondition(r, DDS_ANY_STATE);
    dds_return_t a = c < 0 ? c : dds_waitset_attach(m->ws, c, 1);
    dds_delete_qos(q);
    if (a < 0) {
        snprintf(m->warning, sizeof m->warning, "no flutter sweeps: dds: %s topic %s: %s", FVW_TOPIC_FLUTTER,
                 t < 0 ? "topic" : r < 0 ? "reader" : "waitset", dds_strretcode(a));
        return;
    }
    m->t_flutter = t;
    m->r_flutter = r;
    m->rc_flutter = c;
}

const char *fvc_monitor_warning(const fvc_monitor *m) { return m->warning[0] ? m->warning : NULL; }

int fvc_monitor_create(int domain_id, fvc_monitor **out, fv_error *err)
{
    *out = NULL;
    fvc_monitor *m = calloc(1, sizeof *m);
    if (!m)
        return fv_fail(err, FV_ERR_NOMEM, "monitor: out of memory");
    dds_domainid_t dom;
    int rc = fvw_service_check(err);  /* FLEXVLM_SERVICE='*' would listen to every service */
    if (!rc)
        rc = fvw_domain_id(domain_id, "domain_id", &dom, err);
    if (rc) {
        free(m);
        return rc;
    }
    m->participant = dds_create_participant(dom, NULL, NULL);
    if (m->participant < 0) {
        rc = fvw_participant_error(dom, m->participant, err);
        free(m);
        return rc;
    }
    dds_qos_t *qit = fvw_qos_iteration(), *qpres = fvw_qos_presence();
    m->t_iteration = dds_create_topic(m->participant, &flexvlm_IterationStatus_desc, FVW_TOPIC_ITERATION, qit, NULL);
    m->t_status = dds_create_topic(m->participant, &flexvlm_ServerStatus_desc, FVW_TOPIC_STATUS, qpres, NULL);
    if (m->t_iteration < 0 || m->t_status < 0)
        rc = fvc_dds_fail(err, m->t_iteration < 0 ? m->t_iteration : m->t_status, "monitor topics");
    if (!rc) {
        /* Shared topics live in the service partition (FLEXVLM_SERVICE). */
        dds_entity_t sub = fvw_subscriber(m->participant, fvw_service());
        m->r_iteration = dds_create_reader(sub, m->t_iteration, qit, NULL);
        m->r_status = dds_create_reader(sub, m->t_status, qpres, NULL);
        if (m->r_iteration < 0 || m->r_status < 0)
            rc = fvc_dds_fail(err, m->r_iteration < 0 ? m->r_iteration : m->r_status, "monitor readers");
    }
    dds_delete_qos(qit);
    dds_delete_qos(qpres);
    if (!rc) {
        m->ws = dds_create_waitset(m->participant);
        m->rc = dds_create_readcondition(m->r_iteration, DDS_ANY_STATE);
        if (m->ws < 0 || m->rc < 0 || dds_waitset_attach(m->ws, m->rc, 0) < 0)
            rc = fv_fail(err, FV_ERR_EXTERNAL, "dds: monitor waitset");
    }
    if (!rc)
        open_flutter(m);
    if (rc) {
        fvc_monitor_destroy(m);
        return rc;
    }
    *out = m;
    return FV_OK;
}

void fvc_monitor_destroy(fvc_monitor *m)
{
    if (!m)
        return;
    if (m->participant > 0)
        dds_delete(m->participant);
    free(m);
}

/* 0, or FV_ERR_INVALID naming the field (the sample is then not used). */
int fvc_iteration_from_wire(const flexvlm_IterationStatus *s, double source_time, fvc_iteration_sample *o,
                            fv_error *err)
{
    memset(o, 0, offsetof(fvc_iteration_sample, strip_y));
    if (fvw_path_check((int32_t)s->solve_path, "IterationStatus.solve_path", err))
        return FV_ERR_INVALID;
    if (s->krylov_iterations < 0)
        return fv_fail(err, FV_ERR_INVALID, "IterationStatus.krylov_iterations: %d is negative",
                       (int)s->krylov_iterations);
    o->path = (fv_solve_path)s->solve_path;
    o->krylov_iterations = s->krylov_iterations;
    o->refactorised = o->path == FV_PATH_REFACTORISED || o->path == FV_PATH_KRYLOV_REFACTORISED;
    fvw_id_hex(s->client_id, o->client_hex);
    fvc_copy_wire_text(o->client_name, sizeof o->client_name, s->client_name);
    fvc_copy_wire_text(o->case_name, sizeof o->case_name, s->case_name);
    o->case_handle = s->case_handle;
    o->increment = s->increment;
    o->n_increments = s->n_increments;
    o->iteration = s->iteration;
    o->residual = s->residual;
    o->CL = s->CL;
    o->CDi = s->CDi;
    o->tip_deflection = s->tip_deflection;
    o->solve_time = s->solve_time;
    o->converged = s->converged;
    o->source_time = source_time;
    uint32_t n = s->strip_y._length < s->strip_load._length ? s->strip_y._length : s->strip_load._length;
    if (n > FVC_MONITOR_MAX_STRIPS)
        n = FVC_MONITOR_MAX_STRIPS;
    o->n_strips = (int)n;
    for (uint32_t i = 0; i < n; i++) {
        o->strip_y[i] = s->strip_y._buffer[i];
        o->strip_load[i] = s->strip_load._buffer[i];
    }
    return FV_OK;
}

#define TAKE_BATCH 16

/* Takes up to max valid samples from rd, each handed to one(m, sample,
 * info, out, k) for the k-th output, which returns 0 for a sample it drops;
 * *n counts those kept. */
typedef int (*take_one_fn)(fvc_monitor *m, const void *, const dds_sample_info_t *, void *, int);
static int take_all(fvc_monitor *m, dds_entity_t rd, int max, int *n, take_one_fn one, void *out, fv_error *err)
{
    *n = 0;
    while (rd && *n < max) {
        void *ptrs[TAKE_BATCH] = {0};
        dds_sample_info_t info[TAKE_BATCH];
        int want = max - *n < TAKE_BATCH ? max - *n : TAKE_BATCH;
        dds_return_t got = dds_take(rd, ptrs, info, (size_t)want, (uint32_t)want);
        if (got < 0)
            return fvc_dds_fail(err, got, "monitor take");
        if (got == 0)
            break;
        for (int i = 0; i < got; i++)
            if (info[i].valid_data && one(m, ptrs[i], &info[i], out, *n))
                (*n)++;
        dds_return_loan(rd, ptrs, got);
    }
    return FV_OK;
}

/* A sample out of range is dropped and counted (fvc_monitor_rejected). */
static int one_iteration(fvc_monitor *m, const void *sample, const dds_sample_info_t *si, void *out, int k)
{
    if (fvc_iteration_from_wire(sample, (double)si->source_timestamp * 1e-9, (fvc_iteration_sample *)out + k,
                                &m->why) == FV_OK)
        return 1;
    m->rejected++;
    return 0;
}

/* A bad flutter sample is kept, flagged (fvc_flutter_sample.bad). */
static int one_flutter(fvc_monitor *m, const void *sample, const dds_sample_info_t *si, void *out, int k)
{
    (void)m;
    fvc_flutter_sample *o = (fvc_flutter_sample *)out + k;
    fv_error why;
    o->bad = fvc_flutter_from_wire(sample, (double)si->source_timestamp * 1e-9, &o->st, &why) != FV_OK;
    snprintf(o->problem, sizeof o->problem, "%s", o->bad ? why.msg : "");
    return 1;
}

int fvc_monitor_take(fvc_monitor *m, fvc_iteration_sample *buf, int max, double timeout, int *n,
                     fv_error *err)
{
    *n = 0;
    dds_return_t w = dds_waitset_wait(m->ws, NULL, 0, timeout > 0 ? DDS_SECS(timeout) : 0);
    if (w < 0)
        return fvc_dds_fail(err, w, "monitor wait");
    return take_all(m, m->r_iteration, max, n, one_iteration, buf, err);
}

int fvc_monitor_take_flutter(fvc_monitor *m, fvc_flutter_sample *buf, int max, int *n, fv_error *err)
{
    return take_all(m, m->r_flutter, max, n, one_flutter, buf, err);
}

const char *fvc_monitor_rejected(const fvc_monitor *m, long *count)
{
    if (count)
        *count = m->rejected;
    return m->rejected ? m->why.msg : NULL;
}

int fvc_monitor_servers_alive(fvc_monitor *m)
{
    dds_liveliness_changed_status_t st;
    if (dds_get_liveliness_changed_status(m->r_status, &st) < 0)
        return 0;
    return (int)st.alive_count;
}
