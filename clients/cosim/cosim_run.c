/* One run of a structural client (see cosim.h). The aerodynamics go through
 * the service link (cosim_link.h), which remembers the last loads so each
 * published iteration carries its span loading for the monitor, and
 * survives the loss of its server. With --flutter the converged state goes
 * on to the flutter analysis of the library with the link's loads and
 * Q(k) in place of the in-process ones. */
#include "flexvlm_intree/validated.h"
#include "cosim.h"
#include "cosim_flutter_monitor.h"
#include "cosim_link.h"
#include "flutter_deliver.h"
#include "flutter_say.h"
#include "gust_write.h"
#include "load_case_expand.h"
#include "load_case_report.h"
#include "report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    fv_iteration_log log;
    fv_vtk_series *vtk;
    fv_checkpoint checkpoint;    /* path NULL = none */
    fvcosim_link *link;
    const char *case_name;
    int quiet;
    FILE *say;               /* human-readable lines: stdout, or stderr when --json - takes stdout */
    int publish_failed;          /* reported once; the run goes on without the monitor */
    int checkpointed;            /* last increment written to the checkpoint, 0 = none */
    const char *program;
} run_ctx;

static void on_iteration(void *ctx, const fv_iteration_info *it)
{
    run_ctx *r = ctx;
    fv_iteration_log_append(&r->log, it);
    const fv_results *res = r->link->last;
    fvc_iteration m = {.case_handle = r->link->ci.handle,
                       .case_name = r->case_name,
                       .increment = it->increment,
                       .n_increments = it->n_increments,
                       .iteration = it->iteration,
                       .residual = it->increment == 0 ? NAN : it->residual,
                       .CL = it->CL,
                       .CDi = it->CDi,
                       .tip_deflection = it->tip[2],
                       .solve_time = it->t_aero + it->t_struct,
                       .path = it->path,
                       .krylov_iterations = it->krylov_iterations,
                       .converged = it->converged,
                       .n_strips = res ? res->n_strips : 0,
                       .strip_y = res ? res->strip_y : NULL,
                       .strip_load = res ? res->strip_load : NULL};
    fv_error err;
    if (fvc_publish_iteration(r->link->client, &m, &err) != FV_OK && !r->publish_failed) {
        r->publish_failed = 1;
        fprintf(stderr, "%s: warning: monitor topic: %s\n", r->program, err.msg);
    }
    if (r->quiet)
        return;
    char path[48];
    fva_path_text(it->path, it->krylov_iterations, path, sizeof path);
    if (it->increment == 0)
        fprintf(r->say, "rigid          CL %.6f  lift %.5g N  CDi %.6f  (aero %.1f ms)\n", it->CL, it->lift, it->CDi,
               1e3 * it->t_aero);
    else
        fprintf(r->say, "inc %d/%d it %3d  residual %.3e m (rel %.2e)  CL %.6f  tip dz %+.6f m  aero %.1f ms  "
               "structure %.1f ms  %s%s\n",
               it->increment, it->n_increments, it->iteration, it->residual, it->rel_residual, it->CL, it->tip[2],
               1e3 * it->t_aero, 1e3 * it->t_struct, path, it->converged ? "  converged" : "");
    fflush(r->say);
}

static int on_increment(void *ctx, const fv_increment_info *inc, fv_error *err)
{
    run_ctx *r = ctx;
    int rc = r->vtk ? fv_vtk_series_hook(r->vtk, inc, err) : FV_OK;
    if (rc == FV_OK && r->checkpoint.path)
        rc = fv_coupled_checkpoint_hook(&r->checkpoint, inc, err);
    if (rc == FV_OK && r->checkpoint.path && inc->increment > 0 && inc->converged)
        r->checkpointed = inc->increment;
    return rc;
}

