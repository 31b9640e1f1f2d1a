/* Vector Kutta-Joukowski loads: F = rho Gamma (V_inf + v(mid)) x dl on every
 * vortex segment that lies on the wing: the bound segments of the wing
 * panels and the chordwise vortices (the trailing legs between a
 * quarter-chord point and the next one, the last to the trailing edge),
 * whose net circulation is the running sum of the strengths of the legs
 * that overlap there. No small-angle step: this is the general method for
 * strongly deformed wings and the independent check of TN D-6142. A
 * chordwise vortex on the symmetry plane is cancelled by its image and
 * carries no load. */
#include "panel_lift.h"
#include "panel_field.h"
#include "vec3.h"

#include <math.h>


void fv_loads_kj(const fv_solver *s, fv_panel_lift *pl)
{
    const fv_panels *g = &s->g;
    const int nb = g->nb, npc = g->npc, ns = g->ns, d = g->dummy, n = g->n_wing;
    const double V = pl->V, rho = pl->rho, qS = pl->q * pl->S;
    const double vinf[3] = {V * pl->ca, 0.0, V * pl->sa};
    const double eL[3] = {-pl->sa, 0.0, pl->ca};
    const double ytol = 1e-9 * (s->c.b_ref > 0.0 ? s->c.b_ref : 1.0);

    for (int p = 0; p < n; p++) {
        int i = p % nb, j = p / nb;
        double gm = pl->gam[(i + d) + j * ns], v[3], vl[3], dl[3], f[3];
        fv_field_at(s->field_a, n, p, V, pl->ca, pl->sa, v);
        for (int c = 0; c < 3; c++)
            vl[c] = vinf[c] + v[c];
        dl[0] = g->abx[p]; dl[1] = g->aby[p]; dl[2] = g->abz[p];
        fv_v3_cross(vl, dl, f);
        for (int c = 0; c < 3; c++)
            pl->force[3 * (size_t)p + c] = rho * gm * f[c];
        pl->ls[p] = (f[0] * eL[0] + f[2] * eL[2]) * rho * gm / qS;
        pl->lt[p] = 0.0;
    }

    const int np = g->n_piece;
    for (int l = 0; l <= nb; l++) {
        double dg = 0.0;
        int ls_ = l + d; /* system line */
        for (int j = 0; j < npc; j++) {
            double gl = ls_ - 1 >= 0 ? pl->gam[(ls_ - 1) + j * ns] : 0.0;
            double gr = ls_ < ns ? pl->gam[ls_ + j * ns] : 0.0;
            dg += gl - gr;
            size_t k = (size_t)l + (size_t)j * (nb + 1);
            if (ls_ == 0 && fabs(g->py[k] - g->ysym) <= ytol)
                continue; /* on the symmetry plane: cancelled by the image */
            double v[3], vl[3], e[3] = {g->pdx[k], g->pdy[k], g->pdz[k]}, f[3];
            fv_field_at(s->field_b, np, (int)k, V, pl->ca, pl->sa, v);
            for (int c = 0; c < 3; c++)
                vl[c] = vinf[c] + v[c];
            fv_v3_cross(vl, e, f);
            for (int side = 0; side < 2; side++) {
                double w = fv_piece_share(l, side, nb);
                if (w == 0.0)
                    continue;
                int p = (side == 0 ? l - 1 : l) + j * nb;
                for (int c = 0; c < 3; c++)
                    pl->force[3 * (size_t)p + c] += w * rho * dg * f[c];
                pl->lt[p] += w * rho * dg * (f[0] * eL[0] + f[2] * eL[2]) / qS;
            }
        }
    }
}
