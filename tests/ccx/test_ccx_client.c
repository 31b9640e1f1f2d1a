/* flexvlm-ccx end to end, with real processes on the loopback DDS
 * configuration: a flexvlm-server, the CalculiX client coupled through it,
 * and the in-process `flexvlm coupled` on the same case must give the same
 * result bit for bit (same loop, same aerodynamics, same ccx runs). Failure
 * paths: ccx missing (exit 1 before any DDS traffic matters), no server
 * (exit 1 after the connect timeout), server killed mid-run (exit 1 after
 * the call timeout, partial JSON with the error kept). */
#include "driver.h"
#include "fvtest.h"
#include "flexvlm/clock.h"

#include <cjson/cJSON.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double num(const cJSON *j, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(j, key);
    return cJSON_IsNumber(v) ? v->valuedouble : -1e300;
}

/* Every number of two arrays (nested) equal, bit for bit. */
static int same_numbers(const cJSON *a, const cJSON *b)
{
    if (cJSON_IsNumber(a) && cJSON_IsNumber(b))
        return a->valuedouble == b->valuedouble;
    if (cJSON_IsArray(a) && cJSON_IsArray(b)) {
        if (cJSON_GetArraySize(a) != cJSON_GetArraySize(b))
            return 0;
        const cJSON *y = b->child;
        for (const cJSON *x = a->child; x; x = x->next, y = y->next)
            if (!same_numbers(x, y))
                return 0;
        return 1;
    }
    return 0;
}

static int run(const char *const *argv, double timeout)
{
    fvp_child c;
    if (!fvp_spawn(&c, (char *const *)argv, 0))
        return -2;
    return fvp_wait(&c, timeout);
}

