/* `flexvlm coupled CASE.json [--json FILE] [--out DIR] [options]`: the static
 * aeroelastic run in one process, without DDS: an fv_solver behind
 * fv_aero_solver_fn and the structure the case names (the built-in beam, or
 * CalculiX when this program was built with the flexvlm_ccx library), driven
 * by the same fv_coupled_run as the client-server run. Prints one line per
 * iteration and a summary, writes the JSON summary (also after a failure,
 * with the partial results) and, with --out, the VTK series.
 * Exit status: 0 converged, 1 the run failed (message on stderr), 2 bad
 * usage, case or output path (checked before the run). */
#include "flexvlm_intree/validated.h"
#include "case_start.h"
#include "cli_structure.h"
#include "commands.h"
#include "coupling_opts.h"
#include "load_case_expand.h"
#include "load_case_report.h"
#include "report.h"

#include "flexvlm/beam.h"
#include "flexvlm/flexvlm.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *case_path, *json_path, *out_dir;
    fva_coupling overrides;
    int quiet;
    int resolve;                /* fv_resolve_mode, -1 = the case's */
    const char *ccx;            /* ccx program */
} options;

typedef struct {
    fv_iteration_log log;
    fv_vtk_series *vtk;
    int quiet;
    double semi_span;
} run_ctx;

static fva_result parse_args(int argc, char **argv, options *o)
{
    memset(o, 0, sizeof *o);
    o->resolve = -1;
    fva_coupling_init(&o->overrides);
    fva_option coupling[FVA_COUPLING_TABLE_LEN];
    fva_coupling_table(&o->overrides, coupling);
    const fva_option opts[] = {
        {.name = "--json", .kind = FVA_STRING, .target = &o->json_path, .metavar = "FILE",
         .help = "summary JSON (default DIR/<case>_coupled.json with --out; '-' = standard output);\n"
                 "with load_cases the load-case table and envelope (per-case summaries in DIR)"},
        {.name = "--out", .kind = FVA_STRING, .target = &o->out_dir, .metavar = "DIR",
         .help = "VTK series DIR/<case>.pvd + DIR/<case>_NNNN.vtp (created if missing)"},
        {.name = "--ccx", .kind = FVA_STRING, .target = &o->ccx, .metavar = "PROGRAM",
         .help = "ccx executable for structure.model \"calculix\" (default: ccx from PATH)"},
        {.name = "--quiet", .kind = FVA_FLAG, .target = &o->quiet, .help = "no per-iteration lines"},
        {.name = "--resolve", .kind = FVA_CHOICE, .target = &o->resolve, .choices = fv_resolve_names,
         .help = "override solver.resolve (changed nodes: automatic, always refactorise, or GMRES)"},
        {.kind = FVA_END},
    };
    const fva_positional pos[] = {{"CASE.json", &o->case_path, 1}, {NULL, NULL, 0}};
    const fva_spec spec = {.program = "flexvlm coupled", .synopsis = "CASE.json [options]",
                           .about = "Static aeroelastic equilibrium in one process (VLM + the case's structure).",
                           .positional = pos, .groups = {opts, coupling},
                           .group_titles = {NULL, "coupling overrides"}};
    return fva_parse(&spec, argc, argv);
}

static void print_iteration(void *ctx, const fv_iteration_info *it)
{
    run_ctx *r = ctx;
    fv_iteration_log_append(&r->log, it);
    if (r->quiet)
        return;
    if (it->increment == 0) {
        printf("rigid          CL %.6f  lift %.5g N  CDi %.6f  (%.1f ms)\n", it->CL, it->lift, it->CDi,
               1e3 * it->t_aero);
        return;
    }
    char w[32] = "";
    if (it->omega != 0.0)
        snprintf(w, sizeof w, "  w %.3g", it->omega);
    char path[48];
    printf("inc %d/%d it %3d  residual %.3e m (rel %.2e)  CL %.6f  tip dz %+.6f m%s  %s  "
           "aero %.1f ms  struct %.1f ms%s\n",
           it->increment, it->n_increments, it->iteration, it->residual, it->rel_residual, it->CL,
           it->tip[2], w, fva_path_text(it->path, it->krylov_iterations, path, sizeof path), 1e3 * it->t_aero,
           1e3 * it->t_struct, it->converged ? "  converged" : "");
    fflush(stdout);
}

static int on_increment(void *ctx, const fv_increment_info *inc, fv_error *err)
{
    run_ctx *r = ctx;
    return r->vtk ? fv_vtk_series_hook(r->vtk, inc, err) : FV_OK;
}

static void print_summary(const fv_case *c, const fv_coupled_result *res, double semi_span)
{
    printf("\ncase %s (%s, %s): %s, %d increment(s), %d iterations\n", c->name,
           c->structure.model == FV_STRUCT_CALCULIX ? "calculix" : "beam",
           fv_accel_name(c->coupling.acceleration), res->converged ? "converged" : "NOT converged",
           res->n_increments, res->total_iterations);
    fva_print_coupled_result(stdout, res, semi_span);
}

