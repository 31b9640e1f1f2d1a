/* `flexvlm beam` end to end: a two-region rectangular wing case and a loads
 * file written here, the command run, its JSON read back. Small tip load at
 * the beam tip: P L^3 / 3 EI_flap of the two-region cantilever (closed form
 * by the unit-load method) within 0.5 %; own weight alone: the two-region
 * uniform-load closed form within 0.1 % (consistent weight loads); a bad loads file: exit status 1 and
 * a message naming the key. */
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static const char *CASE_JSON =
    "{\"name\": \"beam_cli\",\n"
    " \"wing\": {\"regions\": [\n"
    "   {\"root_le\": [0, 0, 0], \"root_te\": [0.1, 0, 0], \"tip_le\": [0, 0.4, 0], \"tip_te\": [0.1, 0.4, 0], \"n_span\": 4},\n"
    "   {\"root_le\": [0, 0.4, 0], \"root_te\": [0.1, 0.4, 0], \"tip_le\": [0, 1.0, 0], \"tip_te\": [0.1, 1.0, 0], \"n_span\": 6}],\n"
    "   \"n_chord\": 2},\n"
    " \"reference\": {\"area\": 0.2, \"chord\": 0.1, \"span\": 2.0},\n"
    " \"flow\": {\"speed\": 20, \"density\": 1.225, \"alpha_deg\": 4},\n"
    " \"structure\": {\"model\": \"beam\", \"elements\": 20, \"axis_chord_fraction\": 0.4,\n"
    "   \"EA\": 1e7, \"GJ\": [50, 30], \"EI_flap\": [80, 40], \"EI_chord\": 2e4,\n"
    "   \"mass_per_length\": [1.5, 0.5], \"mass_offset\": 0.01, \"gravity\": 9.81}}\n";

static char dir[256];

static void write_file(const char *name, const char *text)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    FVT_CHECK(f != NULL);
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static int run(const char *loads, const char *out)
{
    const char *bin = getenv("FLEXVLM_BINARY_DIR");
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "'%s/clients/cli/flexvlm' beam '%s/case.json' --loads '%s/%s' --json '%s/%s' --quiet 2>'%s/err.txt'",
             bin ? bin : ".", dir, dir, loads, dir, out, dir);
    int rc = system(cmd);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

static cJSON *read_json(const char *name)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "rb");
    if (!f)
        return NULL;
    static char buf[1 << 20];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = 0;
    return cJSON_Parse(buf);
}

static double tip_z(cJSON *j)
{
    cJSON *t = cJSON_GetObjectItem(j, "tip_displacement");
    return t ? cJSON_GetArrayItem(t, 2)->valuedouble : NAN;
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/fv_beam_cli_XXXXXX");
    if (!mkdtemp(dir)) {
        FVT_CHECK(0);
        return fvt_finish("beam cli");
    }
    write_file("case.json", CASE_JSON);
    const double L = 1.0, a = 0.4, EI1 = 80, EI2 = 40, g = 9.81, m1 = 1.5, m2 = 0.5;

    /* tip load: 20 elements over 10 strips, beam tip node 20 */
    double P = 1e-3;
    char loads[256];
    snprintf(loads, sizeof loads, "{\"beam_node_loads\": [{\"node\": 20, \"force\": [0, 0, %g]}], \"gravity_scale\": 0}", P);
    write_file("tip.json", loads);
    FVT_CHECK(run("tip.json", "tip_out.json") == 0);
    cJSON *j = read_json("tip_out.json");
    FVT_CHECK(j != NULL);
    double want = P * ((L * L * L - pow(L - a, 3)) / EI1 + pow(L - a, 3) / EI2) / 3.0;
    double got = tip_z(j);
    printf("cli tip load: w %.9e closed form %.9e\n", got, want);
    FVT_REL(got, want, 5e-3);
    FVT_CHECK(cJSON_IsTrue(cJSON_GetObjectItem(j, "converged")));
    FVT_CHECK(cJSON_GetArraySize(cJSON_GetObjectItem(j, "beam_nodes")) == 21);
    FVT_CHECK(cJSON_GetArraySize(cJSON_GetObjectItem(j, "aero_node_displacements")) == 33);
    cJSON_Delete(j);

    /* own weight: w(L) = int_0^L M(x) (L - x) / EI(x) dx with M(x) the moment of
     * the weight outboard of x; by Simpson on a fine grid */
    write_file("grav.json", "{\"gravity_scale\": 1}");
    FVT_CHECK(run("grav.json", "grav_out.json") == 0);
    j = read_json("grav_out.json");
    double wz = 0;
    const int n = 20000;
    for (int k = 0; k <= n; k++) {
        double x = L * k / n, M;
        if (x < a) /* region 1 between x and a, all of region 2 at its centre (L + a) / 2 */
            M = -g * (m1 * (a - x) * (a - x) / 2 + m2 * (L - a) * ((L + a) / 2 - x));
        else
            M = -g * m2 * (L - x) * (L - x) / 2;
        double wgt = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        wz += wgt * M * (L - x) / (x < a ? EI1 : EI2);
    }
    wz *= L / n / 3.0;
    got = tip_z(j);
    printf("cli own weight: w %.9e closed form %.9e\n", got, wz);
    FVT_REL(got, wz, 1e-3); /* w/L ~ 1 %: the nonlinear effect is ~1e-4 */
    cJSON_Delete(j);

    /* bad key: status 2 (bad input), message names it */
    write_file("bad.json", "{\"beam_node_loads\": [{\"node\": 3, \"forse\": [0, 0, 1]}]}");
    FVT_CHECK(run("bad.json", "bad_out.json") == 2);
    char p[512], msg[1024] = {0};
    snprintf(p, sizeof p, "%s/err.txt", dir);
    FILE *f = fopen(p, "r");
    if (f) {
        size_t r = fread(msg, 1, sizeof msg - 1, f);
        msg[r] = 0;
        fclose(f);
    }
    printf("cli bad key: %s", msg);
    FVT_CHECK(strstr(msg, "forse") != NULL);

    const char *names[] = {"case.json", "tip.json", "tip_out.json", "grav.json", "grav_out.json", "bad.json",
                           "bad_out.json", "err.txt"};
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        snprintf(p, sizeof p, "%s/%s", dir, names[k]);
        unlink(p);
    }
    rmdir(dir);
    return fvt_finish("beam cli");
}
