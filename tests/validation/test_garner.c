/* Garner wing (Kalman, Giesing & Rodden 1970; dissertation Table 5.2):
 * CL at 2 deg (VLM4FW 0.088114) and CDi/CL^2 = 0.160166 (Kalman 0.160165)
 * within 0.5 %, above the elliptic 1/(pi AR) = 0.159155 as it must be for a
 * rectangular wing. The published CDi is integrated before VLM4FW's tip
 * correction (corraitip), so CDi does not depend on solver.tip_correction.
 * The table's "uncorrected" 0.155375 is Kalman's plain VLM value without the
 * transversal-flow correction, another method: our re-integration with the
 * tip-corrected angles (CDi_tip_corrected) happens to land within 0.5 % of
 * it and is pinned here as a regression value, not as a validation. */
#include "fvtest.h"
#include "wing_cases.h"

#include <math.h>

int main(void)
{
    fv_case c;
    fv_results r;
    wc_garner(&c);
    FVT_CHECK(wc_solve(&c, &r) == FV_OK);
    printf("garner: CL %.6f CL_alpha %.5f CDi/CL2 %.6f tip-corrected %.6f\n", r.CL, r.CL_alpha,
           r.CDi_CL2, r.CDi_tip_corrected / (r.CL * r.CL));
    FVT_REL(r.CL, 0.088114, 0.005);
    FVT_REL(r.CDi_CL2, 0.160165, 0.005);
    FVT_CHECK(r.CDi_CL2 > 1.0 / (3.14159265358979 * 2.0));
    FVT_REL(r.CDi_tip_corrected / (r.CL * r.CL), 0.155375, 0.005);
    /* The tip correction reshapes the strip angles only. */
    c.solver.tip_correction = 0;
    fv_results r0;
    FVT_CHECK(wc_solve(&c, &r0) == FV_OK);
    FVT_REL(r0.CDi, r.CDi, 1e-12);
    FVT_REL(r0.CDi_tip_corrected, r.CDi, 1e-12);
    /* KJ loads give the same span loading, hence the same drag (planar). */
    c.solver.tip_correction = 1;
    c.solver.loads = FV_LOADS_KJ;
    fv_results rk;
    FVT_CHECK(wc_solve(&c, &rk) == FV_OK);
    printf("garner kj: CL %.6f CDi/CL2 %.6f\n", rk.CL, rk.CDi_CL2);
    FVT_REL(rk.CL, 0.088114, 0.005);
    FVT_REL(rk.CDi_CL2, 0.160165, 0.005);
    fv_results_free(&r0);
    fv_results_free(&rk);
    FVT_NEAR(r.CL_chordwise, 0.0, 1e-12);
    fv_results_free(&r);
    fv_case_free(&c);
    return fvt_finish("garner");
}
