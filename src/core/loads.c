/* Loads of one solve, common to both methods: circulations of this flow
 * from the two bases, per-panel lift (loads_tnd.c or loads_kj.c), span
 * loads (Eq. 3.28-3.30, lift per unit width), induced drag by Kalman-Giesing-Rodden
 * (fv_induced_drag), effective and induced angles, panel forces in global
 * body axes, pressure jumps and conservative nodal forces.
 *
 * Decisions where the dissertation is incomplete (see also docs):
 * - The span load (strip cl, cl c / (CL c_ref)) is the strip's lift per
 *   unit of its width |AB| in the y-z plane, so 2 q sum cl c width = lift;
 *   the drag's load is the strip circulation, 2 sum Gamma / V (the normal
 *   force per unit width of the Trefftz plane), which is the same number
 *   for a planar wing.
 * - Strip positions for the drag are the distance of the root from the
 *   symmetry plane plus the arc length along the strip chain from the root
 *   (the y of a planar wing), semi-widths half the strip width |AB| in the
 *   y-z plane (a gap between the plane and the root then carries the jump of
 *   the load to zero and its image, as the lattice's root vortices do); a
 *   dummy root strip enters the drag as one more strip from the plane,
 *   loaded by its circulation (2 Gamma / V), which induces on the wing but is
 *   not integrated (its lift is not in CL either).
 * - TN D-6142 panel force: the lift l(p) and the drag l(p) sin(alpha_i) +
 *   cd0 q c s act along the wind axes of the free stream, the lift tilted in
 *   the y-z plane like the panel normal (so a dihedral panel also carries
 *   the side force of its normal load). KJ panel force: the vector sum of its
 *   segment forces (which already hold the near-field induced drag) plus
 *   the parasite drag.
 * - Point of action: the mid-point of AB, which is the bilinear image of
 *   (1/2, 1/4) in the panel, so the corner weights 3/8, 3/8, 1/8, 1/8
 *   reproduce the panel force and its moment exactly.
 * - dp = F . n / panel area (true area), dCp = dp / q. */
#include "panel_lift.h"
#include "vec3.h"
#include "flexvlm/drag.h"
#include "flexvlm/clock.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define DEG (180.0 / 3.14159265358979323846)

/* Direction of the TN D-6142 lift of a panel: the panel normal with its
 * free-stream component removed, scaled to unit vertical (lift) part. */
static void lift_dir(const fv_panels *g, int p, double ca, double sa, double out[3])
{
    double n[3] = {g->pnx[p], g->pny[p], g->pnz[p]};
    double dd = n[0] * ca + n[2] * sa;
    double t[3] = {n[0] - dd * ca, n[1], n[2] - dd * sa};
    double l = -t[0] * sa + t[2] * ca;
    if (fabs(l) < 1e-6) {
        out[0] = -sa; out[1] = 0.0; out[2] = ca;
        return;
    }
    out[0] = t[0] / l; out[1] = t[1] / l; out[2] = t[2] / l;
}

static void nodal_forces(const fv_solver *s, fv_results *r)
{
    const fv_mesh *m = &s->m;
    static const double w[4] = {0.375, 0.375, 0.125, 0.125};
    memset(r->node_force, 0, sizeof(double) * 3 * (size_t)r->n_nodes);
    for (int p = 0; p < r->n_panels; p++) {
        int i = p % m->nb, j = p / m->nb;
        int cn[4] = {i + j * (m->nb + 1), i + 1 + j * (m->nb + 1), i + (j + 1) * (m->nb + 1),
                     i + 1 + (j + 1) * (m->nb + 1)};
        for (int k = 0; k < 4; k++)
            for (int c = 0; c < 3; c++)
                r->node_force[3 * (size_t)cn[k] + c] += w[k] * r->panel_force[3 * (size_t)p + c];
    }
}

/* The scratch of one loads computation: one allocation cut into the
 * per-panel and per-strip arrays. Drag strips: the dummy root strip (when
 * present) first, then the wing's. */
typedef struct {
    double *buf;
    double *gam, *ls, *lt, *kjf;               /* n_sys, n_wing, n_wing, 3 n_wing (KJ only, else NULL) */
    double *eta, *e, *load, *chord, *ai, *cdi; /* nk = nb + dummy drag strips each */
    double *sw, *theta;                        /* nb wing strips each */
    double *edge_y, *edge_z;                   /* nk + 1 node lines each */
} loads_scratch;

