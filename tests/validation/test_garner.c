/* Garner wing (Kalman, Giesing & Rodden 1970; dissertation Table 5.2):
 * CL at 2 deg (VLM4FW 0.088114), CDi/CL^2 = 0.16017 (Kalman 0.160165) with
 * the tip correction, 0.155375 without, both within 0.5 %. */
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
    FVT_REL(r.CDi_CL2, 0.160165, 0.005);
    FVT_REL(r.CDi_uncorrected / (r.CL * r.CL), 0.155375, 0.005);
    FVT_NEAR(r.CL_chordwise, 0.0, 1e-12);
    fv_results_free(&r);
    fv_case_free(&c);
    return fvt_finish("garner");
}
