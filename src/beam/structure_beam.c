/* The beam as an fv_structure_solver on the aerodynamic mesh. The beam runs
 * along the elastic axis. By default it has a node at every aerodynamic
 * station i, and each aero node is rigidly attached to the cross-section of
 * its own station (exact: no interpolation involved); structure.elements
 * above the number of strips splits every strip by an integer factor.
 * Fewer elements than strips put beam nodes at a subset of the stations
 * (every region boundary among them): an aero node of a station between two
 * beam nodes a, b (fraction t of the way along the axis) is carried rigidly
 * by both, y_a = x_a + u_a + R_a (X - x_a) and likewise y_b, and sits at
 * (1 - t) y_a + t y_b: rigid motions are reproduced exactly and the sections
 * stay rigid up to the element's own deformation. Its force goes to the two
 * nodes with the same weights, each part with its moment about its node:
 * the exact adjoint of that interpolation (virtual work), and statically
 * equivalent to the force at the node in the undeformed shape. Aero nodal
 * forces are applied at their points on the rigid sections (force + moment
 * with the finite rotation, see loads.c). */
#include "flexvlm/beam.h"
#include "flexvlm/coupling.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Links: an aero node has one (weight 1) or two (1 - t, t) links to beam
 * nodes, aero node p owning links first[p] .. first[p + 1] - 1; the case's
 * point loads follow, one link each. The links are the points fv_beam_loads
 * applies forces at. */
