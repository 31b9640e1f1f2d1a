/* See file_out.h. */
#include "file_out.h"

#include <errno.h>
#include <string.h>

int fvio_open(const char *path, FILE **f, fv_error *err)
{
    if (!path)
        return fv_fail(err, FV_ERR_INVALID, "output file: NULL path");
    *f = fopen(path, "w");
    if (!*f)
        return fv_fail(err, FV_ERR_IO, "%s: cannot create: %s", path, strerror(errno));
    return FV_OK;
}

int fvio_close(FILE *f, const char *path, fv_error *err)
{
    int bad = ferror(f);
    int e = errno;
    if (fclose(f) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (bad)
        return fv_fail(err, FV_ERR_IO, "%s: write failed: %s", path, strerror(e));
    return FV_OK;
}
