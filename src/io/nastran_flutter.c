/* The Nastran SOL 145 deck of the analysed wing (see flexvlm/nastran.h).
 *
 * Choices, for a Nastran user reading the deck:
 * - Stiffness: CBAR with PBAR A = EA/E, I1 = EI_chord/E, I2 = EI_flap/E,
 *   J = GJ/G over one MAT1 with reference moduli, so the products are the
 *   case's stiffnesses exactly; the CBAR orientation vector is the chord
 *   (plane 1 = the chord plane, hence I1 = chordwise bending). Mass only in
 *   CONM2 (MAT1 RHO = 0, PBAR NSM = 0), so offsets and inertias are exact.
 * - The deformed geometry is only geometry: SOL 145 is linear and adds no
 *   stress stiffness, as in the dissertation's Nastran SOL 103 on the
 *   deformed shell (flexvlm's own modes about the equilibrium include it).
 * - Aerodynamic nodes are GRIDs tied to their station's beam node by RBE2
 *   (all six dof): flexvlm's rigid section link. Each lattice strip is one
 *   CAERO1 (NSPAN 1, the lattice's chordwise divisions) in the plane of its
 *   leading edge and mean chord, through a CORD2R of its own; SPLINE1 of the
 *   strip on the aerodynamic GRIDs of its two stations.
 * - GRID, CORD2R, CAERO1, CONM2, PBAR in large field (10 significant
 *   digits); the rest in small field. */
#include "flexvlm/nastran.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "file_out.h"
#include "nastran_card.h"
#include "../core/vec3.h"

#define FVN_E_REF 1.0e10         /* MAT1 E [Pa]: reference only, PBAR divides by it */
#define FVN_G_REF 4.0e9          /* MAT1 G (nu 0.25), exact in a small field too */
#define FVN_K_ZERO 1e-4          /* k = 0 is not accepted by DLM: the smallest k written */

enum { SID_SPC = 1, SID_EIGRL = 10, SID_FLUTTER = 30, SID_DAMP = 40, FF_DENS = 1, FF_MACH = 2, FF_VEL = 3 };

int fv_nastran_id_base(const fv_nastran_flutter *d)
{
    int need = d->n_beam_nodes;
    if (d->mesh) {
        if (d->mesh->n_nodes > need)
            need = d->mesh->n_nodes;
        if (d->mesh->n_panels + d->mesh->nb > need)
            need = d->mesh->n_panels + d->mesh->nb;
    }
    if (d->n_masses > need)
        need = d->n_masses;
    int base = 1000;
    while (base <= need && base < 10000000)
        base *= 10;
    return base;
}

static int finite3(const double *v) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

