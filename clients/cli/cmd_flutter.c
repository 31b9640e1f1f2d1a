/* `flexvlm flutter CASE.json [--json FILE] [--out DIR] [--nastran FILE]`: dynamic stability
 * of the case in one process (docs/FLUTTER.md): modes of its structure about
 * the undeformed wing or its static aeroelastic equilibrium, Q(k) of the
 * case's unsteady aerodynamics, the p-k or g-method sweep, divergence; with
 * compare also the undeformed analysis. Progress lines per speed on stderr,
 * the summary on stdout; files only after the analyses succeeded.
 * Exit status: 0 done (flutter found or not), 1 failed, 2 bad input. */
#include "cli_structure.h"
#include "commands.h"
#include "flutter_analysis.h"
#include "flutter_write.h"
#include "fvargs.h"
#include "report.h"

#include <stdio.h>
#include <string.h>

typedef struct {
    const char *case_path, *json_path, *out_dir, *ccx, *gnuplot, *nastran;
    int quiet;
} options;

static fva_result parse_args(int argc, char **argv, options *o)
{
    memset(o, 0, sizeof *o);
    o->gnuplot = "gnuplot";
    const fva_option opts[] = {
        {.name = "--json", .kind = FVA_STRING, .target = &o->json_path, .metavar = "FILE",
         .help = "results JSON (default DIR/<case>_flutter.json with --out; '-' = standard output)"},
        {.name = "--out", .kind = FVA_STRING, .target = &o->out_dir, .metavar = "DIR",
         .help = "V-g / V-f CSV and plots, mode-shape and flutter-mode ParaView series (created if missing)"},
        {.name = "--gnuplot", .kind = FVA_STRING, .target = &o->gnuplot, .metavar = "PROGRAM",
         .help = "gnuplot executable for the plots (default: gnuplot from PATH)"},
        {.name = "--ccx", .kind = FVA_STRING, .target = &o->ccx, .metavar = "PROGRAM",
         .help = "ccx executable for structure.model \"calculix\" (default: ccx from PATH)"},
        {.name = "--nastran", .kind = FVA_STRING, .target = &o->nastran, .metavar = "FILE",
         .help = "also a Nastran SOL 145 (PK) input deck of the analysed wing (beam structures; docs/FILES.md)"},
        {.name = "--quiet", .kind = FVA_FLAG, .target = &o->quiet, .help = "no progress lines"},
        {.kind = FVA_END},
    };
    const fva_positional pos[] = {{"CASE.json", &o->case_path, 1}, {NULL, NULL, 0}};
    const fva_spec spec = {.program = "flexvlm flutter", .synopsis = "CASE.json [options]",
                           .about = "Flutter and divergence of the case's wing (its `flutter` object: "
                                    "docs/FLUTTER.md), undeformed or about its static equilibrium.",
                           .positional = pos, .groups = {opts}};
    return fva_parse(&spec, argc, argv);
}

static int fail(const options *o, const fv_error *err)
{
    fva_error("flexvlm flutter", o->case_path, err->msg);
    return err->code == FV_ERR_INVALID || err->code == FV_ERR_PARSE || err->code == FV_ERR_LIMIT ? 2 : 1;
}

