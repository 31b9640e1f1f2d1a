/* The mesh and the analyses of a case's flutter object (flutter_runs.h). */
#include "flexvlm_intree/validated.h"
#include "flutter_runs.h"

#include <string.h>

int fvfl_flutter_runs_make(const fv_case *c, const fv_flutter_analysis_opts *o, fvfl_flutter_runs *r, fv_error *err)
{
    memset(r, 0, sizeof *r);
    int rc = fv_mesh_build_validated(c, &r->m, err);
    if (rc == FV_OK)
        rc = fv_flutter_analysis_case_run(c, &r->m, o, &r->main_run, &r->und, &r->have_und, err);
    return rc;
}

void fvfl_flutter_runs_free(fvfl_flutter_runs *r)
{
    fv_flutter_analysis_free(&r->main_run);
    fv_flutter_analysis_free(&r->und);
    fv_mesh_free(&r->m);
}
