/* One working directory per ccx job: ccx writes fixed-name scratch files
 * (spooles.out) into its working directory, so two runs must never share
 * one. Directories are made with mkdtemp (unique, private) and removed
 * file by file, since ccx writes no sub-directories. */
#include "fvccx.h"

#include "flexvlm/io.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int fvccx_job_create(const char *base, char *dir, size_t dir_size, fv_error *err)
{
    if (!base || !*base)
        base = getenv("TMPDIR");
    if (!base || !*base)
        base = "/tmp";
    int rc = fv_make_dirs(base, err);   /* created as every output folder is */
    if (rc)
        return rc;
    int n = snprintf(dir, dir_size, "%s/flexvlm-ccx-XXXXXX", base);
    if (n < 0 || (size_t)n >= dir_size)
        return fv_fail(err, FV_ERR_INVALID, "calculix.work_base: path too long: %s", base);
    if (!mkdtemp(dir)) {
        int e = errno;
        return fv_fail(err, FV_ERR_IO, "calculix.work_base: cannot create a job directory in %s: %s", base,
                       strerror(e));
    }
    return FV_OK;
}

int fvccx_job_remove(const char *dir, fv_error *err)
{
    DIR *d = opendir(dir);
    if (!d) {
        int e = errno;
        return fv_fail(err, FV_ERR_IO, "calculix job %s: cannot open: %s", dir, strerror(e));
    }
    int rc = FV_OK;
    struct dirent *ent;
    char path[4096];
    while ((ent = readdir(d)) != NULL) {
        if (!strcmp(ent->d_name, ".") || !strcmp(ent->d_name, ".."))
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, ent->d_name);
        if (unlink(path) != 0 && rc == FV_OK) {
            int e = errno;
            rc = fv_fail(err, FV_ERR_IO, "calculix job: cannot remove %s: %s", path, strerror(e));
        }
    }
    closedir(d);
    if (rmdir(dir) != 0 && rc == FV_OK) {
        int e = errno;
        rc = fv_fail(err, FV_ERR_IO, "calculix job: cannot remove %s: %s", dir, strerror(e));
    }
    return rc;
}
