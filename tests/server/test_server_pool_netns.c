/* Server pool across network namespaces (issue 10): three namespaces on a
 * bridge (198.51.100.1-3/24, documentation range, see netns.h); server
 * pool-A runs in the second, pool-B in the third, and a client process in
 * the first: it sees both servers (each naming the other as its peer), its
 * 4 clients are placed 2/2 by the least-loaded policy, each client's open +
 * 3 loads requests agree with the in-process solve, and the servers'
 * request and solve counters add up to exactly what was sent (no request
 * processed by two servers, none lost on the way). The namespaces are
 * deleted at the end, also when a step fails; where `ip netns add` is not
 * permitted the test prints a visible SKIP and exits 77. */
#include "driver.h"
#include "fvtest.h"
#include "netns.h"
#include "pool_check.h"

#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define NCL 4

/* The client side, run inside the first namespace (argv[1] == "--clients"),
 * with the service, domain and DDS config inherited from the outer test. */
static int clients_main(const char *case_path)
{
    char *json = fvt_read_file(case_path);
    FVT_CHECK(json != NULL);
    fvc_client *cl[NCL] = { NULL };
    fvc_server_info pool[8];
    fvc_options o;
    fvc_options_init(&o);
    o.name = "ns-probe";
    o.server = "pool-B";
    o.connect_timeout = 20.0;
    fv_error err;
    /* Both servers known before the others are placed (a client arriving
     * while only one is seen rightly picks that one). */
    FVT_CHECK(fvc_connect(&o, &cl[0], &err) == FV_OK);
    FVT_CHECK(cl[0] && fvpc_wait_pool(cl[0], 2, 1, 20.0, pool));
    for (int i = 1; i < NCL; i++) {
        char name[16];
        snprintf(name, sizeof name, "ns-c%d", i);
        cl[i] = fvd_connect(name, 20.0);
        FVT_CHECK(cl[i] != NULL);
    }
    int on_a = fvpc_count_on(cl, NCL, "pool-A"), on_b = fvpc_count_on(cl, NCL, "pool-B");
    printf("2 servers in 2 namespaces, %d clients in a third: pool-A %d, pool-B %d\n", NCL, on_a, on_b);
    FVT_CHECK(on_a == 2 && on_b == 2);
    int sent = 0;
    double worst = 0.0;
    for (int i = 0; i < NCL; i++)
        if (cl[i])
            fvpc_work(cl[i], json, &sent, &worst);
    dds_sleepfor(DDS_MSECS(600));  /* a status period (200 ms) or two */
    int n = cl[0] ? fvpc_pool_size(cl[0], pool, 8) : 0;
    unsigned long long req = 0, solves = 0;
    for (int i = 0; i < n; i++) {
        req += pool[i].requests;
        solves += pool[i].solves;
        printf("  %s: clients %d requests %llu solves %llu peers %s\n", pool[i].server_id, pool[i].clients,
               (unsigned long long)pool[i].requests, (unsigned long long)pool[i].solves, pool[i].peers);
        FVT_CHECK(pool[i].clients == 2 && pool[i].solves == 3ULL * 2);
    }
    printf("sent %d requests; the servers took %llu and solved %llu; largest relative gamma difference %.3g\n", sent,
           req, solves, worst);
    FVT_CHECK(n == 2 && req == (unsigned long long)sent && solves == 3ULL * NCL);
    for (int i = 0; i < NCL; i++)
        fvc_disconnect(cl[i]);
    free(json);
    return fvt_finish("server pool (namespace clients)");
}

int main(int argc, char **argv)
{
    if (argc == 3 && !strcmp(argv[1], "--clients"))
        return clients_main(argv[2]);
    fvp_test_env(121);
    if (!fvns_permitted()) {
        printf("SKIP: `ip netns add` is not permitted here (needs root / CAP_SYS_ADMIN); pool namespace test skipped\n");
        return FVNS_SKIP;
    }
    fvns_net net;
    int ok = fvns_setup(&net, "pl", 3);
    FVT_CHECK(ok);
    char self[1024], path[1024];
    ssize_t l = readlink("/proc/self/exe", self, sizeof self - 1);
    FVT_CHECK(l > 0);
    self[l > 0 ? l : 0] = '\0';
    fvp_example("ae249_4x10.json", path, sizeof path);
    if (ok && l > 0) {
        fvp_child srv[2], cli;
        const char *ids[2] = { "pool-A", "pool-B" };
        for (int s = 0; s < 2; s++) {
            const char *argv_s[] = { "/usr/bin/env", net.uri[s + 1], "ip", "netns", "exec", net.ns[s + 1],
                                     fvp_server_exe(), "--id", ids[s], "--status-period-ms", "200",
                                     "--workers", "1", NULL };
            FVT_CHECK(fvp_spawn(&srv[s], (char *const *)argv_s, 0));
        }
        const char *argv_c[] = { "/usr/bin/env", net.uri[0], "ip", "netns", "exec", net.ns[0], self, "--clients",
                                 path, NULL };
        FVT_CHECK(fvp_spawn(&cli, (char *const *)argv_c, 0));
        int rc = fvp_wait(&cli, 60.0);
        printf("client process (namespace %s) exit %d\n", net.ns[0], rc);
        FVT_CHECK(rc == 0);
        for (int s = 0; s < 2; s++) {
            int rs = fvd_stop_server(&srv[s]);
            printf("server %s (namespace %s) exit status %d\n", ids[s], net.ns[s + 1], rs);
            FVT_CHECK(rs == 0);
        }
    }
    fvns_cleanup();
    FVT_CHECK(fvns_gone());
    return fvt_finish("server pool across namespaces");
}
