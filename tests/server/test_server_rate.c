/* The per-client request rate limit: a client that sends faster than
 * max_request_rate gets FV_ERR_LIMIT naming the limit once its one-second
 * burst is used up, and is served again after a pause; another client is
 * not affected by the first one's bucket. The limit comes before the reply
 * cache (issue 10): 30 quick resends of one seq are answered from the cache
 * only while the bucket lasts, the rest refused (before the fix all 30 came
 * from the cache: a tiny request buying unlimited cached replies). */
#include "driver.h"
#include "fvtest.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Sends n quick requests; counts the answered and the rate-limited ones. */
static void burst(fvc_client *c, uint64_t handle, int n, int *ok, int *limited)
{
    fvc_call call = {.timeout = 10.0, .retries = 0};
    fv_results res;
    memset(&res, 0, sizeof res);
    fv_error err;
    *ok = *limited = 0;
    for (int k = 0; k < n; k++) {
        int rc = fvc_request_loads(c, handle, 1, k + 1, NULL, 0, NULL, &call, &res, NULL, &err);
        *ok += rc == FV_OK;
        *limited += rc == FV_ERR_LIMIT && strstr(err.msg, "max_request_rate = 5") != NULL;
    }
    fv_results_free(&res);
}

int main(void)
{
    fvp_test_env(78);
    char path[1024];
    fvp_example("ae249_4x10.json", path, sizeof path);
    char *json = fvt_read_file(path);
    FVT_CHECK(json != NULL);
    const char *extra[] = {"--max-request-rate", "5", NULL};
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "rate-test", extra));
    fvc_client *a = fvd_connect("fast", 20.0), *b = fvd_connect("calm", 20.0);
    FVT_CHECK(a && b);
    fvc_case_info ca, cb;
    memset(&ca, 0, sizeof ca);
    memset(&cb, 0, sizeof cb);
    fvc_call call = {.timeout = 10.0, .retries = 0};
    fv_error err;
    FVT_CHECK(a && fvc_open_case(a, json, &call, &ca, &err) == FV_OK);
    FVT_CHECK(b && fvc_open_case(b, json, &call, &cb, &err) == FV_OK);

    int ok = 0, limited = 0;
    burst(a, ca.handle, 12, &ok, &limited);
    printf("fast client, 12 requests at once: %d answered, %d refused by the rate limit\n", ok, limited);
    FVT_CHECK(ok >= 3 && ok <= 6);       /* the burst of 5 less the open, plus refills meanwhile */
    FVT_CHECK(ok + limited == 12);
    int ok_b = 0, lim_b = 0;
    burst(b, cb.handle, 3, &ok_b, &lim_b);
    FVT_CHECK(ok_b == 3);
    sleep(1);
    burst(a, ca.handle, 2, &ok, &limited);
    FVT_CHECK(ok == 2);

    /* resends of one seq: cached replies only within the rate */
    sleep(1);
    fv_results res;
    memset(&res, 0, sizeof res);
    FVT_CHECK(fvc_request_loads(a, ca.handle, 2, 0, NULL, 0, NULL, &call, &res, NULL, &err) == FV_OK);
    int cached = 0, refused = 0;
    for (int k = 0; k < 30; k++) {
        fvc_loads_info li;
        int rc = fvc_resend_last_loads(a, &call, &res, &li, &err);
        cached += rc == FV_OK && li.from_cache;
        refused += rc == FV_ERR_LIMIT && strstr(err.msg, "max_request_rate = 5") != NULL;
    }
    printf("30 resends of one seq at rate 5/s: %d answered from the reply cache, %d refused by the rate limit\n",
           cached, refused);
    FVT_CHECK(cached <= 6);
    FVT_CHECK(cached + refused == 30);
    fv_results_free(&res);

    fvc_case_info_free(&ca);
    fvc_case_info_free(&cb);
    fvc_disconnect(a);
    fvc_disconnect(b);
    FVT_CHECK(fvd_stop_server(&srv) == 0);
    free(json);
    return fvt_finish("test_server_rate");
}
