/* Mesh convergence of the AE-249/B lift slope (dissertation Fig. 5.18 and
 * Table 5.6): 2..16 chordwise x 4..256 spanwise panels. For every chordwise
 * count the slope must fall monotonically with spanwise refinement and the
 * steps must shrink (settle), ending below 0.5 %; at the finest spanwise
 * mesh the chordwise counts must agree within 1 %. The dissertation's
 * 4-chordwise column (5.4233 at 16, 5.3827 at 32 spanwise) is matched to
 * 0.02 %. About 5 s optimised; labelled slow for the sanitizer build. */
#include "fvtest.h"
#include "wing_cases.h"

#include <math.h>

int main(void)
{
    const int nc[4] = {2, 4, 8, 16}, ns[7] = {4, 8, 16, 32, 64, 128, 256};
    double cla[4][7];
    for (int a = 0; a < 4; a++) {
        printf("%2d chordwise:", nc[a]);
        for (int b = 0; b < 7; b++) {
            fv_case c;
            fv_results r;
            wc_ae249(&c, nc[a], ns[b]);
            c.flow.alpha_deg = 2.0;
            c.solver.tip_correction = 0; /* needs >= 6 strips; CL does not use it */
            cla[a][b] = NAN;
            if (wc_solve(&c, &r) == FV_OK) {
                cla[a][b] = r.CL_alpha;
                fv_results_free(&r);
            }
            fv_case_free(&c);
            printf(" %.4f", cla[a][b]);
            fflush(stdout);
        }
        printf("\n");
        int mono = 1, settle = 1;
        for (int b = 1; b < 7; b++) {
            mono &= cla[a][b] < cla[a][b - 1];
            if (b >= 2)
                settle &= fabs(cla[a][b] - cla[a][b - 1]) < fabs(cla[a][b - 1] - cla[a][b - 2]);
        }
        FVT_CHECK(mono);
        FVT_CHECK(settle);
        FVT_CHECK(fabs(cla[a][6] / cla[a][5] - 1) < 0.005);
    }
    FVT_REL(cla[1][2], 5.4233, 2e-4);
    FVT_REL(cla[1][3], 5.3827, 2e-4);
    for (int a = 1; a < 4; a++)
        FVT_REL(cla[a][6], cla[3][6], 0.01);
    return fvt_finish("convergence");
}
