/* The beam object: creation from a definition (elements, lumped gravity
 * masses), reset, state accessors. The solver lives in newton.c, the
 * reduction of loads to the nodes in loads.c. */
#include "beam_impl.h"

#include "rotation.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void fv_beam_options_default(fv_beam_options *o)
{
    o->max_iterations = 30;
    o->tolerance = 1e-9;
    o->increment_tolerance = 1e-10;
    o->initial_steps = 1;
    o->max_cutbacks = 40;
    o->max_rotation_step = 1.0;
    o->predictor = 1;
}

int fvb_nodal_set_alloc(fvb_nodal_set *s, int n)
{
    s->F = calloc((size_t)3 * n, sizeof(double));
    s->M = calloc((size_t)3 * n, sizeof(double));
    s->B = calloc((size_t)9 * n, sizeof(double));
    return s->F && s->M && s->B ? 0 : -1;
}

void fvb_nodal_set_free(fvb_nodal_set *s)
{
    free(s->F);
    free(s->M);
    free(s->B);
    s->F = s->M = s->B = NULL;
}

void fvb_nodal_set_zero(fvb_nodal_set *s, int n)
{
    memset(s->F, 0, sizeof(double) * 3 * (size_t)n);
    memset(s->M, 0, sizeof(double) * 3 * (size_t)n);
    memset(s->B, 0, sizeof(double) * 9 * (size_t)n);
    s->g = 0.0;
}

static int check_options(const fv_beam_options *o, fv_error *err)
{
    if (o->max_iterations < 1)
        return fv_fail(err, FV_ERR_INVALID, "beam options.max_iterations: must be >= 1 (got %d)", o->max_iterations);
    if (!(o->tolerance > 0) || !(o->increment_tolerance > 0))
        return fv_fail(err, FV_ERR_INVALID, "beam options.tolerance/increment_tolerance: must be > 0");
    if (o->initial_steps < 1)
        return fv_fail(err, FV_ERR_INVALID, "beam options.initial_steps: must be >= 1 (got %d)", o->initial_steps);
    if (o->max_cutbacks < 0)
        return fv_fail(err, FV_ERR_INVALID, "beam options.max_cutbacks: must be >= 0");
    if (!(o->max_rotation_step > 0))
        return fv_fail(err, FV_ERR_INVALID, "beam options.max_rotation_step: must be > 0");
    if (o->predictor != 0 && o->predictor != 1)
        return fv_fail(err, FV_ERR_INVALID, "beam options.predictor: must be 0 or 1 (got %d)", o->predictor);
    return FV_OK;
}

static int check_section(const fv_section *s, int i, fv_error *err)
{
    if (!(s->EA > 0) || !(s->GJ > 0) || !(s->EI_flap > 0) || !(s->EI_chord > 0) || !isfinite(s->EA) ||
        !isfinite(s->GJ) || !isfinite(s->EI_flap) || !isfinite(s->EI_chord))
        return fv_fail(err, FV_ERR_INVALID,
                       "beam sections[%d]: EA, GJ, EI_flap, EI_chord must be finite and > 0", i);
    if (!(s->mass_per_length >= 0) || !isfinite(s->mass_per_length) || !isfinite(s->mass_offset))
        return fv_fail(err, FV_ERR_INVALID,
                       "beam sections[%d]: mass_per_length must be >= 0, mass_offset finite", i);
    if (!(s->torsional_inertia >= 0) || !(s->flap_rotary_inertia >= 0) || !(s->chord_rotary_inertia >= 0) ||
        !isfinite(s->torsional_inertia) || !isfinite(s->flap_rotary_inertia) || !isfinite(s->chord_rotary_inertia))
        return fv_fail(err, FV_ERR_INVALID,
                       "beam sections[%d]: torsional_inertia, flap_rotary_inertia, chord_rotary_inertia must be "
                       "finite and >= 0", i);
    return FV_OK;
}

