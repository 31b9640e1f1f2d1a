/* Several servers in one service (domain + partition), on loopback, with
 * real server processes and in-process clients over real DDS (issue 10):
 *  - 2 servers: 4 clients placed 2/2 (least loaded = fewest clients); each
 *    client's open + 3 loads requests are answered bitwise as in-process,
 *    and the servers' request and solve counters add up to exactly what was
 *    sent (no request processed by two servers);
 *  - a third server joins later: the next client goes to it, 9 clients end
 *    3/3/3; every server reports the other two as peers (ServerPeers);
 *  - --server / FLEXVLM_SERVER pick a server; an unknown one is an error
 *    listing the live servers; a protocol-1 client (hello in the service
 *    partition) is told to upgrade;
 *  - a second server started with an id already in use stops (exit 1);
 *  - a SIGKILLed server: its client's next request fails within the lease
 *    (not after the call timeout) saying the server is gone, the others
 *    drop it from their peers, and the survivors still answer. */
#include "driver.h"
#include "fvtest.h"
#include "pool_check.h"
#include "flexvlm/clock.h"

#include <dds/dds.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define MAXC 12

static const char *json;
static int n_requests_sent;
static double worst_gamma;

static void work(fvc_client *c) { fvpc_work(c, json, &n_requests_sent, &worst_gamma); }

