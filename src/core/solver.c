/* The fv_solver handle: owns copies of the case and the mesh, the panel
 * geometry, the LU factorisation of the influence system and the basis
 * solutions and fields (solver_internal.h says why two bases suffice).
 * The cache rule is the whole point of this file: unchanged nodes reuse
 * everything, a flow change only recombines the bases, changed nodes
 * rebuild the geometry and reassemble, then refactorise or solve by GMRES
 * on the older factors (solver_resolve.c). */
#include "solver_internal.h"
#include "parallel.h"
#include "results_plausible.h"
#include "flexvlm/clock.h"
#include "flexvlm_intree/validated.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static void free_basis(fv_solver *s)
{
    free(s->g_basis);
    free(s->field_a);
    free(s->field_b);
    s->g_basis = s->field_a = s->field_b = NULL;
    s->basis_valid = 0;
    s->have_solution = 0;
}

/* What both entry points check before the case: the arguments and the mesh
 * against itself. */
static int create_checks(const fv_case *c, const fv_mesh *m, fv_solver **out, fv_error *err)
{
    if (!c || !m || !out)
        return fv_fail(err, FV_ERR_INVALID, "fv_solver_create: NULL argument");
    *out = NULL;
    if (m->nb < 1 || m->npc < 1 || m->n_nodes != (m->nb + 1) * (m->npc + 1) || !m->xyz)
        return fv_fail(err, FV_ERR_INVALID, "mesh: inconsistent sizes (nb %d, npc %d, n_nodes %d)",
                       m->nb, m->npc, m->n_nodes);
    return FV_OK;
}

