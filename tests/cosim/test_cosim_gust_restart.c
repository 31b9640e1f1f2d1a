/* The gust table path of a structural client (fvcosim_link_gust: GafRequest
 * with gust true) survives its server as the flutter Q(k) path does
 * (test_cosim_gaf_restart): a real flexvlm-server is SIGKILLed and started
 * again between table requests, at once and 4 s later; each answer after a
 * restart (the case re-opened on the new server) is bit for bit the first
 * one and the in-process fv_gust_strip_aero table: Q, Q_g, the section-load
 * rows, x_ref and the splines fv_gust_aero_finish makes of them. */
#include "restart_common.h"
#include "fvtest.h"

#include <stdio.h>
#include <string.h>

#define N_MODES 4
#define N_K 6

/* 1 when every tabulated array and x_ref of a and b are the same bits. */
static int same_table(const fv_gust_aero *a, const fv_gust_aero *b)
{
    size_t n = N_MODES, nk = N_K, nl = (size_t)FV_GUST_N_LOADS(a->nb);
    size_t sq = 2 * nk * n * n * sizeof(double), sg = 2 * nk * n * sizeof(double);
    size_t sa = 2 * nk * nl * (n + 1) * sizeof(double);
    return a->x_ref == b->x_ref && !memcmp(a->Q, b->Q, sq) && !memcmp(a->Qg, b->Qg, sg) && !memcmp(a->A, b->A, sa) &&
           !memcmp(a->mQ, b->mQ, sq) && !memcmp(a->mQg, b->mQg, sg) && !memcmp(a->mA, b->mA, sa);
}

/* The server killed, then started again (after delay s, 0 = at once by the
 * test driver), then one table request through the link. */
static int after_restart(fvp_child *srv, double delay, fvcosim_link *l, const fv_mesh *m, const fv_modes *md,
                         fv_gust_aero *ga)
{
    rs_kill_restart(srv, "gust-restart", delay);
    fv_error err;
    int rc = fvcosim_link_gust(l, m, m->xyz, md, ga, &err);
    if (rc)
        printf("after the restart (%g s): %s\n", delay, err.msg);
    return rc;
}

int main(int argc, char **argv)
{
    (void)argc;
    rs_wing w;
    if (!rs_start(argv, 154, &w, N_MODES))
        return 1;
    fv_mesh *m = &w.m;
    const fv_modes *md = &w.md;
    fv_error err;
    const double k[N_K] = {0.0, 0.05, 0.1, 0.3, 0.6, 1.0};
    fv_gust_aero t[4];
    memset(t, 0, sizeof t);
    for (int i = 0; i < 4; i++) {
        FVT_CHECK(fv_gust_aero_alloc(&t[i], N_MODES, N_K, m->nb, &err) == 0);
        memcpy(t[i].k, k, sizeof k);
        t[i].b_ref = 0.5 * w.c.c_ref;
    }
    t[0].x_ref = fv_gust_x_leading(m, m->xyz);
    FVT_CHECK(fv_gust_strip_aero(m, m->xyz, md, w.c.structure.axis_chord_fraction, &t[0], &err) == 0);

    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "gust-restart", NULL));
    fvcosim_link l;
    rs_link_init(&l, &w, "gust-restart-client", "test_cosim_gust_restart");
    int rc = fvcosim_link_open(&l, &err);
    FVT_CHECK(rc == 0);
    if (rc == 0) {
        FVT_CHECK(fvcosim_link_gust(&l, m, m->xyz, md, &t[1], &err) == 0);
        printf("first table: %s the in-process one\n", same_table(&t[1], &t[0]) ? "bit for bit" : "DIFFERENT from");
        FVT_CHECK(same_table(&t[1], &t[0]));
        uint64_t h0 = l.ci.handle;
        FVT_CHECK(after_restart(&srv, 0.0, &l, m, md, &t[2]) == 0);
        printf("restart at once: restarts %d, handle %llu -> %llu, table %s\n", l.restarts, (unsigned long long)h0,
               (unsigned long long)l.ci.handle, same_table(&t[2], &t[0]) ? "bit for bit equal" : "DIFFERENT");
        FVT_CHECK(same_table(&t[2], &t[0]));
        FVT_CHECK(l.restarts == 1 && l.ci.handle != h0);
        FVT_CHECK(after_restart(&srv, 4.0, &l, m, md, &t[3]) == 0);
        printf("restart after 4 s: restarts %d, table %s\n", l.restarts,
               same_table(&t[3], &t[0]) ? "bit for bit equal" : "DIFFERENT");
        FVT_CHECK(same_table(&t[3], &t[0]));
        FVT_CHECK(l.restarts == 2);
    }
    fvcosim_link_close(&l);
    FVT_CHECK(fvd_stop_server(&srv) == 0);
    for (int i = 0; i < 4; i++)
        fv_gust_aero_free(&t[i]);
    rs_wing_free(&w);
    return fvt_finish("test_cosim_gust_restart");
}
