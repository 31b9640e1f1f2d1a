/* One run of flexvlm-ccx: the case is read and meshed here too (the structure
 * and the coupling settings live in it, and fv_coupled_run needs the mesh),
 * opened on the server, and the server's mesh is checked bit for bit against
 * the local one, so that shell nodes and aerodynamic nodes are the same
 * points. Then the shared coupling loop runs with the DDS aero adapter and
 * the CalculiX structure; every iteration is printed and published on the
 * monitor topic; the JSON summary (also after a failure, with the partial
 * results) and the VTK series are written at the end / per increment. */
#include "ccx_client.h"
#include "flexvlm_client.h"
#include "fvccx.h"

#include "flexvlm/coupling.h"
#include "flexvlm/flexvlm.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

typedef struct {
    fv_iteration_log log;
    fv_vtk_series *vtk;
    fvc_client *client;
    uint64_t handle;
    const char *case_name;
    int quiet;
    int publish_failed;   /* reported once; the run goes on without the monitor */
} run_ctx;

static void on_iteration(void *ctx, const fv_iteration_info *it)
{
    run_ctx *r = ctx;
    fv_iteration_log_append(&r->log, it);
    fvc_iteration m = {.case_handle = r->handle,
                       .case_name = r->case_name,
                       .increment = it->increment,
                       .n_increments = it->n_increments,
                       .iteration = it->iteration,
                       .residual = it->increment == 0 ? NAN : it->residual,
                       .CL = it->CL,
                       .CDi = it->CDi,
                       .tip_deflection = it->tip[2],
                       .solve_time = it->t_aero + it->t_struct,
                       .refactorised = it->refactorised,
                       .converged = it->converged};
    fv_error err;
    if (fvc_publish_iteration(r->client, &m, &err) != FV_OK && !r->publish_failed) {
        r->publish_failed = 1;
        fprintf(stderr, "flexvlm-ccx: warning: monitor topic: %s\n", err.msg);
    }
    if (r->quiet)
        return;
    if (it->increment == 0)
        printf("rigid          CL %.6f  lift %.5g N  CDi %.6f  (aero %.1f ms)\n", it->CL, it->lift, it->CDi,
               1e3 * it->t_aero);
    else
        printf("inc %d/%d it %3d  residual %.3e m (rel %.2e)  CL %.6f  tip dz %+.6f m  aero %.1f ms  ccx %.0f ms%s%s\n",
               it->increment, it->n_increments, it->iteration, it->residual, it->rel_residual, it->CL, it->tip[2],
               1e3 * it->t_aero, 1e3 * it->t_struct, it->refactorised ? "  refactorised" : "",
               it->converged ? "  converged" : "");
    fflush(stdout);
}

static int on_increment(void *ctx, const fv_increment_info *inc, fv_error *err)
{
    run_ctx *r = ctx;
    return r->vtk ? fv_vtk_series_hook(r->vtk, inc, err) : FV_OK;
}

static int apply_overrides(const fvccx_client_args *a, fv_case *c, fv_error *err)
{
    fv_coupling *k = &c->coupling;
    if (a->acceleration) {
        if (!strcmp(a->acceleration, "constant")) k->acceleration = FV_ACCEL_CONSTANT;
        else if (!strcmp(a->acceleration, "aitken")) k->acceleration = FV_ACCEL_AITKEN;
        else if (!strcmp(a->acceleration, "iqn-ils")) k->acceleration = FV_ACCEL_IQN_ILS;
        else
            return fv_fail(err, FV_ERR_INVALID, "--acceleration: unknown method '%s'", a->acceleration);
    }
    if (a->relaxation > 0) k->relaxation = a->relaxation;
    if (a->increments > 0) k->increments = a->increments;
    if (a->max_iterations > 0) k->max_iterations = a->max_iterations;
    if (a->tolerance > 0) k->tolerance = a->tolerance;
    if (k->min_iterations > k->max_iterations) k->min_iterations = k->max_iterations;
    return FV_OK;
}

