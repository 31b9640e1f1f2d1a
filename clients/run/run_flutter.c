/* fv_run_flutter_json: `flexvlm flutter CASE --json -` (clients/cli/
 * cmd_flutter.c run()): the analyses the case's flutter object asks for
 * (fv_flutter_analysis_case_run, quiet) and their JSON (fvfl_flutter_json, the
 * document fvfl_flutter_write_json writes). */
#include "run_internal.h"

#include "flexvlm/flutter_analysis.h"
#include "flutter_write.h"
#include "cli_structure.h"

#include <string.h>

int fv_run_flutter_json(const char *case_json, char **out_json, fv_error *err)
{
    if (!out_json)
        return fv_fail(err, FV_ERR_INVALID, "fv_run_flutter_json: NULL out_json");
    *out_json = NULL;
    fv_case c;
    int rc = fv_run_parse_case(case_json, &c, err);
    if (rc != FV_OK)
        return rc;
    if (!c.has_flutter) {
        fv_case_free(&c);
        return fv_fail(err, FV_ERR_INVALID, "flutter: the case has no flutter object (docs/FLUTTER.md)");
    }
    fv_mesh m;
    memset(&m, 0, sizeof m);
    fv_flutter_analysis main_run, und;
    memset(&main_run, 0, sizeof main_run);
    memset(&und, 0, sizeof und);
    int have_und = 0;
    fv_flutter_analysis_opts fo = {.quiet = 1, .make_structure = fvrun_structure_make_seam,
                                   .structure_modes = fvrun_structure_modes_seam};
    rc = fv_mesh_build(&c, &m, err);
    if (rc == FV_OK)
        rc = fv_flutter_analysis_case_run(&c, &m, &fo, &main_run, &und, &have_und, err);
    if (rc == FV_OK)
        rc = fvfl_flutter_json(&c, &main_run, have_und ? &und : NULL, out_json, err);
    fv_flutter_analysis_free(&main_run);
    fv_flutter_analysis_free(&und);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return rc;
}
