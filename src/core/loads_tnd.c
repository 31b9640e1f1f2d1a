/* Spanwise and chordwise lift of NASA TN D-6142 (dissertation Eq. 3.22-3.27,
 * routines PSIAB/PSIBD): the spanwise bound vortex with backwash and
 * sidewash at its mid-point, and the chordwise vortices along the outboard
 * panel edges, whose net circulation is the running sum
 * DeltaGamma(i, j) = sum_{k <= j} (Gamma(i, k) - Gamma(i + 1, k)), with the
 * sidewash at the 3/4-chord point of the edge. The terms are written as the
 * z component of rho Gamma (V + v) x dl with V along x, which is what the
 * tan(psi) and cos(phi) factors of Eq. 3.25 express, and stays finite for
 * any dihedral. Edge values go half to each neighbouring strip (the
 * interpolation to the panel mid-span of the dissertation, done so that the
 * total is conserved). */
#include "panel_lift.h"
#include "panel_field.h"

#include <math.h>

void fv_loads_tnd(const fv_solver *s, fv_panel_lift *pl)
{
    const fv_panels *g = &s->g;
    const int nb = g->nb, npc = g->npc, ns = g->ns, d = g->dummy, n = g->n_wing;
    const double V = pl->V, k2 = 2.0 / pl->S;

    for (int j = 0; j < npc; j++)
        for (int i = 0; i < nb; i++) {
            int p = i + j * nb;
            double gm = pl->gam[(i + d) + j * ns], v[3];
            fv_field_at(s->field_a, n, p, V, pl->ca, pl->sa, v);
            double ls = k2 * (gm / V) * ((1.0 + v[0] / V) * g->aby[p] - (v[1] / V) * g->abx[p]);
            pl->ls[p] = ls;
            pl->lt[p] = 0.0;
        }

    /* Chordwise vortices on the outboard edge of each strip (real line i + 1). */
    for (int i = 0; i < nb; i++) {
        double dg = 0.0;
        for (int j = 0; j < npc; j++) {
            int p = i + j * nb;
            double gin = pl->gam[(i + d) + j * ns];
            double gout = i + 1 < nb ? pl->gam[(i + 1 + d) + j * ns] : 0.0;
            dg += gin - gout;
            double v[3];
            fv_field_at(s->field_b, n, p, V, pl->ca, pl->sa, v);
            size_t k = (size_t)(i + 1) + (size_t)j * (nb + 1);
            /* z of (v x e), e = (ex, 0, 0) along the leg */
            double lt = k2 * (dg / V) * (-(v[1] / V) * g->pdx[k]);
            int l = i + 1;
            pl->lt[p] += fv_piece_share(l, 0, nb) * lt;
            if (l < nb)
                pl->lt[p + 1] += fv_piece_share(l, 1, nb) * lt;
        }
    }
}
