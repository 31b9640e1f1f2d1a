/* Levelled log lines on stderr, one line per call, safe from any thread. */
#ifndef FVS_LOG_H
#define FVS_LOG_H

#include "config.h"

void fvs_log_set_level(fvs_log_level l);
int fvs_log_enabled(fvs_log_level l);
void fvs_log(fvs_log_level l, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
