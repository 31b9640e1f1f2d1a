/* Hostile names and limits (issue 23, items 1, 3 and the server side of 8),
 * with a real flexvlm-server and real clients over DDS.
 *
 * Service isolation: FLEXVLM_SERVICE='*' (and '?', '[a]', '\', a control
 * character, 200 characters) stops the server with status 2 naming the
 * variable, as --service, the config key and --id already did; a client
 * library connection and a monitor with it are refused naming it too, before
 * any DDS entity exists; FLEXVLM_SERVER='*' likewise. A ServerStatus from a
 * rogue participant announcing server id "*" is not in the pool: the client
 * never addresses it (its hello would have gone to every server). Before the
 * fix the server ran with '*' and served the clients of every service.
 *
 * Limits that overflow: --max-message-kb 1e30, --cache-mb 1e300, the same
 * config keys and --max-request-rate 1e300 are refused (status 2, by name)
 * instead of converting to "0 bytes"; a server at the largest values allowed
 * still serves a case (before the fix 1e300 MB refused every case).
 *
 * NUL bytes in the config: "server_id": "a\u0000b" and "log_level":
 * "info\u0000zz" are refused naming the key (before: a server called "a"). */
#include "driver.h"
#include "flexvlm_monitor.h"
#include "flexvlm_wire.h"
#include "fvtest.h"
#include "flexvlm/clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* The server started with FLEXVLM_SERVICE = bad exits 2 naming it. */
static void server_refuses_service(const char *label, const char *bad)
{
    char *saved = strdup(getenv("FLEXVLM_SERVICE"));
    setenv("FLEXVLM_SERVICE", bad, 1);
    fvd_expect_refused(label, NULL, "--id STAR", "FLEXVLM_SERVICE: ");
    setenv("FLEXVLM_SERVICE", saved, 1);
    free(saved);
}

/* A client and a monitor with FLEXVLM_SERVICE = bad are refused at once. */
static void clients_refuse_service(const char *bad)
{
    char *saved = strdup(getenv("FLEXVLM_SERVICE"));
    setenv("FLEXVLM_SERVICE", bad, 1);
    fvc_options o;
    fvc_options_init(&o);
    o.name = "star";
    o.connect_timeout = 5.0;
    fvc_client *c = NULL;
    fv_error err;
    fv_error_clear(&err);
    double t0 = fv_monotonic_seconds();
    int rc = fvc_connect(&o, &c, &err);
    double dt = fv_monotonic_seconds() - t0;
    printf("client with FLEXVLM_SERVICE=%s: rc %d in %.3f s: %s\n", bad[0] >= 0x20 ? bad : "(control)", rc, dt,
           err.msg);
    FVT_CHECK(rc == FV_ERR_INVALID && c == NULL);
    FVT_CHECK(strstr(err.msg, "FLEXVLM_SERVICE") != NULL);
    fvc_disconnect(c);
    fvc_monitor *m = NULL;
    fv_error_clear(&err);
    rc = fvc_monitor_create(-1, &m, &err);
    printf("monitor with it: rc %d: %s\n", rc, err.msg);
    FVT_CHECK(rc == FV_ERR_INVALID && m == NULL && strstr(err.msg, "FLEXVLM_SERVICE") != NULL);
    fvc_monitor_destroy(m);
    /* A program that does not check still does not join every partition. */
    FVT_CHECK(fvw_service() != NULL && strcmp(fvw_service(), FVW_INVALID_SERVICE) == 0);
    setenv("FLEXVLM_SERVICE", saved, 1);
    free(saved);
}

/* A rogue participant announcing a ServerStatus with server_id "*" in our
 * service partition, beside a real server: it is never chosen. */
static void rogue_status_ignored(void)
{
    dds_domainid_t dom;
    fv_error err;
    FVT_CHECK(fvw_domain_id(-1, "domain", &dom, &err) == FV_OK);
    dds_entity_t pp = dds_create_participant(dom, NULL, NULL);
    FVT_CHECK(pp > 0);
    dds_qos_t *q = fvw_qos_presence();
    dds_entity_t t = dds_create_topic(pp, &flexvlm_ServerStatus_desc, FVW_TOPIC_STATUS, q, NULL);
    dds_entity_t w = dds_create_writer(fvw_publisher(pp, fvw_service()), t, q, NULL);
    dds_delete_qos(q);
    FVT_CHECK(t > 0 && w > 0);
    flexvlm_ServerStatus st;
    memset(&st, 0, sizeof st);
    st.server_id = "*";
    st.version = "rogue";
    st.protocol_version = flexvlm_PROTOCOL_VERSION;
    st.workers = 64;
    FVT_CHECK(dds_write(w, &st) == DDS_RETCODE_OK);
    dds_sleepfor(DDS_MSECS(300));
    /* The real server has 0 clients like the rogue: before the fix each
     * connect chose between the two at random. */
    int chose_real = 0;
    for (int i = 0; i < 6; i++) {
        fvc_client *c = fvd_connect("pick", 20.0);
        FVT_CHECK(c != NULL);
        if (!c)
            continue;
        chose_real += strcmp(fvc_server_id(c), "strict") == 0;
        fvc_server_info pool[8];
        int n = 0;
        FVT_CHECK(fvc_pool_list(c, pool, 8, &n) == FV_OK);
        for (int k = 0; k < n; k++)
            FVT_CHECK(strcmp(pool[k].server_id, "*") != 0);
        fvc_disconnect(c);
    }
    printf("rogue ServerStatus \"*\": 6 of 6 connects must choose the real server: %d\n", chose_real);
    FVT_CHECK(chose_real == 6);
    dds_delete(pp);
}

