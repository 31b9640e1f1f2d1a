/* Strip theory: Theodorsen's C(k) against tabulated values and its limits,
 * and the generalized forces of a uniform wing in pure plunge and pitch
 * against the closed-form typical-section coefficients (Smilg-Wasserman
 * form L_h, L_a, M_h, M_a, an algebraically different arrangement of the
 * same theory) at several k, plus the quasi-steady k = 0 limit. */
#include "fvtest.h"
#include "section.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static double complex C_of(double k)
{
    double r, i;
    fv_theodorsen(k, &r, &i);
    return r + I * i;
}

static void test_theodorsen(void)
{
    /* Bisplinghoff, Ashley & Halfman, Table 5-1 (4 digits) */
    static const double tab[][3] = { { 0.1, 0.8319, -0.1723 }, { 0.2, 0.7276, -0.1886 }, { 0.5, 0.5979, -0.1507 },
                                     { 1.0, 0.5394, -0.1003 }, { 2.0, 0.5129, -0.0577 } };
    for (size_t t = 0; t < sizeof tab / sizeof *tab; t++) {
        double complex C = C_of(tab[t][0]);
        FVT_NEAR(creal(C), tab[t][1], 1.5e-4);
        FVT_NEAR(cimag(C), tab[t][2], 1.5e-4);
    }
    FVT_NEAR(creal(C_of(0.0)), 1.0, 0.0);
    FVT_NEAR(creal(C_of(1e-6)), 1.0, 1e-5);
    FVT_NEAR(creal(C_of(200.0)), 0.5, 1e-3);
    FVT_NEAR(cimag(C_of(200.0)), 0.0, 1e-3);
}

/* Closed form per unit span and per q_inf: lift up and moment nose up for
 * plunge h (down, m) and pitch alpha (rad). */
static void closed_form(double k, double b, double a, double h, double alpha, double complex *L, double complex *M)
{
    double complex C = C_of(k);
    double complex Lh = 1.0 - 2.0 * I * C / k;
    double complex La = 0.5 - I * (1.0 + 2.0 * C) / k - 2.0 * C / (k * k);
    double complex Mh = 0.5, Ma = 3.0 / 8.0 - I / k;
    double e = 0.5 + a;
    double f = 2.0 * PI * b * k * k; /* pi rho b^3 omega^2 / (q b) */
    double complex P = f * (Lh * h / b + (La - Lh * e) * alpha);               /* down */
    double complex T = f * b * ((Mh - Lh * e) * h / b + (Ma - (La + Mh) * e + Lh * e * e) * alpha);
    *L = -P;
    *M = T;
}

static double complex gaf_at(const fv_gaf *g, int l, int i, int j)
{
    int n = g->n_modes;
    const double *q = g->Q + 2 * ((size_t)l * n * n + i + n * j);
    return q[0] + I * q[1];
}

