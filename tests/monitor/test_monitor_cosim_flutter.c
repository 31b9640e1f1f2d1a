/* The real structural client publishes its flutter sweeps: a server, the
 * monitor and `flexvlm-beam --flutter` on the Goland wing (deformed, with the
 * undeformed comparison: two sweeps of 21 speeds, 6 modes). The monitor
 * prints one line per speed of each sweep with the least-damped mode and
 * its g and f as the client's JSON has them (to the printed digits), the
 * flutter point of each at its end, and its CSV holds the JSON's speeds,
 * dampings and frequencies (to the digits cJSON writes). Then the same for
 * `flexvlm-ccx --flutter` on the 4 x 10 CalculiX shell wing (one deformed
 * sweep of 15 speeds, 4 modes). */
#include "driver.h"
#include "fvtest.h"
#include "../flutter/goland_case.h"
#include "sweep_expect.h"

#include <cjson/cJSON.h>
#include <dirent.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Speeds, branches and result of one analysis of the client's JSON. */
static int from_json(const cJSON *a, fvm_sweep *s)
{
    const cJSON *br = cJSON_GetObjectItemCaseSensitive(a, "branches");
    s->n_modes = cJSON_GetArraySize(br);
    if (s->n_modes < 1 || s->n_modes > FVM_MAX_MODES)
        return 0;
    for (int b = 0; b < s->n_modes; b++) {
        const cJSON *e = cJSON_GetArrayItem(br, b);
        const cJSON *v = cJSON_GetObjectItemCaseSensitive(e, "speed"), *g = cJSON_GetObjectItemCaseSensitive(e, "damping"),
                    *w = cJSON_GetObjectItemCaseSensitive(e, "frequency");
        s->n_speeds = cJSON_GetArraySize(v);
        if (s->n_speeds < 1 || s->n_speeds > FVM_MAX_SPEEDS)
            return 0;
        for (int i = 0; i < s->n_speeds; i++) {
            s->speed[i] = cJSON_GetArrayItem(v, i)->valuedouble;
            s->g[b][i] = cJSON_GetArrayItem(g, i)->valuedouble;
            s->w[b][i] = cJSON_GetArrayItem(w, i)->valuedouble;
        }
    }
    const cJSON *vf = cJSON_GetObjectItemCaseSensitive(a, "flutter_speed");
    s->has_flutter = cJSON_IsNumber(vf);
    s->vf = s->has_flutter ? vf->valuedouble : 0;
    s->wf = s->has_flutter ? cJSON_GetObjectItemCaseSensitive(a, "flutter_frequency")->valuedouble : 0;
    s->flutter_mode = s->has_flutter ? (int)cJSON_GetObjectItemCaseSensitive(a, "flutter_mode")->valuedouble : 0;
    const cJSON *vd = cJSON_GetObjectItemCaseSensitive(a, "divergence_speed");
    s->has_div = cJSON_IsNumber(vd);
    s->vdiv = s->has_div ? vd->valuedouble : 0;
    return 1;
}

/* DIR/flutter_<name>_<8 hex>_<run>.csv */
static void csv_path(const char *dir, const char *name, const char *run, char *path, size_t n)
{
    char prefix[128], suffix[64];
    snprintf(prefix, sizeof prefix, "flutter_%s_", name);
    snprintf(suffix, sizeof suffix, "_%s.csv", run);
    path[0] = '\0';
    DIR *d = opendir(dir);
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name), m = strlen(suffix);
        if (!strncmp(e->d_name, prefix, strlen(prefix)) && len == strlen(prefix) + 8 + m &&
            !strcmp(e->d_name + len - m, suffix))
            snprintf(path, n, "%s/%s", dir, e->d_name);
    }
    if (d)
        closedir(d);
}

