/* Writers of coupled results on a real run (VLM + beam, flexible AE-249/B
 * with two increments): the JSON summary read back equals the result
 * struct exactly (numbers round-trip), holds one history entry per
 * iteration and the per-increment entries; the VTK series has one .vtp per
 * increment plus the rigid one, the .pvd lists them with the ramp as time,
 * and the last file's points are the final nodes; an unwritable directory
 * fails the run through the hook with FV_ERR_IO and a message naming the
 * file. */
#include "fvtest.h"
#include "flexvlm/beam.h"
#include "flexvlm/flexvlm.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int count(const char *hay, const char *needle)
{
    int n = 0;
    for (const char *p = hay; (p = strstr(p, needle)); p += strlen(needle))
        n++;
    return n;
}

static double num(const cJSON *o, const char *k)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    return cJSON_IsNumber(v) ? v->valuedouble : -12345.0;
}

typedef struct {
    fv_iteration_log log;
    fv_vtk_series *vtk;
} hooks_ctx;

static int on_inc(void *ctx, const fv_increment_info *inc, fv_error *err)
{
    return fv_vtk_series_hook(((hooks_ctx *)ctx)->vtk, inc, err);
}

static int run(const fv_case *c, const fv_mesh *m, hooks_ctx *h, fv_coupled_result *r, fv_error *err)
{
    fv_solver *s = NULL;
    fv_structure_solver st;
    memset(&st, 0, sizeof st);
    int rc = fv_solver_create(c, m, &s, err);
    if (rc == FV_OK)
        rc = fv_beam_structure_create(c, m, NULL, &st, err);
    fv_coupled_hooks hooks = {.on_iteration = fv_iteration_log_append, .iteration_ctx = &h->log, .on_increment = on_inc, .increment_ctx = h};
    if (rc == FV_OK)
        rc = fv_coupled_run(c, m, fv_aero_solver_fn, s, &st, &hooks, r, err);
    else
        memset(r, 0, sizeof *r);
    if (st.destroy)
        st.destroy(st.ctx);
    if (s)
        fv_solver_destroy(s);
    return rc;
}

static void check_json(const char *path, const fv_coupled_result *r, const fv_iteration_log *log)
{
    char *text = fvt_read_file(path);
    FVT_CHECK(text != NULL);
    cJSON *j = text ? cJSON_Parse(text) : NULL;
    FVT_CHECK(j != NULL);
    if (!j) {
        free(text);
        return;
    }
    FVT_CHECK(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(j, "converged")));
    FVT_CHECK(num(j, "iterations") == r->total_iterations);
    FVT_CHECK(num(j, "CL") == r->CL);
    FVT_CHECK(num(j, "CL_rigid") == r->CL_rigid);
    FVT_CHECK(num(j, "lift") == r->lift);
    const cJSON *tip = cJSON_GetObjectItemCaseSensitive(j, "tip_displacement");
    FVT_CHECK(cJSON_GetArraySize(tip) == 3);
    for (int d = 0; d < 3 && cJSON_GetArraySize(tip) == 3; d++)
        FVT_CHECK(cJSON_GetArrayItem(tip, d)->valuedouble == r->tip_displacement[d]);
    const cJSON *incs = cJSON_GetObjectItemCaseSensitive(j, "per_increment");
    FVT_CHECK(cJSON_GetArraySize(incs) == r->n_increments);
    for (int i = 0; i < r->n_increments && i < cJSON_GetArraySize(incs); i++) {
        const cJSON *e = cJSON_GetArrayItem(incs, i);
        FVT_CHECK(num(e, "iterations") == r->increments[i].iterations);
        FVT_CHECK(num(e, "ramp") == r->increments[i].ramp);
        FVT_CHECK(num(e, "CL") == r->increments[i].CL);
    }
    FVT_CHECK(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(j, "history")) == log->n);
    FVT_CHECK(log->n == r->total_iterations + 1);
    const cJSON *nodes = cJSON_GetObjectItemCaseSensitive(j, "nodes");
    FVT_CHECK(cJSON_GetArraySize(nodes) == r->n_nodes);
    const cJSON *last = cJSON_GetArrayItem(nodes, r->n_nodes - 1);
    FVT_CHECK(last && cJSON_GetArrayItem(last, 2)->valuedouble == r->xyz[3 * r->n_nodes - 1]);
    const cJSON *span = cJSON_GetObjectItemCaseSensitive(j, "span");
    FVT_CHECK(cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(span, "cl")) == r->results.n_strips);
    cJSON_Delete(j);
    free(text);
}

