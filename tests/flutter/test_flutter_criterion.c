/* The flutter point an engineer reports: the first crossing of a stated
 * criterion, with weak humps listed apart.
 *
 * Two uncoupled modes (m = 1, b = 1 m, rho 1.225), no aerodynamic
 * stiffness, Q_jj = i k f_j(k):
 *   mode 1, 10 rad/s, f_1 = A (exp(-((k - 0.5)/0.1)^2) - 1/2): its damping
 *     is positive only while k = 10 / V lies in 0.4167 < k < 0.5833
 *     (17.1450 .. 23.9958 m/s), A sized for a peak g of about 2e-4: a weak
 *     hump;
 *   mode 2, 30 rad/s, f_2 = a (0.75 - k): damping zero exactly at k = 0.75,
 *     V = 40 m/s, rising to g ~ 0.05 at 60 m/s: the real onset.
 * Each mode is a scalar root m p^2 + beta p + K = 0, beta = -q b f(k) / V,
 * k = Im(p) b / V: the test iterates it itself (reference g(V)).
 * - damping_threshold 1e-3: the flutter point is mode 2 crossing g = 1e-3
 *   (the reference's bisection), the hump is the one weak hump with its
 *   peak (reference: fine scan), speed, frequency, onset and offset;
 * - threshold 0 (default): the flutter point is the hump's onset (g = 0 is
 *   the criterion), no weak humps;
 * - structural damping 0.002 in the equations: the hump is gone (no
 *   crossing of mode 1) and mode 2 flutters later than 40 m/s;
 * - a negative threshold is refused naming the option; the case key
 *   flutter.damping_threshold is strict (range, type) and read;
 * - the summary line of the programs says the criterion, the weak hump,
 *   and with the default criterion that the flutter onset is a faint hump. */
#include "fvtest.h"
#include "goland_case.h"

#include <flexvlm/flexvlm.h>

#include "flutter_write.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define RHO 1.225
#define A_HUMP 3.2e-4
#define A_REAL 0.08

static double f1(double k) { return A_HUMP * (exp(-((k - 0.5) / 0.1) * ((k - 0.5) / 0.1)) - 0.5); }
static double f2(double k) { return A_REAL * (0.75 - k); }

/* damping g of the scalar mode (omega_n, f) at V, structural damping gs */
static double ref_g(double wn, double (*f)(double), double V, double gs, double *omega)
{
    double q = 0.5 * RHO * V * V, w = wn;
    for (int it = 0; it < 200; it++) {
        double k = w * 1.0 / V;
        double beta = -q * 1.0 * f(k) / V + gs * wn * wn / w;
        double wn2 = sqrt(wn * wn - 0.25 * beta * beta);
        if (fabs(wn2 - w) < 1e-14 * wn) {
            w = wn2;
            break;
        }
        w = wn2;
    }
    double k = w / V, beta = -q * f(k) / V + gs * wn * wn / w;
    if (omega)
        *omega = w;
    return -beta / w;
}

static int build(fv_modes *md, fv_gaf *g, fv_error *err)
{
    int rc = fv_modes_alloc(md, 2, 1, err);
    if (rc || (rc = fv_gaf_alloc(g, 2, 401, err)))
        return rc;
    md->omega[0] = 10.0;
    md->omega[1] = 30.0;
    md->gen_mass[0] = md->gen_mass[1] = 1.0;
    g->b_ref = 1.0;
    for (int l = 0; l < g->n_k; l++) {
        double k = 0.005 * l, *Q = g->Q + 8 * (size_t)l;
        g->k[l] = k;
        memset(Q, 0, 8 * sizeof *Q);
        Q[1] = k * f1(k);       /* (0,0) imaginary */
        Q[2 * 3 + 1] = k * f2(k); /* (1,1) imaginary */
    }
    return FV_OK;
}

static void options(fv_flutter_options *o, int meth)
{
    fv_flutter_options_default(o);
    o->method = meth ? FV_FLUTTER_G : FV_FLUTTER_PK;
    o->density = RHO;
    o->v_min = 5;
    o->v_max = 60;
    o->v_step = 0.5;
}

static void summary_says(const fv_flutter_result *r, const char *want)
{
    fv_flutter_analysis f;
    memset(&f, 0, sizeof f);
    f.res = *r;
    char line[512];
    fvfl_flutter_summary(&f, line, sizeof line);
    printf("  summary: %s\n", line);
    FVT_CHECK(strstr(line, want) != NULL);
}