static void print_summary(FILE *say, const fv_case *c, const fv_mesh *m, const char *model,
                          const fv_coupled_result *res, const fvcosim_link *l)
{
    fprintf(say, "\ncase %s (%s, %s, via flexvlm-server): %s, %d increment(s), %d iterations\n", c->name, model,
            fv_accel_name(c->coupling.acceleration), res->converged ? "converged" : "NOT converged",
            res->n_increments, res->total_iterations);
    fva_print_coupled_result(say, res, 0.5 * c->b_ref);
    fva_print_section_roots(say, c, m, res);
    if (l->moves)
        fprintf(say, "  server died: moved %d time(s), last from %s to %s (case re-opened, run continued)\n",
                l->moves, l->moved_from, l->client ? fvc_server_id(l->client) : "?");
    if (l->restarts)
        fprintf(say, "  server restarted: case re-opened %d time(s) on %s\n", l->restarts,
                l->client ? fvc_server_id(l->client) : "?");
}

/* Standard output belongs to the JSON when --json is "-": every other line
 * goes to standard error then, so that the output can be piped to a JSON
 * reader. */
static FILE *say_stream(const fvcosim_args *a)
{
    return a->json_path && !strcmp(a->json_path, "-") ? stderr : stdout;
}

/* Output paths, checked before anything is computed or connected: the
 * folder made and writable, every file of the run writable, none of them
 * the case nor another of them (fv_output_plan_check); fw (may be NULL):
 * the flutter outputs of --flutter. */
static int check_outputs(const fvcosim_args *a, const fv_case *c, fvfl_flutter_outputs *fw, char *fl_buf,
                         char *json_buf, char *cp_buf, size_t n, const char **json_path, fv_checkpoint *cp,
                         fv_error *err)
{
    *json_path = a->json_path;
    if (!*json_path && a->out_dir) {
        snprintf(json_buf, n, "%s/%s_coupled.json", a->out_dir, c->name);
        *json_path = json_buf;
    }
    cp->case_name = c->name;
    cp->path = a->checkpoint;
    if (!a->checkpoint && a->out_dir) {
        snprintf(cp_buf, n, "%s/%s.checkpoint.json", a->out_dir, c->name);
        cp->path = cp_buf;
    }
    if (a->resume && !cp->path)
        return fv_fail(err, FV_ERR_INVALID, "--resume needs --checkpoint FILE or --out DIR");
    const char *inputs[] = {a->case_path, NULL};
    fv_output_plan p;
    fv_output_plan_init(&p);
    int rc = a->out_dir ? fva_plan_coupled_out(&p, a->out_dir, c->name, err) : FV_OK;
    if (!rc)
        rc = fv_output_plan_add(&p, a->json_path ? "--json" : "--out", *json_path, err);
    if (!rc)
        rc = fv_output_plan_add(&p, a->checkpoint ? "--checkpoint" : "--out", cp->path, err);
    if (!rc && fw)
        rc = fvfl_flutter_plan_outputs(fw, c, &p, fl_buf, n, err);
    char gust_json[4200];
    if (!rc && a->gust && a->out_dir) { /* --gust's files: those of `flexvlm gust --out DIR` and its JSON */
        snprintf(gust_json, sizeof gust_json, "%s/%s_gust.json", a->out_dir, c->name);
        rc = fvfl_gust_plan_outputs(&p, a->out_dir, c, err);
        if (!rc)
            rc = fv_output_plan_add(&p, "--out", gust_json, err);
    }
    if (!rc)
        rc = fv_output_plan_check(&p, inputs, err);
    fv_output_plan_free(&p);
    return rc;
}

/* After SIGINT/SIGTERM: where the run stands and how to go on. */
static void print_interrupted(const fvcosim_args *a, const fvcosim_structure *s, const run_ctx *ctx, int sig,
                              int n_increments)
{
    FILE *say = say_stream(a);
    fprintf(say, "\n%s: interrupted by %s\n", s->program, fvcosim_signal_name(sig));
    if (ctx->checkpointed > 0)
        fprintf(say, "  checkpoint %s holds increment %d/%d\n  resume with: %s %s%s%s --checkpoint %s --resume"
               " (and this run's other options)\n",
               ctx->checkpoint.path, ctx->checkpointed, n_increments, s->program, a->case_path,
               a->out_dir ? " --out " : "", a->out_dir ? a->out_dir : "", ctx->checkpoint.path);
    else if (ctx->checkpoint.path)
        fprintf(say, "  no increment had converged: nothing to resume, run again\n");
    else
        fprintf(say, "  no checkpoint was kept (give --out DIR or --checkpoint FILE to be able to resume)\n");
    fflush(say);
}

