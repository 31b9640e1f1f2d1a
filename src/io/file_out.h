/* The writers of src/io open and close their files through the public
 * fv_output_open / fv_output_close (flexvlm/io.h): temporary + rename, the
 * error names the file. These names are kept for them. Internal to src/io. */
#ifndef FLEXVLM_IO_FILE_OUT_H
#define FLEXVLM_IO_FILE_OUT_H

#include <stdio.h>

#include "flexvlm/error.h"

int fv_output_open(const char *path, FILE **f, fv_error *err);
int fv_output_close(FILE *f, const char *path, fv_error *err);

static inline int fvio_open(const char *path, FILE **f, fv_error *err) { return fv_output_open(path, f, err); }
static inline int fvio_close(FILE *f, const char *path, fv_error *err) { return fv_output_close(f, path, err); }

#endif
