/* Fault (a): a structural client killed with SIGKILL in the middle of its
 * requests. The server must free its case once the client's liveliness is
 * lost (ServerStatus cases and clients drop back, cache_bytes returns to its
 * level before the client came), and a second client running at the same
 * time must see every one of its replies bit for bit as in-process. */
#include "reldriver.h"
#include "relcommon.h"
#include "flexvlm_wire.h"
#include "fvtest.h"

#include <signal.h>
#include <stdio.h>

int main(void)
{
    fvp_test_env(101);
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "rel-kill", NULL));
    fvc_client *watch = fvd_connect("watch", 30.0);
    FVT_CHECK(watch != NULL);
    if (!watch) {
        fvd_stop_server(&srv);
        return fvt_finish("kill client");
    }
    fvc_server_info st;
    FVT_CHECK(fvd_wait_status(watch, 0, 1, 10.0, &st));
    uint64_t bytes_before = st.cache_bytes;
    printf("before: cases %d clients %d cache_bytes %llu\n", st.cases, st.clients, (unsigned long long)bytes_before);

    /* The victim runs "forever" (no in-process check: it only loads the
     * server); the survivor checks every reply. */
    fvp_child victim, good;
    FVT_CHECK(rel_spawn_load(&victim, "victim", 1, 8, 50, 100000, 0));
    FVT_CHECK(rel_wait_line(&victim, "started", 60.0));
    FVT_CHECK(rel_spawn_load(&good, "survivor", 2, 8, 50, 120, 1));
    FVT_CHECK(rel_wait_line(&good, "started", 60.0));
    FVT_CHECK(fvd_wait_status(watch, 2, 3, 10.0, &st));
    printf("both running: cases %d clients %d cache_bytes %llu solves %llu\n", st.cases, st.clients,
           (unsigned long long)st.cache_bytes, (unsigned long long)st.solves);
    FVT_CHECK(st.cache_bytes > bytes_before);

    fvp_signal(&victim, SIGKILL);
    double t_kill = fv_monotonic_seconds();
    FVT_CHECK(fvp_wait(&victim, 10.0) == 128 + SIGKILL);
    /* One case (the survivor's, while it runs) or none left, one client
     * fewer; the victim's case is gone within a few leases. */
    int freed = 0;
    double t_freed = 0;
    while (fv_monotonic_seconds() - t_kill < 4.0 * FVW_LEASE_SEC + 5.0) {
        if (fvc_server_status(watch, &st, 1, 1.0, NULL) == 0 && st.clients <= 2 && st.cases <= 1) {
            freed = 1;
            t_freed = fv_monotonic_seconds() - t_kill;
            break;
        }
    }
    printf("victim's case freed %.2f s after SIGKILL (lease %d s): cases %d clients %d\n", t_freed, FVW_LEASE_SEC,
           st.cases, st.clients);
    FVT_CHECK(freed);

    rel_done d;
    FVT_CHECK(rel_read_done(&good, &d, 200.0));
    int rc = fvp_wait(&good, 30.0);
    printf("survivor: %d replies, %d bad, latency p50 %.2f p99 %.2f max %.2f ms, exit %d\n", d.n, d.bad, d.p50,
           d.p99, d.max, rc);
    FVT_CHECK(rc == 0 && d.n == 120 && d.bad == 0);

    FVT_CHECK(fvd_wait_status(watch, 0, 1, 10.0, &st));
    printf("after: cases %d clients %d cache_bytes %llu (before %llu)\n", st.cases, st.clients,
           (unsigned long long)st.cache_bytes, (unsigned long long)bytes_before);
    FVT_CHECK(st.cache_bytes == bytes_before);
    fvc_disconnect(watch);
    rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    return fvt_finish("kill client");
}
