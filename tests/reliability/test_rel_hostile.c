/* Limits a client cannot exceed and geometry that would make the solver
 * misbehave, through a real server. Limits (server started with
 * --max-panels 2000 --max-cases-per-client 2 --max-message-kb 256
 * --max-inflight 4 --max-clients 2): each must come back as FV_ERR_LIMIT
 * naming the limit. Hostile deformed geometry (a collapsed panel, a wing
 * folded onto the symmetry plane, one mirrored through it, every node on one
 * point, a tip thrown to 1e300, a wing shrunk to 1e-300): each reply is
 * either an error naming the problem or finite numbers, never a NaN. After
 * it all the server answers a normal request exactly as in-process.
 * The server has no request-rate limit (server/config.c): not tested.
 * argv[1] = "known": also assert the absurd flow overrides (speed 1e300,
 * or alpha 89.9 with speed and density 1e-300) that still give non-finite
 * replies (docs/RELIABILITY.md, known issues). */
#include "client_internal.h"
#include "reldriver.h"
#include "relcommon.h"
#include "fvtest.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int limit_error(int rc, const fv_error *err, const char *name, const char *what)
{
    int ok = rc == FV_ERR_LIMIT && strstr(err->msg, name) != NULL;
    printf("limit %-24s -> rc %d: %s%s\n", what, rc, err->msg, ok ? "" : "   <-- UNEXPECTED");
    return ok;
}

/* An error reply naming something, or a finite answer. */
static int safe_reply(int rc, const fv_error *err, const fv_results *r, const char *what)
{
    int ok = rc ? err->msg[0] != '\0' : rel_results_finite(r);
    printf("hostile %-30s -> %s%s%s\n", what, rc ? "error: " : "answered, all finite: ",
           rc ? err->msg : (ok ? "yes" : "NO"), ok ? "" : "   <-- NaN/inf IN A REPLY");
    return ok;
}

/* max_inflight: pipeline 8 requests of a case whose refactorisation takes a
 * while, then collect the 8 replies by seq. */
static void check_inflight(fvc_client *c, const fvc_case_info *ci)
{
    flexvlm_LoadsRequest req;
    memset(&req, 0, sizeof req);
    int nv = 3 * ci->n_nodes;
    double *x = malloc(sizeof(double) * (size_t)nv);
    req.nodes._buffer = x;
    req.nodes._length = req.nodes._maximum = (uint32_t)nv;
    memcpy(req.client_id, c->id, 16);
    req.case_handle = ci->handle;
    uint64_t first = c->next_seq;
    for (int k = 0; k < 8; k++) {
        rel_deform(ci->nodes, ci->n_nodes, k, 3, x);
        req.seq = c->next_seq++;
        dds_write(c->w_loads, &req);
    }
    int ok = 0, limited = 0, got = 0;
    char msg[FV_ERROR_MSG_LEN] = "";
    double deadline = fv_monotonic_seconds() + 60.0;
    while (got < 8 && fv_monotonic_seconds() < deadline) {
        flexvlm_LoadsReply rep;
        memset(&rep, 0, sizeof rep);
        void *buf[1] = { &rep };
        dds_sample_info_t info;
        if (dds_take(c->r_loads_reply, buf, &info, 1, 1) > 0) {
            if (info.valid_data && rep.seq >= first && rep.seq < first + 8) {
                got++;
                if (rep.status == 0)
                    ok++;
                else if (rep.status == FV_ERR_LIMIT && strstr(rep.message, "max_inflight")) {
                    limited++;
                    snprintf(msg, sizeof msg, "%s", rep.message);
                }
            }
            dds_sample_free(&rep, &flexvlm_LoadsReply_desc, DDS_FREE_CONTENTS);
        } else {
            dds_waitset_wait(c->ws, NULL, 0, DDS_MSECS(10));
        }
    }
    printf("limit %-24s -> 8 pipelined requests: %d answered, %d refused (%s), %d replies seen\n", "max_inflight",
           ok, limited, msg, got);
    FVT_CHECK(limited >= 1 && ok >= 4);
    free(x);
}