static void check_vtk(const char *dir, const fv_coupled_result *r, int n_inc)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/io.pvd", dir);
    char *pvd = fvt_read_file(path);
    FVT_CHECK(pvd != NULL);
    if (pvd) {
        FVT_CHECK(count(pvd, "<DataSet ") == n_inc + 1);
        FVT_CHECK(strstr(pvd, "timestep=\"0\"") && strstr(pvd, "timestep=\"0.5\"") &&
                  strstr(pvd, "timestep=\"1\""));
        free(pvd);
    }
    snprintf(path, sizeof path, "%s/io_%04d.vtp", dir, n_inc);
    char *vtp = fvt_read_file(path);
    FVT_CHECK(vtp != NULL);
    if (vtp) {
        char want[96];
        snprintf(want, sizeof want, "NumberOfPoints=\"%d\"", r->n_nodes);
        FVT_CHECK(strstr(vtp, want) != NULL);
        snprintf(want, sizeof want, "NumberOfPolys=\"%d\"", r->results.n_panels);
        FVT_CHECK(strstr(vtp, want) != NULL);
        FVT_CHECK(strstr(vtp, "Name=\"dp\"") && strstr(vtp, "Name=\"displacement\""));
        /* the last point of the Points array is the final last node */
        const char *pts = strstr(vtp, "<Points>");
        const char *end = pts ? strstr(pts, "</DataArray>") : NULL;
        FVT_CHECK(end != NULL);
        if (end) {
            const char *p = end;
            int nl = 0;
            while (p > pts && nl < 2)
                if (*--p == '\n')
                    nl++;
            double x, y, z;
            FVT_CHECK(sscanf(p, "%lf %lf %lf", &x, &y, &z) == 3);
            int k = r->n_nodes - 1;
            FVT_NEAR(x, r->xyz[3 * k], 1e-9);
            FVT_NEAR(y, r->xyz[3 * k + 1], 1e-9);
            FVT_NEAR(z, r->xyz[3 * k + 2], 1e-9);
        }
        free(vtp);
    }
}

int main(void)
{
    char path[1024], dir[] = "/tmp/flexvlm-coupled-io-XXXXXX";
    fv_case c;
    fv_mesh m;
    fv_error err;
    fvt_source_path("examples/ae249_flexible.json", path, sizeof path);
    if (fv_case_load_file(path, &c, &err) != FV_OK || fv_mesh_build(&c, &m, &err) != FV_OK) {
        fprintf(stderr, "%s: %s\n", path, err.msg);
        return 1;
    }
    c.coupling.increments = 2;
    FVT_CHECK(mkdtemp(dir) != NULL);

    hooks_ctx h;
    memset(&h, 0, sizeof h);
    FVT_CHECK(fv_vtk_series_create(dir, "io", &h.vtk, &err) == FV_OK);
    fv_coupled_result r;
    int rc = run(&c, &m, &h, &r, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc != FV_OK)
        fprintf(stderr, "run: %s\n", err.msg);
    FVT_CHECK(fv_vtk_series_count(h.vtk) == 3);
    char json[1200];
    snprintf(json, sizeof json, "%s/io.json", dir);
    FVT_CHECK(fv_coupled_write_json(json, &c, &m, &r, &h.log, NULL, &err) == FV_OK);
    check_json(json, &r, &h.log);
    check_vtk(dir, &r, 2);
    fv_coupled_result_free(&r);
    fv_iteration_log_free(&h.log);
    fv_vtk_series_destroy(h.vtk);

    /* a series into a directory that does not exist: the rigid increment's
     * file fails, the run stops with FV_ERR_IO naming the file */
    char missing[600];
    snprintf(missing, sizeof missing, "%s/missing", dir);
    memset(&h, 0, sizeof h);
    FVT_CHECK(fv_vtk_series_create(missing, "io", &h.vtk, &err) == FV_OK);
    rc = run(&c, &m, &h, &r, &err);
    FVT_CHECK(rc == FV_ERR_IO && strstr(err.msg, "missing/io_0000.vtp") != NULL);
    FVT_CHECK(!r.converged && r.n_increments == 0);
    snprintf(json, sizeof json, "%s/x.json", missing);
    rc = fv_coupled_write_json(json, &c, &m, &r, NULL, "x", &err);
    FVT_CHECK(rc == FV_ERR_IO);
    if (rc != FV_ERR_IO)
        fprintf(stderr, "write_json: %d %s\n", rc, err.msg);
    fv_coupled_result_free(&r);
    fv_iteration_log_free(&h.log);
    fv_vtk_series_destroy(h.vtk);

    /* clean up the files this test made */
    const char *names[] = { "io.pvd", "io.json", "io_0000.vtp", "io_0001.vtp", "io_0002.vtp" };
    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        FVT_CHECK(unlink(path) == 0);
    }
    FVT_CHECK(rmdir(dir) == 0);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return fvt_finish("coupling/io");
}
