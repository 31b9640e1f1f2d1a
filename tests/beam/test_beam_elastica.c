/* Large-deflection cantilever under a dead tip load (Mattiasson 1981): the
 * beam against the elastica, for P L^2 / EI = 1, 2, 3, 4, 5, 10, in both
 * bending planes, within 0.5 % on the tip deflections and rotation. The
 * elastica reference (shooting, elastica.c) is first checked against
 * Mattiasson's published table. The full load is applied in one call, so the
 * large loads also exercise the automatic step cut-back. */
#include "elastica.h"
#include "fvtest.h"

#include <flexvlm/beam.h>

#include <math.h>
#include <stdio.h>

#define NE 20

static const double ALPHA[] = {1, 2, 3, 4, 5, 10};
/* Mattiasson (1981), table: vertical tip deflection / L, horizontal / L, tip
 * rotation [rad]. For P L^2/EI = 10 the rotation 1.38990 quoted in our brief
 * disagrees with the elliptic-integral solution (1.430286, computed
 * independently with mpmath) and with the first integral checked below; the
 * deflections 0.81061 / 0.55500 agree, so the rotation here is 1.43029. */
static const double TABLE[][3] = {
    {0.30172, 0.05643, 0.46135}, {0.49346, 0.16064, 0.78175}, {0.60325, 0.25442, 0.98602},
    {0.66996, 0.32894, 1.12124}, {0.71379, 0.38763, 1.21537}, {0.81061, 0.55500, 1.43029},
};

static fv_beam *make_beam(double L, double EI)
{
    double xyz[3 * (NE + 1)], ref[3 * NE];
    for (int k = 0; k <= NE; k++) {
        xyz[3 * k] = L * k / NE;
        xyz[3 * k + 1] = xyz[3 * k + 2] = 0.0;
    }
    for (int e = 0; e < NE; e++) {
        ref[3 * e] = 0.0;
        ref[3 * e + 1] = 1.0; /* chord along y: flap bending is along z */
        ref[3 * e + 2] = 0.0;
    }
    fv_section s = {0};
    s.EA = 1e8 * EI / (L * L); /* inextensible for practical purposes */
    s.GJ = EI;
    s.EI_flap = EI;
    s.EI_chord = EI;
    fv_beam_def d = {.n_nodes = NE + 1, .xyz = xyz, .chord_ref = ref, .sections = &s, .n_sections = 1};
    fv_beam *b = NULL;
    fv_error err;
    int rc = fv_beam_create(&d, NULL, &b, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc)
        printf("create: %s\n", err.msg);
    return b;
}

static void run(double alpha, int plane, double L, double EI)
{
    fv_beam *b = make_beam(L, EI);
    if (!b)
        return;
    double F[3 * (NE + 1)] = {0};
    double P = alpha * EI / (L * L);
    F[3 * NE + (plane == 0 ? 2 : 1)] = P; /* plane 0: flap (z), 1: chord (y) */
    fv_beam_loads loads = {.node_force = F};
    fv_error err;
    int rc = fv_beam_solve(b, &loads, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc)
        printf("solve alpha %g: %s\n", alpha, err.msg);
    double u[3], r[3], v, h, th;
    fv_beam_node_displacement(b, NE, u);
    fv_beam_node_rotation(b, NE, r);
    elastica_tip(alpha, &v, &h, &th);
    double gv = (plane == 0 ? u[2] : u[1]) / L, gh = -u[0] / L;
    double gt = plane == 0 ? -r[1] : r[2];
    const fv_beam_report *rep = fv_beam_last_report(b);
    printf("alpha %4.1f %s: v/L %.5f (ref %.5f, %+.3f %%)  h/L %.5f (ref %.5f, %+.3f %%)  "
           "theta %.5f (ref %.5f, %+.3f %%)  steps %d its %d cutbacks %d\n",
           alpha, plane == 0 ? "flap " : "chord", gv, v, 100 * (gv / v - 1), gh, h, 100 * (gh / h - 1), gt, th,
           100 * (gt / th - 1), rep->steps, rep->iterations, rep->cutbacks);
    FVT_REL(gv, v, 5e-3);
    FVT_REL(gh, h, 5e-3);
    FVT_REL(gt, th, 5e-3);
    if (alpha >= 10)
        FVT_CHECK(rep->cutbacks > 0 || rep->steps > 1);
    /* a consistent tangent: the moderate load converges in one step, quickly */
    if (alpha == 1)
        FVT_CHECK(rep->steps == 1 && rep->iterations <= 8);
    fv_beam_destroy(b);
}

int main(void)
{
    for (int i = 0; i < 6; i++) {
        double v, h, th;
        elastica_tip(ALPHA[i], &v, &h, &th);
        printf("elastica alpha %4.1f: v/L %.6f h/L %.6f theta %.6f (table %.5f %.5f %.5f)\n", ALPHA[i], v, h, th,
               TABLE[i][0], TABLE[i][1], TABLE[i][2]);
        FVT_NEAR(v, TABLE[i][0], 1.5e-5);
        FVT_NEAR(h, TABLE[i][1], 1.5e-5);
        FVT_NEAR(th, TABLE[i][2], 1.5e-5);
        /* first integral theta'^2 / 2 = alpha (sin theta0 - sin theta) at the
         * root, where theta' = alpha x_tip: x_tip = sqrt(2 sin theta0 / alpha) */
        FVT_NEAR(1.0 - h, sqrt(2.0 * sin(th) / ALPHA[i]), 1e-9);
    }
    for (int i = 0; i < 6; i++) {
        run(ALPHA[i], 0, 1.0, 1.0);
        run(ALPHA[i], 1, 2.5, 3.0e4);
    }
    return fvt_finish("beam elastica");
}
