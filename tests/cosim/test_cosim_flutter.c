/* flexvlm-beam --flutter and flexvlm-ccx --flutter with a real server over
 * real DDS against the in-process `flexvlm flutter` of the same case: the
 * results JSON equal number for number (parsed, compared with ==; only the
 * wall-clock "seconds" may differ), because the two runs differ only in
 * which function produced loads and Q(k). And the numbers are right:
 * Goland wing, strip theory, 137.2 m/s (Goland & Luke 1948) within 5 %;
 * doublet lattice at rho 1.02 kg/m^3 in the 3-D band 163-166 m/s of the
 * literature within 2 % (as tests/dlm/test_dlm_goland). Also: deformed +
 * compare, matched, CalculiX shells, and --flutter on a case without a
 * flutter object (exit 2 before connecting). */
#include "driver.h"
#include "fvtest.h"
#include "../flutter/goland_case.h"
#include "flexvlm/clock.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

static char dir[] = "/tmp/fvcflXXXXXX";

/* Runs a program to its end (stdout drained); its exit status. */
static int run(const char *const *argv, double *seconds)
{
    double t0 = fv_monotonic_seconds();
    fvp_child c;
    if (!fvp_spawn(&c, (char *const *)argv, 1))
        return -1;
    char line[1024];
    while (fvp_read_line(&c, line, sizeof line, 120.0))
        ;
    int rc = fvp_wait(&c, 120.0);
    if (seconds)
        *seconds = fv_monotonic_seconds() - t0;
    return rc;
}

/* Every value equal (numbers with ==), keys in the same order; "seconds"
 * skipped. The first difference is printed with its path. */
static int same_json(const cJSON *a, const cJSON *b, const char *path)
{
    char sub[512];
    if (!a || !b || a->type != b->type) {
        printf("  %s: types differ\n", path);
        return 0;
    }
    if (cJSON_IsNumber(a)) {
        if (a->valuedouble != b->valuedouble) {
            printf("  %s: %.17g != %.17g\n", path, a->valuedouble, b->valuedouble);
            return 0;
        }
        return 1;
    }
    if (cJSON_IsString(a)) {
        if (strcmp(a->valuestring, b->valuestring)) {
            printf("  %s: \"%s\" != \"%s\"\n", path, a->valuestring, b->valuestring);
            return 0;
        }
        return 1;
    }
    if (cJSON_IsArray(a) || cJSON_IsObject(a)) {
        const cJSON *x = a->child, *y = b->child;
        for (int i = 0; x && y; x = x->next, y = y->next, i++) {
            if (cJSON_IsObject(a)) {
                if (strcmp(x->string, y->string)) {
                    printf("  %s: key %s != %s\n", path, x->string, y->string);
                    return 0;
                }
                if (!strcmp(x->string, "seconds"))
                    continue;
                snprintf(sub, sizeof sub, "%s.%s", path, x->string);
            } else {
                snprintf(sub, sizeof sub, "%s[%d]", path, i);
            }
            if (!same_json(x, y, sub))
                return 0;
        }
        if (x || y) {
            printf("  %s: lengths differ\n", path);
            return 0;
        }
    }
    return 1;
}

static double num(const cJSON *o, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);
    return cJSON_IsNumber(v) ? v->valuedouble : -1.0;
}

static int exists(const char *d, const char *name)
{
    char p[1600];
    struct stat st;
    snprintf(p, sizeof p, "%s/%s", d, name);
    return stat(p, &st) == 0 && st.st_size > 0;
}

/* `flexvlm flutter CASE --out DIR/in_TAG` and CLIENT CASE --flutter --out
 * DIR/cl_TAG; both JSON files loaded; 1 when they are equal. */
static int both(const char *tag, const char *case_path, const char *client, const char *name, cJSON **in_json)
{
    char in[1200], cl[1200], jin[1400], jcl[1400];
    snprintf(in, sizeof in, "%s/in_%s", dir, tag);
    snprintf(cl, sizeof cl, "%s/cl_%s", dir, tag);
    const char *a_in[] = {FLEXVLM_CLI_EXE, "flutter", case_path, "--out", in, "--quiet", NULL};
    const char *a_cl[] = {client, case_path, "--flutter", "--out", cl, "--work-dir", dir, "--quiet", NULL};
    if (strcmp(client, FLEXVLM_CCX_EXE))
        a_cl[5] = NULL; /* --work-dir is flexvlm-ccx's */
    double t_in = 0, t_cl = 0;
    int rc_in = run(a_in, &t_in), rc_cl = run(a_cl, &t_cl);
    FVT_CHECK(rc_in == 0 && rc_cl == 0);
    snprintf(jin, sizeof jin, "%s/%s_flutter.json", in, name);
    snprintf(jcl, sizeof jcl, "%s/%s_flutter.json", cl, name);
    cJSON *a = fvt_load_json(jin), *b = fvt_load_json(jcl);
    FVT_CHECK(a && b);
    int eq = a && b && same_json(a, b, tag);
    printf("%-8s in process %.1f s, through the server %.1f s: flutter %.6f / %.6f m/s, %.6f / %.6f rad/s: JSON %s\n",
           tag, t_in, t_cl, num(a, "flutter_speed"), num(b, "flutter_speed"), num(a, "flutter_frequency"),
           num(b, "flutter_frequency"), eq ? "bit for bit equal" : "DIFFERENT");
    FVT_CHECK(eq);
    /* the client leaves the files `flexvlm flutter --out` leaves */
    char f[300];
    const char *files[] = {"_vg.csv", "_vf.csv", "_vg.svg", "_mode1.pvd", NULL};
    for (int i = 0; files[i]; i++) {
        snprintf(f, sizeof f, "%s%s", name, files[i]);
        FVT_CHECK(exists(cl, f) && exists(in, f));
    }
    snprintf(f, sizeof f, "%s_coupled.json", name);
    FVT_CHECK(exists(cl, f));
    cJSON_Delete(b);
    *in_json = a;
    return eq;
}

