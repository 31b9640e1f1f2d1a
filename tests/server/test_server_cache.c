/* Integration test: the LRU factorisation budget. The budget is what one
 * case needs at its peak (fv_solver_peak_bytes, measured in-process; a
 * smaller one refuses the case at open, test_server_replies): one case fits,
 * two do not, so alternating between two cases evicts the idle one after
 * each solve and the next request on it refactorises; the answers stay
 * bitwise equal to an in-process solver that releases the same way
 * (test_client.c "evict"). */
#include "driver.h"
#include "fvtest.h"

#include <stdio.h>
#include <stdlib.h>

int main(void)
{
    fvp_test_env(74);
    char path[1024];
    fvp_example("ae249_6x20.json", path, sizeof path);
    char *json = fvt_read_file(path);
    fvt_local_case lc;
    fv_error err;
    FVT_CHECK(json && fvt_local_open(json, &lc, &err) == 0);
    if (fvt_failures)
        return fvt_finish("server cache");
    size_t peak = fv_solver_peak_bytes(lc.solver);
    fvt_local_free(&lc);
    free(json);
    char mb[32];
    snprintf(mb, sizeof mb, "%.6f", (peak + 1024) / 1048576.0);
    printf("one case needs %zu bytes at its peak: --cache-mb %s\n", peak, mb);
    fvp_child srv;
    const char *extra[] = { "--cache-mb", mb, NULL };
    FVT_CHECK(fvd_start_server(&srv, "test-cache", extra));
    const char *argv[] = { fvp_client_exe(), "evict", path, NULL };
    fvp_child c;
    FVT_CHECK(fvp_spawn(&c, (char *const *)argv, 0));
    int rc = fvp_wait(&c, 240.0);
    printf("evict client exit %d\n", rc);
    FVT_CHECK(rc == 0);
    rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    return fvt_finish("server cache");
}
