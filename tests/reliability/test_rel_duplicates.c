/* Fault (c): lost and duplicated messages. A resent request (same seq, what
 * a retry after a lost reply sends) is answered from the reply cache:
 * from_cache set, the case's and the server's solve counters unchanged, the
 * same numbers. A retry sent while the original is still being solved (the
 * first attempt timed out) is dropped by the server: one solve, one reply.
 * A stale duplicate reply is never taken for the next request's answer. */
#include "reldriver.h"
#include "relcommon.h"
#include "fvtest.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int local_solver(const char *json, fv_case *cs, fv_mesh *m, fv_solver **s, fv_results *r)
{
    fv_error err;
    fv_case_init(cs);
    memset(m, 0, sizeof *m);
    int rc = fv_case_parse_json(json, cs, &err);
    if (!rc) rc = fv_mesh_build(cs, m, &err);
    if (!rc) rc = fv_solver_create(cs, m, s, &err);
    if (!rc) rc = fv_solver_results_alloc(*s, r, &err);
    if (rc)
        fprintf(stderr, "in-process: %s\n", err.msg);
    return rc;
}

/* Server solve counter after everything sent so far was handled. */
static uint64_t server_solves(fvc_client *c)
{
    fvc_server_info st;
    memset(&st, 0, sizeof st);
    for (int i = 0; i < 3; i++)
        fvc_server_status(c, &st, 1, 2.0, NULL);
    return st.solves;
}

int main(int argc, char **argv)
{
    (void)argc;
    rel_single_thread_blas(argv);
    fvp_test_env(103);
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "rel-dup", NULL));
    fvc_client *c = fvd_connect("dup", 30.0);
    FVT_CHECK(c != NULL);
    if (!c) {
        fvd_stop_server(&srv);
        return fvt_finish("duplicates");
    }
    fv_error err;
    char *json = rel_plate_json("dup", 6, 40);
    fv_case cs;
    fv_mesh m;
    fv_solver *ls = NULL;
    fv_results lr;
    memset(&lr, 0, sizeof lr);
    FVT_CHECK(local_solver(json, &cs, &m, &ls, &lr) == 0);
    fvc_case_info ci;
    FVT_CHECK(fvc_open_case(c, json, NULL, &ci, &err) == 0);
    int nv = 3 * ci.n_nodes;
    double *x = malloc(sizeof(double) * (size_t)nv);
    fv_results r, again, br;
    memset(&r, 0, sizeof r);
    memset(&again, 0, sizeof again);
    memset(&br, 0, sizeof br);
    fvc_loads_info info, ai;

    rel_deform(ci.nodes, ci.n_nodes, 1, 5, x);
    FVT_CHECK(fvc_request_loads(c, ci.handle, 1, 1, x, nv, NULL, NULL, &r, &info, &err) == 0);
    FVT_CHECK(fv_solver_solve(ls, x, NULL, &lr, &err) == 0);
    FVT_CHECK(rel_results_differ(&r, &lr) == NULL);
    uint64_t solves0 = server_solves(c);
    printf("first reply: seq %llu, case solves %ld, server solves %llu\n", (unsigned long long)info.seq,
           info.n_solve, (unsigned long long)solves0);
    for (int k = 0; k < 3; k++) {
        FVT_CHECK(fvc_resend_last_loads(c, NULL, &again, &ai, &err) == 0);
        FVT_CHECK(ai.from_cache == 1);
        FVT_CHECK(ai.seq == info.seq);
        FVT_CHECK(ai.n_solve == info.n_solve && ai.n_factorise == info.n_factorise);
        FVT_CHECK(rel_results_differ(&again, &r) == NULL);
    }
    uint64_t solves1 = server_solves(c);
    printf("after 3 resends: from_cache %d, server solves %llu (was %llu)\n", ai.from_cache,
           (unsigned long long)solves1, (unsigned long long)solves0);
    FVT_CHECK(solves1 == solves0);

    /* The next request gets its own answer, not a late cached duplicate. */
    rel_deform(ci.nodes, ci.n_nodes, 2, 5, x);
    FVT_CHECK(fvc_request_loads(c, ci.handle, 1, 2, x, nv, NULL, NULL, &r, &info, &err) == 0);
    FVT_CHECK(info.seq == ai.seq + 1 && info.from_cache == 0);
    FVT_CHECK(fv_solver_solve(ls, x, NULL, &lr, &err) == 0);
    FVT_CHECK(rel_results_differ(&r, &lr) == NULL);

    /* A retry of a request still being solved: a bigger case whose
     * refactorisation outlasts a tiny timeout, so the same seq is sent
     * several times while the first is in progress. */
    char *big_json = rel_plate_json("dup-big", 12, 160);
    fvc_case_info bi;
    FVT_CHECK(fvc_open_case(c, big_json, NULL, &bi, &err) == 0);
    double *bx = malloc(sizeof(double) * 3 * (size_t)bi.n_nodes);
    rel_deform(bi.nodes, bi.n_nodes, 3, 5, bx);
    uint64_t s_before = server_solves(c);
    fvc_call quick = { 0.02, 200 };
    int rc = fvc_request_loads(c, bi.handle, 1, 1, bx, 3 * bi.n_nodes, NULL, &quick, &br, &info, &err);
    FVT_CHECK(rc == 0);
    uint64_t s_after = server_solves(c);
    printf("impatient client: %d attempts of %.0f ms for one %d-panel refactorisation (server t_solve %.1f ms), "
           "server solves +%llu, case factorisations %ld\n",
           info.attempts, 1e3 * quick.timeout, bi.n_panels, 1e3 * info.t_solve,
           (unsigned long long)(s_after - s_before), info.n_factorise);
    FVT_CHECK(info.attempts >= 2);
    FVT_CHECK(s_after - s_before == 1);
    FVT_CHECK(info.n_factorise == 1 && info.n_solve == 1);

    fvc_case_info_free(&bi);
    free(bx);
    free(big_json);
    fv_results_free(&r);
    fv_results_free(&again);
    fv_results_free(&br);
    fv_results_free(&lr);
    fv_solver_destroy(ls);
    fv_mesh_free(&m);
    fv_case_free(&cs);
    fvc_case_info_free(&ci);
    free(x);
    free(json);
    fvc_disconnect(c);
    rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    return fvt_finish("duplicates");
}