/* --flutter after the converged equilibrium: the case's flutter analyses
 * (flutter_analysis.h) with the link's loads and Q(k), the client's own
 * structure (the converged one for the deformed analysis, fresh ones for
 * the others) and the outputs of `flexvlm flutter --out DIR`. A resumed run
 * does not hand its equilibrium over: its structure took another path to
 * the state, so the analysis solves the equilibrium again from the
 * undeformed wing, bit for bit the in-process one. An analysis that solves
 * equilibria itself (matched, or after a resume) gets the case opened
 * afresh on the server: the steady solver's answers depend on its history
 * (a Krylov re-solve starts from the factorisation it holds), and the
 * in-process analysis starts with a fresh solver. Every sweep goes out on
 * the monitor topic as it runs (cosim_flutter_monitor.h). */
static int run_flutter(const fvcosim_args *a, const fvcosim_structure *s, const fv_case *c, const fv_mesh *m,
                       fv_structure_solver *st, const fv_coupled_result *res, fvcosim_link *link,
                       const fvfl_flutter_outputs *w, fv_error *err)
{
    fv_flutter_equilibrium eq = {.st = st, .xyz = res->xyz, .CL = res->CL};
    memcpy(eq.tip, res->tip_displacement, sizeof eq.tip);
    fv_flutter_analysis_opts fo = {.quiet = a->quiet, .say = fvfl_say_stderr, .structure_modes = s->modes, .aero_fn = fvcosim_link_aero, .aero_ctx = link,
                              .gaf_fn = fvcosim_link_gaf, .gaf_ctx = link, .make_structure = s->create,
                              .structure_ctx = s->ctx, .equilibrium = a->resume ? NULL : &eq};
    fvcosim_flutter_monitor fm;
    fvcosim_flutter_monitor_init(&fm, link, c, s->program);
    fo.progress = fvcosim_flutter_monitor_progress;
    fo.progress_ctx = &fm;
    if ((c->flutter.matched || !fo.equilibrium) && (c->flutter.deformed || c->flutter.matched)) {
        int rc = fvcosim_link_reopen(link, err);
        if (rc)
            return rc;
    }
    if (!a->quiet)
        fprintf(say_stream(a), "\nflutter (%s, Q(k) from server %s)\n",
                c->flutter.aero == FV_FLUTTER_AERO_DLM ? "dlm" : "strip", fvc_server_id(link->client));
    fv_flutter_analysis main_run, und;
    int have_und = 0;
    int rc = fv_flutter_analysis_case_run(c, m, &fo, &main_run, &und, &have_und, err);
    if (rc == FV_OK)
        fvcosim_flutter_monitor_results(&fm, &main_run.res, have_und ? &und.res : NULL);
    if (rc == FV_OK)
        rc = fvfl_flutter_deliver(w, c, m, &main_run, have_und ? &und : NULL, err);
    fv_flutter_analysis_free(&main_run);
    fv_flutter_analysis_free(&und);
    return rc;
}

/* --gust after the converged equilibrium: the gust analysis of
 * gust_analysis.h with the link's loads (its own static equilibrium, the
 * same iterations as `flexvlm gust` in process) and the link's gust table
 * (fvcosim_link_gust: Q, Q_g and the section-load rows from the server), the
 * client's own structure, then what `flexvlm gust --out DIR` writes (its
 * summary, CSV tables and plots, DIR/<case>_gust.json). */
