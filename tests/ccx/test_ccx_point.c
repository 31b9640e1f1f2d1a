/* Point masses and point loads in the CalculiX shell model, with real ccx:
 * a tip mass lowers the first bending frequency as the closed-form
 * cantilever-with-tip-mass equation says; gravity acts on the point mass
 * (tip deflection against Euler-Bernoulli with the tip weight); point loads
 * at the tip nodes reproduce our measured 1 N prestressed modes through
 * the solver; and the cross-check of the issue: a tip-loaded cantilever's
 * prestressed modes, beam against CalculiX on the same plate. */
#include "flexvlm/beam.h"
#include "flexvlm/dynamics.h"
#include "fvccx.h"
#include "fvtest.h"
#include "plate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.283185307179586

static double hz(const fv_modes *md, int k) { return md->omega[k] / TWO_PI; }

/* Root of 1 + cos b cosh b + mu b (cos b sinh b - sin b cosh b) = 0 in
 * (0.5, 1.8752]: first bending of a cantilever with a tip mass mu m L. */
static double tip_mass_beta(double mu)
{
    double lo = 0.5, hi = 1.8752;
    for (int it = 0; it < 200; it++) {
        double b = 0.5 * (lo + hi);
        double f = 1 + cos(b) * cosh(b) + mu * b * (cos(b) * sinh(b) - sin(b) * cosh(b));
        double flo = 1 + cos(lo) * cosh(lo) + mu * lo * (cos(lo) * sinh(lo) - sin(lo) * cosh(lo));
        if ((f > 0) == (flo > 0))
            lo = b;
        else
            hi = b;
    }
    return 0.5 * (lo + hi);
}

static int make(plate *p, int nlgeom, fv_structure_solver *s)
{
    fvccx_options o;
    fvccx_options_init(&o);
    o.nlgeom = nlgeom;
    fv_error err;
    int rc = fvccx_structure_create(&p->c, &p->m, &o, s, &err);
    if (rc)
        fprintf(stderr, "create: %s\n", err.msg);
    return rc;
}

static int solve(plate *p, fv_structure_solver *s, double *xyz)
{
    double *dp = calloc((size_t)p->m.n_panels, sizeof *dp);
    fv_struct_loads L = {p->m.n_nodes, p->m.n_panels, p->m.xyz, NULL, dp, 1.0};
    fv_error err;
    int rc = s->solve(s->ctx, &L, xyz, &err);
    if (rc)
        fprintf(stderr, "solve: %s\n", err.msg);
    free(dp);
    return rc;
}

static void test_tip_mass(void)
{
    plate p;
    FVT_CHECK(plate_build(&p, 4, 20, 0.0) == 0);
    const double M = 0.03458; /* the AE-249/B ballast */
    fv_point_mass pm = {{0.5 * PLATE_CHORD, PLATE_SPAN, 0.0}, M, {0, 0, 0}};
    p.c.structure.n_point_masses = 1;
    p.c.structure.point_masses = &pm;
    fv_structure_solver s;
    fv_error err;
    if (make(&p, 0, &s) == FV_OK) {
        fv_modes md;
        int rc = fvccx_structure_modes(&s, NULL, 2, &md, NULL, &err);
        FVT_CHECK(rc == FV_OK);
        if (rc == FV_OK) {
            double L = PLATE_SPAN, mpl = PLATE_RHO * PLATE_T * PLATE_CHORD;
            double EI = PLATE_E * PLATE_CHORD * pow(PLATE_T, 3) / 12.0;
            double beta = tip_mass_beta(M / (mpl * L));
            double f = beta * beta / (TWO_PI * L * L) * sqrt(EI / mpl);
            printf("4x20 nu=0, tip mass %.5g kg (%.3f x the plate): f1 %.4f Hz vs beam with tip mass %.4f Hz "
                   "(beta L %.5f), ratio %.5f\n",
                   M, M / (mpl * L), hz(&md, 0), f, beta, hz(&md, 0) / f);
            FVT_REL(hz(&md, 0), f, 0.005);
            fv_modes_free(&md);
        }
        s.destroy(s.ctx);
    }
    /* Gravity on the plate and on the tip mass, linear: Euler-Bernoulli
     * w = g (mpl L^4 / (8 EI) + M L^3 / (3 EI)). */
    p.c.structure.gravity = 9.81;
    if (make(&p, 0, &s) == FV_OK) {
        double *xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz);
        if (solve(&p, &s, xyz) == FV_OK) {
            double L = PLATE_SPAN, mpl = PLATE_RHO * PLATE_T * PLATE_CHORD;
            double EI = PLATE_E * PLATE_CHORD * pow(PLATE_T, 3) / 12.0;
            double w_eb = -9.81 * (mpl * pow(L, 4) / (8 * EI) + M * pow(L, 3) / (3 * EI));
            double w = plate_tip_w(&p, xyz);
            printf("gravity with the tip mass: tip w %.6e m vs Euler-Bernoulli %.6e (ratio %.5f); plate alone %.6e\n",
                   w, w_eb, w / w_eb, -9.81 * mpl * pow(L, 4) / (8 * EI));
            FVT_REL(w, w_eb, 0.01);
        } else
            FVT_CHECK(0);
        free(xyz);
        s.destroy(s.ctx);
    }
    /* A massless point mass is left out; a negative one is refused. */
    pm.mass = -1.0;
    FVT_CHECK(fvccx_structure_create(&p.c, &p.m, NULL, &s, &err) == FV_ERR_INVALID &&
              strstr(err.msg, "point_masses[0].mass"));
    plate_free(&p);
}

