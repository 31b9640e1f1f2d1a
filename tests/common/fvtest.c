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