/* The server meshes the same JSON with the same library: anything but an
 * identical node set means the two sides disagree about the wing. */
static int check_server_mesh(const fvc_case_info *ci, const fv_mesh *m, fv_error *err)
{
    if (ci->n_nodes != m->n_nodes || ci->n_panels != m->n_panels || ci->nb != m->nb || ci->npc != m->npc)
        return fv_fail(err, FV_ERR_INVALID,
                       "server mesh %d x %d (%d nodes) differs from the local mesh %d x %d (%d nodes)", ci->npc,
                       ci->nb, ci->n_nodes, m->npc, m->nb, m->n_nodes);
    for (int k = 0; k < 3 * m->n_nodes; k++)
        if (ci->nodes[k] != m->xyz[k])
            return fv_fail(err, FV_ERR_INVALID,
                           "server node %d differs from the local mesh (%.17g vs %.17g): different flexvlm builds?",
                           k / 3 + 1, ci->nodes[k], m->xyz[k]);
    return FV_OK;
}

static int make_dir(const char *dir)
{
    char buf[1024];
    if (snprintf(buf, sizeof buf, "%s", dir) >= (int)sizeof buf)
        return -1;
    for (char *p = buf + 1; *p; p++)
        if (*p == '/') {
            *p = '\0';
            if (mkdir(buf, 0777) != 0 && errno != EEXIST)
                return -1;
            *p = '/';
        }
    return mkdir(buf, 0777) != 0 && errno != EEXIST ? -1 : 0;
}

static void print_summary(const fv_case *c, const fv_coupled_result *res, const fvccx_stats *st)
{
    printf("\ncase %s (calculix, %s, via flexvlm-server): %s, %d increment(s), %d iterations\n", c->name,
           fv_accel_name(c->coupling.acceleration), res->converged ? "converged" : "NOT converged",
           res->n_increments, res->total_iterations);
    double d = res->CL_rigid != 0 ? 100.0 * (res->CL / res->CL_rigid - 1.0) : 0.0;
    printf("  CL_rigid %.6f   CL %.6f   (%+.2f %%)   lift %.6g N\n", res->CL_rigid, res->CL, d, res->lift);
    printf("  tip displacement [m]  x %+.6f  y %+.6f  z %+.6f\n", res->tip_displacement[0],
           res->tip_displacement[1], res->tip_displacement[2]);
    printf("  final residual %.3e m (rel %.2e)\n", res->residual, res->rel_residual);
    printf("  ccx: %d runs, %.2f s total, %.3f s per run\n", st->runs, st->total_seconds,
           st->runs ? st->total_seconds / st->runs : 0.0);
}

