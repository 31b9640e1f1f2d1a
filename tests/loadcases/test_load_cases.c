/* Load cases in the library (src/core/atmosphere.c, load_cases.c,
 * src/io/case_json_load_cases.c, load_case_json.c):
 * (1) the ISA against the ISO 2533 / ICAO table (geopotential altitude) at
 *     sea level, 5 km, the tropopause (11 km: 0.36392 kg/m^3) and 20 km in
 *     the isothermal layer, to the table's 5-6 significant digits; the
 *     range refused by key;
 * (2) the reader's refusals, each naming its key;
 * (3) the derived single case of a load case carries its flow bit for bit;
 * (4) trimmed rigid load cases nz 1, 2.5, -1 on one solver: one
 *     factorisation, each bitwise equal to a separate solver's answer, root
 *     shear and x force in wind axes = nz W / 2 (semi-wing), and the envelope names nz 2.5 for the
 *     largest and nz -1 for the smallest root bending moment;
 * (5) the envelope skips failed cases and gives ties to the first case. */
#include "fvtest.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void isa(void)
{
    static const struct {
        double h, T, p, rho, a;
    } tab[] = {
        {0.0, 288.15, 101325.0, 1.2250, 340.294},
        {5000.0, 255.65, 54019.9, 0.73612, 320.529},
        {11000.0, 216.65, 22632.06, 0.36392, 295.069},
        {20000.0, 216.65, 5474.89, 0.088035, 295.069},
    };
    for (size_t i = 0; i < sizeof tab / sizeof tab[0]; i++) {
        fv_atmosphere a;
        fv_error e;
        FVT_CHECK(fv_isa(tab[i].h, "altitude", &a, &e) == FV_OK);
        printf("ISA %6.0f m: T %.3f K  p %.2f Pa  rho %.6f kg/m^3  a %.3f m/s\n", tab[i].h, a.temperature, a.pressure,
               a.density, a.speed_of_sound);
        FVT_REL(a.temperature, tab[i].T, 1e-9);
        FVT_REL(a.pressure, tab[i].p, 5e-6);
        FVT_REL(a.density, tab[i].rho, 2e-5);
        FVT_REL(a.speed_of_sound, tab[i].a, 2e-6);
    }
    /* Continuity at the tropopause: both formulas meet. */
    fv_atmosphere lo, hi;
    fv_error e;
    FVT_CHECK(fv_isa(11000.0, "h", &lo, &e) == FV_OK && fv_isa(11000.0 + 1e-6, "h", &hi, &e) == FV_OK);
    FVT_REL(hi.pressure, lo.pressure, 1e-9);
    const double bad[] = {20000.5, -2000.5, NAN, INFINITY};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        FVT_CHECK(fv_isa(bad[i], "load_cases[3].altitude", &lo, &e) == FV_ERR_INVALID);
        FVT_CHECK(strstr(e.msg, "load_cases[3].altitude") != NULL);
    }
}

/* A 4 x 8 rectangular wing, weight 1000 N, and the load cases given. */
static char *case_text(const char *load_cases, const char *extra)
{
    static const char *fmt =
        "{\"name\": \"rect\", \"wing\": {\"regions\": [{\"root_le\": [0,0,0], \"root_te\": [1,0,0], \"tip_le\": "
        "[0,4,0], \"tip_te\": [1,4,0], \"n_span\": 8}], \"n_chord\": 4}, \"reference\": {\"area\": 8, \"chord\": 1, "
        "\"span\": 8}, \"flow\": {\"speed\": 50, \"density\": 1.225, \"cd0\": 0.01}, \"weight\": 1000%s, "
        "\"load_cases\": [%s]}";
    size_t n = strlen(fmt) + strlen(load_cases) + strlen(extra) + 1;
    char *t = malloc(n);
    snprintf(t, n, fmt, extra, load_cases);
    return t;
}

static void refused(const char *load_cases, const char *extra, const char *want)
{
    char *t = case_text(load_cases, extra);
    fv_case c;
    fv_error e;
    e.msg[0] = '\0';
    int rc = fv_case_parse_json(t, &c, &e);
    FVT_CHECK(rc != FV_OK);
    if (rc == FV_OK)
        fv_case_free(&c);
    int named = strstr(e.msg, want) != NULL;
    FVT_CHECK(named);
    printf("refused: %s\n", e.msg);
    if (!named)
        fprintf(stderr, "  expected \"%s\" in it\n", want);
    free(t);
}

