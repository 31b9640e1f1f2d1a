/* One run of a structural client (see cosim.h). The aerodynamics go through
 * the service link (cosim_link.h), which remembers the last loads so each
 * published iteration carries its span loading for the monitor, and
 * survives the loss of its server. With --flutter the converged state goes
 * on to the flutter analysis of the library with the link's loads and
 * Q(k) in place of the in-process ones. */
#include "cosim.h"
#include "cosim_flutter_monitor.h"
#include "cosim_link.h"
#include "flutter_deliver.h"
#include "flutter_say.h"
#include "gust_write.h"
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

/* One coupled run of case c (text: its JSON, sent to the server) on the
 * link's server, connecting first if the link has no client yet. outcome
 * (may be NULL): filled when the run converged. Returns the exit status. */
static int run_case(const fvcosim_args *a, const fvcosim_structure *s, fvcosim_link *link, const char *text, fv_case *c,
                    fv_load_case_outcome *outcome)
{
    fv_error err;
    fv_error_clear(&err);
    fv_mesh m;
    memset(&m, 0, sizeof m);
    fv_structure_solver st;
    memset(&st, 0, sizeof st);
    fv_coupled_result res;
    memset(&res, 0, sizeof res);
    run_ctx ctx;
    memset(&ctx, 0, sizeof ctx);
    ctx.quiet = a->quiet;
    ctx.say = say_stream(a);
    ctx.link = link;
    ctx.program = s->program;
    char json_buf[4096], cp_buf[4096], fl_json_buf[4096];
    fvfl_flutter_outputs fw = {.out_dir = a->out_dir, .gnuplot = a->gnuplot ? a->gnuplot : "gnuplot",
                                 .quiet = a->quiet, .stdout_taken = say_stream(a) != stdout};
    double *start_xyz = NULL;
    int start_increment = 0;
    const char *json_path = a->json_path;
    int ran = 0;
    fvcosim_args ca = *a;
    if (outcome) {
        /* A load case: its summary into DIR (or the current folder) under
         * its own name; --json is the load-case table. */
        ca.json_path = NULL;
        ca.out_dir = a->out_dir ? a->out_dir : ".";
    }
    int rc = check_outputs(&ca, c, !outcome && a->flutter ? &fw : NULL, fl_json_buf, json_buf, cp_buf,
                           sizeof json_buf, &json_path, &ctx.checkpoint, &err);
    int bad_case = rc != FV_OK;
    if (!a->out_dir && outcome) {
        ca.out_dir = NULL; /* no VTK series nor checkpoints without --out */
        ctx.checkpoint.path = NULL;
    }
    if (!rc)
        rc = fv_mesh_build(c, &m, &err);
    if (!rc) {
        rc = s->create(s->ctx, c, &m, &st, &err);
        /* a structure the case describes wrongly (a model file, set or unit) is bad input */
        bad_case = rc && fva_exit_status_of(rc) == FVA_EXIT_USAGE;
    }
    /* The checkpoint is input: read and checked against this case before a
     * server is contacted; a corrupt or mismatched one is bad input. */
    if (!rc && a->resume) {
        start_xyz = malloc(sizeof(double) * 3 * (size_t)m.n_nodes);
        rc = start_xyz ? fv_coupled_checkpoint_read(ctx.checkpoint.path, c->name, c->coupling.increments, m.n_nodes,
                                                    &start_increment, start_xyz, &err)
                       : fv_fail(&err, FV_ERR_NOMEM, "resume: out of memory");
        if (!rc)
            rc = fv_coupled_checkpoint_check(ctx.checkpoint.path, &m, start_xyz, &err);
        if (!rc && start_increment == c->coupling.increments)
            rc = fv_fail(&err, FV_ERR_INVALID, "%s: all %d increments are done already", ctx.checkpoint.path,
                         start_increment);
        bad_case = rc != FV_OK && rc != FV_ERR_NOMEM;
        if (!rc)
            fprintf(ctx.say, "resuming after increment %d/%d from %s\n", start_increment, c->coupling.increments,
                    ctx.checkpoint.path);
    }
    if (!link->client) {
        fvc_options_init(&link->copts);
        link->copts.name = a->name ? a->name : s->program;
        link->copts.domain_id = a->domain_id;
        link->copts.server = a->server;
        if (a->connect_timeout > 0)
            link->copts.connect_timeout = a->connect_timeout;
    }
    link->call = (fvc_call){.timeout = a->call_timeout > 0 ? a->call_timeout : 30.0, .retries = 2};
    link->gaf_call = (fvc_call){.timeout = 20.0 * link->call.timeout, .retries = 2};
    link->case_json = text;
    link->mesh = &m;
    link->last = NULL;
    link->gaf_aero = c->flutter.aero == FV_FLUTTER_AERO_DLM ? "dlm" : "strip";
    if (!rc) {
        rc = fvcosim_link_open(link, &err);
        if (!rc && !a->quiet)
            fprintf(ctx.say, "connected to server %s\n", fvc_server_id(link->client));
    }
    if (!rc && ca.out_dir)
        rc = fv_vtk_series_create(ca.out_dir, c->name, &ctx.vtk, &err);
    if (!rc) {
        ctx.case_name = c->name;
        fv_coupled_hooks hooks = {.on_iteration = on_iteration, .iteration_ctx = &ctx, .on_increment = on_increment,
                                  .increment_ctx = &ctx, .start_increment = start_increment, .start_xyz = start_xyz};
        rc = fv_coupled_run(c, &m, fvcosim_link_aero, link, &st, &hooks, &res, &err);
        ran = 1;
        print_summary(ctx.say, c, &m, s->model_name, &res, link);
        if (s->summary)
            s->summary(s->ctx, &st, ctx.say);
    }
    int status = rc == FV_OK ? 0 : bad_case ? 2 : 1;
    int sig = rc ? fvcosim_signal() : 0;
    if (sig) {
        status = 128 + sig;
        if (outcome) {
            fprintf(ctx.say, "\n%s: interrupted by %s in load case %s: the load cases after it did not run and\n"
                    "  no table was written (a run with load_cases cannot be resumed: run it again)\n",
                    s->program, fvcosim_signal_name(sig), outcome->name);
            fflush(ctx.say);
        } else {
            print_interrupted(a, s, &ctx, sig, c->coupling.increments);
        }
    } else if (rc) {
        fva_error(s->program, outcome ? c->name : a->case_path, err.msg);
    }
    if (ran && outcome)
        outcome->factorisations = res.timing.factorisations;
    if (rc == FV_OK && outcome) {
        if (fv_coupled_load_case_outcome(outcome, c, &m, &res, &err) != FV_OK) {
            fva_error(s->program, c->name, err.msg);
            status = 1;
        }
    }
    if (ran && json_path) {
        fv_error werr;
        if (fv_coupled_write_json(json_path, c, &m, &res, &ctx.log, rc ? err.msg : NULL, &werr) != FV_OK) {
            fprintf(stderr, "%s: %s\n", s->program, werr.msg);
            status = 1;
        } else if (!a->quiet && strcmp(json_path, "-")) {
            fprintf(ctx.say, "  wrote %s\n", json_path);
        }
    }
    if (ran && a->out_dir && fva_write_section_outputs(s->program, a->out_dir, c, &m, &res, a->quiet || ctx.say != stdout))
        status = 1;
    if (ran && ctx.vtk && !a->quiet)
        fprintf(ctx.say, "  wrote %s/%s.pvd (%d files)\n", ca.out_dir, c->name, fv_vtk_series_count(ctx.vtk));
    if (ran && rc == FV_OK && status == 0 && a->flutter && !outcome) {
        if (!res.converged)
            rc = fv_fail(&err, FV_ERR_CONVERGENCE, "flutter: the static equilibrium did not converge");
        else
            rc = run_flutter(a, s, c, &m, &st, &res, link, &fw, &err);
        sig = rc ? fvcosim_signal() : 0;
        if (sig) {
            status = 128 + sig;
            fprintf(ctx.say, "\n%s: interrupted by %s during the flutter analysis\n", s->program,
                    fvcosim_signal_name(sig));
        } else if (rc) {
            fva_error(s->program, a->case_path, err.msg);
            status = fva_exit_status_of(rc);
        }
    }
    if (ran && rc == FV_OK && status == 0 && a->gust && !outcome) {
        rc = res.converged ? run_gust(a, s, c, &m, link, &err)
                           : fv_fail(&err, FV_ERR_CONVERGENCE, "gust: the static equilibrium did not converge");
        sig = rc ? fvcosim_signal() : 0;
        if (sig) {
            status = 128 + sig;
            fprintf(ctx.say, "\n%s: interrupted by %s during the gust analysis\n", s->program,
                    fvcosim_signal_name(sig));
        } else if (rc) {
            fva_error(s->program, a->case_path, err.msg);
            status = fva_exit_status_of(rc);
        }
    }
    fvcosim_link_close_case(link);
    link->mesh = NULL;
    link->last = NULL;
    fv_coupled_result_free(&res);
    fv_iteration_log_free(&ctx.log);
    fv_vtk_series_destroy(ctx.vtk);
    if (st.destroy)
        st.destroy(st.ctx);
    fv_mesh_free(&m);
    free(start_xyz);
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
        rc = fv_load_case_json(text, c, k, &texts[k], &err);
        if (!rc)
            rc = fv_case_parse_json(texts[k], &ck, &err);
        if (!rc) {
            char warn[256], key[64];
            snprintf(key, sizeof key, "load_cases[%d].mach", k);
            if (fv_mach_warning(ck.flow.mach, key, warn, sizeof warn))
                fprintf(stderr, "%s: warning: %s\n", s->program, warn);
            fv_load_case_outcome_init(&out[k], c, k, ck.name);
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
        if (fv_case_parse_json(texts[k], &ck, &err) != FV_OK || fv_case_set_base_dir(&ck, a->case_path, &err) != FV_OK ||
            fva_coupling_apply(&a->overrides, &ck, &err) != FV_OK) {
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
