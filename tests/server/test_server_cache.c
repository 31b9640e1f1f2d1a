/* Integration test: the LRU factorisation budget. With --cache-mb 0.01 no
 * factorisation fits, so each case is dropped after its solve and the next
 * request on it refactorises; the answers stay bitwise equal to an
 * in-process solver that releases the same way (test_client.c "evict"). */
#include "driver.h"
#include "fvtest.h"

#include <stdio.h>

int main(void)
{
    fvp_test_env(74);
    fvp_child srv;
    const char *extra[] = { "--cache-mb", "0.01", NULL };
    FVT_CHECK(fvd_start_server(&srv, "test-cache", extra));
    char path[1024];
    fvp_example("ae249_6x20.json", path, sizeof path);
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