static void test_section_gaf(void)
{
    fvt_section s = { .b = 1.0, .span = 6.0, .a = -0.2, .nb = 5, .npc = 4 };
    fv_error err;
    fv_mesh m;
    fv_modes md;
    fv_gaf g;
    FVT_CHECK(fvt_section_mesh(&s, &m, &err) == FV_OK);
    FVT_CHECK(fvt_section_unit_motions(&s, &m, &md, &err) == FV_OK);
    const double ks[] = { 0.0, 0.05, 0.2, 0.5, 1.0, 2.0 };
    FVT_CHECK(fvt_section_gaf(&s, &m, &md, ks, 6, &g, &err) == FV_OK);
    /* mode 0: h = 1 (down), mode 1: alpha = 1; Q_ij = span (-L_j h_i + M_j alpha_i) */
    for (int l = 1; l < 6; l++) {
        double complex L0, M0, L1, M1;
        closed_form(ks[l], s.b, s.a, 1.0, 0.0, &L0, &M0);
        closed_form(ks[l], s.b, s.a, 0.0, 1.0, &L1, &M1);
        double complex want[2][2] = { { -L0 * s.span, -L1 * s.span }, { M0 * s.span, M1 * s.span } };
        for (int i = 0; i < 2; i++)
            for (int j = 0; j < 2; j++) {
                double complex got = gaf_at(&g, l, i, j);
                double scale = cabs(want[i][j]) + 1e-3 * s.span;
                FVT_NEAR(creal(got) / scale, creal(want[i][j]) / scale, 1e-12);
                FVT_NEAR(cimag(got) / scale, cimag(want[i][j]) / scale, 1e-12);
            }
    }
    /* quasi-steady: lift 2 pi c alpha at the quarter chord, nothing from plunge */
    double c = 2.0 * s.b, e = s.b * (0.5 + s.a);
    FVT_NEAR(creal(gaf_at(&g, 0, 0, 1)), -s.span * 2 * PI * c, 1e-12); /* lift up on a plunge measured down */
    FVT_NEAR(creal(gaf_at(&g, 0, 1, 1)), s.span * 2 * PI * c * e, 1e-12);
    FVT_NEAR(cabs(gaf_at(&g, 0, 0, 0)), 0.0, 1e-12);
    FVT_NEAR(cabs(gaf_at(&g, 0, 1, 0)), 0.0, 1e-12);
    FVT_NEAR(cimag(gaf_at(&g, 0, 1, 1)), 0.0, 1e-12);

    /* the same section pitched 10 deg nose-up about y as a rigid body: each strip
     * in its own frame gives the same Q (motion measured along the strip normal) */
    fv_modes rot;
    FVT_CHECK(fv_modes_copy(&rot, &md, &err) == FV_OK);
    double th = 10.0 * PI / 180.0, ct = cos(th), st = sin(th);
    double *xyz = malloc(3 * (size_t)m.n_nodes * sizeof *xyz);
    for (int k = 0; k < m.n_nodes; k++) {
        double x = m.xyz[3 * k], z = m.xyz[3 * k + 2];
        xyz[3 * k] = ct * x + st * z;
        xyz[3 * k + 1] = m.xyz[3 * k + 1];
        xyz[3 * k + 2] = -st * x + ct * z;
        for (int mo = 0; mo < 2; mo++) {
            double *u = rot.shape + 3 * ((size_t)mo * m.n_nodes + k);
            double ux = u[0], uz = u[2];
            u[0] = ct * ux + st * uz;
            u[2] = -st * ux + ct * uz;
        }
    }
    fv_gaf g2;
    FVT_CHECK(fv_gaf_alloc(&g2, 2, 6, &err) == FV_OK);
    memcpy(g2.k, ks, sizeof ks);
    g2.b_ref = s.b;
    fv_strip_options so = { .axis_chord_fraction = 0.5 * (1.0 + s.a) };
    FVT_CHECK(fv_strip_gaf(&so, &m, xyz, &rot, &g2, &err) == FV_OK);
    double dmax = 0.0;
    for (size_t e2 = 0; e2 < 2 * 6 * 4; e2++)
        dmax = fmax(dmax, fabs(g2.Q[e2] - g.Q[e2]) / (fabs(g.Q[e2]) + 1.0));
    FVT_NEAR(dmax, 0.0, 1e-12);

    /* bad input names what is wrong */
    g2.b_ref = 0.0;
    FVT_CHECK(fv_strip_gaf(&so, &m, xyz, &rot, &g2, &err) == FV_ERR_INVALID);
    FVT_CHECK(strstr(err.msg, "semichord") != NULL);
    free(xyz);
    fv_gaf_free(&g2);
    fv_modes_free(&rot);
    fv_gaf_free(&g);
    fv_modes_free(&md);
    fv_mesh_free(&m);
}

/* The spline reproduces a cubic exactly between the points only for natural
 * end conditions matched; check instead a smooth function's interpolation
 * and derivative converge at fourth/third order and hit the table points. */
static void test_interpolation(void)
{
    fv_error err;
    fv_gaf g;
    int nk = 41;
    FVT_CHECK(fv_gaf_alloc(&g, 1, nk, &err) == FV_OK);
    for (int l = 0; l < nk; l++) {
        g.k[l] = 0.05 * l;
        double complex C = C_of(g.k[l]);
        g.Q[2 * l] = creal(C);
        g.Q[2 * l + 1] = cimag(C);
    }
    double Q[2], dQ[2];
    FVT_CHECK(fv_gaf_interpolate(&g, 0.35, Q, dQ, &err) == FV_OK);
    FVT_NEAR(Q[0], creal(C_of(0.35)), 1e-12);
    FVT_CHECK(fv_gaf_interpolate(&g, 0.7625, Q, dQ, &err) == FV_OK);
    FVT_NEAR(Q[0], creal(C_of(0.7625)), 2e-6);
    FVT_NEAR(Q[1], cimag(C_of(0.7625)), 2e-6);
    double hk = 1e-5;
    double complex dC = (C_of(0.7625 + hk) - C_of(0.7625 - hk)) / (2 * hk);
    FVT_NEAR(dQ[0], creal(dC), 2e-4);
    FVT_NEAR(dQ[1], cimag(dC), 2e-4);
    fv_gaf_free(&g);
}

int main(void)
{
    test_theodorsen();
    test_section_gaf();
    test_interpolation();
    return fvt_finish("flutter_strip");
}