static int run_gust(const fvcosim_args *a, const fvcosim_structure *s, const fv_case *c, const fv_mesh *m,
                    fvcosim_link *link, fv_error *err)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s_gust.json", a->out_dir, c->name);
    fv_gust_analysis_opts go = {.quiet = a->quiet, .say = fvfl_say_stderr, .structure_modes = s->modes, .label = c->gust.deformed ? "deformed " : "",
                           .aero_fn = fvcosim_link_aero, .aero_ctx = link, .table_fn = fvcosim_link_gust,
                           .table_ctx = link, .make_structure = s->create, .structure_ctx = s->ctx,
                           .progress = fvcosim_flutter_monitor_progress};
    fvcosim_flutter_monitor fm;
    fvcosim_gust_monitor_init(&fm, link, c, s->program);
    go.progress_ctx = &fm;
    const char *gaf_aero = link->gaf_aero;
    link->gaf_aero = link->gaf.aero = c->gust.aero == FV_FLUTTER_AERO_DLM ? "dlm" : "strip";
    /* the analysis solves its own static equilibrium: on a freshly opened
     * case, so the server starts it from the state an in-process run starts
     * from (the same loads bit for bit) */
    int rc = fvcosim_link_reopen(link, err);
    if (rc)
        return rc;
    if (!a->quiet)
        fprintf(say_stream(a), "\ngust (%s, table from server %s)\n", link->gaf_aero, fvc_server_id(link->client));
    fv_gust_analysis g, und;
    memset(&g, 0, sizeof g);
    memset(&und, 0, sizeof und);
    int have_und = 0;
    rc = fv_gust_analysis_run(c, m, c->gust.deformed, &go, &g, err);
    if (rc == FV_OK)
        fvcosim_gust_monitor_done(&fm, 0, fv_gust_analysis_n_steps(c), g.n_modes);
    if (rc == FV_OK && c->gust.compare && c->gust.deformed) {
        go.label = "undeformed ";
        rc = fv_gust_analysis_run(c, m, 0, &go, &und, err);
        have_und = rc == FV_OK;
        if (have_und)
            fvcosim_gust_monitor_done(&fm, 1, fv_gust_analysis_n_steps(c), und.n_modes);
    }
    fvfl_gust_outputs w = {.out_dir = a->out_dir, .json_path = path, .gnuplot = a->gnuplot ? a->gnuplot : "gnuplot",
                             .quiet = a->quiet, .program = s->program};
    if (rc == FV_OK)
        rc = fvfl_gust_deliver(&w, say_stream(a), c, &g, have_und ? &und : NULL, err);
    link->gaf_aero = link->gaf.aero = gaf_aero;
    fv_gust_analysis_free(&g);
    fv_gust_analysis_free(&und);
    return rc;
}

/* The state of one run_case: what it computed and what it must free. */
typedef struct {
    fvcosim_args a;              /* the run's arguments (a load case: its own outputs) */
    const fvcosim_structure *s;
    fvcosim_link *link;
    fv_case *c;
    fv_load_case_outcome *outcome;  /* NULL: not a load case */
    fv_mesh m;
    fv_structure_solver st;
    fv_coupled_result res;
    run_ctx ctx;
    fvfl_flutter_outputs fw;
    const char *json_path;
    char json_buf[4096], cp_buf[4096], fl_json_buf[4096];
    double *start_xyz;
    int start_increment;
    int ran;                     /* fv_coupled_run was called: res holds its state */
    int bad_case;                /* the failure is the case's or the arguments' fault: exit 2 */
    fv_error err;
} one_run;

static void one_run_init(one_run *r, const fvcosim_args *a, const fvcosim_structure *s, fvcosim_link *link, fv_case *c,
                         fv_load_case_outcome *outcome)
{
    memset(r, 0, sizeof *r);
    fv_error_clear(&r->err);
    r->ctx.quiet = a->quiet;
    r->ctx.say = say_stream(a);
    r->ctx.link = link;
    r->ctx.program = s->program;
    r->fw = (fvfl_flutter_outputs){.out_dir = a->out_dir, .gnuplot = a->gnuplot ? a->gnuplot : "gnuplot",
                                     .quiet = a->quiet, .stdout_taken = say_stream(a) != stdout};
    r->json_path = a->json_path;
    r->a = *a;
    r->s = s;
    r->link = link;
    r->c = c;
    r->outcome = outcome;
    if (outcome) {
        /* A load case: its summary into DIR (or the current folder) under
         * its own name; --json is the load-case table. */
        r->a.json_path = NULL;
        r->a.out_dir = a->out_dir ? a->out_dir : ".";
    }
}

/* The checkpoint is input: read and checked against this case before a
 * server is contacted; a corrupt or mismatched one is bad input. */
