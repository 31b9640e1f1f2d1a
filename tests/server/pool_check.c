/* Steps shared by the server pool tests (see pool_check.h). */
#include "pool_check.h"
#include "fvtest.h"
#include "flexvlm/clock.h"

#include <dds/dds.h>
#include <math.h>
#include <string.h>
#include <time.h>

void fvpc_work(fvc_client *c, const char *json, int *n_sent, double *worst_gamma)
{
    fvt_local_case lc;
    fv_error err;
    FVT_CHECK(fvt_local_open(json, &lc, &err) == FV_OK);
    fvc_case_info ci;
    fvc_call call = {.timeout = 20.0, .retries = 0};
    FVT_CHECK(fvc_open_case(c, json, &call, &ci, &err) == FV_OK);
    (*n_sent)++;
    fv_results res;
    memset(&res, 0, sizeof res);
    for (int k = 0; k < 3; k++) {
        fvc_flow f = {.alpha_deg = lc.cs.flow.alpha_deg + 1.0, .speed = lc.cs.flow.speed, .density = lc.cs.flow.density, .mach = lc.cs.flow.mach};
        fv_flow lf = lc.cs.flow;
        if (k == 2)
            lf.alpha_deg = f.alpha_deg;
        int rc = fvc_request_loads(c, ci.handle, 1, k, NULL, 0, k == 2 ? &f : NULL, &call, &res, NULL, &err);
        (*n_sent)++;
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
            if (dg > *worst_gamma)
                *worst_gamma = dg;
            FVT_CHECK(dg < 1e-12);
            FVT_CHECK(df < 1e-9 * fabs(lc.res.lift));
        }
    }
    fv_results_free(&res);
    fvc_case_info_free(&ci);
    fvt_local_free(&lc);
}

int fvpc_pool_size(fvc_client *c, fvc_server_info *pool, int max)
{
    int n = 0;
    fvc_pool_list(c, pool, max, &n);
    return n;
}

/* Waits until c sees exactly want servers (and, if peers_each >= 0, each
 * reports that many peers). */
int fvpc_wait_pool(fvc_client *c, int want, int peers_each, double timeout, fvc_server_info *pool)
{
    double deadline = fv_monotonic_seconds() + timeout;
    while (fv_monotonic_seconds() < deadline) {
        int n = fvpc_pool_size(c, pool, 8), ok = n == want;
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

int fvpc_count_on(fvc_client **cl, int n, const char *id)
{
    int k = 0;
    for (int i = 0; i < n; i++)
        k += cl[i] && strcmp(fvc_server_id(cl[i]), id) == 0;
    return k;
}

