/* secprobe: a minimal participant of the flexvlm wire contract, used by the
 * DDS Security tests to probe what each identity can and cannot do. It speaks
 * the real topics (idl/flexvlm.idl, names and QoS from flexvlm_wire.h) so the
 * permissions under test are exactly those the server and clients need, but
 * it does no aerodynamics: the "server" role echoes every LoadsRequest as a
 * LoadsReply in the requester's partition (CL = 2 seq) and counts requests
 * per client id, which is how the tests prove that a request from an
 * unauthorised participant never arrived. Each role prints "key value"
 * lines on stdout for the test driver to parse. Shared topics are in the
 * service partition (FLEXVLM_SERVICE, default partition if unset), as for
 * the server. The security configuration
 * comes only from CYCLONEDDS_URI: this program has no security code at all,
 * as the real server and clients have none. */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <dds/dds.h>
#include "flexvlm_types.h"
#include "flexvlm_wire.h"
#include "flexvlm/clock.h"

#define MAX_CLIENTS 16

static volatile sig_atomic_t stop_flag = 0;
static void on_signal(int sig) { (void)sig; stop_flag = 1; }

static int parse_id(const char *hex, uint8_t id[16])
{
    if (strlen(hex) != 32)
        return -1;
    for (int i = 0; i < 16; i++) {
        unsigned v;
        if (sscanf(hex + 2 * i, "%2x", &v) != 1)
            return -1;
        id[i] = (uint8_t)v;
    }
    return 0;
}

static dds_entity_t make_participant(int domain)
{
    dds_entity_t pp = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
    if (pp < 0)
        printf("participant refused %s\n", dds_strretcode(pp));
    else
        printf("participant ok\n");
    fflush(stdout);
    return pp;
}

static dds_entity_t make_reader(dds_entity_t pp, const dds_topic_descriptor_t *desc, const char *name,
                                const char *partition, dds_qos_t *qos, const char *label)
{
    dds_entity_t tp = dds_create_topic(pp, desc, name, NULL, NULL);
    dds_entity_t rd = tp;
    if (tp >= 0) {
        dds_entity_t sub = fvw_subscriber(pp, partition);
        rd = sub < 0 ? sub : dds_create_reader(sub, tp, qos, NULL);
    }
    dds_delete_qos(qos);
    printf("%s %s\n", label, rd < 0 ? "refused" : "ok");
    fflush(stdout);
    return rd;
}

static dds_entity_t make_writer(dds_entity_t pp, const dds_topic_descriptor_t *desc, const char *name,
                                const char *partition, dds_qos_t *qos, const char *label)
{
    dds_entity_t tp = dds_create_topic(pp, desc, name, NULL, NULL);
    dds_entity_t wr = tp;
    if (tp >= 0) {
        dds_entity_t pub = fvw_publisher(pp, partition);
        wr = pub < 0 ? pub : dds_create_writer(pub, tp, qos, NULL);
    }
    dds_delete_qos(qos);
    printf("%s %s\n", label, wr < 0 ? "refused" : "ok");
    fflush(stdout);
    return wr;
}

/* ---- server: echo requests, count them per client id ---- */
struct client_slot {
    uint8_t id[16];
    dds_entity_t writer;
    long requests;
};

/* Requests are addressed to one server of the pool (its partition,
 * docs/SERVER.md); the probe server calls itself "probe". */
static const char *request_partition(void)
{
    static char part[FVW_PARTITION_LEN];
    fvw_server_partition("probe", part);
    return part;
}