static void reader_checks(void)
{
    const char *ok = "{\"name\": \"a\", \"speed\": 50, \"density\": 1.2, \"alpha_deg\": 2}";
    char lc[512];
    snprintf(lc, sizeof lc, "%s, %s, {\"name\": \"c\", \"speed\": 50, \"density\": 1.2, \"mach\": 1.2, \"alpha_deg\": 2}",
             ok, "{\"name\": \"b\", \"speed\": 50, \"density\": 1.2, \"alpha_deg\": 2}");
    refused(lc, "", "load_cases[2].mach");
    snprintf(lc, sizeof lc, "{\"name\": \"nz 2.5\", \"speed\": 50, \"density\": 1.2, \"alpha_deg\": 2}, "
                            "{\"name\": \"nz_2.5\", \"speed\": 50, \"density\": 1.2, \"alpha_deg\": 3}");
    refused(lc, "", "load_cases[1].name");
    snprintf(lc, sizeof lc, "%s, %s", ok, ok);
    refused(lc, "", "load_cases[1].name: \"a\" names the same files");
    refused("{\"name\": \"a\", \"speed\": 50, \"density\": 1.2, \"altitude\": 100, \"alpha_deg\": 2}", "",
            "load_cases[0]: give exactly one of \"density\" [kg/m^3] or \"altitude\" [m, ISA] (both given)");
    refused("{\"name\": \"a\", \"speed\": 50, \"alpha_deg\": 2}", "", "load_cases[0]: give exactly one of");
    refused("{\"name\": \"a\", \"speed\": 50, \"altitude\": 25000, \"alpha_deg\": 2}", "", "load_cases[0].altitude");
    refused("{\"name\": \"a\", \"speed\": 50, \"density\": 1.2}", "", "load_cases[0]: give \"alpha_deg\" or \"trim\"");
    refused("{\"name\": \"a\", \"speed\": -5, \"density\": 1.2, \"alpha_deg\": 2}", "", "load_cases[0].speed");
    refused("{\"name\": \"a\", \"speed\": 50, \"density\": 0, \"alpha_deg\": 2}", "", "load_cases[0].density");
    refused("{\"name\": \"a\", \"speed\": 50, \"density\": 1.2, \"alpha_deg\": 95}", "", "load_cases[0].alpha_deg");
    refused("{\"name\": \"a\", \"speed\": 50, \"density\": 1.2, \"beta_deg\": 5, \"alpha_deg\": 2}", "",
            "load_cases[0]");
    refused("{\"name\": \"\", \"speed\": 50, \"density\": 1.2, \"alpha_deg\": 2}", "", "load_cases[0].name");
    refused("{\"speed\": 50, \"density\": 1.2, \"alpha_deg\": 2}", "", "load_cases[0]");
    refused("{\"name\": \"a\", \"speed\": 50, \"density\": 1.2, \"trim\": {\"nz\": 2, \"lift\": 5}}", "",
            "load_cases[0].trim: give exactly one");
    refused("{\"name\": \"a\", \"speed\": 50, \"density\": 1.2, \"trim\": {\"nz\": 2, \"tolerance\": 0.5}}", "",
            "load_cases[0].trim.tolerance");
    /* Mach from the ISA speed of sound: 400 m/s at 11 km is M 1.36. */
    refused("{\"name\": \"a\", \"speed\": 400, \"altitude\": 11000, \"alpha_deg\": 2}", "",
            "load_cases[0].mach (speed / ISA speed of sound)");
    refused("", "", "load_cases: expected a non-empty array");
    refused(ok, ", \"trim\": {\"nz\": 1}", "trim: a case with load_cases trims per load case");
    /* nz needs the weight: the weight key given as 0. */
    char *t = case_text("{\"name\": \"a\", \"speed\": 50, \"density\": 1.2, \"trim\": {\"nz\": 2}}", "");
    char *w = strstr(t, "\"weight\": 1000");
    memcpy(w, "\"weight\":    0", 14);
    fv_case c;
    fv_error e;
    FVT_CHECK(fv_case_parse_json(t, &c, &e) != FV_OK && strstr(e.msg, "load_cases[0].trim.nz: needs") != NULL);
    printf("refused: %s\n", e.msg);
    free(t);
}

