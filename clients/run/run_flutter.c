/* fv_run_flutter_json: `flexvlm flutter CASE --json -` (clients/cli/
 * cmd_flutter.c run()): the analyses the case's flutter object asks for
 * (fv_flutter_analysis_case_run, quiet) and their JSON (fvfl_flutter_json, the
 * document fvfl_flutter_write_json writes). */
#include "run_internal.h"

#include "flexvlm/flutter_analysis.h"
#include "flutter_runs.h"
#include "flutter_write.h"
#include "cli_structure.h"

#include <string.h>

int fv_run_flutter_json(const char *case_json, char **out_json, fv_error *err)
{
    if (!out_json)
        return fv_fail(err, FV_ERR_INVALID, "fv_run_flutter_json: NULL out_json");
    *out_json = NULL;
    fv_case c;
    int rc = fvr_parse_case(case_json, &c, err);
    if (rc != FV_OK)
        return rc;
    if (!c.has_flutter) {
        fv_case_free(&c);
        return fv_fail(err, FV_ERR_INVALID, "flutter: the case has no flutter object (docs/FLUTTER.md)");
    }
    fvfl_flutter_runs r;
    fv_flutter_analysis_opts fo = {.quiet = 1, .make_structure = fv_run_structure_make_seam,
                                   .structure_modes = fv_run_structure_modes_seam};
    rc = fvfl_flutter_runs_make(&c, &fo, &r, err);
    if (rc == FV_OK)
        rc = fvfl_flutter_json(&c, &r.main_run, r.have_und ? &r.und : NULL, out_json, err);
    fvfl_flutter_runs_free(&r);
    fv_case_free(&c);
    return rc;
}
