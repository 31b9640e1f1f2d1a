/* The one clock of flexvlm: monotonic seconds from an arbitrary origin, for
 * the timings reported in results and statistics and for every program's
 * timeouts and deadlines. Monotonic, so that a wall-clock step (NTP, a
 * suspended laptop) never makes a timeout fire early or a timing negative. */
#ifndef FLEXVLM_CLOCK_H
#define FLEXVLM_CLOCK_H

#ifdef __cplusplus
extern "C" {
#endif

/* Seconds of CLOCK_MONOTONIC, nanosecond resolution; only differences mean
 * anything. */
double fv_monotonic_seconds(void);

#ifdef __cplusplus
}
#endif

#endif
