/* Hand-built cantilever plate for the CalculiX tests (see plate.h). */
#include "plate.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int plate_build(plate *p, int npc, int nb, double nu)
{
    memset(p, 0, sizeof *p);
    snprintf(p->c.name, sizeof p->c.name, "plate-%dx%d", npc, nb);
    p->c.n_regions = 1;
    p->c.regions = &p->region;
    p->c.n_chord = npc;
    p->region.n_span = nb;
    p->c.has_structure = 1;
    p->c.structure.model = FV_STRUCT_CALCULIX;
    p->c.structure.sections = &p->section;
    p->section.thickness = PLATE_T;
    p->section.E = PLATE_E;
    p->section.nu = nu;
    p->section.density = PLATE_RHO;

    fv_mesh *m = &p->m;
    m->nb = nb;
    m->npc = npc;
    m->n_nodes = (nb + 1) * (npc + 1);
    m->n_panels = nb * npc;
    m->xyz = calloc(3 * (size_t)m->n_nodes, sizeof *m->xyz);
    m->n_root = npc + 1;
    m->root_nodes = malloc((size_t)m->n_root * sizeof *m->root_nodes);
    m->strip_region = calloc((size_t)nb, sizeof *m->strip_region);
    m->ea_row = -1;
    if (!m->xyz || !m->root_nodes || !m->strip_region) {
        plate_free(p);
        return -1;
    }
    for (int j = 0; j <= npc; j++) {
        for (int i = 0; i <= nb; i++) {
            int n = fv_mesh_node(m, i, j);
            m->xyz[3 * n] = PLATE_CHORD * j / npc;
            m->xyz[3 * n + 1] = PLATE_SPAN * i / nb;
        }
        m->root_nodes[j] = fv_mesh_node(m, 0, j);
    }
    return 0;
}

void plate_free(plate *p)
{
    free(p->m.xyz);
    free(p->m.root_nodes);
    free(p->m.strip_region);
    memset(&p->m, 0, sizeof p->m);
}

double plate_tip_w(const plate *p, const double *xyz)
{
    double s = 0.0;
    for (int j = 0; j <= p->m.npc; j++) {
        int n = fv_mesh_node(&p->m, p->m.nb, j);
        s += xyz[3 * n + 2] - p->m.xyz[3 * n + 2];
    }
    return s / (p->m.npc + 1);
}

double plate_eb_tip(double q)
{
    double b = PLATE_CHORD, L = PLATE_SPAN;
    double I = b * PLATE_T * PLATE_T * PLATE_T / 12.0;
    return q * b * L * L * L * L / (8.0 * PLATE_E * I);
}

void plate_pair_end(plate *p, fv_structure_solver *sc, fv_structure_solver *sbm, double *xyz, double *xb, double *zero,
                    double *dp)
{
    free(xyz);
    free(xb);
    free(zero);
    free(dp);
    sc->destroy(sc->ctx);
    sbm->destroy(sbm->ctx);
    plate_free(p);
}