static int read_resume(one_run *r)
{
    const fv_case *c = r->c;
    const char *path = r->ctx.checkpoint.path;
    r->start_xyz = malloc(sizeof(double) * 3 * (size_t)r->m.n_nodes);
    int rc = r->start_xyz ? fv_coupled_checkpoint_read(path, c->name, c->coupling.increments, r->m.n_nodes,
                                                       &r->start_increment, r->start_xyz, &r->err)
                          : fv_fail(&r->err, FV_ERR_NOMEM, "resume: out of memory");
    if (!rc)
        rc = fv_coupled_checkpoint_check(path, &r->m, r->start_xyz, &r->err);
    if (!rc && r->start_increment == c->coupling.increments)
        rc = fv_fail(&r->err, FV_ERR_INVALID, "%s: all %d increments are done already", path, r->start_increment);
    r->bad_case = rc != FV_OK && rc != FV_ERR_NOMEM;
    if (!rc)
        fprintf(r->ctx.say, "resuming after increment %d/%d from %s\n", r->start_increment, c->coupling.increments,
                path);
    return rc;
}

/* Outputs checked, the mesh, the structure and, with --resume, the
 * checkpoint: everything before the server is contacted. */
static int prepare(one_run *r, const fvcosim_args *a)
{
    int rc = check_outputs(&r->a, r->c, !r->outcome && a->flutter ? &r->fw : NULL, r->fl_json_buf, r->json_buf,
                           r->cp_buf, sizeof r->json_buf, &r->json_path, &r->ctx.checkpoint, &r->err);
    r->bad_case = rc != FV_OK;
    if (!a->out_dir && r->outcome) {
        r->a.out_dir = NULL; /* no VTK series nor checkpoints without --out */
        r->ctx.checkpoint.path = NULL;
    }
    if (!rc)
        rc = fv_mesh_build_validated(r->c, &r->m, &r->err);
    if (!rc) {
        rc = r->s->create(r->s->ctx, r->c, &r->m, &r->st, &r->err);
        /* a structure the case describes wrongly (a model file, set or unit) is bad input */
        r->bad_case = rc && fva_exit_status_of(rc) == FVA_EXIT_USAGE;
    }
    if (!rc && a->resume)
        rc = read_resume(r);
    return rc;
}

/* The link set up for this case (its client options the first time). */
static void link_prepare(one_run *r, const fvcosim_args *a, const char *text)
{
    fvcosim_link *link = r->link;
    if (!link->client) {
        fvc_options_init(&link->copts);
        link->copts.name = a->name ? a->name : r->s->program;
        link->copts.domain_id = a->domain_id;
        link->copts.server = a->server;
        if (a->connect_timeout > 0)
            link->copts.connect_timeout = a->connect_timeout;
    }
    link->call = (fvc_call){.timeout = a->call_timeout > 0 ? a->call_timeout : 30.0, .retries = 2};
    link->gaf_call = (fvc_call){.timeout = 20.0 * link->call.timeout, .retries = 2};
    link->case_json = text;
    link->mesh = &r->m;
    link->last = NULL;
    link->gaf_aero = r->c->flutter.aero == FV_FLUTTER_AERO_DLM ? "dlm" : "strip";
}

/* Connected, the VTK series opened, and the coupled run with its summary. */
static int equilibrium(one_run *r, const fvcosim_args *a)
{
    const fv_case *c = r->c;
    int rc = fvcosim_link_open(r->link, &r->err);
    if (!rc && !a->quiet)
        fprintf(r->ctx.say, "connected to server %s\n", fvc_server_id(r->link->client));
    if (!rc && r->a.out_dir)
        rc = fv_vtk_series_create(r->a.out_dir, c->name, &r->ctx.vtk, &r->err);
    if (rc)
        return rc;
    r->ctx.case_name = c->name;
    fv_coupled_hooks hooks = {.on_iteration = on_iteration, .iteration_ctx = &r->ctx, .on_increment = on_increment,
                              .increment_ctx = &r->ctx, .start_increment = r->start_increment,
                              .start_xyz = r->start_xyz};
    rc = fv_coupled_run(c, &r->m, fvcosim_link_aero, r->link, &r->st, &hooks, &r->res, &r->err);
    r->ran = 1;
    print_summary(r->ctx.say, c, &r->m, r->s->model_name, &r->res, r->link);
    if (r->s->summary)
        r->s->summary(r->s->ctx, &r->st, r->ctx.say);
    return rc;
}

