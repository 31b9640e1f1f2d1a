/* The accelerated matched-point sweep (clients/flutter/flutter_analysis.c:
 * Q(k) on a subset of the k list at every other sweep speed, the rest
 * splined in k from a reference table and interpolated in speed between
 * those anchors; equilibrium and modes exact at every speed) against the
 * straightforward one (equilibrium, modes and the whole Q(k) table at every
 * speed asked, refinement included) on a small Goland wing with the
 * doublet lattice: same flutter speed and frequency to 1e-4, same
 * divergence, the same V-g curves to 1e-4 in g, for a fraction of the
 * reduced frequencies evaluated. And on AE-249/B, whose modes change within
 * a few m/s as the wing curls (interpolation in speed refused there by the
 * anchors' extrapolation check): the same flutter speed to 1e-4. */
#include "fvtest.h"
#include "flexvlm/flutter_analysis.h"
#include "flexvlm/flexvlm.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* examples/goland.json on a 12 x 4 lattice, 16 beam elements, sea level */
static const char goland_text[] =
    "{\"name\": \"goland_matched\","
    " \"wing\": {\"regions\": [{\"root_le\": [0, 0, 0], \"root_te\": [1.8288, 0, 0],"
    " \"tip_le\": [0, 6.096, 0], \"tip_te\": [1.8288, 6.096, 0], \"n_span\": 12,"
    " \"elastic_axis\": {\"root\": [0.603504, 0, 0], \"tip\": [0.603504, 6.096, 0]}}], \"n_chord\": 4},"
    " \"reference\": {\"area\": 22.2967296, \"chord\": 1.8288, \"span\": 12.192},"
    " \"flow\": {\"speed\": 100.0, \"density\": 1.22557, \"alpha_deg\": 2.0},"
    " \"structure\": {\"model\": \"beam\", \"elements\": 16, \"EA\": 1e10, \"GJ\": 0.98768e6,"
    " \"EI_flap\": 9.7734e6, \"EI_chord\": 9.7734e9, \"mass_per_length\": 35.7187,"
    " \"mass_offset\": 0.18288, \"torsional_inertia\": 8.6429},"
    " \"coupling\": {\"increments\": 2, \"max_iterations\": 60, \"tolerance\": 1e-8, \"acceleration\": \"iqn-ils\"},"
    " \"flutter\": {\"aero\": \"dlm\", \"modes\": 6, \"speeds\": {\"min\": 140, \"max\": 190, \"step\": 5},"
    " \"matched\": true}}";

/* examples/ae249_flutter_beam.json (6 x 20, beam, ballast, gravity) with a
 * matched DLM sweep around its flutter point */
static const char ae249_text[] =
    "{\"name\": \"ae249_matched\", \"wing\": {\"regions\": [{\"root_le\": [0, 0, 0], \"root_te\": [0.04, 0, 0],"
    " \"tip_le\": [0, 0.35, 0], \"tip_te\": [0.04, 0.35, 0], \"n_span\": 20,"
    " \"elastic_axis\": {\"root\": [0.02, 0, 0], \"tip\": [0.02, 0.35, 0]}}], \"n_chord\": 6},"
    " \"reference\": {\"area\": 0.028, \"chord\": 0.04, \"span\": 0.7},"
    " \"flow\": {\"speed\": 45.0, \"density\": 1.225, \"alpha_deg\": 5.0},"
    " \"structure\": {\"model\": \"beam\", \"EA\": 2242224.0, \"GJ\": 0.1831364, \"EI_flap\": 0.123321154,"
    " \"EI_chord\": 298.9632, \"mass_per_length\": 0.0909888, \"torsional_inertia\": 1.21318e-05,"
    " \"point_masses\": [{\"position\": [0.025, 0.35, 0.0], \"mass\": 0.03458,"
    " \"inertia\": [2.8e-07, 1.858e-05, 1.858e-05]}], \"gravity\": 9.81},"
    " \"coupling\": {\"increments\": 4, \"max_iterations\": 60, \"tolerance\": 1e-06, \"abs_tolerance\": 1e-10,"
    " \"acceleration\": \"iqn-ils\", \"relaxation\": 0.5, \"iqn_reuse\": 1, \"divergence_factor\": 100},"
    " \"flutter\": {\"aero\": \"dlm\", \"modes\": 6, \"speeds\": {\"min\": 26, \"max\": 42, \"step\": 2},"
    " \"matched\": true}}";

static int run(const fv_case *c, const fv_mesh *m, int exact, int nastran, fv_flutter_analysis *out)
{
    fv_flutter_analysis_opts o = {.quiet = 1, .matched_exact = exact, .nastran = nastran};
    fv_error err;
    fv_error_clear(&err);
    int rc = fv_flutter_analysis_run(c, m, 0, 1, &o, out, &err);
    if (rc)
        fprintf(stderr, "matched (%s): %s\n", exact ? "exact" : "accelerated", err.msg);
    return rc;
}

/* Both sweeps of the case text; the checks common to both cases, the
 * largest differences over the sweep in *dg (damping) and *dw (relative
 * frequency). */
