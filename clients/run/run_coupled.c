/* fv_run_coupled_json: `flexvlm coupled CASE --json -` for one flight point
 * (clients/cli/cmd_coupled.c, run()): mesh, solver, the case's structure
 * (fv_run_make_structure), fv_coupled_run with the iteration history, and
 * the document of fv_coupled_write_json (fv_coupled_json), also after a
 * failed run. */
#include "run_internal.h"

#include "cli_structure.h"
#include "flexvlm/coupling.h"


int fv_run_coupled_json(const char *case_json, char **out_json, fv_error *err)
{
    if (!out_json)
        return fv_fail(err, FV_ERR_INVALID, "fv_run_coupled_json: NULL out_json");
    *out_json = NULL;
    fv_case c;
    int rc = fvr_parse_case(case_json, &c, err);
    if (rc != FV_OK)
        return rc;
    fv_mesh m = {0};
    fv_solver *solver = NULL;
    fv_structure_solver st = {0};
    fv_iteration_log log = {0};
    fv_coupled_result res = {0};

    rc = fv_mesh_build_validated(&c, &m, err);
    if (rc == FV_OK)
        rc = fv_solver_create_validated(&c, &m, &solver, err);
    if (rc == FV_OK)
        rc = fv_run_make_structure(&c, &m, NULL, &st, err);
    if (rc == FV_OK) {
        fv_coupled_hooks hooks = {.on_iteration = fv_iteration_log_append, .iteration_ctx = &log};
        rc = fv_coupled_run(&c, &m, fv_aero_solver_fn, solver, &st, &hooks, &res, err);
        fv_error jerr;
        int jrc = fv_coupled_json(&c, &m, &res, &log, rc == FV_OK ? NULL : err->msg, out_json, &jerr);
        if (rc == FV_OK && jrc != FV_OK) {
            rc = jrc;
            if (err)
                *err = jerr;
        }
        fv_coupled_result_free(&res);
    }
    fv_iteration_log_free(&log);
    if (st.destroy)
        st.destroy(st.ctx);
    if (solver)
        fv_solver_destroy(solver);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return rc;
}
