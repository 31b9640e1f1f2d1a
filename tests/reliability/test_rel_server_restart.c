/* Fault (b): the server killed (SIGKILL) in the middle of a flexvlm-beam
 * co-simulation and a new server started on the same domain. The client must
 * notice (request timeout, server liveliness gone), reconnect, re-open its
 * case and finish; its summary JSON must hold exactly the numbers of an
 * uninterrupted run (every number except the t_* timings: CL, tip
 * displacement, nodes, iteration counts and every iteration's residual). The
 * case is tests/reliability/ae249_flexible_4x10.json, the flexible AE-249
 * example on a coarser mesh with two increments.
 *
 * The new server has the killed one's id (a restarted service keeps its
 * --id): the client must report a restart, not a move to another server.
 *
 * argv[1]: seconds between the kill and the new server (default 5: longer
 * than the server's 3 s liveliness lease, so the client sees it gone and
 * waits for a server). test_rel_quick_restart runs it with 1 s: then the retried
 * request reaches the NEW server, which answers "unknown case", and the
 * client must take that as a restart too (fixed in clients/cosim, 7d5cdbd,
 * after this test first failed). */
#include "reldriver.h"
#include "relcommon.h"
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double num(const cJSON *o, const char *k)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    return cJSON_IsNumber(v) ? v->valuedouble : -1;
}

int main(int argc, char **argv)
{
    double delay = argc > 1 ? atof(argv[1]) : 5.0;
    fvp_test_env(102);
    char case_path[1024], dir[256], out1[320], out2[320], line[512];
    fvt_source_path("tests/reliability/ae249_flexible_4x10.json", case_path, sizeof case_path);
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/fvrel-restart-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    FVT_CHECK(mkdtemp(dir) != NULL);
    snprintf(out1, sizeof out1, "%s/plain.json", dir);
    snprintf(out2, sizeof out2, "%s/restarted.json", dir);

    /* Uninterrupted reference run. */
    fvp_child srv, cl;
    FVT_CHECK(fvd_start_server(&srv, "rel-restart-1", NULL));
    const char *plain[] = { FVREL_BEAM_EXE, case_path, "--json", out1, "--connect-timeout", "30", NULL };
    double t0 = fv_monotonic_seconds();
    FVT_CHECK(fvp_spawn(&cl, (char *const *)plain, 1));
    while (fvp_read_line(&cl, line, sizeof line, 120.0)) {
    }
    int st = fvp_wait(&cl, 60.0);
    printf("uninterrupted run: exit %d in %.2f s\n", st, fv_monotonic_seconds() - t0);
    FVT_CHECK(st == 0);
    FVT_CHECK(fvd_stop_server(&srv) == 0);

    /* The same run with the server killed at the third iteration of the
     * first increment and a new one started `delay` s later. */
    FVT_CHECK(fvd_start_server(&srv, "rel-restart-2", NULL));
    const char *again[] = { FVREL_BEAM_EXE, case_path, "--json", out2, "--connect-timeout", "30",
                            "--call-timeout", "1", NULL };
    FVT_CHECK(fvp_spawn(&cl, (char *const *)again, 1));
    int seen = 0;
    while (seen < 3 && fvp_read_line(&cl, line, sizeof line, 120.0))
        seen += strncmp(line, "inc 1/", 6) == 0;
    FVT_CHECK(seen == 3);
    fvp_signal(&srv, SIGKILL);
    double t_kill = fv_monotonic_seconds();
    FVT_CHECK(fvp_wait(&srv, 10.0) == 128 + SIGKILL);
    struct timespec pause = { (time_t)delay, (long)(1e9 * (delay - (double)(time_t)delay)) };
    nanosleep(&pause, NULL);
    FVT_CHECK(fvd_start_server(&srv, "rel-restart-2", NULL));
    double t_restart = fv_monotonic_seconds() - t_kill, t_next = -1;
    int reconnected = 0;
    while (fvp_read_line(&cl, line, sizeof line, 120.0)) {
        if (t_next < 0 && strncmp(line, "inc ", 4) == 0)
            t_next = fv_monotonic_seconds() - t_kill;
        if (strstr(line, "server restarted: case re-opened 1 time(s) on rel-restart-2"))
            reconnected = 1;
        if (strstr(line, "moved") || strstr(line, "went away"))
            reconnected = -1;  /* a restart is not a move */
    }
    st = fvp_wait(&cl, 60.0);
    printf("killed run: server killed at inc 1 it 3, new server %.2f s later, next iteration %.2f s after the "
           "kill, client exit %d after %.2f s, reconnect reported %d\n",
           t_restart, t_next, st, fv_monotonic_seconds() - t_kill, reconnected);
    FVT_CHECK(st == 0);
    FVT_CHECK(reconnected == 1);
    FVT_CHECK(fvd_stop_server(&srv) == 0);

    cJSON *a = fvt_load_json(out1), *b = fvt_load_json(out2);
    FVT_CHECK(a && b);
    if (a && b) {
        char where[256] = "";
        int same = rel_same_json(a, b, where, sizeof where);
        const cJSON *tip = cJSON_GetObjectItemCaseSensitive(b, "tip_displacement");
        printf("CL %.17g / %.17g, iterations %g / %g, tip dz %.6f m: %s%s\n", num(a, "CL"), num(b, "CL"),
               num(a, "iterations"), num(b, "iterations"),
               cJSON_GetArraySize(tip) == 3 ? cJSON_GetArrayItem(tip, 2)->valuedouble : 0.0,
               same ? "identical" : "DIFFER at ", same ? "" : where);
        FVT_CHECK(same);
        FVT_CHECK(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(b, "converged")));
        FVT_CHECK(num(b, "iterations") > 3);
    }
    cJSON_Delete(a);
    cJSON_Delete(b);
    unlink(out1);
    unlink(out2);
    FVT_CHECK(rmdir(dir) == 0);
    return fvt_finish("server restart");
}
