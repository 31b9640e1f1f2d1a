/* Integration test of the server's configuration: a bad config file (unknown
 * key, out-of-range value) stops the server at start-up with exit status 2;
 * a good one is applied (server id seen by clients, limits.max_clients = 1
 * rejects a second client with a message naming the limit, workers and cache
 * budget reported in ServerStatus). */
#include "driver.h"
#include "fvtest.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

int main(void)
{
    fvp_test_env(78);
    char bad1[128], bad2[128], good[128];
    snprintf(bad1, sizeof bad1, "/tmp/fvs_cfg_%ld_bad1.json", (long)getpid());
    snprintf(bad2, sizeof bad2, "/tmp/fvs_cfg_%ld_bad2.json", (long)getpid());
    snprintf(good, sizeof good, "/tmp/fvs_cfg_%ld_good.json", (long)getpid());
    write_text(bad1, "{ \"wrkers\": 2 }");
    write_text(bad2, "{ \"limits\": { \"max_panels\": -3 } }");
    write_text(good, "{ \"server_id\": \"cfg-test\", \"workers\": 3, \"cache_budget_mb\": 7,\n"
                     "  \"log_level\": \"warn\", \"limits\": { \"max_clients\": 1 } }");
    const char *a1[] = { fvp_server_exe(), "--config", bad1, NULL };
    const char *a2[] = { fvp_server_exe(), "--config", bad2, NULL };
    const char *a3[] = { fvp_server_exe(), "--workers", "0", NULL };
    fvp_child s1, s2, s3;
    FVT_CHECK(fvp_spawn(&s1, (char *const *)a1, 0) && fvp_wait(&s1, 30.0) == 2);
    FVT_CHECK(fvp_spawn(&s2, (char *const *)a2, 0) && fvp_wait(&s2, 30.0) == 2);
    FVT_CHECK(fvp_spawn(&s3, (char *const *)a3, 0) && fvp_wait(&s3, 30.0) == 2);

    const char *ag[] = { fvp_server_exe(), "--config", good, "--status-period-ms", "200", NULL };
    fvp_child srv;
    FVT_CHECK(fvp_spawn(&srv, (char *const *)ag, 0));
    fvc_client *first = fvd_connect("first", 30.0);
    FVT_CHECK(first != NULL);
    if (first) {
        FVT_CHECK(strcmp(fvc_server_id(first), "cfg-test") == 0);
        fvc_server_info st;
        fv_error err;
        FVT_CHECK(fvc_server_status(first, &st, 1, 5.0, &err) == 0);
        FVT_CHECK(st.workers == 3);
        FVT_CHECK(st.cache_budget == (unsigned long long)(7.0 * 1048576.0));
        fvc_options o;
        fvc_options_init(&o);
        o.name = "second";
        fvc_client *second = NULL;
        int rc = fvc_connect(&o, &second, &err);
        printf("second client with max_clients = 1: rc %d: %s\n", rc, err.msg);
        FVT_CHECK(rc == FV_ERR_LIMIT && strstr(err.msg, "max_clients") != NULL);
        fvc_disconnect(second);
        fvc_disconnect(first);
    }
    int rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    unlink(bad1);
    unlink(bad2);
    unlink(good);
    return fvt_finish("server config");
}
