/* Linear limits and consistency checks of the nonlinear beam: small-load tip
 * deflection P L^3 / 3 EI in both bending planes (and for a beam in a skewed
 * direction), twist T L / GJ, extension P L / EA, a two-region cantilever
 * against its closed form, a very stiff beam, the strain energy against the
 * work of the dead load along the path (the internal force is the gradient of
 * the energy), and the failure/continuation path of the load stepping. */
#include "fvtest.h"

#include <flexvlm/beam.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define NE 10

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

typedef struct {
    double L, dir[3], chord[3];
    fv_section sec[2];
    double split; /* fraction of L where section 1 starts (>= 1: one section) */
} setup;

static fv_beam *make(const setup *s, const fv_beam_options *o)
{
    double xyz[3 * (NE + 1)], ref[3 * NE];
    int es[NE];
    for (int k = 0; k <= NE; k++)
        for (int i = 0; i < 3; i++)
            xyz[3 * k + i] = s->L * k / NE * s->dir[i];
    for (int e = 0; e < NE; e++) {
        memcpy(&ref[3 * e], s->chord, sizeof s->chord);
        es[e] = (e + 0.5) / NE >= s->split ? 1 : 0;
    }
    fv_beam_def d = {.n_nodes = NE + 1, .xyz = xyz, .chord_ref = ref, .sections = s->sec,
                     .element_section = es, .n_sections = 2};
    fv_beam *b = NULL;
    fv_error err;
    if (fv_beam_create(&d, o, &b, &err)) {
        printf("create: %s\n", err.msg);
        FVT_CHECK(0);
    }
    return b;
}

static setup basic(void)
{
    setup s = {.L = 2.0, .dir = {1, 0, 0}, .chord = {0, 1, 0}, .split = 2.0};
    fv_section a = {.EA = 5e7, .GJ = 300.0, .EI_flap = 800.0, .EI_chord = 4.0e4};
    s.sec[0] = s.sec[1] = a;
    return s;
}

static void tip_solve(fv_beam *b, const double f[3], const double m[3], double u[3], double r[3])
{
    double F[3 * (NE + 1)] = {0}, M[3 * (NE + 1)] = {0};
    memcpy(&F[3 * NE], f, 3 * sizeof(double));
    memcpy(&M[3 * NE], m, 3 * sizeof(double));
    fv_beam_loads l = {.node_force = F, .node_moment = M};
    fv_error err;
    int rc = fv_beam_solve(b, &l, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc)
        printf("solve: %s\n", err.msg);
    fv_beam_node_displacement(b, NE, u);
    fv_beam_node_rotation(b, NE, r);
}

static void linear_limits(void)
{
    setup s = basic();
    const fv_section *x = &s.sec[0];
    double L = s.L, u[3], r[3], z[3] = {0, 0, 0};
    /* flap: P L^2 / EI = 1e-4 keeps the geometric correction below 1e-8 */
    fv_beam *b = make(&s, NULL);
    double P = 1e-4 * x->EI_flap / (L * L), f[3] = {0, 0, P};
    tip_solve(b, f, z, u, r);
    printf("flap  w %.9e  PL^3/3EI %.9e\n", u[2], P * L * L * L / (3 * x->EI_flap));
    FVT_REL(u[2], P * L * L * L / (3 * x->EI_flap), 1e-6);
    FVT_REL(-r[1], P * L * L / (2 * x->EI_flap), 1e-6);
    fv_beam_destroy(b);
    /* chord (in-plane) */
    b = make(&s, NULL);
    P = 1e-4 * x->EI_chord / (L * L);
    double fc[3] = {0, P, 0};
    tip_solve(b, fc, z, u, r);
    printf("chord v %.9e  PL^3/3EI %.9e\n", u[1], P * L * L * L / (3 * x->EI_chord));
    FVT_REL(u[1], P * L * L * L / (3 * x->EI_chord), 1e-6);
    FVT_REL(r[2], P * L * L / (2 * x->EI_chord), 1e-6);
    fv_beam_destroy(b);
    /* twist: exact for any angle in this model (St-Venant torsion of the local frame) */
    b = make(&s, NULL);
    double T = 0.01 * x->GJ / L, mt[3] = {T, 0, 0};
    tip_solve(b, z, mt, u, r);
    printf("twist %.9e  TL/GJ %.9e\n", r[0], T * L / x->GJ);
    FVT_REL(r[0], T * L / x->GJ, 1e-9);
    FVT_NEAR(norm3(u), 0.0, 1e-12);
    fv_beam_destroy(b);
    /* extension */
    b = make(&s, NULL);
    double N = 1e-3 * x->EA, fa[3] = {N, 0, 0};
    tip_solve(b, fa, z, u, r);
    printf("axial %.9e  PL/EA %.9e\n", u[0], N * L / x->EA);
    FVT_REL(u[0], N * L / x->EA, 1e-9);
    fv_beam_destroy(b);
}

