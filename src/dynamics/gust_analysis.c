/* One gust analysis in process (gust_analysis.h). The structure is the
 * beam: the force summation's inertial forces are its consistent mass
 * matrix times the modes' accelerations, forces and moments at the beam
 * nodes, so that the generalized mass of every mode is the one the modal
 * equations use. */
#define _POSIX_C_SOURCE 200809L
#include "flexvlm/gust_analysis.h"

#include "flexvlm/coupling.h"
#include "flexvlm/section_loads.h"
#include "flexvlm/clock.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define PI 3.14159265358979323846
#define RHO0 1.225 /* ISA sea-level density: EAS = TAS sqrt(rho / rho0) */

const char *const fv_gust_quantity_key[FV_GQ_N] = {"root_shear", "root_bending", "root_torque", "tip_deflection"};

double fv_gust_u_ds(const fv_case *c, double H)
{
    double base = c->gust.U_ds > 0.0 ? c->gust.U_ds : c->gust.U_ref * c->gust.F_g;
    return fv_cs25_u_ds(base, 1.0, H);
}

void fv_gust_analysis_free(fv_gust_analysis *g)
{
    if (!g)
        return;
    for (int i = 0; g->gust && i < g->n_gusts; i++) {
        free(g->gust[i].y);
        free(g->gust[i].w);
        free(g->gust[i].station_max);
        free(g->gust[i].station_min);
    }
    free(g->gust);
    free(g->freq_hz);
    free(g->station_static);
    free(g->station_y);
    memset(g, 0, sizeof *g);
}

/* The 1 g static state's stations (body axes, totals with the structure's
 * own loads when known) into g, and the lattice analysed into xyz:
 * deformed, the equilibrium of the case's flow; else the rigid wing. */
static int static_state(const fv_case *c, const fv_mesh *m, int deformed, const fv_gust_analysis_opts *o,
                        fv_structure_solver *st, double *xyz, fv_gust_analysis *g, fv_error *err)
{
    int nb = m->nb, has_total = 0;
    fv_section_station *aero = calloc((size_t)nb + 1, sizeof *aero), *total = calloc((size_t)nb + 1, sizeof *total);
    fv_solver *sv = NULL;
    fv_coupled_result r;
    memset(&r, 0, sizeof r);
    fv_results res;
    memset(&res, 0, sizeof res);
    fv_section_item *items = NULL;
    int rc = !aero || !total ? fv_fail(err, FV_ERR_NOMEM, "gust: stations") : FV_OK;
    /* the rigid wing's loads are one steady solve: in process even for a
     * client of the server (its own solver, the same answer) */
    if (!rc && (!deformed || !o->aero_fn))
        rc = fv_solver_create(c, m, &sv, err);
    if (!rc && deformed) {
        rc = o->aero_fn ? fv_coupled_run(c, m, o->aero_fn, o->aero_ctx, st, NULL, &r, err)
                        : fv_coupled_run(c, m, fv_aero_solver_fn, sv, st, NULL, &r, err);
        if (!rc && !r.converged)
            rc = fv_fail(err, FV_ERR_CONVERGENCE, "gust: the static equilibrium at %g m/s did not converge",
                         c->flow.speed);
        if (!rc)
            rc = fv_coupled_section_loads(c, m, &r, 0, aero, total, &has_total, err);
        if (!rc) {
            memcpy(xyz, r.xyz, 3 * (size_t)m->n_nodes * sizeof *xyz);
            g->stat[FV_GQ_TIP] = r.tip_displacement[2];
        }
    } else if (!rc) {
        int n = 0;
        rc = fv_solver_results_alloc(sv, &res, err);
        if (!rc)
            rc = fv_solver_solve(sv, NULL, NULL, &res, err);
        if (!rc && st->section_items)
            rc = st->section_items(st->ctx, c, m, NULL, 1.0, NULL, 0, &n, err);
        if (!rc && n > 0) {
            items = malloc((size_t)n * sizeof *items);
            rc = items ? st->section_items(st->ctx, c, m, NULL, 1.0, items, n, &n, err)
                       : fv_fail(err, FV_ERR_NOMEM, "gust: %d structural loads", n);
        }
        if (!rc)
            rc = fv_section_loads_full(m, NULL, &res, fv_section_axis_fraction(c), items, n, aero, total, err);
        has_total = 1;
        memcpy(xyz, m->xyz, 3 * (size_t)m->n_nodes * sizeof *xyz);
        g->stat[FV_GQ_TIP] = 0.0;
    }
    for (int i = 0; !rc && i <= nb; i++) {
        fv_section_load l = fv_section_station_body(has_total ? &total[i] : &aero[i]);
        g->station_static[3 * i] = l.shear;
        g->station_static[3 * i + 1] = l.bending;
        g->station_static[3 * i + 2] = l.torque;
        g->station_y[i] = l.y;
    }
    if (!rc)
        for (int q = 0; q < 3; q++)
            g->stat[q] = g->station_static[q];
    fv_coupled_result_free(&r);
    fv_results_free(&res);
    if (sv)
        fv_solver_destroy(sv);
    free(items);
    free(aero);
    free(total);
    return rc;
}

