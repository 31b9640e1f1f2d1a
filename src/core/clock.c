/* The library's one reading of the monotonic clock (flexvlm/clock.h): the
 * solver's timing statistics and the programs' deadlines all come from here. */
#define _POSIX_C_SOURCE 200809L
#include "flexvlm/clock.h"

#include <time.h>

double fv_monotonic_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
