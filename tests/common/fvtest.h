/* A minimal test harness: checks count and print, the process exits non-zero
 * if any failed. Numbers are compared with a stated tolerance. */
#ifndef FVTEST_H
#define FVTEST_H

#include <stdio.h>

extern int fvt_failures;
extern int fvt_checks;

void fvt_check_(int ok, const char *file, int line, const char *what);
void fvt_near_(double got, double want, double tol, const char *file, int line, const char *what);
void fvt_rel_(double got, double want, double rtol, const char *file, int line, const char *what);
int fvt_finish(const char *suite);
/* Whole file as a NUL-terminated string (caller frees), NULL if unreadable. */
char *fvt_read_file(const char *path);
/* 1 when both files read and hold the same text (else says which differ). */
int fvt_same_file(const char *a, const char *b);
/* Parsed JSON file (cJSON_Delete it), NULL if unreadable or invalid. */
struct cJSON *fvt_load_json(const char *path);
/* fvt_load_json, saying on stderr which file it could not read. */
struct cJSON *fvt_read_json(const char *path);
/* A case solved in-process, for comparing the server's answers with. */
#include "flexvlm/flexvlm.h"
typedef struct {
    fv_case cs;
    fv_mesh mesh;
    fv_solver *solver;
    fv_results res;
} fvt_local_case;
int fvt_local_open(const char *json, fvt_local_case *lc, fv_error *err);
void fvt_local_free(fvt_local_case *lc);
/* Path below the source tree (FLEXVLM_SOURCE_DIR or the compile-time root). */
const char *fvt_source_path(const char *rel, char *buf, size_t n);
/* The case at source-tree path rel read into c and meshed into m: 0, or -1
 * with the message on stderr (c and m then hold nothing to free). */
int fvt_case_mesh(const char *rel, fv_case *c, fv_mesh *m);
/* m += a x f (the moment of force f at arm a, accumulated). */
void fvt_cross_acc(const double a[3], const double f[3], double m[3]);

#define FVT_CHECK(cond) fvt_check_(!!(cond), __FILE__, __LINE__, #cond)
#define FVT_NEAR(got, want, tol) fvt_near_((got), (want), (tol), __FILE__, __LINE__, #got)
#define FVT_REL(got, want, rtol) fvt_rel_((got), (want), (rtol), __FILE__, __LINE__, #got)

#endif
