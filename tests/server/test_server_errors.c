/* Integration test: bad requests of every kind (test_client.c "bad": bad
 * JSON, wrong types, oversized messages, too many panels, unknown case, wrong
 * node count, NaN/inf, a degenerate deformed panel, bad flow, too many cases)
 * and a handshake with the wrong protocol version, while a well-behaved
 * client runs on another case at the same time and must see every one of its
 * replies exactly as in-process. The server must survive and exit 0. */
#include "driver.h"
#include "fvtest.h"

#include <stdio.h>

int main(void)
{
    fvp_test_env(72);
    fvp_child srv;
    const char *extra[] = { "--max-panels", "500", "--max-cases-per-client", "3", "--max-message-kb", "64", NULL };
    FVT_CHECK(fvd_start_server(&srv, "test-errors", extra));
    fvc_client *watch = fvd_connect("watch", 30.0);
    FVT_CHECK(watch != NULL);
    if (!watch) {
        fvd_stop_server(&srv);
        return fvt_finish("server errors");
    }
    char path[1024];
    fvp_example("ae249_4x10.json", path, sizeof path);
    const char *good[] = { fvp_client_exe(), "interleave", path, "good", "30", NULL };
    const char *bad[] = { fvp_client_exe(), "bad", path, NULL };
    const char *ver[] = { fvp_client_exe(), "version", NULL };
    fvp_child g, b, v;
    FVT_CHECK(fvp_spawn(&g, (char *const *)good, 0));
    FVT_CHECK(fvp_spawn(&b, (char *const *)bad, 0));
    FVT_CHECK(fvp_spawn(&v, (char *const *)ver, 0));
    int rb = fvp_wait(&b, 240.0), rv = fvp_wait(&v, 240.0), rg = fvp_wait(&g, 240.0);
    printf("good client exit %d, bad client exit %d, version client exit %d\n", rg, rb, rv);
    FVT_CHECK(rg == 0);
    FVT_CHECK(rb == 0);
    FVT_CHECK(rv == 0);
    fvc_server_info st;
    FVT_CHECK(fvd_wait_status(watch, 0, 1, 10.0, &st));
    printf("server after the bad requests: cases %d clients %d requests %llu\n", st.cases, st.clients,
           (unsigned long long)st.requests);
    fvc_disconnect(watch);
    int rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    return fvt_finish("server errors");
}
