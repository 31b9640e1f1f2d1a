/* Integration test: a real flexvlm-server and four real client processes
 * over DDS (loopback config): two clients with different cases (ae249_4x10,
 * cranked) and two with the same case file (ae249_6x20), all at once. Each
 * client checks every reply against its request and against an in-process
 * solver bit for bit, the refactorisation counters, and a repeated seq
 * answered from the cache (test_client.c). Here: every client passes; the
 * server's solve counter equals the solves the clients asked for (the cache
 * hits did not solve); every case is freed; the server exits 0 on SIGTERM. */
#include "driver.h"
#include "fvtest.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(void)
{
    fvp_test_env(71);
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "test-interleaved", NULL));
    fvc_client *watch = fvd_connect("watch", 30.0);
    FVT_CHECK(watch != NULL);
    if (!watch) {
        fvd_stop_server(&srv);
        return fvt_finish("server interleaved");
    }
    struct { const char *file, *tag, *n; } runs[] = {
        { "ae249_4x10.json", "A", "9" },
        { "cranked.json", "B", "6" },
        { "ae249_6x20.json", "C", "8" },
        { "ae249_6x20.json", "D", "8" },
    };
    enum { N = sizeof runs / sizeof runs[0] };
    fvp_child cl[N];
    char paths[N][1024];
    for (int i = 0; i < N; i++) {
        fvp_example(runs[i].file, paths[i], sizeof paths[i]);
        const char *argv[] = { fvp_client_exe(), "interleave", paths[i], runs[i].tag, runs[i].n, NULL };
        FVT_CHECK(fvp_spawn(&cl[i], (char *const *)argv, 1));
    }
    long total = 0;
    for (int i = 0; i < N; i++) {
        char line[256];
        long solves = -1;
        while (fvp_read_line(&cl[i], line, sizeof line, 240.0))
            if (sscanf(line, "solves %ld", &solves) == 1)
                break;
        int rc = fvp_wait(&cl[i], 240.0);
        printf("client %s (%s): exit %d, %ld solves\n", runs[i].tag, runs[i].file, rc, solves);
        FVT_CHECK(rc == 0);
        FVT_CHECK(solves == atol(runs[i].n));
        total += solves;
    }
    fvc_server_info st;
    int ok = fvd_wait_status(watch, 0, 1, 10.0, &st);
    printf("server: cases %d clients %d requests %llu solves %llu cache hits %llu\n", st.cases, st.clients,
           (unsigned long long)st.requests, (unsigned long long)st.solves, (unsigned long long)st.cache_hits);
    FVT_CHECK(ok);
    FVT_CHECK((long)st.solves == total);
    FVT_CHECK(st.cache_hits == N);
    fvc_disconnect(watch);
    int rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    return fvt_finish("server interleaved");
}
