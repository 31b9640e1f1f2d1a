/* Multi-host integration test on one machine: two network namespaces joined
 * by a veth pair (198.51.100.1/24 and 198.51.100.2/24, documentation range),
 * each with its own Cyclone DDS config generated from
 * deploy/dds/multihost-template.xml (interface = its veth, multicast off,
 * peers = both addresses). The server runs in one namespace, clients in the
 * other: a small case and a 2000-panel case complete their requests with
 * bitwise in-process agreement. The namespaces are deleted at the end, also
 * when a step fails; where `ip netns add` is not permitted the test prints a
 * visible SKIP and exits 77 (ctest SKIP_RETURN_CODE). */
#include "driver.h"
#include "fvtest.h"
#include "netns.h"

#include <stdio.h>
#include <unistd.h>

int main(void)
{
    fvp_test_env(76);
    if (!fvns_permitted()) {
        printf("SKIP: `ip netns add` is not permitted here (needs root / CAP_SYS_ADMIN); multi-host test skipped\n");
        return FVNS_SKIP;
    }
    fvns_net net;
    int ok = fvns_setup(&net, "mh", 2);
    const char *ns_a = net.ns[0], *ns_b = net.ns[1], *uri_a = net.uri[0], *uri_b = net.uri[1];
    FVT_CHECK(ok);
    if (ok) {
        const char *srv_argv[] = { "/usr/bin/env", uri_a, "ip", "netns", "exec", ns_a, fvp_server_exe(),
                                   "--id", "test-multihost", "--workers", "2", NULL };
        fvp_child srv;
        FVT_CHECK(fvp_spawn(&srv, (char *const *)srv_argv, 0));
        char path[1024];
        fvp_example("ae249_6x20.json", path, sizeof path);
        const char *c1[] = { "/usr/bin/env", uri_b, "ip", "netns", "exec", ns_b, fvp_client_exe(),
                             "interleave", path, "MH1", "6", NULL };
        const char *c2[] = { "/usr/bin/env", uri_b, "ip", "netns", "exec", ns_b, fvp_client_exe(),
                             "generated", "8", "250", "MH2", "4", NULL };
        fvp_child a, b;
        FVT_CHECK(fvp_spawn(&a, (char *const *)c1, 0));
        FVT_CHECK(fvp_spawn(&b, (char *const *)c2, 0));
        int ra = fvp_wait(&a, 240.0), rb = fvp_wait(&b, 240.0);
        printf("client across the veth (120 panels): exit %d; (2000 panels): exit %d\n", ra, rb);
        FVT_CHECK(ra == 0);
        FVT_CHECK(rb == 0);
        int rs = fvd_stop_server(&srv);
        printf("server (namespace %s) exit status %d\n", ns_a, rs);
        FVT_CHECK(rs == 0);
    }
    fvns_cleanup();
    FVT_CHECK(fvns_gone());
    return fvt_finish("server multi-host");
}
