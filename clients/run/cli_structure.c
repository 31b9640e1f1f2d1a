/* Which structure an in-process run builds: the only place that reaches
 * CalculiX (clients/ccx) for the library's analyses, which see just the
 * structure seams. */
#include "cli_structure.h"

#ifdef FLEXVLM_HAVE_CCX
#include "fvccx.h"
#endif

int fv_run_make_structure(const fv_case *c, const fv_mesh *m, const char *ccx, fv_structure_solver *st, fv_error *err)
{
    if (!c->has_structure || c->structure.model == FV_STRUCT_NONE)
        return fv_fail(err, FV_ERR_INVALID, "structure: the case has no structure section");
    if (c->structure.model == FV_STRUCT_BEAM)
        return fv_beam_structure_create(c, m, NULL, st, err);
#ifdef FLEXVLM_HAVE_CCX
    fvccx_options co;
    fvccx_options_init(&co);
    if (ccx)
        co.ccx_path = ccx;
    return fvccx_structure_create(c, m, &co, st, err);
#else
    (void)ccx;
    return fv_fail(err, FV_ERR_INVALID,
                   "structure.model \"calculix\": this flexvlm was built without the CalculiX client");
#endif
}

int fv_run_structure_modes(const fv_case *c, fv_structure_solver *st, int n_modes, fv_modes *out, fv_error *err)
{
    if (c->structure.model == FV_STRUCT_BEAM)
        return fv_beam_structure_modes_kind(st, c->flutter.prestress ? FV_BEAM_K_TANGENT : FV_BEAM_K_DEFORMED_LINEAR,
                                            n_modes, out, err);
#ifdef FLEXVLM_HAVE_CCX
    return c->flutter.prestress ? fvccx_structure_modes(st, NULL, n_modes, out, NULL, err)
                                : fvccx_structure_modes_linear(st, n_modes, out, NULL, err);
#else
    (void)n_modes;
    (void)out;
    return fv_fail(err, FV_ERR_INVALID,
                   "structure.model \"calculix\": this flexvlm was built without the CalculiX client");
#endif
}

int fv_run_structure_make_seam(void *ccx, const fv_case *c, const fv_mesh *m, fv_structure_solver *st, fv_error *err)
{
    return fv_run_make_structure(c, m, ccx, st, err);
}

int fv_run_structure_modes_seam(void *ccx, const fv_case *c, fv_structure_solver *st, int n_modes, fv_modes *out,
                                fv_error *err)
{
    (void)ccx;
    return fv_run_structure_modes(c, st, n_modes, out, err);
}