/* The table on the analysed lattice: k from the time grid (k_max its
 * Nyquist, k_min half its first frequency, steps of at most 0.8 b / x-extent:
 * eight per turn of the gust's phase across the lattice) unless the case
 * lists them. */
static int gust_table(const fv_case *c, const fv_mesh *m, const double *xyz, const fv_modes *md, double b_ref,
                      double V, int n, double dt, double H_min, const fv_gust_analysis_opts *go, fv_gust_aero *ga,
                      fv_error *err)
{
    /* up to the time grid's Nyquist frequency, but no further than the
     * 1-cos content (ten lobes of the shortest gust, 10 pi V / H_min: its
     * spectrum is down by 1e-3 there) and 1.2 times the highest mode */
    double w_top = 10.0 * PI * V / H_min;
    for (int i = 0; i < md->n_modes; i++)
        w_top = fmax(w_top, 1.2 * md->omega[i]);
    double w_max = c->gust.f_max > 0.0 ? PI / dt : fmin(PI / dt, w_top);
    double kk[FV_FLUTTER_MAX_K];
    int nk = c->gust.n_k;
    if (nk)
        memcpy(kk, c->gust.k, (size_t)nk * sizeof *kk);
    else {
        double x0 = fv_gust_x_leading(m, xyz), x1 = x0;
        for (int p = 0; p < m->n_nodes; p++)
            x1 = fmax(x1, xyz[3 * p]);
        nk = fv_gust_reduced_frequencies(PI / (n * dt) * b_ref / V, w_max * b_ref / V, 0.8 * b_ref / (x1 - x0), kk,
                                         FV_FLUTTER_MAX_K);
    }
    int rc = fv_gust_aero_alloc(ga, md->n_modes, nk, m->nb, err);
    if (rc)
        return rc;
    memcpy(ga->k, kk, (size_t)nk * sizeof *kk);
    ga->b_ref = b_ref;
    ga->mach = c->gust.mach;
    if (go->table_fn)
        return go->table_fn(go->table_ctx, m, xyz, md, ga, err);
    ga->x_ref = fv_gust_x_leading(m, xyz);
    double axis = fv_section_axis_fraction(c);
    if (c->gust.aero == FV_FLUTTER_AERO_STRIP)
        return fv_gust_strip_aero(m, xyz, md, c->structure.axis_chord_fraction, ga, err);
    fv_dlm_options o;
    fv_dlm_options_default(&o);
    o.y_sym = c->root_gap == FV_ROOT_GAP_OFFSET ? c->y_offset : 0.0;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    o.threads = cores > 0 ? (int)cores : 1;
    fv_dlm *d = NULL;
    rc = fv_dlm_create(&o, &d, err);
    if (!rc)
        rc = fv_gust_dlm_aero(d, m, xyz, md, axis, ga, err);
    fv_dlm_destroy(d);
    return rc;
}

int fv_gust_analysis_n_steps(const fv_case *c)
{
    return 1 + (c->gust.has_discrete ? c->gust.n_gradients : 0) + (c->gust.has_continuous ? 1 : 0);
}

static void progress(const fv_gust_analysis_opts *o, const fv_case *c, const fv_gust_model *gm, int step)
{
    if (!o->progress)
        return;
    int n = gm->modes->n_modes;
    double *g = malloc((size_t)n * sizeof *g);
    if (!g)
        return; /* progress is for observers: never a failure of the analysis */
    for (int i = 0; i < n; i++)
        g[i] = gm->structural_damping;
    o->progress(o->progress_ctx, step, fv_gust_analysis_n_steps(c), gm->speed, g, gm->modes->omega, n);
    free(g);
}