int fvccx_client_run(const fvccx_client_args *a)
{
    fv_error err;
    fv_error_clear(&err);
    fv_case c;
    fv_case_init(&c);
    fv_mesh m;
    memset(&m, 0, sizeof m);
    fv_structure_solver st;
    memset(&st, 0, sizeof st);
    fvc_case_info ci;
    memset(&ci, 0, sizeof ci);
    fv_coupled_result res;
    memset(&res, 0, sizeof res);
    run_ctx ctx;
    memset(&ctx, 0, sizeof ctx);
    ctx.quiet = a->quiet;
    char *text = NULL, json_buf[1024];
    const char *json_path = a->json_path;
    int opened = 0, ran = 0;

    int rc = fvccx_read_file(a->case_path, &text, &err);
    if (!rc)
        rc = fv_case_parse_json(text, &c, &err);
    if (!rc)
        rc = apply_overrides(a, &c, &err);
    if (!rc && (!c.has_structure || c.structure.model != FV_STRUCT_CALCULIX))
        rc = fv_fail(&err, FV_ERR_INVALID, "structure.model: flexvlm-ccx needs \"calculix\" (use flexvlm-beam for a beam)");
    if (!rc)
        rc = fv_mesh_build(&c, &m, &err);
    if (!rc) {
        fvccx_options co;
        fvccx_options_init(&co);
        if (a->ccx) co.ccx_path = a->ccx;
        if (a->work_dir) co.work_base = a->work_dir;
        if (a->ccx_timeout > 0) co.timeout_s = a->ccx_timeout;
        co.keep_jobs = a->keep_jobs;
        rc = fvccx_structure_create(&c, &m, &co, &st, &err);
    }
    if (!rc) {
        fvc_options o;
        fvc_options_init(&o);
        o.name = a->name ? a->name : "flexvlm-ccx";
        o.domain_id = a->domain_id;
        if (a->connect_timeout > 0)
            o.connect_timeout = a->connect_timeout;
        rc = fvc_connect(&o, &ctx.client, &err);
    }
    fvc_call call = {.timeout = a->call_timeout > 0 ? a->call_timeout : 30.0, .retries = 2};
    if (!rc) {
        rc = fvc_open_case(ctx.client, text, &call, &ci, &err);
        opened = rc == FV_OK;
    }
    if (!rc)
        rc = check_server_mesh(&ci, &m, &err);
    if (!rc && a->out_dir) {
        if (make_dir(a->out_dir) != 0)
            rc = fv_fail(&err, FV_ERR_IO, "%s: cannot create directory (%s)", a->out_dir, strerror(errno));
        else
            rc = fv_vtk_series_create(a->out_dir, c.name, &ctx.vtk, &err);
        if (!rc && !json_path) {
            snprintf(json_buf, sizeof json_buf, "%s/%s_coupled.json", a->out_dir, c.name);
            json_path = json_buf;
        }
    }
    if (!rc) {
        ctx.handle = ci.handle;
        ctx.case_name = c.name;
        fvc_aero_ctx aero = {.client = ctx.client, .handle = ci.handle, .n_nodes = m.n_nodes, .call = call};
        fv_coupled_hooks hooks = {on_iteration, &ctx, on_increment, &ctx};
        rc = fv_coupled_run(&c, &m, fvc_aero_eval, &aero, &st, &hooks, &res, &err);
        ran = 1;
        fvccx_stats stats;
        fv_error ignore;
        memset(&stats, 0, sizeof stats);
        fvccx_structure_stats(&st, &stats, &ignore);
        print_summary(&c, &res, &stats);
    }
    int status = rc == FV_OK ? 0 : 1;
    if (rc)
        fprintf(stderr, "flexvlm-ccx: %s: %s\n", a->case_path, err.msg);
    if (ran && json_path) {
        fv_error werr;
        if (fv_coupled_write_json(json_path, &c, &m, &res, &ctx.log, rc ? err.msg : NULL, &werr) != FV_OK) {
            fprintf(stderr, "flexvlm-ccx: %s\n", werr.msg);
            status = 1;
        } else if (!a->quiet) {
            printf("  wrote %s\n", json_path);
        }
    }
    if (ran && ctx.vtk && !a->quiet)
        printf("  wrote %s/%s.pvd (%d files)\n", a->out_dir, c.name, fv_vtk_series_count(ctx.vtk));
    if (opened) {
        /* Short and without retries: a server gone by now must not make the
         * exit wait, and it frees the case of a vanished client anyway. */
        fvc_call quick = {.timeout = 2.0, .retries = 0};
        fv_error cerr;
        fvc_close_case(ctx.client, ci.handle, &quick, &cerr);
    }
    fvc_disconnect(ctx.client);
    fvc_case_info_free(&ci);
    fv_coupled_result_free(&res);
    fv_iteration_log_free(&ctx.log);
    fv_vtk_series_destroy(ctx.vtk);
    if (st.destroy)
        st.destroy(st.ctx);
    fv_mesh_free(&m);
    fv_case_free(&c);
    free(text);
    return status;
}
