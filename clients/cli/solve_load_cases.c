/* `flexvlm solve` of a case with load_cases. Each load case is run as its
 * own case (fv_load_case_json: the case file with the load case's flow and
 * trim), so its files are those `flexvlm solve` of that file writes. The
 * rigid load cases of one Mach number differ only in the right-hand side
 * (speed, density, alpha): they share one solver, whose one factorisation
 * serves them all as flow-only re-solves; a Mach number changes the
 * compressible lattice and gets a solver (a factorisation) of its own. The
 * groups run in the order of their first load case, every solver starting
 * fresh, so each load case gets the bits of a separate run. */
#include "flexvlm_intree/validated.h"
#include "solve.h"
#include "load_case_expand.h"
#include "load_case_report.h"
#include "report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const cli_solve_options *o;
    const fv_mesh *m;
    const double *xyz;          /* --nodes, NULL = the mesh */
    double tip_dz;              /* of xyz against the mesh */
} run_env;

static int solve_one(const run_env *env, fv_solver *s, const fv_case *ck, fv_results *r, fv_load_case_outcome *out,
                     fv_error *e)
{
    int rc;
    if (ck->trim.kind != FV_TRIM_NONE) {
        double target;
        fv_trim_result tr;
        rc = fv_trim_target(ck, &target, e);
        if (!rc)
            rc = fv_trim_solve(&ck->trim, target, fv_aero_solver_fn, s, env->xyz, &ck->flow, ck->flow.alpha_deg, 0, 0,
                               r, &tr, e);
    } else {
        rc = fv_solver_solve(s, env->xyz, &ck->flow, r, e);
    }
    if (!rc)
        rc = fv_load_case_outcome_set(out, ck, env->m, env->xyz, r, env->tip_dz, e);
    if (!rc && !env->o->no_files)
        rc = fv_write_all(env->o->out_dir ? env->o->out_dir : ".", ck, env->m, env->xyz, r, e);
    if (!rc && env->o->json_path == NULL && !env->o->quiet)
        printf("  %-20s alpha %9.5f deg  CL %.6f  lift %.6g N  nz %.4f  M %.4f\n", out->name, r->alpha_deg, r->CL,
               r->lift, r->nz, r->mach);
    return rc;
}

/* The load cases not yet done with the Mach number of load case g, in
 * order, on one fresh solver; done[k] set for each. Returns how many failed
 * (each reported). */
static int solve_group(const run_env *env, const fv_case *cases, int n, int g, char *done, fv_load_case_outcome *out)
{
    fv_error e;
    fv_error_clear(&e);
    fv_solver *s = NULL;
    fv_results r;
    memset(&r, 0, sizeof r);
    int failed = 0;
    int rc = fv_solver_create_validated(&cases[g], env->m, &s, &e);
    if (!rc)
        rc = fv_solver_results_alloc(s, &r, &e);
    for (int k = g; k < n; k++) {
        if (done[k] || cases[k].flow.mach != cases[g].flow.mach)
            continue;
        done[k] = 1;
        if (!rc) {
            fv_error ek;
            fv_solver_stats before, after;
            fv_solver_get_stats(s, &before);
            int rck = solve_one(env, s, &cases[k], &r, &out[k], &ek);
            fv_solver_get_stats(s, &after);
            out[k].factorisations = (int)(after.n_factorise - before.n_factorise);
            if (rck != FV_OK) {
                fva_error("flexvlm solve", out[k].case_name, ek.msg);
                out[k].ok = 0;
                failed++;
            }
        } else {
            fva_error("flexvlm solve", out[k].case_name, e.msg);
            failed++;
        }
    }
    if (s) {
        fv_results_free(&r);
        fv_solver_destroy(s);
    }
    return failed;
}

