/* Pieces of the case JSON reader kept in their own files (internal to
 * src/io): each parses one top-level object of the case. */
#ifndef FLEXVLM_IO_CASE_JSON_PARTS_H
#define FLEXVLM_IO_CASE_JSON_PARTS_H

#include "flexvlm/case.h"
#include "json_get.h"

/* The optional `flutter` object (case_json_flutter.c). */
int fv_case_json_flutter(const cJSON *root, fv_case *c, fv_error *err);

#endif
