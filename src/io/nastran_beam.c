/* The Nastran deck description of the built-in beam as analysed (see
 * fv_nastran_describe_beam in flexvlm/nastran.h): nodes and element chords
 * in the beam's current (deformed) state, and its mass model lumped into
 * CONM2s. Each element's mass goes half to each end node at the section's
 * mass offset along the element's chord, with the section inertias of that
 * half length about its own c.g. (torsional_inertia is about the beam axis
 * and contains m x_cg^2, removed here: CONM2 inertias are about the c.g.);
 * point masses go to their nearest beam node with their offset, both
 * turned with the node. Total mass and c.g. are exact, the distributed
 * rotary inertia of the lumped halves (m l^3 / 12) is not. */
#include "flexvlm/nastran.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "flexvlm/beam.h"
#include "../core/vec3.h"

/* Nastran's 6 components (I11 I21 I22 I31 I32 I33) of sum_k I_k e_k e_k^T. */
static void add_tensor(double *J, const double I[3], const double *e[3])
{
    for (int k = 0; k < 3; k++) {
        const double *v = e[k];
        J[0] += I[k] * v[0] * v[0];
        J[1] += I[k] * v[1] * v[0];
        J[2] += I[k] * v[1] * v[1];
        J[3] += I[k] * v[2] * v[0];
        J[4] += I[k] * v[2] * v[1];
        J[5] += I[k] * v[2] * v[2];
    }
}

void fv_nastran_beam_deck_free(fv_nastran_beam_deck *b)
{
    if (!b)
        return;
    free(b->beam_xyz);
    free(b->element_chord);
    free(b->element_section);
    free(b->station_node);
    free(b->masses);
    memset(b, 0, sizeof *b);
}

/* The lumped halves of every element at its two end nodes, into
 * out->masses (after out->beam_xyz); returns their number. */
static int element_masses(const fv_case *c, const fv_mesh *m, const fv_beam *b, int ne, int refine,
                          fv_nastran_beam_deck *out)
{
    int nm = 0;
    for (int e = 0; e < ne; e++) {
        int i = e / refine;
        const fv_section *sec = &c->structure.sections[m->strip_region[i]];
        out->element_section[e] = m->strip_region[i];
        /* Undeformed chord of the strip (as the beam builds it), turned by
         * the mean rotation of the element's ends. */
        double c0[3], ca[3], cb[3], Ra[9], Rb[9];
        for (int d = 0; d < 3; d++)
            c0[d] = m->xyz[3 * fv_mesh_node(m, i, m->npc) + d] - m->xyz[3 * fv_mesh_node(m, i, 0) + d] +
                    m->xyz[3 * fv_mesh_node(m, i + 1, m->npc) + d] - m->xyz[3 * fv_mesh_node(m, i + 1, 0) + d];
        fv_beam_node_rotation_matrix(b, e, Ra);
        fv_beam_node_rotation_matrix(b, e + 1, Rb);
        fv_m3_vec(Ra, c0, ca);
        fv_m3_vec(Rb, c0, cb);
        double t[3], ch[3], nrm[3];
        for (int d = 0; d < 3; d++) {
            out->element_chord[3 * e + d] = ca[d] + cb[d];
            t[d] = out->beam_xyz[3 * (e + 1) + d] - out->beam_xyz[3 * e + d];
        }
        double len = sqrt(fv_v3_dot(t, t));
        fv_v3_unit(t);
        /* The chord made normal to the element, and the section normal. */
        memcpy(ch, out->element_chord + 3 * e, sizeof ch);
        double tc = fv_v3_dot(ch, t);
        for (int d = 0; d < 3; d++)
            ch[d] -= tc * t[d];
        fv_v3_unit(ch);
        fv_v3_cross(t, ch, nrm);
        double half = 0.5 * sec->mass_per_length * len, xcg = sec->mass_offset;
        double own = sec->mass_per_length * xcg * xcg;
        double I[3] = {0.5 * len * fmax(sec->torsional_inertia - own, 0.0), 0.5 * len * sec->flap_rotary_inertia,
                       0.5 * len * sec->chord_rotary_inertia};
        const double *axes[3] = {t, ch, nrm};
        for (int side = 0; side < 2; side++) {
            fv_nastran_mass *q = &out->masses[nm++];
            q->node = e + side;
            q->mass = half;
            for (int d = 0; d < 3; d++)
                q->offset[d] = xcg * ch[d];
            add_tensor(q->inertia, I, axes);
        }
    }
    return nm;
}

/* A point mass at the beam node nearest to it (of n), its offset and
 * inertia turned with the node. */