/* 1 N at the tip as three point loads (one a little off its node): the
 * regression values of test_ccx_modes, now through the case and the
 * solver: NLGEOM + PERTURBATION 6.0179 Hz, unloaded 5.5756 Hz. */
static void test_point_loads(void)
{
    plate p;
    FVT_CHECK(plate_build(&p, 2, 10, 0.33) == 0);
    fv_point_load pl[3];
    for (int j = 0; j < 3; j++) {
        const double *x = p.m.xyz + 3 * fv_mesh_node(&p.m, p.m.nb, j);
        fv_point_load q = {{x[0], x[1], x[2]}, {0, 0, 1.0 / 3.0}};
        pl[j] = q;
    }
    pl[1].position[0] += 0.003; /* 3 mm off the mid-chord node: still its nearest */
    p.c.structure.n_point_loads = 3;
    p.c.structure.point_loads = pl;
    fv_structure_solver s;
    fv_error err;
    if (make(&p, 1, &s) == FV_OK) {
        double *xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz);
        fv_modes m0, m1;
        int rc = fvccx_structure_modes(&s, NULL, 4, &m0, NULL, &err);
        rc |= solve(&p, &s, xyz);
        rc |= fvccx_structure_modes(&s, NULL, 4, &m1, NULL, &err);
        FVT_CHECK(rc == FV_OK);
        if (rc == FV_OK) {
            printf("10x2 nu=0.33, point loads 3 x 1/3 N: tip w %.4f m, f1 %.4f -> %.4f Hz, f2 %.4f -> %.4f Hz\n",
                   plate_tip_w(&p, xyz), hz(&m0, 0), hz(&m1, 0), hz(&m0, 1), hz(&m1, 1));
            FVT_REL(hz(&m0, 0), 5.5756, 2e-4);
            FVT_REL(hz(&m1, 0), 6.0179, 2e-4);
            FVT_REL(plate_tip_w(&p, xyz), 0.0969, 0.01);
            fv_modes_free(&m0);
            fv_modes_free(&m1);
        }
        free(xyz);
        s.destroy(s.ctx);
    }
    plate_free(&p);
}

/* The same tip-loaded plate as a beam (nu = 0: the plate is a beam) and as
 * shells: unloaded and prestressed frequencies, modes paired by MAC on the
 * aerodynamic nodes. */
