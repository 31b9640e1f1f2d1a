/* The bottom of the client library: the helpers every other client_*.c
 * file uses (a DDS failure as an fv_error, a server error reply as an
 * fv_code, waiting for one sample, the call defaults, wire text made
 * safe; LoadsReply -> fv_results is the results map of idl/ itself). They call nothing else of the library, so the other
 * files call down into this one and never back into each other in a circle. */
#include "client_internal.h"
#include "flexvlm/clock.h"

#include <stdio.h>
#include <string.h>

int fvc_dds_fail(fv_error *err, dds_return_t rc, const char *what)
{
    return fv_fail(err, FV_ERR_EXTERNAL, "dds: %s: %s", what, dds_strretcode(rc));
}

int fvc_status_error(int status, const char *msg, const char *what, fv_error *err)
{
    return fv_fail(err, status > 0 && status < 100 ? status : FV_ERR_INVALID, "%s: server error %d: %s", what,
                   status, msg ? msg : "");
}

void fvc_call_defaults(const fvc_call *in, fvc_call *out)
{
    out->timeout = in && in->timeout > 0 ? in->timeout : 30.0;
    out->retries = in && in->retries >= 0 ? in->retries : 2;
    if (!in)
        out->retries = 2;
}

int fvc_wait_sample(fvc_client *c, dds_entity_t rd, const dds_topic_descriptor_t *desc, void *out,
                    int (*accept)(const void *sample, void *arg), void *arg, double timeout)
{
    dds_entity_t ws = 0, cond = 0;
    for (int i = 0; i < c->n_wait; i++)
        if (c->wait_rd[i] == rd)
            ws = c->wait_ws[i];
    if (!ws) {
        cond = dds_create_readcondition(rd, DDS_ANY_STATE);
        if (cond < 0)
            return FV_ERR_EXTERNAL;
        ws = c->ws;
        dds_waitset_attach(ws, cond, 0);
    }
    double deadline = fv_monotonic_seconds() + timeout;
    int rc = FV_ERR_IO;
    for (;;) {
        void *buf[1] = { out };
        dds_sample_info_t info;
        dds_return_t n = dds_take(rd, buf, &info, 1, 1);
        if (n > 0) {
            if (info.valid_data && accept(out, arg)) {
                rc = FV_OK;
                break;
            }
            dds_sample_free(out, desc, DDS_FREE_CONTENTS);
            memset(out, 0, desc->m_size);
            continue;
        }
        double left = deadline - fv_monotonic_seconds();
        if (left <= 0)
            break;
        dds_waitset_wait(ws, NULL, 0, (dds_duration_t)(left * 1e9));
    }
    if (cond) {
        dds_waitset_detach(ws, cond);
        dds_delete(cond);
    }
    return rc;
}

void fvc_copy_wire_text(char *dst, size_t n, const char *src)
{
    snprintf(dst, n, "%s", src ? src : "");
    /* Any participant can write the monitor topics: a name with an escape
     * sequence or a newline would rewrite the operator's terminal or split
     * a CSV row. */
    for (char *p = dst; *p; p++)
        if ((unsigned char)*p < 0x20 || *p == 0x7f)
            *p = '?';
}
