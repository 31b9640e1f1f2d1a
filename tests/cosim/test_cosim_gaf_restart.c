/* The Q(k) path of a structural client survives its server the way its
 * loads path does (clients/cosim/cosim_link.c): a real flexvlm-server is
 * killed (SIGKILL) and started again between two GafRequests; the second
 * request re-opens the case on the new server and gets Q(k) bit for bit
 * equal to the first answer and to the in-process fv_strip_gaf.
 *  1. restarted at once: the new server answers "unknown case" (handles
 *     carry a per-start prefix) -> case re-opened, request repeated;
 *  2. restarted 4 s later: the request finds no server and times out; the
 *     link gives the server a lease to show whether it is gone, repeats,
 *     and the restarted server's "unknown case" (or, once the liveliness
 *     has lapsed, the search for a live server) leads to the re-open. */
#include "restart_common.h"
#include "fvtest.h"

#include <stdio.h>
#include <string.h>

#define N_MODES 4
#define N_K 5

int main(int argc, char **argv)
{
    (void)argc;
    rs_wing w;
    if (!rs_start(argv, 151, &w, N_MODES))
        return 1;
    fv_mesh *m = &w.m;
    const fv_modes *md = &w.md;
    fv_error err;
    const double k[N_K] = {0.0, 0.1, 0.3, 0.6, 1.0};
    fv_gaf local, g[3];
    fv_gaf *all[] = {&local, &g[0], &g[1], &g[2]};
    for (int i = 0; i < 4; i++) {
        FVT_CHECK(fv_gaf_alloc(all[i], N_MODES, N_K, &err) == 0);
        memcpy(all[i]->k, k, sizeof k);
        all[i]->b_ref = 0.5 * w.c.c_ref;
    }
    fv_strip_options so = {.axis_chord_fraction = w.c.structure.axis_chord_fraction};
    FVT_CHECK(fv_strip_gaf(&so, m, m->xyz, md, &local, &err) == 0);
    size_t nq = 2 * (size_t)N_K * N_MODES * N_MODES * sizeof(double);

    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "gaf-restart", NULL));
    fvcosim_link l;
    rs_link_init(&l, &w, "gaf-restart-client", "test_cosim_gaf_restart");
    int rc = fvcosim_link_open(&l, &err);
    if (rc)
        printf("connect: %s\n", err.msg);
    FVT_CHECK(rc == 0);
    if (rc == 0) {
        FVT_CHECK(fvcosim_link_gaf(&l, m, m->xyz, md, &g[0], &err) == 0);
        FVT_CHECK(memcmp(g[0].Q, local.Q, nq) == 0);
        uint64_t h0 = l.ci.handle;

        /* 1: killed and restarted at once */
        rs_kill_restart(&srv, "gaf-restart", 0.0);
        rc = fvcosim_link_gaf(&l, m, m->xyz, md, &g[1], &err);
        if (rc)
            printf("after the restart: %s\n", err.msg);
        FVT_CHECK(rc == 0);
        printf("restart at once: rc %d, restarts %d, moves %d, handle %llu -> %llu, Q %s\n", rc, l.restarts, l.moves,
               (unsigned long long)h0, (unsigned long long)l.ci.handle,
               memcmp(g[1].Q, g[0].Q, nq) ? "DIFFERENT" : "bit for bit equal");
        FVT_CHECK(memcmp(g[1].Q, g[0].Q, nq) == 0);
        FVT_CHECK(l.restarts == 1 && l.ci.handle != h0);

        /* 2: killed, back after 4 s (longer than the lease) */
        rs_kill_restart(&srv, "gaf-restart", 4.0);
        rc = fvcosim_link_gaf(&l, m, m->xyz, md, &g[2], &err);
        if (rc)
            printf("after the late restart: %s\n", err.msg);
        FVT_CHECK(rc == 0);
        printf("restart after 4 s: rc %d, restarts %d, moves %d, Q %s\n", rc, l.restarts, l.moves,
               memcmp(g[2].Q, g[0].Q, nq) ? "DIFFERENT" : "bit for bit equal");
        FVT_CHECK(memcmp(g[2].Q, g[0].Q, nq) == 0);
        FVT_CHECK(l.restarts == 2);
    }
    fvcosim_link_close(&l);
    FVT_CHECK(fvd_stop_server(&srv) == 0);
    for (int i = 0; i < 4; i++)
        fv_gaf_free(all[i]);
    rs_wing_free(&w);
    return fvt_finish("test_cosim_gaf_restart");
}
