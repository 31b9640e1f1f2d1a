/* A hump mode built on purpose: one mode (omega_n 10 rad/s, b 1 m) whose
 * aerodynamic damping turns negative only in the window 0.4167 < k < 0.5833
 * (Q = i k A (exp(-((k - 0.5)/0.1)^2) - 1/2), no aerodynamic stiffness), so
 * the damping crosses zero exactly where k = omega_n b / V meets the window
 * edges: onset at V = 10 / 0.58326 = 17.1450 m/s, offset at 10 / 0.41674 =
 * 23.9958 m/s. Both methods must report the onset as the flutter point and
 * the hump as onset + offset; the divergence of a system without
 * aerodynamic stiffness is none. */
#include "fvtest.h"

#include <math.h>
#include <string.h>

static double qi(double k) { return 0.5 * k * (exp(-((k - 0.5) / 0.1) * ((k - 0.5) / 0.1)) - 0.5); }

int main(void)
{
    fv_error err;
    fv_modes md;
    fv_gaf g;
    FVT_CHECK(fv_modes_alloc(&md, 1, 1, &err) == FV_OK);
    md.omega[0] = 10.0;
    md.gen_mass[0] = 1.0;
    md.shape[2] = 1.0;
    int nk = 301;
    FVT_CHECK(fv_gaf_alloc(&g, 1, nk, &err) == FV_OK);
    g.b_ref = 1.0;
    for (int l = 0; l < nk; l++) {
        g.k[l] = 0.005 * l;
        g.Q[2 * l] = 0.0;
        g.Q[2 * l + 1] = qi(g.k[l]);
    }
    double h = 0.1 * sqrt(log(2.0));
    double v_on = 10.0 / (0.5 + h), v_off = 10.0 / (0.5 - h);
    for (int meth = 0; meth < 2; meth++) {
        fv_flutter_options o;
        fv_flutter_options_default(&o);
        o.method = meth ? FV_FLUTTER_G : FV_FLUTTER_PK;
        o.density = 1.225;
        o.v_min = 5;
        o.v_max = 40;
        o.v_step = 1;
        fv_flutter_result r;
        FVT_CHECK(fv_flutter_solve(&md, &g, &o, &r, &err) == FV_OK);
        printf("%s: %d crossings", meth ? "g" : "p-k", r.n_crossings);
        for (int i = 0; i < r.n_crossings; i++)
            printf("  %s %.4f m/s %.4f rad/s", r.crossings[i].rising ? "onset" : "offset", r.crossings[i].speed,
                   r.crossings[i].omega);
        printf("\n");
        FVT_CHECK(r.n_crossings == 2);
        if (r.n_crossings == 2) {
            FVT_CHECK(r.crossings[0].rising && !r.crossings[1].rising);
            FVT_REL(r.crossings[0].speed, v_on, 2e-4);
            FVT_REL(r.crossings[1].speed, v_off, 2e-4);
            FVT_REL(r.crossings[0].omega, 10.0, 1e-6);
        }
        FVT_CHECK(r.has_flutter);
        FVT_REL(r.flutter_speed, v_on, 2e-4);
        FVT_CHECK(!r.has_divergence);
        FVT_CHECK(r.damping[0] < 0.0 && r.damping[r.n_speeds - 1] < 0.0);
        fv_flutter_result_free(&r);
    }
    fv_gaf_free(&g);
    fv_modes_free(&md);
    return fvt_finish("flutter_hump");
}