static void say(const fv_gust_analysis_opts *o, int rc, const char *fmt, double a, double b)
{
    if (!o->quiet && rc == FV_OK && o->say) {
        char body[256], line[512];
        snprintf(body, sizeof body, fmt, a, b);
        snprintf(line, sizeof line, "%sgust: %s", o->label ? o->label : "", body);
        o->say(o->say_ctx, line);
    }
}

/* Discrete gusts: one transfer grid, one inverse FFT per gradient. */
static int discrete(const fv_case *c, const fv_gust_model *gm, const fv_gust_analysis_opts *po, fv_gust_analysis *g,
                    fv_error *err)
{
    int no = FV_GUST_N_OUT(g->nb), n = g->n;
    double *H = malloc(2 * (size_t)(n / 2 + 1) * no * sizeof *H), *y = malloc((size_t)n * no * sizeof *y);
    double *w = malloc((size_t)n * sizeof *w);
    g->gust = calloc((size_t)c->gust.n_gradients, sizeof *g->gust);
    int rc = !H || !y || !w || !g->gust ? fv_fail(err, FV_ERR_NOMEM, "gust: %d samples x %d outputs", n, no) : FV_OK;
    if (!rc)
        rc = fv_gust_transfer_grid(gm, n, g->dt, H, err);
    const int rows[FV_GQ_N] = {0, 1, 2, no - 1};
    for (int h = 0; !rc && h < c->gust.n_gradients; h++) {
        fv_gust_analysis_one *o = &g->gust[h];
        o->H = c->gust.gradients[h];
        o->U_ds = fv_gust_u_ds(c, o->H);
        o->U_tas = o->U_ds * sqrt(RHO0 / g->density);
        fv_gust_one_minus_cos(o->H, o->U_tas, g->speed, n, g->dt, w);
        if ((rc = fv_gust_time_response(no, n, H, w, y, err)))
            break;
        g->n_gusts = h + 1;
        o->y = malloc((size_t)g->n_write * FV_GQ_N * sizeof *o->y);
        o->w = malloc((size_t)g->n_write * sizeof *o->w);
        o->station_max = malloc(3 * (size_t)(g->nb + 1) * sizeof *o->station_max);
        o->station_min = malloc(3 * (size_t)(g->nb + 1) * sizeof *o->station_min);
        if (!o->y || !o->w || !o->station_max || !o->station_min) {
            rc = fv_fail(err, FV_ERR_NOMEM, "gust: time histories");
            break;
        }
        memcpy(o->w, w, (size_t)g->n_write * sizeof *w);
        progress(po, c, gm, h + 1);
        for (int q = 0; q < FV_GQ_N; q++) {
            const double *yq = y + (size_t)rows[q] * n;
            o->max[q] = o->min[q] = yq[0];
            for (int t = 0; t < n; t++) {
                o->max[q] = fmax(o->max[q], yq[t]);
                o->min[q] = fmin(o->min[q], yq[t]);
            }
            for (int t = 0; t < g->n_write; t++)
                o->y[(size_t)t * FV_GQ_N + q] = yq[t];
        }
        for (int r = 0; r < 3 * (g->nb + 1); r++) {
            const double *yr = y + (size_t)r * n;
            double mx = yr[0], mn = yr[0];
            for (int t = 0; t < n; t++) {
                mx = fmax(mx, yr[t]);
                mn = fmin(mn, yr[t]);
            }
            o->station_max[r] = mx;
            o->station_min[r] = mn;
        }
    }
    free(H);
    free(y);
    free(w);
    return rc;
}

