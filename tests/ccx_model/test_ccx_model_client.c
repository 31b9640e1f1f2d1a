/* The user's own CalculiX model through the service, with real processes
 * on the loopback DDS configuration: examples/ccx_model's case (the 8 x 20
 * plate under the 4 x 10 lattice) copied with its .inp into a scratch
 * folder and given a flutter object, so the model's relative name is
 * resolved against the case file's folder by each program; then
 * `flexvlm-ccx CASE --flutter` through a flexvlm-server and the in-process
 * `flexvlm flutter CASE`: the same equilibrium and the same flutter result,
 * bit for bit (same loop, aerodynamics, ccx runs and mode mapping). */
#include "driver.h"
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static double num(const cJSON *j, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(j, key);
    return cJSON_IsNumber(v) ? v->valuedouble : -1e300;
}

static int run(const char *const *argv, double timeout)
{
    fvp_child c;
    if (!fvp_spawn(&c, (char *const *)argv, 0))
        return -2;
    return fvp_wait(&c, timeout);
}

static int copy_file(const char *from, const char *to)
{
    char *t = fvt_read_file(from);
    FILE *f = t ? fopen(to, "w") : NULL;
    int ok = f && fputs(t, f) >= 0;
    if (f && fclose(f) != 0)
        ok = 0;
    free(t);
    return ok;
}

int main(void)
{
    fvp_test_env(176);
    char src[1024], inp[1024], dir[256], case_path[512], model[512], in_out[600], cl_out[600], jin[700], jcl[700];
    fvt_source_path("examples/ccx_model/ae249_ccx_model.json", src, sizeof src);
    fvt_source_path("examples/ccx_model/ae249_plate_8x20.inp", inp, sizeof inp);
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/fvccx-model-client-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    FVT_CHECK(mkdtemp(dir) != NULL);
    snprintf(case_path, sizeof case_path, "%s/ae249_ccx_model.json", dir);
    snprintf(model, sizeof model, "%s/ae249_plate_8x20.inp", dir);
    snprintf(in_out, sizeof in_out, "%s/in", dir);
    snprintf(cl_out, sizeof cl_out, "%s/cl", dir);

    /* the example with a flutter object: 4 modes, 10..60 m/s */
    cJSON *c = fvt_load_json(src);
    FVT_CHECK(c != NULL);
    if (!c)
        return fvt_finish("test_ccx_model_client");
    cJSON *fl = cJSON_Parse("{\"modes\": 4, \"speeds\": {\"min\": 10, \"max\": 60, \"step\": 10}}");
    cJSON_AddItemToObject(c, "flutter", fl);
    char *text = cJSON_Print(c);
    cJSON_Delete(c);
    FILE *f = fopen(case_path, "w");
    FVT_CHECK(f && text && fputs(text, f) >= 0 && fclose(f) == 0);
    free(text);
    FVT_CHECK(copy_file(inp, model));

    /* from another folder: the .inp is found next to the case file */
    FVT_CHECK(chdir("/") == 0);
    const char *a_in[] = {FLEXVLM_CLI_EXE, "flutter", case_path, "--out", in_out, "--quiet", NULL};
    int st_in = run(a_in, 280);
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "test-ccx-model", NULL));
    const char *a_cl[] = {FVCCX_CLIENT_EXE, case_path, "--flutter", "--out", cl_out, "--work-dir", dir,
                          "--connect-timeout", "30", "--quiet", NULL};
    int st_cl = run(a_cl, 280);
    FVT_CHECK(fvd_stop_server(&srv) == 0);
    printf("flexvlm flutter exit %d, flexvlm-ccx --flutter exit %d\n", st_in, st_cl);
    FVT_CHECK(st_in == 0 && st_cl == 0);

    snprintf(jin, sizeof jin, "%s/ae249_ccx_model_flutter.json", in_out);
    snprintf(jcl, sizeof jcl, "%s/ae249_ccx_model_flutter.json", cl_out);
    cJSON *a = fvt_load_json(jin), *b = fvt_load_json(jcl);
    FVT_CHECK(a && b);
    if (a && b) {
        printf("flutter in process %.9f m/s %.9f rad/s; through the server %.9f m/s %.9f rad/s\n",
               num(a, "flutter_speed"), num(a, "flutter_frequency"), num(b, "flutter_speed"),
               num(b, "flutter_frequency"));
        FVT_CHECK(num(a, "flutter_speed") == num(b, "flutter_speed"));
        FVT_CHECK(num(a, "flutter_frequency") == num(b, "flutter_frequency"));
        /* the 8 x 20 plate's flutter (docs/CALCULIX_CLIENT.md): 49.1 m/s */
        FVT_NEAR(num(a, "flutter_speed"), 49.1, 0.5);
    }
    cJSON_Delete(a);
    cJSON_Delete(b);
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    FVT_CHECK(system(cmd) == 0);
    return fvt_finish("test_ccx_model_client");
}