/* The exit status of the coupled run that returned rc, its failure or
 * interruption reported. */
static int run_status(one_run *r, const fvcosim_args *a, int rc)
{
    const char *program = r->s->program;
    int status = rc == FV_OK ? 0 : r->bad_case ? 2 : 1;
    int sig = rc ? fvcosim_signal() : 0;
    if (sig) {
        status = 128 + sig;
        if (r->outcome) {
            fprintf(r->ctx.say, "\n%s: interrupted by %s in load case %s: the load cases after it did not run and\n"
                    "  no table was written (a run with load_cases cannot be resumed: run it again)\n",
                    program, fvcosim_signal_name(sig), r->outcome->name);
            fflush(r->ctx.say);
        } else {
            print_interrupted(a, r->s, &r->ctx, sig, r->c->coupling.increments);
        }
    } else if (rc) {
        fva_error(program, r->outcome ? r->c->name : a->case_path, r->err.msg);
    }
    return status;
}

/* What the run leaves behind after fv_coupled_run returned rc: the load
 * case's outcome, the summary JSON, the section loads and the series.
 * Returns the status, 1 when one of them failed. */
static int deliver(one_run *r, const fvcosim_args *a, int rc, int status)
{
    const fv_case *c = r->c;
    const char *program = r->s->program;
    if (r->ran && r->outcome)
        r->outcome->factorisations = r->res.timing.factorisations;
    if (rc == FV_OK && r->outcome) {
        if (fv_coupled_load_case_outcome(r->outcome, c, &r->m, &r->res, &r->err) != FV_OK) {
            fva_error(program, c->name, r->err.msg);
            status = 1;
        }
    }
    if (r->ran && r->json_path) {
        fv_error werr;
        if (fv_coupled_write_json(r->json_path, c, &r->m, &r->res, &r->ctx.log, rc ? r->err.msg : NULL, &werr) !=
            FV_OK) {
            fprintf(stderr, "%s: %s\n", program, werr.msg);
            status = 1;
        } else if (!a->quiet && strcmp(r->json_path, "-")) {
            fprintf(r->ctx.say, "  wrote %s\n", r->json_path);
        }
    }
    if (r->ran && a->out_dir &&
        fva_write_section_outputs(program, a->out_dir, c, &r->m, &r->res, a->quiet || r->ctx.say != stdout))
        status = 1;
    if (r->ran && r->ctx.vtk && !a->quiet)
        fprintf(r->ctx.say, "  wrote %s/%s.pvd (%d files)\n", r->a.out_dir, c->name, fv_vtk_series_count(r->ctx.vtk));
    return status;
}

/* The status of the --flutter or --gust analysis (what) that returned rc
 * after a converged run with status 0. */
static int analysis_status(const one_run *r, const fvcosim_args *a, const char *what, int rc)
{
    int sig = rc ? fvcosim_signal() : 0;
    if (sig) {
        fprintf(r->ctx.say, "\n%s: interrupted by %s during the %s analysis\n", r->s->program,
                fvcosim_signal_name(sig), what);
        return 128 + sig;
    }
    if (rc) {
        fva_error(r->s->program, a->case_path, r->err.msg);
        return fva_exit_status_of(rc);
    }
    return 0;
}

/* --flutter and --gust after a run that converged with status 0. */
static int analyses(one_run *r, const fvcosim_args *a, int rc, int status)
{
    if (r->ran && rc == FV_OK && status == 0 && a->flutter && !r->outcome) {
        if (!r->res.converged)
            rc = fv_fail(&r->err, FV_ERR_CONVERGENCE, "flutter: the static equilibrium did not converge");
        else
            rc = run_flutter(a, r->s, r->c, &r->m, &r->st, &r->res, r->link, &r->fw, &r->err);
        status = analysis_status(r, a, "flutter", rc);
    }
    if (r->ran && rc == FV_OK && status == 0 && a->gust && !r->outcome) {
        rc = r->res.converged ? run_gust(a, r->s, r->c, &r->m, r->link, &r->err)
                              : fv_fail(&r->err, FV_ERR_CONVERGENCE, "gust: the static equilibrium did not converge");
        status = analysis_status(r, a, "gust", rc);
    }
    return status;
}

