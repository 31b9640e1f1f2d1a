/* The structure the flutter and gust analyses use when the caller gives
 * none: the library's own beam. CalculiX lives in clients/ccx, above the
 * library, so its builder and modes reach the analyses only through the
 * seams of flexvlm/analysis_structure.h. */
#include "flexvlm/analysis_structure.h"

int fv_analysis_beam_make(void *ctx, const fv_case *c, const fv_mesh *m, fv_structure_solver *out, fv_error *err)
{
    (void)ctx;
    if (!c->has_structure || c->structure.model == FV_STRUCT_NONE)
        return fv_fail(err, FV_ERR_INVALID, "structure: the case has no structure section");
    if (c->structure.model != FV_STRUCT_BEAM)
        return fv_fail(err, FV_ERR_INVALID, "structure.model: only the beam is built in; the caller gives the others");
    return fv_beam_structure_create(c, m, NULL, out, err);
}

int fv_analysis_beam_modes(void *ctx, const fv_case *c, fv_structure_solver *st, int n_modes, fv_modes *out,
                           fv_error *err)
{
    (void)ctx;
    if (c->structure.model != FV_STRUCT_BEAM)
        return fv_fail(err, FV_ERR_INVALID, "structure.model: only the beam's modes are built in");
    return fv_beam_structure_modes_kind(st, c->flutter.prestress ? FV_BEAM_K_TANGENT : FV_BEAM_K_DEFORMED_LINEAR,
                                        n_modes, out, err);
}