/* The load cases' own cases, checked and their output files too. */
static int derive_cases(const cli_solve_options *o, const fv_case *c, const char *text, fv_case *cases,
                        fv_load_case_outcome *out, fv_output_plan *plan, fv_error *e)
{
    for (int k = 0; k < c->n_load_cases; k++) {
        int rc = fv_load_case_case(text, c, k, &cases[k], NULL, e);
        if (rc)
            return rc;
        fva_load_case_begin("flexvlm solve", c, k, &cases[k], &out[k]);
        if (!o->no_files && fv_output_plan_add_write_all(plan, "--out", o->out_dir, &cases[k], e) != FV_OK)
            return e->code;
    }
    return FV_OK;
}

int cli_solve_load_cases(const cli_solve_options *o, const fv_case *c)
{
    const int n = c->n_load_cases;
    fv_error e;
    fv_error_clear(&e);
    char *text = NULL;
    double *xyz = NULL;
    fv_case *cases = calloc((size_t)n, sizeof *cases);
    fv_load_case_outcome *out = calloc((size_t)n, sizeof *out);
    char *done = calloc((size_t)n, 1);
    fv_mesh m;
    memset(&m, 0, sizeof m);
    int status = 2, failed = 0;
    fva_load_case_files files = {.dir = o->out_dir, .case_name = c->name, .json_path = o->json_path,
                                 .csv = !o->no_files};
    const char *inputs[] = {o->case_path, o->nodes_path, NULL};

    int rc = cases && out && done ? fv_read_text_file(o->case_path, 0, &text, &e)
                                  : fv_fail(&e, FV_ERR_NOMEM, "load cases: out of memory");
    /* Every load case's files and the tables, checked together: no output
     * an input, no two the same file (a --json naming a per-case file). */
    fv_output_plan plan;
    fv_output_plan_init(&plan);
    if (!rc)
        rc = derive_cases(o, c, text, cases, out, &plan, &e);
    if (!rc)
        rc = fva_load_case_files_plan(&files, &plan, &e);
    if (!rc)
        rc = fv_output_plan_check(&plan, inputs, &e);
    fv_output_plan_free(&plan);
    if (!rc)
        rc = fv_mesh_build_validated(c, &m, &e);
    if (!rc && o->nodes_path) {
        xyz = malloc(3 * (size_t)m.n_nodes * sizeof *xyz);
        rc = xyz ? fv_read_nodes(o->nodes_path, m.n_nodes, xyz, &e) : fv_fail(&e, FV_ERR_NOMEM, "node coordinates");
    }
    if (rc) {
        fva_error("flexvlm solve", NULL, e.msg);
        goto done;
    }
    status = 1;
    run_env env = {.o = o, .m = &m, .xyz = xyz, .tip_dz = 0.0};
    if (xyz) {
        double tip[3];
        fv_coupled_tip_displacement(&m, m.xyz, xyz, tip);
        env.tip_dz = tip[2];
    }
    if (!o->quiet && !o->json_path)
        printf("flexvlm solve: %s (%s), %d load cases, %d panels\n", c->name, o->case_path, n, m.n_panels);
    for (int g = 0; g < n; g++)
        if (!done[g])
            failed += solve_group(&env, cases, n, g, done, out);
    fv_envelope envl;
    fv_envelope_compute(out, n, &envl);
    if (!o->quiet && !(o->json_path && !strcmp(o->json_path, "-")))
        fva_print_load_cases(stdout, out, n, &envl, "one per Mach number");
    if (fva_load_case_files_write(&files, out, n, &envl, &e) != FV_OK) {
        fva_error("flexvlm solve", NULL, e.msg);
        failed++;
    } else if (!o->quiet && files.csv && !o->json_path) {
        const char *dir = o->out_dir ? o->out_dir : ".";
        printf("  files     %s/%s_<load case>.* per load case, %s/%s_load_cases.csv, %s/%s_envelope.csv\n", dir,
               c->name, dir, c->name, dir, c->name);
    }
    status = failed ? 1 : 0;
done:
    if (cases)
        for (int k = 0; k < n; k++)
            fv_case_free(&cases[k]);
    free(cases);
    free(out);
    free(done);
    free(text);
    free(xyz);
    fv_mesh_free(&m);
    return status;
}
