/* The two stiffnesses of the beam's modes (fv_beam_modal_stiffness):
 * TANGENT (prestressed, the tangent at the equilibrium) and
 * DEFORMED_LINEAR (the stress-free stiffness of the current shape: what a
 * linear modal analysis of the exported deformed geometry gives).
 * - unloaded: both give the same modes;
 * - a straight cantilever in axial tension (0.5 of the buckling load):
 *   DEFORMED_LINEAR = the unloaded modes (the shape hardly changes), TANGENT
 *   raises the first flap mode (the tension's geometric stiffness);
 * - a cantilever bent by a 1 N tip force (w/L 0.27): DEFORMED_LINEAR equals
 *   the modes of a second, unloaded beam built in the bent shape (two
 *   independent routes), and differs from TANGENT;
 * - frame invariance: a rigidly rotated straight beam, the same modes. */
#include "fvtest.h"

#include <flexvlm/beam.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXN 41
#define NM 6
#define PI 3.14159265358979323846

/* beam along x (chord along y) turned by R (row-major, NULL = none), or at
 * the nodes xyz / element chords ref given */
static fv_beam *make(int ne, double L, const fv_section *sec, const double *R, const double *xyz_in,
                     const double *ref_in)
{
    double xyz[3 * MAXN] = {0}, ref[3 * MAXN] = {0};
    for (int k = 0; k <= ne; k++) {
        double p[3] = {L * k / ne, 0, 0};
        for (int i = 0; i < 3; i++)
            xyz[3 * k + i] = xyz_in ? xyz_in[3 * k + i] : R ? R[3 * i] * p[0] : p[i];
    }
    for (int e = 0; e < ne; e++)
        for (int i = 0; i < 3; i++)
            ref[3 * e + i] = ref_in ? ref_in[3 * e + i] : R ? R[3 * i + 1] : (i == 1);
    fv_beam_def d = {.n_nodes = ne + 1, .xyz = xyz, .chord_ref = ref, .sections = sec, .n_sections = 1};
    fv_beam *b = NULL;
    fv_error err;
    if (fv_beam_create(&d, NULL, &b, &err)) {
        printf("create: %s\n", err.msg);
        FVT_CHECK(0);
    }
    return b;
}

