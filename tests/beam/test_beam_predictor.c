/* The load-step predictor (src/beam/predictor.c) changes only where Newton
 * starts: a slender HALE-like cantilever (16 m, EA / EI = 5e3 m^-2, 128
 * elements) under a large flap load with a chordwise arm (torsion too),
 * solved from rest with and without it, must reach the same state (the same
 * convergence test, which puts the error at round-off for these steps) with
 * fewer Newton iterations; a second, warm-started solve too. The option is
 * validated. */
#include "fvtest.h"

#include <flexvlm/beam.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define NE 128
#define NP (2 * (NE + 1))

static fv_beam *make_beam(int predictor)
{
    double xyz[3 * (NE + 1)], ref[3 * NE];
    for (int k = 0; k <= NE; k++) {
        xyz[3 * k] = 0.5;
        xyz[3 * k + 1] = 16.0 * k / NE;
        xyz[3 * k + 2] = 0.0;
    }
    for (int e = 0; e < NE; e++) {
        ref[3 * e] = 1.0;
        ref[3 * e + 1] = ref[3 * e + 2] = 0.0;
    }
    fv_section s = {.EA = 1e8, .GJ = 1e4, .EI_flap = 2e4, .EI_chord = 4e6, .mass_per_length = 0.75};
    fv_beam_def d = {.n_nodes = NE + 1, .xyz = xyz, .chord_ref = ref, .sections = &s, .n_sections = 1};
    fv_beam_options o;
    fv_beam_options_default(&o);
    o.predictor = predictor;
    fv_beam *b = NULL;
    fv_error err;
    int rc = fv_beam_create(&d, &o, &b, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc)
        printf("create: %s\n", err.msg);
    return b;
}

/* an elliptic lift of `lift` N split between two points a quarter chord
 * either side of the axis, 70 / 30 (a nose-up torque) */
static void loads(double lift, int *pn, double *arm, double *f)
{
    for (int k = 0; k <= NE; k++) {
        double y = (double)k / NE, w = sqrt(fmax(0.0, 1.0 - y * y)) * lift / NE * 4.0 / 3.14159265358979;
        for (int j = 0; j < 2; j++) {
            int p = 2 * k + j;
            pn[p] = k;
            arm[3 * p] = j ? 0.25 : -0.25;
            arm[3 * p + 1] = arm[3 * p + 2] = 0.0;
            f[3 * p] = 0.0;
            f[3 * p + 1] = 0.0;
            f[3 * p + 2] = (j ? 0.3 : 0.7) * w;
        }
    }
}

static int solve(fv_beam *b, double lift, int *its, int *steps)
{
    int pn[NP];
    double arm[3 * NP], f[3 * NP];
    loads(lift, pn, arm, f);
    fv_beam_loads l = {.n_points = NP, .point_node = pn, .point_arm = arm, .point_force = f};
    fv_error err;
    int rc = fv_beam_solve(b, &l, &err);
    if (rc)
        printf("solve: %s\n", err.msg);
    *its = fv_beam_last_report(b)->iterations;
    *steps = fv_beam_last_report(b)->steps;
    return rc;
}

static void compare(fv_beam *a, fv_beam *b, const char *what)
{
    double umax = 0, du = 0, dw = 0;
    for (int k = 0; k <= NE; k++) {
        double ua[3], ub[3], ra[3], rb[3];
        fv_beam_node_displacement(a, k, ua);
        fv_beam_node_displacement(b, k, ub);
        fv_beam_node_rotation(a, k, ra);
        fv_beam_node_rotation(b, k, rb);
        for (int i = 0; i < 3; i++) {
            umax = fmax(umax, fabs(ua[i]));
            du = fmax(du, fabs(ua[i] - ub[i]));
            dw = fmax(dw, fabs(ra[i] - rb[i]));
        }
    }
    printf("%s: max |u| %.4f m, predictor - none: translations %.2e m, rotations %.2e rad\n", what, umax, du, dw);
    FVT_CHECK(umax > 2.0); /* a large deflection: 1/8 of the span or more */
    FVT_CHECK(du <= 1e-10 * umax);
    FVT_CHECK(dw <= 1e-10);
}

int main(void)
{
    fv_beam *p = make_beam(1), *o = make_beam(0);
    if (!p || !o)
        return fvt_finish("beam predictor");
    int ip, sp, io, so;
    FVT_CHECK(solve(p, 320.0, &ip, &sp) == FV_OK);
    FVT_CHECK(solve(o, 320.0, &io, &so) == FV_OK);
    printf("from rest: with predictor %d iterations in %d steps, without %d in %d\n", ip, sp, io, so);
    FVT_CHECK(so > 2);       /* several steps, so the predictor has something to extrapolate */
    FVT_CHECK(ip < io);
    compare(p, o, "from rest");
    /* warm start from the converged state, a further 40 % */
    FVT_CHECK(solve(p, 450.0, &ip, &sp) == FV_OK);
    FVT_CHECK(solve(o, 450.0, &io, &so) == FV_OK);
    printf("warm: with predictor %d iterations in %d steps, without %d in %d\n", ip, sp, io, so);
    compare(p, o, "warm");
    fv_beam_options bad;
    fv_beam_options_default(&bad);
    bad.predictor = 2;
    fv_error err;
    FVT_CHECK(fv_beam_set_options(p, &bad, &err) == FV_ERR_INVALID);
    FVT_CHECK(strstr(err.msg, "predictor") != NULL);
    fv_beam_destroy(p);
    fv_beam_destroy(o);
    return fvt_finish("beam predictor");
}
