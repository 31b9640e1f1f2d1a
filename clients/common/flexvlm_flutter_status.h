/* One message of a flutter sweep on the monitor topic (FlutterStatus), as
 * plain C: what a client publishes (fvc_publish_flutter, flexvlm_client.h)
 * and what a monitor receives (fvc_monitor_take_flutter, flexvlm_monitor.h).
 * One sweep is one (client, case, run); it sends one message per speed, in
 * the order of the sweep, then one with done set that carries the flutter
 * and divergence points (or none in the range). */
#ifndef FLEXVLM_FLUTTER_STATUS_H
#define FLEXVLM_FLUTTER_STATUS_H

#include <stdint.h>
#include "flexvlm/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FVC_FLUTTER_MAX_MODES 64       /* = the IDL's FLUTTER_MAX_MODES (sequence bound) */
#define FVC_FLUTTER_MAX_SPEEDS 100000  /* n_speeds of one sweep */
#define FVC_FLUTTER_RUN_LEN 32         /* run label, NUL included */

typedef struct {
    char client_hex[33];        /* received: the publisher's id (publishing: not read) */
    char client_name[64];       /* received: the publisher's name (publishing: the client's own) */
    uint64_t case_handle;
    char case_name[128];
    /* The sweep's label ("deformed", "undeformed", "matched"): letters,
     * digits, '.', '_' and '-' only, since a monitor names plot files after it. */
    char run[FVC_FLUTTER_RUN_LEN];
    int index;                  /* 0-based speed; done: n_speeds */
    int n_speeds;               /* 1..FVC_FLUTTER_MAX_SPEEDS */
    int n_modes;                /* branches, 1..FVC_FLUTTER_MAX_MODES */
    double speed;               /* m/s, > 0 (done: 0) */
    double damping[FVC_FLUTTER_MAX_MODES];  /* g of each branch (2 Re p / Im p) */
    double omega[FVC_FLUTTER_MAX_MODES];    /* rad/s of each branch, >= 0 */
    int least_damped;           /* branch with the largest g (the first of equals); done: -1 */
    int done;
    int has_flutter;
    double flutter_speed, flutter_omega;    /* m/s, rad/s */
    int flutter_branch;         /* 0-based */
    int has_divergence;
    double divergence_speed;    /* m/s */
    double source_time;         /* received: s since the epoch, publisher's clock */
} fvc_flutter_status;

/* FV_OK if s is a consistent message; otherwise FV_ERR_INVALID (or
 * FV_ERR_LIMIT for sizes above the limits) with a message naming the wire
 * field ("damping[1]: not finite", "least_damped: branch 0 (g -0.02) is not
 * the least damped: branch 1 has g 0.01"). The publisher checks before it
 * writes, the monitor again on what it receives. */
int fvc_flutter_check(const fvc_flutter_status *s, fv_error *err);

#ifdef __cplusplus
}
#endif

#endif