/* The largest allowed byte limits convert exactly and a case is served. */
static void largest_limits_serve(void)
{
    const char *extra[] = { "--max-message-kb", "4503599627370496", "--cache-mb", "4398046511104", NULL };
    fvp_child srv;
    FVT_CHECK(fvd_start_server(&srv, "strict", extra));
    fvc_client *c = fvd_connect("big-limits", 30.0);
    FVT_CHECK(c != NULL);
    if (c) {
        char path[512];
        char *json = fvt_read_file(fvp_example("ae249_4x10.json", path, sizeof path));
        FVT_CHECK(json != NULL);
        fvc_case_info ci;
        fv_error err;
        int rc = json ? fvc_open_case(c, json, NULL, &ci, &err) : 1;
        printf("open at --max-message-kb 2^52 --cache-mb 2^42: rc %d%s%s\n", rc, rc ? ": " : "", rc ? err.msg : "");
        FVT_CHECK(rc == FV_OK);
        if (!rc) {
            fv_results r;
            memset(&r, 0, sizeof r);
            FVT_CHECK(fvc_request_loads(c, ci.handle, 1, 1, NULL, 0, NULL, NULL, &r, NULL, &err) == FV_OK);
            printf("  CL %.6f\n", r.CL);
            FVT_CHECK(r.CL > 0.5 && r.CL < 1.0);
            fv_results_free(&r);
            fvc_case_info_free(&ci);
        }
        fvc_server_info st;
        FVT_CHECK(fvc_server_status(c, &st, 1, 5.0, &err) == FV_OK);
        FVT_CHECK(st.cache_budget == 4398046511104ULL * 1048576ULL);
        free(json);
        rogue_status_ignored();
        fvc_disconnect(c);
    }
    FVT_CHECK(fvd_stop_server(&srv) == 0);
}

int main(void)
{
    fvp_test_env(173);
    /* 1. Every way of naming a service or server. */
    server_refuses_service("FLEXVLM_SERVICE=*", "*");
    server_refuses_service("FLEXVLM_SERVICE=a?", "a?");
    server_refuses_service("FLEXVLM_SERVICE=[ab]", "[ab]");
    server_refuses_service("FLEXVLM_SERVICE=a\\b", "a\\b");
    server_refuses_service("FLEXVLM_SERVICE=^A", "a\001b");
    char longname[201];
    memset(longname, 'x', 200);
    longname[200] = '\0';
    server_refuses_service("FLEXVLM_SERVICE=200 x", longname);
    clients_refuse_service("*");
    clients_refuse_service("svc]");
    clients_refuse_service(longname);
    fvd_expect_refused("--service 'a]'", NULL, "--service 'a]'", "--service: character 1 (']'");
    fvd_expect_refused("service a[b", "{ \"service\": \"a[b\" }", NULL, "config.service: character 1 ('['");
    fvd_expect_refused("--id x?", NULL, "--id 'x?'", "--id: character 1 ('?'");
    fvd_expect_refused("server_id 200 chars", NULL, "--id xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"
                       "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx",
                       "--id: longer than 127 characters");
    setenv("FLEXVLM_SERVER", "*", 1);
    fvc_options o;
    fvc_options_init(&o);
    fvc_client *c = NULL;
    fv_error err;
    int rc = fvc_connect(&o, &c, &err);
    printf("client with FLEXVLM_SERVER=*: rc %d: %s\n", rc, err.msg);
    FVT_CHECK(rc == FV_ERR_INVALID && strstr(err.msg, "FLEXVLM_SERVER:") != NULL);
    unsetenv("FLEXVLM_SERVER");

    /* 3. Limits beyond what a byte count holds. */
    fvd_expect_refused("--max-message-kb 1e30", NULL, "--max-message-kb 1e30", "--max-message-kb: 1e+30 is out of range");
    fvd_expect_refused("--cache-mb 1e300", NULL, "--cache-mb 1e300", "--cache-mb: 1e+300 is out of range");
    fvd_expect_refused("--cache-mb 2^42+1", NULL, "--cache-mb 4398046511105", "--cache-mb: 4.39805e+12 is out of range");
    fvd_expect_refused("max_message_kb 1e30", "{ \"limits\": { \"max_message_kb\": 1e30 } }", NULL,
                       "config.limits.max_message_kb: 1e+30 is out of range");
    fvd_expect_refused("cache_budget_mb 1e300", "{ \"cache_budget_mb\": 1e300 }", NULL,
                       "config.cache_budget_mb: 1e+300 is out of range");
    fvd_expect_refused("--max-request-rate 1e300", NULL, "--max-request-rate 1e300",
                       "--max-request-rate: 1e+300 is out of range");
    fvd_expect_refused("max_panels 1e30", "{ \"limits\": { \"max_panels\": 1e30 } }", NULL,
                       "config.limits.max_panels: 1e+30 is too large");
    fvd_expect_refused("--max-clients 1e9", NULL, "--max-clients 1000000000", "--max-clients: 1000000000 is out of range");

    /* 8 (server side). NUL bytes in the config's strings. */
    fvd_expect_refused("server_id a\\0b", "{ \"server_id\": \"a\\u0000b\" }", NULL, "config.server_id");
    fvd_expect_refused("log_level info\\0zz", "{ \"log_level\": \"info\\u0000zz\" }", NULL, "config.log_level");
    fvd_expect_refused("service x\\0*", "{ \"service\": \"x\\u0000*\" }", NULL, "config.service");
    fvd_expect_refused("log_level infox", "{ \"log_level\": \"infox\" }", NULL, "config.log_level");

    largest_limits_serve();
    return fvt_finish("server strict names and limits");
}