int main(int argc, char **argv)
{
    rel_single_thread_blas(argv);
    int known = argc > 1 && strcmp(argv[1], "known") == 0;
    fvp_test_env(106);
    fvp_child srv;
    const char *extra[] = { "--max-panels", "2000", "--max-cases-per-client", "2", "--max-message-kb", "256",
                            "--max-inflight", "4", "--max-clients", "2", NULL };
    FVT_CHECK(fvd_start_server(&srv, "rel-hostile", extra));
    fvc_client *c = fvd_connect("hostile", 30.0);
    FVT_CHECK(c != NULL);
    if (!c) {
        fvd_stop_server(&srv);
        return fvt_finish("hostile");
    }
    fv_error err;
    fvc_case_info ci, c2, c3;

    /* ---- Limits -------------------------------------------------------- */
    char *many = rel_plate_json("many", 50, 50);
    FVT_CHECK(limit_error(fvc_open_case(c, many, NULL, &c3, &err), &err, "max_panels", "2500 panels"));
    free(many);
    size_t pad_n = 300 * 1024;
    char *base = rel_plate_json("pad", 4, 10), *pad = malloc(strlen(base) + pad_n + 64);
    snprintf(pad, strlen(base) + pad_n + 64, "{\"description\": \"%*s\",%s", (int)pad_n, "x", base + 1);
    FVT_CHECK(limit_error(fvc_open_case(c, pad, NULL, &c3, &err), &err, "max_message_kb", "300 kB case JSON"));
    free(pad);
    free(base);

    char *json = rel_plate_json("hostile", 10, 100);
    FVT_CHECK(fvc_open_case(c, json, NULL, &ci, &err) == 0);
    char *small = rel_plate_json("second", 4, 10);
    FVT_CHECK(fvc_open_case(c, small, NULL, &c2, &err) == 0);
    FVT_CHECK(limit_error(fvc_open_case(c, small, NULL, &c3, &err), &err, "max_cases_per_client", "third case"));

    fv_results r;
    memset(&r, 0, sizeof r);
    fvc_loads_info info;
    int nv = 3 * ci.n_nodes;
    double *big = calloc(40000, sizeof(double));
    for (int i = 0; i < 40000; i++)
        big[i] = 1e-3 * i;
    FVT_CHECK(limit_error(fvc_request_loads(c, ci.handle, 1, 1, big, 40000, NULL, NULL, &r, &info, &err), &err,
                          "max_message_kb", "320 kB node array"));
    free(big);
    check_inflight(c, &ci);

    fvc_client *second = fvd_connect("second", 30.0);
    FVT_CHECK(second != NULL);
    fvc_options o;
    fvc_options_init(&o);
    o.name = "third";
    o.connect_timeout = 20;
    fvc_client *third = NULL;
    int rc = fvc_connect(&o, &third, &err);
    FVT_CHECK(limit_error(rc, &err, "max_clients", "third client"));
    fvc_disconnect(third);
    fvc_disconnect(second);

    /* ---- Hostile geometry ---------------------------------------------- */
    double *x = malloc(sizeof(double) * (size_t)nv);
    const int *k0 = ci.connectivity;  /* LE_A, TE_A, TE_B, LE_B */
    int n = ci.n_nodes, it = 10;

    memcpy(x, ci.nodes, sizeof(double) * (size_t)nv);
    memcpy(x + 3 * k0[3], x + 3 * k0[0], 3 * sizeof(double));
    memcpy(x + 3 * k0[2], x + 3 * k0[1], 3 * sizeof(double));
    rc = fvc_request_loads(c, ci.handle, 1, it++, x, nv, NULL, NULL, &r, &info, &err);
    FVT_CHECK(rc != 0 && safe_reply(rc, &err, &r, "collapsed panel 0"));

    for (int i = 0; i < n; i++) {
        x[3 * i] = ci.nodes[3 * i];
        x[3 * i + 1] = 0.0;
        x[3 * i + 2] = ci.nodes[3 * i + 2] + ci.nodes[3 * i + 1];
    }
    rc = fvc_request_loads(c, ci.handle, 1, it++, x, nv, NULL, NULL, &r, &info, &err);
    FVT_CHECK(safe_reply(rc, &err, &r, "wing folded onto y = 0"));

    for (int i = 0; i < n; i++) {
        memcpy(x + 3 * i, ci.nodes + 3 * i, 3 * sizeof(double));
        x[3 * i + 1] = -ci.nodes[3 * i + 1];
    }
    rc = fvc_request_loads(c, ci.handle, 1, it++, x, nv, NULL, NULL, &r, &info, &err);
    FVT_CHECK(safe_reply(rc, &err, &r, "wing mirrored to y < 0"));

    for (int i = 0; i < nv; i++)
        x[i] = 0.01;
    rc = fvc_request_loads(c, ci.handle, 1, it++, x, nv, NULL, NULL, &r, &info, &err);
    FVT_CHECK(rc != 0 && safe_reply(rc, &err, &r, "every node on one point"));

    memcpy(x, ci.nodes, sizeof(double) * (size_t)nv);
    x[nv - 1] = 1e300;
    x[nv - 2] = 1e300;
    rc = fvc_request_loads(c, ci.handle, 1, it++, x, nv, NULL, NULL, &r, &info, &err);
    FVT_CHECK(safe_reply(rc, &err, &r, "tip node at 1e300"));

    for (int i = 0; i < nv; i++)
        x[i] = 1e-300 * ci.nodes[i];
    rc = fvc_request_loads(c, ci.handle, 1, it++, x, nv, NULL, NULL, &r, &info, &err);
    FVT_CHECK(safe_reply(rc, &err, &r, "wing shrunk by 1e-300"));

    for (int i = 0; i < n; i++) {
        memcpy(x + 3 * i, ci.nodes + 3 * i, 3 * sizeof(double));
        x[3 * i + 2] = 0.35 * sin(60.0 * ci.nodes[3 * i + 1]);
    }
    rc = fvc_request_loads(c, ci.handle, 1, it++, x, nv, NULL, NULL, &r, &info, &err);
    FVT_CHECK(safe_reply(rc, &err, &r, "wing crumpled (z = 0.35 sin 60y)"));

    /* Absurd but admitted flow overrides (known issue, see the header). */
    fvc_flow f1 = { -45.0, 1e300, 1e300, 0.0 }, f2 = { 89.9, 1e-300, 1e-300, 0.0 };
    fv_results r1, r2;
    memset(&r1, 0, sizeof r1);
    memset(&r2, 0, sizeof r2);
    rc = fvc_request_loads(c, c2.handle, 1, 1, NULL, 0, &f1, NULL, &r1, &info, &err);
    int s1 = safe_reply(rc, &err, &r1, "flow speed = density = 1e300");
    rc = fvc_request_loads(c, c2.handle, 1, 2, NULL, 0, &f2, NULL, &r2, &info, &err);
    int s2 = safe_reply(rc, &err, &r2, "flow alpha 89.9, q ~ 1e-900");
    if (known) {
        FVT_CHECK(s1);
        FVT_CHECK(s2);
    }

    /* The server still answers a normal request exactly as in-process. */
    fv_case cs;
    fv_mesh m;
    fv_solver *ls = NULL;
    fv_results lr;
    memset(&m, 0, sizeof m);
    memset(&lr, 0, sizeof lr);
    fv_case_init(&cs);
    FVT_CHECK(!fv_case_parse_json(json, &cs, &err) && !fv_mesh_build(&cs, &m, &err) &&
              !fv_solver_create(&cs, &m, &ls, &err) && !fv_solver_results_alloc(ls, &lr, &err));
    rel_deform(ci.nodes, n, 5, 5, x);
    FVT_CHECK(fvc_request_loads(c, ci.handle, 1, it++, x, nv, NULL, NULL, &r, &info, &err) == 0);
    FVT_CHECK(fv_solver_solve(ls, x, NULL, &lr, &err) == 0);
    FVT_CHECK(rel_results_differ(&r, &lr) == NULL);
    printf("afterwards a normal request is answered bit for bit as in-process: %s\n",
           rel_results_differ(&r, &lr) ? "NO" : "yes");

    fv_solver_destroy(ls);
    fv_results_free(&lr);
    fv_mesh_free(&m);
    fv_case_free(&cs);
    fv_results_free(&r);
    fv_results_free(&r1);
    fv_results_free(&r2);
    free(x);
    fvc_case_info_free(&ci);
    fvc_case_info_free(&c2);
    free(json);
    free(small);
    fvc_disconnect(c);
    rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    return fvt_finish("hostile");
}