static void derived(void)
{
    char *t = case_text("{\"name\": \"cruise 1g\", \"speed\": 200, \"altitude\": 11000, \"trim\": {\"nz\": 1}}, "
                        "{\"name\": \"dive\", \"speed\": 250, \"altitude\": 5000, \"mach\": 0.7, \"alpha_deg\": 1.5}",
                        "");
    fv_case c;
    fv_error e;
    FVT_CHECK(fv_case_parse_json(t, &c, &e) == FV_OK);
    FVT_CHECK(c.n_load_cases == 2);
    fv_atmosphere a11;
    FVT_CHECK(fv_isa(11000.0, "h", &a11, &e) == FV_OK);
    FVT_CHECK(c.load_cases[0].density == a11.density);
    FVT_CHECK(c.load_cases[0].mach == 200.0 / a11.speed_of_sound);
    FVT_CHECK(c.load_cases[1].mach == 0.7);
    for (int k = 0; k < 2; k++) {
        char *d = NULL;
        fv_case ck;
        FVT_CHECK(fv_load_case_json(t, &c, k, &d, &e) == FV_OK);
        FVT_CHECK(d && fv_case_parse_json(d, &ck, &e) == FV_OK);
        if (!d)
            continue;
        const fv_load_case *lc = &c.load_cases[k];
        FVT_CHECK(ck.n_load_cases == 0);
        FVT_CHECK(!strcmp(ck.name, k ? "rect_dive" : "rect_cruise_1g"));
        FVT_CHECK(ck.flow.speed == lc->speed && ck.flow.density == lc->density && ck.flow.mach == lc->mach);
        FVT_CHECK(ck.flow.cd0 == 0.01);
        FVT_CHECK(ck.trim.kind == (k ? FV_TRIM_NONE : FV_TRIM_NZ));
        FVT_CHECK(ck.flow.alpha_deg == (k ? 1.5 : 0.0));
        FVT_CHECK(ck.weight == 1000.0);
        /* fv_load_case_case: the same case, its text the same JSON */
        fv_case cc;
        char *dt = NULL;
        FVT_CHECK(fv_load_case_case(t, &c, k, &cc, &dt, &e) == FV_OK);
        FVT_CHECK(dt && !strcmp(dt, d) && !strcmp(cc.name, ck.name));
        FVT_CHECK(cc.flow.speed == ck.flow.speed && cc.flow.density == ck.flow.density &&
                  cc.flow.mach == ck.flow.mach && cc.flow.alpha_deg == ck.flow.alpha_deg && cc.trim.kind == ck.trim.kind);
        free(dt);
        fv_case_free(&cc);
        free(d);
        fv_case_free(&ck);
    }
    fv_case copy;
    FVT_CHECK(fv_case_copy(&copy, &c, &e) == FV_OK);
    FVT_CHECK(copy.n_load_cases == 2 && copy.load_cases != c.load_cases &&
              !memcmp(copy.load_cases, c.load_cases, 2 * sizeof *c.load_cases));
    fv_case_free(&copy);
    fv_case_free(&c);
    free(t);
}

static int trim_solve(fv_solver *s, const fv_case *ck, fv_results *r, fv_error *e)
{
    double target;
    fv_trim_result tr;
    if (fv_trim_target(ck, &target, e) != FV_OK)
        return 1;
    return fv_trim_solve(&ck->trim, target, fv_aero_solver_fn, s, NULL, &ck->flow, ck->flow.alpha_deg, 0, 0, r, &tr, e);
}

