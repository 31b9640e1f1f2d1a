/* The beam as an fv_structure_solver on the aerodynamic mesh. The beam runs
 * along the elastic axis with a node at every aerodynamic station i (the
 * simplest link that is exact: each aero node is rigidly attached to the
 * cross-section of its own station, so no interpolation is involved),
 * optionally refined by an integer factor when structure.elements asks for
 * more elements than strips. Aero nodal forces are applied at their points
 * on the rigid sections (force + moment with the finite rotation, see
 * loads.c) and the deformed aero nodes are x_beam + u + R arm. */
#include "flexvlm/beam.h"
#include "flexvlm/coupling.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    fv_beam *beam;
    int nb, refine, n_aero;
    int n_loads;         /* structure.point_loads, linked after the aero nodes */
    int *point_node;     /* n_aero + n_loads: beam node of each linked point */
    double *point_arm;   /* 3 (n_aero + n_loads) */
    double *load_force;  /* 3 n_loads: the case's point loads at full ramp */
    double *point_force; /* 3 (n_aero + n_loads): work, the forces of one solve */
} beam_ctx;

static int beam_solve(void *ctx, const fv_struct_loads *loads, double *xyz_out, fv_error *err);
static int beam_section_items(void *ctx, const fv_case *c, const fv_mesh *m, const double *xyz, double ramp,
                              fv_section_item *items, int cap, int *n, fv_error *err);

static void beam_destroy(void *ctx)
{
    beam_ctx *b = ctx;
    if (!b)
        return;
    fv_beam_destroy(b->beam);
    free(b->point_node);
    free(b->point_arm);
    free(b->load_force);
    free(b->point_force);
    free(b);
}

static void station_point(const fv_case *c, const fv_mesh *m, int i, double p[3])
{
    if (m->ea_row >= 0) {
        memcpy(p, &m->xyz[3 * fv_mesh_node(m, i, m->ea_row)], sizeof(double) * 3);
        return;
    }
    const double *le = &m->xyz[3 * fv_mesh_node(m, i, 0)], *te = &m->xyz[3 * fv_mesh_node(m, i, m->npc)];
    double f = c->structure.axis_chord_fraction;
    for (int k = 0; k < 3; k++)
        p[k] = le[k] + f * (te[k] - le[k]);
}

/* The beam node nearest to p (the first of equally near ones). */
static int nearest_node(const double *xyz, int n, const double p[3])
{
    int best = 0;
    double dbest = INFINITY;
    for (int k = 0; k < n; k++) {
        double dx = xyz[3 * k] - p[0], dy = xyz[3 * k + 1] - p[1], dz = xyz[3 * k + 2] - p[2];
        double d = dx * dx + dy * dy + dz * dz;
        if (d < dbest) {
            dbest = d;
            best = k;
        }
    }
    return best;
}

static int check_inputs(const fv_case *c, const fv_mesh *m, fv_error *err)
{
    if (!c || !m || !m->xyz || !m->strip_region)
        return fv_fail(err, FV_ERR_INVALID, "beam structure: case and mesh are required");
    if (c->structure.model == FV_STRUCT_CALCULIX)
        return fv_fail(err, FV_ERR_INVALID, "structure.model: \"calculix\" is not the beam");
    if (!c->structure.sections)
        return fv_fail(err, FV_ERR_INVALID, "structure: section properties missing (one per region)");
    if (m->nb < 1 || m->npc < 1 || m->n_nodes != (m->nb + 1) * (m->npc + 1))
        return fv_fail(err, FV_ERR_INVALID, "beam structure: mesh sizes inconsistent (nb %d, npc %d, nodes %d)",
                       m->nb, m->npc, m->n_nodes);
    if (m->ea_row > m->npc)
        return fv_fail(err, FV_ERR_INVALID, "mesh.ea_row: %d beyond the trailing edge row %d", m->ea_row, m->npc);
    if (c->structure.elements < 0)
        return fv_fail(err, FV_ERR_INVALID, "structure.elements: must be >= 0 (got %d)", c->structure.elements);
    for (int i = 0; i < m->nb; i++)
        if (m->strip_region[i] < 0 || m->strip_region[i] >= c->n_regions)
            return fv_fail(err, FV_ERR_INVALID, "mesh.strip_region[%d]: %d is not a region", i, m->strip_region[i]);
    return FV_OK;
}