int main(void)
{
    fvp_test_env(81);
    char path[1024];
    fvp_example("ae249_4x10.json", path, sizeof path);
    char *text = fvt_read_file(path);
    FVT_CHECK(text != NULL);
    json = text;
    fvp_child a, b, c3, dup;
    FVT_CHECK(fvd_start_server(&a, "pool-A", NULL));
    FVT_CHECK(fvd_start_server(&b, "pool-B", NULL));
    fvc_client *cl[MAXC] = { NULL };
    fvc_server_info pool[8];

    /* Wait for both before the first placement (a client connecting before
     * the second server exists rightly picks the only one). */
    fvc_options o;
    fvc_options_init(&o);
    o.name = "probe";
    o.server = "pool-B";
    o.connect_timeout = 20.0;
    fvc_client *probe = NULL;
    fv_error err;
    FVT_CHECK(fvc_connect(&o, &probe, &err) == FV_OK);
    FVT_CHECK(probe && fvpc_wait_pool(probe, 2, 1, 20.0, pool));
    FVT_CHECK(probe && strcmp(fvc_server_id(probe), "pool-B") == 0);
    /* probe counts as a client of pool-B: place 3 more, then B 2 and A 2 */
    cl[0] = probe;
    for (int i = 1; i < 4; i++) {
        char name[16];
        snprintf(name, sizeof name, "c%d", i);
        cl[i] = fvd_connect(name, 20.0);
        FVT_CHECK(cl[i] != NULL);
    }
    int on_a = fvpc_count_on(cl, 4, "pool-A"), on_b = fvpc_count_on(cl, 4, "pool-B");
    printf("2 servers, 4 clients: pool-A %d, pool-B %d\n", on_a, on_b);
    FVT_CHECK(on_a == 2 && on_b == 2);
    for (int i = 0; i < 4; i++)
        if (cl[i])
            work(cl[i]);
    /* every request processed by exactly one server */
    dds_sleepfor(DDS_MSECS(500));  /* a status period (200 ms) or two */
    int n = fvpc_pool_size(probe, pool, 8);
    unsigned long long req = 0, solves = 0;
    for (int i = 0; i < n; i++) {
        req += pool[i].requests;
        solves += pool[i].solves;
        printf("  %s: clients %d requests %llu solves %llu\n", pool[i].server_id, pool[i].clients,
               (unsigned long long)pool[i].requests, (unsigned long long)pool[i].solves);
        FVT_CHECK(pool[i].solves == 3ULL * 2);
    }
    printf("sent %d requests; the servers took %llu and solved %llu\n", n_requests_sent, req, solves);
    FVT_CHECK(n == 2 && req == (unsigned long long)n_requests_sent && solves == 12);

    /* a third server joins: the next client goes there, 9 end 3/3/3 */
    FVT_CHECK(fvd_start_server(&c3, "pool-C", NULL));
    FVT_CHECK(fvpc_wait_pool(probe, 3, 2, 20.0, pool));
    cl[4] = fvd_connect("c4", 20.0);
    FVT_CHECK(cl[4] && strcmp(fvc_server_id(cl[4]), "pool-C") == 0);
    for (int i = 5; i < 9; i++) {
        char name[16];
        snprintf(name, sizeof name, "c%d", i);
        cl[i] = fvd_connect(name, 20.0);
        FVT_CHECK(cl[i] != NULL);
    }
    on_a = fvpc_count_on(cl, 9, "pool-A");
    on_b = fvpc_count_on(cl, 9, "pool-B");
    int on_c = fvpc_count_on(cl, 9, "pool-C");
    printf("3 servers (pool-C joined later), 9 clients: pool-A %d, pool-B %d, pool-C %d\n", on_a, on_b, on_c);
    FVT_CHECK(on_a == 3 && on_b == 3 && on_c == 3);
    n = fvpc_pool_size(probe, pool, 8);
    for (int i = 0; i < n; i++) {
        printf("  %s sees peers %s\n", pool[i].server_id, pool[i].peers);
        FVT_CHECK(strstr(pool[i].peers, pool[i].server_id) == NULL);
        int others = 0;
        for (const char *id = "pool-A"; id; id = id[5] == 'A' ? "pool-B" : id[5] == 'B' ? "pool-C" : NULL)
            others += strcmp(id, pool[i].server_id) != 0 && strstr(pool[i].peers, id) != NULL;
        FVT_CHECK(others == 2);
    }
    for (int i = 4; i < 9; i++)
        if (cl[i])
            work(cl[i]);

    /* named servers */
    setenv("FLEXVLM_SERVER", "pool-C", 1);
    cl[9] = fvd_connect("by-env", 20.0);
    unsetenv("FLEXVLM_SERVER");
    FVT_CHECK(cl[9] && strcmp(fvc_server_id(cl[9]), "pool-C") == 0);
    o.name = "unknown";
    o.server = "pool-Z";
    o.connect_timeout = 1.0;
    fvc_client *x = NULL;
    int rc = fvc_connect(&o, &x, &err);
    printf("--server pool-Z: rc %d: %s\n", rc, err.msg);
    FVT_CHECK(rc == FV_ERR_IO && strstr(err.msg, "'pool-Z'") && strstr(err.msg, "pool-A") && strstr(err.msg, "pool-C"));
    fvc_options old;
    fvc_options_init(&old);
    old.name = "protocol-1";
    old.protocol_version = 1;
    old.legacy_hello = 1;
    old.connect_timeout = 10.0;
    rc = fvc_connect(&old, &x, &err);
    printf("protocol-1 client: rc %d: %s\n", rc, err.msg);
    FVT_CHECK(rc == FV_ERR_INVALID && strstr(err.msg, "client speaks 1") && strstr(err.msg, "upgrade the client"));

    /* a duplicate id stops itself; pool-A keeps serving */
    const char *dup_argv[] = { fvp_server_exe(), "--id", "pool-A", "--status-period-ms", "200", NULL };
    FVT_CHECK(fvp_spawn(&dup, (char *const *)dup_argv, 0));
    int rd = fvp_wait(&dup, 20.0);
    printf("second server with id pool-A: exit %d\n", rd);
    FVT_CHECK(rd == 1);
    work(cl[1]);

    /* SIGKILL pool-B: its clients' next request fails fast (lease), the
     * others drop it from their peers */
    fvc_client *on_b_client = NULL;
    for (int i = 1; i < 9 && !on_b_client; i++)
        if (cl[i] && !strcmp(fvc_server_id(cl[i]), "pool-B"))
            on_b_client = cl[i];
    fvp_signal(&b, SIGKILL);
    FVT_CHECK(fvp_wait(&b, 10.0) == 128 + SIGKILL);
    double t0 = fv_monotonic_seconds();
    fvc_call call = {.timeout = 30.0, .retries = 2};
    fv_results res;
    memset(&res, 0, sizeof res);
    rc = on_b_client ? fvc_request_loads(on_b_client, 1, 1, 0, NULL, 0, NULL, &call, &res, NULL, &err) : -1;
    double t_fail = fv_monotonic_seconds() - t0;
    printf("request to the killed server: rc %d after %.2f s: %s\n", rc, t_fail, err.msg);
    FVT_CHECK(rc == FV_ERR_IO && strstr(err.msg, "pool-B is gone") && t_fail < 10.0);
    fv_results_free(&res);
    int after = fvpc_wait_pool(cl[1] ? cl[1] : probe, 2, 1, 20.0, pool);
    n = fvpc_pool_size(cl[1] ? cl[1] : probe, pool, 8);
    for (int i = 0; i < n; i++)
        printf("  after the kill: %s sees peers %s\n", pool[i].server_id, pool[i].peers);
    FVT_CHECK(after);

    for (int i = 0; i < MAXC; i++)
        fvc_disconnect(cl[i]);
    FVT_CHECK(fvd_stop_server(&a) == 0);
    FVT_CHECK(fvd_stop_server(&c3) == 0);
    printf("largest relative gamma difference server vs in-process: %.3g\n", worst_gamma);
    free(text);
    return fvt_finish("server pool");
}
