/* The fv_solver handle: owns copies of the case and the mesh, the panel
 * geometry, the LU factorisation of the influence system and the basis
 * solutions and fields (solver_internal.h says why two bases suffice).
 * The cache rule is the whole point of this file: unchanged nodes reuse
 * everything, a flow change only recombines the bases, changed nodes
 * rebuild the geometry, reassemble and refactorise, and the previous
 * factorisation stays reachable for a later stale-factor preconditioner. */
#define _DEFAULT_SOURCE /* madvise */
#include "solver_internal.h"

#include <lapacke.h>
#include <sys/mman.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The N x N buffers: first touching 8 N^2 bytes of fresh 4 KiB pages costs
 * as much as the whole assembly here, so ask for transparent huge pages
 * (Linux; elsewhere, or if refused, this is a plain aligned allocation). */
static double *alloc_matrix(size_t n)
{
    void *p = NULL;
    size_t bytes = n * n * sizeof(double);
    if (posix_memalign(&p, (size_t)2 << 20, bytes) != 0)
        return NULL;
#ifdef MADV_HUGEPAGE
    madvise(p, bytes, MADV_HUGEPAGE);
#endif
    return p;
}

static void free_factors(fv_solver *s)
{
    for (int k = 0; k < 2; k++) {
        free(s->lu[k]);
        free(s->ipiv[k]);
        s->lu[k] = NULL;
        s->ipiv[k] = NULL;
    }
    s->cur = -1;
    s->prev_valid = 0;
}

static void free_basis(fv_solver *s)
{
    free(s->g_basis);
    free(s->field_a);
    free(s->field_b);
    free(s->work);
    s->g_basis = s->field_a = s->field_b = s->work = NULL;
    s->work_len = 0;
    s->basis_valid = 0;
}

int fv_solver_create(const fv_case *c, const fv_mesh *m, fv_solver **out, fv_error *err)
{
    if (!c || !m || !out)
        return fv_fail(err, FV_ERR_INVALID, "fv_solver_create: NULL argument");
    *out = NULL;
    if (m->nb < 1 || m->npc < 1 || m->n_nodes != (m->nb + 1) * (m->npc + 1) || !m->xyz)
        return fv_fail(err, FV_ERR_INVALID, "mesh: inconsistent sizes (nb %d, npc %d, n_nodes %d)",
                       m->nb, m->npc, m->n_nodes);
    int rc0 = fv_case_validate(c, err);
    if (rc0)
        return rc0;
    if (!(c->s_ref > 0.0) || !(c->c_ref > 0.0) || !(c->b_ref > 0.0))
        return fv_fail(err, FV_ERR_INVALID, "reference: area, chord and span must be > 0");
    fv_solver *s = calloc(1, sizeof *s);
    if (!s)
        return fv_fail(err, FV_ERR_NOMEM, "solver handle");
    s->cur = -1;
    int rc = fv_case_copy(&s->c, c, err);
    if (rc) {
        free(s);
        return rc;
    }
    rc = fv_mesh_copy(&s->m, m, err);
    if (rc) {
        fv_case_free(&s->c);
        free(s);
        return rc;
    }
    s->geo_xyz = malloc(sizeof(double) * 3 * (size_t)m->n_nodes);
    if (!s->geo_xyz) {
        fv_solver_destroy(s);
        return fv_fail(err, FV_ERR_NOMEM, "solver node copy");
    }
    *out = s;
    return FV_OK;
}

void fv_solver_destroy(fv_solver *s)
{
    if (!s)
        return;
    free_factors(s);
    free_basis(s);
    fv_solver_free_geometry(s);
    free(s->geo_xyz);
    fv_mesh_free(&s->m);
    fv_case_free(&s->c);
    free(s);
}

static int same_nodes(const fv_solver *s, const double *xyz)
{
    size_t n = 3 * (size_t)s->m.n_nodes;
    double tol = s->c.solver.geometry_tolerance;
    if (!(tol > 0.0))
        return memcmp(xyz, s->geo_xyz, n * sizeof *xyz) == 0;
    for (size_t k = 0; k < n; k++)
        if (!(fabs(xyz[k] - s->geo_xyz[k]) <= tol))
            return 0;
    return 1;
}

