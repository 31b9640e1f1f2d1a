/* What a move to another server keeps (issue 23, item 11): with the default
 * solver.resolve "auto" a client that fails over to another server of the
 * pool does not get the uninterrupted run's bits, since the new server
 * factorises where the old one would have solved by GMRES on older factors
 * (docs/PERFORMANCE.md, "Bitwise reproducibility"). This measures how far it
 * lands and asserts the bound docs/SERVER.md states.
 *
 * examples/ae249_flexible.json ("auto"): the in-process `flexvlm coupled`
 * run is the reference. flexvlm-beam starts on server mv-A (alone), a
 * second server mv-B joins, the client is held (SIGSTOP) at its 3rd
 * iteration of increment 1 while mv-A is SIGKILLed, and moves to mv-B. Its
 * JSON must converge in the same number of iterations, say it moved, and
 * its CL, tip displacement and every node must agree with the reference to
 * FVS_MOVED_REL (relative to each quantity's largest magnitude). The
 * differences are printed. */
#include "driver.h"
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The guarantee of docs/SERVER.md ("A pool of servers", Failover). */
#define FVS_MOVED_REL 1e-12

static double num(const cJSON *o, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);
    return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

/* Largest |a - b| and largest |a| over two arrays (nested arrays flattened);
 * -1 if their shapes differ. */
static int array_diff(const cJSON *a, const cJSON *b, double *dmax, double *amax)
{
    if (!cJSON_IsArray(a) || !cJSON_IsArray(b) || cJSON_GetArraySize(a) != cJSON_GetArraySize(b))
        return -1;
    for (const cJSON *x = a->child, *y = b->child; x && y; x = x->next, y = y->next) {
        if (cJSON_IsArray(x)) {
            if (array_diff(x, y, dmax, amax))
                return -1;
        } else {
            double d = fabs(x->valuedouble - y->valuedouble);
            *dmax = d > *dmax ? d : *dmax;
            *amax = fabs(x->valuedouble) > *amax ? fabs(x->valuedouble) : *amax;
        }
    }
    return 0;
}

/* Relative difference of one key (number or array); 1 on a shape mismatch. */
static double rel_diff(const cJSON *a, const cJSON *b, const char *key, int *bitwise)
{
    const cJSON *x = cJSON_GetObjectItemCaseSensitive(a, key), *y = cJSON_GetObjectItemCaseSensitive(b, key);
    double d = 0, m = 0;
    if (cJSON_IsNumber(x) && cJSON_IsNumber(y)) {
        d = fabs(x->valuedouble - y->valuedouble);
        m = fabs(x->valuedouble);
    } else if (array_diff(x, y, &d, &m)) {
        return 1.0;
    }
    *bitwise &= d == 0;
    double r = m > 0 ? d / m : d;
    printf("  %-17s largest difference %.3e, relative %.3e\n", key, d, r);
    return r;
}

int main(int argc, char **argv)
{
    (void)argc;
    fvp_single_blas_thread(argv);  /* the reference factorises like the servers' workers */
    fvp_test_env(175);
    char example[1024], dir[] = "/tmp/fvmovedXXXXXX", ref_json[1200], moved_json[1200], line[1024];
    fvp_example("ae249_flexible.json", example, sizeof example);
    FVT_CHECK(mkdtemp(dir) != NULL);
    snprintf(ref_json, sizeof ref_json, "%s/ref.json", dir);
    snprintf(moved_json, sizeof moved_json, "%s/moved.json", dir);

    fvp_child cli, beam, a, b;
    const char *a_cli[] = { FLEXVLM_CLI_EXE, "coupled", example, "--json", ref_json, "--quiet", NULL };
    FVT_CHECK(fvp_spawn(&cli, (char *const *)a_cli, 0));
    FVT_CHECK(fvp_wait(&cli, 120.0) == 0);

    FVT_CHECK(fvd_start_server(&a, "mv-A", NULL));
    const char *a_beam[] = { FLEXVLM_BEAM_EXE, example, "--json", moved_json, "--connect-timeout", "30", NULL };
    FVT_CHECK(fvp_spawn(&beam, (char *const *)a_beam, 1));
    int connected = 0, seen = 0;
    while (!connected && fvp_read_line(&beam, line, sizeof line, 60.0))
        connected = !strncmp(line, "connected to server mv-A", 24);
    FVT_CHECK(connected);
    FVT_CHECK(fvd_start_server(&b, "mv-B", NULL));
    while (seen < 3 && fvp_read_line(&beam, line, sizeof line, 60.0))
        seen += !strncmp(line, "inc 1/", 6);
    FVT_CHECK(seen == 3);
    fvp_signal(&beam, SIGSTOP);
    fvp_signal(&a, SIGKILL);
    FVT_CHECK(fvp_wait(&a, 10.0) == 128 + SIGKILL);
    fvp_signal(&beam, SIGCONT);
    int moved = 0;
    while (fvp_read_line(&beam, line, sizeof line, 120.0))
        moved |= strstr(line, "moved 1 time(s), last from mv-A to mv-B") != NULL;
    FVT_CHECK(fvp_wait(&beam, 60.0) == 0);
    FVT_CHECK(fvd_stop_server(&b) == 0);
    printf("killed mv-A at inc 1 it 3 under flexvlm-beam (resolve auto): moved to mv-B %s\n", moved ? "yes" : "NO");
    FVT_CHECK(moved);

    cJSON *r = fvt_read_json(ref_json), *m = fvt_read_json(moved_json);
    FVT_CHECK(r && m);
    if (r && m) {
        printf("iterations: in process %g, moved %g\n", num(r, "iterations"), num(m, "iterations"));
        FVT_CHECK(num(r, "iterations") == num(m, "iterations"));
        FVT_CHECK(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(m, "converged")));
        int bitwise = 1;
        double worst = 0;
        const char *keys[] = { "CL", "tip_displacement", "nodes" };
        for (int k = 0; k < 3; k++) {
            double d = rel_diff(r, m, keys[k], &bitwise);
            worst = d > worst ? d : worst;
        }
        printf("CL in process %.17g, moved %.17g; worst relative difference %.3e (bound %.0e)%s\n", num(r, "CL"),
               num(m, "CL"), worst, FVS_MOVED_REL, bitwise ? ", bit for bit" : "");
        FVT_CHECK(worst <= FVS_MOVED_REL);
    }
    cJSON_Delete(r);
    cJSON_Delete(m);
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    FVT_CHECK(system(cmd) == 0);
    return fvt_finish("test_server_moved");
}
