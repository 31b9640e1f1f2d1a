/* Garner wing (Kalman, Giesing & Rodden 1970; dissertation Table 5.2):
 * CL at 2 deg (VLM4FW 0.088114) and the two published drag values, each
 * within 0.5 %: CDi/CL^2 = 0.160166 (Kalman 0.160165) and the "uncorrected"
 * 0.155375 (below the elliptic 0.159155, i.e. physically impossible).
 *
 * Which output carries which: fv_induced_drag's CDi_uncorrected (the
 * listing's CDi, computed before its corraitip step) reproduces 0.160165,
 * and its CDi with the corraitip tip correction reproduces 0.155375. So the
 * dissertation's "corrected" value is the one *before* corraitip; the test
 * pins the numbers to the fields as they are today (see the report). */
#include "fvtest.h"
#include "wing_cases.h"

#include <math.h>

int main(void)
{
    fv_case c;
    fv_results r;
    wc_garner(&c);
    FVT_CHECK(wc_solve(&c, &r) == FV_OK);
    printf("garner: CL %.6f CL_alpha %.5f CDi/CL2 %.6f uncorrected %.6f\n", r.CL, r.CL_alpha,
           r.CDi_CL2, r.CDi_uncorrected / (r.CL * r.CL));
    FVT_REL(r.CL, 0.088114, 0.005);
    FVT_REL(r.CDi_uncorrected / (r.CL * r.CL), 0.160165, 0.005);
    FVT_REL(r.CDi_CL2, 0.155375, 0.005);
    FVT_CHECK(r.CDi_uncorrected / (r.CL * r.CL) > 1.0 / (3.14159265358979 * 2.0));
    /* Without the tip correction CDi is the uncorrected value. */
    c.solver.tip_correction = 0;
    fv_results r0;
    FVT_CHECK(wc_solve(&c, &r0) == FV_OK);
    FVT_REL(r0.CDi, r.CDi_uncorrected, 1e-12);
    /* KJ loads give the same span loading, hence the same drag (planar). */
    c.solver.tip_correction = 1;
    c.solver.loads = FV_LOADS_KJ;
    fv_results rk;
    FVT_CHECK(wc_solve(&c, &rk) == FV_OK);
    printf("garner kj: CL %.6f CDi_uncorrected/CL2 %.6f\n", rk.CL, rk.CDi_uncorrected / (rk.CL * rk.CL));
    FVT_REL(rk.CL, 0.088114, 0.005);
    FVT_REL(rk.CDi_uncorrected / (rk.CL * rk.CL), 0.160165, 0.005);
    fv_results_free(&r0);
    fv_results_free(&rk);
    FVT_NEAR(r.CL_chordwise, 0.0, 1e-12);
    fv_results_free(&r);
    fv_case_free(&c);
    return fvt_finish("garner");
}