static void point_mass(const fv_point_mass *pm, const fv_beam *b, int n, fv_nastran_mass *q)
{
    int best = 0;
    double bd = INFINITY;
    for (int j = 0; j < n; j++) {
        double p[3];
        fv_beam_node_position(b, j, p);
        double d2 = (p[0] - pm->position[0]) * (p[0] - pm->position[0]) +
                    (p[1] - pm->position[1]) * (p[1] - pm->position[1]) +
                    (p[2] - pm->position[2]) * (p[2] - pm->position[2]);
        if (d2 < bd) {
            bd = d2;
            best = j;
        }
    }
    double p0[3], arm[3], R[9];
    fv_beam_node_position(b, best, p0);
    fv_beam_node_rotation_matrix(b, best, R);
    for (int d = 0; d < 3; d++)
        arm[d] = pm->position[d] - p0[d];
    q->node = best;
    q->mass = pm->mass;
    fv_m3_vec(R, arm, q->offset);
    /* The body axes turn with the node: columns of R. */
    double e0[3] = {R[0], R[3], R[6]}, e1[3] = {R[1], R[4], R[7]}, e2[3] = {R[2], R[5], R[8]};
    const double *axes[3] = {e0, e1, e2};
    add_tensor(q->inertia, pm->inertia, axes);
}

/* The deck's view of the case, the mesh and the description's arrays. */
static void describe_deck(const fv_case *c, const fv_mesh *m, const double *xyz, int n, int nm,
                          fv_nastran_beam_deck *out)
{
    fv_nastran_flutter *d = &out->deck;
    d->title = c->name;
    d->mesh = m;
    d->xyz = xyz;
    d->y_symmetry = c->root_gap == FV_ROOT_GAP_OFFSET ? c->y_offset : 0.0;
    d->ref_chord = c->has_flutter && c->flutter.semichord > 0.0 ? 2.0 * c->flutter.semichord : c->c_ref;
    d->n_beam_nodes = n;
    d->beam_xyz = out->beam_xyz;
    d->element_chord = out->element_chord;
    d->sections = c->structure.sections;
    d->n_sections = c->n_regions;
    d->element_section = out->element_section;
    d->station_node = out->station_node;
    d->n_masses = nm;
    d->masses = out->masses;
    d->mach = c->flow.mach;
    d->density = c->has_flutter && c->flutter.density > 0.0 ? c->flutter.density : c->flow.density;
}

int fv_nastran_describe_beam(const fv_case *c, const fv_mesh *m, const fv_structure_solver *s, const double *xyz,
                             fv_nastran_beam_deck *out, fv_error *err)
{
    if (!out)
        return fv_fail(err, FV_ERR_INVALID, "nastran: output description is required");
    memset(out, 0, sizeof *out);
    fv_beam *b = s ? fv_beam_structure_beam(s) : NULL;
    if (!c || !m || !b)
        return fv_fail(err, FV_ERR_INVALID, "nastran: the case, its mesh and a beam structure solver are required");
    int n = fv_beam_n_nodes(b), ne = n - 1, nb = m->nb;
    if (ne < nb || ne % nb != 0)
        return fv_fail(err, FV_ERR_INVALID,
                       "nastran: %d beam elements for %d strips (the deck needs a beam node at every station: "
                       "structure.elements a multiple of the strips)", ne, nb);
    int refine = ne / nb, np = c->structure.n_point_masses;
    out->beam_xyz = malloc(3 * (size_t)n * sizeof(double));
    out->element_chord = malloc(3 * (size_t)ne * sizeof(double));
    out->element_section = malloc((size_t)ne * sizeof(int));
    out->station_node = malloc(((size_t)nb + 1) * sizeof(int));
    out->masses = calloc(2 * (size_t)ne + (size_t)np, sizeof *out->masses);
    if (!out->beam_xyz || !out->element_chord || !out->element_section || !out->station_node || !out->masses) {
        fv_nastran_beam_deck_free(out);
        return fv_fail(err, FV_ERR_NOMEM, "nastran: beam description");
    }
    for (int k = 0; k < n; k++) {
        double p[3], u[3];
        fv_beam_node_position(b, k, p);
        fv_beam_node_displacement(b, k, u);
        for (int d = 0; d < 3; d++)
            out->beam_xyz[3 * k + d] = p[d] + u[d];
    }
    for (int i = 0; i <= nb; i++)
        out->station_node[i] = fv_beam_structure_station_node(s, i);

    int nm = element_masses(c, m, b, ne, refine, out);
    for (int k = 0; k < np; k++)
        point_mass(&c->structure.point_masses[k], b, n, &out->masses[nm++]);
    describe_deck(c, m, xyz, n, nm, out);
    return FV_OK;
}