static int run_server(int domain, double secs)
{
    dds_entity_t pp = make_participant(domain);
    if (pp < 0)
        return 3;
    dds_entity_t rd = make_reader(pp, &flexvlm_LoadsRequest_desc, FVW_TOPIC_LOADS, request_partition(), fvw_qos_request(), "request_reader");
    dds_entity_t st = make_writer(pp, &flexvlm_ServerStatus_desc, FVW_TOPIC_STATUS, fvw_service(), fvw_qos_presence(), "status_writer");
    dds_entity_t reply_topic = dds_create_topic(pp, &flexvlm_LoadsReply_desc, FVW_TOPIC_LOADS_REPLY, NULL, NULL);
    if (rd < 0 || st < 0 || reply_topic < 0) {
        dds_delete(pp);
        return 4;
    }
    struct client_slot slots[MAX_CLIENTS];
    int nslots = 0;
    long total = 0, unmatched_replies = 0;
    flexvlm_ServerStatus status;
    memset(&status, 0, sizeof status);
    /* SECPROBE_MARKER: a unique server id the wire test looks for in the
     * captured packets (plaintext without security, absent with it) */
    const char *marker = getenv("SECPROBE_MARKER");
    status.server_id = marker && *marker ? (char *)marker : "secprobe";
    status.version = "secprobe";
    status.protocol_version = flexvlm_PROTOCOL_VERSION;
    dds_entity_t ws = dds_create_waitset(pp);
    dds_entity_t rc = dds_create_readcondition(rd, DDS_ANY_STATE);
    dds_waitset_attach(ws, rc, 0);
    printf("ready 1\n");
    fflush(stdout);
    double t0 = fv_monotonic_seconds(), last_status = -1.0;
    while (!stop_flag && fv_monotonic_seconds() - t0 < secs) {
        if (fv_monotonic_seconds() - last_status > 0.5) {
            status.requests = (unsigned long long)total;
            status.uptime = fv_monotonic_seconds() - t0;
            dds_write(st, &status);
            last_status = fv_monotonic_seconds();
        }
        dds_waitset_wait(ws, NULL, 0, DDS_MSECS(100));
        void *buf[8] = { NULL };
        dds_sample_info_t info[8];
        int n = dds_take(rd, buf, info, 8, 8);
        for (int i = 0; i < n; i++) {
            if (!info[i].valid_data)
                continue;
            const flexvlm_LoadsRequest *rq = buf[i];
            int k;
            for (k = 0; k < nslots; k++)
                if (memcmp(slots[k].id, rq->client_id, 16) == 0)
                    break;
            if (k == nslots) {
                if (nslots == MAX_CLIENTS)
                    continue;
                char part[FVW_PARTITION_LEN];
                memcpy(slots[k].id, rq->client_id, 16);
                fvw_client_partition(rq->client_id, part);
                dds_entity_t pub = fvw_publisher(pp, part);
                dds_qos_t *q = fvw_qos_reply();
                slots[k].writer = pub < 0 ? pub : dds_create_writer(pub, reply_topic, q, NULL);
                dds_delete_qos(q);
                slots[k].requests = 0;
                nslots++;
            }
            slots[k].requests++;
            total++;
            flexvlm_LoadsReply rp;
            memset(&rp, 0, sizeof rp);
            memcpy(rp.client_id, rq->client_id, 16);
            rp.seq = rq->seq;
            rp.case_handle = rq->case_handle;
            rp.increment = rq->increment;
            rp.iteration = rq->iteration;
            rp.message = "echo";
            rp.CL = 2.0 * (double)rq->seq;
            if (slots[k].writer < 0 || dds_write(slots[k].writer, &rp) < 0)
                unmatched_replies++;
        }
        if (n > 0)
            dds_return_loan(rd, buf, n);
    }
    for (int k = 0; k < nslots; k++) {
        char hex[33];
        fvw_id_hex(slots[k].id, hex);
        printf("requests %s %ld\n", hex, slots[k].requests);
    }
    printf("total %ld\nreply_errors %ld\n", total, unmatched_replies);
    fflush(stdout);
    dds_delete(pp);
    return 0;
}

/* ---- client: N request/reply round trips in its own partition ---- */
static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int wait_matched(dds_entity_t wr, dds_entity_t rd, double timeout)
{
    double t0 = fv_monotonic_seconds();
    while (fv_monotonic_seconds() - t0 < timeout) {
        dds_publication_matched_status_t pm;
        dds_subscription_matched_status_t sm;
        if (dds_get_publication_matched_status(wr, &pm) == 0 && pm.current_count > 0 &&
            (rd == 0 || (dds_get_subscription_matched_status(rd, &sm) == 0 && sm.current_count > 0)))
            return 1;
        dds_sleepfor(DDS_MSECS(2));
    }
    return 0;
}