static int scratch_open(loads_scratch *w, const fv_panels *g, int kj)
{
    const int nb = g->nb, n = g->n_wing, nsys = g->n_sys, nk = nb + g->dummy;
    size_t need = (size_t)nsys + 2 * (size_t)n + (kj ? 3 * (size_t)n : 0) + 11 * ((size_t)nb + 2);
    double *buf = malloc(need * sizeof *buf);
    if (!buf)
        return 0;
    w->buf = buf;
    w->gam = buf, w->ls = w->gam + nsys, w->lt = w->ls + n;
    w->kjf = kj ? w->lt + n : NULL;
    w->eta = w->lt + n + (kj ? 3 * (size_t)n : 0), w->e = w->eta + nk, w->load = w->e + nk;
    w->chord = w->load + nk, w->ai = w->chord + nk, w->cdi = w->ai + nk, w->sw = w->cdi + nk;
    w->theta = w->sw + nb;
    w->edge_y = w->theta + nb, w->edge_z = w->edge_y + nk + 1;
    return 1;
}

/* The drag strips' chain in the Trefftz plane, beside the scratch's arrays. */
typedef struct {
    double root_y;   /* the real wing's root from the symmetry plane */
    double span_arc; /* arc length of the wing strips */
    int planar;      /* the chain lies in one horizontal plane */
} drag_chain;

/* Whole-wing lift coefficients, the strips' span loads and the drag
 * strips' semi-widths and chords of the wing part. */
static void wing_strips(const fv_solver *s, const fv_panel_lift *pl, double a, loads_scratch *w, fv_results *r)
{
    const fv_panels *g = &s->g;
    const fv_panels *gr = fv_solver_real_panels(s);
    const fv_case *c = &s->c;
    const int nb = g->nb, npc = g->npc, n = g->n_wing, d = g->dummy;
    const double S = pl->S;
    double CLs = 0.0, CLt = 0.0;
    for (int p = 0; p < n; p++) {
        CLs += w->ls[p];
        CLt += w->lt[p];
        r->gamma[p] = w->gam[(p % nb + g->dummy) + (p / nb) * g->ns];
    }
    r->CL_spanwise = 2.0 * CLs;
    r->CL_chordwise = 2.0 * CLt;
    r->CL = r->CL_spanwise + r->CL_chordwise;
    r->CL_alpha = a != 0.0 ? r->CL / a : 0.0;
    r->q = pl->q;
    for (int i = 0; i < nb; i++) {
        double wsum = 0.0, ysum = 0.0, csum = 0.0, lsum = 0.0, tsum = 0.0, th = 0.0;
        for (int j = 0; j < npc; j++) {
            int p = i + j * nb;
            wsum += g->s[p];
            ysum += g->my[p];
            csum += gr->cmean[p];
            lsum += w->ls[p];
            tsum += w->lt[p];
            th += gr->theta[p];
        }
        double width = wsum / npc;
        w->sw[i] = width;
        w->theta[i] = th / npc;
        r->strip_y[i] = ysum / npc;
        r->strip_chord[i] = csum;
        /* Span load: the strip's lift (wind axes) per unit of its width. */
        double cls = S * lsum / width, clt = S * tsum / width; /* cl c */
        r->strip_cl_span[i] = cls / csum;
        r->strip_cl_chord[i] = clt / csum;
        r->strip_cl[i] = (cls + clt) / csum;
        r->strip_load[i] = r->CL != 0.0 ? (cls + clt) / (r->CL * c->c_ref) : 0.0;
        w->e[d + i] = 0.5 * width;
        w->chord[d + i] = csum;
    }
}