static int check(const fv_nastran_flutter *d, fv_error *err)
{
    const fv_mesh *m = d->mesh;
    if (!m || m->nb < 1 || m->npc < 1 || !m->xyz)
        return fv_fail(err, FV_ERR_INVALID, "nastran.mesh: a lattice is required");
    const double *xyz = d->xyz ? d->xyz : m->xyz;
    for (int n = 0; n < m->n_nodes; n++)
        if (!finite3(xyz + 3 * n))
            return fv_fail(err, FV_ERR_INVALID, "nastran.xyz: node %d is not finite", n + 1);
    if (!isfinite(d->y_symmetry))
        return fv_fail(err, FV_ERR_INVALID, "nastran.y_symmetry: not finite");
    if (!(d->ref_chord > 0.0) || !isfinite(d->ref_chord))
        return fv_fail(err, FV_ERR_INVALID, "nastran.ref_chord: must be > 0 m (got %g)", d->ref_chord);
    if (d->n_beam_nodes < 2 || !d->beam_xyz || !d->element_chord || !d->station_node || !d->sections ||
        d->n_sections < 1)
        return fv_fail(err, FV_ERR_INVALID, "nastran.beam: nodes, element chords, sections and station nodes "
                                            "are required");
    for (int k = 0; k < d->n_beam_nodes; k++)
        if (!finite3(d->beam_xyz + 3 * k))
            return fv_fail(err, FV_ERR_INVALID, "nastran.beam_xyz: node %d is not finite", k);
    for (int e = 0; e + 1 < d->n_beam_nodes; e++) {
        const double *a = d->beam_xyz + 3 * e, *b = a + 3;
        double t[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3];
        if (!finite3(d->element_chord + 3 * e))
            return fv_fail(err, FV_ERR_INVALID, "nastran.element_chord[%d]: not finite", e);
        fv_v3_cross(t, d->element_chord + 3 * e, v);
        if (!(fv_v3_unit(t) > 0.0))
            return fv_fail(err, FV_ERR_GEOMETRY, "nastran.beam_xyz: element %d has zero length", e);
        if (!(sqrt(fv_v3_dot(v, v)) > 1e-9 * sqrt(fv_v3_dot(d->element_chord + 3 * e, d->element_chord + 3 * e))))
            return fv_fail(err, FV_ERR_GEOMETRY, "nastran.element_chord[%d]: parallel to the element or zero", e);
        int s = d->element_section ? d->element_section[e] : 0;
        if (s < 0 || s >= d->n_sections)
            return fv_fail(err, FV_ERR_INVALID, "nastran.element_section[%d]: %d out of range", e, s);
    }
    for (int s = 0; s < d->n_sections; s++) {
        const fv_section *p = &d->sections[s];
        if (!(p->EA > 0.0 && p->GJ > 0.0 && p->EI_flap > 0.0 && p->EI_chord > 0.0) || !isfinite(p->EA) ||
            !isfinite(p->GJ) || !isfinite(p->EI_flap) || !isfinite(p->EI_chord))
            return fv_fail(err, FV_ERR_INVALID, "structure.sections[%d]: EA, GJ, EI_flap, EI_chord must be > 0", s);
    }
    for (int i = 0; i <= m->nb; i++)
        if (d->station_node[i] < 0 || d->station_node[i] >= d->n_beam_nodes)
            return fv_fail(err, FV_ERR_INVALID, "nastran.station_node[%d]: %d out of range", i, d->station_node[i]);
    if (d->n_masses < 0 || (d->n_masses > 0 && !d->masses))
        return fv_fail(err, FV_ERR_INVALID, "nastran.masses: missing");
    for (int k = 0; k < d->n_masses; k++) {
        const fv_nastran_mass *q = &d->masses[k];
        if (q->node < 0 || q->node >= d->n_beam_nodes)
            return fv_fail(err, FV_ERR_INVALID, "nastran.masses[%d].node: %d out of range", k, q->node);
        if (!(q->mass >= 0.0) || !isfinite(q->mass))
            return fv_fail(err, FV_ERR_INVALID, "nastran.masses[%d].mass: must be >= 0 kg (got %g)", k, q->mass);
        if (!finite3(q->offset) || !finite3(q->inertia) || !finite3(q->inertia + 3))
            return fv_fail(err, FV_ERR_INVALID, "nastran.masses[%d]: offset and inertia must be finite", k);
        if (q->inertia[0] < 0.0 || q->inertia[2] < 0.0 || q->inertia[5] < 0.0)
            return fv_fail(err, FV_ERR_INVALID, "nastran.masses[%d].inertia: diagonal must be >= 0", k);
    }
    if (d->n_modes < 1)
        return fv_fail(err, FV_ERR_INVALID, "flutter.modes: must be >= 1 (got %d)", d->n_modes);
    if (!(d->density > 0.0) || !isfinite(d->density))
        return fv_fail(err, FV_ERR_INVALID, "flutter.density: must be > 0 kg/m^3 (got %g)", d->density);
    if (!(d->mach >= 0.0 && d->mach < 1.0))
        return fv_fail(err, FV_ERR_INVALID, "flutter.mach: must be in [0, 1) (got %g)", d->mach);
    if (d->n_speeds < 1 || !d->speeds)
        return fv_fail(err, FV_ERR_INVALID, "flutter.speeds: at least one speed is required");
    for (int k = 0; k < d->n_speeds; k++)
        if (!(d->speeds[k] > 0.0) || !isfinite(d->speeds[k]))
            return fv_fail(err, FV_ERR_INVALID, "flutter.speeds[%d]: must be > 0 m/s (got %g)", k, d->speeds[k]);
    if (d->n_k < 1 || !d->k)
        return fv_fail(err, FV_ERR_INVALID, "flutter.reduced_frequencies: at least one is required");
    for (int k = 0; k < d->n_k; k++)
        if (!(d->k[k] >= 0.0) || !isfinite(d->k[k]) || (k > 0 && !(d->k[k] > d->k[k - 1])))
            return fv_fail(err, FV_ERR_INVALID, "flutter.reduced_frequencies[%d]: must be >= 0 and ascending", k);
    if (!(d->structural_damping >= 0.0) || !isfinite(d->structural_damping))
        return fv_fail(err, FV_ERR_INVALID, "flutter.structural_damping: must be >= 0 (got %g)",
                       d->structural_damping);
    if (5L * fv_nastran_id_base(d) + m->nb + 1 > 99999999L)
        return fv_fail(err, FV_ERR_LIMIT, "nastran: the model is too large for 8-digit ids");
    return FV_OK;
}

