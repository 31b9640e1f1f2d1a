/* Figures, not a timed test: `flexvlm gust` (ten gradients, both signs, and
 * turbulence; doublet lattice, 8 modes, about the static equilibrium) against
 * `flexvlm flutter` (doublet lattice, p-k, 40 k, 15 speeds, deformed) on the
 * Goland wing of examples/gust_goland.json refined to 50 x 10 = 500 panels
 * (and 100 x 20 = 2000 with FV_BENCH_LARGE=1 in the environment). */
#define _POSIX_C_SOURCE 200809L
#include "../cli/clirun.h"
#include "gust_example.h"
#include "fvtest.h"
#include "flexvlm/clock.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int make_case(int nb, int nc, const char *path)
{
    cJSON *c = gust_example_read();
    if (!c)
        return -1;
    cJSON *reg = cJSON_GetArrayItem(cJSON_GetObjectItem(cJSON_GetObjectItem(c, "wing"), "regions"), 0);
    cJSON_SetNumberValue(cJSON_GetObjectItem(reg, "n_span"), nb);
    cJSON_SetNumberValue(cJSON_GetObjectItem(cJSON_GetObjectItem(c, "wing"), "n_chord"), nc);
    cJSON_SetNumberValue(cJSON_GetObjectItem(cJSON_GetObjectItem(c, "structure"), "elements"), nb > 40 ? nb : 40);
    cJSON *g = cJSON_GetObjectItem(c, "gust");
    cJSON_ReplaceItemInObject(g, "compare", cJSON_CreateFalse());
    cJSON_ReplaceItemInObject(g, "modes", cJSON_CreateNumber(8));
    cJSON_AddItemToObject(c, "flutter", cJSON_Parse("{\"aero\":\"dlm\",\"method\":\"pk\",\"modes\":8,\"deformed\":true,"
                                                    "\"speeds\":{\"min\":130,\"max\":200,\"step\":5}}"));
    return gust_example_write(c, path);
}

static void one(const char *exe, int nb, int nc)
{
    char casep[1200], jp[1300], args[4000];
    snprintf(casep, sizeof casep, "%s/goland_%d.json", clirun_dir(), nb * nc);
    snprintf(jp, sizeof jp, "%s/goland_%d_gust.json", clirun_dir(), nb * nc);
    FVT_CHECK(make_case(nb, nc, casep) == 0);
    snprintf(args, sizeof args, "gust '%s' --json '%s' --quiet", casep, jp);
    double t0 = fv_monotonic_seconds();
    clirun_result r = clirun(exe, args);
    double tg = fv_monotonic_seconds() - t0;
    FVT_CHECK(r.rc == 0);
    clirun_free(&r);
    cJSON *j = fvt_load_json(jp);
    const cJSON *s = cJSON_GetObjectItem(j, "seconds");
    double tab = cJSON_GetNumberValue(cJSON_GetObjectItem(s, "table"));
    double dis = cJSON_GetNumberValue(cJSON_GetObjectItem(s, "discrete"));
    double con = cJSON_GetNumberValue(cJSON_GetObjectItem(s, "continuous"));
    int nk = (int)cJSON_GetNumberValue(cJSON_GetObjectItem(cJSON_GetObjectItem(j, "grid"), "reduced_frequencies"));
    cJSON_Delete(j);
    snprintf(args, sizeof args, "flutter '%s' --quiet", casep);
    t0 = fv_monotonic_seconds();
    r = clirun(exe, args);
    double tf = fv_monotonic_seconds() - t0;
    FVT_CHECK(r.rc == 0);
    clirun_free(&r);
    printf("%5d panels: flexvlm gust %.2f s (table %.2f s for %d k, 10 gradients +- %.2f s, turbulence %.2f s); "
           "flexvlm flutter %.2f s\n",
           nb * nc, tg, tab, nk, dis, con, tf);
}

int main(void)
{
    clirun_init();
    clirun_programs p;
    clirun_find_programs(&p);
    one(p.flexvlm, 50, 10);
    const char *large = getenv("FV_BENCH_LARGE");
    if (large && !strcmp(large, "1"))
        one(p.flexvlm, 100, 20);
    return fvt_finish("bench_gust");
}
