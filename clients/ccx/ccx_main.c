/* `flexvlm-ccx CASE.json [--json FILE] [--out DIR] [options]`: CalculiX
 * shells as a structural client of flexvlm-server. The run is the shared
 * co-simulation run (clients/cosim); this file adds the CalculiX options and
 * how to build the shell model. Exit status: 0 converged, 1 failed, 2 usage
 * or bad case. */
#include "cosim.h"
#include "fvccx.h"
#include "flexvlm/io.h"
#include "fvargs.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int make_ccx(void *ctx, const fv_case *c, const fv_mesh *m, fv_structure_solver *out, fv_error *err)
{
    return fvccx_structure_create(c, m, ctx, out, err);
}

/* The modes --flutter and --gust take of the shell: prestressed about the state, or linear. */
static int ccx_modes(void *ctx, const fv_case *c, fv_structure_solver *st, int n_modes, fv_modes *out, fv_error *err)
{
    (void)ctx;
    return c->flutter.prestress ? fvccx_structure_modes(st, NULL, n_modes, out, NULL, err)
                                : fvccx_structure_modes_linear(st, n_modes, out, NULL, err);
}

static void ccx_summary(void *ctx, const fv_structure_solver *st, FILE *say)
{
    (void)ctx;
    fvccx_stats stats;
    fv_error ignore;
    memset(&stats, 0, sizeof stats);
    if (fvccx_structure_stats(st, &stats, &ignore) == FV_OK)
        fprintf(say, "  ccx: %d runs, %.2f s total, %.3f s per run\n", stats.runs, stats.total_seconds,
                stats.runs ? stats.total_seconds / stats.runs : 0.0);
}

/* The job folder is an output: created and checked writable before the
 * case is run or a server is contacted (a file there is bad usage). */
static int check_work_dir(void *ctx)
{
    const fvccx_options *co = ctx;
    fv_error err;
    if (co->work_base && fv_output_check_dir("--work-dir", co->work_base, &err) != FV_OK) {
        fprintf(stderr, "flexvlm-ccx: %s\n", err.msg);
        return FVA_EXIT_USAGE;
    }
    return 0;
}

int main(int argc, char **argv)
{
    fvccx_options co;
    fvccx_options_init(&co);
    const fva_option own[] = {
        {.name = "--ccx", .kind = FVA_STRING, .target = &co.ccx_path, .metavar = "PROGRAM",
         .help = "ccx executable (default: ccx from PATH)"},
        {.name = "--work-dir", .kind = FVA_STRING, .target = &co.work_base, .metavar = "DIR",
         .help = "where the ccx job directories go (default $TMPDIR or /tmp)"},
        {.name = "--keep-jobs", .kind = FVA_FLAG, .target = &co.keep_jobs, .help = "keep every ccx job directory"},
        {.name = "--ccx-timeout", .kind = FVA_DOUBLE, .target = &co.timeout_s, .metavar = "S", .lo = 0, .hi = 86400,
         .flags = FVA_LO_OPEN, .help = "limit per ccx run (default 300)"},
        {.kind = FVA_END},
    };
    const fvcosim_structure s = {.program = "flexvlm-ccx", .model = FV_STRUCT_CALCULIX, .model_name = "calculix",
                                 .ctx = &co, .create = make_ccx, .modes = ccx_modes, .summary = ccx_summary};
    return fvcosim_main(&s,
                        "  Static aeroelastic equilibrium: CalculiX shells (this process, ccx runs)\n"
                        "  with the aerodynamic loads from flexvlm-server over DDS.",
                        own, check_work_dir, argc, argv);
}
