/* A participant that puts another client's id into its requests (a claim
 * any writer can make) must not reach that client's records: the server
 * binds each client id to the participant that made its handshake and drops
 * requests from any other. The attack pre-empts the victim's next sequence
 * numbers with a large reply cache, so without the binding the victim's own
 * next request is answered from the cache with the attacker's error reply
 * (docs/SECURITY.md). With it, the victim's requests all succeed and equal
 * the in-process library's answer. */
#include "driver.h"
#include "fvtest.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(void)
{
    fvp_test_env(79);
    char path[1024];
    fvp_example("ae249_4x10.json", path, sizeof path);
    char *json = fvt_read_file(path);
    FVT_CHECK(json != NULL);
    fv_case c;
    fv_mesh m;
    fv_solver *solver = NULL;
    fv_error err;
    fv_case_init(&c);
    FVT_CHECK(json && fv_case_parse_json(json, &c, &err) == FV_OK);
    FVT_CHECK(fv_mesh_build(&c, &m, &err) == FV_OK);
    FVT_CHECK(fv_solver_create(&c, &m, &solver, &err) == FV_OK);

    const char *extra[] = {"--reply-cache", "1024", NULL};
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "spoof-test", extra));
    fvc_client *victim = fvd_connect("victim", 20.0);
    FVT_CHECK(victim != NULL);
    fvc_case_info ci;
    memset(&ci, 0, sizeof ci);
    fvc_call call = {.timeout = 10.0, .retries = 0};
    FVT_CHECK(victim && fvc_open_case(victim, json, &call, &ci, &err) == FV_OK);
    fv_results res;
    memset(&res, 0, sizeof res);
    fvc_loads_info info;
    FVT_CHECK(fvc_request_loads(victim, ci.handle, 1, 1, NULL, 0, NULL, &call, &res, &info, &err) == FV_OK);

    /* The attacker writes requests as the victim, seq s+1 onwards. */
    char seq0[32], domain[16];
    snprintf(seq0, sizeof seq0, "%llu", (unsigned long long)(info.seq + 1));
    snprintf(domain, sizeof domain, "%s", getenv("FLEXVLM_DOMAIN_ID"));
    setenv("SECPROBE_SEQ0", seq0, 1);
    const char *hex = fvc_client_id_hex(victim);
    const char *argv[] = {FV_SECPROBE, "snoop", domain, hex, hex, "3", "10", NULL};
    fvp_child atk;
    FVT_CHECK(fvp_spawn(&atk, (char *const *)argv, 1));
    char line[256];
    long written = 0;
    while (fvp_read_line(&atk, line, sizeof line, 20.0))
        sscanf(line, "written %ld", &written);
    FVT_CHECK(fvp_wait(&atk, 20.0) == 0);
    printf("attacker wrote %ld requests as client %.8s from seq %s\n", written, hex, seq0);
    FVT_CHECK(written > 10);

    int ok = 0;
    for (int k = 0; k < 5; k++) {
        fvc_flow flow = {.alpha_deg = 2.0 + k, .speed = 10.0, .density = 1.225};
        fv_flow lf = c.flow;
        lf.alpha_deg = flow.alpha_deg;
        lf.speed = flow.speed;
        lf.density = flow.density;
        fv_results mine;
        FVT_CHECK(fv_solver_results_alloc(solver, &mine, &err) == FV_OK);
        FVT_CHECK(fv_solver_solve(solver, NULL, &lf, &mine, &err) == FV_OK);
        int rc = fvc_request_loads(victim, ci.handle, 1, 2 + k, NULL, 0, &flow, &call, &res, &info, &err);
        if (rc != FV_OK)
            printf("victim request %d failed: %s\n", k, err.msg);
        ok += rc == FV_OK && !info.from_cache && res.CL == mine.CL;
        fv_results_free(&mine);
    }
    FVT_CHECK(ok == 5);

    fv_results_free(&res);
    fvc_case_info_free(&ci);
    fvc_disconnect(victim);
    FVT_CHECK(fvd_stop_server(&srv) == 0);
    fv_solver_destroy(solver);
    fv_mesh_free(&m);
    fv_case_free(&c);
    free(json);
    return fvt_finish("test_server_spoof");
}