static int check_def(const fv_beam_def *d, fv_error *err)
{
    if (d->n_nodes < 2)
        return fv_fail(err, FV_ERR_INVALID, "beam n_nodes: must be >= 2 (got %d)", d->n_nodes);
    if (!d->xyz || !d->chord_ref || !d->sections || d->n_sections < 1)
        return fv_fail(err, FV_ERR_INVALID, "beam definition: xyz, chord_ref and sections are required");
    for (int i = 0; i < 3 * d->n_nodes; i++)
        if (!isfinite(d->xyz[i]))
            return fv_fail(err, FV_ERR_INVALID, "beam xyz[%d]: not finite", i / 3);
    for (int i = 0; i < d->n_sections; i++) {
        int rc = check_section(&d->sections[i], i, err);
        if (rc)
            return rc;
    }
    if (d->element_section)
        for (int e = 0; e < d->n_nodes - 1; e++)
            if (d->element_section[e] < 0 || d->element_section[e] >= d->n_sections)
                return fv_fail(err, FV_ERR_INVALID, "beam element_section[%d]: %d is not a section index", e,
                               d->element_section[e]);
    if (!isfinite(d->gravity))
        return fv_fail(err, FV_ERR_INVALID, "beam gravity: not finite");
    if (d->n_point_masses < 0 || (d->n_point_masses > 0 && !d->point_masses))
        return fv_fail(err, FV_ERR_INVALID, "beam point_masses: %d given without the array", d->n_point_masses);
    for (int p = 0; p < d->n_point_masses; p++) {
        const fv_beam_point_mass *pm = &d->point_masses[p];
        if (pm->node < 0 || pm->node >= d->n_nodes)
            return fv_fail(err, FV_ERR_INVALID, "beam point_masses[%d].node: %d is not a beam node", p, pm->node);
        int ok = isfinite(pm->mass) && pm->mass >= 0;
        for (int k = 0; k < 3; k++)
            ok = ok && isfinite(pm->arm[k]) && isfinite(pm->inertia[k]) && pm->inertia[k] >= 0;
        if (!ok)
            return fv_fail(err, FV_ERR_INVALID,
                           "beam point_masses[%d]: mass and inertia must be finite and >= 0, arm finite", p);
    }
    return FV_OK;
}

/* Each element's mass is lumped half to each end, at its offset along the
 * element's chord direction: exact total weight and, for a straight element,
 * exact first moment about its mid-point. Point masses add to their node's
 * weight at their arm. The inertia of the mass model (modes.c) keeps the
 * distributed form. */
static void lump_mass(fv_beam *b, const fv_beam_def *d)
{
    for (int p = 0; p < b->n_pm; p++) {
        const fv_beam_point_mass *pm = &b->pm[p];
        b->gmass[pm->node] += pm->mass;
        for (int i = 0; i < 3; i++)
            b->gmarm[3 * pm->node + i] += pm->mass * pm->arm[i];
    }
    for (int e = 0; e < b->n - 1; e++) {
        const fv_section *s = &d->sections[d->element_section ? d->element_section[e] : 0];
        double m = 0.5 * s->mass_per_length * b->el[e].l0;
        b->emass[e] = s->mass_per_length;
        /* about the mass centre: the torsional inertia is given about the axis */
        double *ji = &b->einertia[4 * e];
        ji[0] = s->mass_offset;
        ji[1] = fmax(0.0, s->torsional_inertia - s->mass_per_length * s->mass_offset * s->mass_offset);
        ji[2] = s->flap_rotary_inertia;
        ji[3] = s->chord_rotary_inertia;
        double c[3] = {b->el[e].E0[1], b->el[e].E0[4], b->el[e].E0[7]};
        for (int k = e; k <= e + 1; k++) {
            b->gmass[k] += m;
            for (int i = 0; i < 3; i++)
                b->gmarm[3 * k + i] += m * s->mass_offset * c[i];
        }
    }
}

int fv_beam_create(const fv_beam_def *def, const fv_beam_options *opt, fv_beam **out, fv_error *err)
{
    *out = NULL;
    int rc = check_def(def, err);
    if (rc)
        return rc;
    fv_beam_options o;
    fv_beam_options_default(&o);
    if (opt)
        o = *opt;
    rc = check_options(&o, err);
    if (rc)
        return rc;
    fv_beam *b = calloc(1, sizeof *b);
    if (!b)
        return fv_fail(err, FV_ERR_NOMEM, "beam");
    int n = def->n_nodes, ndof = 6 * (n - 1);
    b->n = n;
    b->opt = o;
    b->gravity = def->gravity;
    b->X = malloc(sizeof(double) * 3 * (size_t)n);
    b->u = calloc((size_t)3 * n, sizeof(double));
    b->q = calloc((size_t)4 * n, sizeof(double));
    b->el = calloc((size_t)(n - 1), sizeof(fvb_element));
    b->gmass = calloc((size_t)n, sizeof(double));
    b->gmarm = calloc((size_t)3 * n, sizeof(double));
    b->emass = calloc((size_t)(n - 1), sizeof(double));
    b->einertia = calloc((size_t)4 * (n - 1), sizeof(double));
    b->n_pm = def->n_point_masses;
    b->pm = b->n_pm > 0 ? malloc(sizeof(fv_beam_point_mass) * (size_t)b->n_pm) : NULL;
    b->ab = malloc(sizeof(double) * 34 * (size_t)ndof);
    b->rhs = malloc(sizeof(double) * (size_t)ndof);
    b->fint = malloc(sizeof(double) * 6 * (size_t)n);
    b->u_save = malloc(sizeof(double) * 3 * (size_t)n);
    b->q_save = malloc(sizeof(double) * 4 * (size_t)n);
    for (int h = 0; h < 2; h++) {
        b->hist_u[h] = malloc(sizeof(double) * 3 * (size_t)n);
        b->hist_q[h] = malloc(sizeof(double) * 4 * (size_t)n);
    }
    b->ipiv = malloc(sizeof(int) * (size_t)ndof);
    int bad = !b->X || !b->u || !b->q || !b->el || !b->gmass || !b->gmarm || !b->emass || !b->einertia || (b->n_pm > 0 && !b->pm) || !b->ab || !b->rhs || !b->fint ||
              !b->u_save || !b->q_save || !b->ipiv || !b->hist_u[0] || !b->hist_u[1] || !b->hist_q[0] ||
              !b->hist_q[1];
    bad = bad || fvb_nodal_set_alloc(&b->applied, n) || fvb_nodal_set_alloc(&b->target, n) ||
          fvb_nodal_set_alloc(&b->path, n);
    if (bad) {
        fv_beam_destroy(b);
        return fv_fail(err, FV_ERR_NOMEM, "beam: %d nodes", n);
    }
    memcpy(b->X, def->xyz, sizeof(double) * 3 * (size_t)n);
    if (b->n_pm > 0)
        memcpy(b->pm, def->point_masses, sizeof(fv_beam_point_mass) * (size_t)b->n_pm);
    for (int e = 0; e < n - 1; e++) {
        fvb_element *el = &b->el[e];
        int r = fvb_element_init(el, &b->X[3 * e], &b->X[3 * e + 3], &def->chord_ref[3 * e]);
        if (r) {
            fv_beam_destroy(b);
            return fv_fail(err, FV_ERR_GEOMETRY, r == 1 ? "beam element %d: zero length"
                                                        : "beam chord_ref[%d]: parallel to the element or zero", e);
        }
        const fv_section *s = &def->sections[def->element_section ? def->element_section[e] : 0];
        el->EA = s->EA;
        el->GJ = s->GJ;
        el->EI2 = s->EI_flap;
        el->EI3 = s->EI_chord;
        b->length += el->l0;
        b->k_axial_max = fmax(b->k_axial_max, el->EA / el->l0);
    }
    lump_mass(b, def);
    fv_beam_reset(b);
    *out = b;
    return FV_OK;
}

