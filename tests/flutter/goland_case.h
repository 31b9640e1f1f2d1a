/* examples/goland.json with a `flutter` object added (JSON text given, e.g.
 * "{\"speeds\":{...}}"), written to path. Returns 0 or -1. */
#ifndef FV_TEST_GOLAND_CASE_H
#define FV_TEST_GOLAND_CASE_H

int fvt_goland_case(const char *flutter_json, const char *edits_json, const char *path);
/* The same for any case file of the source tree (source: its path there,
 * e.g. "tests/ccx/ae249_ccx_4x10.json"). */
int fvt_flutter_case(const char *source, const char *flutter_json, const char *edits_json, const char *path);

#endif
