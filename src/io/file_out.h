/* Opening and closing output files with errors that name the file: a write
 * that fails (disk full) is only seen at fclose, so every writer ends with
 * fvio_close and returns its code. Internal to src/io. */
#ifndef FLEXVLM_IO_FILE_OUT_H
#define FLEXVLM_IO_FILE_OUT_H

#include <stdio.h>

#include "flexvlm/error.h"

int fvio_open(const char *path, FILE **f, fv_error *err);
int fvio_close(FILE *f, const char *path, fv_error *err);

#endif
