/* Integration test: every accepted request gets a reply, and a case that
 * cannot fit the cache budget is refused at open (issue 10).
 * Server with --cache-mb 32. A client opens a 16 x 115 plate (1840 panels,
 * about 27 MB of solver memory) and writes, without waiting, a loads request
 * (its first factorisation takes 0.15 s on a quiet machine: with 1600 panels
 * it took 0.1 s, no longer than the pause below, and the close was done
 * before the next requests came), a close and, 0.03 s later, three more
 * loads requests, which are queued behind the close:
 * each must be answered with status UNKNOWN_CASE and "case closed while
 * this request was queued" (they were freed unanswered before). Then a second
 * 1600-panel case is accepted, a 24 x 128 plate (3072 panels, about 75 MB)
 * is refused with a message naming cache_budget_mb and the sizes, and the
 * server keeps serving the first case. */
#include "driver.h"
#include "client_internal.h"
#include "fvtest.h"
#include "relcommon.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define N_BEHIND 3  /* with the first reply, within FVW_REPLY_DEPTH (KEEP_LAST 16) */

static int accept_any(const void *sample, void *arg)
{
    (void)sample;
    (void)arg;
    return 1;
}

static void write_loads(fvc_client *c, const fvc_case_info *ci, uint64_t seq)
{
    flexvlm_LoadsRequest req;
    memset(&req, 0, sizeof req);
    memcpy(req.client_id, c->id, 16);
    req.seq = seq;
    req.case_handle = ci->handle;
    req.nodes._buffer = ci->nodes;
    req.nodes._length = req.nodes._maximum = 3u * (uint32_t)ci->n_nodes;
    FVT_CHECK(dds_write(c->w_loads, &req) == DDS_RETCODE_OK);
}

static void queued_behind_close(fvc_client *c)
{
    char *json = rel_plate_json("replies", 16, 115);
    fvc_case_info ci;
    fv_error err;
    FVT_CHECK(fvc_open_case(c, json, NULL, &ci, &err) == 0);
    free(json);
    if (fvt_failures)
        return;
    uint64_t first = c->next_seq++, close_seq = c->next_seq++, behind[N_BEHIND];
    write_loads(c, &ci, first);
    flexvlm_CloseCaseRequest cr;
    memset(&cr, 0, sizeof cr);
    memcpy(cr.client_id, c->id, 16);
    cr.seq = close_seq;
    cr.case_handle = ci.handle;
    FVT_CHECK(dds_write(c->w_close, &cr) == DDS_RETCODE_OK);
    /* the close is taken (queued) before these arrive, while the first
     * factorisation still runs (0.15 s on a quiet machine, longer loaded) */
    nanosleep(&(struct timespec){ 0, 30000000 }, NULL);
    for (int i = 0; i < N_BEHIND; i++) {
        behind[i] = c->next_seq++;
        write_loads(c, &ci, behind[i]);
    }
    int got_first = 0, got_behind = 0, got_close = 0;
    double deadline = fv_monotonic_seconds() + 20.0;
    while (got_first + got_behind < 1 + N_BEHIND && fv_monotonic_seconds() < deadline) {
        flexvlm_LoadsReply r;
        memset(&r, 0, sizeof r);
        if (fvc_wait_sample(c, c->r_loads_reply, &flexvlm_LoadsReply_desc, &r, accept_any, NULL, 1.0) != FV_OK)
            continue;
        if (r.seq == first) {
            printf("loads seq %llu (first): status %d %s\n", (unsigned long long)r.seq, r.status, r.message);
            FVT_CHECK(r.status == 0);
            got_first++;
        } else {
            for (int i = 0; i < N_BEHIND; i++)
                if (r.seq == behind[i]) {
                    printf("loads seq %llu (behind the close): status %d %s\n", (unsigned long long)r.seq, r.status,
                           r.message);
                    FVT_CHECK(r.status == flexvlm_STATUS_UNKNOWN_CASE);
                    FVT_CHECK(r.message && strstr(r.message, "case closed while this request was queued"));
                    got_behind++;
                }
        }
        dds_sample_free(&r, &flexvlm_LoadsReply_desc, DDS_FREE_CONTENTS);
    }
    flexvlm_CloseCaseReply r;
    memset(&r, 0, sizeof r);
    if (fvc_wait_sample(c, c->r_close_reply, &flexvlm_CloseCaseReply_desc, &r, accept_any, NULL, 5.0) == FV_OK) {
        printf("close seq %llu: status %d %s\n", (unsigned long long)r.seq, r.status, r.message);
        got_close = r.seq == close_seq && r.status == 0;
        dds_sample_free(&r, &flexvlm_CloseCaseReply_desc, DDS_FREE_CONTENTS);
    }
    printf("replies: first %d/1, queued behind the close %d/%d, close %d/1\n", got_first, got_behind, N_BEHIND,
           got_close);
    FVT_CHECK(got_first == 1);
    FVT_CHECK(got_behind == N_BEHIND);
    FVT_CHECK(got_close == 1);
    fvc_case_info_free(&ci);
}

static void budget_at_open(fvc_client *c)
{
    char *small = rel_plate_json("fits", 16, 100), *big = rel_plate_json("too-big", 24, 128);
    fvc_case_info ci, cb;
    fv_error err;
    FVT_CHECK(fvc_open_case(c, small, NULL, &ci, &err) == 0);
    int rc = fvc_open_case(c, big, NULL, &cb, &err);
    printf("open of 3072 panels with --cache-mb 32: rc %d: %s\n", rc, err.msg);
    FVT_CHECK(rc == FV_ERR_LIMIT);
    FVT_CHECK(strstr(err.msg, "3072 panels need") != NULL);
    FVT_CHECK(strstr(err.msg, "cache_budget_mb (--cache-mb) = 32 MB (33554432 bytes)") != NULL);
    /* 3072^2 doubles + 3072 pivots, plus the O(N) arrays */
    size_t need = 0;
    const char *p = strstr(err.msg, "need ");
    FVT_CHECK(p && sscanf(p, "need %zu", &need) == 1);
    printf("needed bytes %zu (matrix alone %zu)\n", need, (size_t)3072 * 3072 * 8 + 3072 * 4);
    FVT_CHECK(need >= (size_t)3072 * 3072 * 8 + 3072 * 4 && need < (size_t)3072 * 3072 * 8 * 11 / 10);
    if (rc == 0)
        fvc_case_info_free(&cb);
    fv_results res;
    memset(&res, 0, sizeof res);
    fvc_loads_info li;
    FVT_CHECK(fvc_request_loads(c, ci.handle, 1, 0, ci.nodes, 3 * ci.n_nodes, NULL, NULL, &res, &li, &err) == 0);
    printf("first case still served: CL %.6f\n", res.CL);
    FVT_CHECK(res.CL > 0.1 && res.CL < 1.0);
    FVT_CHECK(fvc_close_case(c, ci.handle, NULL, &err) == 0);
    fv_results_free(&res);
    fvc_case_info_free(&ci);
    free(small);
    free(big);
}

int main(void)
{
    fvp_test_env(141);
    fvp_child srv;
    const char *extra[] = { "--cache-mb", "32", NULL };
    FVT_CHECK(fvd_start_server(&srv, "test-replies", extra));
    fvc_client *c = fvd_connect("replies", 30.0);
    FVT_CHECK(c != NULL);
    if (c) {
        queued_behind_close(c);
        budget_at_open(c);
        fvc_server_info st;
        FVT_CHECK(fvd_wait_status(c, 0, 1, 10.0, &st));
        fvc_disconnect(c);
    }
    int rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    return fvt_finish("server replies");
}