static void case_key(void)
{
    char path[1200];
    fv_case c;
    fv_error err;
    snprintf(path, sizeof path, "%s", "test_flutter_criterion_case.json");
    FVT_CHECK(fvt_goland_case("{\"speeds\":{\"min\":50,\"max\":250,\"step\":10},\"damping_threshold\":0.01}", NULL,
                              path) == 0);
    fv_case_init(&c);
    int rc = fv_case_load_file(path, &c, &err);
    FVT_CHECK(rc == FV_OK && c.flutter.damping_threshold == 0.01 && c.flutter.weak_hump_limit == 1e-3);
    if (rc == FV_OK)
        fv_case_free(&c);
    FVT_CHECK(fvt_goland_case("{\"speeds\":{\"min\":50,\"max\":250,\"step\":10},\"damping_threshold\":-0.01}", NULL,
                              path) == 0);
    FVT_CHECK(fv_case_load_file(path, &c, &err) == FV_ERR_INVALID && strstr(err.msg, "flutter.damping_threshold"));
    printf("negative: %s\n", err.msg);
    FVT_CHECK(fvt_goland_case("{\"speeds\":{\"min\":50,\"max\":250,\"step\":10},\"damping_threshold\":\"1e-3\"}", NULL,
                              path) == 0);
    FVT_CHECK(fv_case_load_file(path, &c, &err) == FV_ERR_INVALID && strstr(err.msg, "damping_threshold"));
    printf("string: %s\n", err.msg);
    FVT_CHECK(fvt_goland_case("{\"speeds\":{\"min\":50,\"max\":250,\"step\":10},\"damping_treshold\":0.01}", NULL,
                              path) == 0);
    FVT_CHECK(fv_case_load_file(path, &c, &err) == FV_ERR_INVALID && strstr(err.msg, "damping_treshold"));
    printf("misspelt: %s\n", err.msg);
    FVT_CHECK(fvt_goland_case("{\"speeds\":{\"min\":50,\"max\":250,\"step\":10},\"weak_hump_limit\":0.5}", NULL,
                              path) == 0);
    FVT_CHECK(fv_case_load_file(path, &c, &err) == FV_ERR_INVALID && strstr(err.msg, "flutter.weak_hump_limit"));
    printf("weak_hump_limit 0.5: %s\n", err.msg);
    remove(path);
}