static void trimmed_envelope(void)
{
    char *t = case_text("{\"name\": \"nz 1\", \"speed\": 50, \"density\": 1.225, \"trim\": {\"nz\": 1}}, "
                        "{\"name\": \"nz 2.5\", \"speed\": 50, \"density\": 1.225, \"trim\": {\"nz\": 2.5}}, "
                        "{\"name\": \"nz -1\", \"speed\": 50, \"density\": 1.225, \"trim\": {\"nz\": -1}}",
                        "");
    fv_case c, ck[3];
    fv_mesh m;
    fv_error e;
    FVT_CHECK(fv_case_parse_json(t, &c, &e) == FV_OK && fv_mesh_build(&c, &m, &e) == FV_OK);
    fv_load_case_outcome o[3];
    for (int k = 0; k < 3; k++) {
        char *d = NULL;
        FVT_CHECK(fv_load_case_json(t, &c, k, &d, &e) == FV_OK && fv_case_parse_json(d, &ck[k], &e) == FV_OK);
        free(d);
        fv_load_case_outcome_init(&o[k], &c, k, ck[k].name);
    }
    /* One solver for the three (same Mach): flow-only re-solves. */
    fv_solver *shared;
    fv_results r;
    FVT_CHECK(fv_solver_create(&ck[0], &m, &shared, &e) == FV_OK && fv_solver_results_alloc(shared, &r, &e) == FV_OK);
    for (int k = 0; k < 3; k++) {
        FVT_CHECK(trim_solve(shared, &ck[k], &r, &e) == FV_OK);
        FVT_CHECK(fv_load_case_outcome_set(&o[k], &ck[k], &m, NULL, &r, 0.0, &e) == FV_OK);
        /* A separate solver of the load case's own case: the same bits. */
        fv_solver *own;
        fv_results q;
        FVT_CHECK(fv_solver_create(&ck[k], &m, &own, &e) == FV_OK && fv_solver_results_alloc(own, &q, &e) == FV_OK);
        FVT_CHECK(trim_solve(own, &ck[k], &q, &e) == FV_OK);
        FVT_CHECK(q.alpha_deg == r.alpha_deg && q.lift == r.lift && q.CDi == r.CDi);
        FVT_CHECK(!memcmp(q.panel_force, r.panel_force, 3 * sizeof(double) * (size_t)m.n_panels));
        FVT_CHECK(!memcmp(q.gamma, r.gamma, sizeof(double) * (size_t)m.n_panels));
        fv_results_free(&q);
        fv_solver_destroy(own);
        printf("%-7s alpha %+.6f deg  lift %.6f N  root shear %.6f N  bending %.6f N m  torque %.6f N m\n", o[k].name,
               o[k].alpha_deg, o[k].lift, o[k].value[FV_ENV_ROOT_SHEAR], o[k].value[FV_ENV_ROOT_BENDING],
               o[k].value[FV_ENV_ROOT_TORQUE]);
        /* The root shear is the semi-wing's body-z force: turned into wind
         * axes with its x force it gives half the trimmed lift nz W. */
        double a = o[k].alpha_deg * 3.14159265358979323846 / 180.0;
        FVT_REL(2.0 * (o[k].value[FV_ENV_ROOT_SHEAR] * cos(a) - r.force[0] * sin(a)), c.load_cases[k].trim.nz * c.weight,
                1e-8);
        FVT_REL(o[k].lift, c.load_cases[k].trim.nz * c.weight, 1e-8);
    }
    fv_solver_stats st;
    fv_solver_get_stats(shared, &st);
    printf("shared solver: %ld factorisation(s), %ld solves for 3 trimmed load cases\n", st.n_factorise, st.n_solve);
    FVT_CHECK(st.n_factorise == 1);
    fv_envelope env;
    fv_envelope_compute(o, 3, &env);
    FVT_CHECK(env.n_ok == 3);
    FVT_CHECK(env.max_case[FV_ENV_ROOT_BENDING] == 1 && env.min_case[FV_ENV_ROOT_BENDING] == 2);
    FVT_CHECK(env.max_case[FV_ENV_ROOT_SHEAR] == 1 && env.min_case[FV_ENV_ROOT_SHEAR] == 2);
    FVT_CHECK(env.max[FV_ENV_ROOT_BENDING] > 0 && env.min[FV_ENV_ROOT_BENDING] < 0);
    FVT_CHECK(env.max[FV_ENV_ROOT_BENDING] == o[1].value[FV_ENV_ROOT_BENDING]);
    /* The bending moment grows with the load factor: 2.5 times nz 1's to
     * the lattice's small nonlinearity in alpha. */
    FVT_REL(o[1].value[FV_ENV_ROOT_BENDING] / o[0].value[FV_ENV_ROOT_BENDING], 2.5, 1e-3);
    fv_results_free(&r);
    fv_solver_destroy(shared);
    for (int k = 0; k < 3; k++)
        fv_case_free(&ck[k]);
    fv_mesh_free(&m);
    fv_case_free(&c);
    free(t);
}

static void envelope_rules(void)
{
    fv_load_case_outcome o[4];
    memset(o, 0, sizeof o);
    const double v[4][FV_ENV_N] = {{1, -2, 3, 0.1}, {5, -2, NAN, 0.3}, {99, 99, 99, 99}, {-1, 4, 3, -0.2}};
    for (int k = 0; k < 4; k++) {
        snprintf(o[k].name, sizeof o[k].name, "c%d", k);
        o[k].ok = k != 2; /* case 2 failed: its numbers must not count */
        memcpy(o[k].value, v[k], sizeof v[k]);
    }
    fv_envelope env;
    fv_envelope_compute(o, 4, &env);
    FVT_CHECK(env.n_ok == 3);
    FVT_CHECK(env.max_case[FV_ENV_ROOT_SHEAR] == 1 && env.min_case[FV_ENV_ROOT_SHEAR] == 3);
    FVT_CHECK(env.max_case[FV_ENV_ROOT_BENDING] == 3 && env.min_case[FV_ENV_ROOT_BENDING] == 0); /* tie: first */
    FVT_CHECK(env.max_case[FV_ENV_ROOT_TORQUE] == 0 && env.min_case[FV_ENV_ROOT_TORQUE] == 0);  /* NaN skipped */
    FVT_CHECK(env.max[FV_ENV_TIP_DEFLECTION] == 0.3 && env.min[FV_ENV_TIP_DEFLECTION] == -0.2);
    fv_envelope none;
    fv_envelope_compute(o + 2, 1, &none);
    FVT_CHECK(none.n_ok == 0 && none.max_case[0] == -1 && isnan(none.max[0]));
    char f[FV_LOAD_CASE_NAME_LEN];
    fv_load_case_file_name("pull-up nz=2.5/x", f);
    FVT_CHECK(!strcmp(f, "pull-up_nz_2.5_x"));
}

int main(void)
{
    isa();
    reader_checks();
    derived();
    trimmed_envelope();
    envelope_rules();
    return fvt_finish("load cases");
}
