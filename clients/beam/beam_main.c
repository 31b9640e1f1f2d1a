/* `flexvlm-beam CASE.json [--json FILE] [--out DIR] [options]`: the built-in
 * nonlinear beam as a structural client of flexvlm-server. The run itself is
 * the shared co-simulation run (clients/cosim); this file only says how to
 * build the beam. Exit status: 0 converged, 1 failed, 2 usage or bad case. */
#include "cosim.h"
#include "flexvlm/beam.h"
#include "fvargs.h"


static int make_beam(void *ctx, const fv_case *c, const fv_mesh *m, fv_structure_solver *out, fv_error *err)
{
    (void)ctx;
    return fv_beam_structure_create(c, m, NULL, out, err);
}

int main(int argc, char **argv)
{
    const fvcosim_structure s = {.program = "flexvlm-beam", .model = FV_STRUCT_BEAM, .model_name = "beam",
                                 .create = make_beam};
    return fvcosim_main(&s,
                        "  Static aeroelastic equilibrium: the built-in geometrically nonlinear beam\n"
                        "  (this process) with the aerodynamic loads from flexvlm-server over DDS.",
                        NULL, NULL, argc, argv);
}
