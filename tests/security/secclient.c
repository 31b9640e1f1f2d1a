/* secclient: a real flexvlm client (clients/common library, no DDS code of
 * its own) for the DDS Security tests. It connects, opens a case, sends N
 * loads requests and cross-checks the server's CL and CDi against an
 * in-process solve of the same case, printing "key value" lines. Its
 * identity and reply partition come only from the environment
 * (CYCLONEDDS_URI, FLEXVLM_CLIENT_ID), which is exactly how a deployed
 * client would be secured. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "flexvlm_client.h"
#include "flexvlm/flexvlm.h"
#include "flexvlm/clock.h"

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
        free(s);
        s = NULL;
    }
    if (s)
        s[n] = '\0';
    fclose(f);
    return s;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* In-process reference: the same case solved by the library directly. */
static int local_solve(const char *json, double *cl, double *cdi)
{
    fv_error err;
    fv_error_clear(&err);
    fv_case cs;
    fv_mesh m;
    fv_solver *s = NULL;
    fv_results r;
    memset(&m, 0, sizeof m);
    memset(&r, 0, sizeof r);
    fv_case_init(&cs);
    int rc = fv_case_parse_json(json, &cs, &err);
    if (rc)
        return rc;
    rc = fv_mesh_build(&cs, &m, &err);
    if (!rc)
        rc = fv_solver_create(&cs, &m, &s, &err);
    if (!rc)
        rc = fv_solver_results_alloc(s, &r, &err);
    if (!rc)
        rc = fv_solver_solve(s, NULL, NULL, &r, &err);
    if (!rc) {
        *cl = r.CL;
        *cdi = r.CDi;
    }
    fv_results_free(&r);
    fv_solver_destroy(s);
    fv_mesh_free(&m);
    fv_case_free(&cs);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: secclient DOMAIN CASE.json N [CONNECT_TIMEOUT_S [LINGER_S]]\n");
        return 2;
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    int n = atoi(argv[3]);
    char *json = read_text(argv[2]);
    if (!json) {
        printf("case unreadable\n");
        return 2;
    }
    fvc_options o;
    fvc_options_init(&o);
    o.name = "secclient";
    o.domain_id = atoi(argv[1]);
    o.connect_timeout = argc > 4 ? atof(argv[4]) : 10.0;
    fv_error err;
    fv_error_clear(&err);
    fvc_client *c = NULL;
    double t0 = fv_monotonic_seconds();
    int rc = fvc_connect(&o, &c, &err);
    double t1 = fv_monotonic_seconds();
    if (rc) {
        printf("connect failed %s\n", err.msg);
        free(json);
        return 3;
    }
    printf("connect ok\nclient_id %s\nconnect_ms %.1f\n", fvc_client_id_hex(c),
           1e3 * (t1 - t0));
    fvc_call call = { 10.0, 1 };
    fvc_case_info ci;
    memset(&ci, 0, sizeof ci);
    rc = fvc_open_case(c, json, &call, &ci, &err);
    if (rc) {
        printf("open failed %s\n", err.msg);
        fvc_disconnect(c);
        free(json);
        return 4;
    }
    printf("open ok\npanels %d\n", ci.n_panels);
    double *rtt = calloc((size_t)(n > 0 ? n : 1), sizeof *rtt);
    int got = 0, published = 0;
    double cl = NAN, cdi = NAN;
    /* SECCLIENT_PAUSE_MS: think time between requests, like a structural
     * solve (used by the id-spoofing experiment of docs/SECURITY.md) */
    const char *pause = getenv("SECCLIENT_PAUSE_MS");
    long pause_ms = pause && *pause ? atol(pause) : 0;
    for (int i = 0; i < n; i++) {
        if (pause_ms > 0) {
            struct timespec ts = { pause_ms / 1000, (pause_ms % 1000) * 1000000L };
            nanosleep(&ts, NULL);
        }
        fv_results res;
        memset(&res, 0, sizeof res);
        fvc_loads_info info;
        rc = fvc_request_loads(c, ci.handle, 1, i + 1, NULL, 0, NULL, &call, &res, &info, &err);
        if (rc == 0 && info.status == 0) {
            rtt[got++] = info.t_round_trip;
            cl = res.CL;
            cdi = res.CDi;
            /* what a coupled client reports to monitors once per iteration */
            fvc_iteration it;
            memset(&it, 0, sizeof it);
            it.case_handle = ci.handle;
            it.case_name = ci.name;
            it.increment = 1;
            it.n_increments = 1;
            it.iteration = i + 1;
            it.residual = NAN;
            it.CL = res.CL;
            it.CDi = res.CDi;
            it.solve_time = info.t_solve;
            it.path = info.path;
            it.krylov_iterations = info.krylov_iterations;
            it.converged = i == n - 1;
            if (fvc_publish_iteration(c, &it, &err) == 0)
                published++;
        } else {
            printf("loads failed %s\n", err.msg);
        }
        fv_results_free(&res);
        if (rc)
            break;
    }
    printf("replies %d\niterations_published %d\n", got, published);
    if (got > 0) {
        qsort(rtt, (size_t)got, sizeof *rtt, cmp_double);
        printf("rtt_median_us %.1f\n", 1e6 * rtt[got / 2]);
    }
    double cl_ref = NAN, cdi_ref = NAN;
    if (local_solve(json, &cl_ref, &cdi_ref) == 0)
        printf("CL_server %.17g\nCL_local %.17g\nCDi_server %.17g\nCDi_local %.17g\n", cl, cl_ref, cdi, cdi_ref);
    /* Iteration status is TRANSIENT_LOCAL in the writer: staying a little
     * lets a monitor still finishing its handshake get this run's history. */
    double linger = argc > 5 ? atof(argv[5]) : 0.0;
    if (linger > 0) {
        struct timespec ts = { (time_t)linger, (long)((linger - (double)(time_t)linger) * 1e9) };
        nanosleep(&ts, NULL);
    }
    rc = fvc_close_case(c, ci.handle, &call, &err);
    printf("close %s\n", rc ? "failed" : "ok");
    fvc_case_info_free(&ci);
    fvc_disconnect(c);
    free(rtt);
    free(json);
    return got == n ? 0 : 5;
}
