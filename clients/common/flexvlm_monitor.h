/* The listening side of the monitor topic: a monitor is a participant with
 * one IterationStatus reader (TRANSIENT_LOCAL, so it also receives the recent
 * history of publishers that are still alive), a FlutterStatus reader (the
 * same for flutter sweeps) and a ServerStatus reader. It
 * never writes and has no client identity. Part of the client library so that
 * no program outside it touches DDS. */
#ifndef FLEXVLM_MONITOR_H
#define FLEXVLM_MONITOR_H

#include <stdint.h>
#include "flexvlm/error.h"
#include "flexvlm_flutter_status.h"
#include "flexvlm/results.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fvc_monitor fvc_monitor;

#define FVC_MONITOR_MAX_STRIPS 1024

typedef struct {
    char client_hex[33];
    char client_name[64];
    uint64_t case_handle;
    char case_name[128];
    int increment, n_increments, iteration;
    double residual;           /* NaN when the client reported none */
    double CL, CDi, tip_deflection, solve_time;
    fv_solve_path path;        /* how the iteration's aero solve went (checked on input) */
    int krylov_iterations;     /* its GMRES steps */
    int refactorised, converged;  /* refactorised: path REFACTORISED or KRYLOV_REFACTORISED */
    double source_time;        /* s since the epoch, from the publisher's clock */
    int n_strips;              /* span loading, up to FVC_MONITOR_MAX_STRIPS */
    double strip_y[FVC_MONITOR_MAX_STRIPS];
    double strip_load[FVC_MONITOR_MAX_STRIPS];
} fvc_iteration_sample;

/* domain_id -1: FLEXVLM_DOMAIN_ID or the DDS default domain. */
int fvc_monitor_create(int domain_id, fvc_monitor **out, fv_error *err);
void fvc_monitor_destroy(fvc_monitor *m);

/* Waits up to timeout s for iteration samples and takes at most max of them
 * into buf, oldest first; *n = 0 after a timeout. */
int fvc_monitor_take(fvc_monitor *m, fvc_iteration_sample *buf, int max, double timeout, int *n,
                     fv_error *err);

/* A received FlutterStatus: refused (bad) when its sizes or values fail
 * fvc_flutter_check, with the reason naming the field; st then holds the
 * sender's identity and what could be read. */
typedef struct {
    fvc_flutter_status st;
    int bad;
    char problem[FV_ERROR_MSG_LEN];
} fvc_flutter_sample;

/* Takes at most max flutter messages without waiting (fvc_monitor_take
 * waits for either topic), oldest first. */
int fvc_monitor_take_flutter(fvc_monitor *m, fvc_flutter_sample *buf, int max, int *n, fv_error *err);
/* Why the monitor follows no flutter sweeps (the topic or reader could not
 * be made, e.g. DDS Security permissions without it), NULL if it does. */
const char *fvc_monitor_warning(const fvc_monitor *m);
/* Samples fvc_monitor_take dropped because a field was out of range (a
 * solve path that is none, a negative GMRES step count), and why the last
 * one was (names the field); NULL while there were none. */
const char *fvc_monitor_rejected(const fvc_monitor *m, long *count);

/* Servers whose status writers are alive now. */
int fvc_monitor_servers_alive(fvc_monitor *m);

#ifdef __cplusplus
}
#endif

#endif