typedef struct {
    fv_beam *beam;
    int nb, refine, n_aero;
    int coarse;          /* fewer beam elements than strips */
    int n_loads;         /* structure.point_loads, linked after the aero nodes */
    int n_links;
    int *first;          /* n_aero + 1 */
    int *point_node;     /* n_links: beam node of each link */
    double *point_arm;   /* 3 n_links: undeformed arm from that node */
    double *point_w;     /* n_links: weight */
    double *load_force;  /* 3 n_loads: the case's point loads at full ramp */
    double *point_force; /* 3 n_links: work, the forces of one solve */
    double *node_station; /* n beam nodes: station in aero node-line units */
    int *station_node;   /* nb + 1: beam node at station i, or -1 */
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
    free(b->first);
    free(b->point_node);
    free(b->point_arm);
    free(b->point_w);
    free(b->load_force);
    free(b->point_force);
    free(b->node_station);
    free(b->station_node);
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

/* Stations of the beam nodes, increasing from 0 to nb: every station (and
 * *refine > 1 nodes per strip when elements > nb), or, for fewer elements
 * than strips, about elements of them spread evenly over each run of strips
 * of one region (at least one element per run, so that no element spans a
 * region boundary, where the axis may kink and the section changes).
 * Returns the number of nodes; stations[] has room for nb + 1. */
static int node_stations(const fv_mesh *m, int elements, int *stations, int *refine)
{
    const int nb = m->nb;
    *refine = elements > nb ? (elements + nb - 1) / nb : 1;
    int n = 0;
    if (elements <= 0 || elements >= nb) {
        for (int i = 0; i <= nb; i++)
            stations[n++] = i;
        return n;
    }
    stations[n++] = 0;
    for (int r0 = 0; r0 < nb;) {
        int r1 = r0;
        while (r1 < nb && m->strip_region[r1] == m->strip_region[r0])
            r1++;
        int len = r1 - r0, ne = (int)floor((double)elements * len / nb + 0.5);
        ne = ne < 1 ? 1 : (ne > len ? len : ne);
        for (int e = 1; e <= ne; e++)
            stations[n++] = r0 + (int)floor((double)e * len / ne + 0.5);
        r0 = r1;
    }
    return n;
}

static double distance(const double a[3], const double b[3])
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* The links of the aero nodes (b->first, point_node, point_arm, point_w);
 * stations: the n_st of node_stations; lo: nb + 1 ints of work. */
static void link_aero_nodes(beam_ctx *b, const fv_case *c, const fv_mesh *m, const int *stations, int n_st,
                            int *lo)
{
    int k = 0; /* the beam node at or below station i (coarse beams) */
    for (int i = 0; i <= m->nb; i++) {
        while (k + 1 < n_st && stations[k + 1] <= i)
            k++;
        lo[i] = k;
    }
    int nl = 0;
    for (int p = 0; p < m->n_nodes; p++) {
        int i = p % (m->nb + 1); /* fv_mesh_node(m, i, j) = i + j (nb + 1) */
        b->first[p] = nl;
        int ka = lo[i];
        double s[3];
        station_point(c, m, i, s);
        if (!b->coarse || stations[ka] == i) {
            b->point_node[nl] = b->coarse ? ka : i * b->refine;
            b->point_w[nl] = 1.0;
            for (int d = 0; d < 3; d++)
                b->point_arm[3 * nl + d] = m->xyz[3 * p + d] - s[d];
            nl++;
            continue;
        }
        double pa[3], pb[3];
        station_point(c, m, stations[ka], pa);
        station_point(c, m, stations[ka + 1], pb);
        double t = distance(s, pa) / distance(pb, pa);
        for (int e = 0; e < 2; e++) {
            const double *q = e ? pb : pa;
            b->point_node[nl] = ka + e;
            b->point_w[nl] = e ? t : 1.0 - t;
            for (int d = 0; d < 3; d++)
                b->point_arm[3 * nl + d] = m->xyz[3 * p + d] - q[d];
            nl++;
        }
    }
    b->first[m->n_nodes] = nl;
}

/* The beam node of every station (-1 where a coarse beam has none) and
 * the station of every beam node. */
static void beam_stations(beam_ctx *b, const int *stations, int n)
{
    const int nb = b->nb, refine = b->refine, coarse = b->coarse;
    for (int i = 0; i <= nb; i++)
        b->station_node[i] = coarse ? -1 : i * refine;
    if (coarse)
        for (int k = 0; k < n; k++)
            b->station_node[stations[k]] = k;
    for (int k = 0; k < n; k++)
        b->node_station[k] = coarse ? (double)stations[k] : (double)k / refine;
}

/* The nodes (xyz, n = ne + 1), chord references and sections of the ne
 * elements: the chord direction is the sum of the chords (TE - LE) at
 * the element's two stations (of its strip when strips are split). */
static void beam_elements(const fv_case *c, const fv_mesh *m, const int *stations, int coarse, int refine, int ne,
                          double *xyz, double *ref, int *sec)
{
    for (int e = 0; e < ne; e++) {
        int ia = coarse ? stations[e] : e / refine, ib = coarse ? stations[e + 1] : ia + 1, s = e - ia * refine;
        double pa[3], pb[3];
        station_point(c, m, ia, pa);
        station_point(c, m, ib, pb);
        const double *ta = &m->xyz[3 * fv_mesh_node(m, ia, m->npc)], *la = &m->xyz[3 * fv_mesh_node(m, ia, 0)];
        const double *tb = &m->xyz[3 * fv_mesh_node(m, ib, m->npc)], *lb = &m->xyz[3 * fv_mesh_node(m, ib, 0)];
        for (int k = 0; k < 3; k++) {
            xyz[3 * e + k] = coarse ? pa[k] : pa[k] + (double)s / refine * (pb[k] - pa[k]);
            ref[3 * e + k] = ta[k] - la[k] + tb[k] - lb[k];
        }
        sec[e] = m->strip_region[ia];
        if (e == ne - 1)
            memcpy(&xyz[3 * ne], pb, sizeof pb);
    }
}

/* Point masses and loads, rigidly linked to the nearest beam node (of
 * the n at xyz). */
static void point_links(beam_ctx *b, const fv_case *c, const fv_mesh *m, const double *xyz, int n,
                        fv_beam_point_mass *pm, int npm, int npl)
{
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
        int q = b->first[m->n_nodes] + p, k = nearest_node(xyz, n, x->position);
        b->point_node[q] = k;
        b->point_w[q] = 1.0;
        for (int i = 0; i < 3; i++) {
            b->point_arm[3 * q + i] = x->position[i] - xyz[3 * k + i];
            b->load_force[3 * p + i] = x->force[i];
        }
    }
}

