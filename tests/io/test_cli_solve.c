/* The `flexvlm solve` command end to end on examples/ae249_4x10.json: exit
 * status, every output file, the results JSON parsed back and checked
 * against the summary file and against lift = q S CL and nz = lift / W,
 * the --nodes path reproducing the undeformed solve bit for bit, and the
 * error exits (missing case, bad option, bad node file: 2). */
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static char dir[256], exe[1024], example[1024];

static int run(const char *args, const char *errfile)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "'%s' %s >'%s/stdout.txt' 2>'%s/%s'", exe, args, dir, dir, errfile);
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static double num(const cJSON *j, const char *k)
{
    const cJSON *v = cJSON_GetObjectItem(j, k);
    return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static int file_contains(const char *path, const char *what)
{
    char *t = fvt_read_file(path);
    int ok = t && strstr(t, what);
    free(t);
    return ok;
}

int main(void)
{
    const char *bin = getenv("FLEXVLM_BINARY_DIR");
    snprintf(exe, sizeof exe, "%s/clients/cli/flexvlm", bin ? bin : ".");
    fvt_source_path("examples/ae249_4x10.json", example, sizeof example);
    snprintf(dir, sizeof dir, "/tmp/fv_test_cli_XXXXXX");
    if (!mkdtemp(dir))
        return 1;
    char args[4096], path[1024];

    snprintf(args, sizeof args, "solve '%s' --out '%s/out' --json '%s/r.json'", example, dir, dir);
    FVT_CHECK(run(args, "err1.txt") == 0);
    snprintf(path, sizeof path, "%s/stdout.txt", dir);
    FVT_CHECK(file_contains(path, "CL_alpha") && file_contains(path, "40 panels"));
    static const char *files[] = { "ae249_4x10.nod0", "ae249_4x10.nod", "ae249_4x10.conn", "ae249_4x10.bc",
                                   "ae249_4x10.bdf", "ae249_4x10.vtk", "ae249_4x10.paout", "ae249_4x10.faout",
                                   "ae249_4x10_span.csv", "ae249_4x10_panels.csv", "ae249_4x10_nodes.csv",
                                   "ae249_4x10_results.json" };
    struct stat st;
    for (size_t k = 0; k < sizeof files / sizeof *files; k++) {
        snprintf(path, sizeof path, "%s/out/%s", dir, files[k]);
        fvt_check_(stat(path, &st) == 0 && st.st_size > 0, __FILE__, __LINE__, files[k]);
    }
    snprintf(path, sizeof path, "%s/r.json", dir);
    cJSON *j = fvt_load_json(path);
    snprintf(path, sizeof path, "%s/out/ae249_4x10_results.json", dir);
    cJSON *j2 = fvt_load_json(path);
    FVT_CHECK(j != NULL && j2 != NULL);
    if (j && j2) {
        double CL = num(j, "CL"), lift = num(j, "lift"), nz = num(j, "nz");
        FVT_CHECK(num(j, "n_panels") == 40);
        FVT_CHECK(CL > 0 && isfinite(CL));
        FVT_CHECK(num(j2, "CL") == CL);
        /* lift = q S CL (both semi-wings), nz = lift / weight (1.3036 N). */
        FVT_REL(lift, 0.5 * 1.225 * 10.0 * 10.0 * 0.028 * CL, 1e-12);
        FVT_REL(nz, lift / 1.3036, 1e-12);
        FVT_REL(num(j, "CL_alpha"), CL / (7.90194 * 3.14159265358979323846 / 180.0), 1e-12);
        FVT_CHECK(cJSON_GetArraySize(cJSON_GetObjectItem(j, "strips")) == 10);
        FVT_CHECK(cJSON_GetArraySize(cJSON_GetObjectItem(j, "panels")) == 40);
        FVT_CHECK(cJSON_IsNumber(cJSON_GetObjectItem(j, "CDi")) && cJSON_IsNumber(cJSON_GetObjectItem(j, "CDi_CL2")));

        /* The written undeformed nodes fed back through --nodes: same CL, bit for bit. */
        snprintf(args, sizeof args, "solve '%s' --nodes '%s/out/ae249_4x10.nod' --no-files --json '%s/r2.json'",
                 example, dir, dir);
        FVT_CHECK(run(args, "err2.txt") == 0);
        snprintf(path, sizeof path, "%s/r2.json", dir);
        cJSON *j3 = fvt_load_json(path);
        FVT_CHECK(j3 && num(j3, "CL") == CL && num(j3, "CDi") == num(j, "CDi"));
        cJSON_Delete(j3);
    }
    cJSON_Delete(j);
    cJSON_Delete(j2);

    /* Errors are bad input (2, the exit-status convention of docs/FILES.md):
     * missing case file, unknown option, truncated node file. */
    FVT_CHECK(run("solve /nonexistent/case.json --no-files", "err3.txt") == 2);
    snprintf(path, sizeof path, "%s/err3.txt", dir);
    FVT_CHECK(file_contains(path, "/nonexistent/case.json: cannot open"));
    FVT_CHECK(run("solve --bogus", "err4.txt") == 2);
    FVT_CHECK(run("nosuchcommand", "err5.txt") == 2);
    snprintf(path, sizeof path, "%s/short.nod", dir);
    FILE *f = fopen(path, "w");
    fputs("1, 0, 0, 0\n2, 0, 0.1, 0\n", f);
    fclose(f);
    snprintf(args, sizeof args, "solve '%s' --nodes '%s' --no-files", example, path);
    FVT_CHECK(run(args, "err6.txt") == 2);
    snprintf(path, sizeof path, "%s/err6.txt", dir);
    FVT_CHECK(file_contains(path, "2 nodes, the mesh has 55"));
    FVT_CHECK(run("--version", "err7.txt") == 0);
    snprintf(path, sizeof path, "%s/stdout.txt", dir);
    FVT_CHECK(file_contains(path, "flexvlm 0."));
    FVT_CHECK(run("solve --help", "err8.txt") == 0 && file_contains(path, "--nodes FILE"));
    FVT_CHECK(run("--help", "err9.txt") == 0 && file_contains(path, "solve"));

    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    return fvt_finish("test_cli_solve");
}