static int run(const options *o, const fv_case *c, const char *json_path)
{
    fv_error err;
    fv_error_clear(&err);
    fv_mesh m;
    memset(&m, 0, sizeof m);
    fv_cli_flutter main_run, und;
    memset(&main_run, 0, sizeof main_run);
    memset(&und, 0, sizeof und);
    int have_und = 0, status = 0;
    int deformed = c->flutter.deformed || c->flutter.matched;
    fv_cli_flutter_opts fo = {
        .ccx = o->ccx, .quiet = o->quiet, .label = deformed ? "deformed " : "", .nastran = o->nastran != NULL};
    int rc = fv_mesh_build(c, &m, &err);
    if (rc == FV_OK)
        rc = fv_cli_flutter_run(c, &m, c->flutter.deformed, c->flutter.matched, &fo, &main_run, &err);
    if (rc == FV_OK && c->flutter.compare && deformed) {
        fo.label = "undeformed ";
        fo.nastran = 0; /* the deck is of the analysed (deformed) wing */
        rc = fv_cli_flutter_run(c, &m, 0, 0, &fo, &und, &err);
        have_und = rc == FV_OK;
    }
    if (rc != FV_OK) {
        status = fail(o, &err);
        goto done;
    }
    /* standard output carries the JSON alone with --json - */
    FILE *say = json_path && !strcmp(json_path, "-") ? stderr : stdout;
    char line[256];
    fv_cli_flutter_summary(&main_run, line, sizeof line);
    fprintf(say, "%s%s\n", deformed ? (c->flutter.matched ? "matched: " : "deformed: ") : "", line);
    if (main_run.has_static)
        fprintf(say, "  static state at %.4g m/s: CL %.6f, tip displacement [%+.5f %+.5f %+.5f] m\n",
                main_run.static_speed, main_run.CL, main_run.tip[0], main_run.tip[1], main_run.tip[2]);
    if (have_und) {
        char l2[256];
        fv_cli_flutter_summary(&und, l2, sizeof l2);
        fprintf(say, "undeformed: %s\n", l2);
        if (und.res.has_flutter && main_run.res.has_flutter)
            fprintf(say, "  flutter speed change %+.2f %%\n",
                    100.0 * (main_run.res.flutter_speed / und.res.flutter_speed - 1.0));
    }
    if (o->out_dir) {
        if ((rc = fv_cli_flutter_write_files(o->out_dir, c->name, c, &m, &main_run, o->gnuplot, &err))) {
            status = fail(o, &err);
            goto done;
        }
        if (have_und) {
            char name[200];
            snprintf(name, sizeof name, "%s_undeformed", c->name);
            if ((rc = fv_cli_flutter_write_files(o->out_dir, name, c, &m, &und, o->gnuplot, &err))) {
                status = fail(o, &err);
                goto done;
            }
        }
    }
    if (json_path) {
        if ((rc = fv_cli_flutter_write_json(json_path, c, &main_run, have_und ? &und : NULL, &err))) {
            status = fail(o, &err);
            goto done;
        }
        if (!o->quiet && strcmp(json_path, "-"))
            printf("  wrote %s\n", json_path);
    }
    if (o->nastran) {
        FILE *f;
        if ((rc = fv_output_open(o->nastran, &f, &err)) == FV_OK) {
            fputs(main_run.nastran, f);
            rc = fv_output_close(f, o->nastran, &err);
        }
        if (rc) {
            status = fail(o, &err);
            goto done;
        }
        if (!o->quiet)
            printf("  wrote %s (Nastran SOL 145)\n", o->nastran);
    }
    if (o->out_dir && !o->quiet)
        printf("  wrote %s/%s_vg.{csv,png,svg}, _vf.{csv,png,svg}, _mode<N>.pvd%s\n", o->out_dir, c->name,
               main_run.res.has_flutter ? ", _flutter_mode.pvd" : "");
done:
    fv_cli_flutter_free(&main_run);
    fv_cli_flutter_free(&und);
    fv_mesh_free(&m);
    return status;
}

int fv_cmd_flutter(int argc, char **argv)
{
    options o;
    fva_result pr = parse_args(argc, argv, &o);
    if (pr != FVA_PARSED)
        return fva_exit_status(pr);
    fv_case c;
    fv_error err;
    if (fv_case_load_file(o.case_path, &c, &err) != FV_OK) {
        fprintf(stderr, "flexvlm flutter: %s\n", err.msg);
        return 2;
    }
    /* outputs checked before the work: no analysis whose results cannot be
     * written, nor a JSON over the case */
    char json_buf[4096];
    const char *json_path = o.json_path;
    if (!json_path && o.out_dir) {
        snprintf(json_buf, sizeof json_buf, "%s/%s_flutter.json", o.out_dir, c.name);
        json_path = json_buf;
    }
    if (json_path && !strcmp(json_path, "-"))
        o.quiet = 1; /* standard output carries the JSON only */
    const char *inputs[] = {o.case_path, NULL};
    int status;
    if (!c.has_flutter) {
        fva_error("flexvlm flutter", o.case_path, "flutter: the case has no flutter object (docs/FLUTTER.md)");
        status = 2;
    } else if (o.nastran && c.structure.model != FV_STRUCT_BEAM) {
        fva_error("flexvlm flutter", o.case_path,
                  "--nastran: the deck is written for the beam (structure.model \"beam\")");
        status = 2;
    } else if ((o.out_dir && fv_output_check_dir("--out", o.out_dir, &err) != FV_OK) ||
               (json_path && fv_output_check("--json", json_path, inputs, &err) != FV_OK) ||
               (o.nastran && fv_output_check("--nastran", o.nastran, inputs, &err) != FV_OK)) {
        fva_error("flexvlm flutter", o.case_path, err.msg);
        status = 2;
    } else {
        status = run(&o, &c, json_path);
    }
    fv_case_free(&c);
    return status;
}