/* outcome (may be NULL): the load case's root loads and tip deflection
 * when the run converged. */
static int run(const options *o, fv_case *c, const char *json_path, fv_load_case_outcome *outcome)
{
    fv_error err;
    fv_error_clear(&err);
    fv_mesh m = {0};
    fv_solver *solver = NULL;
    fv_structure_solver st = {0};
    run_ctx ctx = {.quiet = o->quiet, .semi_span = 0.5 * c->b_ref};
    fv_coupled_result res = {0};

    int rc = fv_mesh_build_validated(c, &m, &err);
    if (rc == FV_OK)
        rc = fv_solver_create_validated(c, &m, &solver, &err);
    int bad_structure = 0;
    if (rc == FV_OK) {
        rc = fv_run_make_structure(c, &m, o->ccx, &st, &err);
        /* a structure the case describes wrongly (a model file, set or unit) is bad input: 2 */
        bad_structure = rc && fva_exit_status_of(rc) == FVA_EXIT_USAGE;
    }
    if (rc == FV_OK && o->out_dir)
        rc = fv_vtk_series_create(o->out_dir, c->name, &ctx.vtk, &err);
    int ran = 0;
    if (rc == FV_OK) {
        fv_coupled_hooks hooks = {.on_iteration = print_iteration, .iteration_ctx = &ctx, .on_increment = on_increment, .increment_ctx = &ctx};
        rc = fv_coupled_run(c, &m, fv_aero_solver_fn, solver, &st, &hooks, &res, &err);
        ran = 1;
        if (!(o->json_path && !strcmp(o->json_path, "-"))) /* standard output carries the JSON only */
            print_summary(c, &res, ctx.semi_span);
        if (!o->quiet)
            fva_print_section_roots(stdout, c, &m, &res);
    }
    int status = rc == FV_OK ? 0 : bad_structure ? 2 : 1;
    if (rc != FV_OK)
        fva_error("flexvlm coupled", outcome ? c->name : o->case_path, err.msg);
    if (ran && outcome)
        outcome->factorisations = res.timing.factorisations;
    if (rc == FV_OK && outcome) {
        fv_error oerr;
        if (fv_coupled_load_case_outcome(outcome, c, &m, &res, &oerr) != FV_OK) {
            fva_error("flexvlm coupled", c->name, oerr.msg);
            status = 1;
        }
    }
    if (ran && json_path) {
        fv_error werr;
        if (fv_coupled_write_json(json_path, c, &m, &res, &ctx.log, rc == FV_OK ? NULL : err.msg, &werr) != FV_OK) {
            fprintf(stderr, "flexvlm coupled: %s\n", werr.msg);
            status = 1;
        } else if (!o->quiet && strcmp(json_path, "-")) {
            printf("  wrote %s\n", json_path);
        }
    }
    if (ran && o->out_dir && fva_write_section_outputs("flexvlm coupled", o->out_dir, c, &m, &res, o->quiet))
        status = 1;
    if (ran && ctx.vtk && !o->quiet)
        printf("  wrote %s/%s.pvd (%d files)\n", o->out_dir, c->name, fv_vtk_series_count(ctx.vtk));
    fv_coupled_result_free(&res);
    fv_iteration_log_free(&ctx.log);
    fv_vtk_series_destroy(ctx.vtk);
    if (st.destroy)
        st.destroy(st.ctx);
    if (solver)
        fv_solver_destroy(solver);
    fv_mesh_free(&m);
    return status;
}

/* Load case k as its own case (the case file with the load case's flow and
 * trim) with this run's coupling overrides; its summary JSON path. */
static int load_case(const options *o, const fv_case *base, const char *text, int k, fv_case *ck, char *json,
                     size_t n, fv_error *err)
{
    int rc = fva_load_case_coupled(text, base, k, o->case_path, &o->overrides, ck, err);
    if (rc)
        return rc;
    snprintf(json, n, "%s/%s_coupled.json", o->out_dir ? o->out_dir : ".", ck->name);
    return FV_OK;
}

/* The files load case ck writes: its summary and, with --out, its series
 * and section loads. */
static int plan_load_case(const options *o, const fv_case *ck, const char *json, fv_output_plan *plan, fv_error *err)
{
    int rc = fv_output_plan_add(plan, "--out", json, err);
    if (!rc && o->out_dir)
        rc = fva_plan_coupled_out(plan, o->out_dir, ck->name, err);
    return rc;
}

/* Every load case of c as a coupled run of its own (fresh solver and
 * structure: the result of `flexvlm coupled` on the load case's own file),
 * then the table and the envelope of the flexible results. */