/* The same flap problem along a skewed axis with a skewed chord: the answer
 * must not depend on the orientation in space. */
static void skewed(void)
{
    setup s = basic();
    double d[3] = {1 / sqrt(3.0), 1 / sqrt(3.0), 1 / sqrt(3.0)}, c[3] = {1 / sqrt(2.0), -1 / sqrt(2.0), 0};
    memcpy(s.dir, d, sizeof d);
    memcpy(s.chord, c, sizeof c);
    double n[3] = {d[1] * c[2] - d[2] * c[1], d[2] * c[0] - d[0] * c[2], d[0] * c[1] - d[1] * c[0]};
    fv_beam *b = make(&s, NULL);
    double L = s.L, EI = s.sec[0].EI_flap, P = 2.0 * EI / (L * L), f[3], z[3] = {0, 0, 0}, u[3], r[3];
    for (int i = 0; i < 3; i++)
        f[i] = P * n[i];
    tip_solve(b, f, z, u, r);
    double w = u[0] * n[0] + u[1] * n[1] + u[2] * n[2], h = -(u[0] * d[0] + u[1] * d[1] + u[2] * d[2]);
    printf("skewed P L^2/EI = 2: w/L %.6f h/L %.6f (elastica 0.493457 0.160642)\n", w / L, h / L);
    FVT_REL(w / L, 0.493457, 5e-3);
    FVT_REL(h / L, 0.160642, 5e-3);
    fv_beam_destroy(b);
}

/* Two regions: EI1 on [0, a], EI2 on [a, L]; unit-load method:
 * w = P ((L^3 - (L - a)^3) / EI1 + (L - a)^3 / EI2) / 3 */
static void two_regions(void)
{
    setup s = basic();
    s.split = 0.6;
    s.sec[1].EI_flap = 200.0;
    fv_beam *b = make(&s, NULL);
    double L = s.L, a = 0.6 * L, P = 1e-5 * 200.0 / (L * L), f[3] = {0, 0, P}, z[3] = {0, 0, 0}, u[3], r[3];
    tip_solve(b, f, z, u, r);
    double want = P * ((L * L * L - pow(L - a, 3)) / s.sec[0].EI_flap + pow(L - a, 3) / s.sec[1].EI_flap) / 3.0;
    printf("two regions w %.9e  closed form %.9e\n", u[2], want);
    FVT_REL(u[2], want, 1e-6);
    fv_beam_destroy(b);
}

static void stiff(void)
{
    setup s = basic();
    fv_section k = {.EA = 1e16, .GJ = 1e14, .EI_flap = 1e14, .EI_chord = 1e14};
    s.sec[0] = s.sec[1] = k;
    fv_beam *b = make(&s, NULL);
    double f[3] = {100, -200, 300}, m[3] = {50, 60, -70}, u[3], r[3];
    tip_solve(b, f, m, u, r);
    printf("stiff beam |u| %.3e |rot| %.3e\n", norm3(u), norm3(r));
    FVT_CHECK(norm3(u) < 1e-10);
    FVT_CHECK(norm3(r) < 1e-10);
    fv_beam_destroy(b);
}