/* The drag strips' loads, positions and node-line chain (after wing_strips). */
static drag_chain drag_strips(const fv_solver *s, double V, loads_scratch *w, const fv_results *r)
{
    const fv_panels *g = &s->g;
    const fv_case *c = &s->c;
    const int nb = g->nb, npc = g->npc, d = g->dummy, nk = nb + d;
    double *e = w->e, *eta = w->eta;
    /* Root of the real wing from the symmetry plane (the node line of its
     * first strip); a few ulps of it are the plane itself. */
    drag_chain ch = {0.0, 0.0, 1};
    for (int j = 0; j < npc; j++)
        ch.root_y += fabs(g->qy[d + j * (g->ns + 1)] - g->ysym) / npc;
    for (int i = 0; i < nb; i++)
        ch.span_arc += w->sw[i];
    if (ch.root_y <= 1e-9 * ch.span_arc)
        ch.root_y = 0.0;
    if (d) {
        e[0] = 0.5 * ch.root_y;
        w->chord[0] = w->chord[1];
    }
    /* The drag's load is the circulation's: cl c = 2 Gamma / V per strip
     * (system strip k, the dummy first), the normal force of the Trefftz
     * plane, whatever the strip's slope. */
    for (int k = 0; k < nk; k++) {
        double gsum = 0.0;
        for (int j = 0; j < npc; j++)
            gsum += w->gam[k + j * g->ns];
        w->load[k] = r->CL != 0.0 ? 2.0 * gsum / V / (r->CL * c->c_ref) : 0.0;
    }
    for (int k = 0; k < nk; k++)
        eta[k] = k == 0 ? (d ? 0.0 : ch.root_y) + e[0] : eta[k - 1] + e[k - 1] + e[k];
    /* The chain in the Trefftz plane: the node lines' mean quarter-chord
     * points, y from the symmetry plane (the dummy strip's inner line is on it). */
    for (int l = 0; l <= nk; l++) {
        double yy = 0.0, zz = 0.0;
        for (int j = 0; j < npc; j++) {
            yy += fabs(g->qy[l + j * (g->ns + 1)] - g->ysym) / npc;
            zz += g->qz[l + j * (g->ns + 1)] / npc;
        }
        w->edge_y[l] = yy;
        w->edge_z[l] = zz;
    }
    /* A chain in one horizontal plane has the planar kernel exactly: skip
     * the quadrature (cost n^2, and the planar numbers keep their bits). */
    for (int l = 1; l <= nk; l++)
        ch.planar &= fabs(w->edge_z[l] - w->edge_z[0]) <= 1e-12 * ch.span_arc;
    return ch;
}

/* Induced drag (Kalman, Giesing & Rodden) of the drag strips into r and
 * the scratch's induced angles and strip drags; its time in *t_drag. */
static int induced_drag(const fv_solver *s, const drag_chain *ch, loads_scratch *w, fv_results *r, fv_error *err,
                        double *t_drag)
{
    const fv_panels *g = &s->g;
    const fv_panels *gr = fv_solver_real_panels(s);
    const fv_case *c = &s->c;
    const int nb = g->nb, npc = g->npc, d = g->dummy, nk = nb + d;
    const double span_arc = ch->span_arc, root_y = ch->root_y;
    double t0 = fv_monotonic_seconds();
    r->CDi = r->CDi_tip_corrected = r->CDi_CL2 = 0.0;
    memset(w->ai, 0, sizeof(double) * (size_t)nk);
    memset(w->cdi, 0, sizeof(double) * (size_t)nk);
    /* A CL whose square underflows (alpha ~ 1e-190 deg) carries no drag
     * and would make the normalised load overflow. */
    /* The Trefftz-plane (KGR) drag needs a wake with span: a wing whose
     * projection on y is ~0 (vertical) has none, and the strip integrals
     * would return absurd finite numbers. */
    double span_y = 0.0;
    for (int i = 0; i < nb; i++) {
        for (int j = 0; j < npc; j++)
            span_y += fabs(gr->aby[i + j * nb]) / npc;
    }
    if (!(span_y > 1e-6 * span_arc))
        return fv_fail(err, FV_ERR_GEOMETRY,
                       "wing: projected semi-span %.3g m is ~0 against its length %.3g m (a vertical wing): the "
                       "Trefftz-plane induced drag (Kalman-Giesing-Rodden) is not defined for it", span_y, span_arc);
    if (isnormal(r->CL * r->CL)) {
        fv_drag_input din;
        memset(&din, 0, sizeof din);
        din.n = nk;
        din.eta = w->eta;
        din.e = w->e;
        din.load = w->load;
        din.CL = r->CL;
        din.aspect_ratio = c->b_ref * c->b_ref / c->s_ref;
        din.c_ref = c->c_ref;
        din.tip_correction = c->solver.tip_correction;
        din.s_ref = c->s_ref;
        din.chord = w->chord;
        din.root_y = d ? 0.0 : root_y;
        din.n_induce_only = d;
        din.edge_y = ch->planar ? NULL : w->edge_y;
        din.edge_z = ch->planar ? NULL : w->edge_z;
        fv_drag_output dout = {0.0, 0.0, w->ai, w->cdi};
        fv_error derr = {0, ""};
        int rc = fv_induced_drag(&din, &dout, &derr);
        if (rc)
            return fv_fail(err, rc, "induced drag (solver.tip_correction %d, %d strips): %s",
                           din.tip_correction, nk, derr.msg);
        /* VLM4FW integrates CDi (Eq. 3.45) before its tip correction, and
         * that is the value the dissertation publishes (Garner 0.16017,
         * AE-249 0.01173); the correction only reshapes the induced angles
         * per strip. The re-integrated value is kept as a diagnostic: on
         * rectangular wings it falls below the elliptic limit. */
        r->CDi = dout.CDi_uncorrected;
        r->CDi_tip_corrected = dout.CDi;
        r->CDi_CL2 = isnormal(r->CL * r->CL) ? r->CDi / (r->CL * r->CL) : 0.0;
    }
    *t_drag = fv_monotonic_seconds() - t0;
    return FV_OK;
}

