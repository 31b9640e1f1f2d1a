/* Saunders lift slopes (Kalman, Giesing & Rodden 1971, dissertation Table
 * 5.4) for both load methods, and the AE-249/B 1 g trim CL (Table 5.7). */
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
        printf("saunders %2.0f deg: CL_alpha tnd6142 %.4f (%+.2f %%) kj %.4f (%+.2f %%) kalman %.2f\n",
               dih[k], t, 100 * (t / kalman[k] - 1), j, 100 * (j / kalman[k] - 1), kalman[k]);
        fv_case_free(&c);
    }
    fv_case c;
    wc_ae249(&c, 4, 10);
    double cl_t = 0, cl_j = 0;
    solve_cla(&c, FV_LOADS_TND6142, &cl_t);
    solve_cla(&c, FV_LOADS_KJ, &cl_j);
    printf("ae249 4x10: CL tnd6142 %.5f kj %.5f (published 0.75167)\n", cl_t, cl_j);
    FVT_REL(cl_t, 0.75167, 0.005);
    fv_case_free(&c);
    return fvt_finish("published");
}
