/* flow.mach: Prandtl-Glauert (Goethert) similarity of the steady lattice.
 * (1) The mapping itself: a wing at Mach M carries the lift and induced drag
 *     [N] of the incompressible wing stretched by 1/beta in x (to round-off).
 * (2) High aspect ratio: CL_alpha(M) / CL_alpha(0) -> 1/beta (lifting-line
 *     limit), the deviation shrinking with aspect ratio as Helmbold's formula
 *     says.
 * (3) Swept wing: the DATCOM / Helmbold-Diederich lift slope
 *     CL_alpha = 2 pi A / (2 + sqrt(A^2 beta^2 (1 + tan^2 L_c2 / beta^2) + 4))
 *     (USAF DATCOM 4.1.3.2, section lift slope 2 pi), whose Mach trend follows
 *     from Goethert's rule; tolerances stated at the checks.
 * (4) M >= 1 refused naming flow.mach; a Mach change refactorises, a speed
 *     change at the same Mach does not. */
#include "fvtest.h"
#include "wing_cases.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* Constant-chord wing swept by sweep_deg (every chord line), root at y = 0. */
static void swept(fv_case *c, double chord, double b2, double sweep_deg, int npc, int nspan)
{
    wc_rect(c, chord, b2, 0.0, npc, nspan, 1.0, 2.0 * chord * b2, chord, 2.0 * b2);
    double t = tan(sweep_deg * PI / 180.0);
    c->regions[0].tip_le[0] = b2 * t;
    c->regions[0].tip_te[0] = b2 * t + chord;
}

typedef struct {
    fv_mesh m;
    fv_solver *s;
    fv_results r;
} run;

static int open_run(const fv_case *c, run *u)
{
    fv_error e = {0, ""};
    memset(u, 0, sizeof *u);
    int rc = fv_mesh_build(c, &u->m, &e);
    if (!rc)
        rc = fv_solver_create(c, &u->m, &u->s, &e);
    if (!rc)
        rc = fv_solver_results_alloc(u->s, &u->r, &e);
    if (rc)
        fprintf(stderr, "open_run: %s\n", e.msg);
    return rc;
}

static void close_run(run *u)
{
    fv_results_free(&u->r);
    fv_solver_destroy(u->s);
    fv_mesh_free(&u->m);
}

/* CL_alpha [1/rad] at Mach M (alpha 1 deg). */
static double slope(run *u, const fv_case *c, double mach)
{
    fv_flow f = c->flow;
    f.mach = mach;
    fv_error e = {0, ""};
    if (fv_solver_solve(u->s, NULL, &f, &u->r, &e)) {
        fprintf(stderr, "solve M %g: %s\n", mach, e.msg);
        return NAN;
    }
    return u->r.CL_alpha;
}

static double datcom(double A, double mach, double sweep_c2_deg)
{
    double b = sqrt(1.0 - mach * mach), t = tan(sweep_c2_deg * PI / 180.0);
    return 2.0 * PI * A / (2.0 + sqrt(A * A * b * b * (1.0 + t * t / (b * b)) + 4.0));
}

static void mapping(void)
{
    const double M = 0.6, beta = sqrt(1.0 - M * M);
    fv_case a, b;
    swept(&a, 1.0, 3.0, 30.0, 6, 16);
    a.flow.mach = M;
    swept(&b, 1.0 / beta, 3.0, 0.0, 6, 16);
    double t = tan(30.0 * PI / 180.0) / beta;
    b.regions[0].tip_le[0] = 3.0 * t;
    b.regions[0].tip_te[0] = 3.0 * t + 1.0 / beta;
    fv_results ra, rb;
    FVT_CHECK(wc_solve(&a, &ra) == FV_OK);
    FVT_CHECK(wc_solve(&b, &rb) == FV_OK);
    printf("mapping: lift %.12g N at M %.1f, stretched incompressible %.12g N; drag %.12g / %.12g N\n",
           ra.lift, M, rb.lift, ra.induced_drag, rb.induced_drag);
    FVT_REL(ra.lift, rb.lift, 1e-12);
    FVT_REL(ra.induced_drag, rb.induced_drag, 1e-10);
    FVT_REL(ra.strip_chord[3], 1.0, 1e-12); /* the real wing's chord is reported */
    FVT_NEAR(ra.mach, M, 0.0);
    fv_results_free(&ra);
    fv_results_free(&rb);
    fv_case_free(&a);
    fv_case_free(&b);
}

