/* CalculiX shell against the built-in nonlinear beam on the AE-249 plate:
 * the same uniform pressure jump, as S4 follower pressures for ccx and as
 * panel forces split to the corner nodes for the beam. Small load: both
 * against Euler-Bernoulli. Large load (tip ~30 % of the span): the beam's
 * nodal forces are re-aimed along the deformed panel normals until they
 * stop changing (what the coupling loop does), so both see follower loads. */
#include "flexvlm/beam.h"
#include "fvccx.h"
#include "fvtest.h"
#include "plate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Panel forces dp * (vector area) on the shape xyz, a quarter to each corner. */
static void follower_node_forces(const fv_mesh *m, const double *xyz, double dp, double *f)
{
    memset(f, 0, 3 * (size_t)m->n_nodes * sizeof *f);
    for (int j = 0; j < m->npc; j++)
        for (int i = 0; i < m->nb; i++) {
            int la = fv_mesh_node(m, i, j), lb = fv_mesh_node(m, i + 1, j);
            int ta = fv_mesh_node(m, i, j + 1), tb = fv_mesh_node(m, i + 1, j + 1);
            double d1[3], d2[3], a[3];
            for (int k = 0; k < 3; k++) {
                d1[k] = xyz[3 * tb + k] - xyz[3 * la + k]; /* LE_A -> TE_B */
                d2[k] = xyz[3 * lb + k] - xyz[3 * ta + k]; /* TE_A -> LE_B */
            }
            /* Vector area of the quad, pointing up (+z) when flat. */
            a[0] = 0.5 * (d1[1] * d2[2] - d1[2] * d2[1]);
            a[1] = 0.5 * (d1[2] * d2[0] - d1[0] * d2[2]);
            a[2] = 0.5 * (d1[0] * d2[1] - d1[1] * d2[0]);
            int c4[4] = {la, lb, ta, tb};
            for (int n = 0; n < 4; n++)
                for (int k = 0; k < 3; k++)
                    f[3 * c4[n] + k] += 0.25 * dp * a[k];
        }
}

