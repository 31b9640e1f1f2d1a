/* flexvlm solve and flexvlm coupled on a case with load_cases
 * (examples/ae249_load_cases.json: trimmed nz 1, 2.5, -1 at sea level,
 * Mach 0, and alpha 5 deg at 1000 m ISA, Mach from the ISA speed of sound)
 * against separate runs of single-case files written here by hand from
 * the example (flow and trim of each load case, density and Mach of the
 * altitude case from fv_isa):
 * - solve: every per-case file byte for byte the separate run's; two
 *   factorisations for the two Mach numbers (1, 0, 0, 1 per load case), one
 *   when all share Mach 0;
 * - the envelope CSV names the critical cases (root bending largest at
 *   alpha 5 deg / 1000 m, smallest at nz -1);
 * - coupled: the per-case summaries equal the separate coupled runs bit for
 *   bit (CL, tip displacement, trim alpha, root bending, final nodes);
 * - a duplicate load-case name is refused naming the key, status 2. */
#include "clirun.h"
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static char exe[1024], example[1024];

/* flexvlm SUB ARGS */
static clirun_result run(const char *sub, const char *args)
{
    char full[5000];
    snprintf(full, sizeof full, "%s %s", sub, args);
    return clirun(exe, full);
}

static void set_raw(cJSON *o, const char *key, double v)
{
    char b[40];
    snprintf(b, sizeof b, "%.17g", v);
    cJSON_DeleteItemFromObjectCaseSensitive(o, key);
    cJSON_AddItemToObject(o, key, cJSON_CreateRaw(b));
}

static int write_json(const char *path, cJSON *j)
{
    char *t = cJSON_Print(j);
    FILE *f = fopen(path, "w");
    int ok = t && f && fputs(t, f) >= 0;
    if (f)
        ok = (fclose(f) == 0) && ok;
    free(t);
    return ok;
}

/* Load case k of the example as a case file of its own, written by hand. */
static int single_case(int k, char *name, size_t n, const char *path)
{
    cJSON *ex = fvt_load_json(example);
    if (!ex)
        return 0;
    cJSON *lc = cJSON_DetachItemFromArray(cJSON_GetObjectItemCaseSensitive(ex, "load_cases"), k);
    cJSON_DeleteItemFromObjectCaseSensitive(ex, "load_cases");
    cJSON *flow = cJSON_GetObjectItemCaseSensitive(ex, "flow");
    const char *lname = cJSON_GetObjectItemCaseSensitive(lc, "name")->valuestring;
    size_t len = (size_t)snprintf(name, n, "ae249_load_cases_");
    for (const char *p = lname; *p && len + 1 < n; p++)
        name[len++] = (*p == ' ') ? '_' : *p;
    name[len] = '\0';
    cJSON_DeleteItemFromObjectCaseSensitive(ex, "name");
    cJSON_AddStringToObject(ex, "name", name);
    double V = cJSON_GetObjectItemCaseSensitive(lc, "speed")->valuedouble;
    set_raw(flow, "speed", V);
    const cJSON *h = cJSON_GetObjectItemCaseSensitive(lc, "altitude");
    if (h) {
        fv_atmosphere a;
        fv_error e;
        fv_isa(h->valuedouble, "altitude", &a, &e);
        set_raw(flow, "density", a.density);
        set_raw(flow, "mach", V / a.speed_of_sound);
    } else {
        set_raw(flow, "density", cJSON_GetObjectItemCaseSensitive(lc, "density")->valuedouble);
    }
    const cJSON *al = cJSON_GetObjectItemCaseSensitive(lc, "alpha_deg");
    cJSON_DeleteItemFromObjectCaseSensitive(flow, "alpha_deg");
    if (al)
        set_raw(flow, "alpha_deg", al->valuedouble);
    cJSON *trim = cJSON_DetachItemFromObjectCaseSensitive(lc, "trim");
    if (trim)
        cJSON_AddItemToObject(ex, "trim", trim);
    int ok = write_json(path, ex);
    cJSON_Delete(lc);
    cJSON_Delete(ex);
    return ok;
}

static double num(const cJSON *o, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);
    return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static long factorisations(const char *json)
{
    cJSON *j = fvt_load_json(json);
    long n = j ? (long)num(j, "factorisations") : -1;
    cJSON_Delete(j);
    return n;
}

