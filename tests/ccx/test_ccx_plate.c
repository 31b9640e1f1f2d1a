/* CalculiX shell solver on the AE-249-size cantilever plate, with real ccx:
 * tip deflection against Euler-Bernoulli, the pressure sign, NLGEOM against
 * linear for a small load, gravity against the equivalent pressure. */
#include "fvccx.h"
#include "fvtest.h"
#include "plate.h"

#include <math.h>
#include <stdlib.h>

/* Tip deflection of the plate under a uniform pressure jump dp. */
static double tip_run(plate *p, double dp, int nlgeom, double gravity, double ramp, double inc, double *seconds)
{
    fvccx_options o;
    fvccx_options_init(&o);
    o.nlgeom = nlgeom;
    o.initial_increment = inc;
    p->c.structure.gravity = gravity;
    fv_structure_solver s;
    fv_error err;
    fv_error_clear(&err);
    double w = NAN;
    if (fvccx_structure_create(&p->c, &p->m, &o, &s, &err) != FV_OK) {
        fprintf(stderr, "create: %s\n", err.msg);
        FVT_CHECK(0);
        return w;
    }
    double *dps = malloc((size_t)p->m.n_panels * sizeof *dps);
    double *xyz = malloc(3 * (size_t)p->m.n_nodes * sizeof *xyz);
    for (int k = 0; k < p->m.n_panels; k++)
        dps[k] = dp;
    fv_struct_loads L = {p->m.n_nodes, p->m.n_panels, p->m.xyz, NULL, dps, ramp};
    int rc = s.solve(s.ctx, &L, xyz, &err);
    if (rc != FV_OK)
        fprintf(stderr, "solve: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    if (rc == FV_OK)
        w = plate_tip_w(p, xyz);
    fvccx_stats st;
    if (fvccx_structure_stats(&s, &st, &err) == FV_OK && seconds)
        *seconds = st.last_seconds;
    free(dps);
    free(xyz);
    s.destroy(s.ctx);
    return w;
}

static double tip_under(plate *p, double dp, int nlgeom, double gravity, double *seconds)
{
    return tip_run(p, dp, nlgeom, gravity, 1.0, 1.0, seconds);
}

int main(void)
{
    const double q = 2.0; /* Pa: tip ~1.2 mm, 0.35 % of the span (linear range) */
    double w_eb = plate_eb_tip(q), t;
    plate p;

    /* nu = 0: the plate is a beam; within 1 %. */
    FVT_CHECK(plate_build(&p, 4, 10, 0.0) == 0);
    double w = tip_under(&p, q, 1, 0.0, &t);
    printf("4x10 nu=0    NLGEOM: w_tip = %.6e m, EB %.6e, ratio %.5f (%.3f s)\n", w, w_eb, w / w_eb, t);
    FVT_REL(w, w_eb, 0.01);
    FVT_CHECK(w > 0.0); /* dp > 0 lifts the tip (+z) */
    double wl = tip_under(&p, q, 0, 0.0, &t);
    printf("4x10 nu=0    linear: w_tip = %.6e m, ratio %.5f (%.3f s)\n", wl, wl / w_eb, t);
    FVT_REL(w, wl, 0.01);
    double wn = tip_under(&p, -q, 0, 0.0, &t);
    printf("4x10 nu=0    linear, -dp: w_tip = %.6e m\n", wn);
    FVT_REL(wn, -wl, 1e-6);
    plate_free(&p);

    /* nu = 0.33: the clamped root stiffens the plate (anticlastic bending
     * held at the root): measured 0.933 (4x10) and 0.962 (6x20) of the
     * Euler-Bernoulli tip deflection (docs/CALCULIX_CLIENT.md). */
    FVT_CHECK(plate_build(&p, 4, 10, 0.33) == 0);
    double r4 = tip_under(&p, q, 1, 0.0, &t) / w_eb;
    printf("4x10 nu=0.33 NLGEOM: ratio %.5f (%.3f s)\n", r4, t);
    plate_free(&p);
    FVT_CHECK(plate_build(&p, 6, 20, 0.33) == 0);
    double r6 = tip_under(&p, q, 1, 0.0, &t) / w_eb;
    printf("6x20 nu=0.33 NLGEOM: ratio %.5f (%.3f s)\n", r6, t);
    plate_free(&p);
    FVT_CHECK(r4 > 0.90 && r4 < 1.0);
    FVT_CHECK(r6 > r4 && r6 < 1.0);

    /* Gravity (GRAV on the density) equals the pressure -rho t g. */
    FVT_CHECK(plate_build(&p, 4, 10, 0.0) == 0);
    double g = 9.81, qg = PLATE_RHO * PLATE_T * g;
    double wg = tip_under(&p, 0.0, 0, g, &t);
    double wp = tip_under(&p, -qg, 0, 0.0, &t);
    printf("4x10 nu=0    linear: gravity w_tip = %.6e m, pressure -rho t g %.6e, EB %.6e\n", wg, wp,
           -plate_eb_tip(qg));
    FVT_REL(wg, wp, 0.005);
    FVT_REL(wg, -plate_eb_tip(qg), 0.01);
    /* Gravity follows the coupling loop's ramp. */
    double wg2 = tip_run(&p, 0.0, 0, g, 0.5, 1.0, &t);
    FVT_REL(wg2, 0.5 * wg, 1e-5);
    plate_free(&p);

    /* Large deflection (tip ~31 % of the span): the tightened Newton
     * tolerances make the answer independent of the increment path to the
     * 7 digits ccx prints (the default controls differ by ~2e-5 here), and
     * the follower-pressure NLGEOM answer is clearly below the linear one. */
    FVT_CHECK(plate_build(&p, 4, 10, 0.33) == 0);
    double t1, t2;
    double wa = tip_run(&p, 200.0, 1, 0.0, 1.0, 1.0, &t1);
    double wb = tip_run(&p, 200.0, 1, 0.0, 1.0, 0.1, &t2);
    double wlin = tip_run(&p, 200.0, 0, 0.0, 1.0, 1.0, &t);
    printf("4x10 nu=0.33 q=200 Pa: NLGEOM w_tip %.7e (1 increment first, %.3f s), %.7e (0.1 first, %.3f s), "
           "linear %.7e\n", wa, t1, wb, t2, wlin);
    FVT_REL(wb, wa, 2e-6);
    FVT_CHECK(wa > 0.25 * PLATE_SPAN && wa < 0.97 * wlin);

    /* Increment adaptation: at ~70 % span deflection the first run fails at
     * the full load and cuts back; the second run of the same solver starts
     * with the increment that worked, has no cut-back, fewer iterations and
     * the same answer. */
    {
        fvccx_options o;
        fvccx_options_init(&o);
        fv_structure_solver s;
        fv_error err;
        FVT_CHECK(fvccx_structure_create(&p.c, &p.m, &o, &s, &err) == FV_OK);
        double *dps = malloc((size_t)p.m.n_panels * sizeof *dps);
        double *xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz);
        for (int k = 0; k < p.m.n_panels; k++)
            dps[k] = 600.0;
        fv_struct_loads L = {p.m.n_nodes, p.m.n_panels, p.m.xyz, NULL, dps, 1.0};
        fvccx_stats s1, s2;
        FVT_CHECK(s.solve(s.ctx, &L, xyz, &err) == FV_OK);
        double w1 = plate_tip_w(&p, xyz);
        fvccx_structure_stats(&s, &s1, &err);
        FVT_CHECK(s.solve(s.ctx, &L, xyz, &err) == FV_OK);
        double w2 = plate_tip_w(&p, xyz);
        fvccx_structure_stats(&s, &s2, &err);
        printf("4x10 nu=0.33 q=600 Pa: w_tip %.7e, run 1: %d iterations, %d cut-backs, %.3f s; run 2 (first "
               "increment %.3g): %d iterations, %d cut-backs, %.3f s, w_tip %.7e\n",
               w1, s1.last_sta.iterations, s1.last_sta.failed_attempts, s1.last_seconds, s1.next_increment,
               s2.last_sta.iterations, s2.last_sta.failed_attempts, s2.last_seconds, w2);
        FVT_CHECK(w1 > 0.6 * PLATE_SPAN);
        FVT_CHECK(s1.last_sta.failed_attempts >= 1 && s2.last_sta.failed_attempts == 0);
        FVT_CHECK(s2.last_sta.iterations < s1.last_sta.iterations);
        FVT_CHECK(s2.runs == 2 && s2.ccx_iterations == s1.last_sta.iterations + s2.last_sta.iterations);
        FVT_REL(w2, w1, 2e-6);
        free(dps);
        free(xyz);
        s.destroy(s.ctx);
    }
    plate_free(&p);
    return fvt_finish("test_ccx_plate");
}