int main(void)
{
    fvp_test_env(86);
    char case_path[1024], dir[256], out_dds[300], out_inp[300], out_fail[300];
    fvt_source_path("tests/ccx/ae249_ccx_4x10.json", case_path, sizeof case_path);
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/fvccx-client-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    FVT_CHECK(mkdtemp(dir) != NULL);
    snprintf(out_dds, sizeof out_dds, "%s/dds.json", dir);
    snprintf(out_inp, sizeof out_inp, "%s/inproc.json", dir);
    snprintf(out_fail, sizeof out_fail, "%s/fail.json", dir);

    /* No server at all: a clear failure after the connect timeout. */
    double t0 = fv_monotonic_seconds();
    const char *noserver[] = {FVCCX_CLIENT_EXE, case_path, "--connect-timeout", "1", "--quiet", NULL};
    int st = run(noserver, 60);
    printf("no server: exit %d after %.1f s\n", st, fv_monotonic_seconds() - t0);
    FVT_CHECK(st == 1);

    /* ccx missing: refused before connecting. */
    const char *noccx[] = {FVCCX_CLIENT_EXE, case_path, "--ccx", "/nonexistent/ccx", "--quiet", NULL};
    st = run(noccx, 60);
    printf("ccx missing: exit %d\n", st);
    FVT_CHECK(st == 1);

    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "test-ccx", NULL));
    /* A relative --work-dir (from the test's scratch folder): ccx runs in
     * job folders below it although it changes directory to run. */
    FVT_CHECK(chdir(dir) == 0);
    const char *dds[] = {FVCCX_CLIENT_EXE, case_path, "--json", out_dds, "--name", "test-ccx-client",
                         "--connect-timeout", "30", "--work-dir", "jobs/relative", NULL};
    t0 = fv_monotonic_seconds();
    st = run(dds, 240);
    double t_dds = fv_monotonic_seconds() - t0;
    const char *inproc[] = {FLEXVLM_CLI_EXE, "coupled", case_path, "--json", out_inp, "--quiet", NULL};
    t0 = fv_monotonic_seconds();
    int st2 = run(inproc, 240);
    printf("client-server exit %d (%.2f s), in-process exit %d (%.2f s)\n", st, t_dds, st2, fv_monotonic_seconds() - t0);
    FVT_CHECK(st == 0 && st2 == 0);

    cJSON *a = fvt_load_json(out_dds), *b = fvt_load_json(out_inp);
    FVT_CHECK(a && b);
    if (a && b) {
        FVT_CHECK(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(a, "converged")));
        printf("CL %.17g / %.17g, CL_rigid %.17g, iterations %g / %g\n", num(a, "CL"), num(b, "CL"),
               num(a, "CL_rigid"), num(a, "iterations"), num(b, "iterations"));
        FVT_CHECK(num(a, "CL") == num(b, "CL"));
        FVT_CHECK(num(a, "CL_rigid") == num(b, "CL_rigid"));
        FVT_CHECK(num(a, "lift") == num(b, "lift"));
        FVT_CHECK(num(a, "iterations") == num(b, "iterations"));
        FVT_CHECK(same_numbers(cJSON_GetObjectItemCaseSensitive(a, "tip_displacement"),
                               cJSON_GetObjectItemCaseSensitive(b, "tip_displacement")));
        FVT_CHECK(same_numbers(cJSON_GetObjectItemCaseSensitive(a, "nodes"),
                               cJSON_GetObjectItemCaseSensitive(b, "nodes")));
        /* The flexible wing really moved: tip up by a few percent of the span. */
        const cJSON *tip = cJSON_GetObjectItemCaseSensitive(a, "tip_displacement");
        double dz = cJSON_IsArray(tip) && cJSON_GetArraySize(tip) == 3 ? cJSON_GetArrayItem(tip, 2)->valuedouble : 0;
        printf("tip dz %.6f m\n", dz);
        FVT_CHECK(dz > 0.01 && dz < 0.2);
    }
    cJSON_Delete(a);
    cJSON_Delete(b);

    /* Server killed mid-run, reconnection disabled: the client gives up
     * after its call timeout (1 s x 3 attempts), exits 1 and keeps the
     * partial results. (Reconnection to a restarted server is tested in
     * tests/reliability.) */
    const char *gone[] = {FVCCX_CLIENT_EXE, case_path, "--json", out_fail, "--call-timeout", "1",
                          "--connect-timeout", "30", "--reconnect-timeout", "0", NULL};
    fvp_child cl;
    FVT_CHECK(fvp_spawn(&cl, (char *const *)gone, 1));
    char line[512] = "";
    int seen = 0;
    while (!seen && fvp_read_line(&cl, line, sizeof line, 60.0))
        seen = strncmp(line, "inc 1/", 6) == 0;
    FVT_CHECK(seen);
    fvp_signal(&srv, SIGKILL);
    t0 = fv_monotonic_seconds();
    while (fvp_read_line(&cl, line, sizeof line, 30.0)) {
    }
    st = fvp_wait(&cl, 60);
    fvp_wait(&srv, 10);
    printf("server killed: client exit %d after %.1f s\n", st, fv_monotonic_seconds() - t0);
    FVT_CHECK(st == 1);
    cJSON *f = fvt_load_json(out_fail);
    FVT_CHECK(f != NULL);
    if (f) {
        const cJSON *e = cJSON_GetObjectItemCaseSensitive(f, "error");
        printf("partial JSON error: %s\n", cJSON_IsString(e) ? e->valuestring : "(none)");
        /* timed out, or noticed the server gone (liveliness), whichever first */
        FVT_CHECK(cJSON_IsString(e) &&
                  (strstr(e->valuestring, "no reply") != NULL || strstr(e->valuestring, "is gone") != NULL));
        FVT_CHECK(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(f, "converged")));
        FVT_CHECK(num(f, "CL_rigid") > 0.4);
    }
    cJSON_Delete(f);

    unlink(out_dds);
    unlink(out_inp);
    unlink(out_fail);
    FVT_CHECK(rmdir("jobs/relative") == 0 && rmdir("jobs") == 0); /* made, and every job folder removed */
    FVT_CHECK(chdir("/") == 0 && rmdir(dir) == 0);
    return fvt_finish("test_ccx_client");
}
