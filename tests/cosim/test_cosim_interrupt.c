/* Ctrl-C (SIGINT) and SIGTERM on a structural client (flexvlm-beam) with a
 * real server: the client stops at its next aerodynamic request, writes the
 * partial summary JSON (converged false, the error says "interrupted by
 * SIGINT", the rigid CL it computed), prints where the checkpoint is and the
 * command that resumes, and exits 128 + the signal (130, 143). The printed
 * resume command then finishes the run. Before, the client died at once
 * with no word and no summary. */
#include "driver.h"
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct {
    int status;
    int said_interrupted, said_checkpoint, said_resume;
} interrupted_run;

/* Starts the client, sends sig once increment 3 runs, reads it to the end. */
static interrupted_run interrupt_at_inc3(const char *const *argv, int sig, const char *signame)
{
    interrupted_run r = {.status = -1};
    fvp_child c;
    if (!fvp_spawn(&c, (char *const *)argv, 1))
        return r;
    char line[2048], want[64];
    int seen = 0;
    while (!seen && fvp_read_line(&c, line, sizeof line, 60.0))
        seen = strncmp(line, "inc 3/5", 7) == 0;
    FVT_CHECK(seen);
    fvp_signal(&c, sig);
    snprintf(want, sizeof want, "interrupted by %s", signame);
    while (fvp_read_line(&c, line, sizeof line, 60.0)) {
        r.said_interrupted |= strstr(line, want) != NULL;
        r.said_checkpoint |= strstr(line, "checkpoint ") && strstr(line, "holds increment");
        r.said_resume |= strstr(line, "resume with:") && strstr(line, "--resume");
    }
    r.status = fvp_wait(&c, 30.0);
    return r;
}

int main(void)
{
    fvp_test_env(94);
    char case_path[1024], dir[] = "/tmp/fvintXXXXXX";
    fvt_source_path("tests/cosim/resume_case.json", case_path, sizeof case_path);
    FVT_CHECK(mkdtemp(dir) != NULL);
    char out[1100], json[1200], cp[1200];
    snprintf(out, sizeof out, "%s/out", dir);
    snprintf(json, sizeof json, "%s/out/resume_case_coupled.json", dir);
    snprintf(cp, sizeof cp, "%s/out/resume_case.checkpoint.json", dir);

    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "interrupt-test", NULL));

    const char *args[] = {FLEXVLM_BEAM_EXE, case_path, "--out", out, NULL};
    interrupted_run r = interrupt_at_inc3(args, SIGINT, "SIGINT");
    printf("SIGINT: exit %d, said interrupted %d, checkpoint %d, resume %d\n", r.status, r.said_interrupted,
           r.said_checkpoint, r.said_resume);
    FVT_CHECK(r.status == 130);
    FVT_CHECK(r.said_interrupted && r.said_checkpoint && r.said_resume);
    cJSON *j = fvt_load_json(json);
    FVT_CHECK(j != NULL);
    if (j) {
        const cJSON *e = cJSON_GetObjectItem(j, "error"), *rigid = cJSON_GetObjectItem(j, "CL_rigid");
        FVT_CHECK(cJSON_IsFalse(cJSON_GetObjectItem(j, "converged")));
        FVT_CHECK(cJSON_IsString(e) && strstr(e->valuestring, "interrupted by SIGINT"));
        FVT_CHECK(cJSON_IsNumber(rigid) && rigid->valuedouble > 0);
    }
    cJSON_Delete(j);
    cJSON *ck = fvt_load_json(cp);
    const cJSON *inc = ck ? cJSON_GetObjectItem(ck, "increment") : NULL;
    FVT_CHECK(cJSON_IsNumber(inc) && inc->valuedouble >= 2 && inc->valuedouble < 5);
    cJSON_Delete(ck);

    /* The printed command finishes the run. */
    const char *resume[] = {FLEXVLM_BEAM_EXE, case_path, "--out", out, "--checkpoint", cp, "--resume", "--quiet",
                            NULL};
    fvp_child c;
    FVT_CHECK(fvp_spawn(&c, (char *const *)resume, 0));
    FVT_CHECK(fvp_wait(&c, 60.0) == 0);
    j = fvt_load_json(json);
    FVT_CHECK(j && cJSON_IsTrue(cJSON_GetObjectItem(j, "converged")));
    cJSON_Delete(j);

    /* SIGTERM (a service manager stopping it) the same way, exit 143. */
    r = interrupt_at_inc3(args, SIGTERM, "SIGTERM");
    printf("SIGTERM: exit %d\n", r.status);
    FVT_CHECK(r.status == 143 && r.said_interrupted && r.said_resume);

    FVT_CHECK(fvd_stop_server(&srv) == 0);
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    FVT_CHECK(system(cmd) == 0);
    return fvt_finish("test_cosim_interrupt");
}