int main(void)
{
    fv_error err;
    fv_modes md;
    fv_gaf g;
    FVT_CHECK(build(&md, &g, &err) == FV_OK);

    /* references: the hump's peak on a fine scan, mode 2's crossing of 1e-3 */
    double peak = -1.0, v_peak = 0.0, w_peak = 0.0;
    for (double V = 15.0; V <= 26.0; V += 1e-3) {
        double w, gv = ref_g(10.0, f1, V, 0.0, &w);
        if (gv > peak) {
            peak = gv;
            v_peak = V;
            w_peak = w;
        }
    }
    double lo = 40.0, hi = 60.0;
    for (int it = 0; it < 100; it++) {
        double mid = 0.5 * (lo + hi);
        if (ref_g(30.0, f2, mid, 0.0, NULL) > 1e-3)
            hi = mid;
        else
            lo = mid;
    }
    double v_crit = 0.5 * (lo + hi), w_crit;
    ref_g(30.0, f2, v_crit, 0.0, &w_crit);
    double h = 0.1 * sqrt(log(2.0)), v_on = 10.0 / (0.5 + h), v_off = 10.0 / (0.5 - h);
    printf("reference: hump peak g %.4e at %.3f m/s (%.4f rad/s), onset %.4f, offset %.4f; mode 2 g = 1e-3 at %.4f m/s\n",
           peak, v_peak, w_peak, v_on, v_off, v_crit);
    FVT_NEAR(peak, 2e-4, 2e-5); /* the hump the issue describes */

    for (int meth = 0; meth < 2; meth++) {
        const char *name = meth ? "g" : "p-k";
        fv_flutter_options o;
        fv_flutter_result r;
        /* criterion 1e-3 */
        options(&o, meth);
        o.damping_threshold = 1e-3;
        FVT_CHECK(fv_flutter_solve(&md, &g, &o, &r, &err) == FV_OK);
        printf("%s, threshold 1e-3: flutter %.4f m/s, %.4f rad/s, mode %d; %d weak humps", name, r.flutter_speed,
               r.flutter_omega, r.flutter_branch + 1, r.n_weak_humps);
        if (r.n_weak_humps)
            printf(" (mode %d peak %.4e at %.3f m/s, %.4f rad/s, onset %.4f offset %.4f)", r.weak_humps[0].branch + 1,
                   r.weak_humps[0].peak_damping, r.weak_humps[0].speed, r.weak_humps[0].omega, r.weak_humps[0].onset,
                   r.weak_humps[0].offset);
        printf("\n");
        FVT_CHECK(r.has_flutter && r.flutter_branch == 1);
        FVT_REL(r.flutter_speed, v_crit, 2e-4);
        FVT_REL(r.flutter_omega, w_crit, 1e-4);
        FVT_CHECK(r.criterion == 1e-3);
        FVT_CHECK(r.n_weak_humps == 1);
        if (r.n_weak_humps == 1) {
            const fv_flutter_hump *wh = &r.weak_humps[0];
            FVT_CHECK(wh->branch == 0);
            FVT_REL(wh->peak_damping, peak, 0.01);
            FVT_NEAR(wh->speed, v_peak, 0.1);
            FVT_REL(wh->omega, w_peak, 1e-4);
            FVT_REL(wh->onset, v_on, 2e-4);
            FVT_REL(wh->offset, v_off, 2e-4);
        }
        /* every zero crossing is still listed: the hump's two and mode 2's onset */
        FVT_CHECK(r.n_crossings == 3);
        summary_says(&r, "criterion g crossing 0.001; 1 weak hump below it (mode 1: peak g 0.0002 at 20.2 m/s, 1.59 Hz)");
        fv_flutter_result_free(&r);

        /* criterion 0: the hump is the flutter point */
        options(&o, meth);
        FVT_CHECK(fv_flutter_solve(&md, &g, &o, &r, &err) == FV_OK);
        printf("%s, threshold 0: flutter %.4f m/s mode %d, %d weak humps\n", name, r.flutter_speed, r.flutter_branch + 1,
               r.n_weak_humps);
        FVT_CHECK(r.has_flutter && r.flutter_branch == 0 && r.n_weak_humps == 0);
        FVT_REL(r.flutter_speed, v_on, 2e-4);
        summary_says(&r, "criterion g crossing 0 with structural damping 0; that onset is a hump of peak g 0.0002 closing "
                         "at 24.0 m/s");
        fv_flutter_result_free(&r);

        /* criterion 0 with the case's weak-hump limit 1e-3: the closing hump
         * is listed apart and the flutter point is mode 2's onset, g = 0 at
         * k = 0.75 (40 m/s); a limit below the hump's peak keeps the hump */
        options(&o, meth);
        o.weak_hump_limit = 1e-3;
        FVT_CHECK(fv_flutter_solve(&md, &g, &o, &r, &err) == FV_OK);
        printf("%s, threshold 0, weak-hump limit 1e-3: flutter %.4f m/s mode %d, %d weak humps\n", name, r.flutter_speed,
               r.flutter_branch + 1, r.n_weak_humps);
        FVT_CHECK(r.has_flutter && r.flutter_branch == 1 && r.n_weak_humps == 1 && r.criterion == 0.0);
        FVT_REL(r.flutter_speed, 40.0, 2e-4);
        FVT_REL(r.flutter_omega, 30.0, 1e-4);
        FVT_CHECK(r.weak_hump_limit == 1e-3);
        if (r.n_weak_humps == 1) {
            FVT_CHECK(r.weak_humps[0].branch == 0);
            FVT_REL(r.weak_humps[0].onset, v_on, 2e-4);
            FVT_REL(r.weak_humps[0].offset, v_off, 2e-4);
            FVT_REL(r.weak_humps[0].peak_damping, peak, 0.01);
        }
        FVT_CHECK(r.n_crossings == 3);
        summary_says(&r, "closing humps of peak g < 0.001 apart; 1 weak hump below it (mode 1: peak g "
                         "0.0002 at 20.2 m/s, 1.59 Hz)");
        fv_flutter_result_free(&r);
        options(&o, meth);
        o.weak_hump_limit = 1e-4;
        FVT_CHECK(fv_flutter_solve(&md, &g, &o, &r, &err) == FV_OK);
        FVT_CHECK(r.has_flutter && r.flutter_branch == 0 && r.n_weak_humps == 0);
        FVT_REL(r.flutter_speed, v_on, 2e-4);
        fv_flutter_result_free(&r);

        /* structural damping 0.002: hump gone, mode 2 later */
        options(&o, meth);
        o.structural_damping = 0.002;
        FVT_CHECK(fv_flutter_solve(&md, &g, &o, &r, &err) == FV_OK);
        lo = 40.0;
        hi = 60.0;
        for (int it = 0; it < 100; it++) {
            double mid = 0.5 * (lo + hi);
            if (ref_g(30.0, f2, mid, 0.002, NULL) > 0.0)
                hi = mid;
            else
                lo = mid;
        }
        printf("%s, structural damping 0.002: flutter %.4f m/s mode %d (reference %.4f), %d crossings\n", name,
               r.flutter_speed, r.flutter_branch + 1, 0.5 * (lo + hi), r.n_crossings);
        FVT_CHECK(r.has_flutter && r.flutter_branch == 1 && r.n_crossings == 1 && r.flutter_speed > 40.0);
        FVT_REL(r.flutter_speed, 0.5 * (lo + hi), 2e-4);
        fv_flutter_result_free(&r);

        options(&o, meth);
        o.damping_threshold = -1e-3;
        FVT_CHECK(fv_flutter_solve(&md, &g, &o, &r, &err) == FV_ERR_INVALID &&
                  strstr(err.msg, "flutter.damping_threshold"));
        fv_flutter_result_free(&r);
    }
    case_key();
    fv_gaf_free(&g);
    fv_modes_free(&md);
    return fvt_finish("flutter_criterion");
}
