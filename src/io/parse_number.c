/* Strict number parsing for everything that reaches us as text (command-line
 * values, environment variables, config strings): the whole text must be one
 * finite number, in range, with no trailing characters. atoi/atof/strtol
 * used bare accept "156abc" as 156 and "abc" as 0; these refuse both and
 * name what was being read. */
#include "flexvlm/io.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>

int fv_parse_double(const char *text, const char *name, double *out, fv_error *err)
{
    if (!text || !*text)
        return fv_fail(err, FV_ERR_INVALID, "%s: empty value (expected a number)", name);
    char *end = NULL;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || *end != '\0')
        return fv_fail(err, FV_ERR_INVALID, "%s: '%s' is not a number", name, text);
    if (errno == ERANGE || !isfinite(v))
        return fv_fail(err, FV_ERR_INVALID, "%s: '%s' is not a finite double", name, text);
    *out = v;
    return FV_OK;
}

int fv_parse_int(const char *text, const char *name, long min, long max, int *out, fv_error *err)
{
    if (!text || !*text)
        return fv_fail(err, FV_ERR_INVALID, "%s: empty value (expected an integer)", name);
    char *end = NULL;
    errno = 0;
    long v = strtol(text, &end, 10);
    if (end == text || *end != '\0')
        return fv_fail(err, FV_ERR_INVALID, "%s: '%s' is not an integer", name, text);
    if (errno == ERANGE || v < min || v > max || v < INT_MIN || v > INT_MAX)
        return fv_fail(err, FV_ERR_INVALID, "%s: %s is out of range [%ld, %ld]", name, text, min, max);
    *out = (int)v;
    return FV_OK;
}
