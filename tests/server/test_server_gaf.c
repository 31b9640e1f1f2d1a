/* GafRequest through a real flexvlm-server: Q(k) of the Goland wing's beam
 * modes (examples/goland.json) from the server equals the in-process
 * fv_strip_gaf / fv_dlm_gaf bit for bit (same library function, same
 * inputs, OPENBLAS_NUM_THREADS=1 on both sides); bad requests get errors
 * naming the field while a second client's loads requests keep being
 * answered; the limits max_modes / max_reduced_frequencies hold. */
#include "driver.h"
#include "fvtest.h"
#include "flexvlm/beam.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define N_MODES 4
#define N_K 6

static fvc_client *g_other;
static uint64_t g_other_case;
static int g_other_served;

/* The second client asks for loads between the first one's bad requests. */
static void other_client_loads(void)
{
    fv_results r;
    memset(&r, 0, sizeof r);
    fv_error err;
    int rc = fvc_request_loads(g_other, g_other_case, 0, 0, NULL, 0, NULL, NULL, &r, NULL, &err);
    if (rc == 0 && r.CL > 0)
        g_other_served++;
    fv_results_free(&r);
}

static void expect_error(fvc_client *cl, uint64_t h, const char *aero, const fv_modes *md, fv_gaf *g,
                         int want_code, const char *field)
{
    fv_error err;
    fv_error_clear(&err);
    fvc_call call = { 30, 0 };
    int rc = fvc_request_gaf(cl, h, aero, NULL, 0, md, g, &call, NULL, &err);
    printf("  %-28s -> %d: %s\n", field, rc, err.msg);
    FVT_CHECK(rc == want_code);
    FVT_CHECK(strstr(err.msg, field) != NULL);
    other_client_loads();
}