int fv_beam_set_options(fv_beam *b, const fv_beam_options *opt, fv_error *err)
{
    int rc = check_options(opt, err);
    if (!rc)
        b->opt = *opt;
    return rc;
}

void fv_beam_destroy(fv_beam *b)
{
    if (!b)
        return;
    free(b->X);
    free(b->u);
    free(b->q);
    free(b->el);
    free(b->gmass);
    free(b->gmarm);
    free(b->emass);
    free(b->einertia);
    free(b->pm);
    free(b->ab);
    free(b->rhs);
    free(b->fint);
    free(b->u_save);
    free(b->q_save);
    for (int h = 0; h < 2; h++) {
        free(b->hist_u[h]);
        free(b->hist_q[h]);
    }
    free(b->ipiv);
    fvb_nodal_set_free(&b->applied);
    fvb_nodal_set_free(&b->target);
    fvb_nodal_set_free(&b->path);
    free(b);
}

void fv_beam_reset(fv_beam *b)
{
    memset(b->u, 0, sizeof(double) * 3 * (size_t)b->n);
    for (int k = 0; k < b->n; k++) {
        b->q[4 * k] = 1.0;
        b->q[4 * k + 1] = b->q[4 * k + 2] = b->q[4 * k + 3] = 0.0;
    }
    fvb_nodal_set_zero(&b->applied, b->n);
    memset(&b->report, 0, sizeof b->report);
}

int fv_beam_n_nodes(const fv_beam *b) { return b->n; }

const fv_beam_report *fv_beam_last_report(const fv_beam *b) { return &b->report; }

void fv_beam_node_displacement(const fv_beam *b, int k, double u[3])
{
    memcpy(u, &b->u[3 * k], sizeof(double) * 3);
}

void fv_beam_node_rotation(const fv_beam *b, int k, double rotvec[3]) { fvb_quat_to_rotvec(&b->q[4 * k], rotvec); }

void fv_beam_node_rotation_matrix(const fv_beam *b, int k, double R[9]) { fvb_quat_to_matrix(&b->q[4 * k], R); }

void fv_beam_node_position(const fv_beam *b, int k, double xyz[3])
{
    memcpy(xyz, &b->X[3 * k], sizeof(double) * 3);
}

void fv_beam_point_position(const fv_beam *b, int k, const double arm[3], double out[3])
{
    double R[9], a[3];
    fvb_quat_to_matrix(&b->q[4 * k], R);
    fv_m3_vec(R, arm, a);
    for (int i = 0; i < 3; i++)
        out[i] = b->X[3 * k + i] + b->u[3 * k + i] + a[i];
}

double fv_beam_strain_energy(const fv_beam *b)
{
    double total = 0, f[12];
    for (int e = 0; e < b->n - 1; e++) {
        double w;
        const double *ua = &b->u[3 * e], *ub = &b->u[3 * e + 3];
        fvb_element_force(&b->el[e], ua, ub, &b->q[4 * e], &b->q[4 * e + 4], f, &w);
        total += w;
    }
    return total;
}
