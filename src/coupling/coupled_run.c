/* fv_coupled_run: the static aeroelastic loop of coupling.h (rigid solve,
 * load increments on the dynamic pressure, accelerated sub-iterations on the
 * node coordinates). It owns no solver: aerodynamics and structure come in as
 * callbacks so that the in-process and the client-server runs are one code
 * path. Aero results are written straight into out->results and out->xyz is
 * refreshed after every aero call, so that a failure anywhere leaves the
 * last consistent state (shape + loads) in the result. */
#include "flexvlm/coupling.h"
#include "flexvlm/clock.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct {
    const fv_case *c;
    const fv_mesh *m;
    fv_aero_fn aero;
    void *aero_ctx;
    const fv_structure_solver *st;
    const fv_coupled_hooks *hooks;
    fv_coupled_result *out;
    fv_accelerator *acc;
    int n;                       /* 3 n_nodes */
    double *x, *sx, *x_next;     /* current input, its image, next input */
    double limit;                /* convergence limit of the last evaluation [m] */
    int trimmed;
    double target;               /* trim lift at full dynamic pressure [N] */
    double alpha;                /* current angle of attack [deg] */
} loop;

/* Every aero call of the run (trim iterations included) goes through this
 * adapter, which counts how each one got its circulations in out->timing. */
typedef struct {
    fv_aero_fn fn;
    void *ctx;
    fv_coupled_result *out;
} counted_aero;

static int counted_aero_fn(void *ctx, const double *xyz, const fv_flow *flow, int increment,
                           int iteration, fv_results *res, fv_error *err)
{
    counted_aero *a = ctx;
    int rc = a->fn(a->ctx, xyz, flow, increment, iteration, res, err);
    if (rc == FV_OK) {
        a->out->timing.factorisations += res->refactorised != 0;
        a->out->timing.krylov_solves += res->krylov != 0;
        a->out->timing.krylov_iterations += res->krylov_iterations;
    }
    return rc;
}

/* Loads on xyz at this flow: one aero call, or a trim at ramp x target. */
static int aero_loads(loop *L, const double *xyz, const fv_flow *flow, double ramp, int inc, int iter,
                      fv_results *res, fv_error *err)
{
    if (!L->trimmed) {
        fv_flow f = *flow;
        f.alpha_deg = L->alpha;
        return L->aero(L->aero_ctx, xyz, &f, inc, iter, res, err);
    }
    fv_trim_result tr;
    int rc = fv_trim_solve(&L->c->trim, ramp * L->target, L->aero, L->aero_ctx, xyz, flow, L->alpha, inc, iter,
                           res, &tr, err);
    L->out->trim_evaluations += tr.evaluations;
    if (rc == FV_OK)
        L->alpha = tr.alpha_deg;
    return rc;
}

static double dist(int n, const double *a, const double *b)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) {
        double d = a[i] - b[i];
        s += d * d;
    }
    return sqrt(s);
}

static int first_nonfinite(int n, const double *v)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return i;
    return -1;
}

/* Prefixes the callee's message with where in the run it failed. */
static int pass_on(fv_error *err, int rc, const char *who, int inc, int it)
{
    if (err) {
        char msg[FV_ERROR_MSG_LEN];
        memcpy(msg, err->msg, sizeof msg);
        msg[sizeof msg - 1] = '\0';
        fv_fail(err, rc, "coupling increment %d iteration %d: %s: %s", inc, it, who, msg);
    }
    return rc;
}

static int check_inputs(const fv_case *c, const fv_mesh *m, fv_aero_fn aero,
                        const fv_structure_solver *st, fv_error *err)
{
    if (!c || !m || !aero || !st || !st->solve)
        return fv_fail(err, FV_ERR_INVALID, "fv_coupled_run: NULL case, mesh, aero or structure");
    if (!m->xyz || m->n_nodes < 1 || m->n_panels < 1 || m->nb < 1)
        return fv_fail(err, FV_ERR_INVALID, "fv_coupled_run: empty mesh");
    const fv_coupling *k = &c->coupling;
    if (k->increments < 1)
        return fv_fail(err, FV_ERR_INVALID, "coupling.increments: %d must be >= 1", k->increments);
    if (k->max_iterations < 1 || k->max_iterations < k->min_iterations)
        return fv_fail(err, FV_ERR_INVALID,
                       "coupling.max_iterations: %d must be >= 1 and >= min_iterations (%d)",
                       k->max_iterations, k->min_iterations);
    if (!(k->tolerance >= 0.0) || !(k->abs_tolerance >= 0.0))
        return fv_fail(err, FV_ERR_INVALID, "coupling.tolerance/abs_tolerance: must be >= 0");
    if (!(k->divergence_factor > 1.0))
        return fv_fail(err, FV_ERR_INVALID, "coupling.divergence_factor: %g must be > 1",
                       k->divergence_factor);
    return FV_OK;
}

