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

#include <dds/dds.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define MAXC 12

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const char *json;
static int n_requests_sent;
static double worst_gamma;

/* Open the case and 3 loads requests (undeformed, the same again, a flow
 * change), each compared bitwise with the in-process solve. */
static void work(fvc_client *c)
{
    fvt_local_case lc;
    fv_error err;
    FVT_CHECK(fvt_local_open(json, &lc, &err) == FV_OK);
    fvc_case_info ci;
    fvc_call call = {.timeout = 20.0, .retries = 0};
    FVT_CHECK(fvc_open_case(c, json, &call, &ci, &err) == FV_OK);
    n_requests_sent++;
    fv_results res;
    memset(&res, 0, sizeof res);
    for (int k = 0; k < 3; k++) {
        fvc_flow f = {.alpha_deg = lc.cs.flow.alpha_deg + 1.0, .speed = lc.cs.flow.speed, .density = lc.cs.flow.density};
        fv_flow lf = lc.cs.flow;
        if (k == 2)
            lf.alpha_deg = f.alpha_deg;
        int rc = fvc_request_loads(c, ci.handle, 1, k, NULL, 0, k == 2 ? &f : NULL, &call, &res, NULL, &err);
        n_requests_sent++;
        FVT_CHECK(rc == FV_OK);
        FVT_CHECK(fv_solver_solve(lc.solver, NULL, &lf, &lc.res, &err) == FV_OK);
        if (rc == FV_OK) {
            FVT_CHECK(fabs(res.CL - lc.res.CL) < 1e-13);
            /* This process's OpenBLAS was loaded before fvp_test_env set
             * OPENBLAS_NUM_THREADS=1, so it may factorise with other kernels
             * than the single-threaded servers: agreement to round-off here;
             * the bitwise client/server agreement is test_server_interleaved's. */
            double dg = 0, df = 0;
            for (int p = 0; p < res.n_panels; p++)
                dg = fmax(dg, fabs(res.gamma[p] - lc.res.gamma[p]) / (fabs(lc.res.gamma[p]) + 1e-300));
            for (int q = 0; q < 3 * res.n_nodes; q++)
                df = fmax(df, fabs(res.node_force[q] - lc.res.node_force[q]));
            if (dg > worst_gamma)
                worst_gamma = dg;
            FVT_CHECK(dg < 1e-12);
            FVT_CHECK(df < 1e-9 * fabs(lc.res.lift));
        }
    }
    fv_results_free(&res);
    fvc_case_info_free(&ci);
    fvt_local_free(&lc);
}

static int pool_size(fvc_client *c, fvc_server_info *pool, int max)
{
    int n = 0;
    fvc_pool_list(c, pool, max, &n);
    return n;
}

/* Waits until c sees exactly want servers (and, if peers_each >= 0, each
 * reports that many peers). */
static int wait_pool(fvc_client *c, int want, int peers_each, double timeout, fvc_server_info *pool)
{
    double deadline = now_s() + timeout;
    while (now_s() < deadline) {
        int n = pool_size(c, pool, 8), ok = n == want;
        for (int i = 0; ok && peers_each >= 0 && i < n; i++) {
            int commas = 0;
            for (const char *p = pool[i].peers; *p; p++)
                commas += *p == ',';
            ok = (peers_each == 0 && !pool[i].peers[0]) || (pool[i].peers[0] && commas + 1 == peers_each);
        }
        if (ok)
            return 1;
        dds_sleepfor(DDS_MSECS(50));
    }
    return 0;
}

static int count_on(fvc_client **cl, int n, const char *id)
{
    int k = 0;
    for (int i = 0; i < n; i++)
        k += cl[i] && strcmp(fvc_server_id(cl[i]), id) == 0;
    return k;
}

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
    FVT_CHECK(probe && wait_pool(probe, 2, 1, 20.0, pool));
    FVT_CHECK(probe && strcmp(fvc_server_id(probe), "pool-B") == 0);
    /* probe counts as a client of pool-B: place 3 more, then B 2 and A 2 */
    cl[0] = probe;
    for (int i = 1; i < 4; i++) {
        char name[16];
        snprintf(name, sizeof name, "c%d", i);
        cl[i] = fvd_connect(name, 20.0);
        FVT_CHECK(cl[i] != NULL);
    }
    int on_a = count_on(cl, 4, "pool-A"), on_b = count_on(cl, 4, "pool-B");
    printf("2 servers, 4 clients: pool-A %d, pool-B %d\n", on_a, on_b);
    FVT_CHECK(on_a == 2 && on_b == 2);
    for (int i = 0; i < 4; i++)
        if (cl[i])
            work(cl[i]);
    /* every request processed by exactly one server */
    dds_sleepfor(DDS_MSECS(500));  /* a status period (200 ms) or two */
    int n = pool_size(probe, pool, 8);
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
    FVT_CHECK(wait_pool(probe, 3, 2, 20.0, pool));
    cl[4] = fvd_connect("c4", 20.0);
    FVT_CHECK(cl[4] && strcmp(fvc_server_id(cl[4]), "pool-C") == 0);
    for (int i = 5; i < 9; i++) {
        char name[16];
        snprintf(name, sizeof name, "c%d", i);
        cl[i] = fvd_connect(name, 20.0);
        FVT_CHECK(cl[i] != NULL);
    }
    on_a = count_on(cl, 9, "pool-A");
    on_b = count_on(cl, 9, "pool-B");
    int on_c = count_on(cl, 9, "pool-C");
    printf("3 servers (pool-C joined later), 9 clients: pool-A %d, pool-B %d, pool-C %d\n", on_a, on_b, on_c);
    FVT_CHECK(on_a == 3 && on_b == 3 && on_c == 3);
    n = pool_size(probe, pool, 8);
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
    double t0 = now_s();
    fvc_call call = {.timeout = 30.0, .retries = 2};
    fv_results res;
    memset(&res, 0, sizeof res);
    rc = on_b_client ? fvc_request_loads(on_b_client, 1, 1, 0, NULL, 0, NULL, &call, &res, NULL, &err) : -1;
    double t_fail = now_s() - t0;
    printf("request to the killed server: rc %d after %.2f s: %s\n", rc, t_fail, err.msg);
    FVT_CHECK(rc == FV_ERR_IO && strstr(err.msg, "pool-B is gone") && t_fail < 10.0);
    fv_results_free(&res);
    int after = wait_pool(cl[1] ? cl[1] : probe, 2, 1, 20.0, pool);
    n = pool_size(cl[1] ? cl[1] : probe, pool, 8);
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