int main(int argc, char **argv)
{
    (void)argc;
    fvp_single_blas_thread(argv);
    fvp_test_env(111);
    fv_case c;
    fv_mesh m;
    fv_error err;
    char *json = fvp_load_example("goland.json", &c, &m);
    if (!json)
        return 1;
    /* In process: linear beam modes, strip and doublet-lattice Q(k). */
    fv_structure_solver st;
    fv_modes md;
    memset(&st, 0, sizeof st);
    memset(&md, 0, sizeof md);
    FVT_CHECK(fv_beam_structure_create(&c, &m, NULL, &st, &err) == 0);
    FVT_CHECK(fv_beam_structure_modes(&st, N_MODES, &md, &err) == 0);
    const double k[N_K] = { 0.0, 0.05, 0.1, 0.3, 0.6, 1.0 };
    const double b = 0.5 * c.c_ref;
    fv_gaf strip, dlm, remote;
    FVT_CHECK(fv_gaf_alloc(&strip, N_MODES, N_K, &err) == 0);
    FVT_CHECK(fv_gaf_alloc(&dlm, N_MODES, N_K, &err) == 0);
    FVT_CHECK(fv_gaf_alloc(&remote, N_MODES, N_K, &err) == 0);
    fv_gaf *all[] = { &strip, &dlm, &remote };
    for (int i = 0; i < 3; i++) {
        memcpy(all[i]->k, k, sizeof k);
        all[i]->b_ref = b;
    }
    dlm.mach = 0.5;
    fv_strip_options so = { .axis_chord_fraction = c.structure.axis_chord_fraction };
    FVT_CHECK(fv_strip_gaf(&so, &m, m.xyz, &md, &strip, &err) == 0);
    fv_dlm_options dopt;
    fv_dlm_options_default(&dopt);
    fv_dlm *d = NULL;
    FVT_CHECK(fv_dlm_create(&dopt, &d, &err) == 0);
    FVT_CHECK(fv_dlm_gaf(d, &m, m.xyz, &md, &dlm, &err) == 0);
    size_t nq = 2 * (size_t)N_K * N_MODES * N_MODES;
    printf("in process: strip Q11(k=0.3) = %.6e%+.6ei, dlm(M 0.5) Q11(k=0.3) = %.6e%+.6ei\n",
           strip.Q[2 * 3 * N_MODES * N_MODES], strip.Q[2 * 3 * N_MODES * N_MODES + 1],
           dlm.Q[2 * 3 * N_MODES * N_MODES], dlm.Q[2 * 3 * N_MODES * N_MODES + 1]);

    fvp_child srv;
    const char *extra[] = { "--max-modes", "6", "--max-reduced-frequencies", "8", NULL };
    FVT_CHECK(fvd_start_server(&srv, "test-gaf", extra));
    fvc_client *cl = fvd_connect("gaf", 30.0);
    g_other = fvd_connect("gaf-other", 30.0);
    FVT_CHECK(cl != NULL && g_other != NULL);
    if (cl && g_other) {
        fvc_case_info ci, co;
        FVT_CHECK(fvc_open_case(cl, json, NULL, &ci, &err) == 0);
        FVT_CHECK(fvc_open_case(g_other, json, NULL, &co, &err) == 0);
        g_other_case = co.handle;
        fvc_gaf_ctx a = { .client = cl, .handle = ci.handle, .aero = "strip", .call = { 60, 1 } };

        /* strip theory through the adapter, deformed-shape argument given */
        int rc = fvc_gaf_eval(&a, &m, m.xyz, &md, &remote, &err);
        if (rc)
            fprintf(stderr, "strip via server: %s\n", err.msg);
        FVT_CHECK(rc == 0);
        FVT_CHECK(memcmp(remote.Q, strip.Q, nq * sizeof(double)) == 0);
        printf("strip via server: bitwise %s, server %.2f ms\n",
               memcmp(remote.Q, strip.Q, nq * sizeof(double)) ? "DIFFERENT" : "equal", 1e3 * a.last.t_gaf);
        /* the doublet lattice, compressible, undeformed (no nodes sent) */
        a.aero = "dlm";
        remote.mach = 0.5;
        memset(remote.Q, 0, nq * sizeof(double));
        rc = fvc_gaf_eval(&a, &m, NULL, &md, &remote, &err);
        if (rc)
            fprintf(stderr, "dlm via server: %s\n", err.msg);
        FVT_CHECK(rc == 0);
        FVT_CHECK(memcmp(remote.Q, dlm.Q, nq * sizeof(double)) == 0);
        printf("dlm via server: bitwise %s, server %.2f ms\n",
               memcmp(remote.Q, dlm.Q, nq * sizeof(double)) ? "DIFFERENT" : "equal", 1e3 * a.last.t_gaf);
        /* the DLM context is held by the case and counted in the budget */
        fvc_server_info si;
        FVT_CHECK(fvc_server_status(cl, &si, 1, 10.0, &err) == 0);
        fv_dlm_stats ds;
        fv_dlm_get_stats(d, &ds);
        printf("server cache_bytes %llu (in-process dlm holds %zu)\n", (unsigned long long)si.cache_bytes, ds.bytes);
        FVT_CHECK(si.cache_bytes >= ds.bytes);

        /* bad requests: errors naming the field, the other client served */
        printf("bad requests:\n");
        remote.mach = 0.0;
        fv_modes bad = md;
        bad.n_nodes = md.n_nodes - 1;
        expect_error(cl, ci.handle, "strip", &bad, &remote, FV_ERR_INVALID, "shapes");
        double keep = md.shape[7];
        md.shape[7] = NAN;
        expect_error(cl, ci.handle, "strip", &md, &remote, FV_ERR_INVALID, "shapes[7]");
        md.shape[7] = keep;
        remote.k[0] = -0.1;
        expect_error(cl, ci.handle, "strip", &md, &remote, FV_ERR_INVALID, "k[0]");
        remote.k[0] = 0.0;
        remote.mach = 1.0;
        expect_error(cl, ci.handle, "dlm", &md, &remote, FV_ERR_INVALID, "mach");
        remote.mach = 0.0;
        remote.b_ref = 0.0;
        expect_error(cl, ci.handle, "strip", &md, &remote, FV_ERR_INVALID, "semichord");
        remote.b_ref = b;
        expect_error(cl, ci.handle, "panel", &md, &remote, FV_ERR_INVALID, "aero");
        fv_modes many;
        fv_gaf gm, gk;
        FVT_CHECK(fv_beam_structure_modes(&st, 7, &many, &err) == 0);
        FVT_CHECK(fv_gaf_alloc(&gm, 7, N_K, &err) == 0);
        memcpy(gm.k, k, sizeof k);
        gm.b_ref = b;
        expect_error(cl, ci.handle, "strip", &many, &gm, FV_ERR_LIMIT, "max_modes = 6");
        FVT_CHECK(fv_gaf_alloc(&gk, N_MODES, 9, &err) == 0);
        for (int i = 0; i < 9; i++)
            gk.k[i] = 0.1 * i;
        gk.b_ref = b;
        expect_error(cl, ci.handle, "strip", &md, &gk, FV_ERR_LIMIT, "max_reduced_frequencies = 8");
        printf("other client served %d of 8 loads requests meanwhile\n", g_other_served);
        FVT_CHECK(g_other_served == 8);
        /* still serving the first client correctly after its errors */
        a.aero = "strip";
        memset(remote.Q, 0, nq * sizeof(double));
        FVT_CHECK(fvc_gaf_eval(&a, &m, m.xyz, &md, &remote, &err) == 0);
        FVT_CHECK(memcmp(remote.Q, strip.Q, nq * sizeof(double)) == 0);
        fv_modes_free(&many);
        fv_gaf_free(&gm);
        fv_gaf_free(&gk);
        fvc_close_case(cl, ci.handle, NULL, &err);
        fvc_close_case(g_other, co.handle, NULL, &err);
        fvc_case_info_free(&ci);
        fvc_case_info_free(&co);
    }
    fvc_disconnect(cl);
    fvc_disconnect(g_other);
    FVT_CHECK(fvd_stop_server(&srv) == 0);
    fv_dlm_destroy(d);
    for (int i = 0; i < 3; i++)
        fv_gaf_free(all[i]);
    fv_modes_free(&md);
    if (st.destroy)
        st.destroy(st.ctx);
    fv_mesh_free(&m);
    fv_case_free(&c);
    free(json);
    return fvt_finish("server GafRequest");
}
