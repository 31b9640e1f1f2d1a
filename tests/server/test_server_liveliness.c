/* Integration test: a client that opens two cases and is then killed with
 * SIGKILL (no goodbye) must have its cases freed once its liveliness lease
 * (FVW_LEASE_SEC) runs out; the server's status shows the cases count drop. */
#include "driver.h"
#include "flexvlm_wire.h"
#include "fvtest.h"
#include "flexvlm/clock.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

int main(void)
{
    fvp_test_env(73);
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "test-liveliness", NULL));
    fvc_client *watch = fvd_connect("watch", 30.0);
    FVT_CHECK(watch != NULL);
    if (!watch) {
        fvd_stop_server(&srv);
        return fvt_finish("server liveliness");
    }
    char path[1024];
    fvp_example("ae249_4x10.json", path, sizeof path);
    const char *argv[] = { fvp_client_exe(), "hold", path, "2", NULL };
    fvp_child h;
    FVT_CHECK(fvp_spawn(&h, (char *const *)argv, 1));
    char line[64] = "";
    FVT_CHECK(fvp_read_line(&h, line, sizeof line, 60.0));
    fvc_server_info st;
    FVT_CHECK(fvd_wait_status(watch, 2, 2, 10.0, &st));
    printf("client holding: cases %d clients %d\n", st.cases, st.clients);
    fvp_signal(&h, SIGKILL);
    double t0 = fv_monotonic_seconds();
    FVT_CHECK(fvp_wait(&h, 10.0) == 128 + SIGKILL);
    int ok = fvd_wait_status(watch, 0, 1, 4.0 * FVW_LEASE_SEC + 5.0, &st);
    printf("after SIGKILL: cases %d clients %d, freed after %.2f s (lease %d s)\n", st.cases, st.clients,
           fv_monotonic_seconds() - t0, FVW_LEASE_SEC);
    FVT_CHECK(ok);

    /* A client with a fixed id (FLEXVLM_CLIENT_ID, as with DDS Security)
     * killed and restarted at once: the new process is a new session, so the
     * old cases go right away (no lease wait) and none of the old cached
     * replies can answer the new process's requests. */
    setenv("FLEXVLM_CLIENT_ID", "0123456789abcdef0123456789abcdef", 1);
    FVT_CHECK(fvp_spawn(&h, (char *const *)argv, 1));
    FVT_CHECK(fvp_read_line(&h, line, sizeof line, 60.0));
    FVT_CHECK(fvd_wait_status(watch, 2, 2, 10.0, &st));
    fvp_signal(&h, SIGKILL);
    FVT_CHECK(fvp_wait(&h, 10.0) == 128 + SIGKILL);
    const char *again[] = { fvp_client_exe(), "interleave", path, "R", "6", NULL };
    fvp_child r;
    FVT_CHECK(fvp_spawn(&r, (char *const *)again, 0));
    int rr = fvp_wait(&r, 120.0);
    unsetenv("FLEXVLM_CLIENT_ID");
    printf("restarted client with the same id: exit %d\n", rr);
    FVT_CHECK(rr == 0);
    FVT_CHECK(fvd_wait_status(watch, 0, 1, 4.0 * FVW_LEASE_SEC + 5.0, &st));
    fvc_disconnect(watch);
    int rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    return fvt_finish("server liveliness");
}
