/* A hello flood (issue 10): one participant writes 3000 ClientHellos with
 * fresh random ids addressed to the server (more than --max-clients 3 can
 * take) and 1000 protocol-999 hellos in the service partition. Before the
 * fix every hello made a client record, a publisher and four reply writers
 * before max_clients was checked, and the rejected records stayed. Now the
 * limits are checked first, a rejected client gets a one-writer record that
 * is reaped after 10 s, at most 64 exist, and the rest are dropped. Asserted:
 * the server's resident memory grows by less than 40 MB, a client connected
 * before the flood keeps getting answers within 2 s, ServerStatus counts at
 * most max_clients clients, and once the flooder is gone a new client is
 * accepted again. */
#include "driver.h"
#include "fvtest.h"
#include "flexvlm_wire.h"
#include "flexvlm/clock.h"

#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/random.h>
#include <time.h>

static long rss_kb(pid_t pid)
{
    char path[64], line[256];
    snprintf(path, sizeof path, "/proc/%ld/status", (long)pid);
    FILE *f = fopen(path, "r");
    long kb = -1;
    while (f && fgets(line, sizeof line, f))
        if (!strncmp(line, "VmRSS:", 6))
            kb = atol(line + 6);
    if (f)
        fclose(f);
    return kb;
}

static dds_entity_t hello_writer(dds_entity_t pp, const char *partition)
{
    dds_qos_t *q = fvw_qos_presence();
    dds_entity_t t = dds_create_topic(pp, &flexvlm_ClientHello_desc, FVW_TOPIC_HELLO, q, NULL);
    dds_entity_t pub = fvw_publisher(pp, partition);
    dds_entity_t w = dds_create_writer(pub, t, q, NULL);
    dds_delete_qos(q);
    return w;
}

static void flood(dds_entity_t w, int n, unsigned version)
{
    for (int i = 0; i < n; i++) {
        flexvlm_ClientHello h;
        memset(&h, 0, sizeof h);
        if (getrandom(h.client_id, 16, 0) != 16)
            h.client_id[0] = (uint8_t)i;
        h.protocol_version = version;
        h.name = "flood";
        h.pid = i;
        h.session = (unsigned long long)i + 1;
        dds_write(w, &h);
    }
}

static double timed_loads(fvc_client *c, uint64_t handle, int k)
{
    fvc_call call = {.timeout = 10.0, .retries = 0};
    fv_results res;
    memset(&res, 0, sizeof res);
    fv_error err;
    double t0 = fv_monotonic_seconds();
    int rc = fvc_request_loads(c, handle, 1, k, NULL, 0, NULL, &call, &res, NULL, &err);
    fv_results_free(&res);
    return rc == FV_OK ? fv_monotonic_seconds() - t0 : -1;
}

int main(void)
{
    fvp_test_env(82);
    char path[1024];
    fvp_example("ae249_4x10.json", path, sizeof path);
    char *json = fvt_read_file(path);
    const char *extra[] = {"--max-clients", "3", NULL};
    fvp_child srv;
    FVT_CHECK(json && fvd_start_server(&srv, "flood", extra));
    fvc_client *c = fvd_connect("before", 20.0);
    FVT_CHECK(c != NULL);
    fvc_case_info ci;
    fv_error err;
    fvc_call call = {.timeout = 10.0, .retries = 0};
    FVT_CHECK(c && fvc_open_case(c, json, &call, &ci, &err) == FV_OK);
    FVT_CHECK(timed_loads(c, ci.handle, 0) >= 0);
    long rss0 = rss_kb(srv.pid);

    dds_domainid_t dom;
    FVT_CHECK(fvw_domain_id(-1, NULL, &dom, &err) == FV_OK);
    dds_entity_t pp = dds_create_participant(dom, NULL, NULL);
    char part[FVW_PARTITION_LEN];
    fvw_server_partition("flood", part);
    dds_entity_t w_addr = hello_writer(pp, part), w_legacy = hello_writer(pp, fvw_service());
    FVT_CHECK(pp > 0 && w_addr > 0 && w_legacy > 0);
    double t0 = fv_monotonic_seconds();
    flood(w_addr, 3000, flexvlm_PROTOCOL_VERSION);
    flood(w_legacy, 1000, 999);
    double worst = 0;
    for (int k = 1; k <= 20; k++) {
        double t = timed_loads(c, ci.handle, k);
        FVT_CHECK(t >= 0);
        if (t > worst)
            worst = t;
        dds_sleepfor(DDS_MSECS(100));
    }
    long rss1 = rss_kb(srv.pid);
    fvc_server_info st;
    FVT_CHECK(fvc_server_status(c, &st, 1, 5.0, &err) == FV_OK);
    printf("flood of 4000 hellos (%.1f s): server RSS %ld -> %ld kB (+%.1f MB), clients %d (max_clients 3), "
           "worst latency of the client connected before %.1f ms\n",
           fv_monotonic_seconds() - t0, rss0, rss1, (rss1 - rss0) / 1024.0, st.clients, 1e3 * worst);
    FVT_CHECK(rss1 - rss0 < 40 * 1024);
    FVT_CHECK(st.clients <= 3);
    FVT_CHECK(worst < 2.0);

    dds_delete(pp);  /* the flooder goes: its accepted clients are freed */
    FVT_CHECK(fvd_wait_status(c, 1, 1, 20.0, &st));
    fvc_client *after = fvd_connect("after", 20.0);
    printf("after the flood: clients %d, a new client %s\n", st.clients, after ? "accepted" : "REFUSED");
    FVT_CHECK(after != NULL);
    fvc_disconnect(after);
    fvc_case_info_free(&ci);
    fvc_disconnect(c);
    FVT_CHECK(fvd_stop_server(&srv) == 0);
    free(json);
    return fvt_finish("server hello flood");
}
