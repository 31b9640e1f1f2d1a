/* Relative paths given to the CalculiX client (`--work-dir jobs`, `--ccx
 * bin/ccx`) work although ccx runs in its own job directory: the plate
 * solved with relative paths gives bit for bit the tip deflection of the
 * run with absolute ones, the relative work folder is created (with its
 * parents) and left empty. Before the fix every ccx run exited 126 (the
 * child changed directory, then opened its log by the relative path). Real
 * ccx. */
#include "fvccx.h"
#include "fvtest.h"
#include "plate.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static double tip(const char *ccx, const char *work, int *rc_out)
{
    plate p;
    plate_build(&p, 4, 10, 0.0);
    fvccx_options o;
    fvccx_options_init(&o);
    o.ccx_path = ccx;
    o.work_base = work;
    fv_structure_solver s;
    fv_error err;
    double w = -1.0;
    int rc = fvccx_structure_create(&p.c, &p.m, &o, &s, &err);
    if (rc == FV_OK) {
        double *dps = malloc((size_t)p.m.n_panels * sizeof *dps);
        double *xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz);
        for (int k = 0; k < p.m.n_panels; k++)
            dps[k] = 2.0;
        fv_struct_loads L = {p.m.n_nodes, p.m.n_panels, p.m.xyz, NULL, dps, 1.0};
        rc = s.solve(s.ctx, &L, xyz, &err);
        if (rc == FV_OK)
            w = plate_tip_w(&p, xyz);
        free(dps);
        free(xyz);
        s.destroy(s.ctx);
    }
    if (rc != FV_OK)
        fprintf(stderr, "ccx %s, work %s: %s\n", ccx, work ? work : "(default)", err.msg);
    plate_free(&p);
    *rc_out = rc;
    return w;
}

static int entries_in(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));)
        n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
    if (d)
        closedir(d);
    return d ? n : -1;
}

int main(void)
{
    char dir[256], found[4096], cmd[8192];
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/fvccx-paths-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    FVT_CHECK(mkdtemp(dir) != NULL);
    fv_error err;
    FVT_CHECK(fvccx_find_program("ccx", found, sizeof found, &err) == FV_OK);
    FVT_CHECK(chdir(dir) == 0);
    snprintf(cmd, sizeof cmd, "mkdir -p bin && ln -s '%s' bin/ccx", found);
    FVT_CHECK(system(cmd) == 0);

    int rc_abs, rc_rel, rc_dot;
    double w_abs = tip(found, dir, &rc_abs);
    double w_rel = tip("bin/ccx", "jobs/relative", &rc_rel);
    double w_dot = tip("ccx", ".", &rc_dot);
    printf("tip w: absolute paths %.17g, relative %.17g, work dir '.' %.17g\n", w_abs, w_rel, w_dot);
    FVT_CHECK(rc_abs == FV_OK && rc_rel == FV_OK && rc_dot == FV_OK);
    FVT_CHECK(w_abs > 0.0 && w_rel == w_abs && w_dot == w_abs);
    FVT_CHECK(entries_in("jobs/relative") == 0);   /* created, job folders removed */

    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    FVT_CHECK(chdir("/") == 0 && system(cmd) == 0);
    return fvt_finish("ccx_paths");
}
