/* The Goland wing with Theodorsen strip theory on the built-in beam's modes
 * (examples/goland.json): flutter against Goland & Luke (1948), 137.2 m/s
 * and 70.7 rad/s, divergence against the closed form of a uniform
 * cantilever in torsion q_D = GJ (pi / 2L)^2 / (2 pi c e), e = elastic axis
 * behind the quarter chord; p-k and g give the same flutter point. Printed:
 * the convergence in beam elements / strips and in the number of modes. */
#include "fvtest.h"
#include "goland_modes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

typedef struct {
    double vf, wf, vd, vf_g, wf_g;
    int ok;
} goland_result;

static goland_result run(int n_span, int elements, int n_modes)
{
    goland_result gr = { 0 };
    fvt_goland G;
    fv_gaf g;
    fv_error err = {0, ""};
    memset(&g, 0, sizeof g);
    int rc = fvt_goland_open(&G, n_span, 0, elements, n_modes);
    const fv_case *cs = &G.c;
    double ks[FV_FLUTTER_MAX_K];
    int nk = 0;
    if (rc == FV_OK) {
        nk = fv_default_reduced_frequencies(G.md.omega[n_modes - 1], 0.5 * cs->c_ref, 50.0, ks, FV_FLUTTER_MAX_K);
        rc = fv_gaf_alloc(&g, n_modes, nk, &err);
    }
    if (rc == FV_OK) {
        memcpy(g.k, ks, (size_t)nk * sizeof *ks);
        g.b_ref = 0.5 * cs->c_ref;
        rc = fv_strip_gaf(NULL, &G.m, G.m.xyz, &G.md, &g, &err);
    }
    fv_flutter_options o;
    fv_flutter_options_default(&o);
    o.density = cs->flow.density;
    o.v_min = 50;
    o.v_max = 300;
    o.v_step = 10;
    fv_flutter_result pk, gm;
    memset(&pk, 0, sizeof pk);
    memset(&gm, 0, sizeof gm);
    if (rc == FV_OK)
        rc = fv_flutter_solve(&G.md, &g, &o, &pk, &err);
    o.method = FV_FLUTTER_G;
    if (rc == FV_OK)
        rc = fv_flutter_solve(&G.md, &g, &o, &gm, &err);
    if (rc == FV_OK && pk.has_flutter && gm.has_flutter && pk.has_divergence) {
        gr.ok = 1;
        gr.vf = pk.flutter_speed;
        gr.wf = pk.flutter_omega;
        gr.vf_g = gm.flutter_speed;
        gr.wf_g = gm.flutter_omega;
        gr.vd = pk.divergence_speed;
    } else if (rc) {
        printf("goland %d strips %d elements %d modes: %s\n", n_span, elements, n_modes, err.msg);
    }
    if (rc == FV_OK || pk.speed) {
        printf("  %2d strips %3d elements %2d modes: p-k %.3f m/s %.3f rad/s | g %.3f m/s %.3f rad/s | "
               "divergence %.3f m/s | modes %.2f %.2f %.2f rad/s\n",
               n_span, elements, n_modes, pk.flutter_speed, pk.flutter_omega, gm.flutter_speed, gm.flutter_omega,
               pk.divergence_speed, G.md.omega[0], G.md.omega[1], G.md.omega[2]);
    }
    fv_flutter_result_free(&pk);
    fv_flutter_result_free(&gm);
    fv_gaf_free(&g);
    fvt_goland_close(&G);
    return gr;
}

int main(void)
{
    /* closed-form torsional divergence: L 6.096, c 1.8288, axis at 33 % chord */
    double L = 6.096, c = 1.8288, e = (0.33 - 0.25) * c, GJ = 0.98768e6, rho = 1.22557;
    double qd = GJ * (PI / (2 * L)) * (PI / (2 * L)) / (2 * PI * c * e), vd = sqrt(2 * qd / rho);
    printf("closed-form divergence q_D %.1f Pa, V_D %.3f m/s\n", qd, vd);

    printf("convergence in strips / beam elements (8 modes):\n");
    goland_result r10 = run(10, 10, 8);
    goland_result r20 = run(20, 40, 8);
    goland_result r40 = run(40, 40, 8);
    goland_result c40 = run(40, 10, 8); /* a beam coarser than the lattice: a node at every 4th station */
    printf("convergence in modes (20 strips, 40 elements):\n");
    goland_result m4 = run(20, 40, 4);
    goland_result m12 = run(20, 40, 12);
    FVT_CHECK(r10.ok && r20.ok && r40.ok && c40.ok && m4.ok && m12.ok);

    /* Goland & Luke 1948 (strip theory): 137.2 m/s, 70.7 rad/s */
    FVT_NEAR(r20.vf, 137.2, 0.02 * 137.2);
    FVT_NEAR(r20.wf, 70.7, 0.03 * 70.7);
    FVT_NEAR(r40.vf, 137.2, 0.02 * 137.2);
    /* converged: doubling strips changes the flutter speed by < 0.5 %, more modes by < 0.2 % */
    FVT_NEAR(r40.vf / r20.vf, 1.0, 0.005);
    FVT_NEAR(m12.vf / r20.vf, 1.0, 0.002);
    /* 10 beam elements under 40 strips (modes interpolated onto the lattice)
     * against 40 under 40 */
    printf("coarse beam: 10 elements under 40 strips %.3f m/s against 40 elements %.3f m/s (%+.3f %%)\n", c40.vf,
           r40.vf, 100.0 * (c40.vf / r40.vf - 1.0));
    FVT_NEAR(c40.vf / r40.vf, 1.0, 0.005);
    FVT_NEAR(c40.wf / r40.wf, 1.0, 0.005);
    /* p-k and g agree at g = 0 (both refined to 0.01 %) */
    FVT_REL(r20.vf_g, r20.vf, 2e-4);
    FVT_REL(r20.wf_g, r20.wf, 2e-4);
    FVT_REL(r40.vf_g, r40.vf, 2e-4);
    /* divergence: strip theory without tip loss is the torsional closed form */
    FVT_NEAR(r40.vd / vd, 1.0, 0.01);
    FVT_NEAR(r20.vd / vd, 1.0, 0.01);
    return fvt_finish("flutter_goland");
}
