/* Failure paths of the CalculiX client: ccx missing, ccx failing, ccx
 * hanging (timeout), ccx "succeeding" without output, a deck ccx rejects;
 * every one a clear FV_ERR_EXTERNAL, no hang, and no job directory left
 * behind. Fake ccx programs are small shell scripts written here. */
#include "fvccx.h"
#include "fvtest.h"
#include "plate.h"

#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char base[256];

static int entries_in(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    if (!d)
        return -1;
    while ((e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            n++;
    closedir(d);
    return n;
}

static void write_script(const char *path, const char *body)
{
    FILE *f = fopen(path, "w");
    fprintf(f, "#!/bin/sh\n%s\n", body);
    fclose(f);
    chmod(path, 0755);
}

/* One solve of the 4x10 plate with the given program; returns the code. */
static int solve_with(const char *prog, double timeout, double dp, fv_error *err)
{
    plate p;
    plate_build(&p, 4, 10, 0.0);
    fvccx_options o;
    fvccx_options_init(&o);
    o.ccx_path = prog;
    o.work_base = base;
    o.timeout_s = timeout;
    fv_structure_solver s;
    int rc = fvccx_structure_create(&p.c, &p.m, &o, &s, err);
    if (rc == FV_OK) {
        double *dps = malloc((size_t)p.m.n_panels * sizeof *dps);
        double *xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz);
        for (int k = 0; k < p.m.n_panels; k++)
            dps[k] = dp;
        fv_struct_loads L = {p.m.n_nodes, p.m.n_panels, p.m.xyz, NULL, dps, 1.0};
        rc = s.solve(s.ctx, &L, xyz, err);
        free(dps);
        free(xyz);
        s.destroy(s.ctx);
    }
    plate_free(&p);
    return rc;
}

int main(void)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(base, sizeof base, "%s/fvccx-fail-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    FVT_CHECK(mkdtemp(base) != NULL);
    fv_error err;
    char path[512];

    /* Missing program: found out at create time, clear message. */
    int rc = solve_with("/nonexistent/bin/ccx", 10, 1.0, &err);
    printf("missing path: %s\n", err.msg);
    FVT_CHECK(rc == FV_ERR_EXTERNAL && strstr(err.msg, "ccx not found") != NULL);
    FVT_CHECK(strstr(err.msg, "/nonexistent/bin/ccx") != NULL);
    rc = solve_with("no-such-ccx-program", 10, 1.0, &err);
    printf("missing name: %s\n", err.msg);
    FVT_CHECK(rc == FV_ERR_EXTERNAL && strstr(err.msg, "ccx not found") != NULL);

    /* Non-zero exit status. */
    snprintf(path, sizeof path, "%s/ccx-exit", base);
    write_script(path, "echo 'ERROR: something broke'; exit 201");
    rc = solve_with(path, 10, 1.0, &err);
    printf("exit 201: %s\n", err.msg);
    FVT_CHECK(rc == FV_ERR_EXTERNAL && strstr(err.msg, "exit status 201") != NULL);
    FVT_CHECK(strstr(err.msg, "something broke") != NULL);

    /* Exit 0 but no "Job finished". */
    snprintf(path, sizeof path, "%s/ccx-quiet", base);
    write_script(path, "echo 'nothing to say'; exit 0");
    rc = solve_with(path, 10, 1.0, &err);
    printf("no Job finished: %s\n", err.msg);
    FVT_CHECK(rc == FV_ERR_EXTERNAL && strstr(err.msg, "Job finished") != NULL);

    /* "Job finished" but an empty .dat. */
    snprintf(path, sizeof path, "%s/ccx-empty", base);
    write_script(path, ": > \"$2.dat\"; echo ' Job finished'; exit 0");
    rc = solve_with(path, 10, 1.0, &err);
    printf("empty .dat: %s\n", err.msg);
    FVT_CHECK(rc == FV_ERR_EXTERNAL && strstr(err.msg, "empty") != NULL);

    /* Hanging program: killed at the timeout (child sleep included). */
    snprintf(path, sizeof path, "%s/ccx-hang", base);
    write_script(path, "sleep 30; echo ' Job finished'");
    rc = solve_with(path, 0.5, 1.0, &err);
    printf("hang: %s\n", err.msg);
    FVT_CHECK(rc == FV_ERR_EXTERNAL && strstr(err.msg, "timed out") != NULL);

    /* Absurd load: rejected before running, naming the panel. */
    rc = solve_with("ccx", 10, 1e9, &err);
    printf("absurd load: %s\n", err.msg);
    FVT_CHECK(rc == FV_ERR_LIMIT && strstr(err.msg, "loads.panel_dp[0]") != NULL);

    /* Real ccx on a load it cannot carry: a very large pressure (inside the
     * limit) on the thin plate has no converged increment. */
    rc = solve_with("ccx", 60, 9e5, &err);
    printf("real ccx, no convergence: rc %d: %s\n", rc, err.msg);
    FVT_CHECK(rc == FV_ERR_EXTERNAL || rc == FV_ERR_PARSE);

    /* Only the fake scripts remain: every job directory was removed. */
    FVT_CHECK(entries_in(base) == 4);
    const char *names[] = {"ccx-exit", "ccx-quiet", "ccx-empty", "ccx-hang"};
    for (int k = 0; k < 4; k++) {
        snprintf(path, sizeof path, "%s/%s", base, names[k]);
        unlink(path);
    }
    FVT_CHECK(rmdir(base) == 0);
    return fvt_finish("test_ccx_fail");
}
