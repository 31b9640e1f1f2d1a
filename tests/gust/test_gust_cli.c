/* `flexvlm gust` end to end on the Goland wing (examples/gust_goland.json):
 * the files and the --json keys of the interface, U_ds scaled by
 * (H / 107)^(1/6), negative gusts the mirror of positive ones, the envelope
 * = 1 g + the largest increment, linearity in U_ds, A-bar independent of
 * U_sigma and the design value 1 g +- U_sigma A-bar, the deformed and
 * undeformed analyses of compare, and bad gust objects refused by key. */
#include "fvtest.h"
#include "../cli/clirun.h"
#include "gust_example.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static char exe[1024];
static const char *const Q[4] = {"root_shear", "root_bending", "root_torque", "tip_deflection"};

static const cJSON *get(const cJSON *o, const char *k) { return cJSON_GetObjectItemCaseSensitive(o, k); }
static double num(const cJSON *o, const char *a, const char *b, const char *c)
{
    const cJSON *v = get(o, a);
    if (b)
        v = get(v, b);
    if (c)
        v = get(v, c);
    return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

/* The example with its gust object replaced by gust (JSON text) into path. */
static int make_case(const char *gust, const char *path)
{
    cJSON *c = gust_example_read();
    if (!c)
        return -1;
    if (gust)
        cJSON_ReplaceItemInObject(c, "gust", cJSON_Parse(gust));
    else
        cJSON_DeleteItemFromObject(c, "gust");
    return gust_example_write(c, path);
}

static cJSON *run_json(const char *gust, const char *tag, const char *extra)
{
    char casep[1200], jp[1300], args[4000];
    snprintf(casep, sizeof casep, "%s/%s.json", clirun_dir(), tag);
    snprintf(jp, sizeof jp, "%s/%s_result.json", clirun_dir(), tag);
    if (make_case(gust, casep))
        return NULL;
    snprintf(args, sizeof args, "gust '%s' --json '%s' --quiet %s", casep, jp, extra ? extra : "");
    clirun_result r = clirun(exe, args);
    FVT_CHECK(r.rc == 0);
    if (r.rc)
        printf("stderr: %s\n", r.err);
    clirun_free(&r);
    return fvt_load_json(jp);
}

static const char *STRIP = "{\"aero\":\"strip\",\"modes\":6,\"deformed\":true,\"discrete\":{\"U_ref\":17.07,"
                           "\"F_g\":0.8},\"continuous\":{\"U_sigma\":21.94}}";

static void test_keys_and_relations(void)
{
    cJSON *j = run_json(STRIP, "strip", NULL);
    FVT_CHECK(j != NULL);
    if (!j)
        return;
    const cJSON *d = get(j, "discrete");
    FVT_CHECK(cJSON_GetArraySize(d) == 20);
    double stat[4], incmax[4], incmin[4];
    for (int q = 0; q < 4; q++) {
        stat[q] = num(j, "static", Q[q], NULL);
        incmax[q] = -INFINITY;
        incmin[q] = INFINITY;
        FVT_CHECK(isfinite(stat[q]));
    }
    for (int i = 0; i < cJSON_GetArraySize(d); i++) {
        const cJSON *e = cJSON_GetArrayItem(d, i);
        double H = num(e, "H", NULL, NULL), U = num(e, "U_ds", NULL, NULL), s = num(e, "sign", NULL, NULL);
        FVT_REL(U, 17.07 * 0.8 * pow(H / 107.0, 1.0 / 6.0), 1e-12);
        FVT_CHECK(s == (i % 2 ? -1.0 : 1.0));
        FVT_CHECK(H >= 9.0 - 1e-9 && H <= 107.0 + 1e-9);
        const cJSON *prev = i % 2 ? cJSON_GetArrayItem(d, i - 1) : NULL;
        for (int q = 0; q < 4; q++) {
            double mx = num(e, "incremental", Q[q], "max"), mn = num(e, "incremental", Q[q], "min");
            FVT_CHECK(mx >= mn);
            if (prev) {
                FVT_NEAR(mx, -num(prev, "incremental", Q[q], "min"), 1e-12 * fabs(mx) + 1e-300);
            }
            incmax[q] = fmax(incmax[q], mx);
            incmin[q] = fmin(incmin[q], mn);
        }
    }
    for (int q = 0; q < 4; q++) {
        FVT_REL(num(j, "envelope", Q[q], "max"), stat[q] + incmax[q], 1e-12);
        FVT_REL(num(j, "envelope", Q[q], "min"), stat[q] + incmin[q], 1e-12);
        FVT_CHECK(isfinite(num(j, "envelope", Q[q], "H_max")) && isfinite(num(j, "envelope", Q[q], "H_min")));
        double A = num(j, "continuous", "A_bar", Q[q]), N0 = num(j, "continuous", "N0", Q[q]);
        FVT_CHECK(A > 0.0 && N0 > 0.0);
        FVT_REL(num(get(j, "continuous"), "design", Q[q], "max"), stat[q] + 21.94 * A, 1e-12);
        FVT_REL(num(get(j, "continuous"), "design", Q[q], "min"), stat[q] - 21.94 * A, 1e-12);
    }
    /* a positive gust lifts the wing: root shear and bending increments up */
    FVT_CHECK(incmax[0] > 0.0 && incmax[1] > 0.0 && incmax[3] > 0.0);
    /* twice the gust: twice the increments; A-bar does not see U_sigma, the design value does */
    cJSON *j2 = run_json("{\"aero\":\"strip\",\"modes\":6,\"deformed\":true,\"discrete\":{\"U_ds\":27.312},"
                         "\"continuous\":{\"U_sigma\":43.88}}",
                         "strip2", NULL);
    FVT_CHECK(j2 != NULL);
    if (j2) {
        const cJSON *d2 = get(j2, "discrete");
        for (int i = 0; i < cJSON_GetArraySize(d2) && i < cJSON_GetArraySize(d); i++)
            for (int q = 0; q < 4; q++)
                FVT_REL(num(cJSON_GetArrayItem(d2, i), "incremental", Q[q], "max"),
                        2.0 * num(cJSON_GetArrayItem(d, i), "incremental", Q[q], "max"), 1e-9);
        for (int q = 0; q < 4; q++) {
            double A = num(j, "continuous", "A_bar", Q[q]);
            FVT_REL(num(j2, "continuous", "A_bar", Q[q]), A, 1e-12);
            FVT_REL(num(get(j2, "continuous"), "design", Q[q], "max"), num(j2, "static", Q[q], NULL) + 43.88 * A,
                    1e-12);
        }
    }
    cJSON_Delete(j2);
    /* the automatic grid is converged: twice its highest frequency and half its step change little */
    char g3[600];
    snprintf(g3, sizeof g3,
             "{\"aero\":\"strip\",\"modes\":6,\"deformed\":true,\"discrete\":{\"U_ref\":17.07,\"F_g\":0.8},"
             "\"continuous\":{\"U_sigma\":21.94},\"frequency_max\":%.17g,\"frequency_step\":%.17g}",
             2.0 * num(j, "grid", "f_max_hz", NULL), 0.5 * num(j, "grid", "df_hz", NULL));
    cJSON *j3 = run_json(g3, "strip3", NULL);
    FVT_CHECK(j3 != NULL);
    if (j3) {
        printf("grid: f_max %.4g -> %.4g Hz, df %.4g -> %.4g Hz:", num(j, "grid", "f_max_hz", NULL),
               num(j3, "grid", "f_max_hz", NULL), num(j, "grid", "df_hz", NULL), num(j3, "grid", "df_hz", NULL));
        for (int q = 0; q < 4; q++) {
            double a = num(j, "envelope", Q[q], "max"), b = num(j3, "envelope", Q[q], "max");
            double A = num(j, "continuous", "A_bar", Q[q]), B = num(j3, "continuous", "A_bar", Q[q]);
            printf(" %s envelope %+.3f %%, A-bar %+.3f %%;", Q[q], 100.0 * (a / b - 1.0), 100.0 * (A / B - 1.0));
            FVT_REL(a, b, 5e-3);
            FVT_REL(A, B, 5e-3);
        }
        printf("\n");
    }
    cJSON_Delete(j3);
    cJSON_Delete(j);
}

static int exists(const char *dir, const char *name)
{
    char p[1400];
    struct stat st;
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return stat(p, &st) == 0 && st.st_size > 0;
}

/* the example itself: doublet lattice, deformed and undeformed, every file */
static void test_example(void)
{
    char src[1024], out[1200], args[4000];
    snprintf(out, sizeof out, "%s/example", clirun_dir());
    snprintf(args, sizeof args, "gust '%s' --out '%s'", fvt_source_path("examples/gust_goland.json", src, sizeof src),
             out);
    clirun_result r = clirun(exe, args);
    FVT_CHECK(r.rc == 0);
    FVT_CHECK(clirun_contains(r.out, "peak root bending deformed vs undeformed"));
    FVT_CHECK(clirun_contains(r.err, "gust table"));
    clirun_free(&r);
    const char *files[] = {"gust_goland_gust.json", "gust_goland_gust_time.csv", "gust_goland_gust_envelope.csv",
                           "gust_goland_gust_stations.csv", "gust_goland_gust_time.png", "gust_goland_gust_time.svg",
                           "gust_goland_gust_envelope.png", "gust_goland_gust_correlated.png",
                           "gust_goland_undeformed_gust_envelope.csv", "gust_goland_undeformed_gust_correlated.svg"};
    for (size_t i = 0; i < sizeof files / sizeof *files; i++) {
        int ok = exists(out, files[i]);
        FVT_CHECK(ok);
        if (!ok)
            printf("  missing %s\n", files[i]);
    }
    char jp[1400];
    snprintf(jp, sizeof jp, "%s/gust_goland_gust.json", out);
    cJSON *j = fvt_load_json(jp);
    FVT_CHECK(j && cJSON_IsTrue(get(j, "deformed")) && get(j, "undeformed") &&
              cJSON_IsFalse(get(get(j, "undeformed"), "deformed")));
    if (j) {
        double a = num(j, "envelope", "root_bending", "max"), b = num(get(j, "undeformed"), "envelope", "root_bending",
                                                                          "max");
        printf("Goland, DLM: peak root bending %.6g N m deformed, %.6g undeformed (%+.2f %%)\n", a, b,
               100.0 * (a / b - 1.0));
        FVT_CHECK(a > 0.0 && b > 0.0 && fabs(a / b - 1.0) < 0.2);
        /* the undeformed wing's static tip deflection is zero, the deformed one's positive (lift up) */
        FVT_CHECK(num(get(j, "undeformed"), "static", "tip_deflection", NULL) == 0.0);
        FVT_CHECK(num(j, "static", "tip_deflection", NULL) > 0.0);
    }
    cJSON_Delete(j);
}

/* the second example: the very flexible AE-249/B wing, deformed against undeformed */
static void test_example_ae249(void)
{
    char src[1024], jp[1200], args[4000];
    snprintf(jp, sizeof jp, "%s/ae249.json", clirun_dir());
    snprintf(args, sizeof args, "gust '%s' --json '%s' --quiet",
             fvt_source_path("examples/gust_ae249.json", src, sizeof src), jp);
    clirun_result r = clirun(exe, args);
    FVT_CHECK(r.rc == 0);
    clirun_free(&r);
    cJSON *j = fvt_load_json(jp);
    FVT_CHECK(j != NULL);
    if (j) {
        double a = num(j, "envelope", "root_bending", "max"), b = num(get(j, "undeformed"), "envelope", "root_bending",
                                                                          "max");
        printf("AE-249/B, DLM: peak root bending %.6g N m deformed, %.6g undeformed (%+.2f %%)\n", a, b,
               100.0 * (a / b - 1.0));
        FVT_CHECK(a > 0.0 && b > 0.0);
    }
    cJSON_Delete(j);
}

static void refused(const char *gust, const char *what)
{
    char casep[1200], args[4000];
    snprintf(casep, sizeof casep, "%s/bad.json", clirun_dir());
    FVT_CHECK(make_case(gust, casep) == 0);
    snprintf(args, sizeof args, "gust '%s' --quiet", casep);
    clirun_result r = clirun(exe, args);
    FVT_CHECK(r.rc == 2);
    int ok = clirun_contains(r.err, what);
    FVT_CHECK(ok);
    if (!ok || r.rc != 2)
        printf("  expected exit 2 naming '%s', got %d: %s\n", what, r.rc, r.err);
    clirun_free(&r);
}

static void test_refused(void)
{
    refused(NULL, "no gust object");
    refused("{\"discrete\":{\"U_ds\":10},\"speed\":3}", "gust.speed");
    refused("{\"discrete\":{\"U_ds\":10,\"U_ref\":17.07,\"F_g\":1}}", "gust.discrete");
    refused("{\"discrete\":{\"F_g\":0.5}}", "U_ds, or U_ref and F_g");
    refused("{\"discrete\":{\"U_ds\":10,\"gradients\":[10,-2]}}", "gust.discrete.gradients[1]");
    refused("{\"discrete\":{\"U_ref\":17,\"F_g\":1.5}}", "gust.discrete.F_g");
    refused("{\"continuous\":{}}", "U_sigma");
    refused("{\"continuous\":{\"U_sigma\":10,\"scale_length\":0}}", "gust.continuous.scale_length");
    refused("{\"aero\":\"vlm\",\"continuous\":{\"U_sigma\":10}}", "gust.aero");
    refused("{\"mach\":1.2,\"continuous\":{\"U_sigma\":10}}", "gust.mach");
    refused("{\"modes\":0,\"continuous\":{\"U_sigma\":10}}", "gust.modes");
    refused("{}", "give discrete or continuous");
    refused("{\"continuous\":{\"U_sigma\":10},\"reduced_frequencies\":[0,0.5,0.2]}", "gust.reduced_frequencies[2]");
    /* a short gust is accepted with a warning */
    char casep[1200], args[4000];
    snprintf(casep, sizeof casep, "%s/short.json", clirun_dir());
    FVT_CHECK(make_case("{\"aero\":\"strip\",\"modes\":4,\"discrete\":{\"U_ds\":5,\"gradients\":[2]}}", casep) == 0);
    snprintf(args, sizeof args, "gust '%s' --quiet", casep);
    clirun_result r = clirun(exe, args);
    FVT_CHECK(r.rc == 0 && clirun_contains(r.err, "outside CS-25.341(a)"));
    clirun_free(&r);
}

int main(void)
{
    clirun_init();
    clirun_programs p;
    clirun_find_programs(&p);
    snprintf(exe, sizeof exe, "%s", p.flexvlm);
    test_keys_and_relations();
    test_example();
    test_example_ae249();
    test_refused();
    return fvt_finish("gust_cli");
}