static void test_beam_vs_ccx(void)
{
    plate p;
    FVT_CHECK(plate_build(&p, 4, 20, 0.0) == 0);
    const double F = 1.0;
    fv_point_load pl[5];
    for (int j = 0; j <= 4; j++) {
        const double *x = p.m.xyz + 3 * fv_mesh_node(&p.m, p.m.nb, j);
        fv_point_load q = {{x[0], x[1], x[2]}, {0, 0, F / 5.0}};
        pl[j] = q;
    }
    p.c.structure.n_point_loads = 5;
    p.c.structure.point_loads = pl;

    /* The beam twin: mid-chord axis, one element per strip. */
    fv_case cb = p.c;
    fv_section sb = p.section;
    double b = PLATE_CHORD, t = PLATE_T, E = PLATE_E, G = E / 2.0;
    sb.EA = E * b * t;
    sb.EI_flap = E * b * t * t * t / 12.0;
    sb.EI_chord = E * t * b * b * b / 12.0;
    sb.GJ = G * b * t * t * t / 3.0;
    sb.mass_per_length = PLATE_RHO * b * t;
    sb.torsional_inertia = PLATE_RHO * t * b * (b * b + t * t) / 12.0;
    cb.structure.model = FV_STRUCT_BEAM;
    cb.structure.sections = &sb;
    cb.structure.axis_chord_fraction = 0.5;

    fv_structure_solver sc, sbm;
    fv_error err;
    int ok = make(&p, 1, &sc) == FV_OK;
    ok = ok && fv_beam_structure_create(&cb, &p.m, NULL, &sbm, &err) == FV_OK;
    FVT_CHECK(ok);
    if (!ok) {
        plate_free(&p);
        return;
    }
    double *xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz), *xb = malloc(3 * (size_t)p.m.n_nodes * sizeof *xb);
    double *zero = calloc(3 * (size_t)p.m.n_nodes, sizeof *zero), *dp = calloc((size_t)p.m.n_panels, sizeof *dp);
    fv_struct_loads L = {p.m.n_nodes, p.m.n_panels, p.m.xyz, zero, dp, 1.0};
    const int n = 4;
    fv_modes c0, c1, b0, b1;
    int rc = fvccx_structure_modes(&sc, NULL, n, &c0, NULL, &err);
    rc |= fv_beam_structure_modes(&sbm, n, &b0, &err);
    rc |= sc.solve(sc.ctx, &L, xyz, &err);
    rc |= sbm.solve(sbm.ctx, &L, xb, &err);
    rc |= fvccx_structure_modes(&sc, NULL, n, &c1, NULL, &err);
    rc |= fv_beam_structure_modes(&sbm, n, &b1, &err);
    if (rc)
        fprintf(stderr, "beam vs ccx: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    if (rc == FV_OK) {
        printf("tip load %.1f N, 4x20 nu=0: tip w ccx %.5f m, beam %.5f m\n", F, plate_tip_w(&p, xyz),
               plate_tip_w(&p, xb));
        FVT_REL(plate_tip_w(&p, xb), plate_tip_w(&p, xyz), 0.02);
        double mac0[16], mac1[16];
        fv_modes_mac(&c0, &b0, mac0, &err);
        fv_modes_mac(&c1, &b1, mac1, &err);
        for (int st = 0; st < 2; st++) {
            const fv_modes *cm = st ? &c1 : &c0, *bm = st ? &b1 : &b0;
            const double *mac = st ? mac1 : mac0;
            for (int i = 0; i < n; i++) {
                int jb = 0;
                for (int j = 1; j < n; j++)
                    if (mac[i + n * j] > mac[i + n * jb])
                        jb = j;
                printf("  %s ccx mode %d %9.4f Hz ~ beam mode %d %9.4f Hz (MAC %.4f, ratio %.4f)\n",
                       st ? "loaded  " : "unloaded", i + 1, hz(cm, i), jb + 1, hz(bm, jb), mac[i + n * jb],
                       hz(bm, jb) / hz(cm, i));
                /* First and second bending within 1 % (measured 0.05-0.1 %
                 * and 0.3-0.4 %). The torsion-like third and fourth modes
                 * differ more: ccx's 4-element chord is stiff in torsion
                 * (test_ccx_modes) and the loaded lateral-torsion mode
                 * differs by 25 % (docs/CALCULIX_CLIENT.md). */
                if (i < 2) {
                    FVT_CHECK(jb == i && mac[i + n * i] > 0.99);
                    FVT_REL(hz(bm, i), hz(cm, i), 0.01);
                }
            }
            if (st == 1) {
                /* The preload stiffens both by about the same amount. */
                double rc_ = hz(&c1, 0) / hz(&c0, 0), rb = hz(&b1, 0) / hz(&b0, 0);
                printf("  first bending prestress factor: ccx %.5f, beam %.5f\n", rc_, rb);
                FVT_CHECK(rc_ > 1.02 && rb > 1.02);
                FVT_NEAR(rb, rc_, 0.01);
            }
        }
        fv_modes_free(&c0);
        fv_modes_free(&c1);
        fv_modes_free(&b0);
        fv_modes_free(&b1);
    }
    plate_pair_end(&p, &sc, &sbm, xyz, xb, zero, dp);
}

int main(void)
{
    test_tip_mass();
    test_point_loads();
    test_beam_vs_ccx();
    return fvt_finish("test_ccx_point");
}