int main(void)
{
    fvp_test_env(161);
    char dir[] = "/tmp/fvmoncfXXXXXX";
    FVT_CHECK(mkdtemp(dir) != NULL);
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "monitor-cosim-flutter", NULL));
    char case_path[300], out[300], plots[300], json[400];
    snprintf(case_path, sizeof case_path, "%s/goland.json", dir);
    snprintf(out, sizeof out, "%s/out", dir);
    snprintf(plots, sizeof plots, "%s/plots", dir);
    snprintf(json, sizeof json, "%s/goland_flutter.json", out);
    FVT_CHECK(fvt_goland_case("{\"modes\":6,\"speeds\":{\"min\":50,\"max\":250,\"step\":10},\"deformed\":true,"
                              "\"compare\":true}",
                              NULL, case_path) == 0);

    const char *margv[] = {FLEXVLM_MONITOR_EXE, "--sweeps", "2", "--duration", "100", "--plots", plots, NULL};
    fvp_child mon;
    FVT_CHECK(fvp_spawn(&mon, (char *const *)margv, 1));
    sleep(1);
    const char *bargv[] = {FLEXVLM_BEAM_EXE, case_path, "--flutter", "--out", out, "--name", "goland-beam", "--quiet",
                           NULL};
    fvp_child beam;
    FVT_CHECK(fvp_spawn(&beam, (char *const *)bargv, 1));
    char line[2048];
    while (fvp_read_line(&beam, line, sizeof line, 100.0))
        ;
    FVT_CHECK(fvp_wait(&beam, 100.0) == 0);

    cJSON *j = fvt_load_json(json);
    FVT_CHECK(j != NULL);
    fvm_sweep def = {0}, und = {0};
    FVT_CHECK(j && from_json(j, &def) && from_json(cJSON_GetObjectItemCaseSensitive(j, "undeformed"), &und));
    cJSON_Delete(j);
    printf("client JSON: deformed %d speeds x %d modes, flutter %.4f m/s; undeformed %d speeds, flutter %.4f m/s\n",
           def.n_speeds, def.n_modes, def.vf, und.n_speeds, und.vf);

    int summary = 0;
    while (fvp_read_line(&mon, line, sizeof line, 30.0)) {
        fvm_sweep *s = strstr(line, "[goland/goland-beam] deformed ") || strstr(line, "[goland/goland-beam] deformed:")
                       ? &def
                   : strstr(line, "[goland/goland-beam] undeformed") ? &und
                                                                       : NULL;
        if (s)
            fvm_check_line(s, line);
        summary += strstr(line, "2 flutter sweeps seen, 2 finished, 0 bad") != NULL;
    }
    FVT_CHECK(fvp_wait(&mon, 20.0) == 0);
    printf("monitor: deformed %d lines + %d final, undeformed %d lines + %d final\n", def.lines, def.result_lines,
           und.lines, und.result_lines);
    FVT_CHECK(def.lines == def.n_speeds && und.lines == und.n_speeds && def.result_lines == 1 &&
              und.result_lines == 1 && summary == 1);
    /* cJSON writes 15 digits when they read back within DBL_EPSILON
     * relative (its compare_double): the JSON holds the client's numbers to
     * 1 ulp, not bit for bit (the wire itself is: test_monitor_flutter). */
    double max_rel = 0;
    char path[1400];
    csv_path(plots, "goland-beam", "deformed", path, sizeof path);
    fvm_check_csv(path, &def, 2 * DBL_EPSILON, &max_rel);
    csv_path(plots, "goland-beam", "undeformed", path, sizeof path);
    fvm_check_csv(path, &und, 2 * DBL_EPSILON, &max_rel);

    /* flexvlm-ccx --flutter: the CalculiX shells' deformed sweep (modes
     * by ccx about the converged state) seen by a monitor the same way */
    char ccx_case[400], ccx_out[400], ccx_plots[400], ccx_json[500];
    snprintf(ccx_case, sizeof ccx_case, "%s/ccx.json", dir);
    snprintf(ccx_out, sizeof ccx_out, "%s/ccx_out", dir);
    snprintf(ccx_plots, sizeof ccx_plots, "%s/ccx_plots", dir);
    snprintf(ccx_json, sizeof ccx_json, "%s/ae249_ccx_4x10_flutter.json", ccx_out);
    FVT_CHECK(fvt_flutter_case("tests/ccx/ae249_ccx_4x10.json",
                               "{\"modes\":4,\"deformed\":true,\"speeds\":{\"min\":10,\"max\":80,\"step\":5}}", NULL,
                               ccx_case) == 0);
    const char *m2argv[] = {FLEXVLM_MONITOR_EXE, "--sweeps", "1", "--duration", "150", "--plots", ccx_plots, NULL};
    FVT_CHECK(fvp_spawn(&mon, (char *const *)m2argv, 1));
    sleep(1);
    const char *cargv[] = {FLEXVLM_CCX_EXE, ccx_case, "--flutter", "--out", ccx_out, "--work-dir", dir,
                           "--name", "ae249-ccx", "--quiet", NULL};
    fvp_child ccx;
    FVT_CHECK(fvp_spawn(&ccx, (char *const *)cargv, 1));
    while (fvp_read_line(&ccx, line, sizeof line, 150.0))
        ;
    FVT_CHECK(fvp_wait(&ccx, 150.0) == 0);
    fvm_sweep shell = {0};
    j = fvt_load_json(ccx_json);
    FVT_CHECK(j && from_json(j, &shell));
    cJSON_Delete(j);
    printf("ccx client JSON: %d speeds x %d modes, flutter %.4f m/s\n", shell.n_speeds, shell.n_modes, shell.vf);
    summary = 0;
    while (fvp_read_line(&mon, line, sizeof line, 30.0)) {
        if (strstr(line, "[ae249_ccx_4x10/ae249-ccx] deformed"))
            fvm_check_line(&shell, line);
        summary += strstr(line, "1 flutter sweeps seen, 1 finished, 0 bad") != NULL;
    }
    FVT_CHECK(fvp_wait(&mon, 20.0) == 0);
    printf("monitor: ccx deformed %d lines + %d final\n", shell.lines, shell.result_lines);
    FVT_CHECK(shell.n_speeds == 15 && shell.lines == shell.n_speeds && shell.result_lines == 1 && summary == 1);
    csv_path(ccx_plots, "ae249-ccx", "deformed", path, sizeof path);
    fvm_check_csv(path, &shell, 2 * DBL_EPSILON, &max_rel);

    FVT_CHECK(fvd_stop_server(&srv) == 0);
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (!fvt_failures)
        FVT_CHECK(system(cmd) == 0);
    return fvt_finish("test_monitor_cosim_flutter");
}
