/* `flexvlm-ccx CASE.json [--json FILE] [--out DIR] [options]`: CalculiX
 * shells as a structural client of flexvlm-server. The run is the shared
 * co-simulation run (clients/cosim); this file adds the CalculiX options and
 * how to build the shell model. Exit status: 0 converged, 1 failed, 2 usage
 * or bad case. */
#include "cosim.h"
#include "fvccx.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int make_ccx(void *ctx, const fv_case *c, const fv_mesh *m, fv_structure_solver *out, fv_error *err)
{
    return fvccx_structure_create(c, m, ctx, out, err);
}

static void ccx_summary(void *ctx, const fv_structure_solver *st)
{
    (void)ctx;
    fvccx_stats stats;
    fv_error ignore;
    memset(&stats, 0, sizeof stats);
    if (fvccx_structure_stats(st, &stats, &ignore) == FV_OK)
        printf("  ccx: %d runs, %.2f s total, %.3f s per run\n", stats.runs, stats.total_seconds,
               stats.runs ? stats.total_seconds / stats.runs : 0.0);
}

static void usage(FILE *f)
{
    fprintf(f,
            "usage: flexvlm-ccx CASE.json [--json FILE] [--out DIR] [options]\n"
            "  Static aeroelastic equilibrium: CalculiX shells (this process, ccx runs)\n"
            "  with the aerodynamic loads from flexvlm-server over DDS.\n"
            "  --ccx PROGRAM           ccx executable (default: ccx from PATH)\n"
            "  --work-dir DIR          where the ccx job directories go (default $TMPDIR or /tmp)\n"
            "  --keep-jobs             keep every ccx job directory\n"
            "  --ccx-timeout S         limit per ccx run (default 300)\n%s",
            fvcosim_usage());
}

int main(int argc, char **argv)
{
    fvcosim_args a;
    fvcosim_args_init(&a);
    fvccx_options co;
    fvccx_options_init(&co);
    for (int i = 1; i < argc; i++) {
        const char *o = argv[i];
        if (!strcmp(o, "-h") || !strcmp(o, "--help")) {
            usage(stdout);
            return 0;
        }
        int used = fvcosim_parse_option("flexvlm-ccx", argc, argv, i, &a);
        if (used < 0)
            return 2;
        if (used > 0) {
            i += used - 1;
            continue;
        }
        if (!strcmp(o, "--keep-jobs")) {
            co.keep_jobs = 1;
        } else if (!strcmp(o, "--ccx") || !strcmp(o, "--work-dir") || !strcmp(o, "--ccx-timeout")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "flexvlm-ccx: %s needs a value\n", o);
                return 2;
            }
            const char *v = argv[++i];
            if (!strcmp(o, "--ccx")) {
                co.ccx_path = v;
            } else if (!strcmp(o, "--work-dir")) {
                co.work_base = v;
            } else {
                char *end;
                co.timeout_s = strtod(v, &end);
                if (end == v || *end || !(co.timeout_s > 0)) {
                    fprintf(stderr, "flexvlm-ccx: --ccx-timeout: '%s' is not a positive number of seconds\n", v);
                    return 2;
                }
            }
        } else if (o[0] == '-' || a.case_path) {
            fprintf(stderr, "flexvlm-ccx: unexpected argument '%s' (see --help)\n", o);
            return 2;
        } else {
            a.case_path = o;
        }
    }
    if (!a.case_path) {
        usage(stderr);
        return 2;
    }
    fvcosim_structure s = {.program = "flexvlm-ccx", .model = FV_STRUCT_CALCULIX, .model_name = "calculix",
                           .ctx = &co, .create = make_ccx, .summary = ccx_summary};
    return fvcosim_run(&a, &s);
}
