/* flexvlm-server: the aero solver daemon. Reads its configuration, opens the
 * DDS endpoints, starts the worker pool and runs the dispatcher until SIGINT
 * or SIGTERM, then joins the workers and frees every case and client so that
 * a sanitizer build exits leak-free. */
#include "server.h"
#include "log.h"
#include "fvargs.h"
#include "flexvlm/clock.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/random.h>

static volatile sig_atomic_t stop_requested = 0;

static void on_signal(int sig)
{
    (void)sig;
    stop_requested = 1;
}

static void free_everything(fvs_server *s)
{
    fvs_client *graveyard = NULL;
    pthread_mutex_lock(&s->lock);
    while (s->cases) {
        fvs_case *cs = s->cases;
        cs->doomed = 1;
        cs->doomed_why = "the server is shutting down";
        fvs_case_unlink(s, cs, &graveyard);
        fvs_case_free(cs);
    }
    pthread_mutex_unlock(&s->lock);
    fvs_answer_dropped(s);
    pthread_mutex_lock(&s->lock);
    while (s->clients) {
        fvs_client *c = s->clients;
        c->gone = 1;
        c->refs = 1;
        fvs_client_unref(s, c, &graveyard);
    }
    pthread_mutex_unlock(&s->lock);
    fvs_client_bury(s, graveyard);
    fvs_pool_free(s);
}

static int run(int argc, char **argv)
{
    fvs_server srv;
    memset(&srv, 0, sizeof srv);
    fvs_config_defaults(&srv.cfg);
    fv_error err;
    fv_error_clear(&err);
    int help = 0;
    if (fvs_config_from_args(&srv.cfg, argc, argv, &help, &err)) {
        fprintf(stderr, "flexvlm-server: %s\n", err.msg);
        fvs_config_usage(stderr, argv[0]);
        return 2;
    }
    if (help) {
        fvs_config_usage(stdout, argv[0]);
        return 0;
    }
    /* --service / service replace FLEXVLM_SERVICE; without them the
     * variable is the service and is checked like them. */
    if (!srv.cfg.service[0] && fvw_service_check(&err)) {
        fprintf(stderr, "flexvlm-server: %s\n", err.msg);
        return 2;
    }
    dds_domainid_t dom;
    if (fvw_domain_id(srv.cfg.domain_id, "--domain", &dom, &err)) {
        fprintf(stderr, "flexvlm-server: %s\n", err.msg);
        return 2;
    }
    fvs_log_set_level(srv.cfg.log_level);
    if (srv.cfg.service[0])
        setenv("FLEXVLM_SERVICE", srv.cfg.service, 1);  /* read by fvw_service() */
    pthread_mutex_init(&srv.lock, NULL);
    pthread_cond_init(&srv.wake, NULL);
    srv.t_start = fv_monotonic_seconds();
    uint16_t epoch = 0;
    if (getrandom(&epoch, sizeof epoch, 0) != (ssize_t)sizeof epoch)
        epoch = (uint16_t)(srv.t_start * 1000.0);
    srv.handle_epoch = (uint64_t)(epoch | 1u) << 48;

    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    signal(SIGPIPE, SIG_IGN);

    int rc = fvs_dds_open(&srv, &err);
    if (!rc)
        rc = fvs_reaper_start(&srv, &err);
    if (!rc)
        rc = fvs_workers_start(&srv, &err);
    if (rc) {
        fvs_log(FVS_LOG_ERROR, "startup failed: %s", err.msg);
    } else {
        const char *uri = getenv("CYCLONEDDS_URI");
        fvs_log(FVS_LOG_INFO,
                "flexvlm-server %s (protocol %u) id=%s domain=%u service=%s workers=%d cache=%.0fMB dds=%s",
                FLEXVLM_VERSION_STRING, flexvlm_PROTOCOL_VERSION, srv.cfg.server_id, (unsigned)srv.domain_id,
                fvw_service() ? fvw_service() : "(default partition)",
                srv.cfg.workers, srv.cfg.cache_budget_mb,
                srv.cfg.dds_config[0] ? srv.cfg.dds_config : uri ? uri : "(cyclone default)");
        fvs_publish_status(&srv);
        fvs_dispatch(&srv, &stop_requested);
        fvs_log(FVS_LOG_INFO,
                "shutting down: %llu requests, %llu solves (%llu factorisations, %llu krylov in %llu GMRES "
                "steps, %llu flow-only, %llu same geometry), %llu cache hits",
                (unsigned long long)srv.count.requests, (unsigned long long)srv.count.solves,
                (unsigned long long)srv.count.factorisations, (unsigned long long)srv.count.krylov_solves,
                (unsigned long long)srv.count.krylov_steps, (unsigned long long)srv.count.flow_only,
                (unsigned long long)srv.count.same_geometry, (unsigned long long)srv.count.cache_hits);
    }
    fvs_workers_stop(&srv);
    fvs_reaper_stop(&srv);
    free_everything(&srv);
    fvs_dds_close(&srv);
    pthread_cond_destroy(&srv.wake);
    pthread_mutex_destroy(&srv.lock);
    return rc || srv.duplicate_id ? 1 : 0;
}

int main(int argc, char **argv)
{
    fva_program_start();
    return fva_finish("flexvlm-server", run(argc, argv));
}
