/* What the programs say when a run fails: a coupled run whose structure
 * fails at once (a ccx that exits 1) computed no flexible CL, so the
 * summary says "not computed" (not "CL 0.000000 (-100.00 %)") and the JSON
 * has null (not 0) while keeping the rigid CL it did compute; an error line
 * names the case file once ("x.json: cannot open", never "x.json: x.json:");
 * a missing case is bad input (exit 2) for every program. */
#include "clirun.h"
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int count(const char *text, const char *what)
{
    int n = 0;
    for (const char *p = text; (p = strstr(p, what)); p += strlen(what))
        n++;
    return n;
}

static void missing_case(const char *program, const char *args)
{
    clirun_result r = clirun(program, args);
    if (r.rc != 2 || count(r.err, "nothere.json") != 1)
        fprintf(stderr, "  %s %s -> rc %d: %s", program, args, r.rc, r.err);
    fvt_check_(r.rc == 2, __FILE__, __LINE__, args);
    fvt_check_(count(r.err, "nothere.json") == 1 && clirun_contains(r.err, "cannot open"), __FILE__, __LINE__,
               "the case named once");
    clirun_free(&r);
}

int main(void)
{
    if (clirun_init())
        return 1;
    char flexvlm[1024], beam[1024], ccx[1024], src[1024], args[4096], json[512];
    clirun_program("clients/cli/flexvlm", flexvlm, sizeof flexvlm);
    clirun_program("clients/beam/flexvlm-beam", beam, sizeof beam);
    clirun_program("clients/ccx/flexvlm-ccx", ccx, sizeof ccx);
    fvt_source_path("examples/ae249_flexible_ccx.json", src, sizeof src);
    snprintf(json, sizeof json, "%s/nothing.json", clirun_dir());

    snprintf(args, sizeof args, "coupled '%s' --ccx /bin/false --json '%s'", src, json);
    clirun_result r = clirun(flexvlm, args);
    printf("%s%s", r.out, r.err);
    FVT_CHECK(r.rc == 1);
    FVT_CHECK(clirun_contains(r.out, "CL not computed") && !clirun_contains(r.out, "-100.00"));
    FVT_CHECK(clirun_contains(r.out, "tip displacement      not computed"));
    FVT_CHECK(count(r.err, "flexvlm coupled:") == 1 && clirun_contains(r.err, "ccx failed"));
    clirun_free(&r);
    cJSON *j = fvt_load_json(json);
    FVT_CHECK(j != NULL);
    if (j) {
        FVT_CHECK(cJSON_IsNull(cJSON_GetObjectItem(j, "CL")) && cJSON_IsNull(cJSON_GetObjectItem(j, "lift")));
        FVT_CHECK(cJSON_IsNull(cJSON_GetObjectItem(j, "residual")));
        const cJSON *rigid = cJSON_GetObjectItem(j, "CL_rigid");
        FVT_CHECK(cJSON_IsNumber(rigid) && rigid->valuedouble > 0.4 && rigid->valuedouble < 0.5);
        FVT_CHECK(cJSON_IsFalse(cJSON_GetObjectItem(j, "converged")));
    }
    cJSON_Delete(j);

    missing_case(flexvlm, "solve nothere.json");
    missing_case(flexvlm, "coupled nothere.json");
    snprintf(args, sizeof args, "beam nothere.json --loads '%s'", src);
    missing_case(flexvlm, args);
#ifdef FV_TEST_DDS_CLIENTS
    missing_case(beam, "nothere.json");
    missing_case(ccx, "nothere.json");
#endif
    return fvt_finish("cli_reports");
}
