/* Integration test: replies of a 4000-panel case (10 x 400, ~0.6 MB per
 * LoadsReply) get through the loopback configuration intact and bitwise
 * equal to the in-process solve, for two clients at once. Slow (two
 * 4000-unknown factorisations per shape in each process): labelled slow. */
#include "driver.h"
#include "fvtest.h"

#include <stdio.h>

int main(void)
{
    fvp_test_env(75);
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "test-large", NULL));
    const char *a1[] = { fvp_client_exe(), "generated", "10", "400", "L1", "4", NULL };
    const char *a2[] = { fvp_client_exe(), "generated", "8", "520", "L2", "4", NULL };
    fvp_child c1, c2;
    FVT_CHECK(fvp_spawn(&c1, (char *const *)a1, 0));
    FVT_CHECK(fvp_spawn(&c2, (char *const *)a2, 0));
    int r1 = fvp_wait(&c1, 600.0), r2 = fvp_wait(&c2, 600.0);
    printf("4000-panel client exit %d, 4160-panel client exit %d\n", r1, r2);
    FVT_CHECK(r1 == 0);
    FVT_CHECK(r2 == 0);
    int rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    return fvt_finish("server large replies");
}
