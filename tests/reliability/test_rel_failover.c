/* Failover in a pool of three servers (issue 10), with real processes:
 * flexvlm-beam clients on tests/reliability/ae249_flexible_4x10.json are
 * placed on servers fo-A, fo-B, fo-C; the server of one of them is SIGKILLed
 * at its third iteration (the client is held with SIGSTOP across the kill so
 * that it is mid-run whatever the machine's speed). That client must notice
 * (liveliness), move to another live server, re-open its case and continue
 * the iteration it was at; its summary JSON must equal an uninterrupted
 * run's in every number except the t_* timings, and it must say it moved
 * ("died, moved to"), not that a server restarted. The clients on the other
 * servers finish untouched with the same numbers. Then every server is
 * killed under a client with --reconnect-timeout 4: it must fail (exit 1)
 * after about lease + 4 s with an error naming the lost server and the
 * timeout. */
#include "reldriver.h"
#include "relcommon.h"
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char case_path[1024], dir[256];

static int spawn_beam(fvp_child *c, const char *json, const char *extra1, const char *extra2)
{
    const char *argv[] = { FVREL_BEAM_EXE, case_path, "--json", json, "--connect-timeout", "30", extra1, extra2, NULL };
    return fvp_spawn(c, (char *const *)argv, 1);
}

/* Reads until "connected to server X"; X into id. */
static int connected_to(fvp_child *c, char *id, size_t n)
{
    char line[512];
    while (fvp_read_line(c, line, sizeof line, 60.0))
        if (!strncmp(line, "connected to server ", 20)) {
            snprintf(id, n, "%.120s", line + 20);
            return 1;
        }
    return 0;
}

static int same_as(const cJSON *ref, const char *path, const char *label)
{
    cJSON *b = fvt_load_json(path);
    char where[256] = "";
    int same = ref && b && rel_same_json(ref, b, where, sizeof where);
    printf("%s: %s%s\n", label, same ? "identical to the uninterrupted run" : "DIFFERS at ", same ? "" : where);
    cJSON_Delete(b);
    return same;
}

int main(void)
{
    fvp_test_env(108);
    fvt_source_path("tests/reliability/ae249_flexible_4x10.json", case_path, sizeof case_path);
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/fvrel-failover-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    FVT_CHECK(mkdtemp(dir) != NULL);
    char ref_json[320], js[4][320], line[512];
    snprintf(ref_json, sizeof ref_json, "%s/ref.json", dir);
    for (int i = 0; i < 4; i++)
        snprintf(js[i], sizeof js[i], "%s/c%d.json", dir, i);

    /* uninterrupted reference */
    fvp_child ref_srv, cl[4];
    FVT_CHECK(fvd_start_server(&ref_srv, "fo-ref", NULL));
    FVT_CHECK(spawn_beam(&cl[0], ref_json, NULL, NULL));
    while (fvp_read_line(&cl[0], line, sizeof line, 120.0)) {
    }
    FVT_CHECK(fvp_wait(&cl[0], 60.0) == 0);
    FVT_CHECK(fvd_stop_server(&ref_srv) == 0);
    cJSON *ref = fvt_load_json(ref_json);
    FVT_CHECK(ref != NULL);

    fvp_child srv[3];
    const char *ids[3] = { "fo-A", "fo-B", "fo-C" };
    for (int i = 0; i < 3; i++)
        FVT_CHECK(fvd_start_server(&srv[i], ids[i], NULL));
    /* two bystanders, then the victim */
    char on[3][128];
    FVT_CHECK(spawn_beam(&cl[1], js[1], NULL, NULL) && connected_to(&cl[1], on[1], sizeof on[1]));
    FVT_CHECK(spawn_beam(&cl[2], js[2], NULL, NULL) && connected_to(&cl[2], on[2], sizeof on[2]));
    FVT_CHECK(spawn_beam(&cl[0], js[0], NULL, NULL) && connected_to(&cl[0], on[0], sizeof on[0]));
    printf("clients placed on %s, %s (bystanders) and %s (victim)\n", on[1], on[2], on[0]);
    int seen = 0;
    while (seen < 3 && fvp_read_line(&cl[0], line, sizeof line, 60.0))
        seen += strncmp(line, "inc 1/", 6) == 0;
    FVT_CHECK(seen == 3);
    fvp_signal(&cl[0], SIGSTOP);
    int victim = -1;
    for (int i = 0; i < 3; i++)
        if (!strcmp(on[0], ids[i]))
            victim = i;
    FVT_CHECK(victim >= 0);
    if (victim < 0)
        victim = 0;
    fvp_signal(&srv[victim], SIGKILL);
    double t_kill = fv_monotonic_seconds();
    FVT_CHECK(fvp_wait(&srv[victim], 10.0) == 128 + SIGKILL);
    fvp_signal(&cl[0], SIGCONT);
    int moved = 0, restarted = 0;
    while (fvp_read_line(&cl[0], line, sizeof line, 120.0)) {
        if (strstr(line, "server died: moved 1 time(s), last from ") && strstr(line, ids[victim]))
            moved = 1;
        restarted |= strstr(line, "restarted") != NULL || strstr(line, "went away") != NULL;
    }
    int st = fvp_wait(&cl[0], 60.0);
    printf("victim: server %s killed at inc 1 it 3; client exit %d %.2f s after the kill, moved %d, "
           "restart claimed %d\n", ids[victim], st, fv_monotonic_seconds() - t_kill, moved, restarted);
    FVT_CHECK(st == 0 && moved && !restarted);
    for (int i = 1; i < 3; i++) {
        while (fvp_read_line(&cl[i], line, sizeof line, 120.0)) {
        }
        FVT_CHECK(fvp_wait(&cl[i], 60.0) == 0);
    }
    FVT_CHECK(same_as(ref, js[0], "victim (moved)"));
    FVT_CHECK(same_as(ref, js[1], "bystander 1"));
    FVT_CHECK(same_as(ref, js[2], "bystander 2"));

    /* every server gone */
    FVT_CHECK(spawn_beam(&cl[3], js[3], "--reconnect-timeout", "4"));
    char on3[128];
    FVT_CHECK(connected_to(&cl[3], on3, sizeof on3));
    fvp_signal(&cl[3], SIGSTOP);
    for (int i = 0; i < 3; i++)
        if (i != victim) {
            fvp_signal(&srv[i], SIGKILL);
            fvp_wait(&srv[i], 10.0);
        }
    t_kill = fv_monotonic_seconds();
    fvp_signal(&cl[3], SIGCONT);
    while (fvp_read_line(&cl[3], line, sizeof line, 60.0)) {
    }
    st = fvp_wait(&cl[3], 60.0);
    double t_fail = fv_monotonic_seconds() - t_kill;
    cJSON *f = fvt_load_json(js[3]);
    const cJSON *e = f ? cJSON_GetObjectItemCaseSensitive(f, "error") : NULL;
    printf("all servers killed: client exit %d after %.2f s: %s\n", st, t_fail,
           cJSON_IsString(e) ? e->valuestring : "(no error in JSON)");
    FVT_CHECK(st == 1);
    FVT_CHECK(cJSON_IsString(e) && strstr(e->valuestring, "no live flexvlm-server took over within 4 s") &&
              strstr(e->valuestring, on3));
    FVT_CHECK(t_fail > 4.0 && t_fail < 15.0);
    cJSON_Delete(f);
    cJSON_Delete(ref);
    unlink(ref_json);
    for (int i = 0; i < 4; i++)
        unlink(js[i]);
    FVT_CHECK(rmdir(dir) == 0);
    return fvt_finish("failover");
}