static void one_run_free(one_run *r)
{
    fvcosim_link_close_case(r->link);
    r->link->mesh = NULL;
    r->link->last = NULL;
    fv_coupled_result_free(&r->res);
    fv_iteration_log_free(&r->ctx.log);
    fv_vtk_series_destroy(r->ctx.vtk);
    if (r->st.destroy)
        r->st.destroy(r->st.ctx);
    fv_mesh_free(&r->m);
    free(r->start_xyz);
}

/* One coupled run of case c (text: its JSON, sent to the server) on the
 * link's server, connecting first if the link has no client yet. outcome
 * (may be NULL): filled when the run converged. Returns the exit status. */
static int run_case(const fvcosim_args *a, const fvcosim_structure *s, fvcosim_link *link, const char *text, fv_case *c,
                    fv_load_case_outcome *outcome)
{
    one_run run;
    one_run *r = &run;
    one_run_init(r, a, s, link, c, outcome);
    int rc = prepare(r, a);
    link_prepare(r, a, text);
    if (!rc)
        rc = equilibrium(r, a);
    int status = run_status(r, a, rc);
    status = deliver(r, a, rc, status);
    status = analyses(r, a, rc, status);
    one_run_free(r);
    return status;
}

/* Every load case as a run of its own case (fv_load_case_json: what the
 * server opens), one after the other on one connection, then the table and
 * the envelope. */
static int run_load_cases(const fvcosim_args *a, const fvcosim_structure *s, fvcosim_link *link, const char *text,
                          const fv_case *c)
{
    fv_error err;
    const int n = c->n_load_cases;
    if (a->resume || a->checkpoint) {
        fva_error(s->program, a->case_path,
                  a->resume ? "--resume: not with load_cases (run the load case's own case to resume it)"
                            : "--checkpoint: not with load_cases (with --out every load case keeps DIR/<its case>.checkpoint.json)");
        return 2;
    }
    fv_load_case_outcome *out = calloc((size_t)n, sizeof *out);
    char **texts = calloc((size_t)n, sizeof *texts);
    fva_load_case_files files = {.dir = a->out_dir, .case_name = c->name, .json_path = a->json_path, .csv = 1};
    const char *inputs[] = {a->case_path, NULL};
    int rc = out && texts ? FV_OK : fv_fail(&err, FV_ERR_NOMEM, "load cases");
    for (int k = 0; k < n && !rc; k++) {
        fv_case ck;
        rc = fv_load_case_case(text, c, k, &ck, &texts[k], &err);
        if (!rc) {
            fva_load_case_begin(s->program, c, k, &ck, &out[k]);
            fv_case_free(&ck);
        }
    }
    /* All the load cases' files and the tables together: the table JSON is
     * none of the per-case files (each load case checks its own again). */
    fv_output_plan plan;
    fv_output_plan_init(&plan);
    for (int k = 0; k < n && !rc; k++) {
        char path[4200];
        snprintf(path, sizeof path, "%s/%s_coupled.json", a->out_dir ? a->out_dir : ".", out[k].case_name);
        rc = fv_output_plan_add(&plan, "--out", path, &err);
        snprintf(path, sizeof path, "%s/%s.checkpoint.json", a->out_dir ? a->out_dir : ".", out[k].case_name);
        if (!rc && a->out_dir)
            rc = fv_output_plan_add(&plan, "--out", path, &err);
        if (!rc && a->out_dir)
            rc = fva_plan_coupled_out(&plan, a->out_dir, out[k].case_name, &err);
    }
    if (!rc)
        rc = fva_load_case_files_plan(&files, &plan, &err);
    if (!rc)
        rc = fv_output_plan_check(&plan, inputs, &err);
    fv_output_plan_free(&plan);
    int status = 0;
    if (rc) {
        fva_error(s->program, a->case_path, err.msg);
        status = 2;
    }
    for (int k = 0; k < n && !status; k++) {
        fv_case ck;
        if (fva_load_case_coupled(text, c, k, a->case_path, &a->overrides, &ck, &err) != FV_OK) {
            fva_error(s->program, out[k].case_name, err.msg);
            status = 2;
            break;
        }
        if (!a->quiet)
            fprintf(say_stream(a), "\n=== load case %d/%d: %s (%s)\n", k + 1, n, c->load_cases[k].name, ck.name);
        int st = run_case(a, s, link, texts[k], &ck, &out[k]);
        fv_case_free(&ck);
        if (st >= 128 || st == 2) {
            status = st; /* interrupted, or a usage error every case would repeat */
            break;
        }
    }
    if (status < 128 && status != 2) {
        fv_envelope env;
        fv_envelope_compute(out, n, &env);
        fva_print_load_cases(say_stream(a), out, n, &env, "via the server");
        if (fva_load_case_files_write(&files, out, n, &env, &err) != FV_OK) {
            fva_error(s->program, NULL, err.msg);
            status = 1;
        }
        if (env.n_ok < n)
            status = 1;
    }
    for (int k = 0; texts && k < n; k++)
        free(texts[k]);
    free(texts);
    free(out);
    return status;
}

