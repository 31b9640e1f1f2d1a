/* van Zyl's AR-20 rectangle (L. H. van Zyl, "Robustness of the subsonic
 * doublet lattice method", 2003, and later papers): 10 chordwise x 40
 * spanwise panels over the span, M = 0, pitch about mid-chord, reduced
 * frequency on the full chord. His quartic-kernel CL(k) (read from a plot,
 * +-0.2) against ours; CL per radian of pitch amplitude, on the wing area. */
#include "fvtest.h"
#include "wing_cases.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>

#define NK 12
static const double kc[NK] = {0, 0.5, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
static const double cl_ref[NK][2] = {{5.5, 0.0},  {4.3, 0.3},  {3.8, 1.6},  {3.4, 4.1},
                                     {3.2, 6.3},  {2.9, 8.3},  {2.6, 10.0}, {2.3, 11.4},
                                     {2.0, 12.5}, {1.7, 13.3}, {1.4, 13.8}, {1.1, 14.1}};

int main(void)
{
    const double chord = 1.0, semi = 10.0;
    fv_case c;
    wc_rect(&c, chord, semi, 0.0, 10, 40, 0.0, 2.0 * chord * semi, chord, 2.0 * semi);
    fv_mesh m;
    fv_error err = {0, ""};
    FVT_CHECK(fv_mesh_build(&c, &m, &err) == FV_OK);
    /* pitch nose-up about mid-chord: displacement z = -(x - c/2) per radian */
    fv_modes md;
    FVT_CHECK(fv_modes_alloc(&md, 1, m.n_nodes, &err) == FV_OK);
    md.omega[0] = 1.0;
    md.gen_mass[0] = 1.0;
    for (int k = 0; k < m.n_nodes; k++)
        md.shape[3 * k + 2] = -(m.xyz[3 * k] - 0.5 * chord);
    fv_dlm_options o;
    fv_dlm_options_default(&o);
    o.threads = 2;
    fv_dlm *d = NULL;
    FVT_CHECK(fv_dlm_create(&o, &d, &err) == FV_OK);
    int n = m.n_panels;
    double *w = malloc(sizeof(double) * 2 * n), *dcp = malloc(sizeof(double) * 2 * n);
    printf("k (chord)   CL ours              van Zyl (plot)\n");
    for (int l = 0; l < NK; l++) {
        /* reduced frequency on the full chord: b_ref = chord */
        int rc = fv_dlm_mode_downwash(&m, NULL, &md, kc[l], chord, w, &err);
        if (!rc)
            rc = fv_dlm_pressures(d, &m, NULL, 0.0, kc[l], chord, 1, w, dcp, &err);
        FVT_CHECK(rc == FV_OK);
        if (rc) {
            printf("error: %s\n", err.msg);
            break;
        }
        double complex L = 0.0;
        for (int p = 0; p < n; p++)
            L += (dcp[2 * p] + I * dcp[2 * p + 1]) * (chord * semi / n);
        double complex CL = L / (chord * semi);
        printf("%5.1f   %7.3f %+7.3fi     %5.1f %+5.1fi\n", kc[l], creal(CL), cimag(CL), cl_ref[l][0],
               cl_ref[l][1]);
        FVT_NEAR(creal(CL), cl_ref[l][0], 0.2);
        FVT_NEAR(cimag(CL), cl_ref[l][1], 0.2);
    }
    free(w);
    free(dcp);
    fv_dlm_destroy(d);
    fv_modes_free(&md);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return fvt_finish("dlm_vanzyl");
}