static int create(const fv_case *c, const fv_mesh *m, fv_solver **out, fv_error *err)
{
    fv_solver *s = calloc(1, sizeof *s);
    if (!s)
        return fv_fail(err, FV_ERR_NOMEM, "solver handle");
    s->n_threads = c->solver.threads > 0 ? c->solver.threads : fv_parallel_online_cores();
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

/* An SDK user's case: validated here (fv_case_validate includes the
 * reference lengths the coefficients divide by). */
int fv_solver_create(const fv_case *c, const fv_mesh *m, fv_solver **out, fv_error *err)
{
    int rc = create_checks(c, m, out, err);
    if (!rc)
        rc = fv_case_validate(c, err);
    return rc ? rc : create(c, m, out, err);
}

/* See flexvlm_intree/validated.h: c has passed fv_case_validate. */
int fv_solver_create_validated(const fv_case *c, const fv_mesh *m, fv_solver **out, fv_error *err)
{
    int rc = create_checks(c, m, out, err);
    return rc ? rc : create(c, m, out, err);
}

void fv_solver_destroy(fv_solver *s)
{
    if (!s)
        return;
    fv_solver_free_matrices(s);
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
    s->g_basis = malloc(sizeof(double) * 2 * (size_t)g->n_sys);
    s->field_a = malloc(sizeof(double) * 6 * na);
    s->field_b = malloc(sizeof(double) * 6 * nb);
    if (!s->g_basis || !s->field_a || !s->field_b) {
        free_basis(s);
        return fv_fail(err, FV_ERR_NOMEM, "solver basis arrays (%zu panels)", na);
    }
    return FV_OK;
}

/* Field by field (no memcmp over padding); -0.0 == 0.0 is the same flow. */
static int same_flow(const fv_flow *a, const fv_flow *b)
{
    return a->speed == b->speed && a->density == b->density && a->alpha_deg == b->alpha_deg &&
           a->beta_deg == b->beta_deg && a->cd0 == b->cd0 && a->mach == b->mach;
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
    /* Every solve: a caller's flow is outside input. */
    const fv_flow *fl = flow ? flow : &s->c.flow;
    int rcf = fv_flow_check(fl, "flow", err);
    if (rcf)
        return rcf;
    const double *nodes = xyz ? xyz : s->m.xyz;
    double t_start = fv_monotonic_seconds();
    s->st.t_geometry = s->st.t_assemble = s->st.t_factorise = 0.0;
    s->st.t_solve = s->st.t_krylov = s->st.t_loads = s->st.t_drag = 0.0;
    s->st.last_path = FV_PATH_REUSED;
    s->st.last_krylov_steps = 0;
    s->st.last_residual = 0.0;

    /* The stretched lattice depends on Mach: a Mach change is a geometry change. */
    if (!s->have_geo || fl->mach != s->geo_mach || !same_nodes(s, nodes)) {
        double t0 = fv_monotonic_seconds();
        s->have_geo = 0;
        s->basis_valid = 0;
        int rc = fv_solver_build_geometry(s, nodes, fl->mach, err);
        if (rc)
            return rc;
        s->geo_mach = fl->mach;
        memcpy(s->geo_xyz, nodes, sizeof(double) * 3 * (size_t)s->m.n_nodes);
        s->have_geo = 1;
        s->st.n_geometry++;
        s->st.t_geometry = fv_monotonic_seconds() - t0;
    }
    if (!s->basis_valid) {
        int rc = ensure_basis_arrays(s, err);
        if (!rc)
            rc = fv_solver_update_basis(s, err);
        if (rc)
            return rc;
    }
    double t_drag = 0.0, t0 = fv_monotonic_seconds();
    int rc = fv_loads_compute(s, fl, res, err, &t_drag);
    if (rc)
        return rc;
    rc = fv_results_check_finite(res, err);
    if (!rc && !s->unchecked)
        rc = fv_results_check_plausible(res, &s->m, nodes, s->c.s_ref, err);
    if (rc)
        return rc;
    s->st.t_loads += fv_monotonic_seconds() - t0 - t_drag;
    s->st.t_drag = t_drag;
    if (s->st.last_path == FV_PATH_REUSED && s->have_flow && !same_flow(&s->last_flow, fl))
        s->st.last_path = FV_PATH_FLOW_ONLY;
    s->last_flow = *fl;
    s->have_flow = 1;
    res->path = s->st.last_path;
    res->refactorised = s->st.last_path == FV_PATH_REFACTORISED ||
                        s->st.last_path == FV_PATH_KRYLOV_REFACTORISED;
    res->krylov = s->st.last_path == FV_PATH_KRYLOV;
    res->krylov_iterations = s->st.last_krylov_steps;
    s->st.t_total = fv_monotonic_seconds() - t_start;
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
    b += fv_solver_matrix_bytes(s);
    if (s->g_basis)
        b += sizeof(double) * (2 * n + 6 * (size_t)s->g.n_wing + 6 * (size_t)s->g.n_piece);
    return b;
}

size_t fv_solver_peak_bytes(const fv_solver *s)
{
    /* the N x N buffers dominate; the O(N) arrays are counted as held now */
    size_t n = (size_t)s->m.n_panels + (s->c.root_gap == FV_ROOT_GAP_DUMMY ? (size_t)s->m.npc : 0);
    size_t one = n * n * sizeof(double) + n * sizeof(int);
    size_t b = fv_solver_bytes(s) - fv_solver_matrix_bytes(s);
    /* "auto"/"krylov": the matrix and, at worst, double factors (normally
     * single ones: 4 N^2 bytes fewer) */
    return b + (s->c.solver.resolve == FV_RESOLVE_REFACTOR ? one : one + n * n * sizeof(double));
}

void fv_solver_get_stats(const fv_solver *s, fv_solver_stats *st)
{
    *st = s->st;
    st->bytes = fv_solver_bytes(s);
}

const fv_mesh *fv_solver_mesh(const fv_solver *s) { return &s->m; }
const fv_case *fv_solver_case(const fv_solver *s) { return &s->c; }

void fv_solver_check_results(fv_solver *s, int on)
{
    if (s)
        s->unchecked = !on;
}

void fv_solver_release(fv_solver *s)
{
    if (!s)
        return;
    fv_solver_free_matrices(s);
    free_basis(s);
}