/* Dead load: strain energy = work along the path, sum of P dw (trapezoid). */
static void energy_balance(void)
{
    setup s = basic();
    fv_beam *b = make(&s, NULL);
    double L = s.L, EI = s.sec[0].EI_flap, P = 3.0 * EI / (L * L), z[3] = {0, 0, 0}, u[3], r[3];
    const int steps = 200;
    double work = 0, w_prev = 0;
    for (int k = 1; k <= steps; k++) {
        double f[3] = {0, 0, P * k / steps};
        tip_solve(b, f, z, u, r);
        work += P * (k - 0.5) / steps * (u[2] - w_prev);
        w_prev = u[2];
    }
    double E = fv_beam_strain_energy(b);
    printf("energy %.9e  work %.9e  (%.2e rel)\n", E, work, E / work - 1);
    FVT_REL(E, work, 1e-4);
    FVT_REL(u[2] / L, 0.603253, 5e-3); /* elastica P L^2/EI = 3, warm-started path */
    fv_beam_destroy(b);
}

/* With no step halving allowed the large load fails with FV_ERR_CONVERGENCE
 * and the load level reached; solving again with halving allowed continues
 * from the state kept and lands on the answer of a fresh solve. */
static void failure_and_continuation(void)
{
    setup s = basic();
    fv_beam_options o;
    fv_beam_options_default(&o);
    o.max_cutbacks = 0;
    o.initial_steps = 8;
    o.max_iterations = 6;
    o.predictor = 0; /* with it these eight steps converge: the failure is the point here */
    fv_beam *b = make(&s, &o);
    double L = s.L, EI = s.sec[0].EI_flap, P = 10.0 * EI / (L * L);
    double F[3 * (NE + 1)] = {0};
    F[3 * NE + 2] = P;
    fv_beam_loads l = {.node_force = F};
    fv_error err;
    int rc = fv_beam_solve(b, &l, &err);
    const fv_beam_report *rep = fv_beam_last_report(b);
    printf("no cut-back: rc %d load reached %.3f: %s\n", rc, rep->load_reached, rc ? err.msg : "");
    FVT_CHECK(rc == FV_ERR_CONVERGENCE);
    FVT_CHECK(rep->load_reached > 0.0 && rep->load_reached < 1.0);
    FVT_CHECK(strstr(err.msg, "load level reached") != NULL);
    double u[3], ref[3];
    fv_beam_node_displacement(b, NE, u);
    FVT_CHECK(isfinite(u[2]) && u[2] > 0);

    fv_beam_options_default(&o);
    FVT_CHECK(fv_beam_set_options(b, &o, &err) == FV_OK);
    rc = fv_beam_solve(b, &l, &err);
    rep = fv_beam_last_report(b);
    fv_beam_node_displacement(b, NE, u);
    printf("continued: rc %d steps %d cutbacks %d its %d w/L %.6f\n", rc, rep->steps, rep->cutbacks,
           rep->iterations, u[2] / L);
    FVT_CHECK(rc == FV_OK);
    fv_beam *fresh = make(&s, NULL);
    FVT_CHECK(fv_beam_solve(fresh, &l, &err) == FV_OK);
    fv_beam_node_displacement(fresh, NE, ref);
    for (int i = 0; i < 3; i++)
        FVT_NEAR(u[i], ref[i], 1e-9 * L);
    FVT_REL(u[2] / L, 0.810609, 5e-3);
    /* warm start at the same loads: converged on arrival */
    rc = fv_beam_solve(b, &l, &err);
    FVT_CHECK(rc == FV_OK && fv_beam_last_report(b)->iterations <= 1);
    fv_beam_destroy(fresh);
    fv_beam_destroy(b);
}

static void invalid(void)
{
    setup s = basic();
    s.sec[0].GJ = 0;
    double xyz[6] = {0, 0, 0, 1, 0, 0}, ref[3] = {1, 0, 0};
    fv_beam_def d = {.n_nodes = 2, .xyz = xyz, .chord_ref = ref, .sections = s.sec, .n_sections = 1};
    fv_beam *b = NULL;
    fv_error err;
    FVT_CHECK(fv_beam_create(&d, NULL, &b, &err) == FV_ERR_INVALID && strstr(err.msg, "sections[0]"));
    s.sec[0].GJ = 1;
    FVT_CHECK(fv_beam_create(&d, NULL, &b, &err) == FV_ERR_GEOMETRY && strstr(err.msg, "chord_ref[0]"));
    FVT_CHECK(b == NULL);
}

int main(void)
{
    linear_limits();
    skewed();
    two_regions();
    stiff();
    energy_balance();
    failure_and_continuation();
    invalid();
    return fvt_finish("beam linear limits");
}
