#include "fvtest.h"
#include "flexvlm/io.h"

#include <cjson/cJSON.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

int fvt_failures = 0;
int fvt_checks = 0;

void fvt_check_(int ok, const char *file, int line, const char *what)
{
    fvt_checks++;
    if (!ok) {
        fvt_failures++;
        fprintf(stderr, "FAIL %s:%d: %s\n", file, line, what);
    }
}

void fvt_near_(double got, double want, double tol, const char *file, int line, const char *what)
{
    fvt_checks++;
    if (!(fabs(got - want) <= tol)) {
        fvt_failures++;
        fprintf(stderr, "FAIL %s:%d: %s = %.10g, want %.10g +- %.3g\n", file, line, what, got, want, tol);
    }
}

void fvt_rel_(double got, double want, double rtol, const char *file, int line, const char *what)
{
    fvt_checks++;
    double scale = fabs(want) > 0 ? fabs(want) : 1.0;
    if (!(fabs(got - want) <= rtol * scale)) {
        fvt_failures++;
        fprintf(stderr, "FAIL %s:%d: %s = %.10g, want %.10g (rel err %.3g > %.3g)\n", file, line, what,
                got, want, fabs(got - want) / scale, rtol);
    }
}

int fvt_finish(const char *suite)
{
    printf("%s: %d checks, %d failed\n", suite, fvt_checks, fvt_failures);
    return fvt_failures ? 1 : 0;
}

const char *fvt_source_path(const char *rel, char *buf, size_t n)
{
    const char *root = getenv("FLEXVLM_SOURCE_DIR");
#ifdef FLEXVLM_SOURCE_ROOT
    if (!root)
        root = FLEXVLM_SOURCE_ROOT;
#endif
    if (!root)
        root = ".";
    snprintf(buf, n, "%s/%s", root, rel);
    return buf;
}

char *fvt_read_file(const char *path)
{
    char *text = NULL;
    fv_error err;
    return fv_read_text_file(path, 0, &text, &err) == FV_OK ? text : NULL;
}

cJSON *fvt_load_json(const char *path)
{
    char *text = fvt_read_file(path);
    cJSON *j = text ? cJSON_Parse(text) : NULL;
    free(text);
    return j;
}

cJSON *fvt_read_json(const char *path)
{
    cJSON *j = fvt_load_json(path);
    if (!j)
        fprintf(stderr, "cannot read %s\n", path);
    return j;
}

int fvt_local_open(const char *json, fvt_local_case *lc, fv_error *err)
{
    memset(lc, 0, sizeof *lc);
    fv_case_init(&lc->cs);
    int rc = fv_case_parse_json(json, &lc->cs, err);
    if (!rc)
        rc = fv_mesh_build(&lc->cs, &lc->mesh, err);
    if (!rc)
        rc = fv_solver_create(&lc->cs, &lc->mesh, &lc->solver, err);
    if (!rc)
        rc = fv_solver_results_alloc(lc->solver, &lc->res, err);
    return rc;
}

void fvt_local_free(fvt_local_case *lc)
{
    fv_solver_destroy(lc->solver);
    fv_results_free(&lc->res);
    fv_mesh_free(&lc->mesh);
    fv_case_free(&lc->cs);
}

int fvt_same_file(const char *a, const char *b)
{
    char *x = fvt_read_file(a), *y = fvt_read_file(b);
    int same = x && y && !strcmp(x, y);
    if (!same)
        fprintf(stderr, "files differ (or are missing): %s %s\n", a, b);
    free(x);
    free(y);
    return same;
}

int fvt_case_mesh(const char *rel, fv_case *c, fv_mesh *m)
{
    char path[1024];
    fv_error e = {0, ""};
    fvt_source_path(rel, path, sizeof path);
    if (fv_case_load_file(path, c, &e) != FV_OK) {
        fprintf(stderr, "%s: %s\n", path, e.msg);
        return -1;
    }
    if (fv_mesh_build(c, m, &e) != FV_OK) {
        fprintf(stderr, "%s: mesh: %s\n", path, e.msg);
        fv_case_free(c);
        return -1;
    }
    return 0;
}

void fvt_cross_acc(const double a[3], const double f[3], double m[3])
{
    m[0] += a[1] * f[2] - a[2] * f[1];
    m[1] += a[2] * f[0] - a[0] * f[2];
    m[2] += a[0] * f[1] - a[1] * f[0];
}