/* Panel forces in global body axes, their total force and moment about
 * the origin, and the pressure jumps. */
static void panel_forces(const fv_solver *s, const fv_flow *flow, const fv_panel_lift *pl, const loads_scratch *w,
                         fv_results *r)
{
    const fv_panels *g = &s->g;
    const fv_panels *gr = fv_solver_real_panels(s);
    const int nb = g->nb, n = g->n_wing, d = g->dummy, kj = w->kjf != NULL;
    const double q = pl->q, S = pl->S, ca = pl->ca, sa = pl->sa;
    const double eD[3] = {ca, 0.0, sa};
    memset(r->force, 0, sizeof r->force);
    memset(r->moment, 0, sizeof r->moment);
    for (int p = 0; p < n; p++) {
        int i = p % nb;
        double f[3], d0 = flow->cd0 * q * gr->cmean[p] * g->s[p];
        if (kj) {
            for (int k = 0; k < 3; k++)
                f[k] = w->kjf[3 * (size_t)p + k] + d0 * eD[k];
        } else {
            double L = (w->ls[p] + w->lt[p]) * q * S, dir[3];
            double D = L * sin(w->ai[d + i]) + d0;
            lift_dir(gr, p, ca, sa, dir);
            for (int k = 0; k < 3; k++)
                f[k] = L * dir[k] + D * eD[k];
        }
        double P[3] = {gr->mx[p], gr->my[p], gr->mz[p]}, nn[3] = {gr->pnx[p], gr->pny[p], gr->pnz[p]};
        for (int k = 0; k < 3; k++) {
            r->panel_force[3 * (size_t)p + k] = f[k];
            r->panel_point[3 * (size_t)p + k] = P[k];
            r->panel_normal[3 * (size_t)p + k] = nn[k];
            r->force[k] += f[k];
        }
        double pf[3];
        fv_v3_cross(P, f, pf);
        for (int k = 0; k < 3; k++)
            r->moment[k] += pf[k];
        double fn = fv_v3_dot(f, nn);
        r->panel_dp[p] = fn / gr->area[p];
        r->panel_dcp[p] = r->panel_dp[p] / q;
    }
}

int fv_loads_compute(const fv_solver *s, const fv_flow *flow, fv_results *r, fv_error *err,
                     double *t_drag)
{
    const fv_panels *g = &s->g;
    const fv_case *c = &s->c;
    const int nb = g->nb, nsys = g->n_sys, d = g->dummy;
    const double V = flow->speed, rho = flow->density, q = 0.5 * rho * V * V;
    const double a = flow->alpha_deg / DEG, ca = cos(a), sa = sin(a), S = c->s_ref;
    int kj = c->solver.loads == FV_LOADS_KJ;

    loads_scratch w;
    if (!scratch_open(&w, g, kj))
        return fv_fail(err, FV_ERR_NOMEM, "loads scratch");
    for (int m = 0; m < nsys; m++)
        w.gam[m] = V * (ca * s->g_basis[m] + sa * s->g_basis[nsys + m]);
    fv_panel_lift pl = {V, rho, q, ca, sa, S, w.gam, w.ls, w.lt, w.kjf};
    if (kj)
        fv_loads_kj(s, &pl);
    else
        fv_loads_tnd(s, &pl);

    wing_strips(s, &pl, a, &w, r);
    drag_chain ch = drag_strips(s, V, &w, r);
    int rc = induced_drag(s, &ch, &w, r, err, t_drag);
    if (!rc) {
        for (int i = 0; i < nb; i++) {
            r->strip_cdi[i] = w.cdi[d + i];
            r->strip_alpha_i_deg[i] = w.ai[d + i] * DEG;
            r->strip_alpha_eff_deg[i] = flow->alpha_deg + w.theta[i] * DEG - w.ai[d + i] * DEG;
        }
        r->lift = r->CL * q * S;
        r->induced_drag = r->CDi * q * S;
        r->nz = c->weight > 0.0 ? r->lift / c->weight : 0.0;
        r->alpha_deg = flow->alpha_deg;
        r->mach = flow->mach;
        panel_forces(s, flow, &pl, &w, r);
        nodal_forces(s, r);
    }
    free(w.buf);
    return rc;
}