static int ensure_basis_arrays(fv_solver *s, fv_error *err)
{
    if (s->g_basis)
        return FV_OK;
    const fv_panels *g = &s->g;
    size_t na = (size_t)g->n_wing;
    size_t nb = s->c.solver.loads == FV_LOADS_KJ ? (size_t)g->n_piece : (size_t)g->n_wing;
    size_t nw = 3 * (size_t)(g->n_sys > g->n_piece ? g->n_sys : g->n_piece);
    s->g_basis = malloc(sizeof(double) * 2 * (size_t)g->n_sys);
    s->field_a = malloc(sizeof(double) * 6 * na);
    s->field_b = malloc(sizeof(double) * 6 * nb);
    s->work = malloc(sizeof(double) * nw);
    s->work_len = nw;
    if (!s->g_basis || !s->field_a || !s->field_b || !s->work) {
        free_basis(s);
        return fv_fail(err, FV_ERR_NOMEM, "solver basis arrays (%zu panels)", na);
    }
    return FV_OK;
}

/* Assemble into the free LU buffer, factorise, make it current. */
static int refactorise(fv_solver *s, fv_error *err)
{
    const int n = s->g.n_sys;
    int k = s->cur < 0 ? 0 : 1 - s->cur;
    if (!s->lu[k]) {
        s->lu[k] = alloc_matrix((size_t)n);
        s->ipiv[k] = malloc(sizeof(int) * (size_t)n);
        if (!s->lu[k] || !s->ipiv[k]) {
            free(s->lu[k]);
            free(s->ipiv[k]);
            s->lu[k] = NULL;
            s->ipiv[k] = NULL;
            return fv_fail(err, FV_ERR_NOMEM, "influence matrix %d x %d", n, n);
        }
    }
    double t0 = now_s();
    fv_influence_assemble(&s->g, s->lu[k], s->work);
    s->st.n_assemble++;
    double t1 = now_s();
    lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, s->lu[k], n, s->ipiv[k]);
    s->st.n_factorise++;
    double t2 = now_s();
    s->st.t_assemble = t1 - t0;
    s->st.t_factorise = t2 - t1;
    if (info != 0) {
        /* the buffer is garbage now; the previous factorisation is untouched */
        return fv_fail(err, FV_ERR_SINGULAR, "influence matrix: singular (dgetrf info %d)", (int)info);
    }
    s->prev_valid = s->cur >= 0;
    s->cur = k;
    return FV_OK;
}

/* Basis solutions (one dgetrs with two right-hand sides) and fields. */
static int solve_basis(fv_solver *s, fv_error *err)
{
    const fv_panels *g = &s->g;
    const int n = g->n_sys;
    double t0 = now_s();
    double *gx = s->g_basis, *gz = s->g_basis + n;
    for (int m = 0; m < n; m++) {
        gx[m] = -g->nx[m];
        gz[m] = -g->nz[m];
    }
    lapack_int info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', n, 2, s->lu[s->cur], n,
                                     s->ipiv[s->cur], s->g_basis, n);
    s->st.n_solve++;
    if (info != 0)
        return fv_fail(err, FV_ERR_SINGULAR, "influence system: dgetrs info %d", (int)info);
    for (int m = 0; m < 2 * n; m++)
        if (!isfinite(s->g_basis[m]))
            return fv_fail(err, FV_ERR_SINGULAR, "influence system: non-finite circulation at panel %d",
                           m % n);
    double t1 = now_s();
    int kj = s->c.solver.loads == FV_LOADS_KJ;
    fv_influence_field(g, kj ? FV_FIELD_BOUND_MID : FV_FIELD_BACKWASH, gx, gz, s->field_a, s->work);
    fv_influence_field(g, kj ? FV_FIELD_PIECES : FV_FIELD_SIDEWASH, gx, gz, s->field_b, s->work);
    double t2 = now_s();
    s->st.t_solve = t1 - t0;
    s->st.t_loads = t2 - t1; /* the O(N^2) part of the loads; loads.c adds its O(N) part */
    s->basis_valid = 1;
    return FV_OK;
}