int fv_beam_structure_create(const fv_case *c, const fv_mesh *m, const fv_beam_options *opt,
                             fv_structure_solver *out, fv_error *err)
{
    memset(out, 0, sizeof *out);
    int rc = check_inputs(c, m, err);
    if (rc)
        return rc;
    int nb = m->nb, refine = c->structure.elements > nb ? (c->structure.elements + nb - 1) / nb : 1;
    int ne = nb * refine, n = ne + 1;
    beam_ctx *b = calloc(1, sizeof *b);
    double *xyz = malloc(sizeof(double) * 3 * (size_t)n), *ref = malloc(sizeof(double) * 3 * (size_t)ne);
    int *sec = malloc(sizeof(int) * (size_t)ne);
    int npl = c->structure.n_point_loads > 0 && c->structure.point_loads ? c->structure.n_point_loads : 0;
    int npm = c->structure.n_point_masses > 0 && c->structure.point_masses ? c->structure.n_point_masses : 0;
    size_t npts = (size_t)m->n_nodes + (size_t)npl;
    fv_beam_point_mass *pm = npm ? calloc((size_t)npm, sizeof *pm) : NULL;
    if (b) {
        b->n_loads = npl;
        b->point_node = malloc(sizeof(int) * npts);
        b->point_arm = malloc(sizeof(double) * 3 * npts);
        b->point_force = malloc(sizeof(double) * 3 * npts);
        b->load_force = malloc(sizeof(double) * 3 * (size_t)(npl ? npl : 1));
    }
    if (!b || !xyz || !ref || !sec || (npm && !pm) || !b->point_node || !b->point_arm || !b->point_force ||
        !b->load_force) {
        free(xyz);
        free(ref);
        free(sec);
        free(pm);
        beam_destroy(b);
        return fv_fail(err, FV_ERR_NOMEM, "beam structure: %d nodes", n);
    }
    b->nb = nb;
    b->refine = refine;
    b->n_aero = m->n_nodes;
    for (int i = 0; i < nb; i++) {
        double pa[3], pb[3], chord[3];
        station_point(c, m, i, pa);
        station_point(c, m, i + 1, pb);
        for (int k = 0; k < 3; k++)
            chord[k] = m->xyz[3 * fv_mesh_node(m, i, m->npc) + k] - m->xyz[3 * fv_mesh_node(m, i, 0) + k] +
                       m->xyz[3 * fv_mesh_node(m, i + 1, m->npc) + k] - m->xyz[3 * fv_mesh_node(m, i + 1, 0) + k];
        for (int s = 0; s < refine; s++) {
            int e = i * refine + s;
            for (int k = 0; k < 3; k++) {
                xyz[3 * e + k] = pa[k] + (double)s / refine * (pb[k] - pa[k]);
                ref[3 * e + k] = chord[k];
            }
            sec[e] = m->strip_region[i];
        }
        if (i == nb - 1)
            memcpy(&xyz[3 * ne], pb, sizeof pb);
    }
    for (int j = 0; j <= m->npc; j++)
        for (int i = 0; i <= nb; i++) {
            int p = fv_mesh_node(m, i, j);
            double s[3];
            station_point(c, m, i, s);
            b->point_node[p] = i * refine;
            for (int k = 0; k < 3; k++)
                b->point_arm[3 * p + k] = m->xyz[3 * p + k] - s[k];
        }
    /* point masses and loads: rigidly linked to the nearest beam node */
    for (int p = 0; p < npm; p++) {
        const fv_point_mass *x = &c->structure.point_masses[p];
        pm[p].node = nearest_node(xyz, n, x->position);
        pm[p].mass = x->mass;
        for (int k = 0; k < 3; k++) {
            pm[p].arm[k] = x->position[k] - xyz[3 * pm[p].node + k];
            pm[p].inertia[k] = x->inertia[k];
        }
    }
    for (int p = 0; p < npl; p++) {
        const fv_point_load *x = &c->structure.point_loads[p];
        int q = m->n_nodes + p, k = nearest_node(xyz, n, x->position);
        b->point_node[q] = k;
        for (int i = 0; i < 3; i++) {
            b->point_arm[3 * q + i] = x->position[i] - xyz[3 * k + i];
            b->load_force[3 * p + i] = x->force[i];
        }
    }
    fv_beam_def d = {.n_nodes = n,
                     .xyz = xyz,
                     .chord_ref = ref,
                     .sections = c->structure.sections,
                     .element_section = sec,
                     .n_sections = c->n_regions,
                     .gravity = c->structure.gravity * fv_trim_load_factor(c), /* nz g when trimmed */
                     .n_point_masses = npm,
                     .point_masses = pm};
    rc = fv_beam_create(&d, opt, &b->beam, err);
    free(xyz);
    free(ref);
    free(sec);
    free(pm);
    if (rc) {
        beam_destroy(b);
        return rc;
    }
    out->name = "beam";
    out->ctx = b;
    out->solve = beam_solve;
    out->destroy = beam_destroy;
    out->section_items = beam_section_items;
    return FV_OK;
}

