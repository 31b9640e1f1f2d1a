/* `flexvlm-beam CASE.json [--json FILE] [--out DIR] [options]`: the built-in
 * nonlinear beam as a structural client of flexvlm-server. The run itself is
 * the shared co-simulation run (clients/cosim); this file only says how to
 * build the beam. Exit status: 0 converged, 1 failed, 2 usage or bad case. */
#include "cosim.h"
#include "flexvlm/beam.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int make_beam(void *ctx, const fv_case *c, const fv_mesh *m, fv_structure_solver *out, fv_error *err)
{
    (void)ctx;
    return fv_beam_structure_create(c, m, NULL, out, err);
}

static void usage(FILE *f)
{
    fprintf(f,
            "usage: flexvlm-beam CASE.json [--json FILE] [--out DIR] [options]\n"
            "  Static aeroelastic equilibrium: the built-in geometrically nonlinear beam\n"
            "  (this process) with the aerodynamic loads from flexvlm-server over DDS.\n%s",
            fvcosim_usage());
}

int main(int argc, char **argv)
{
    fvcosim_args a;
    fvcosim_args_init(&a);
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
            usage(stdout);
            return 0;
        }
        int used = fvcosim_parse_option("flexvlm-beam", argc, argv, i, &a);
        if (used < 0)
            return 2;
        if (used > 0) {
            i += used - 1;
            continue;
        }
        if (argv[i][0] == '-' || a.case_path) {
            fprintf(stderr, "flexvlm-beam: unexpected argument '%s' (see --help)\n", argv[i]);
            return 2;
        }
        a.case_path = argv[i];
    }
    if (!a.case_path) {
        usage(stderr);
        return 2;
    }
    fvcosim_structure s = {.program = "flexvlm-beam", .model = FV_STRUCT_BEAM, .model_name = "beam",
                           .create = make_beam};
    return fvcosim_run(&a, &s);
}