static void high_aspect_ratio(void)
{
    const double M = 0.6, beta = 0.8;
    double dev_prev = INFINITY;
    const double ars[3] = {10.0, 40.0, 160.0};
    for (int k = 0; k < 3; k++) {
        double A = ars[k];
        fv_case c;
        wc_rect(&c, 1.0, 0.5 * A, 0.0, 2, (int)(2 * A > 160 ? 160 : 2 * A), 1.0, A, 1.0, A);
        run u;
        FVT_CHECK(open_run(&c, &u) == FV_OK);
        double a0 = slope(&u, &c, 0.0), aM = slope(&u, &c, M);
        double ratio = aM / a0, helm = datcom(A, M, 0.0) / datcom(A, 0.0, 0.0);
        double dev = fabs(ratio * beta - 1.0);
        printf("AR %5.0f: CL_alpha %.5f (M 0) %.5f (M %.1f), ratio %.6f, 1/beta %.6f, Helmbold ratio %.6f\n", A,
               a0, aM, M, ratio, 1.0 / beta, helm);
        /* Helmbold's ratio to 0.5 %: both are lifting-surface estimates. */
        FVT_REL(ratio, helm, 5e-3);
        FVT_CHECK(dev < dev_prev);
        dev_prev = dev;
        if (A > 100)
            FVT_REL(ratio, 1.0 / beta, 6e-3); /* the 1/beta limit, 0.6 % at AR 160 */
        close_run(&u);
        fv_case_free(&c);
    }
}

static void swept_wing(void)
{
    /* AR 6, constant chord, 45 deg sweep of every line (so also of the half chord). */
    fv_case c;
    swept(&c, 1.0, 3.0, 45.0, 8, 24);
    run u;
    FVT_CHECK(open_run(&c, &u) == FV_OK);
    double a0 = slope(&u, &c, 0.0);
    const double machs[3] = {0.5, 0.7, 0.8};
    for (int k = 0; k < 3; k++) {
        double aM = slope(&u, &c, machs[k]);
        double d0 = datcom(6.0, 0.0, 45.0), dM = datcom(6.0, machs[k], 45.0);
        printf("swept 45 deg AR 6, M %.1f: CL_alpha %.5f (DATCOM %.5f, %+.2f %%), ratio to M 0 %.5f "
               "(DATCOM %.5f, %+.2f %%)\n", machs[k], aM, dM, 100.0 * (aM / dM - 1.0), aM / a0, dM / d0,
               100.0 * (aM / a0 / (dM / d0) - 1.0));
        FVT_REL(aM / a0, dM / d0, 0.02);  /* the Mach trend to 2 % */
        FVT_REL(aM, dM, 0.06);            /* the slope itself to 6 % (a semi-empirical formula) */
    }
    printf("swept 45 deg AR 6, M 0: CL_alpha %.5f (DATCOM %.5f)\n", a0, datcom(6.0, 0.0, 45.0));
    close_run(&u);
    fv_case_free(&c);
}

static void refusals_and_cache(void)
{
    fv_case c;
    wc_garner(&c);
    fv_error e = {0, ""};
    c.flow.mach = 1.0;
    FVT_CHECK(fv_case_validate(&c, &e) == FV_ERR_INVALID && strstr(e.msg, "flow.mach"));
    c.flow.mach = -0.1;
    FVT_CHECK(fv_case_validate(&c, &e) == FV_ERR_INVALID && strstr(e.msg, "flow.mach"));
    c.flow.mach = 0.0;
    run u;
    FVT_CHECK(open_run(&c, &u) == FV_OK);
    fv_flow f = c.flow;
    f.mach = 1.2;
    FVT_CHECK(fv_solver_solve(u.s, NULL, &f, &u.r, &e) == FV_ERR_INVALID && strstr(e.msg, "flow.mach"));
    fv_solver_stats st0, st1, st2;
    f.mach = 0.5;
    FVT_CHECK(fv_solver_solve(u.s, NULL, &f, &u.r, &e) == FV_OK);
    fv_solver_get_stats(u.s, &st0);
    f.speed *= 2.0;
    f.alpha_deg = 4.0;
    FVT_CHECK(fv_solver_solve(u.s, NULL, &f, &u.r, &e) == FV_OK);
    fv_solver_get_stats(u.s, &st1);
    FVT_CHECK(st1.n_factorise == st0.n_factorise && st1.n_geometry == st0.n_geometry); /* flow-only */
    f.mach = 0.3;
    FVT_CHECK(fv_solver_solve(u.s, NULL, &f, &u.r, &e) == FV_OK);
    fv_solver_get_stats(u.s, &st2);
    FVT_CHECK(st2.n_factorise == st1.n_factorise + 1 && st2.n_geometry == st1.n_geometry + 1);
    close_run(&u);
    fv_case_free(&c);
}

int main(void)
{
    mapping();
    high_aspect_ratio();
    swept_wing();
    refusals_and_cache();
    return fvt_finish("validation_compressibility");
}
