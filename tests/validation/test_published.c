/* Saunders lift slopes (Kalman, Giesing & Rodden 1971, dissertation Table
 * 5.4) for both load methods, and the AE-249/B 1 g trim CL (Table 5.7).
 *
 * Saunders tolerance, 2.5 % at every dihedral: the reference slopes are
 * given to two significant figures (2.1 +- 0.05 is +-2.4 %), and on the
 * planar wing, where no dihedral formulation is involved, a 10 x 20 vortex
 * lattice gives 3.6747 (VLM4FW's own value, reproduced here to 1e-4), 2.0 %
 * under Kalman's 3.75. The dissertation's code was 37 % off at 45 deg. */
#include "fvtest.h"
#include "wing_cases.h"

#include <math.h>

static double solve_cla(fv_case *c, fv_loads_method method, double *cl)
{
    fv_results r;
    c->solver.loads = method;
    double out = NAN;
    if (wc_solve(c, &r) == FV_OK) {
        out = r.CL_alpha;
        if (cl)
            *cl = r.CL;
        fv_results_free(&r);
    }
    return out;
}

int main(void)
{
    const double dih[4] = {0.0, 15.0, 30.0, 45.0};
    const double kalman[4] = {3.75, 3.5, 2.9, 2.1};
    for (int k = 0; k < 4; k++) {
        fv_case c;
        wc_saunders(&c, dih[k]);
        double t = solve_cla(&c, FV_LOADS_TND6142, NULL);
        double j = solve_cla(&c, FV_LOADS_KJ, NULL);
        FVT_REL(t, kalman[k], 0.025);
        FVT_REL(j, kalman[k], 0.025);
        if (k == 0)
            FVT_REL(t, 3.6747, 1e-4);
        printf("saunders %2.0f deg: CL_alpha tnd6142 %.4f (%+.2f %%) kj %.4f (%+.2f %%) kalman %.2f\n",
               dih[k], t, 100 * (t / kalman[k] - 1), j, 100 * (j / kalman[k] - 1), kalman[k]);
        fv_case_free(&c);
    }
    fv_case c;
    wc_ae249(&c, 4, 10);
    double cl_t = 0, cl_j = 0;
    fv_results r;
    c.solver.loads = FV_LOADS_TND6142;
    FVT_CHECK(wc_solve(&c, &r) == FV_OK);
    /* Table 5.7, VLM4FW rigid: CDi 0.01173 and nz 0.98888 (weight 1.3036 N).
     * The published CDi is integrated before corraitip (results CDi). */
    printf("ae249 4x10: CDi %.6f, re-integrated after corraitip %.6f (published 0.01173)\n",
           r.CDi, r.CDi_tip_corrected);
    FVT_REL(r.CDi, 0.01173, 0.005);
    FVT_REL(r.lift / 1.3036, 0.98888, 0.005);
    fv_results_free(&r);
    solve_cla(&c, FV_LOADS_TND6142, &cl_t);
    solve_cla(&c, FV_LOADS_KJ, &cl_j);
    printf("ae249 4x10: CL tnd6142 %.5f kj %.5f (published 0.75167)\n", cl_t, cl_j);
    FVT_REL(cl_t, 0.75167, 0.005);
    /* KJ keeps the second-order term w sin(alpha) that TN D-6142 drops:
     * at 7.9 deg it lowers CL by about 0.2 %. */
    FVT_REL(cl_j, 0.75167, 0.005);
    fv_case_free(&c);
    return fvt_finish("published");
}
