/* fv_error helpers: the one place that formats library error messages. */
#include "flexvlm/error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int fv_fail(fv_error *e, int code, const char *fmt, ...)
{
    if (e) {
        va_list ap;
        va_start(ap, fmt);
        e->code = code;
        vsnprintf(e->msg, sizeof e->msg, fmt, ap);
        va_end(ap);
    }
    return code;
}

void fv_error_clear(fv_error *e)
{
    if (e) {
        e->code = FV_OK;
        e->msg[0] = '\0';
    }
}

const char *fv_code_name(int code)
{
    switch (code) {
    case FV_OK: return "ok";
    case FV_ERR_INVALID: return "invalid input";
    case FV_ERR_NOMEM: return "out of memory";
    case FV_ERR_GEOMETRY: return "bad geometry";
    case FV_ERR_SINGULAR: return "singular system";
    case FV_ERR_IO: return "i/o error";
    case FV_ERR_PARSE: return "parse error";
    case FV_ERR_CONVERGENCE: return "no convergence";
    case FV_ERR_LIMIT: return "limit exceeded";
    case FV_ERR_EXTERNAL: return "external program failed";
    default: return "unknown error";
    }
}