int fvcosim_run(const fvcosim_args *a, const fvcosim_structure *s)
{
    fvcosim_catch_signals();
    fv_error err;
    fv_error_clear(&err);
    fv_case c;
    fv_case_init(&c);
    fvcosim_link link;
    memset(&link, 0, sizeof link);
    link.program = s->program;
    link.reconnect_timeout = a->reconnect_timeout;
    link.stop = fvcosim_signal;
    link.stop_name = fvcosim_signal_name;
    char *text = NULL;
    int rc = fv_read_text_file(a->case_path, (size_t)64 << 20, &text, &err);
    if (!rc)
        rc = fv_case_parse_json(text, &c, &err);
    if (!rc) /* files the case names (structure.input) are relative to its folder */
        rc = fv_case_set_base_dir(&c, a->case_path, &err);
    if (!rc)
        rc = fva_coupling_apply(&a->overrides, &c, &err);
    char warn[256];
    if (!rc && fv_mach_warning(c.flow.mach, "flow.mach", warn, sizeof warn) && c.n_load_cases == 0)
        fprintf(stderr, "%s: warning: %s\n", s->program, warn);
    if (!rc && (!c.has_structure || c.structure.model != s->model))
        rc = fv_fail(&err, FV_ERR_INVALID, "structure.model: %s needs \"%s\"", s->program, s->model_name);
    if (!rc && a->gust && !c.has_gust)
        rc = fv_fail(&err, FV_ERR_INVALID, "gust: --gust needs the case's gust object (docs/GUST.md)");
    if (!rc && a->gust && (!c.has_structure || c.structure.model != FV_STRUCT_BEAM))
        rc = fv_fail(&err, FV_ERR_INVALID, "--gust: the force summation needs the beam's mass matrix: structure.model "
                                           "must be \"beam\" (flexvlm-beam)");
    if (!rc && a->gust && (c.n_load_cases > 0 || !a->out_dir))
        rc = fv_fail(&err, FV_ERR_INVALID, "--gust: %s", a->out_dir ? "not with load_cases (run the gust case on its own)"
                                                                   : "needs --out DIR (DIR/<case>_gust.json)");
    if (!rc && a->flutter && !c.has_flutter)
        rc = fv_fail(&err, FV_ERR_INVALID, "flutter: --flutter needs the case's flutter object (docs/FLUTTER.md)");
    if (!rc && a->flutter && c.n_load_cases > 0)
        rc = fv_fail(&err, FV_ERR_INVALID, "--flutter: not with load_cases (run the flutter case on its own)");
    int status;
    if (rc) {
        fva_error(s->program, a->case_path, err.msg);
        status = 2;
    } else if (c.n_load_cases > 0) {
        status = run_load_cases(a, s, &link, text, &c);
    } else {
        status = run_case(a, s, &link, text, &c, NULL);
    }
    fvcosim_link_close(&link);
    fv_case_free(&c);
    free(text);
    return status;
}
