/* The Krylov re-solve through the service (issue 11): the real structural
 * client flexvlm-beam runs examples/ae249_flexible.json against a real
 * flexvlm-server, and the in-process `flexvlm coupled` runs the same case,
 * once with solver.resolve "auto" and once with "refactor".
 *
 * - Every reply says how the server solved (LoadsReply.solve_path,
 *   krylov_iterations): with "auto" the late iterations of every increment
 *   are GMRES solves on the older factors (the converged iteration of each
 *   increment took the Krylov path), with "refactor" none is.
 * - The design promises that the same sequence of solves gives the same
 *   bits in every process (docs/PERFORMANCE.md, "Bitwise reproducibility"):
 *   both runs' JSON results agree bit for bit (CL, tip displacement, every
 *   node, the per-iteration path and GMRES steps, the timing counters).
 * - The client's per-iteration line and the monitor's line name the path,
 *   and the server's counters (ServerPeers) count exactly the
 *   factorisations, Krylov solves and GMRES steps the runs report. */
#include "driver.h"
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double num(const cJSON *o, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);
    return cJSON_IsNumber(v) ? v->valuedouble : -1e300;
}

static const char *str(const cJSON *o, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);
    return cJSON_IsString(v) ? v->valuestring : "";
}

/* Bitwise equality of two numbers (JSON doubles round-trip exactly). */
static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* Every number of two arrays (nested arrays flattened) bit for bit. */
static int same_array(const cJSON *a, const cJSON *b)
{
    if (cJSON_GetArraySize(a) != cJSON_GetArraySize(b) || cJSON_GetArraySize(a) == 0)
        return 0;
    for (const cJSON *x = a->child, *y = b->child; x && y; x = x->next, y = y->next) {
        if (cJSON_IsArray(x) ? !same_array(x, y) : !same_bits(x->valuedouble, y->valuedouble))
            return 0;
    }
    return 1;
}

static int write_case(const char *src, const char *mode, const char *out)
{
    cJSON *c = fvt_read_json(src);
    if (!c)
        return 0;
    cJSON *solver = cJSON_GetObjectItemCaseSensitive(c, "solver");
    if (!solver)
        solver = cJSON_AddObjectToObject(c, "solver");
    cJSON_DeleteItemFromObjectCaseSensitive(solver, "resolve");
    cJSON_AddStringToObject(solver, "resolve", mode);
    char *text = cJSON_Print(c);
    FILE *f = fopen(out, "w");
    int ok = text && f && fputs(text, f) >= 0;
    if (f)
        ok &= fclose(f) == 0;
    free(text);
    cJSON_Delete(c);
    return ok;
}

typedef struct {
    long factorisations, krylov_solves, krylov_steps;
} counts;

