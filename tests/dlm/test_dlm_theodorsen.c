/* A high-aspect-ratio rectangular wing in plunge: the lift of its mid-span
 * section approaches Theodorsen's 2-D result
 *   cl = -2 pi i k C(k) h/b + pi k^2 h/b   (h up, e^{i omega t}, k on b)
 * as the aspect ratio grows (the 3-D relief falls like 1/AR). fv_theodorsen
 * is the strip-theory helper's C(k). */
#include "fvtest.h"
#include "wing_cases.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>

static double complex section_cl(double semi, int npc, int nspan, double k, double *err2d)
{
    const double chord = 1.0, b = 0.5;
    fv_case c;
    wc_rect(&c, chord, semi, 0.0, npc, nspan, 0.0, 2.0 * semi * chord, chord, 2.0 * semi);
    fv_mesh m;
    fv_error err = {0, ""};
    FVT_CHECK(fv_mesh_build(&c, &m, &err) == FV_OK);
    fv_modes md;
    FVT_CHECK(fv_modes_alloc(&md, 1, m.n_nodes, &err) == FV_OK);
    md.omega[0] = md.gen_mass[0] = 1.0;
    for (int q = 0; q < m.n_nodes; q++)
        md.shape[3 * q + 2] = b; /* h / b = 1 */
    fv_dlm_options o;
    fv_dlm_options_default(&o);
    o.threads = 2;
    fv_dlm *d = NULL;
    FVT_CHECK(fv_dlm_create(&o, &d, &err) == FV_OK);
    double *w = malloc(sizeof(double) * 2 * m.n_panels), *cp = malloc(sizeof(double) * 2 * m.n_panels);
    int rc = fv_dlm_mode_downwash(&m, NULL, &md, k, b, w, &err);
    if (!rc)
        rc = fv_dlm_pressures(d, &m, NULL, 0.0, k, b, 1, w, cp, &err);
    FVT_CHECK(rc == FV_OK);
    double complex cl = 0.0;
    for (int j = 0; j < npc && !rc; j++) {
        int p = 0 + j * nspan; /* root strip = mid-span of the wing */
        cl += (cp[2 * p] + I * cp[2 * p + 1]) / npc;
    }
    double cr, ci;
    fv_theodorsen(k, &cr, &ci);
    double complex C = cr + I * ci;
    double complex ref = -2.0 * 3.14159265358979323846 * I * k * C + 3.14159265358979323846 * k * k;
    *err2d = cabs(cl - ref) / cabs(ref);
    printf("AR %4.0f (%d x %d)  k %.2f  cl %8.4f %+8.4fi  Theodorsen %8.4f %+8.4fi  |diff| %.2f %%\n",
           2.0 * semi, npc, nspan, k, creal(cl), cimag(cl), creal(ref), cimag(ref), 100.0 * *err2d);
    free(w);
    free(cp);
    fv_dlm_destroy(d);
    fv_modes_free(&md);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return cl;
}

int main(void)
{
    /* low k: the 3-D relief dominates and halves from AR 20 to AR 40 */
    double e20, e40, e16;
    section_cl(10.0, 8, 20, 0.1, &e20);
    section_cl(20.0, 8, 40, 0.1, &e40);
    FVT_CHECK(e40 < 0.6 * e20);
    FVT_CHECK(e40 < 0.015);
    /* higher k: the wake's 3-D effect fades; within the discretisation
     * error of 16 chordwise boxes */
    const double ks[] = {0.5, 1.0};
    for (int q = 0; q < 2; q++) {
        section_cl(20.0, 16, 40, ks[q], &e16);
        FVT_CHECK(e16 < 0.015);
    }
    return fvt_finish("dlm_theodorsen");
}
