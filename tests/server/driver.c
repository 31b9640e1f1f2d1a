/* Test-driver steps shared by the server integration tests (driver.h). */
#include "driver.h"
#include "fvtest.h"
#include "flexvlm/clock.h"

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>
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

int fvd_wait_status(fvc_client *c, int want_cases, int want_clients, double timeout, fvc_server_info *st)
{
    double deadline = fv_monotonic_seconds() + timeout;
    fv_error err;
    memset(st, 0, sizeof *st);
    while (fv_monotonic_seconds() < deadline) {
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

void fvd_write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

void fvd_expect_refused(const char *label, const char *cfg_text, const char *extra, const char *want)
{
    char path[128], cmd[1024];
    snprintf(path, sizeof path, "/tmp/fvs_cfg_%ld_strict.json", (long)getpid());
    if (cfg_text)
        fvd_write_text(path, cfg_text);
    snprintf(cmd, sizeof cmd, "exec %s %s%s %s 2>&1", fvp_server_exe(), cfg_text ? "--config " : "",
             cfg_text ? path : "", extra ? extra : "");
    const char *argv[] = { "/bin/sh", "-c", cmd, NULL };
    fvp_child ch;
    int found = 0;
    char line[1024];
    FVT_CHECK(fvp_spawn(&ch, (char *const *)argv, 1));
    while (fvp_read_line(&ch, line, sizeof line, 20.0))
        if (strstr(line, want)) {
            found = 1;
            printf("%-22s refused: %s\n", label, line);
        }
    int rc = fvp_wait(&ch, 20.0);
    if (!found || rc != 2)
        fprintf(stderr, "%s: exit %d, no line with \"%s\"\n", label, rc, want);
    FVT_CHECK(rc == 2);
    FVT_CHECK(found);
    unlink(path);
}
