/* Whole-file reads and folder creation for the programs at the edge: case
 * files, checkpoints, ccx output and output folders all go through these, so
 * size limits, NUL bytes and errno messages are handled one way. */
#include "flexvlm/io.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int fv_read_text_file(const char *path, size_t max_bytes, char **out, fv_error *err)
{
    *out = NULL;
    FILE *f = fopen(path, "rb");
    if (!f)
        return fv_fail(err, FV_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    char *buf = NULL;
    size_t len = 0, cap = 0;
    int rc = FV_OK;
    for (;;) {
        if (len + 4096 + 1 > cap) {
            cap = cap ? 2 * cap : 65536;
            char *nb = realloc(buf, cap);
            if (!nb) {
                rc = fv_fail(err, FV_ERR_NOMEM, "%s: out of memory reading it", path);
                break;
            }
            buf = nb;
        }
        size_t got = fread(buf + len, 1, cap - len - 1, f);
        len += got;
        if (max_bytes && len > max_bytes) {
            rc = fv_fail(err, FV_ERR_LIMIT, "%s: larger than %zu bytes", path, max_bytes);
            break;
        }
        if (got == 0) {
            if (ferror(f))
                rc = fv_fail(err, FV_ERR_IO, "%s: read error", path);
            break;
        }
    }
    fclose(f);
    if (rc == FV_OK) {
        buf[len] = '\0';
        if (strlen(buf) != len)
            rc = fv_fail(err, FV_ERR_PARSE, "%s: contains a NUL byte", path);
    }
    if (rc) {
        free(buf);
        return rc;
    }
    *out = buf;
    return FV_OK;
}

int fv_make_dirs(const char *path, fv_error *err)
{
    char buf[4096];
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
        return fv_fail(err, FV_ERR_INVALID, "%.64s...: path too long", path);
    for (char *p = buf + 1; *p; p++)
        if (*p == '/') {
            *p = '\0';
            if (mkdir(buf, 0777) != 0 && errno != EEXIST)
                return fv_fail(err, FV_ERR_IO, "%s: cannot create directory: %s", buf, strerror(errno));
            *p = '/';
        }
    if (mkdir(buf, 0777) != 0 && errno != EEXIST)
        return fv_fail(err, FV_ERR_IO, "%s: cannot create directory: %s", buf, strerror(errno));
    return FV_OK;
}
