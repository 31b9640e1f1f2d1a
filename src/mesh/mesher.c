/* The aerodynamic mesher of Appendix A (vlm4fw_mesh36), for any number of
 * regions: each region is divided chordwise along its root and tip chords
 * (uniformly, or in two uniform halves meeting on the elastic axis so that
 * node row npc/2 runs exactly along it) and spanwise between them; nodes are
 * numbered globally, spanwise first, and consecutive regions share their
 * junction chord. The symmetry-plane offset and the dummy root panels are
 * not nodes: the solver derives them from the case and the root node row. */
#include "flexvlm/mesh.h"
#include "flexvlm_intree/validated.h"
#include "mesh_parts.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* a + t (b - a), returning the end points exactly so that shared nodes and
 * the elastic-axis row are bit-identical to the given points. */
static void lerp3(const double a[3], const double b[3], double t, double out[3])
{
    for (int k = 0; k < 3; k++)
        out[k] = t == 0.0 ? a[k] : t == 1.0 ? b[k] : a[k] + t * (b[k] - a[k]);
}

/* npc + 1 chordwise division points of one chord. */
static void divide_chord(const double le[3], const double te[3], const double *ea, int npc, double *out)
{
    if (!ea) {
        for (int j = 0; j <= npc; j++)
            lerp3(le, te, (double)j / npc, out + 3 * j);
        return;
    }
    int h = npc / 2;
    for (int j = 0; j <= h; j++)
        lerp3(le, ea, (double)j / h, out + 3 * j);
    for (int j = h; j <= npc; j++)
        lerp3(ea, te, (double)(j - h) / h, out + 3 * j);
}

double fv_mesh_span_fraction(int k, int n, fv_spacing sp)
{
    if (k == 0)
        return 0.0;
    if (k == n)
        return 1.0;
    if (sp == FV_SPACING_COSINE)
        return 0.5 * (1.0 - cos(PI * (double)k / n));
    return (double)k / n;
}

void fv_mesh_free(fv_mesh *m)
{
    if (!m)
        return;
    free(m->xyz);
    free(m->root_nodes);
    free(m->strip_region);
    memset(m, 0, sizeof *m);
    m->ea_row = -1;
}

static int mesh_alloc(fv_mesh *m, int nb, int npc, fv_error *err)
{
    memset(m, 0, sizeof *m);
    m->nb = nb;
    m->npc = npc;
    m->n_nodes = (nb + 1) * (npc + 1);
    m->n_panels = nb * npc;
    m->n_root = npc + 1;
    m->ea_row = -1;
    m->xyz = malloc(3 * (size_t)m->n_nodes * sizeof *m->xyz);
    m->root_nodes = malloc((size_t)m->n_root * sizeof *m->root_nodes);
    m->strip_region = malloc((size_t)nb * sizeof *m->strip_region);
    if (!m->xyz || !m->root_nodes || !m->strip_region) {
        fv_mesh_free(m);
        return fv_fail(err, FV_ERR_NOMEM, "mesh: %d nodes", (nb + 1) * (npc + 1));
    }
    return FV_OK;
}

/* A user's case (the SDK's entry point): validated first, so that the
 * lattice below cannot fail but for memory. */
int fv_mesh_build(const fv_case *c, fv_mesh *out, fv_error *err)
{
    int rc = fv_case_validate(c, err);
    return rc ? rc : fv_mesh_build_validated(c, out, err);
}

/* See flexvlm_intree/validated.h: c has passed fv_case_validate. */
int fv_mesh_build_validated(const fv_case *c, fv_mesh *out, fv_error *err)
{
    int rc;
    int npc = c->n_chord, nb = 0;
    for (int r = 0; r < c->n_regions; r++)
        nb += c->regions[r].n_span;

    fv_mesh m;
    if ((rc = mesh_alloc(&m, nb, npc, err)))
        return rc;
    double *root = malloc(6 * (size_t)(npc + 1) * sizeof *root);
    if (!root) {
        fv_mesh_free(&m);
        return fv_fail(err, FV_ERR_NOMEM, "mesh: chord divisions");
    }
    double *tip = root + 3 * (npc + 1);

    int i0 = 0; /* global spanwise index of this region's root chord */
    for (int r = 0; r < c->n_regions; r++) {
        const fv_region *g = &c->regions[r];
        divide_chord(g->root_le, g->root_te, g->has_elastic_axis ? g->ea_root : NULL, npc, root);
        divide_chord(g->tip_le, g->tip_te, g->has_elastic_axis ? g->ea_tip : NULL, npc, tip);
        /* The junction chord belongs to the inboard region: start at k = 1. */
        for (int k = r == 0 ? 0 : 1; k <= g->n_span; k++) {
            double s = fv_mesh_span_fraction(k, g->n_span, c->solver.span_spacing);
            for (int j = 0; j <= npc; j++)
                lerp3(root + 3 * j, tip + 3 * j, s, m.xyz + 3 * fv_mesh_node(&m, i0 + k, j));
        }
        for (int k = 0; k < g->n_span; k++)
            m.strip_region[i0 + k] = r;
        i0 += g->n_span;
    }
    free(root);
    for (int j = 0; j <= npc; j++)
        m.root_nodes[j] = fv_mesh_node(&m, 0, j);
    m.ea_row = c->regions[0].has_elastic_axis ? npc / 2 : -1;
    *out = m;
    return FV_OK;
}

int fv_mesh_copy(fv_mesh *dst, const fv_mesh *src, fv_error *err)
{
    fv_mesh m;
    int rc = mesh_alloc(&m, src->nb, src->npc, err);
    if (rc)
        return rc;
    memcpy(m.xyz, src->xyz, 3 * (size_t)m.n_nodes * sizeof *m.xyz);
    memcpy(m.root_nodes, src->root_nodes, (size_t)m.n_root * sizeof *m.root_nodes);
    memcpy(m.strip_region, src->strip_region, (size_t)m.nb * sizeof *m.strip_region);
    m.ea_row = src->ea_row;
    *dst = m;
    return FV_OK;
}

void fv_mesh_panel_corners(const fv_mesh *m, int p, int corners[4])
{
    int i = p % m->nb, j = p / m->nb;
    corners[0] = fv_mesh_node(m, i, j);         /* LE_A */
    corners[1] = fv_mesh_node(m, i + 1, j);     /* LE_B */
    corners[2] = fv_mesh_node(m, i, j + 1);     /* TE_A */
    corners[3] = fv_mesh_node(m, i + 1, j + 1); /* TE_B */
}
