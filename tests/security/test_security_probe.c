/* DDS Security of the wire contract, verified with real processes: a test
 * PKI is made with deploy/security/make-test-pki.sh, then every role runs as
 * its own process (tests/security/secprobe.c) with its own identity's
 * CYCLONEDDS_URI, against an echo server that counts requests per client id:
 *  - client1 (valid identity and permissions) completes N round trips;
 *  - rogue (its own CA), selfsigned (a self-signed certificate), revoked
 *    (genuine permissions, certificate on the CA's CRL) and forger (our CA, permissions signed by its own CA)
 *    do create participants and try to read client1's replies and send
 *    requests: they receive nothing, nobody matches their writers, and the
 *    server counts no request from them, while client1 is served;
 *  - client2 is refused a reader on client1's reply partition (and on the
 *    wildcard "flexvlm.client.*") though it reads server status, which
 *    shows it is authenticated and connected;
 *  - a permissions document with one byte changed after signing makes
 *    participant creation fail;
 *  - the monitor may read status but not write requests or status, nor read
 *    replies;
 *  - a participant without security sees nothing of the secure domain.
 * The same client/server pair without security gives the latency baseline,
 * printed (not asserted). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fvtest.h"
#include "secproc.h"

#define N_REQ 50
#define DOMAIN_SECURE "211"
#define DOMAIN_PLAIN "212"
#define ROGUE_ID "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
#define FORGER_ID "bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb"
#define PLAIN_ID "eeeeeeeeeeeeeeeeeeeeeeeeeeeeeeee"
#define SELF_ID "abababababababababababababababab"

static char work[1024], pki[1200];

static const char *path(char *buf, const char *a, const char *b)
{
    snprintf(buf, 2048, "%.1024s/%.400s%.400s", work, a, b ? b : "");
    return buf;
}

static const char *cfg(char *buf, const char *who)
{
    snprintf(buf, 2048, "%.1200s/%.400s/cyclonedds.xml", pki, who);
    return buf;
}

static int word_is(const char *file, const char *key, const char *want)
{
    char w[64];
    return sp_word(file, key, w, sizeof w) && strcmp(w, want) == 0;
}

static double zero_if_nan(double v) { return isnan(v) ? 0.0 : v; }

int main(void)
{
    /* one BLAS thread everywhere: 2 shared cores, and a server and an
     * in-process solve must use the same arithmetic to agree bit for bit */
    setenv("OPENBLAS_NUM_THREADS", "1", 1);
    unsetenv("FLEXVLM_SERVICE");  /* this test covers the default partition */
    const char *bin = getenv("FLEXVLM_BINARY_DIR");
    snprintf(work, sizeof work, "%.900s/tests/security/probe-work", bin ? bin : ".");
    sp_mkdirs(work);
    snprintf(pki, sizeof pki, "%.1100s/pki", work);
    int rc = sp_make_pki(pki, NULL);
    if (rc == 77) {
        printf("SKIP: DDS Security plugins not available\n");
        return 77;
    }
    FVT_CHECK(rc == 0);
    if (rc != 0)
        return fvt_finish("security_probe");
    /* idempotent: a second run keeps the CA and the identities */
    char before[2][8192], after[2][8192], p_ca[2048], p_id[2048];
    snprintf(p_ca, sizeof p_ca, "%.1200s/ca/identity_ca.pem", pki);
    snprintf(p_id, sizeof p_id, "%.1200s/client1/identity.pem", pki);
    FVT_CHECK(sp_read_file(p_ca, before[0], sizeof before[0]) == 0);
    FVT_CHECK(sp_read_file(p_id, before[1], sizeof before[1]) == 0);
    FVT_CHECK(sp_make_pki(pki, NULL) == 0);
    FVT_CHECK(sp_read_file(p_ca, after[0], sizeof after[0]) == 0 && strcmp(before[0], after[0]) == 0);
    FVT_CHECK(sp_read_file(p_id, after[1], sizeof after[1]) == 0 && strcmp(before[1], after[1]) == 0);

    char c1[64], c2[64], b1[2048], b2[2048], f_srv[2048], f_c1[2048], f_rogue[2048], f_forger[2048],
        f_c2[2048], f_tamp[2048], f_self[2048], f_mon[2048], f_plain[2048], f_psrv[2048], f_pcli[2048];
    snprintf(b1, sizeof b1, "%s/client1/client_id", pki);
    snprintf(b2, sizeof b2, "%s/client2/client_id", pki);
    FVT_CHECK(sp_read_file(b1, c1, sizeof c1) == 0 && strlen(c1) == 32);
    FVT_CHECK(sp_read_file(b2, c2, sizeof c2) == 0 && strlen(c2) == 32);
    path(f_srv, "server.out", NULL);
    path(f_c1, "client1.out", NULL);
    path(f_rogue, "rogue.out", NULL);
    path(f_forger, "forger.out", NULL);
    path(f_self, "selfsigned.out", NULL);
    char f_rev[2048], rv[64], b3[2048];
    path(f_rev, "revoked.out", NULL);
    snprintf(b3, sizeof b3, "%.1200s/revoked/client_id", pki);
    FVT_CHECK(sp_read_file(b3, rv, sizeof rv) == 0 && strlen(rv) == 32);
    path(f_c2, "client2.out", NULL);
    path(f_tamp, "tampered.out", NULL);
    path(f_mon, "monitor.out", NULL);
    path(f_plain, "unsecured.out", NULL);
    path(f_psrv, "plain-server.out", NULL);
    path(f_pcli, "plain-client.out", NULL);

    /* Can this installation load the plugins at all? */
    char *a_part[] = { FV_SECPROBE, "participant", DOMAIN_SECURE, NULL };
    char f_part[2048];
    path(f_part, "participant.out", NULL);
    rc = sp_run(cfg(b1, "server"), f_part, a_part, 30);
    if (rc != 0 && sp_wait_for_line(f_part, "participant", 0.1) && !word_is(f_part, "participant", "ok")) {
        char msg[4096];
        sp_read_file(f_part, msg, sizeof msg);
        if (strstr(msg, "Could not load")) {
            printf("SKIP: DDS Security plugins cannot be loaded:\n%s\n", msg);
            return 77;
        }
    }
    FVT_CHECK(rc == 0);

    char *a_srv[] = { FV_SECPROBE, "server", DOMAIN_SECURE, "60", NULL };
    pid_t srv = sp_spawn(cfg(b1, "server"), f_srv, a_srv);
    FVT_CHECK(sp_wait_for_line(f_srv, "ready", 30));

    char *a_rogue[] = { FV_SECPROBE, "snoop", DOMAIN_SECURE, c1, ROGUE_ID, "4", NULL };
    char *a_forger[] = { FV_SECPROBE, "snoop", DOMAIN_SECURE, c1, FORGER_ID, "4", NULL };
    char *a_self[] = { FV_SECPROBE, "snoop", DOMAIN_SECURE, c1, SELF_ID, "4", NULL };
    char *a_c2[] = { FV_SECPROBE, "snoop", DOMAIN_SECURE, c1, c2, "4", "30", NULL };
    char *a_c1[] = { FV_SECPROBE, "client", DOMAIN_SECURE, c1, "50", "20", NULL };
    char *a_plain[] = { FV_SECPROBE, "client", DOMAIN_SECURE, PLAIN_ID, "1", "3", NULL };
    pid_t p_rogue = sp_spawn(cfg(b1, "rogue"), f_rogue, a_rogue);
    pid_t p_forger = sp_spawn(cfg(b1, "forger"), f_forger, a_forger);
    pid_t p_self = sp_spawn(cfg(b1, "selfsigned"), f_self, a_self);
    /* revoked: genuine permissions for its own partition, revoked certificate */
    char *a_rev[] = { FV_SECPROBE, "snoop", DOMAIN_SECURE, rv, rv, "4", NULL };
    pid_t p_rev = sp_spawn(cfg(b1, "revoked"), f_rev, a_rev);
    pid_t p_c2 = sp_spawn(cfg(b1, "client2"), f_c2, a_c2);
    char loopback[2048];
    snprintf(loopback, sizeof loopback, "%.1900s/deploy/dds/loopback.xml", sp_source_dir());
    pid_t p_plain = sp_spawn(loopback, f_plain, a_plain);
    /* client1 runs while the attackers are active */
    int rc_c1 = sp_run(cfg(b1, "client1"), f_c1, a_c1, 40);
    int rc_rogue = sp_wait(p_rogue, 30), rc_forger = sp_wait(p_forger, 30), rc_c2 = sp_wait(p_c2, 30);
    int rc_self = sp_wait(p_self, 30), rc_rev = sp_wait(p_rev, 30);
    int rc_plain = sp_wait(p_plain, 30);

    char *a_tamp[] = { FV_SECPROBE, "participant", DOMAIN_SECURE, NULL };
    int rc_tamp = sp_run(cfg(b1, "tampered"), f_tamp, a_tamp, 30);
    char *a_mon[] = { FV_SECPROBE, "monitor", DOMAIN_SECURE, "20", NULL };
    int rc_mon = sp_run(cfg(b1, "monitor"), f_mon, a_mon, 30);
    int rc_srv = sp_stop(srv, 20);

    /* client1: served completely and correctly */
    FVT_CHECK(rc_c1 == 0);
    FVT_NEAR(sp_value(f_c1, "replies"), N_REQ, 0);
    FVT_NEAR(sp_value(f_c1, "wrong"), 0, 0);
    /* server: every request of client1, none of the attackers */
    FVT_CHECK(rc_srv == 0);
    char key[128];
    snprintf(key, sizeof key, "requests %s", c1);
    FVT_NEAR(sp_value(f_srv, key), N_REQ, 0);
    snprintf(key, sizeof key, "requests %s", ROGUE_ID);
    FVT_NEAR(zero_if_nan(sp_value(f_srv, key)), 0, 0);
    snprintf(key, sizeof key, "requests %s", FORGER_ID);
    FVT_NEAR(zero_if_nan(sp_value(f_srv, key)), 0, 0);
    snprintf(key, sizeof key, "requests %s", SELF_ID);
    FVT_NEAR(zero_if_nan(sp_value(f_srv, key)), 0, 0);
    snprintf(key, sizeof key, "requests %s", rv);
    FVT_NEAR(zero_if_nan(sp_value(f_srv, key)), 0, 0);
    FVT_NEAR(sp_value(f_srv, "reply_errors"), 0, 0);
    /* rogue, selfsigned and forger: their participant and endpoints exist (the attack
     * was made), yet nothing reaches them and nobody reads what they write */
    const char *att[4] = { f_rogue, f_forger, f_self, f_rev };
    int att_rc[4] = { rc_rogue, rc_forger, rc_self, rc_rev };
    for (int i = 0; i < 4; i++) {
        FVT_CHECK(att_rc[i] == 0);
        FVT_CHECK(word_is(att[i], "participant", "ok"));
        FVT_CHECK(word_is(att[i], "snoop_reader", "ok"));
        FVT_CHECK(word_is(att[i], "request_writer", "ok"));
        FVT_CHECK(sp_value(att[i], "written") > 10);
        FVT_NEAR(sp_value(att[i], "received"), 0, 0);
        FVT_NEAR(sp_value(att[i], "status_seen"), 0, 0);
        FVT_NEAR(sp_value(att[i], "writer_matched"), 0, 0);
    }
    /* client2: authenticated (sees server status, its requests match) but
     * refused on client1's partition and on the wildcard */
    FVT_CHECK(rc_c2 == 0);
    FVT_CHECK(word_is(f_c2, "snoop_reader", "refused"));
    FVT_CHECK(word_is(f_c2, "wildcard_reader", "refused"));
    FVT_CHECK(word_is(f_c2, "status_reader", "ok"));
    FVT_CHECK(sp_value(f_c2, "status_seen") >= 1);
    FVT_NEAR(sp_value(f_c2, "writer_matched"), 1, 0);
    FVT_NEAR(sp_value(f_c2, "received"), 0, 0);
    /* tampered permissions: no participant */
    FVT_CHECK(rc_tamp == 3);
    FVT_CHECK(word_is(f_tamp, "participant", "refused"));
    /* monitor: status only */
    FVT_CHECK(rc_mon == 0);
    FVT_CHECK(word_is(f_mon, "status_reader", "ok"));
    FVT_CHECK(word_is(f_mon, "iteration_reader", "ok"));
    FVT_CHECK(sp_value(f_mon, "status_seen") >= 1);
    FVT_CHECK(word_is(f_mon, "request_writer", "refused"));
    FVT_CHECK(word_is(f_mon, "status_writer", "refused"));
    FVT_CHECK(word_is(f_mon, "reply_reader", "refused"));
    /* a participant without security never reaches the secure server (it
     * may meet unsecured participants of other tests, so only the server's
     * count and the absence of a reply are asserted) */
    FVT_CHECK(rc_plain != 0);
    FVT_NEAR(zero_if_nan(sp_value(f_plain, "replies")), 0, 0);
    snprintf(key, sizeof key, "requests %s", PLAIN_ID);
    FVT_NEAR(zero_if_nan(sp_value(f_srv, key)), 0, 0);

    /* Baseline without security (printed, not asserted). */
    char *a_psrv[] = { FV_SECPROBE, "server", DOMAIN_PLAIN, "60", NULL };
    char *a_pcli[] = { FV_SECPROBE, "client", DOMAIN_PLAIN, c1, "50", "20", NULL };
    pid_t psrv = sp_spawn(loopback, f_psrv, a_psrv);
    FVT_CHECK(sp_wait_for_line(f_psrv, "ready", 30));
    int rc_pcli = sp_run(loopback, f_pcli, a_pcli, 40);
    sp_stop(psrv, 20);
    FVT_CHECK(rc_pcli == 0);
    printf("secure  : handshake+match %.1f ms, round trip median %.1f us, p90 %.1f us (%d requests)\n",
           sp_value(f_c1, "handshake_ms"), sp_value(f_c1, "rtt_median_us"), sp_value(f_c1, "rtt_p90_us"), N_REQ);
    printf("unsecure: discovery+match %.1f ms, round trip median %.1f us, p90 %.1f us (%d requests)\n",
           sp_value(f_pcli, "handshake_ms"), sp_value(f_pcli, "rtt_median_us"), sp_value(f_pcli, "rtt_p90_us"), N_REQ);
    if (fvt_failures)
        sp_dump_dir(work, ".out");
    return fvt_finish("security_probe");
}