static int to_beam_loads(const beam_ctx *b, const fv_struct_loads *loads, fv_beam_loads *bl, fv_error *err)
{
    if (!loads || !loads->node_force || loads->n_nodes != b->n_aero)
        return fv_fail(err, FV_ERR_INVALID, "beam structure loads: node_force for %d aerodynamic nodes required",
                       b->n_aero);
    if (!isfinite(loads->ramp))
        return fv_fail(err, FV_ERR_INVALID, "beam structure loads.ramp: not finite");
    /* the point loads are dead loads of the case: they ramp with gravity */
    const double *force = loads->node_force;
    if (b->n_loads > 0) {
        memcpy(b->point_force, loads->node_force, sizeof(double) * 3 * (size_t)b->n_aero);
        for (int i = 0; i < 3 * b->n_loads; i++)
            b->point_force[3 * b->n_aero + i] = loads->ramp * b->load_force[i];
        force = b->point_force;
    }
    fv_beam_loads t = {.n_points = b->n_aero + b->n_loads,
                       .point_node = b->point_node,
                       .point_arm = b->point_arm,
                       .point_force = force,
                       .gravity_scale = loads->ramp};
    *bl = t;
    return FV_OK;
}

static int solve_with(beam_ctx *b, const fv_beam_loads *bl, double *xyz_out, fv_error *err)
{
    int rc = fv_beam_solve(b->beam, bl, err);
    /* written on failure too: the last converged shape, for partial results */
    for (int p = 0; p < b->n_aero; p++)
        fv_beam_point_position(b->beam, b->point_node[p], &b->point_arm[3 * p], &xyz_out[3 * p]);
    return rc;
}

static int beam_solve(void *ctx, const fv_struct_loads *loads, double *xyz_out, fv_error *err)
{
    beam_ctx *b = ctx;
    fv_beam_loads bl;
    int rc = to_beam_loads(b, loads, &bl, err);
    return rc ? rc : solve_with(b, &bl, xyz_out, err);
}

int fv_beam_structure_solve_extra(const fv_structure_solver *s, const fv_struct_loads *aero,
                                  const double *beam_force, const double *beam_moment, double *xyz_out,
                                  fv_error *err)
{
    if (!fv_beam_structure_beam(s))
        return fv_fail(err, FV_ERR_INVALID, "structure solver: not a beam");
    beam_ctx *b = s->ctx;
    fv_beam_loads bl = {0};
    if (aero) {
        int rc = to_beam_loads(b, aero, &bl, err);
        if (rc)
            return rc;
    }
    bl.node_force = beam_force;
    bl.node_moment = beam_moment;
    return solve_with(b, &bl, xyz_out, err);
}

fv_beam *fv_beam_structure_beam(const fv_structure_solver *s)
{
    if (!s || s->solve != beam_solve || !s->ctx)
        return NULL;
    return ((beam_ctx *)s->ctx)->beam;
}

int fv_beam_structure_station_node(const fv_structure_solver *s, int i)
{
    if (!fv_beam_structure_beam(s))
        return -1;
    const beam_ctx *b = s->ctx;
    return i < 0 || i > b->nb ? -1 : i * b->refine;
}

int fv_beam_structure_nodal_loads(const fv_structure_solver *s, const fv_struct_loads *loads, double *force,
                                  double *moment, fv_error *err)
{
    if (!fv_beam_structure_beam(s))
        return fv_fail(err, FV_ERR_INVALID, "structure solver: not a beam");
    const beam_ctx *b = s->ctx;
    fv_beam_loads bl;
    int rc = to_beam_loads(b, loads, &bl, err);
    return rc ? rc : fv_beam_nodal_loads(b->beam, &bl, force, moment, err);
}

int fv_beam_structure_modes(const fv_structure_solver *s, int n_modes, fv_modes *out, fv_error *err)
{
    return fv_beam_structure_modes_kind(s, FV_BEAM_K_TANGENT, n_modes, out, err);
}

