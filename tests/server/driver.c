/* Test-driver steps shared by the server integration tests (driver.h). */
#include "driver.h"

#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

int fvd_start_server(fvp_child *srv, const char *id, const char *const *extra)
{
    const char *argv[40] = { fvp_server_exe(), "--id", id, "--status-period-ms", "200", "--workers", "2" };
    int n = 7;
    for (int i = 0; extra && extra[i] && n < 38; i++)
        argv[n++] = extra[i];
    argv[n] = NULL;
    return fvp_spawn(srv, (char *const *)argv, 0);
}

fvc_client *fvd_connect(const char *name, double timeout)
{
    fvc_options o;
    fvc_options_init(&o);
    o.name = name;
    o.connect_timeout = timeout;
    fvc_client *c = NULL;
    fv_error err;
    if (fvc_connect(&o, &c, &err)) {
        fprintf(stderr, "%s: connect: %s\n", name, err.msg);
        return NULL;
    }
    return c;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int fvd_wait_status(fvc_client *c, int want_cases, int want_clients, double timeout, fvc_server_info *st)
{
    double deadline = now_s() + timeout;
    fv_error err;
    memset(st, 0, sizeof *st);
    while (now_s() < deadline) {
        if (fvc_server_status(c, st, 1, 1.0, &err) == 0 && st->cases == want_cases &&
            (want_clients < 0 || st->clients == want_clients))
            return 1;
    }
    return 0;
}

int fvd_stop_server(fvp_child *srv)
{
    fvp_signal(srv, SIGTERM);
    return fvp_wait(srv, 60.0);
}
