/* Blair's 3 x 3 case (M. Blair, "A compilation of the mathematics leading
 * to the doublet-lattice method", WL-TR-92-3028, 1992): rectangular plate,
 * chord = semi-span = 12, 3 x 3 boxes, symmetric, M = 0.5, k = 1 on the
 * semichord 6, unit plunge normalwash -i.
 *
 * Blair's numbers are those of the total kernel (steady part included)
 * with the parabolic fit along the doublet lines: our kernel in that
 * formulation must reproduce them to the printed digits (this validates
 * K1, the Laschka integrals, Mach terms and the line integrals). The
 * method proper (vortex-lattice steady part + quartic incremental kernel)
 * is compared box by box: the parabolic fit of the steady kernel is what
 * makes most of the difference at this box aspect ratio, so the method is
 * also checked against the quartic total-kernel formulation. */
#include "fvtest.h"
#include "wing_cases.h"
#include "dlm_internal.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>

static const double blair[9][2] = {
    {-0.54900, 6.2682}, {-0.59144, 5.8092}, {-0.58286, 4.5474},
    {-3.8862, 2.4495},  {-3.6405, 2.1530},  {-2.8983, 1.4663},
    {-3.8736, 1.1745},  {-3.6234, 1.0281},  {-2.8893, 0.71186}};

/* dCp of a formulation variant with our assembly (no steady D0). */
static int solve_variant(const fv_mesh *m, int variant, double complex dcp[9])
{
    fv_error err = {0, ""};
    fv_dlm_boxes bx;
    if (fv_dlm_boxes_build(&bx, m, m->xyz, 1, 0.0, &err))
        return 1;
    double complex D[81];
    lapack_int ipiv[9];
    fv_dlm_assemble(&bx, NULL, 1.0 / 6.0, 0.5, 1, variant, D);
    for (int p = 0; p < 9; p++)
        dcp[p] = -I;
    lapack_int info = LAPACKE_zgesv(LAPACK_COL_MAJOR, 9, 1, D, 9, ipiv, dcp, 9);
    fv_dlm_boxes_free(&bx);
    return info != 0;
}

int main(void)
{
    fv_case c;
    wc_rect(&c, 12.0, 12.0, 0.0, 3, 3, 0.0, 288.0, 12.0, 24.0);
    fv_mesh m;
    fv_error err = {0, ""};
    FVT_CHECK(fv_mesh_build(&c, &m, &err) == FV_OK);

    double complex bl[9], q4[9];
    FVT_CHECK(solve_variant(&m, FV_DLM_TOTAL_KERNEL | FV_DLM_PARABOLIC, bl) == 0);
    FVT_CHECK(solve_variant(&m, FV_DLM_TOTAL_KERNEL, q4) == 0);

    fv_dlm_options o;
    fv_dlm_options_default(&o);
    fv_dlm *d = NULL;
    FVT_CHECK(fv_dlm_create(&o, &d, &err) == FV_OK);
    double w[18], dcp[18];
    for (int p = 0; p < 9; p++) {
        w[2 * p] = 0.0;
        w[2 * p + 1] = -1.0;
    }
    int rc = fv_dlm_pressures(d, &m, NULL, 0.5, 1.0, 6.0, 1, w, dcp, &err);
    FVT_CHECK(rc == FV_OK);
    double worst_f = 0.0, worst_m = 0.0, worst_q = 0.0;
    printf("box   Blair published       Blair's formulation (ours)  method (VLM D0 + quartic)   vs Blair  vs quartic total\n");
    for (int p = 0; p < 9 && !rc; p++) {
        double complex want = blair[p][0] + I * blair[p][1];
        double complex got = dcp[2 * p] + I * dcp[2 * p + 1];
        double ef = cabs(bl[p] - want) / cabs(want);
        double em = cabs(got - want) / cabs(want);
        double eq = cabs(got - q4[p]) / cabs(q4[p]);
        worst_f = fmax(worst_f, ef);
        worst_m = fmax(worst_m, em);
        worst_q = fmax(worst_q, eq);
        printf("(%d,%d) %8.5f %+8.5fi  %8.5f %+8.5fi (%.4f%%)  %8.5f %+8.5fi  %5.2f %%   %5.2f %%\n",
               p / 3 + 1, p % 3 + 1, creal(want), cimag(want), creal(bl[p]), cimag(bl[p]), 100.0 * ef,
               creal(got), cimag(got), 100.0 * em, 100.0 * eq);
        /* published to 5 significant digits */
        FVT_CHECK(ef < 2e-4);
        FVT_CHECK(em < 0.10);
        FVT_CHECK(eq < 0.01);
    }
    printf("worst |diff|/|dCp|: Blair's formulation %.4f %%, method vs Blair %.2f %%, method vs quartic total kernel %.2f %%\n",
           100.0 * worst_f, 100.0 * worst_m, 100.0 * worst_q);
    fv_dlm_destroy(d);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return fvt_finish("dlm_blair");
}