static double ccx_tip(plate *p, double dp, double *seconds)
{
    p->c.structure.model = FV_STRUCT_CALCULIX;
    fv_structure_solver s;
    fv_error err;
    double w = NAN;
    if (fvccx_structure_create(&p->c, &p->m, NULL, &s, &err) != FV_OK) {
        fprintf(stderr, "ccx create: %s\n", err.msg);
        FVT_CHECK(0);
        return w;
    }
    double *dps = malloc((size_t)p->m.n_panels * sizeof *dps);
    double *xyz = malloc(3 * (size_t)p->m.n_nodes * sizeof *xyz);
    for (int k = 0; k < p->m.n_panels; k++)
        dps[k] = dp;
    fv_struct_loads L = {p->m.n_nodes, p->m.n_panels, p->m.xyz, NULL, dps, 1.0};
    int rc = s.solve(s.ctx, &L, xyz, &err);
    if (rc)
        fprintf(stderr, "ccx solve: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    if (!rc)
        w = plate_tip_w(p, xyz);
    fvccx_stats st;
    fvccx_structure_stats(&s, &st, &err);
    *seconds = st.last_seconds;
    s.destroy(s.ctx);
    free(dps);
    free(xyz);
    return w;
}

/* Beam tip under dp: one solve with forces on the flat plate, or (follow)
 * fixed-point iterations re-aiming them on the deformed shape. */
static double beam_tip(plate *p, double dp, int follow, int *iterations)
{
    fv_section *s = &p->section;
    double b = PLATE_CHORD, t = PLATE_T, G = PLATE_E / (2.0 * (1.0 + s->nu));
    s->EA = PLATE_E * b * t;
    s->EI_flap = PLATE_E * b * t * t * t / 12.0;
    s->EI_chord = PLATE_E * t * b * b * b / 12.0;
    s->GJ = G * b * t * t * t / 3.0;
    p->c.structure.model = FV_STRUCT_BEAM;
    /* One beam element per strip: the loads sit at the aero stations, so a
     * refined beam gives the same small-load tip (checked: 40 elements
     * 1.220887e-3 m as 10). */
    p->c.structure.elements = 0;
    p->c.structure.axis_chord_fraction = 0.5;
    fv_structure_solver st;
    fv_error err;
    double w = NAN;
    if (fv_beam_structure_create(&p->c, &p->m, NULL, &st, &err) != FV_OK) {
        fprintf(stderr, "beam create: %s\n", err.msg);
        FVT_CHECK(0);
        return w;
    }
    size_t n3 = 3 * (size_t)p->m.n_nodes;
    double *f = malloc(n3 * sizeof *f), *x = malloc(n3 * sizeof *x), *xn = malloc(n3 * sizeof *xn);
    memcpy(x, p->m.xyz, n3 * sizeof *x);
    int it = 0, rc = FV_OK;
    for (; it < 100; it++) {
        follower_node_forces(&p->m, follow ? x : p->m.xyz, dp, f);
        fv_struct_loads L = {p->m.n_nodes, p->m.n_panels, x, f, NULL, 1.0};
        rc = st.solve(st.ctx, &L, xn, &err);
        if (rc) {
            fprintf(stderr, "beam solve: %s\n", err.msg);
            break;
        }
        double d = 0.0;
        for (size_t k = 0; k < n3; k++)
            d = fmax(d, fabs(xn[k] - x[k]));
        memcpy(x, xn, n3 * sizeof *x);
        if (!follow || d < 1e-10)
            break;
    }
    FVT_CHECK(rc == FV_OK);
    if (!rc)
        w = plate_tip_w(p, x);
    *iterations = it + 1;
    st.destroy(st.ctx);
    free(f);
    free(x);
    free(xn);
    return w;
}

int main(void)
{
    plate p;
    double t;
    int its;

    /* Small load, nu = 0: the plate is a beam. */
    FVT_CHECK(plate_build(&p, 4, 10, 0.0) == 0);
    double q = 2.0, w_eb = plate_eb_tip(q);
    double wc = ccx_tip(&p, q, &t);
    double wb = beam_tip(&p, q, 0, &its);
    printf("dp = %g Pa, nu = 0, 4x10: ccx %.6e m, beam %.6e m, EB %.6e m; ccx/beam %.5f\n", q, wc, wb, w_eb,
           wc / wb);
    FVT_REL(wb, w_eb, 0.005);
    FVT_REL(wc, wb, 0.01);

    plate_free(&p);

    /* Large load, nu = 0, both with follower loads, 4 x 20 (4 x 10 is 2.4 %
     * stiffer than converged in ccx at this deflection; 4 x 40 adds 0.07 %). */
    FVT_CHECK(plate_build(&p, 4, 20, 0.0) == 0);
    q = 200.0;
    wc = ccx_tip(&p, q, &t);
    wb = beam_tip(&p, q, 1, &its);
    int its_dead;
    double wd = beam_tip(&p, q, 0, &its_dead);
    printf("dp = %g Pa, nu = 0, 4x20: ccx NLGEOM follower %.6e m (%.3f s), beam follower %.6e m (%d "
           "iterations), beam dead load %.6e m, linear EB %.6e m; ccx/beam %.5f\n",
           q, wc, t, wb, its, wd, plate_eb_tip(q), wc / wb);
    FVT_CHECK(wc > 0.3 * PLATE_SPAN);
    FVT_REL(wc, wb, 0.01);
    FVT_CHECK(fabs(wc - wd) > 0.03 * wc); /* the comparison does tell follower from dead loads */
    plate_free(&p);

    /* nu = 0.33 on 6 x 20: the plate effect of the clamped root. */
    FVT_CHECK(plate_build(&p, 6, 20, 0.33) == 0);
    wc = ccx_tip(&p, q, &t);
    wb = beam_tip(&p, q, 1, &its);
    printf("dp = %g Pa, nu = 0.33, 6x20: ccx %.6e m (%.3f s), beam follower %.6e m; ccx/beam %.5f\n", q, wc, t,
           wb, wc / wb);
    FVT_CHECK(wc / wb > 0.93 && wc / wb < 0.99);
    plate_free(&p);
    return fvt_finish("test_ccx_vs_beam");
}