int fv_solver_solve(fv_solver *s, const double *xyz, const fv_flow *flow,
                    fv_results *res, fv_error *err)
{
    if (!s || !res)
        return fv_fail(err, FV_ERR_INVALID, "fv_solver_solve: NULL argument");
    if (res->n_panels != s->m.n_panels || res->n_strips != s->m.nb || res->n_nodes != s->m.n_nodes)
        return fv_fail(err, FV_ERR_INVALID,
                       "results: sized for %d panels, %d strips, %d nodes; mesh has %d, %d, %d",
                       res->n_panels, res->n_strips, res->n_nodes, s->m.n_panels, s->m.nb, s->m.n_nodes);
    const fv_flow *fl = flow ? flow : &s->c.flow;
    if (!(fl->speed > 0.0) || !isfinite(fl->speed))
        return fv_fail(err, FV_ERR_INVALID, "flow.speed: must be > 0");
    if (!(fl->density > 0.0) || !isfinite(fl->density))
        return fv_fail(err, FV_ERR_INVALID, "flow.density: must be > 0");
    if (!isfinite(fl->alpha_deg) || !isfinite(fl->cd0))
        return fv_fail(err, FV_ERR_INVALID, "flow: alpha_deg and cd0 must be finite");
    int rcf = fv_check_sideslip(fl->beta_deg, "flow.beta_deg", err);
    if (!rcf)
        rcf = fv_check_mach(fl->mach, "flow.mach", err);
    if (rcf)
        return rcf;
    if (!(fabs(fl->alpha_deg) < 90.0))
        return fv_fail(err, FV_ERR_INVALID, "flow.alpha_deg: %g is not in (-90, 90)", fl->alpha_deg);
    /* Pressures are forces / q and coefficients loads / q: q must be an
     * ordinary positive number, not an overflow or an underflow. */
    double q = 0.5 * fl->density * fl->speed * fl->speed;
    if (!isnormal(q) || !isnormal(1.0 / q))
        return fv_fail(err, FV_ERR_INVALID, "flow: dynamic pressure 0.5 density speed^2 = %g is out of range",
                       q);
    const double *nodes = xyz ? xyz : s->m.xyz;
    double t_start = now_s();
    s->st.t_geometry = s->st.t_assemble = s->st.t_factorise = 0.0;
    s->st.t_solve = s->st.t_loads = s->st.t_drag = 0.0;
    int refactored = 0;

    /* The stretched lattice depends on Mach: a Mach change is a geometry change. */
    if (!s->have_geo || fl->mach != s->geo_mach || !same_nodes(s, nodes)) {
        double t0 = now_s();
        s->have_geo = 0;
        s->basis_valid = 0;
        int rc = fv_solver_build_geometry(s, nodes, fl->mach, err);
        if (rc)
            return rc;
        s->geo_mach = fl->mach;
        memcpy(s->geo_xyz, nodes, sizeof(double) * 3 * (size_t)s->m.n_nodes);
        s->have_geo = 1;
        s->st.n_geometry++;
        s->st.t_geometry = now_s() - t0;
    }
    if (!s->basis_valid) {
        int rc = ensure_basis_arrays(s, err);
        if (!rc)
            rc = refactorise(s, err);
        if (!rc)
            rc = solve_basis(s, err);
        if (rc)
            return rc;
        refactored = 1;
    }
    double t_drag = 0.0, t0 = now_s();
    int rc = fv_loads_compute(s, fl, res, err, &t_drag);
    if (rc)
        return rc;
    rc = fv_results_check_finite(res, err);
    if (rc)
        return rc;
    s->st.t_loads += now_s() - t0 - t_drag;
    s->st.t_drag = t_drag;
    res->refactorised = refactored;
    s->st.t_total = now_s() - t_start;
    return FV_OK;
}

int fv_solver_results_alloc(const fv_solver *s, fv_results *res, fv_error *err)
{
    return fv_results_alloc(res, s->m.n_panels, s->m.nb, s->m.n_nodes, err);
}

size_t fv_solver_bytes(const fv_solver *s)
{
    size_t b = sizeof *s + fv_solver_geometry_bytes(s) + sizeof(double) * 6 * (size_t)s->m.n_nodes;
    size_t n = (size_t)s->g.n_sys;
    for (int k = 0; k < 2; k++)
        if (s->lu[k])
            b += n * n * sizeof(double) + n * sizeof(int);
    if (s->g_basis)
        b += sizeof(double) * (2 * n + 6 * (size_t)s->g.n_wing + 6 * (size_t)s->g.n_piece + s->work_len);
    return b;
}

void fv_solver_get_stats(const fv_solver *s, fv_solver_stats *st)
{
    *st = s->st;
    st->bytes = fv_solver_bytes(s);
}

const fv_mesh *fv_solver_mesh(const fv_solver *s) { return &s->m; }
const fv_case *fv_solver_case(const fv_solver *s) { return &s->c; }

void fv_solver_release(fv_solver *s)
{
    if (!s)
        return;
    free_factors(s);
    free_basis(s);
}

int fv_solver_previous_factor(const fv_solver *s, const double **lu, const int **ipiv, int *n)
{
    if (!s || s->cur < 0 || !s->prev_valid)
        return 0;
    int k = 1 - s->cur;
    if (lu)
        *lu = s->lu[k];
    if (ipiv)
        *ipiv = s->ipiv[k];
    if (n)
        *n = s->g.n_sys;
    return 1;
}
