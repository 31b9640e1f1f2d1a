/* stderr logging for the server. A single fprintf per line keeps lines from
 * different threads whole (stdio locks the stream per call). */
#include "log.h"

#include <stdarg.h>
#include <stdio.h>
#include <time.h>

static fvs_log_level current = FVS_LOG_INFO;

void fvs_log_set_level(fvs_log_level l) { current = l; }
int fvs_log_enabled(fvs_log_level l) { return l <= current; }

void fvs_log(fvs_log_level l, const char *fmt, ...)
{
    if (l > current)
        return;
    char line[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    struct tm tm;
    gmtime_r(&ts.tv_sec, &tm);
    fprintf(stderr, "%02d:%02d:%02d.%03ld %-5s %s\n", tm.tm_hour, tm.tm_min, tm.tm_sec,
            ts.tv_nsec / 1000000, fvs_log_level_name(l), line);
}
