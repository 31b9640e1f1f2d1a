/* Error reporting of libflexvlm: every fallible function returns an fv_code
 * and, when given an fv_error, fills it with a message that names the field or
 * object at fault. The library never prints and never exits. */
#ifndef FLEXVLM_ERROR_H
#define FLEXVLM_ERROR_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    FV_OK = 0,
    FV_ERR_INVALID = 1,     /* bad argument or input value */
    FV_ERR_NOMEM = 2,
    FV_ERR_GEOMETRY = 3,    /* degenerate or impossible geometry */
    FV_ERR_SINGULAR = 4,    /* singular influence system */
    FV_ERR_IO = 5,          /* file could not be read/written */
    FV_ERR_PARSE = 6,       /* malformed JSON or file format */
    FV_ERR_CONVERGENCE = 7, /* iteration failed to converge or diverged */
    FV_ERR_LIMIT = 8,       /* a configured limit was exceeded */
    FV_ERR_EXTERNAL = 9     /* an external program failed (ccx) */
} fv_code;

#define FV_ERROR_MSG_LEN 512

typedef struct {
    int code;
    char msg[FV_ERROR_MSG_LEN];
} fv_error;

/* Sets *e (if e is not NULL) and returns code, so that callers can write
 * `return fv_fail(err, FV_ERR_INVALID, "wing.n_chord: must be >= 1");` */
int fv_fail(fv_error *e, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

void fv_error_clear(fv_error *e);
const char *fv_code_name(int code);

#ifdef __cplusplus
}
#endif

#endif