static int continuous(const fv_case *c, const fv_gust_model *gm, fv_gust_analysis *g, double w_lo, fv_error *err)
{
    int no = FV_GUST_N_OUT(g->nb);
    double w_max = fmin(PI / g->dt, gm->aero->k[gm->aero->n_k - 1] * gm->speed / gm->aero->b_ref);
    g->d_omega = c->gust.df > 0.0 ? 2.0 * PI * c->gust.df : 0.005 * w_lo;
    double *A = malloc((size_t)no * sizeof *A), *N0 = malloc((size_t)no * sizeof *N0);
    int rc = !A || !N0 ? fv_fail(err, FV_ERR_NOMEM, "gust: turbulence outputs") : FV_OK;
    if (!rc)
        rc = fv_gust_continuous(gm, c->gust.scale_length, g->d_omega, w_max, A, N0, err);
    const int rows[FV_GQ_N] = {0, 1, 2, no - 1};
    for (int q = 0; !rc && q < FV_GQ_N; q++) {
        g->A_bar[q] = A[rows[q]];
        g->N0[q] = N0[rows[q]];
    }
    g->has_continuous = rc == FV_OK;
    free(A);
    free(N0);
    return rc;
}

/* The structure (*have_st once built: the caller destroys it), the static
 * state analysed (xyz) and the modes about it (md), each stable. */
static int structure_state(const fv_case *c, const fv_mesh *m, int deformed, const fv_gust_analysis_opts *o,
                           fv_structure_solver *st, int *have_st, double *xyz, fv_modes *md, fv_gust_analysis *out,
                           fv_error *err)
{
    int rc;
    if (!(rc = o->make_structure ? o->make_structure(o->structure_ctx, c, m, st, err)
                                  : fv_analysis_beam_make(NULL, c, m, st, err)))
        *have_st = 1;
    if (!rc && c->gust.modes > fv_beam_n_dof(fv_beam_structure_beam(st)))
        rc = fv_fail(err, FV_ERR_INVALID, "gust.modes: %d modes asked, the beam has %d degrees of freedom",
                     c->gust.modes, fv_beam_n_dof(fv_beam_structure_beam(st)));
    if (!rc)
        rc = static_state(c, m, deformed, o, st, xyz, out, err);
    if (!rc && (rc = o->structure_modes ? o->structure_modes(o->structure_ctx, c, st, c->gust.modes, md, err)
                                        : fv_analysis_beam_modes(NULL, c, st, c->gust.modes, md, err)) ==
                   FV_ERR_SINGULAR) {
        /* a singular mass matrix is the case's (missing masses): bad input */
        char msg[FV_ERROR_MSG_LEN];
        snprintf(msg, sizeof msg, "%s", err->msg);
        rc = fv_fail(err, FV_ERR_INVALID, "%s", msg);
    }
    for (int i = 0; !rc && i < md->n_modes; i++)
        if (!(md->omega[i] > 0.0))
            rc = fv_fail(err, FV_ERR_INVALID, "gust: mode %d is unstable (omega^2 <= 0) about this state", i + 1);
    return rc;
}

/* The natural frequencies and the time grid of the responses (samples,
 * step, those written), from the modes and the gradients asked. */
static int time_grid(const fv_case *c, const fv_modes *md, fv_gust_analysis *out, double *hmin_used, fv_error *err)
{
    out->n_modes = md->n_modes;
    for (int i = 0; i < md->n_modes; i++)
        out->freq_hz[i] = md->omega[i] / (2.0 * PI);
    double hmin = 9.0, hmax = 9.0; /* continuous alone: the regulation's shortest gust */
    for (int h = 0; c->gust.has_discrete && h < c->gust.n_gradients; h++) {
        hmin = h ? fmin(hmin, c->gust.gradients[h]) : c->gust.gradients[h];
        hmax = h ? fmax(hmax, c->gust.gradients[h]) : c->gust.gradients[h];
    }
    int rc = fv_gust_grid(md, out->speed, out->b_ref, hmin, hmax, c->gust.f_max, c->gust.df, &out->n, &out->dt, err);
    double keep = 2.0 * hmax / out->speed + 5.0 * 2.0 * PI / md->omega[0];
    out->n_write = (int)fmin((double)out->n, ceil(keep / out->dt) + 1);
    *hmin_used = hmin;
    return rc;
}