static int run_load_cases(const options *o, const fv_case *c)
{
    fv_error err;
    char *text = NULL, json[4200];
    const int n = c->n_load_cases;
    fv_load_case_outcome *out = calloc((size_t)n, sizeof *out);
    fva_load_case_files files = {.dir = o->out_dir, .case_name = c->name, .json_path = o->json_path, .csv = 1};
    const char *inputs[] = {o->case_path, NULL};
    int rc = out ? fv_read_text_file(o->case_path, 0, &text, &err) : fv_fail(&err, FV_ERR_NOMEM, "load cases");
    /* Every load case parsed and all outputs checked together before the
     * first run (none an input, no two the same file). */
    fv_output_plan plan;
    fv_output_plan_init(&plan);
    for (int k = 0; k < n && !rc; k++) {
        fv_case ck;
        rc = load_case(o, c, text, k, &ck, json, sizeof json, &err);
        if (rc)
            break;
        rc = plan_load_case(o, &ck, json, &plan, &err);
        if (!rc)
            fva_load_case_begin("flexvlm coupled", c, k, &ck, &out[k]);
        fv_case_free(&ck);
    }
    if (!rc)
        rc = fva_load_case_files_plan(&files, &plan, &err);
    if (!rc)
        rc = fv_output_plan_check(&plan, inputs, &err);
    fv_output_plan_free(&plan);
    if (rc) {
        fva_error("flexvlm coupled", o->case_path, err.msg);
        free(text);
        free(out);
        return 2;
    }
    int failed = 0;
    for (int k = 0; k < n; k++) {
        fv_case ck;
        if (load_case(o, c, text, k, &ck, json, sizeof json, &err) != FV_OK) {
            fva_error("flexvlm coupled", out[k].case_name, err.msg);
            failed++;
            continue;
        }
        if (!o->quiet)
            printf("\n=== load case %d/%d: %s (%s)\n", k + 1, n, c->load_cases[k].name, ck.name);
        failed += run(o, &ck, json, &out[k]) != 0;
        fv_case_free(&ck);
    }
    fv_envelope env;
    fv_envelope_compute(out, n, &env);
    if (!(o->json_path && !strcmp(o->json_path, "-")))
        fva_print_load_cases(stdout, out, n, &env, "per deformed shape");
    if (fva_load_case_files_write(&files, out, n, &env, &err) != FV_OK) {
        fva_error("flexvlm coupled", NULL, err.msg);
        failed++;
    }
    free(text);
    free(out);
    return failed ? 1 : 0;
}

int cli_cmd_coupled(int argc, char **argv)
{
    options o;
    fv_case c;
    fva_result pr = parse_args(argc, argv, &o);
    int status = fva_case_start(pr, "flexvlm coupled", o.case_path, &c);
    if (status >= 0)
        return status;
    fv_error err;
    char warn[256];
    if (fv_mach_warning(c.flow.mach, "flow.mach", warn, sizeof warn))
        fprintf(stderr, "flexvlm coupled: warning: %s\n", warn);
    /* Outputs are checked before the run: a long run must not end in a
     * summary that cannot be written, nor overwrite the case. */
    char json_buf[4096];
    const char *json_path = o.json_path;
    if (!json_path && o.out_dir) {
        snprintf(json_buf, sizeof json_buf, "%s/%s_coupled.json", o.out_dir, c.name);
        json_path = json_buf;
    }
    if (json_path && !strcmp(json_path, "-"))
        o.quiet = 1; /* standard output carries the JSON only */
    if (c.n_load_cases > 0)
        json_path = NULL; /* --json is the load-case table; per case DIR/<load case case>_coupled.json */
    if (o.resolve >= 0)
        c.solver.resolve = (fv_resolve_mode)o.resolve;
    const char *inputs[] = {o.case_path, NULL};
    fv_output_plan plan;
    fv_output_plan_init(&plan);
    int rc = fva_coupling_apply(&o.overrides, &c, &err);
    if (!rc && o.out_dir) /* with load cases, each load case's files are checked with the tables */
        rc = c.n_load_cases > 0 ? fv_output_plan_add_dir(&plan, "--out", o.out_dir, &err)
                                : fva_plan_coupled_out(&plan, o.out_dir, c.name, &err);
    if (!rc)
        rc = fv_output_plan_add(&plan, o.json_path ? "--json" : "--out", json_path, &err);
    if (!rc)
        rc = fv_output_plan_check(&plan, inputs, &err);
    fv_output_plan_free(&plan);
    if (rc) {
        fva_error("flexvlm coupled", o.case_path, err.msg);
        status = 2;
    } else {
        status = c.n_load_cases > 0 ? run_load_cases(&o, &c) : run(&o, &c, json_path, NULL);
    }
    fv_case_free(&c);
    return status;
}