static int alloc_result(loop *L, fv_error *err)
{
    fv_coupled_result *o = L->out;
    const fv_mesh *m = L->m;
    int ninc = L->c->coupling.increments;
    o->n_nodes = m->n_nodes;
    o->xyz = malloc(sizeof(double) * (size_t)L->n);
    o->increments = calloc((size_t)ninc, sizeof *o->increments);
    L->x = malloc(sizeof(double) * (size_t)L->n);
    L->sx = malloc(sizeof(double) * (size_t)L->n);
    L->x_next = malloc(sizeof(double) * (size_t)L->n);
    if (!o->xyz || !o->increments || !L->x || !L->sx || !L->x_next)
        return fv_fail(err, FV_ERR_NOMEM, "fv_coupled_run: state of %d nodes", m->n_nodes);
    int rc = fv_results_alloc(&o->results, m->n_panels, m->nb, m->n_nodes, err);
    if (rc != FV_OK)
        return rc;
    rc = fv_results_alloc(&o->rigid, m->n_panels, m->nb, m->n_nodes, err);
    if (rc != FV_OK) {
        fv_results_free(&o->results);
        return rc;
    }
    o->has_results = 1;
    return FV_OK;
}

/* Adds one evaluation's aero and structure seconds to out->timing. */
static void count_time(loop *L, double t_aero, double t_struct)
{
    L->out->timing.aero_s += t_aero;
    L->out->timing.structure_s += t_struct;
}

static void report_iteration(loop *L, const fv_iteration_info *it)
{
    if (L->hooks && L->hooks->on_iteration)
        L->hooks->on_iteration(L->hooks->iteration_ctx, it);
}

static int report_increment(loop *L, const fv_increment_summary *s,
                            const double *xyz, const fv_results *res, fv_error *err)
{
    if (!L->hooks || !L->hooks->on_increment)
        return FV_OK;
    fv_increment_info inc = {
        .increment = s->increment, .n_increments = L->c->coupling.increments,
        .iterations = s->iterations, .converged = s->converged,
        .ramp = s->ramp, .residual = s->residual, .rel_residual = s->rel_residual,
        .CL = s->CL, .CDi = s->CDi, .lift = s->lift,
        .mesh = L->m, .xyz = xyz, .res = res,
    };
    memcpy(inc.tip, s->tip_displacement, sizeof inc.tip);
    int rc = L->hooks->on_increment(L->hooks->increment_ctx, &inc, err);
    if (rc != FV_OK)
        return pass_on(err, rc, "increment hook", s->increment, s->iterations);
    return FV_OK;
}

static int rigid_solve(loop *L, fv_error *err)
{
    fv_coupled_result *o = L->out;
    double t0 = fv_monotonic_seconds();
    int rc = aero_loads(L, L->m->xyz, &L->c->flow, 1.0, 0, 0, &o->rigid, err);
    if (rc != FV_OK)
        return pass_on(err, rc, "rigid aerodynamic solve", 0, 0);
    o->CL_rigid = o->rigid.CL;
    o->alpha_rigid_deg = o->alpha_deg = L->alpha;
    fv_iteration_info it = {
        .increment = 0, .n_increments = L->c->coupling.increments, .iteration = 0,
        .ramp = 1.0, .CL = o->rigid.CL, .CDi = o->rigid.CDi, .lift = o->rigid.lift, .alpha_deg = L->alpha,
        .path = o->rigid.path, .refactorised = o->rigid.refactorised, .krylov = o->rigid.krylov,
        .krylov_iterations = o->rigid.krylov_iterations, .t_aero = fv_monotonic_seconds() - t0,
        .omega = 0.0, .converged = 1,
    };
    count_time(L, it.t_aero, 0.0);
    report_iteration(L, &it);
    fv_increment_summary s = {
        .increment = 0, .iterations = 0, .converged = 1, .ramp = 1.0,
        .CL = o->rigid.CL, .CDi = o->rigid.CDi, .lift = o->rigid.lift, .alpha_deg = L->alpha,
    };
    return report_increment(L, &s, L->m->xyz, &o->rigid, err);
}

