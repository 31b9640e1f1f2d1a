/* `flexvlm solve CASE.json [--nodes FILE] [--out DIR] [--json FILE]`: one
 * rigid (or given-deformation) aerodynamic solve. Loads and meshes the case,
 * optionally replaces the nodes by a .nod file, solves, prints a summary and
 * writes the files of docs/FILES.md into DIR (default: the current folder).
 * Exit status: 0 solved, 1 the solve or a write failed, 2 bad usage, case,
 * node file or output path (checked before the solve). */
#include "flexvlm_intree/validated.h"
#include "commands.h"
#include "fvargs.h"
#include "report.h"
#include "solve.h"

#include "flexvlm/flexvlm.h"
#include "flexvlm/clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef cli_solve_options options;

static fva_result parse_args(int argc, char **argv, options *o)
{
    memset(o, 0, sizeof *o);
    const fva_option opts[] = {
        {.name = "--nodes", .kind = FVA_STRING, .target = &o->nodes_path, .metavar = "FILE",
         .help = "node coordinates in .nod format (e.g. a deformed wing) instead of the mesh"},
        {.name = "--out", .kind = FVA_STRING, .target = &o->out_dir, .metavar = "DIR",
         .help = "folder for the output files (created with its parents if missing;\n"
                 "default: current folder); files are named after the case: NAME.nod0 .nod\n"
                 ".conn .bc .bdf .vtk .paout .faout NAME_span.csv _panels.csv _nodes.csv\n"
                 "_results.json (docs/FILES.md)"},
        {.name = "--json", .kind = FVA_STRING, .target = &o->json_path, .metavar = "FILE",
         .help = "also write the results JSON to FILE ('-' = standard output); with load_cases\n"
                 "the load-case table and envelope"},
        {.name = "--no-files", .kind = FVA_FLAG, .target = &o->no_files, .help = "write no files into DIR (only --json, if given)"},
        {.name = "--quiet", .kind = FVA_FLAG, .target = &o->quiet, .help = "no summary on standard output"},
        {.kind = FVA_END},
    };
    const fva_positional pos[] = {{"CASE.json", &o->case_path, 1}, {NULL, NULL, 0}};
    const fva_spec spec = {.program = "flexvlm solve", .synopsis = "CASE.json [options]",
                           .about = "Aerodynamic solve of a case file (docs/CASE_FORMAT.md) by the VLM4FW method.",
                           .positional = pos, .groups = {opts}};
    return fva_parse(&spec, argc, argv);
}

static const char *loads_name(fv_loads_method m) { return m == FV_LOADS_KJ ? "kj (vector Kutta-Joukowski)" : "tnd6142"; }

static const char *gap_name(const fv_case *c)
{
    static char buf[64];
    switch (c->root_gap) {
    case FV_ROOT_GAP_DUMMY: return "dummy root panels";
    case FV_ROOT_GAP_OFFSET: snprintf(buf, sizeof buf, "symmetry plane at y = %g m", c->y_offset); return buf;
    default: return "none";
    }
}

static void print_summary(const fv_case *c, const fv_mesh *m, const double *xyz, const fv_results *r,
                          const fv_solver_stats *st, const options *o, double wall)
{
    double q = 0.5 * c->flow.density * c->flow.speed * c->flow.speed;
    printf("flexvlm solve: %s (%s)\n", c->name, o->case_path);
    printf("  mesh      %d chordwise x %d spanwise = %d panels, %d nodes, %d region%s, root gap: %s\n", m->npc, m->nb,
           m->n_panels, m->n_nodes, c->n_regions, c->n_regions == 1 ? "" : "s", gap_name(c));
    if (o->nodes_path)
        printf("  nodes     %s\n", o->nodes_path);
    printf("  flow      V = %g m/s, rho = %g kg/m^3, alpha = %g deg, M = %g, q = %g Pa\n", c->flow.speed,
           c->flow.density, r->alpha_deg, r->mach, q);
    printf("  loads     %s, tip correction %s\n", loads_name(c->solver.loads), c->solver.tip_correction ? "on" : "off");
    printf("  CL        %.6f\n", r->CL);
    printf("  CL_alpha  %.6f /rad\n", r->CL_alpha);
    printf("  CDi       %.6f  (re-integrated after the tip correction %.6f)\n", r->CDi, r->CDi_tip_corrected);
    printf("  CDi/CL^2  %.6f  (elliptic 1/(pi AR) = %.6f)\n", r->CDi_CL2,
           c->s_ref / (3.14159265358979323846 * c->b_ref * c->b_ref));
    printf("  lift      %.6g N (both semi-wings)\n", r->lift);
    fv_section_load *sl = calloc((size_t)m->nb + 1, sizeof *sl);
    fv_error e;
    if (sl && fv_section_loads(m, xyz, r, fv_section_axis_fraction(c), sl, &e) == FV_OK)
        printf("  root      shear %.6g N, bending moment %.6g N m, torque %.6g N m (aerodynamic, body axes, about "
               "the %s)\n", sl[0].shear, sl[0].bending, sl[0].torque,
               m->ea_row >= 0 ? "elastic axis" : "load reference axis");
    free(sl);
    if (c->weight > 0.0)
        printf("  nz        %.6f (weight %g N)\n", r->nz, c->weight);
    else
        printf("  nz        - (no weight given)\n");
    printf("  time      %.4f s solve (geometry %.4f, assembly %.4f, factorisation %.4f, loads %.4f, drag %.4f), "
           "%.4f s in all\n", st->t_total, st->t_geometry, st->t_assemble, st->t_factorise, st->t_loads, st->t_drag,
           wall);
}