/* The frame of strip i: origin at its inboard leading edge, x along its mean
 * chord, z normal to the plane of the leading edge and that chord. */
static void strip_frame(const fv_mesh *m, const double *xyz, int i, double o[3], double ex[3], double ey[3],
                        double ez[3])
{
    const double *la = xyz + 3 * fv_mesh_node(m, i, 0), *lb = xyz + 3 * fv_mesh_node(m, i + 1, 0);
    const double *ta = xyz + 3 * fv_mesh_node(m, i, m->npc), *tb = xyz + 3 * fv_mesh_node(m, i + 1, m->npc);
    double c[3], s[3];
    for (int d = 0; d < 3; d++) {
        o[d] = la[d];
        c[d] = 0.5 * ((ta[d] - la[d]) + (tb[d] - lb[d]));
        s[d] = lb[d] - la[d];
    }
    memcpy(ex, c, sizeof c);
    fv_v3_unit(ex);
    fv_v3_cross(ex, s, ez);
    fv_v3_unit(ez);
    fv_v3_cross(ez, ex, ey);
}

static void local(const double o[3], const double ex[3], const double ey[3], const double ez[3], const double *p,
                  double out[3])
{
    double r[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
    out[0] = fv_v3_dot(r, ex);
    out[1] = fv_v3_dot(r, ey);
    out[2] = fv_v3_dot(r, ez);
}

static double dist3(const double *a, const double *b)
{
    double r[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    return sqrt(fv_v3_dot(r, r));
}

/* Chordwise division fractions of strip i (mean of its two stations). */
static void strip_fractions(const fv_mesh *m, const double *xyz, int i, double *f)
{
    for (int j = 0; j <= m->npc; j++)
        f[j] = 0.0;
    for (int side = 0; side < 2; side++) {
        double acc = 0.0;
        for (int j = 1; j <= m->npc; j++) {
            acc += dist3(xyz + 3 * fv_mesh_node(m, i + side, j - 1), xyz + 3 * fv_mesh_node(m, i + side, j));
            f[j] += 0.5 * acc;
        }
    }
    for (int j = 1; j <= m->npc; j++)
        f[j] /= f[m->npc];
    f[m->npc] = 1.0;
}

typedef struct {
    FILE *f;
    int rc;
} deck;

static void put(deck *k, nas_card *c)
{
    int rc = nas_card_write(k->f, c);
    if (k->rc == FV_OK && rc != FV_OK)
        k->rc = rc;
}

static void card(nas_card *c, const char *name, int large)
{
    nas_card_init(c, name);
    c->large = large;
}

static void write_structure(deck *k, const fv_nastran_flutter *d, int base)
{
    nas_card c;
    fprintf(k->f, "$ beam: %d GRID on the axis, %d CBAR, SPC1 123456 at node 1\n", d->n_beam_nodes,
            d->n_beam_nodes - 1);
    card(&c, "MAT1", 1);
    nas_int(&c, 1);
    nas_real(&c, FVN_E_REF);
    nas_real(&c, FVN_G_REF);
    put(k, &c);
    for (int s = 0; s < d->n_sections; s++) {
        const fv_section *p = &d->sections[s];
        card(&c, "PBAR", 1);
        nas_int(&c, s + 1);
        nas_int(&c, 1);
        nas_real(&c, p->EA / FVN_E_REF);
        nas_real(&c, p->EI_chord / FVN_E_REF);
        nas_real(&c, p->EI_flap / FVN_E_REF);
        nas_real(&c, p->GJ / FVN_G_REF);
        put(k, &c);
    }
    for (int n = 0; n < d->n_beam_nodes; n++) {
        card(&c, "GRID", 1);
        nas_int(&c, n + 1);
        nas_blank(&c);
        for (int q = 0; q < 3; q++)
            nas_real(&c, d->beam_xyz[3 * n + q]);
        put(k, &c);
    }
    for (int e = 0; e + 1 < d->n_beam_nodes; e++) {
        card(&c, "CBAR", 1);
        nas_int(&c, e + 1);
        nas_int(&c, (d->element_section ? d->element_section[e] : 0) + 1);
        nas_int(&c, e + 1);
        nas_int(&c, e + 2);
        for (int q = 0; q < 3; q++)
            nas_real(&c, d->element_chord[3 * e + q]);
        put(k, &c);
    }
    card(&c, "SPC1", 0);
    nas_int(&c, SID_SPC);
    nas_int(&c, 123456);
    nas_int(&c, 1);
    put(k, &c);
    fprintf(k->f, "$ masses: %d CONM2, offset and inertia about the c.g. in basic\n", d->n_masses);
    for (int q = 0; q < d->n_masses; q++) {
        const fv_nastran_mass *p = &d->masses[q];
        card(&c, "CONM2", 1);
        nas_int(&c, base + q + 1);
        nas_int(&c, p->node + 1);
        nas_int(&c, 0);
        nas_real(&c, p->mass);
        for (int i = 0; i < 3; i++)
            nas_real(&c, p->offset[i]);
        nas_blank(&c);
        for (int i = 0; i < 6; i++)
            nas_real(&c, p->inertia[i]);
        put(k, &c);
    }
}

static void write_links(deck *k, const fv_nastran_flutter *d, const double *xyz, int base)
{
    const fv_mesh *m = d->mesh;
    nas_card c;
    fprintf(k->f, "$ aero nodes: GRID %d+node, RBE2 123456 to the station's beam node\n", base);
    for (int n = 0; n < m->n_nodes; n++) {
        card(&c, "GRID", 1);
        nas_int(&c, base + n + 1);
        nas_blank(&c);
        for (int q = 0; q < 3; q++)
            nas_real(&c, xyz[3 * n + q]);
        put(k, &c);
    }
    for (int i = 0; i <= m->nb; i++) {
        card(&c, "RBE2", 0);
        nas_int(&c, 2 * base + i + 1);
        nas_int(&c, d->station_node[i] + 1);
        nas_int(&c, 123456);
        for (int j = 0; j <= m->npc; j++)
            nas_int(&c, base + fv_mesh_node(m, i, j) + 1);
        put(k, &c);
    }
}

static int uniform(const double *f, int n)
{
    for (int j = 0; j <= n; j++)
        if (fabs(f[j] - (double)j / n) > 1e-9)
            return 0;
    return 1;
}

static void write_aero(deck *k, const fv_nastran_flutter *d, const double *xyz, int base, double *frac)
{
    const fv_mesh *m = d->mesh;
    nas_card c;
    fprintf(k->f, "$ aero: one CAERO1 per lattice strip in its own CORD2R, SPLINE1\n");
    card(&c, "AERO", 0);
    nas_int(&c, d->y_symmetry != 0.0 ? m->nb + 1 : 0);
    nas_blank(&c);
    nas_real(&c, d->ref_chord);
    nas_real(&c, d->density);
    nas_int(&c, 1); /* SYMXZ: symmetric half model */
    nas_int(&c, 0);
    put(k, &c);
    if (d->y_symmetry != 0.0) {
        /* The aerodynamic frame with its xz plane on the symmetry plane. */
        card(&c, "CORD2R", 1);
        nas_int(&c, m->nb + 1);
        nas_int(&c, 0);
        double v[9] = {0, d->y_symmetry, 0, 0, d->y_symmetry, 1, 1, d->y_symmetry, 0};
        for (int q = 0; q < 9; q++)
            nas_real(&c, v[q]);
        put(k, &c);
    }
    card(&c, "PAERO1", 0);
    nas_int(&c, 1);
    put(k, &c);
    for (int i = 0; i < m->nb; i++) {
        double o[3], ex[3], ey[3], ez[3], p1[3], p4[3];
        strip_frame(m, xyz, i, o, ex, ey, ez);
        card(&c, "CORD2R", 1);
        nas_int(&c, i + 1);
        nas_int(&c, 0);
        for (int q = 0; q < 3; q++)
            nas_real(&c, o[q]);
        for (int q = 0; q < 3; q++)
            nas_real(&c, o[q] + ez[q]);
        for (int q = 0; q < 3; q++)
            nas_real(&c, o[q] + ex[q]);
        put(k, &c);
        const double *la = xyz + 3 * fv_mesh_node(m, i, 0), *lb = xyz + 3 * fv_mesh_node(m, i + 1, 0);
        /* Both leading-edge points lie in the frame's xy plane by construction. */
        local(o, ex, ey, ez, la, p1);
        local(o, ex, ey, ez, lb, p4);
        p1[0] = p1[1] = p1[2] = p4[2] = 0.0;
        strip_fractions(m, xyz, i, frac);
        int uni = uniform(frac, m->npc);
        if (!uni) {
            card(&c, "AEFACT", 0);
            nas_int(&c, 4 * base + i + 1);
            for (int j = 0; j <= m->npc; j++)
                nas_real(&c, frac[j]);
            put(k, &c);
        }
        int eid = 3 * base + i * m->npc + 1;
        card(&c, "CAERO1", 1);
        nas_int(&c, eid);
        nas_int(&c, 1);
        nas_int(&c, i + 1);
        nas_int(&c, 1);
        if (uni) {
            nas_int(&c, m->npc);
            nas_blank(&c);
            nas_blank(&c);
        } else {
            nas_blank(&c);
            nas_blank(&c);
            nas_int(&c, 4 * base + i + 1);
        }
        nas_int(&c, 1);
        for (int q = 0; q < 3; q++)
            nas_real(&c, p1[q]);
        /* Chord lengths along the frame's x: the stations' LE -> TE. */
        nas_real(&c, dist3(la, xyz + 3 * fv_mesh_node(m, i, m->npc)));
        for (int q = 0; q < 3; q++)
            nas_real(&c, p4[q]);
        nas_real(&c, dist3(lb, xyz + 3 * fv_mesh_node(m, i + 1, m->npc)));
        put(k, &c);
        card(&c, "SET1", 0);
        nas_int(&c, 5 * base + i + 1);
        for (int side = 0; side < 2; side++)
            for (int j = 0; j <= m->npc; j++)
                nas_int(&c, base + fv_mesh_node(m, i + side, j) + 1);
        put(k, &c);
        card(&c, "SPLINE1", 0);
        nas_int(&c, 5 * base + i + 1);
        nas_int(&c, eid);
        nas_int(&c, eid);
        nas_int(&c, eid + m->npc - 1);
        nas_int(&c, 5 * base + i + 1);
        put(k, &c);
    }
}

static void write_request(deck *k, const fv_nastran_flutter *d)
{
    nas_card c;
    fprintf(k->f, "$ flutter: PK, rho %.6g kg/m^3 (ratio 1), Mach %.6g, %d speeds, %d k\n", d->density, d->mach,
            d->n_speeds, d->n_k);
    for (int k0 = 0; k0 < d->n_k; k0 += 8) {
        card(&c, "MKAERO1", 0);
        nas_real(&c, d->mach);
        for (int q = 1; q < 8; q++)
            nas_blank(&c);
        for (int q = k0; q < k0 + 8 && q < d->n_k; q++)
            nas_real(&c, d->k[q] > 0.0 ? d->k[q] : FVN_K_ZERO);
        put(k, &c);
    }
    card(&c, "FLFACT", 0);
    nas_int(&c, FF_DENS);
    nas_real(&c, 1.0);
    put(k, &c);
    card(&c, "FLFACT", 0);
    nas_int(&c, FF_MACH);
    nas_real(&c, d->mach);
    put(k, &c);
    card(&c, "FLFACT", 0);
    nas_int(&c, FF_VEL);
    for (int q = 0; q < d->n_speeds; q++)
        nas_real(&c, d->speeds[q]);
    put(k, &c);
    card(&c, "FLUTTER", 0);
    nas_int(&c, SID_FLUTTER);
    nas_str(&c, "PK");
    nas_int(&c, FF_DENS);
    nas_int(&c, FF_MACH);
    nas_int(&c, FF_VEL);
    nas_str(&c, "L");
    nas_int(&c, d->n_modes);
    put(k, &c);
    card(&c, "EIGRL", 0);
    nas_int(&c, SID_EIGRL);
    nas_blank(&c);
    nas_blank(&c);
    nas_int(&c, d->n_modes);
    put(k, &c);
    if (d->structural_damping > 0.0) {
        card(&c, "TABDMP1", 0);
        nas_int(&c, SID_DAMP);
        nas_str(&c, "G");
        for (int q = 0; q < 6; q++)
            nas_blank(&c);
        nas_real(&c, 0.0);
        nas_real(&c, d->structural_damping);
        nas_real(&c, 1.0e4);
        nas_real(&c, d->structural_damping);
        nas_str(&c, "ENDT");
        put(k, &c);
    }
    const char *params[][2] = {{"WTMASS", "1.0"}, {"GRDPNT", "0"}, {"AUTOSPC", "YES"}, {"VREF", "1.0"}};
    for (size_t q = 0; q < sizeof params / sizeof params[0]; q++) {
        card(&c, "PARAM", 0);
        nas_str(&c, params[q][0]);
        nas_str(&c, params[q][1]);
        put(k, &c);
    }
    card(&c, "PARAM", 0);
    nas_str(&c, "LMODES");
    nas_int(&c, d->n_modes);
    put(k, &c);
}

int fv_nastran_flutter_write(FILE *f, const fv_nastran_flutter *d, fv_error *err)
{
    if (!f || !d)
        return fv_fail(err, FV_ERR_INVALID, "nastran: output and deck description are required");
    int rc = check(d, err);
    if (rc)
        return rc;
    const double *xyz = d->xyz ? d->xyz : d->mesh->xyz;
    double *frac = malloc(((size_t)d->mesh->npc + 1) * sizeof *frac);
    if (!frac)
        return fv_fail(err, FV_ERR_NOMEM, "nastran deck");
    int base = fv_nastran_id_base(d);
    deck k = {f, FV_OK};
    /* Every line within 80 columns, comments too. */
    fprintf(f, "$ flexvlm: Nastran SOL 145 (PK flutter) deck of the analysed wing\n$ SI units: m, kg, s, N\n");
    fprintf(f, "$ ids: beam GRID 1.., aero GRID %d+node, CAERO1 %d+strip*%d+1\n", base, 3 * base, d->mesh->npc);
    fprintf(f, "SOL 145\nCEND\n");
    char title[80];
    snprintf(title, 64, "%s", d->title && *d->title ? d->title : "flexvlm flutter");
    for (char *s = title; *s; s++)
        if (*s == '\n' || *s == '\r' || *s == '$')
            *s = ' ';
    fprintf(f, "TITLE = %s\nECHO = NONE\nSPC = %d\nMETHOD = %d\nFMETHOD = %d\n", title, SID_SPC, SID_EIGRL,
            SID_FLUTTER);
    if (d->structural_damping > 0.0)
        fprintf(f, "SDAMP = %d\n", SID_DAMP);
    fprintf(f, "BEGIN BULK\n");
    write_request(&k, d);
    write_structure(&k, d, base);
    write_links(&k, d, xyz, base);
    write_aero(&k, d, xyz, base, frac);
    fprintf(f, "ENDDATA\n");
    free(frac);
    if (k.rc == FV_ERR_LIMIT)
        return fv_fail(err, FV_ERR_LIMIT, "nastran: a value does not fit its field");
    if (k.rc)
        return fv_fail(err, k.rc, "nastran deck: out of memory");
    if (ferror(f))
        return fv_fail(err, FV_ERR_IO, "nastran deck: write failed");
    return FV_OK;
}

int fv_nastran_flutter_write_file(const char *path, const fv_nastran_flutter *d, fv_error *err)
{
    /* Rendered in memory first: a failure leaves no file, and an existing
     * one untouched. */
    char *text = NULL;
    size_t len = 0;
    FILE *m = open_memstream(&text, &len);
    if (!m)
        return fv_fail(err, FV_ERR_NOMEM, "nastran deck");
    int rc = fv_nastran_flutter_write(m, d, err);
    if (fclose(m) != 0 && rc == FV_OK)
        rc = fv_fail(err, FV_ERR_NOMEM, "nastran deck");
    FILE *f = NULL;
    if (rc == FV_OK)
        rc = fv_output_open(path, &f, err);
    if (rc == FV_OK) {
        fwrite(text, 1, len, f);
        rc = fv_output_close(f, path, err);
    }
    free(text);
    return rc;
}