int fv_beam_structure_modes_kind(const fv_structure_solver *s, fv_beam_modal_stiffness kind, int n_modes,
                                 fv_modes *out, fv_error *err)
{
    fv_beam *beam = fv_beam_structure_beam(s);
    if (!beam)
        return fv_fail(err, FV_ERR_INVALID, "structure solver: not a beam");
    if (!out)
        return fv_fail(err, FV_ERR_INVALID, "beam modes: NULL output");
    const beam_ctx *b = s->ctx;
    int n = fv_beam_n_nodes(beam), nd = fv_beam_n_dof(beam);
    if (n_modes < 1 || n_modes > nd)
        return fv_fail(err, FV_ERR_INVALID, "beam modes: n_modes %d must be in 1..%d (the beam's degrees of freedom)",
                       n_modes, nd);
    double *omega = malloc(sizeof(double) * (size_t)n_modes);
    double *phi = malloc(sizeof(double) * 6 * (size_t)n * (size_t)n_modes);
    double *rarm = malloc(sizeof(double) * 3 * (size_t)b->n_aero);
    int rc = !omega || !phi || !rarm ? fv_fail(err, FV_ERR_NOMEM, "beam modes") : FV_OK;
    if (!rc)
        rc = fv_beam_modes_kind(beam, kind, n_modes, omega, phi, err);
    if (!rc)
        rc = fv_modes_alloc(out, n_modes, b->n_aero, err);
    if (!rc) {
        /* the current arms R_k a of the linked aero nodes */
        for (int p = 0; p < b->n_aero; p++) {
            double R[9];
            const double *a = &b->point_arm[3 * p];
            fv_beam_node_rotation_matrix(beam, b->point_node[p], R);
            for (int i = 0; i < 3; i++)
                rarm[3 * p + i] = R[3 * i] * a[0] + R[3 * i + 1] * a[1] + R[3 * i + 2] * a[2];
        }
        for (int md = 0; md < n_modes; md++) {
            out->omega[md] = omega[md];
            out->gen_mass[md] = 1.0;
            for (int p = 0; p < b->n_aero; p++) {
                const double *ph = &phi[(size_t)md * 6 * n + 6 * (size_t)b->point_node[p]], *r = &rarm[3 * p];
                double *x = &out->shape[3 * ((size_t)md * b->n_aero + p)];
                x[0] = ph[0] + ph[4] * r[2] - ph[5] * r[1];
                x[1] = ph[1] + ph[5] * r[0] - ph[3] * r[2];
                x[2] = ph[2] + ph[3] * r[1] - ph[4] * r[0];
            }
        }
    }
    free(omega);
    free(phi);
    free(rarm);
    return rc;
}

void fv_beam_structure_tip_displacement(const fv_structure_solver *s, double u[3])
{
    fv_beam *beam = fv_beam_structure_beam(s);
    u[0] = u[1] = u[2] = 0.0;
    if (beam)
        fv_beam_node_displacement(beam, fv_beam_n_nodes(beam) - 1, u);
}

/* The weight (nz g, ramped like the dynamic pressure), the point masses and
 * the case's point loads, at the points the beam applies them: stations in
 * aerodynamic node-line units (beam node k is line k / refine). */
static int beam_section_items(void *ctx, const fv_case *c, const fv_mesh *m, const double *xyz, double ramp,
                              fv_section_item *items, int cap, int *n, fv_error *err)
{
    (void)c;
    (void)m;
    const beam_ctx *b = ctx;
    const int deformed = xyz != NULL; /* on the beam's own last shape */
    int nw = 0;
    int rc = fv_beam_weight_items(b->beam, deformed, ramp, NULL, 0, &nw, err);
    if (rc)
        return rc;
    *n = nw + b->n_loads;
    if (!items || cap < *n)
        return FV_OK;
    if ((rc = fv_beam_weight_items(b->beam, deformed, ramp, items, cap, &nw, err)))
        return rc;
    for (int p = 0; p < nw; p++)
        items[p].station /= b->refine;
    for (int p = 0; p < b->n_loads; p++) {
        fv_section_item *it = &items[nw + p];
        int q = b->n_aero + p, k = b->point_node[q];
        const double *arm = &b->point_arm[3 * q];
        memset(it, 0, sizeof *it);
        it->station = (double)k / b->refine;
        if (deformed) {
            fv_beam_point_position(b->beam, k, arm, it->point);
        } else {
            fv_beam_node_position(b->beam, k, it->point);
            for (int i = 0; i < 3; i++)
                it->point[i] += arm[i];
        }
        for (int i = 0; i < 3; i++)
            it->force[i] = ramp * b->load_force[3 * p + i];
    }
    return FV_OK;
}