/* Before the solve: --out and --json writable and none of them an input. */
/* Every output of the run at once: none an input, none another output. */
static int check_outputs(const options *o, const fv_case *c, fv_error *e)
{
    const char *inputs[] = {o->case_path, o->nodes_path, NULL};
    fv_output_plan p;
    fv_output_plan_init(&p);
    int rc = o->no_files ? FV_OK : fv_output_plan_add_write_all(&p, "--out", o->out_dir, c, e);
    if (!rc)
        rc = fv_output_plan_add(&p, "--json", o->json_path, e);
    if (!rc)
        rc = fv_output_plan_check(&p, inputs, e);
    fv_output_plan_free(&p);
    return rc != FV_OK;
}

static int write_outputs(const options *o, const fv_case *c, const fv_mesh *m, const double *xyz,
                         const fv_results *r, fv_error *e)
{
    if (!o->no_files) {
        const char *dir = o->out_dir ? o->out_dir : ".";
        if (fv_write_all(dir, c, m, xyz, r, e) != FV_OK)
            return 1;
        if (!o->quiet)
            printf("  files     %s/%s.{nod0,nod,conn,bc,bdf,vtk,paout,faout}, %s_{span,panels,nodes}.csv, "
                   "%s_results.json\n", dir, c->name, c->name, c->name);
    }
    if (o->json_path) {
        char *text;
        if (fv_results_json_mesh(c, m, xyz, r, &text, e) != FV_OK)
            return 1;
        int rc = fv_output_text(o->json_path, text, e);
        free(text);
        return rc != FV_OK;
    }
    return 0;
}

int cli_cmd_solve(int argc, char **argv)
{
    options o;
    fva_result a = parse_args(argc, argv, &o);
    if (a != FVA_PARSED)
        return fva_exit_status(a);
    if (o.json_path && !strcmp(o.json_path, "-"))
        o.quiet = 1; /* keep standard output valid JSON */

    double t0 = fv_monotonic_seconds();
    fv_error e;
    fv_error_clear(&e);
    fv_case c;
    fv_mesh m;
    fv_solver *s = NULL;
    fv_results r;
    double *xyz = NULL;
    int status = 1, have_case = 0, have_mesh = 0, have_res = 0, bad_input = 1;
    memset(&r, 0, sizeof r);

    if (fv_case_load_file(o.case_path, &c, &e) != FV_OK)
        goto fail;
    have_case = 1;
    if (c.n_load_cases > 0) {
        status = cli_solve_load_cases(&o, &c);
        goto done;
    }
    char warn[256];
    if (fv_mach_warning(c.flow.mach, "flow.mach", warn, sizeof warn))
        fprintf(stderr, "flexvlm solve: warning: %s\n", warn);
    if (check_outputs(&o, &c, &e))
        goto fail;
    if (fv_mesh_build_validated(&c, &m, &e) != FV_OK)
        goto fail;
    have_mesh = 1;
    if (o.nodes_path) {
        xyz = malloc(3 * (size_t)m.n_nodes * sizeof *xyz);
        if (!xyz) {
            fv_fail(&e, FV_ERR_NOMEM, "node coordinates");
            goto fail;
        }
        if (fv_read_nodes(o.nodes_path, m.n_nodes, xyz, &e) != FV_OK)
            goto fail;
    }
    bad_input = 0;
    if (fv_solver_create_validated(&c, &m, &s, &e) != FV_OK)
        goto fail;
    if (fv_solver_results_alloc(s, &r, &e) != FV_OK)
        goto fail;
    have_res = 1;
    fv_trim_result tr;
    memset(&tr, 0, sizeof tr);
    if (c.trim.kind != FV_TRIM_NONE) {
        double target;
        if (fv_trim_target(&c, &target, &e) != FV_OK ||
            fv_trim_solve(&c.trim, target, fv_aero_solver_fn, s, xyz, &c.flow, c.flow.alpha_deg, 0, 0, &r, &tr,
                          &e) != FV_OK)
            goto fail;
    } else if (fv_solver_solve(s, xyz, NULL, &r, &e) != FV_OK) {
        goto fail;
    }
    fv_solver_stats st;
    fv_solver_get_stats(s, &st);
    if (!o.quiet) {
        print_summary(&c, &m, xyz, &r, &st, &o, fv_monotonic_seconds() - t0);
        if (c.trim.kind != FV_TRIM_NONE)
            printf("  trim      alpha_trim %.6f deg for lift %.6g N (target %.6g N, %d secant steps, %d flow-only "
                   "solves, %ld factorisation)\n", tr.alpha_deg, tr.lift, tr.target, tr.iterations, tr.evaluations,
                   st.n_factorise);
    }
    if (write_outputs(&o, &c, &m, xyz, &r, &e) == 0) {
        status = 0;
        goto done;
    }

fail: {
    char line[1400];
    fprintf(stderr, "%s (%s)\n", fva_format_error("flexvlm solve", NULL, e.msg, line, sizeof line), fv_code_name(e.code));
    status = bad_input ? 2 : 1;
}
done:
    if (have_res)
        fv_results_free(&r);
    if (s)
        fv_solver_destroy(s);
    free(xyz);
    if (have_mesh)
        fv_mesh_free(&m);
    if (have_case)
        fv_case_free(&c);
    return status;
}