int fv_beam_structure_create(const fv_case *c, const fv_mesh *m, const fv_beam_options *opt,
                             fv_structure_solver *out, fv_error *err)
{
    memset(out, 0, sizeof *out);
    int rc = check_inputs(c, m, err);
    if (rc)
        return rc;
    const int nb = m->nb;
    int refine = 1;
    int *stations = malloc(sizeof(int) * 2 * (size_t)(nb + 1)), *lo = stations + nb + 1;
    if (!stations)
        return fv_fail(err, FV_ERR_NOMEM, "beam structure: %d stations", nb + 1);
    int n_st = node_stations(m, c->structure.elements, stations, &refine);
    int coarse = n_st < nb + 1;
    int ne = coarse ? n_st - 1 : nb * refine, n = ne + 1;
    beam_ctx *b = calloc(1, sizeof *b);
    double *xyz = malloc(sizeof(double) * 3 * (size_t)n), *ref = malloc(sizeof(double) * 3 * (size_t)ne);
    int *sec = malloc(sizeof(int) * (size_t)ne);
    int npl = c->structure.n_point_loads > 0 && c->structure.point_loads ? c->structure.n_point_loads : 0;
    int npm = c->structure.n_point_masses > 0 && c->structure.point_masses ? c->structure.n_point_masses : 0;
    /* at most two links per aero node */
    size_t nlinks = (size_t)m->n_nodes * (coarse ? 2 : 1) + (size_t)npl;
    fv_beam_point_mass *pm = npm ? calloc((size_t)npm, sizeof *pm) : NULL;
    if (b) {
        b->n_loads = npl;
        b->first = malloc(sizeof(int) * ((size_t)m->n_nodes + 1));
        b->point_node = malloc(sizeof(int) * nlinks);
        b->point_arm = malloc(sizeof(double) * 3 * nlinks);
        b->point_w = malloc(sizeof(double) * nlinks);
        b->point_force = malloc(sizeof(double) * 3 * nlinks);
        b->load_force = malloc(sizeof(double) * 3 * (size_t)(npl ? npl : 1));
        b->node_station = malloc(sizeof(double) * (size_t)n);
        b->station_node = malloc(sizeof(int) * (size_t)(nb + 1));
    }
    if (!b || !xyz || !ref || !sec || (npm && !pm) || !b->first || !b->point_node || !b->point_arm ||
        !b->point_w || !b->point_force || !b->load_force || !b->node_station || !b->station_node) {
        free(stations);
        free(xyz);
        free(ref);
        free(sec);
        free(pm);
        beam_destroy(b);
        return fv_fail(err, FV_ERR_NOMEM, "beam structure: %d nodes", n);
    }
    b->nb = nb;
    b->refine = refine;
    b->coarse = coarse;
    b->n_aero = m->n_nodes;
    beam_stations(b, stations, n);
    beam_elements(c, m, stations, coarse, refine, ne, xyz, ref, sec);
    link_aero_nodes(b, c, m, stations, n_st, lo);
    free(stations);
    b->n_links = b->first[m->n_nodes] + npl;
    point_links(b, c, m, xyz, n, pm, npm, npl);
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
    /* each aero force split over its links; the point loads are dead loads
     * of the case: they ramp with gravity */
    const double *force = loads->node_force;
    if (b->coarse || b->n_loads > 0) {
        for (int p = 0; p < b->n_aero; p++)
            for (int l = b->first[p]; l < b->first[p + 1]; l++)
                for (int k = 0; k < 3; k++)
                    b->point_force[3 * l + k] = b->point_w[l] * loads->node_force[3 * p + k];
        int l0 = b->first[b->n_aero];
        for (int i = 0; i < 3 * b->n_loads; i++)
            b->point_force[3 * l0 + i] = loads->ramp * b->load_force[i];
        force = b->point_force;
    }
    fv_beam_loads t = {.n_points = b->n_links,
                       .point_node = b->point_node,
                       .point_arm = b->point_arm,
                       .point_force = force,
                       .gravity_scale = loads->ramp};
    *bl = t;
    return FV_OK;
}

/* Current position of aero node p: its link's rigidly carried point, or the
 * weighted mean of its two links' points. */
static void aero_position(const beam_ctx *b, int p, double out[3])
{
    int l = b->first[p];
    fv_beam_point_position(b->beam, b->point_node[l], &b->point_arm[3 * l], out);
    if (b->first[p + 1] - l < 2)
        return;
    double y[3];
    fv_beam_point_position(b->beam, b->point_node[l + 1], &b->point_arm[3 * (l + 1)], y);
    for (int k = 0; k < 3; k++)
        out[k] = b->point_w[l] * out[k] + b->point_w[l + 1] * y[k];
}

