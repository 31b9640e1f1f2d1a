/* `flexvlm flutter CASE.json [--json FILE] [--out DIR] [--nastran FILE]`: dynamic stability
 * of the case in one process (docs/FLUTTER.md): modes of its structure about
 * the undeformed wing or its static aeroelastic equilibrium, Q(k) of the
 * case's unsteady aerodynamics, the p-k or g-method sweep, divergence; with
 * compare also the undeformed analysis. Progress lines per speed on stderr,
 * the summary on stdout; files only after the analyses succeeded.
 * Exit status: 0 done (flutter found or not), 1 failed, 2 bad input. */
#include "commands.h"
#include "flexvlm/flutter_analysis.h"
#include "flutter_deliver.h"
#include "flutter_runs.h"
#include "flutter_say.h"
#include "cli_structure.h"
#include "analysis_args.h"
#include "case_start.h"
#include "fvargs.h"
#include "report.h"

#include <stdio.h>
#include <string.h>

typedef struct {
    fva_analysis_args a;
    const char *ccx, *nastran;
} options;

static fva_result parse_args(int argc, char **argv, options *o)
{
    memset(o, 0, sizeof *o);
    const fva_option own[] = {
        {.name = "--ccx", .kind = FVA_STRING, .target = &o->ccx, .metavar = "PROGRAM",
         .help = "ccx executable for structure.model \"calculix\" (default: ccx from PATH)"},
        {.name = "--nastran", .kind = FVA_STRING, .target = &o->nastran, .metavar = "FILE",
         .help = "also a Nastran SOL 145 (PK) input deck of the analysed wing (beam structures; docs/FILES.md)"},
        {.kind = FVA_END},
    };
    const fva_analysis_spec as = {
        .program = "flexvlm flutter",
        .about = "Flutter and divergence of the case's wing (its `flutter` object: "
                 "docs/FLUTTER.md), undeformed or about its static equilibrium.",
        .json_help = "results JSON (default DIR/<case>_flutter.json with --out; '-' = standard output)",
        .out_help = "V-g / V-f CSV and plots, mode-shape and flutter-mode ParaView series (created if missing)",
        .extra = own};
    return fva_parse_analysis(&as, argc, argv, &o->a);
}

static int fail(const options *o, const fv_error *err)
{
    fva_error("flexvlm flutter", o->a.case_path, err->msg);
    return fva_exit_status_of(err->code);
}

static int run(const options *o, const fv_case *c, fvfl_flutter_outputs *w)
{
    fv_error err;
    fv_error_clear(&err);
    fvfl_flutter_runs r;
    fv_flutter_analysis_opts fo = {.quiet = o->a.quiet, .say = fvfl_say_stderr, .nastran = o->nastran != NULL,
                                   .make_structure = fv_run_structure_make_seam,
                                   .structure_modes = fv_run_structure_modes_seam, .structure_ctx = (void *)o->ccx};
    int rc = fvfl_flutter_runs_make(c, &fo, &r, &err);
    if (rc == FV_OK)
        rc = fvfl_flutter_deliver(w, c, &r.m, &r.main_run, r.have_und ? &r.und : NULL, &err);
    int status = rc == FV_OK ? 0 : fail(o, &err);
    fvfl_flutter_runs_free(&r);
    return status;
}

int cli_cmd_flutter(int argc, char **argv)
{
    options o;
    fv_case c;
    fva_result pr = parse_args(argc, argv, &o);
    int status = fva_case_start(pr, "flexvlm flutter", o.a.case_path, &c);
    if (status >= 0)
        return status;
    fv_error err;
    /* outputs checked before the work: no analysis whose results cannot be
     * written, nor a JSON over the case */
    char json_buf[4096];
    fvfl_flutter_outputs w = {.json_path = o.a.json_path, .out_dir = o.a.out_dir, .gnuplot = o.a.gnuplot,
                                .nastran = o.nastran, .quiet = o.a.quiet};
    const char *inputs[] = {o.a.case_path, NULL};
    if (!c.has_flutter) {
        fva_error("flexvlm flutter", o.a.case_path, "flutter: the case has no flutter object (docs/FLUTTER.md)");
        status = 2;
    } else if (fvfl_flutter_check_outputs(&w, &c, inputs, json_buf, sizeof json_buf, &err) != FV_OK) {
        fva_error("flexvlm flutter", o.a.case_path, err.msg);
        status = 2;
    } else {
        if (w.json_path && !strcmp(w.json_path, "-"))
            o.a.quiet = 1; /* standard output carries the JSON only */
        status = run(&o, &c, &w);
    }
    fv_case_free(&c);
    return status;
}
