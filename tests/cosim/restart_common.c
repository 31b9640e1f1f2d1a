/* The shared set-up of the link restart tests (restart_common.h): one
 * copy of the wing, the link options and the kill-and-restart sequence, so
 * that the Q(k) and the gust-table test differ only in what they compare. */
#include "restart_common.h"
#include "fvtest.h"
#include "flexvlm/beam.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int rs_start(char **argv, int domain, rs_wing *w, int n_modes)
{
    fvp_single_blas_thread(argv);
    fvp_test_env(domain);
    fv_error err;
    memset(w, 0, sizeof *w);
    w->json = fvp_load_example("goland.json", &w->c, &w->m);
    if (!w->json) {
        rs_wing_free(w);
        return 0;
    }
    FVT_CHECK(fv_beam_structure_create(&w->c, &w->m, NULL, &w->st, &err) == 0);
    FVT_CHECK(fv_beam_structure_modes(&w->st, n_modes, &w->md, &err) == 0);
    return 1;
}

void rs_wing_free(rs_wing *w)
{
    fv_modes_free(&w->md);
    if (w->st.destroy)
        w->st.destroy(w->st.ctx);
    fv_mesh_free(&w->m);
    fv_case_free(&w->c);
    free(w->json);
}

void rs_link_init(fvcosim_link *l, const rs_wing *w, const char *name, const char *program)
{
    memset(l, 0, sizeof *l);
    fvc_options_init(&l->copts);
    l->copts.name = name;
    l->copts.connect_timeout = 30.0;
    l->call = (fvc_call){.timeout = 2.0, .retries = 1};
    l->case_json = w->json;
    l->mesh = &w->m;
    l->gaf_aero = "strip";
    l->reconnect_timeout = 60.0;
    l->program = program;
}

void rs_kill_restart(fvp_child *srv, const char *id, double delay)
{
    fvp_signal(srv, SIGKILL);
    FVT_CHECK(fvp_wait(srv, 10.0) == 128 + SIGKILL);
    if (delay > 0) {
        char cmd[2048];
        snprintf(cmd, sizeof cmd, "sleep %g; exec '%s' --id %s --status-period-ms 200 --workers 2", delay,
                 fvp_server_exe(), id);
        const char *argv[] = {"/bin/sh", "-c", cmd, NULL};
        FVT_CHECK(fvp_spawn(srv, (char *const *)argv, 0));
        return;
    }
    FVT_CHECK(fvd_start_server(srv, id, NULL));
    char watch_name[128];
    snprintf(watch_name, sizeof watch_name, "%s-watch", id);
    fvc_client *watch = fvd_connect(watch_name, 30.0); /* the new server is up */
    FVT_CHECK(watch != NULL);
    fvc_disconnect(watch);
}