static int solve_with(beam_ctx *b, const fv_beam_loads *bl, double *xyz_out, fv_error *err)
{
    int rc = fv_beam_solve(b->beam, bl, err);
    /* written on failure too: the last converged shape, for partial results */
    for (int p = 0; p < b->n_aero; p++)
        aero_position(b, p, &xyz_out[3 * p]);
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
    return i < 0 || i > b->nb ? -1 : b->station_node[i];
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
    double *rarm = malloc(sizeof(double) * 3 * (size_t)b->n_links);
    int rc = !omega || !phi || !rarm ? fv_fail(err, FV_ERR_NOMEM, "beam modes") : FV_OK;
    if (!rc)
        rc = fv_beam_modes_kind(beam, kind, n_modes, omega, phi, err);
    if (!rc)
        rc = fv_modes_alloc(out, n_modes, b->n_aero, err);
    if (!rc) {
        /* the current arms R_k a of the aero nodes' links */
        for (int l = 0; l < b->first[b->n_aero]; l++) {
            double R[9];
            const double *a = &b->point_arm[3 * l];
            fv_beam_node_rotation_matrix(beam, b->point_node[l], R);
            for (int i = 0; i < 3; i++)
                rarm[3 * l + i] = R[3 * i] * a[0] + R[3 * i + 1] * a[1] + R[3 * i + 2] * a[2];
        }
        for (int md = 0; md < n_modes; md++) {
            out->omega[md] = omega[md];
            out->gen_mass[md] = 1.0;
            for (int p = 0; p < b->n_aero; p++) {
                double *x = &out->shape[3 * ((size_t)md * b->n_aero + p)];
                for (int l = b->first[p]; l < b->first[p + 1]; l++) {
                    const double *ph = &phi[(size_t)md * 6 * n + 6 * (size_t)b->point_node[l]], *r = &rarm[3 * l];
                    double y[3] = {ph[0] + ph[4] * r[2] - ph[5] * r[1], ph[1] + ph[5] * r[0] - ph[3] * r[2],
                                   ph[2] + ph[3] * r[1] - ph[4] * r[0]};
                    for (int k = 0; k < 3; k++)
                        x[k] = l == b->first[p] ? y[k] : b->point_w[l - 1] * x[k] + b->point_w[l] * y[k];
                }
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

/* Beam-node coordinate x (node k + fraction) in aerodynamic node-line units. */
static double station_of(const beam_ctx *b, double x)
{
    if (!b->coarse)
        return x / b->refine;
    int n = fv_beam_n_nodes(b->beam), k = (int)floor(x);
    if (k < 0)
        return b->node_station[0];
    if (k >= n - 1)
        return b->node_station[n - 1];
    return b->node_station[k] + (x - k) * (b->node_station[k + 1] - b->node_station[k]);
}

/* The weight (nz g, ramped like the dynamic pressure), the point masses and
 * the case's point loads, at the points the beam applies them: stations in
 * aerodynamic node-line units (station_of). A coarse beam's element weight
 * is spread over its strips (equal parts along the element, the element's
 * mass centre their mean: the same resultant about any point), so that the
 * section loads between its nodes see the weight inboard of them. */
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
    const int ne = fv_beam_n_nodes(b->beam) - 1, nwp = b->coarse ? nw - ne + b->nb : nw;
    *n = nwp + b->n_loads;
    if (!items || cap < *n)
        return FV_OK;
    fv_section_item *w = items;
    if (b->coarse && !(w = malloc(sizeof *w * (size_t)nw)))
        return fv_fail(err, FV_ERR_NOMEM, "beam section items (%d)", nw);
    if ((rc = fv_beam_weight_items(b->beam, deformed, ramp, w, nw, &nw, err))) {
        if (w != items)
            free(w);
        return rc;
    }
    if (b->coarse) {
        int q = 0;
        for (int e = 0; e < ne; e++) {
            int s0 = (int)b->node_station[e], len = (int)b->node_station[e + 1] - s0;
            double xa[3], xb[3];
            const double zero[3] = {0.0, 0.0, 0.0};
            if (deformed) {
                fv_beam_point_position(b->beam, e, zero, xa);
                fv_beam_point_position(b->beam, e + 1, zero, xb);
            } else {
                fv_beam_node_position(b->beam, e, xa);
                fv_beam_node_position(b->beam, e + 1, xb);
            }
            for (int j = 0; j < len; j++, q++) {
                double f = (j + 0.5) / len - 0.5;
                items[q] = w[e];
                items[q].station = s0 + j + 0.5;
                for (int i = 0; i < 3; i++) {
                    items[q].point[i] = w[e].point[i] + f * (xb[i] - xa[i]);
                    items[q].force[i] = w[e].force[i] / len;
                }
            }
        }
        for (int p = ne; p < nw; p++, q++) {
            items[q] = w[p];
            items[q].station = station_of(b, w[p].station);
        }
        free(w);
    } else
        for (int p = 0; p < nw; p++)
            items[p].station = station_of(b, items[p].station);
    for (int p = 0; p < b->n_loads; p++) {
        fv_section_item *it = &items[nwp + p];
        int q = b->first[b->n_aero] + p, k = b->point_node[q];
        const double *arm = &b->point_arm[3 * q];
        memset(it, 0, sizeof *it);
        it->station = station_of(b, k);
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