static void goland(const char *tag, const char *flutter_json, cJSON **j)
{
    char p[1200];
    snprintf(p, sizeof p, "%s/%s.json", dir, tag);
    FVT_CHECK(fvt_goland_case(flutter_json, NULL, p) == 0);
    both(tag, p, FLEXVLM_BEAM_EXE, "goland", j);
}

int main(void)
{
    fvp_test_env(150);
    FVT_CHECK(mkdtemp(dir) != NULL);
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "cosim-flutter", NULL));

    /* strip theory, about the equilibrium, with the undeformed analysis */
    cJSON *j = NULL;
    goland("strip", "{\"modes\":6,\"speeds\":{\"min\":50,\"max\":250,\"step\":10},\"deformed\":true,\"compare\":true}",
           &j);
    if (j) {
        FVT_NEAR(num(j, "flutter_speed"), 137.2, 0.05 * 137.2);
        FVT_CHECK(cJSON_IsObject(cJSON_GetObjectItemCaseSensitive(j, "undeformed")));
        FVT_CHECK(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(j, "deformed")));
    }
    cJSON_Delete(j);
    /* the doublet lattice (Q(k) factorised on the server) */
    j = NULL;
    goland("dlm", "{\"modes\":8,\"aero\":\"dlm\",\"density\":1.02,\"deformed\":true,"
                  "\"speeds\":{\"min\":100,\"max\":220,\"step\":5}}", &j);
    if (j) {
        double v = num(j, "flutter_speed");
        FVT_CHECK(v > 0.98 * 163.0 && v < 1.02 * 166.0);
        FVT_CHECK(!strcmp(cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(j, "aero")), "dlm"));
    }
    cJSON_Delete(j);
    /* matched: an equilibrium per speed through the server's loads */
    j = NULL;
    goland("matched", "{\"modes\":4,\"speeds\":{\"min\":120,\"max\":150,\"step\":10},\"matched\":true}", &j);
    if (j)
        FVT_NEAR(num(j, "flutter_speed"), 137.2, 0.05 * 137.2);
    cJSON_Delete(j);
    /* matched with the doublet lattice: Q(k) at anchor speeds on a subset of
     * the k list, so GafRequests of a few k (docs/PERFORMANCE.md) */
    j = NULL;
    goland("matched_dlm", "{\"modes\":4,\"aero\":\"dlm\",\"density\":1.02,\"matched\":true,"
                          "\"speeds\":{\"min\":150,\"max\":180,\"step\":10}}", &j);
    if (j)
        FVT_NEAR(num(j, "flutter_speed"), 166.5, 0.02 * 166.5);
    cJSON_Delete(j);

    /* CalculiX shells: modes by the *FREQUENCY perturbation step about the
     * converged state, locally; Q(k) from the server */
    char p[1200];
    snprintf(p, sizeof p, "%s/ccx.json", dir);
    FVT_CHECK(fvt_flutter_case("tests/ccx/ae249_ccx_4x10.json",
                               "{\"modes\":4,\"deformed\":true,\"speeds\":{\"min\":10,\"max\":80,\"step\":5}}", NULL,
                               p) == 0);
    j = NULL;
    both("ccx", p, FLEXVLM_CCX_EXE, "ae249_ccx_4x10", &j);
    FVT_CHECK(j && num(j, "flutter_speed") > 10.0);
    cJSON_Delete(j);

    /* --flutter needs the case's flutter object: exit 2, said before connecting */
    fvt_goland_case(NULL, NULL, p);
    const char *a_bad[] = {FLEXVLM_BEAM_EXE, p, "--flutter", "--quiet", "--connect-timeout", "1", NULL};
    FVT_CHECK(run(a_bad, NULL) == 2);

    FVT_CHECK(fvd_stop_server(&srv) == 0);
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    FVT_CHECK(system(cmd) == 0);
    return fvt_finish("test_cosim_flutter");
}
