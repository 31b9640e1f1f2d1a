/* Fault (d): a client that stops reading replies. The stalled client opens a
 * 1000-panel case, pipelines 16 loads requests (each a new shape, so each a
 * refactorisation) without ever taking a reply, and freezes itself
 * (SIGSTOP: its DDS stack stops acknowledging too, the worst case for the
 * server's reliable reply writer). A well-behaved client's latency is
 * measured alone first, then while the stalled client's requests are being
 * served and its replies pile up; its replies must stay bit-identical to
 * in-process and its worst latency bounded (below the DDS max_blocking_time
 * of 10 s a blocked reply write would cost, and within 2 s + 5 x the
 * baseline). Killing the frozen client frees its case. */
#include "reldriver.h"
#include "relcommon.h"
#include "flexvlm_wire.h"
#include "fvtest.h"

#include <signal.h>
#include <stdio.h>

static int run_good(const char *tag, rel_done *d)
{
    fvp_child g;
    if (!rel_spawn_load(&g, tag, 7, 4, 50, 200, 1))
        return 0;
    int ok = rel_read_done(&g, d, 240.0);
    int rc = fvp_wait(&g, 30.0);
    printf("%-22s %d replies, %d bad, latency p50 %.2f p90 %.2f p99 %.2f max %.2f ms, exit %d\n", tag, d->n,
           d->bad, d->p50, d->p90, d->p99, d->max, rc);
    return ok && rc == 0 && d->bad == 0 && d->n == 200;
}

int main(void)
{
    fvp_test_env(104);
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "rel-stall", NULL));
    fvc_client *watch = fvd_connect("watch", 30.0);
    FVT_CHECK(watch != NULL);
    if (!watch) {
        fvd_stop_server(&srv);
        return fvt_finish("stalled reader");
    }
    rel_done base, during;
    FVT_CHECK(run_good("alone", &base));

    fvp_child stall;
    const char *argv[] = { rel_client_exe(), "stall", "10", "100", "16", NULL };
    FVT_CHECK(fvp_spawn(&stall, (char *const *)argv, 1));
    FVT_CHECK(rel_wait_line(&stall, "sent", 60.0));
    double t0 = fv_monotonic_seconds();
    FVT_CHECK(run_good("beside stalled client", &during));
    double bound = 2000.0 + 5.0 * base.max;
    printf("worst latency beside the stalled client %.1f ms (bound %.1f ms)\n", during.max, bound);
    FVT_CHECK(during.max < bound && during.max < 9000.0);

    /* The server worked through the stalled client's requests as well. */
    fvc_server_info st;
    int drained = 0;
    while (fv_monotonic_seconds() - t0 < 120.0 && !drained)
        drained = fvc_server_status(watch, &st, 1, 1.0, NULL) == 0 && st.queued == 0 && st.busy_workers == 0;
    printf("server drained: %d (queued %d, busy %d, solves %llu)\n", drained, st.queued, st.busy_workers,
           (unsigned long long)st.solves);
    FVT_CHECK(drained);

    fvp_signal(&stall, SIGKILL);
    FVT_CHECK(fvp_wait(&stall, 10.0) == 128 + SIGKILL);
    FVT_CHECK(fvd_wait_status(watch, 0, 1, 4.0 * FVW_LEASE_SEC + 5.0, &st));
    printf("after kill: cases %d clients %d cache_bytes %llu\n", st.cases, st.clients,
           (unsigned long long)st.cache_bytes);
    fvc_disconnect(watch);
    int rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    return fvt_finish("stalled reader");
}
