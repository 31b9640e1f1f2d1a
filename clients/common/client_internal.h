/* The client handle's innards, shared by the client library's files only. */
#ifndef FVC_INTERNAL_H
#define FVC_INTERNAL_H

#include <dds/dds.h>
#include "flexvlm_client.h"
#include "flexvlm_monitor.h"
#include "flexvlm_wire.h"
#include "flexvlm/clock.h"

struct fvc_client {
    uint8_t id[16];
    char hex[33];
    char name[64];
    char server_id[128];
    uint64_t next_seq;                   /* starts at a random base (see connect) */
    uint64_t session;
    dds_entity_t participant;
    dds_entity_t t_hello, t_hello_reply, t_open, t_open_reply, t_loads, t_loads_reply;
    dds_entity_t t_close, t_close_reply, t_gaf, t_gaf_reply, t_iteration, t_flutter, t_status, t_peers;
    dds_entity_t w_hello, w_open, w_loads, w_close, w_gaf, w_iteration, w_flutter;
    dds_entity_t r_hello_reply, r_open_reply, r_loads_reply, r_close_reply, r_gaf_reply, r_status, r_peers;
    dds_instance_handle_t server_ih;     /* the chosen server's ServerStatus instance */
    dds_entity_t ws;                     /* spare waitset (readers without their own) */
    /* One waitset with a read condition per reader we wait on, made once at
     * connect: creating them per call costs more than a cached solve. */
    dds_entity_t wait_rd[8], wait_ws[8];
    int n_wait;
    flexvlm_LoadsRequest *last_loads;    /* for fvc_resend_last_loads, owned */
    /* Pipelined loads requests (client_pipeline.c), oldest first, each with
     * its reply once taken (owned, NULL until then). */
    struct fvc_pending {
        uint64_t seq;
        double t_sent;
        flexvlm_LoadsReply *reply;
    } pending[FVC_MAX_PIPELINE];
    int n_pending;
    uint64_t status_seen;                /* source timestamp of the last status read */
};

/* client_base.c: the bottom layer, calling nothing else of the library.
 * Every other client_*.c file may use these; they call down only. */
int fvc_dds_fail(fv_error *err, dds_return_t rc, const char *what);
/* A server error reply as an fv_code and message. */
int fvc_status_error(int status, const char *msg, const char *what, fv_error *err);
void fvc_call_defaults(const fvc_call *in, fvc_call *out);
/* Waits until a sample on rd passes accept(sample, arg) and copies it into
 * out (own memory, caller frees contents); others are taken and dropped. */
int fvc_wait_sample(fvc_client *c, dds_entity_t rd, const dds_topic_descriptor_t *desc, void *out,
                    int (*accept)(const void *sample, void *arg), void *arg, double timeout);
/* A string of a received sample into dst (n bytes, cut if longer; NULL =
 * ""), control characters replaced by '?'. */
void fvc_copy_wire_text(char *dst, size_t n, const char *src);

/* client_pool.c: picks the server (wanted = its id, NULL = the least loaded
 * live one of our protocol) from the ServerStatus samples; sets server_id
 * and server_ih. */
int fvc_choose_server(fvc_client *c, const char *wanted, int domain, double timeout, fv_error *err);

/* client_calls.c: writes request (already carrying seq) and waits for the
 * reply carrying seq on rd, resending on timeout. */
int fvc_call_reply(fvc_client *c, dds_entity_t w, const void *request, uint64_t seq, dds_entity_t rd,
                   const dds_topic_descriptor_t *desc, void *reply, const fvc_call *call_in, const char *what,
                   int *attempts, double *t_last, fv_error *err);
/* Fills c->last_loads with the next seq (client_calls.c); flow NULL: the
 * case's, else its alpha, speed, density and Mach (idl/flexvlm_flow_map.c). */
int fvc_fill_loads(fvc_client *c, uint64_t handle, int increment, int iteration, const double *xyz,
                   int n_values, const fv_flow *flow, fv_error *err);
/* The public fvc_flow as the library's fv_flow (sideslip and cd0 0: the
 * wire does not carry them); NULL for NULL, else lib. */
const fv_flow *fvc_flow_as_lib(const fvc_flow *f, fv_flow *lib);
/* fvc_request_loads with the library's flow (the fv_aero_fn adapter). */
int fvc_request_loads_lib(fvc_client *c, uint64_t handle, int increment, int iteration, const double *xyz,
                          int n_values, const fv_flow *flow, const fvc_call *call, fv_results *res,
                          fvc_loads_info *info, fv_error *err);
/* A loads reply into res and info (status, path, counters, timings). */
int fvc_loads_unpack(const flexvlm_LoadsReply *rep, fv_results *res, fvc_loads_info *info, fv_error *err);

/* client_pipeline.c: frees the replies of pipelined requests never received
 * (disconnect). */
void fvc_pending_free(fvc_client *c);

/* client_flutter.c: a received FlutterStatus as plain C, checked (sizes,
 * then fvc_flutter_check); *s holds the identity and what could be read
 * even when the sample is refused. */
int fvc_flutter_from_wire(const flexvlm_FlutterStatus *w, double source_time, fvc_flutter_status *s, fv_error *err);
/* client_monitor.c: a received IterationStatus as plain C (the monitor's
 * sample), FV_ERR_INVALID naming the field of one it must drop. */
int fvc_iteration_from_wire(const flexvlm_IterationStatus *s, double source_time, fvc_iteration_sample *o,
                            fv_error *err);

#endif