/* One evaluation x -> S(x); fills the summary with the state of x. */
static int evaluate(loop *L, int inc, int iter, const fv_flow *flow, double ramp,
                    fv_increment_summary *s, fv_iteration_info *it, fv_error *err)
{
    fv_coupled_result *o = L->out;
    const fv_mesh *m = L->m;
    double t0 = fv_monotonic_seconds();
    int rc = aero_loads(L, L->x, flow, ramp, inc, iter, &o->results, err);
    if (rc != FV_OK)
        return pass_on(err, rc, "aerodynamic solve", inc, iter);
    memcpy(o->xyz, L->x, sizeof(double) * (size_t)L->n);
    double t1 = fv_monotonic_seconds();
    fv_struct_loads loads = {
        .n_nodes = m->n_nodes, .n_panels = m->n_panels, .xyz = L->x,
        .node_force = o->results.node_force, .panel_dp = o->results.panel_dp, .ramp = ramp,
    };
    rc = L->st->solve(L->st->ctx, &loads, L->sx, err);
    if (rc != FV_OK)
        return pass_on(err, rc, L->st->name ? L->st->name : "structure", inc, iter);
    double t2 = fv_monotonic_seconds();
    count_time(L, t1 - t0, t2 - t1);
    int bad = first_nonfinite(L->n, L->sx);
    if (bad >= 0)
        return fv_fail(err, FV_ERR_CONVERGENCE,
                       "coupling increment %d iteration %d: structure returned a non-finite "
                       "coordinate (node %d)", inc, iter, bad / 3);

    double r = dist(L->n, L->sx, L->x);
    double d = dist(L->n, L->sx, m->xyz);
    s->iterations = iter;
    s->residual = r;
    s->rel_residual = d > 0.0 ? r / d : 0.0;
    s->CL = o->results.CL;
    s->CDi = o->results.CDi;
    s->lift = o->results.lift;
    s->alpha_deg = L->alpha;
    fv_coupled_tip_displacement(m, m->xyz, L->x, s->tip_displacement);
    o->total_iterations++;

    const fv_coupling *k = &L->c->coupling;
    double lim = fmax(k->tolerance * d, k->abs_tolerance);
    L->limit = lim;
    *it = (fv_iteration_info){
        .increment = inc, .n_increments = k->increments, .iteration = iter, .ramp = ramp,
        .residual = r, .rel_residual = s->rel_residual, .CL = s->CL, .CDi = s->CDi,
        .lift = s->lift, .alpha_deg = s->alpha_deg, .path = o->results.path,
        .refactorised = o->results.refactorised,
        .krylov = o->results.krylov, .krylov_iterations = o->results.krylov_iterations,
        .t_aero = t1 - t0, .t_struct = t2 - t1,
        .converged = iter >= k->min_iterations && r <= lim,
    };
    memcpy(it->tip, s->tip_displacement, sizeof it->tip);
    return FV_OK;
}

static void keep_summary(loop *L, const fv_increment_summary *s)
{
    fv_coupled_result *o = L->out;
    o->increments[s->increment - 1] = *s;
    o->n_increments = s->increment;
    o->CL = s->CL;
    o->CDi = s->CDi;
    o->lift = s->lift;
    o->alpha_deg = s->alpha_deg;
    o->nz = L->c->weight > 0.0 ? s->lift / (s->ramp * L->c->weight) : 0.0;
    o->residual = s->residual;
    o->rel_residual = s->rel_residual;
    memcpy(o->tip_displacement, s->tip_displacement, sizeof o->tip_displacement);
}

static int run_increment(loop *L, int inc, fv_error *err)
{
    const fv_coupling *k = &L->c->coupling;
    double ramp = (double)inc / (double)k->increments;
    fv_flow flow = L->c->flow;
    flow.density *= ramp;
    fv_accel_new_increment(L->acc);
    fv_increment_summary s = { .increment = inc, .ramp = ramp };
    double r_first = 0.0;
    for (int iter = 1; iter <= k->max_iterations; iter++) {
        fv_iteration_info it;
        int rc = evaluate(L, inc, iter, &flow, ramp, &s, &it, err);
        if (rc != FV_OK) {
            L->out->failed_increment = inc;
            L->out->failed_iteration = iter;
            return rc;
        }
        if (iter == 1)
            r_first = s.residual;
        int diverged = r_first > 0.0 && s.residual > k->divergence_factor * r_first;
        s.converged = it.converged;
        keep_summary(L, &s);
        if (!it.converged && !diverged && iter < k->max_iterations) {
            rc = fv_accel_update(L->acc, L->x, L->sx, L->x_next, err);
            if (rc == FV_OK && first_nonfinite(L->n, L->x_next) >= 0)
                rc = fv_fail(err, FV_ERR_CONVERGENCE, "%s produced a non-finite update",
                             fv_accel_name(k->acceleration));
            if (rc != FV_OK) {
                L->out->failed_increment = inc;
                L->out->failed_iteration = iter;
                return pass_on(err, rc, "acceleration", inc, iter);
            }
            it.omega = fv_accel_omega(L->acc);
        }
        report_iteration(L, &it);
        if (it.converged)
            return report_increment(L, &s, L->out->xyz, &L->out->results, err);
        if (diverged || iter == k->max_iterations) {
            L->out->failed_increment = inc;
            L->out->failed_iteration = iter;
            if (diverged)
                return fv_fail(err, FV_ERR_CONVERGENCE,
                               "coupling increment %d iteration %d: diverged, residual %.3e m "
                               "grew beyond %g times the first (%.3e m)",
                               inc, iter, s.residual, k->divergence_factor, r_first);
            return fv_fail(err, FV_ERR_CONVERGENCE,
                           "coupling increment %d: not converged after %d iterations "
                           "(coupling.max_iterations), residual %.3e m, limit %.3e m",
                           inc, iter, s.residual, L->limit);
        }
        double *t = L->x;
        L->x = L->x_next;
        L->x_next = t;
    }
    return FV_OK; /* not reached: the loop returns on its last iteration */
}

