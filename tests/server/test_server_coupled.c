/* Integration test of the coupling adapter: the same static aeroelastic run
 * (examples/ae249_flexible.json, built-in beam) once in process
 * (fv_aero_solver_fn) and once with the aerodynamics behind flexvlm-server
 * (fvc_aero_eval through the client library). Both call fv_coupled_run, so
 * the final shape, CL, tip displacement and iteration count must agree
 * bit for bit. */
#include "driver.h"
#include "fvtest.h"
#include "flexvlm/beam.h"
#include "flexvlm/coupling.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int coupled(const fv_case *c, const fv_mesh *m, fv_aero_fn fn, void *ctx, fv_coupled_result *r,
                   fv_error *err)
{
    fv_structure_solver st;
    memset(&st, 0, sizeof st);
    memset(r, 0, sizeof *r);
    int rc = fv_beam_structure_create(c, m, NULL, &st, err);
    if (!rc)
        rc = fv_coupled_run(c, m, fn, ctx, &st, NULL, r, err);
    if (st.destroy)
        st.destroy(st.ctx);
    return rc;
}

int main(int argc, char **argv)
{
    (void)argc;
    fvp_single_blas_thread(argv);
    fvp_test_env(79);
    fv_case c;
    fv_mesh m;
    fv_error err;
    char *json = fvp_load_example("ae249_flexible.json", &c, &m);
    if (!json)
        return 1;
    fv_solver *s = NULL;
    fv_coupled_result local, remote;
    FVT_CHECK(fv_solver_create(&c, &m, &s, &err) == 0);
    int rc = coupled(&c, &m, fv_aero_solver_fn, s, &local, &err);
    FVT_CHECK(rc == 0);
    printf("in process: rc %d, CL %.10f, tip dz %.6e m, %d iterations\n", rc, local.CL,
           local.tip_displacement[2], local.total_iterations);

    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "test-coupled", NULL));
    fvc_client *cl = fvd_connect("coupled", 30.0);
    FVT_CHECK(cl != NULL);
    if (cl) {
        fvc_case_info ci;
        FVT_CHECK(fvc_open_case(cl, json, NULL, &ci, &err) == 0);
        fvc_aero_ctx a;
        memset(&a, 0, sizeof a);
        a.client = cl;
        a.handle = ci.handle;
        a.n_nodes = ci.n_nodes;
        a.call.timeout = 30;
        a.call.retries = 1;
        rc = coupled(&c, &m, fvc_aero_eval, &a, &remote, &err);
        if (rc)
            fprintf(stderr, "remote coupled run: %s\n", err.msg);
        FVT_CHECK(rc == 0);
        printf("via server: rc %d, CL %.10f, tip dz %.6e m, %d iterations\n", rc, remote.CL,
               remote.tip_displacement[2], remote.total_iterations);
        if (!rc && local.xyz && remote.xyz) {
            FVT_CHECK(remote.total_iterations == local.total_iterations);
            FVT_CHECK(memcmp(&remote.CL, &local.CL, sizeof(double)) == 0);
            FVT_CHECK(memcmp(remote.tip_displacement, local.tip_displacement, sizeof local.tip_displacement) == 0);
            FVT_CHECK(memcmp(remote.xyz, local.xyz, sizeof(double) * 3 * (size_t)m.n_nodes) == 0);
            FVT_CHECK(local.tip_displacement[2] > 0);  /* it did bend */
        }
        fv_coupled_result_free(&remote);
        fvc_close_case(cl, ci.handle, NULL, &err);
        fvc_case_info_free(&ci);
        fvc_disconnect(cl);
    }
    rc = fvd_stop_server(&srv);
    FVT_CHECK(rc == 0);
    fv_coupled_result_free(&local);
    fv_solver_destroy(s);
    fv_mesh_free(&m);
    fv_case_free(&c);
    free(json);
    return fvt_finish("server coupled adapter");
}