/* Runs one mode both ways and compares; adds the remote run's counters. */
static void run_mode(const char *dir, const char *example, const char *mode, counts *sum)
{
    char case_path[1200], local_json[1200], remote_json[1200];
    snprintf(case_path, sizeof case_path, "%s/%s.json", dir, mode);
    snprintf(local_json, sizeof local_json, "%s/local_%s.json", dir, mode);
    snprintf(remote_json, sizeof remote_json, "%s/remote_%s.json", dir, mode);
    FVT_CHECK(write_case(example, mode, case_path));
    int with_krylov = strcmp(mode, "auto") == 0;

    fvp_child cli, mon, beam;
    const char *a_cli[] = {FLEXVLM_CLI_EXE, "coupled", case_path, "--json", local_json, "--quiet", NULL};
    FVT_CHECK(fvp_spawn(&cli, (char *const *)a_cli, 0));
    FVT_CHECK(fvp_wait(&cli, 60.0) == 0);

    const char *a_mon[] = {FLEXVLM_MONITOR_EXE, "--runs", "1", "--duration", "60", NULL};
    FVT_CHECK(fvp_spawn(&mon, (char *const *)a_mon, 1));
    const char *a_beam[] = {FLEXVLM_BEAM_EXE, case_path, "--json", remote_json, "--name", mode, NULL};
    FVT_CHECK(fvp_spawn(&beam, (char *const *)a_beam, 1));
    char line[1024];
    int client_krylov_lines = 0, monitor_krylov_lines = 0;
    while (fvp_read_line(&beam, line, sizeof line, 60.0))
        client_krylov_lines += strncmp(line, "inc ", 4) == 0 && strstr(line, "  krylov ") &&
                               !strstr(line, "refactorised");
    FVT_CHECK(fvp_wait(&beam, 60.0) == 0);
    while (fvp_read_line(&mon, line, sizeof line, 30.0))
        monitor_krylov_lines += line[0] == '[' && strstr(line, "  krylov ") && !strstr(line, "refactorised");
    FVT_CHECK(fvp_wait(&mon, 30.0) == 0);

    cJSON *a = fvt_read_json(local_json), *b = fvt_read_json(remote_json);
    FVT_CHECK(a && b);
    if (!a || !b) {
        cJSON_Delete(a);
        cJSON_Delete(b);
        return;
    }
    const cJSON *ha = cJSON_GetObjectItemCaseSensitive(a, "history");
    const cJSON *hb = cJSON_GetObjectItemCaseSensitive(b, "history");
    int n = cJSON_GetArraySize(ha), same_path = n == cJSON_GetArraySize(hb), krylov = 0, refact = 0;
    int converged_on_krylov = 0, increments = 0;
    for (const cJSON *x = ha ? ha->child : NULL, *y = hb ? hb->child : NULL; x && y; x = x->next, y = y->next) {
        same_path &= strcmp(str(x, "path"), str(y, "path")) == 0 &&
                     num(x, "krylov_iterations") == num(y, "krylov_iterations");
        int k = strcmp(str(y, "path"), "krylov") == 0;
        krylov += k;
        refact += cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(y, "refactorised"));
        /* The last entry of an increment is its converged iteration. */
        int last = !y->next || num(y->next, "increment") != num(y, "increment");
        if (num(y, "increment") > 0 && last) {
            increments++;
            converged_on_krylov += k;
        }
    }
    const cJSON *ta = cJSON_GetObjectItemCaseSensitive(a, "timing");
    const cJSON *tb = cJSON_GetObjectItemCaseSensitive(b, "timing");
    printf("%-8s: %d iterations, %d krylov / %d refactorised per the replies, converged on krylov in %d of %d "
           "increments; client lines %d, monitor lines %d with krylov; timing %g factorisations, %g krylov "
           "solves, %g GMRES steps\n",
           mode, n, krylov, refact, converged_on_krylov, increments, client_krylov_lines, monitor_krylov_lines,
           num(tb, "factorisations"), num(tb, "krylov_solves"), num(tb, "krylov_iterations"));
    FVT_CHECK(same_path);
    FVT_CHECK(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(b, "converged")));
    FVT_CHECK(num(a, "iterations") == num(b, "iterations") && num(a, "iterations") > 10);
    FVT_CHECK(same_bits(num(a, "CL"), num(b, "CL")));
    FVT_CHECK(same_array(cJSON_GetObjectItemCaseSensitive(a, "tip_displacement"),
                         cJSON_GetObjectItemCaseSensitive(b, "tip_displacement")));
    FVT_CHECK(same_array(cJSON_GetObjectItemCaseSensitive(a, "nodes"), cJSON_GetObjectItemCaseSensitive(b, "nodes")));
    FVT_CHECK(num(ta, "factorisations") == num(tb, "factorisations"));
    FVT_CHECK(num(ta, "krylov_solves") == num(tb, "krylov_solves"));
    FVT_CHECK(num(ta, "krylov_iterations") == num(tb, "krylov_iterations"));
    if (with_krylov) {
        FVT_CHECK(increments == 4 && converged_on_krylov == increments);
        FVT_CHECK(krylov >= 8 && num(tb, "krylov_solves") >= krylov);
        FVT_CHECK(client_krylov_lines == krylov && monitor_krylov_lines == krylov);
    } else {
        FVT_CHECK(krylov == 0 && num(tb, "krylov_solves") == 0 && num(tb, "krylov_iterations") == 0);
        FVT_CHECK(client_krylov_lines == 0 && monitor_krylov_lines == 0);
    }
    sum->factorisations += (long)num(tb, "factorisations");
    sum->krylov_solves += (long)num(tb, "krylov_solves");
    sum->krylov_steps += (long)num(tb, "krylov_iterations");
    cJSON_Delete(a);
    cJSON_Delete(b);
}

int main(int argc, char **argv)
{
    (void)argc;
    fvp_single_blas_thread(argv);   /* client, server and `flexvlm coupled` round alike */
    fvp_test_env(170);
    char example[1024], dir[] = "/tmp/fvkrylovXXXXXX";
    fvp_example("ae249_flexible.json", example, sizeof example);
    FVT_CHECK(mkdtemp(dir) != NULL);

    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "krylov", NULL));
    counts sum = {0, 0, 0};
    run_mode(dir, example, "auto", &sum);
    run_mode(dir, example, "refactor", &sum);

    /* The server counted what the replies said. */
    fvc_client *w = fvd_connect("watcher", 20.0);
    FVT_CHECK(w != NULL);
    fvc_server_info st;
    memset(&st, 0, sizeof st);
    fv_error err;
    for (int k = 0; w && k < 50; k++) {
        if (fvc_server_status(w, &st, 1, 5.0, &err) == FV_OK && (long)st.factorisations == sum.factorisations &&
            (long)st.krylov_solves == sum.krylov_solves)
            break;
    }
    printf("server counters: %llu factorisations, %llu krylov solves in %llu GMRES steps, %llu flow-only, "
           "%llu same geometry (runs: %ld, %ld, %ld)\n",
           (unsigned long long)st.factorisations, (unsigned long long)st.krylov_solves,
           (unsigned long long)st.krylov_steps, (unsigned long long)st.flow_only,
           (unsigned long long)st.same_geometry, sum.factorisations, sum.krylov_solves, sum.krylov_steps);
    FVT_CHECK((long)st.factorisations == sum.factorisations && (long)st.krylov_solves == sum.krylov_solves &&
              (long)st.krylov_steps == sum.krylov_steps);
    FVT_CHECK(st.flow_only > 0);       /* each new increment starts on the last shape at a higher q */
    fvc_disconnect(w);
    FVT_CHECK(fvd_stop_server(&srv) == 0);
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    FVT_CHECK(system(cmd) == 0);
    return fvt_finish("test_server_krylov");
}