int fv_gust_analysis_run(const fv_case *c, const fv_mesh *m, int deformed, const fv_gust_analysis_opts *o, fv_gust_analysis *out,
                    fv_error *err)
{
    memset(out, 0, sizeof *out);
    double t0 = fv_monotonic_seconds();
    if (!c->has_gust)
        return fv_fail(err, FV_ERR_INVALID, "gust: the case has no gust object (docs/GUST.md)");
    if (!c->has_structure || c->structure.model != FV_STRUCT_BEAM)
        return fv_fail(err, FV_ERR_INVALID, "gust: the force summation needs the beam's mass matrix: structure.model "
                                            "must be \"beam\"");
    out->deformed = deformed;
    out->speed = c->flow.speed;
    out->density = c->flow.density;
    out->q = 0.5 * out->density * out->speed * out->speed;
    out->b_ref = c->gust.semichord > 0.0 ? c->gust.semichord : 0.5 * c->c_ref;
    out->nb = m->nb;
    out->n_panels = m->n_panels;
    out->station_static = calloc(3 * (size_t)(m->nb + 1), sizeof *out->station_static);
    out->station_y = calloc((size_t)m->nb + 1, sizeof *out->station_y);
    double *xyz = malloc(3 * (size_t)m->n_nodes * sizeof *xyz);
    fv_structure_solver st = {0};
    fv_modes md = {0};
    fv_gust_aero ga = {0};
    fv_section_item *items = NULL;
    double *inertia = NULL, *tip = NULL;
    int n_items = 0, have_st = 0;
    double hmin_used = 9.0;
    int rc = !out->station_static || !out->station_y || !xyz ? fv_fail(err, FV_ERR_NOMEM, "gust") : FV_OK;
    if (!rc)
        rc = structure_state(c, m, deformed, o, &st, &have_st, xyz, &md, out, err);
    if (!rc)
        rc = fv_gust_beam_inertia_items(&st, m, c->flutter.prestress, md.n_modes, &items, &n_items, err);
    int nl = FV_GUST_N_LOADS(m->nb);
    if (!rc) {
        inertia = malloc((size_t)nl * md.n_modes * sizeof *inertia);
        tip = malloc((size_t)md.n_modes * sizeof *tip);
        out->freq_hz = malloc((size_t)md.n_modes * sizeof *out->freq_hz);
        rc = !inertia || !tip || !out->freq_hz ? fv_fail(err, FV_ERR_NOMEM, "gust: inertia rows") : FV_OK;
    }
    if (!rc)
        rc = fv_gust_inertia_rows(m, xyz, fv_section_axis_fraction(c), &md, items, n_items, inertia, tip, err);
    if (!rc)
        rc = time_grid(c, &md, out, &hmin_used, err);
    out->seconds_setup = fv_monotonic_seconds() - t0;
    say(o, rc, "structure, static state and %g modes: %.2f s", md.n_modes, out->seconds_setup);
    double t1 = fv_monotonic_seconds();
    if (!rc)
        rc = gust_table(c, m, xyz, &md, out->b_ref, out->speed, out->n, out->dt, hmin_used, o, &ga, err);
    out->n_k = ga.n_k;
    out->x_ref = ga.x_ref;
    out->seconds_table = fv_monotonic_seconds() - t1;
    say(o, rc, "gust table, %g reduced frequencies: %.2f s", ga.n_k, out->seconds_table);
    fv_gust_model gm = {.modes = &md, .aero = &ga, .inertia = inertia, .tip = tip, .speed = out->speed,
                        .density = out->density, .structural_damping = c->gust.structural_damping};
    if (!rc)
        progress(o, c, &gm, 0);
    t1 = fv_monotonic_seconds();
    if (!rc && c->gust.has_discrete)
        rc = discrete(c, &gm, o, out, err);
    out->seconds_discrete = fv_monotonic_seconds() - t1;
    if (c->gust.has_discrete)
        say(o, rc, "%g discrete gradients: %.2f s", c->gust.n_gradients, out->seconds_discrete);
    t1 = fv_monotonic_seconds();
    if (!rc && c->gust.has_continuous)
        rc = continuous(c, &gm, out, md.omega[0], err);
    if (!rc && c->gust.has_continuous)
        progress(o, c, &gm, fv_gust_analysis_n_steps(c) - 1);
    out->seconds_continuous = fv_monotonic_seconds() - t1;
    if (c->gust.has_continuous)
        say(o, rc, "turbulence, step %.4g rad/s: %.2f s", out->d_omega, out->seconds_continuous);
    out->seconds = fv_monotonic_seconds() - t0;
    if (have_st && st.destroy)
        st.destroy(st.ctx);
    fv_modes_free(&md);
    fv_gust_aero_free(&ga);
    free(items);
    free(inertia);
    free(tip);
    free(xyz);
    if (rc)
        fv_gust_analysis_free(out);
    return rc;
}