static int run_client(int domain, const char *hex, int n, double timeout)
{
    uint8_t id[16];
    char part[FVW_PARTITION_LEN];
    if (parse_id(hex, id) != 0) {
        fprintf(stderr, "secprobe: bad client id %s\n", hex);
        return 2;
    }
    fvw_client_partition(id, part);
    double t0 = fv_monotonic_seconds();
    dds_entity_t pp = make_participant(domain);
    if (pp < 0)
        return 3;
    dds_entity_t wr = make_writer(pp, &flexvlm_LoadsRequest_desc, FVW_TOPIC_LOADS, request_partition(), fvw_qos_request(), "request_writer");
    dds_entity_t rd = make_reader(pp, &flexvlm_LoadsReply_desc, FVW_TOPIC_LOADS_REPLY, part, fvw_qos_reply(), "reply_reader");
    if (wr < 0 || rd < 0) {
        dds_delete(pp);
        return 4;
    }
    /* The server's reply writer appears only after the first request, so the
     * handshake time is taken on the request path. */
    if (!wait_matched(wr, 0, timeout)) {
        printf("matched 0\n");
        dds_delete(pp);
        return 5;
    }
    printf("matched 1\nhandshake_ms %.1f\n", 1e3 * (fv_monotonic_seconds() - t0));
    fflush(stdout);
    double *rtt = calloc((size_t)n, sizeof *rtt);
    int got = 0, wrong = 0;
    dds_entity_t ws = dds_create_waitset(pp);
    dds_entity_t rc = dds_create_readcondition(rd, DDS_ANY_STATE);
    dds_waitset_attach(ws, rc, 0);
    for (int s = 1; s <= n && !stop_flag; s++) {
        flexvlm_LoadsRequest rq;
        memset(&rq, 0, sizeof rq);
        memcpy(rq.client_id, id, 16);
        rq.seq = (uint64_t)s;
        rq.increment = 1;
        rq.iteration = s;
        double ts = fv_monotonic_seconds();
        if (dds_write(wr, &rq) < 0)
            break;
        int done = 0;
        while (!done && fv_monotonic_seconds() - ts < timeout) {
            dds_waitset_wait(ws, NULL, 0, DDS_MSECS(50));
            void *buf[4] = { NULL };
            dds_sample_info_t info[4];
            int m = dds_take(rd, buf, info, 4, 4);
            for (int i = 0; i < m; i++) {
                const flexvlm_LoadsReply *rp = buf[i];
                if (!info[i].valid_data)
                    continue;
                if (memcmp(rp->client_id, id, 16) != 0 || rp->CL != 2.0 * (double)rp->seq)
                    wrong++;
                else if (rp->seq == (uint64_t)s)
                    done = 1;
            }
            if (m > 0)
                dds_return_loan(rd, buf, m);
        }
        if (!done)
            break;
        rtt[got++] = fv_monotonic_seconds() - ts;
    }
    printf("replies %d\nwrong %d\n", got, wrong);
    if (got > 0) {
        qsort(rtt, (size_t)got, sizeof *rtt, cmp_double);
        printf("rtt_median_us %.1f\nrtt_p90_us %.1f\nrtt_max_us %.1f\n", 1e6 * rtt[got / 2],
               1e6 * rtt[(got * 9) / 10 < got ? (got * 9) / 10 : got - 1], 1e6 * rtt[got - 1]);
    }
    fflush(stdout);
    free(rtt);
    dds_delete(pp);
    return got == n ? 0 : 6;
}

/* ---- snoop: read another client's replies, write requests as WRITE_HEX ---- */
/* Runs at least secs; then stops once it saw server status and a matched
 * request writer, or at max_secs (an authorised peer under load may need
 * longer than secs to finish its handshake). */
static int run_snoop(int domain, const char *read_hex, const char *write_hex, double secs, double max_secs)
{
    uint8_t rid[16], wid[16];
    char part[FVW_PARTITION_LEN];
    if (parse_id(read_hex, rid) != 0 || parse_id(write_hex, wid) != 0)
        return 2;
    fvw_client_partition(rid, part);
    dds_entity_t pp = make_participant(domain);
    if (pp < 0)
        return 3;
    dds_entity_t rd = make_reader(pp, &flexvlm_LoadsReply_desc, FVW_TOPIC_LOADS_REPLY, part, fvw_qos_reply(), "snoop_reader");
    char wild[FVW_PARTITION_LEN];
    snprintf(wild, sizeof wild, "%s.client.*", fvw_service() ? fvw_service() : "flexvlm");
    dds_entity_t rd_all = make_reader(pp, &flexvlm_LoadsReply_desc, FVW_TOPIC_LOADS_REPLY, wild, fvw_qos_reply(), "wildcard_reader");
    dds_entity_t wr = make_writer(pp, &flexvlm_LoadsRequest_desc, FVW_TOPIC_LOADS, request_partition(), fvw_qos_request(), "request_writer");
    dds_entity_t st = make_reader(pp, &flexvlm_ServerStatus_desc, FVW_TOPIC_STATUS, fvw_service(), fvw_qos_presence(), "status_reader");
    long received = 0, status_seen = 0, written = 0, wmatched = 0;
    double t0 = fv_monotonic_seconds();
    /* SECPROBE_SEQ0: first sequence number written (the id-spoofing
     * experiment of docs/SECURITY.md pre-empts a victim's future seqs) */
    const char *seq0 = getenv("SECPROBE_SEQ0");
    uint64_t seq = seq0 && *seq0 ? strtoull(seq0, NULL, 10) : 1000;
    for (;;) {
        double t = fv_monotonic_seconds() - t0;
        if (stop_flag || t >= max_secs)
            break;
        if (t >= secs && (max_secs <= secs || (status_seen > 0 && wmatched > 0)))
            break;
        if (wr >= 0) {
            flexvlm_LoadsRequest rq;
            memset(&rq, 0, sizeof rq);
            memcpy(rq.client_id, wid, 16);
            rq.seq = seq++;
            if (dds_write(wr, &rq) == 0)
                written++;
            dds_publication_matched_status_t pm;
            if (dds_get_publication_matched_status(wr, &pm) == 0 && pm.current_count > wmatched)
                wmatched = pm.current_count;
        }
        dds_entity_t rds[3] = { rd, rd_all, st };
        for (int r = 0; r < 3; r++) {
            if (rds[r] < 0)
                continue;
            void *buf[8] = { NULL };
            dds_sample_info_t info[8];
            int m = dds_take(rds[r], buf, info, 8, 8);
            for (int i = 0; i < m; i++)
                if (info[i].valid_data)
                    *(r < 2 ? &received : &status_seen) += 1;
            if (m > 0)
                dds_return_loan(rds[r], buf, m);
        }
        dds_sleepfor(DDS_MSECS(50));
    }
    printf("received %ld\nstatus_seen %ld\nwritten %ld\nwriter_matched %ld\n", received, status_seen, written, wmatched);
    fflush(stdout);
    dds_delete(pp);
    return 0;
}