static void solve(const char *dir)
{
    char args[4096];
    snprintf(args, sizeof args, "'%s' --out '%s/lc' --json '%s/lc/all.json'", example, dir, dir);
    clirun_result r = run("solve", args);
    FVT_CHECK(r.rc == 0);
    printf("%s", r.out);
    clirun_free(&r);
    snprintf(args, sizeof args, "%s/lc/all.json", dir);
    long nf = factorisations(args);
    printf("factorisations: %ld for two Mach numbers\n", nf);
    FVT_CHECK(nf == 2);
    /* Per load case: the first of each Mach number factorises, the other
     * load cases of Mach 0 (and every trim step) re-solve. */
    cJSON *all = fvt_load_json(args);
    const cJSON *rows = all ? cJSON_GetObjectItemCaseSensitive(all, "load_cases") : NULL;
    const double want[4] = {1, 0, 0, 1};
    FVT_CHECK(cJSON_GetArraySize(rows) == 4);
    for (int k = 0; k < 4 && cJSON_GetArraySize(rows) == 4; k++)
        FVT_CHECK(num(cJSON_GetArrayItem(rows, k), "factorisations") == want[k]);
    cJSON_Delete(all);
    static const char *const ext[] = {"_panels.csv", "_span.csv", "_nodes.csv", ".faout", ".paout", "_results.json"};
    for (int k = 0; k < 4; k++) {
        char name[256], single[1200], a[1600], b[1600];
        snprintf(single, sizeof single, "%s/single_%d.json", dir, k);
        FVT_CHECK(single_case(k, name, sizeof name, single));
        snprintf(args, sizeof args, "'%s' --out '%s/sep' --quiet", single, dir);
        r = run("solve", args);
        FVT_CHECK(r.rc == 0);
        clirun_free(&r);
        for (size_t e = 0; e < sizeof ext / sizeof ext[0]; e++) {
            snprintf(a, sizeof a, "%s/lc/%s%s", dir, name, ext[e]);
            snprintf(b, sizeof b, "%s/sep/%s%s", dir, name, ext[e]);
            FVT_CHECK(fvt_same_file(a, b));
        }
    }
    /* The altitude case at Mach 0 too: one factorisation for all four. */
    cJSON *ex = fvt_load_json(example);
    FVT_CHECK(ex != NULL);
    if (!ex)
        return;
    cJSON_AddNumberToObject(cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(ex, "load_cases"), 3), "mach", 0);
    snprintf(args, sizeof args, "%s/mach0.json", dir);
    FVT_CHECK(write_json(args, ex));
    cJSON_Delete(ex);
    snprintf(args, sizeof args, "'%s/mach0.json' --no-files --json '%s/mach0_all.json'", dir, dir);
    r = run("solve", args);
    FVT_CHECK(r.rc == 0);
    clirun_free(&r);
    snprintf(args, sizeof args, "%s/mach0_all.json", dir);
    nf = factorisations(args);
    printf("factorisations: %ld for one Mach number\n", nf);
    FVT_CHECK(nf == 1);
}

/* The envelope row of quantity q: max, max case, min, min case. */
static int envelope_row(const char *csv, const char *q, double *max, char *max_case, double *min, char *min_case)
{
    char *t = fvt_read_file(csv);
    char key[64];
    snprintf(key, sizeof key, "\n%s,", q);
    char *p = t ? strstr(t, key) : NULL;
    int ok = p && sscanf(p + 1, "%*[^,],%*[^,],%lf,\"%63[^\"]\",%lf,\"%63[^\"]\"", max, max_case, min, min_case) == 4;
    free(t);
    return ok;
}

static void envelope(const char *dir)
{
    char csv[1200], maxc[64], minc[64];
    double mx, mn;
    snprintf(csv, sizeof csv, "%s/lc/ae249_load_cases_envelope.csv", dir);
    FVT_CHECK(envelope_row(csv, "root_bending", &mx, maxc, &mn, minc));
    printf("rigid root bending: max %.6g N m (%s), min %.6g N m (%s)\n", mx, maxc, mn, minc);
    FVT_CHECK(!strcmp(maxc, "alpha 5 at 1000 m") && !strcmp(minc, "push-over nz -1"));
    FVT_CHECK(mx > 0 && mn < 0);
    FVT_CHECK(envelope_row(csv, "root_shear", &mx, maxc, &mn, minc));
    FVT_CHECK(!strcmp(maxc, "alpha 5 at 1000 m") && !strcmp(minc, "push-over nz -1"));
    /* nz -1 is the mirror image of nz 1: trimmed to -W, the root shear is
     * minus nz 1's (a body-z force, within the alpha rotation of W/2). */
    FVT_REL(-mn, 2.0, 1e-3);
}