int fv_coupled_run(const fv_case *c, const fv_mesh *m,
                   fv_aero_fn aero, void *aero_ctx,
                   const fv_structure_solver *st,
                   const fv_coupled_hooks *hooks,
                   fv_coupled_result *out, fv_error *err)
{
    if (!out)
        return fv_fail(err, FV_ERR_INVALID, "fv_coupled_run: NULL result");
    memset(out, 0, sizeof *out);
    /* What was not computed stays NaN (null in the JSON, "not computed" in
     * summaries), never a 0 that reads as a result. */
    out->CL = out->CL_rigid = out->lift = out->CDi = out->residual = out->rel_residual = NAN;
    for (int k = 0; k < 3; k++)
        out->tip_displacement[k] = NAN;
    fv_error local;
    if (!err) {
        fv_error_clear(&local);
        err = &local;
    }
    int rc = check_inputs(c, m, aero, st, err);
    if (rc != FV_OK)
        return rc;
    counted_aero counted = {aero, aero_ctx, out};
    loop L = { .c = c, .m = m, .aero = counted_aero_fn, .aero_ctx = &counted, .st = st,
               .hooks = hooks, .out = out, .n = 3 * m->n_nodes, .alpha = c->flow.alpha_deg };
    L.trimmed = c->trim.kind != FV_TRIM_NONE;
    out->trimmed = L.trimmed;
    out->alpha_deg = out->alpha_rigid_deg = L.trimmed ? NAN : c->flow.alpha_deg;
    out->nz = NAN;
    out->load_factor = L.trimmed ? fv_trim_load_factor(c) : 1.0;
    rc = L.trimmed ? fv_trim_target(c, &L.target, err) : FV_OK;
    if (rc == FV_OK)
        rc = alloc_result(&L, err);
    if (rc == FV_OK)
        rc = fv_accel_create(&c->coupling, L.n, &L.acc, err);
    if (rc == FV_OK)
        rc = rigid_solve(&L, err);
    int start = hooks ? hooks->start_increment : 0;
    if (rc == FV_OK && (start < 0 || start >= c->coupling.increments || (start > 0 && !hooks->start_xyz)))
        rc = fv_fail(err, FV_ERR_INVALID,
                     "resume: start increment %d must be in 0..%d (coupling.increments - 1) with its nodes",
                     start, c->coupling.increments - 1);
    if (rc == FV_OK && start > 0) {
        int bad = first_nonfinite(L.n, hooks->start_xyz);
        if (bad >= 0)
            rc = fv_fail(err, FV_ERR_INVALID, "resume: node %d of the start state is not finite", bad / 3);
    }
    if (rc == FV_OK) {
        const double *x0 = start > 0 ? hooks->start_xyz : m->xyz;
        memcpy(L.x, x0, sizeof(double) * (size_t)L.n);
        memcpy(out->xyz, x0, sizeof(double) * (size_t)L.n);
        out->resumed_from = start;
        for (int inc = 1; inc <= start; inc++)
            out->increments[inc - 1] = (fv_increment_summary){.increment = inc, .converged = 1,
                                                              .ramp = (double)inc / c->coupling.increments};
        for (int inc = start + 1; inc <= c->coupling.increments && rc == FV_OK; inc++)
            rc = run_increment(&L, inc, err);
    }
    out->converged = rc == FV_OK;
    fv_coupled_section_items(c, m, st, out);
    fv_accel_destroy(L.acc);
    free(L.x);
    free(L.sx);
    free(L.x_next);
    return rc;
}

void fv_coupled_result_free(fv_coupled_result *r)
{
    if (!r)
        return;
    free(r->xyz);
    free(r->increments);
    free(r->struct_items);
    free(r->struct_items_rigid);
    if (r->has_results) {
        fv_results_free(&r->results);
        fv_results_free(&r->rigid);
    }
    memset(r, 0, sizeof *r);
}