/* ---- monitor: may read status only ---- */
static int run_monitor(int domain, double secs)
{
    dds_entity_t pp = make_participant(domain);
    if (pp < 0)
        return 3;
    dds_entity_t st = make_reader(pp, &flexvlm_ServerStatus_desc, FVW_TOPIC_STATUS, fvw_service(), fvw_qos_presence(), "status_reader");
    dds_entity_t it = make_reader(pp, &flexvlm_IterationStatus_desc, FVW_TOPIC_ITERATION, fvw_service(), fvw_qos_iteration(), "iteration_reader");
    dds_entity_t wr = make_writer(pp, &flexvlm_LoadsRequest_desc, FVW_TOPIC_LOADS, request_partition(), fvw_qos_request(), "request_writer");
    dds_entity_t sw = make_writer(pp, &flexvlm_ServerStatus_desc, FVW_TOPIC_STATUS, fvw_service(), fvw_qos_presence(), "status_writer");
    char part[FVW_PARTITION_LEN];
    uint8_t zero[16] = { 0 };
    fvw_client_partition(zero, part);
    dds_entity_t rr = make_reader(pp, &flexvlm_LoadsReply_desc, FVW_TOPIC_LOADS_REPLY, part, fvw_qos_reply(), "reply_reader");
    (void)it; (void)wr; (void)sw; (void)rr;
    long seen = 0;
    double t0 = fv_monotonic_seconds();
    while (st >= 0 && !stop_flag && fv_monotonic_seconds() - t0 < secs && seen < 3) {
        void *buf[4] = { NULL };
        dds_sample_info_t info[4];
        int m = dds_take(st, buf, info, 4, 4);
        for (int i = 0; i < m; i++)
            if (info[i].valid_data)
                seen++;
        if (m > 0)
            dds_return_loan(st, buf, m);
        dds_sleepfor(DDS_MSECS(50));
    }
    printf("status_seen %ld\n", seen);
    fflush(stdout);
    dds_delete(pp);
    return 0;
}

int main(int argc, char **argv)
{
    signal(SIGTERM, on_signal);
    signal(SIGINT, on_signal);
    setvbuf(stdout, NULL, _IOLBF, 0);
    if (argc >= 3 && strcmp(argv[1], "participant") == 0) {
        dds_entity_t pp = make_participant(atoi(argv[2]));
        if (pp < 0)
            return 3;
        dds_delete(pp);
        return 0;
    }
    if (argc >= 4 && strcmp(argv[1], "server") == 0)
        return run_server(atoi(argv[2]), atof(argv[3]));
    if (argc >= 6 && strcmp(argv[1], "client") == 0)
        return run_client(atoi(argv[2]), argv[3], atoi(argv[4]), atof(argv[5]));
    if (argc >= 6 && strcmp(argv[1], "snoop") == 0)
        return run_snoop(atoi(argv[2]), argv[3], argv[4], atof(argv[5]), argc > 6 ? atof(argv[6]) : atof(argv[5]));
    if (argc >= 4 && strcmp(argv[1], "monitor") == 0)
        return run_monitor(atoi(argv[2]), atof(argv[3]));
    fprintf(stderr,
            "usage: secprobe participant DOMAIN\n"
            "       secprobe server DOMAIN SECS\n"
            "       secprobe client DOMAIN HEXID N TIMEOUT\n"
            "       secprobe snoop DOMAIN READ_HEXID WRITE_HEXID SECS [MAX_SECS]\n"
            "       secprobe monitor DOMAIN SECS\n");
    return 2;
}