static void coupled(const char *dir)
{
    char args[4096];
    snprintf(args, sizeof args, "'%s' --out '%s/cpl' --quiet", example, dir);
    clirun_result r = run("coupled", args);
    FVT_CHECK(r.rc == 0);
    printf("%s", strstr(r.out, "load cases:") ? strstr(r.out, "load cases:") : r.out);
    clirun_free(&r);
    for (int k = 1; k < 4; k += 2) {
        char name[256], single[1200], a[1600], b[1600];
        snprintf(single, sizeof single, "%s/single_%d.json", dir, k);
        FVT_CHECK(single_case(k, name, sizeof name, single));
        snprintf(b, sizeof b, "%s/sepc_%d.json", dir, k);
        snprintf(args, sizeof args, "'%s' --json '%s' --quiet", single, b);
        r = run("coupled", args);
        FVT_CHECK(r.rc == 0);
        clirun_free(&r);
        snprintf(a, sizeof a, "%s/cpl/%s_coupled.json", dir, name);
        cJSON *x = fvt_load_json(a), *y = fvt_load_json(b);
        FVT_CHECK(x && y);
        if (x && y) {
            static const char *const keys[] = {"CL", "CL_rigid", "lift", "CDi", "alpha_deg", "alpha_rigid_deg"};
            for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
                double u = num(x, keys[i]), v = num(y, keys[i]);
                FVT_CHECK((isnan(u) && isnan(v)) || u == v);
            }
            char *nx = cJSON_PrintUnformatted(cJSON_GetObjectItemCaseSensitive(x, "nodes"));
            char *ny = cJSON_PrintUnformatted(cJSON_GetObjectItemCaseSensitive(y, "nodes"));
            FVT_CHECK(nx && ny && !strcmp(nx, ny));
            free(nx);
            free(ny);
            char *tx = cJSON_PrintUnformatted(cJSON_GetObjectItemCaseSensitive(x, "tip_displacement"));
            char *ty = cJSON_PrintUnformatted(cJSON_GetObjectItemCaseSensitive(y, "tip_displacement"));
            FVT_CHECK(tx && ty && !strcmp(tx, ty));
            printf("%s: CL %.9f, tip %s (load case run and separate run)\n", name, num(x, "CL"), tx ? tx : "?");
            free(tx);
            free(ty);
            double bx = num(cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(x, "section_loads"), 0), "bending");
            double by = num(cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(y, "section_loads"), 0), "bending");
            FVT_CHECK(bx == by && bx > 0);
        }
        cJSON_Delete(x);
        cJSON_Delete(y);
    }
    /* --json -: the table and envelope alone on standard output. */
    snprintf(args, sizeof args, "'%s' --out '%s/cpl2' --json -", example, dir);
    r = run("coupled", args);
    cJSON *j = cJSON_Parse(r.out);
    FVT_CHECK(r.rc == 0 && j != NULL);
    FVT_CHECK(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(j, "load_cases")) == 4);
    FVT_CHECK(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(j, "envelope")) == 4);
    cJSON_Delete(j);
    clirun_free(&r);
    char csv[1200], maxc[64], minc[64];
    double mx, mn;
    snprintf(csv, sizeof csv, "%s/cpl/ae249_load_cases_envelope.csv", dir);
    FVT_CHECK(envelope_row(csv, "tip_deflection", &mx, maxc, &mn, minc));
    printf("flexible tip deflection: max %.6g m (%s), min %.6g m (%s)\n", mx, maxc, mn, minc);
    FVT_CHECK(!strcmp(maxc, "alpha 5 at 1000 m") && !strcmp(minc, "push-over nz -1"));
    FVT_CHECK(mx > 0.1 && mn < 0);
}

static void refused(const char *dir)
{
    cJSON *ex = fvt_load_json(example);
    FVT_CHECK(ex != NULL);
    if (!ex)
        return;
    cJSON *lc1 = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(ex, "load_cases"), 1);
    cJSON_DeleteItemFromObjectCaseSensitive(lc1, "name");
    cJSON_AddStringToObject(lc1, "name", "cruise_nz_1");
    char path[1200], args[2600];
    snprintf(path, sizeof path, "%s/dup.json", dir);
    FVT_CHECK(write_json(path, ex));
    cJSON_Delete(ex);
    snprintf(args, sizeof args, "'%s' --out '%s/dup'", path, dir);
    clirun_result r = run("solve", args);
    printf("duplicate names: status %d, %s", r.rc, r.err);
    FVT_CHECK(r.rc == 2);
    FVT_CHECK(clirun_contains(r.err, "load_cases[1].name"));
    clirun_free(&r);
}

int main(void)
{
    if (clirun_init())
        return 1;
    clirun_program("clients/cli/flexvlm", exe, sizeof exe);
    fvt_source_path("examples/ae249_load_cases.json", example, sizeof example);
    const char *dir = clirun_dir();
    solve(dir);
    envelope(dir);
    coupled(dir);
    refused(dir);
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (fvt_failures == 0)
        FVT_CHECK(system(cmd) == 0);
    return fvt_finish("load cases: flexvlm solve and coupled");
}