static void modes(fv_beam *b, fv_beam_modal_stiffness kind, double om[NM])
{
    int n = fv_beam_n_nodes(b);
    double *phi = malloc(sizeof(double) * 6 * (size_t)n * NM);
    fv_error err;
    int rc = fv_beam_modes_kind(b, kind, NM, om, phi, &err);
    if (rc)
        printf("modes: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    free(phi);
}

static void print(const char *what, const double om[NM])
{
    printf("%-34s", what);
    for (int m = 0; m < NM; m++)
        printf(" %10.4f", om[m] / (2 * PI));
    printf(" Hz\n");
}

static fv_section plain(void)
{
    return (fv_section){.EA = 1e9, .GJ = 300.0, .EI_flap = 800.0, .EI_chord = 4e5, .mass_per_length = 1.5,
                        .mass_offset = 0.01, .torsional_inertia = 0.002};
}

static void unloaded_and_tension(void)
{
    fv_section sec = plain();
    int ne = 20;
    double L = 2.0, Pcr = PI * PI * sec.EI_flap / (4 * L * L);
    fv_beam *b = make(ne, L, &sec, NULL, NULL, NULL);
    double t0[NM], l0[NM], t1[NM], l1[NM];
    modes(b, FV_BEAM_K_TANGENT, t0);
    modes(b, FV_BEAM_K_DEFORMED_LINEAR, l0);
    print("unloaded, tangent", t0);
    print("unloaded, deformed linear", l0);
    for (int m = 0; m < NM; m++)
        FVT_REL(l0[m], t0[m], 1e-7);
    double F[3 * MAXN] = {0};
    F[3 * ne] = 0.5 * Pcr;
    fv_beam_loads l = {.node_force = F};
    fv_error err;
    FVT_CHECK(fv_beam_solve(b, &l, &err) == FV_OK);
    modes(b, FV_BEAM_K_TANGENT, t1);
    modes(b, FV_BEAM_K_DEFORMED_LINEAR, l1);
    print("tension 0.5 Pcr, tangent", t1);
    print("tension 0.5 Pcr, deformed linear", l1);
    /* the shape changes by the strain T/EA = 2.5e-7 only */
    for (int m = 0; m < NM; m++)
        FVT_REL(l1[m], t0[m], 1e-6);
    /* first flap: the tension's geometric stiffness (test_beam_modes checks
     * the default modes against the frequency equation of the tensioned
     * beam; TANGENT is those modes, bit for bit) */
    printf("first flap under tension: tangent x %.5f, deformed linear x %.7f\n", t1[0] / t0[0], l1[0] / t0[0]);
    FVT_CHECK(t1[0] / t0[0] > 1.15);
    double dflt[NM], *phi = malloc(sizeof(double) * 6 * (ne + 1) * NM);
    FVT_CHECK(fv_beam_modes(b, NM, dflt, phi, &err) == FV_OK);
    FVT_CHECK(memcmp(dflt, t1, sizeof dflt) == 0);
    free(phi);
    fv_beam_destroy(b);
}

/* The AE-249/B plate as a beam (as test_beam_modes' tip_loaded), bent by a
 * dead 1 N tip force along z. */
static void bent(void)
{
    double E = 69e9, G = 25.94e9, t = 8.124e-4, c = 0.04, rho = 2800, L = 0.35;
    int ne = 20;
    fv_section sec = {.EA = E * c * t, .GJ = G * c * t * t * t / 3, .EI_flap = E * c * t * t * t / 12,
                      .EI_chord = E * t * c * c * c / 12, .mass_per_length = rho * c * t, .mass_offset = 0.002,
                      .torsional_inertia = rho * t * c * c * c / 12};
    fv_beam *b = make(ne, L, &sec, NULL, NULL, NULL);
    double F[3 * MAXN] = {0};
    F[3 * ne + 2] = 1.0;
    fv_beam_loads l = {.node_force = F};
    fv_error err;
    FVT_CHECK(fv_beam_solve(b, &l, &err) == FV_OK);
    double tp[NM], lin[NM], rebuilt[NM];
    modes(b, FV_BEAM_K_TANGENT, tp);
    modes(b, FV_BEAM_K_DEFORMED_LINEAR, lin);
    /* the bent shape: nodes X + u, each element's chord the mean of its end
     * sections' turned chords */
    double xyz[3 * MAXN], ref[3 * MAXN], Ra[9], Rb[9], u[3];
    for (int k = 0; k <= ne; k++) {
        fv_beam_node_position(b, k, &xyz[3 * k]);
        fv_beam_node_displacement(b, k, u);
        for (int i = 0; i < 3; i++)
            xyz[3 * k + i] += u[i];
    }
    for (int e = 0; e < ne; e++) {
        fv_beam_node_rotation_matrix(b, e, Ra);
        fv_beam_node_rotation_matrix(b, e + 1, Rb);
        for (int i = 0; i < 3; i++)
            ref[3 * e + i] = 0.5 * (Ra[3 * i + 1] + Rb[3 * i + 1]);
    }
    fv_beam *b2 = make(ne, L, &sec, NULL, xyz, ref);
    modes(b2, FV_BEAM_K_TANGENT, rebuilt);
    printf("bent by 1 N: tip w %.4f m (w/L %.3f)\n", xyz[3 * ne + 2], xyz[3 * ne + 2] / L);
    print("bent, tangent (prestressed)", tp);
    print("bent, deformed linear", lin);
    print("unloaded beam built bent", rebuilt);
    FVT_CHECK(xyz[3 * ne + 2] / L > 0.2);
    for (int m = 0; m < NM; m++)
        FVT_REL(lin[m], rebuilt[m], 1e-5);
    /* the prestress moves the first flap mode by +8 % (CalculiX +7.9 %), the
     * deformed geometry alone far less */
    FVT_CHECK(fabs(tp[0] / lin[0] - 1) > 0.03);
    fv_beam_destroy(b2);
    fv_beam_destroy(b);
}

static void rotated(void)
{
    fv_section sec = plain();
    double a = 0.7, s = sin(a), co = cos(a), R[9] = {co, -s, 0, s * 0.6, co * 0.6, -0.8, s * 0.8, co * 0.8, 0.6};
    fv_beam *b0 = make(20, 2.0, &sec, NULL, NULL, NULL), *b1 = make(20, 2.0, &sec, R, NULL, NULL);
    double w0[NM], w1[NM];
    modes(b0, FV_BEAM_K_DEFORMED_LINEAR, w0);
    modes(b1, FV_BEAM_K_DEFORMED_LINEAR, w1);
    for (int m = 0; m < NM; m++)
        FVT_REL(w1[m], w0[m], 2e-6); /* the finite-difference tangent's error */
    fv_error err;
    FVT_CHECK(fv_beam_modes_kind(b0, (fv_beam_modal_stiffness)7, 1, w0, NULL, &err) == FV_ERR_INVALID);
    fv_beam_destroy(b0);
    fv_beam_destroy(b1);
}

int main(void)
{
    unloaded_and_tension();
    bent();
    rotated();
    return fvt_finish("test_beam_modes_prestress");
}
