/* Two structural clients on one server at the same time — the built-in beam
 * and CalculiX shells, each with its own case — both reach equilibrium, and
 * one monitor started before them shows both runs and both summaries. */
#include "driver.h"
#include "fvtest.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(void)
{
    fvp_test_env(94);
    char beam_case[1024], ccx_case[1024], dir[] = "/tmp/fvtwoXXXXXX";
    fvt_source_path("tests/cosim/resume_case.json", beam_case, sizeof beam_case);
    fvt_source_path("tests/ccx/ae249_ccx_4x10.json", ccx_case, sizeof ccx_case);
    FVT_CHECK(mkdtemp(dir) != NULL);
    char csv[1100];
    snprintf(csv, sizeof csv, "%s/it.csv", dir);

    fvp_child srv, mon, beam, ccx;
    FVT_CHECK(fvd_start_server(&srv, "two-clients", NULL));
    const char *a_mon[] = {FLEXVLM_MONITOR_EXE, "--runs", "2", "--duration", "120", "--csv", csv, NULL};
    FVT_CHECK(fvp_spawn(&mon, (char *const *)a_mon, 1));
    const char *a_beam[] = {FLEXVLM_BEAM_EXE, beam_case, "--name", "beam", "--quiet", NULL};
    const char *a_ccx[] = {FLEXVLM_CCX_EXE, ccx_case, "--name", "shells", "--work-dir", dir, "--quiet", NULL};
    FVT_CHECK(fvp_spawn(&beam, (char *const *)a_beam, 0));
    FVT_CHECK(fvp_spawn(&ccx, (char *const *)a_ccx, 0));
    FVT_CHECK(fvp_wait(&beam, 120.0) == 0);
    FVT_CHECK(fvp_wait(&ccx, 120.0) == 0);

    char line[1024];
    int beam_lines = 0, ccx_lines = 0, summaries = 0;
    while (fvp_read_line(&mon, line, sizeof line, 30.0)) {
        beam_lines += strncmp(line, "[resume_case/beam]", 18) == 0;
        ccx_lines += strncmp(line, "[ae249_ccx_4x10/shells]", 23) == 0;
        summaries += strncmp(line, "== [", 4) == 0 && strstr(line, "converged") != NULL;
    }
    FVT_CHECK(fvp_wait(&mon, 30.0) == 0);
    printf("monitor: %d beam lines, %d ccx lines, %d summaries\n", beam_lines, ccx_lines, summaries);
    FVT_CHECK(beam_lines > 5);
    FVT_CHECK(ccx_lines > 3);
    FVT_CHECK(summaries == 2);

    FVT_CHECK(fvd_stop_server(&srv) == 0);
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    FVT_CHECK(system(cmd) == 0);
    return fvt_finish("test_cosim_two_clients");
}