static int compare(const char *text, fv_flutter_analysis *ex, fv_flutter_analysis *acc, double *dg, double *dw)
{
    fv_case c;
    fv_mesh m;
    fv_error err;
    char name[128];
    fv_error_clear(&err);
    memset(&m, 0, sizeof m);
    memset(ex, 0, sizeof *ex);
    memset(acc, 0, sizeof *acc);
    *dg = 0.0;
    int rc = fv_case_parse_json(text, &c, &err);
    if (!rc)
        rc = fv_mesh_build(&c, &m, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc) {
        fprintf(stderr, "%s\n", err.msg);
        return 0;
    }
    int rc_ex = run(&c, &m, 1, 0, ex), rc_acc = run(&c, &m, 0, 0, acc);
    snprintf(name, sizeof name, "%s", c.name);
    fv_mesh_free(&m);
    fv_case_free(&c);
    FVT_CHECK(rc_ex == FV_OK && rc_acc == FV_OK);
    if (rc_ex || rc_acc)
        return 0;
    const fv_flutter_result *a = &acc->res, *e = &ex->res;
    const fv_flutter_matched_stats *sa = &acc->matched_stats, *se = &ex->matched_stats;
    printf("%s straightforward: flutter %.9f m/s %.9f rad/s, divergence %.6f m/s; %d speeds, %ld k evaluated\n",
           name, e->flutter_speed, e->flutter_omega, e->divergence_speed, se->speeds, se->k_evaluated);
    printf("%s accelerated:     flutter %.9f m/s %.9f rad/s, divergence %.6f m/s; %d speeds (%d whole tables,"
           " %d subset, %d interpolated), %ld k evaluated (%d added by refinement), estimated Q error %.2e,"
           " largest miss of an anchor extrapolated %.2e\n",
           name, a->flutter_speed, a->flutter_omega, a->divergence_speed, sa->speeds, sa->full_tables,
           sa->subset_tables, sa->interpolated, sa->k_evaluated, sa->refined, sa->max_err_est, sa->max_v_miss);
    FVT_CHECK(e->has_flutter && a->has_flutter);
    FVT_CHECK(a->flutter_branch == e->flutter_branch);
    FVT_REL(a->flutter_speed, e->flutter_speed, 1e-4);
    FVT_REL(a->flutter_omega, e->flutter_omega, 1e-4);
    /* divergence comes from the first speed's system: the whole table in both */
    FVT_CHECK(a->has_divergence == e->has_divergence);
    FVT_REL(a->divergence_speed, e->divergence_speed, 1e-12);
    FVT_CHECK(a->n_speeds == e->n_speeds && a->n_modes == e->n_modes);
    *dw = 0.0;
    for (int q = 0; a->n_speeds == e->n_speeds && q < a->n_speeds * a->n_modes; q++) {
        *dg = fmax(*dg, fabs(a->damping[q] - e->damping[q]));
        *dw = fmax(*dw, fabs(a->omega[q] / e->omega[q] - 1.0));
    }
    printf("%s largest difference over the sweep: damping %.2e, frequency %.2e (relative)\n", name, *dg, *dw);
    /* the same static state reported at the flutter point (the tip goes
     * as V^2: twice the speed's relative difference, and round-off) */
    double dv = fabs(a->flutter_speed / e->flutter_speed - 1.0);
    FVT_NEAR(acc->tip[2], ex->tip[2], (1e-6 + 3.0 * dv) * fabs(ex->tip[2]));
    FVT_CHECK(sa->full_tables == 1 && sa->k_evaluated < se->k_evaluated);
    FVT_CHECK(sa->speeds >= se->speeds);
    FVT_CHECK(se->full_tables == se->speeds && se->subset_tables == 0 && se->interpolated == 0);
    return 1;
}

int main(void)
{
    fv_flutter_analysis ex, acc;
    double dg, dw;
    if (compare(goland_text, &ex, &acc, &dg, &dw)) {
        const fv_flutter_matched_stats *sa = &acc.matched_stats, *se = &ex.matched_stats;
        FVT_CHECK(dg <= 1e-4 && dw <= 1e-5);
        /* what made it cheaper: one whole table, the anchors' subsets, the rest interpolated */
        FVT_CHECK(sa->subset_tables >= 5 && sa->interpolated >= 5);
        FVT_CHECK(4 * sa->k_evaluated < se->k_evaluated);
    }
    fv_flutter_analysis_free(&ex);
    fv_flutter_analysis_free(&acc);
    /* AE-249/B: the modes change too fast for interpolation in speed; the
     * largest branch differences are where modes veer (1.6e-4 in g) */
    if (compare(ae249_text, &ex, &acc, &dg, &dw)) {
        FVT_CHECK(dg <= 1e-3 && dw <= 1e-3);
        FVT_CHECK(acc.matched_stats.max_v_miss > 1e-2);
    }
    fv_flutter_analysis_free(&ex);
    fv_flutter_analysis_free(&acc);

    /* with the Nastran deck the structure is re-solved at the flutter point
     * for it (the last speed solved was another): same sweep, same bits */
    fv_case c;
    fv_mesh m;
    fv_error err;
    memset(&m, 0, sizeof m);
    int rc = fv_case_parse_json(goland_text, &c, &err);
    if (!rc)
        rc = fv_mesh_build(&c, &m, &err);
    FVT_CHECK(rc == FV_OK);
    fv_flutter_analysis nas;
    memset(&nas, 0, sizeof nas);
    memset(&acc, 0, sizeof acc);
    if (rc == FV_OK) {
        FVT_CHECK(run(&c, &m, 0, 0, &acc) == FV_OK && run(&c, &m, 0, 1, &nas) == FV_OK);
        FVT_CHECK(nas.res.flutter_speed == acc.res.flutter_speed && nas.tip[2] == acc.tip[2]);
        FVT_CHECK(nas.nastran && strstr(nas.nastran, "SOL 145") != NULL);
        fv_mesh_free(&m);
        fv_case_free(&c);
    }
    fv_flutter_analysis_free(&nas);
    fv_flutter_analysis_free(&acc);
    return fvt_finish("test_matched_sweep");
}
