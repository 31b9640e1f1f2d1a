/* What an eavesdropper on the network sees: the test captures every UDP
 * packet on the loopback interface (AF_PACKET, needs CAP_NET_RAW; skipped
 * visibly without it) while a probe server publishes its status, whose key
 * is a unique marker string, to an authorised reader. Packets are kept only
 * if their UDP port belongs to the test's DDS domain (RTPS port mapping
 * 7400 + 250 domain + offset), so other tests' traffic on lo does not count.
 *  - without security (baseline, proves the capture works): the marker and
 *    the topic names appear in plaintext;
 *  - with the test governance (data and discovery ENCRYPT): the marker
 *    appears in no packet and topic names in none but the authentication
 *    handshake, which by design of DDS Security carries the (signed, not
 *    secret) permissions document in the clear; the reader did receive the
 *    status samples. */
#define _DEFAULT_SOURCE
#include <arpa/inet.h>
#include <errno.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include "fvtest.h"
#include "secproc.h"
#include "flexvlm/clock.h"

#define DOMAIN_SECURE 216
#define DOMAIN_PLAIN 217

typedef struct {
    long packets, bytes, marker_hits, topic_hits, handshake_topic_hits;
    long handshake_fragments; /* handshake packets naming topics without the permissions markers */
    char first_leak[160];     /* submessages of the first packet counted in topic_hits */
} capture;

static int open_capture(void)
{
    int fd = socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd < 0)
        return -1;
    struct sockaddr_ll sll;
    memset(&sll, 0, sizeof sll);
    sll.sll_family = AF_PACKET;
    sll.sll_protocol = htons(ETH_P_ALL);
    sll.sll_ifindex = (int)if_nametoindex("lo");
    /* a big buffer: a slow (sanitized, loaded) test must not drop packets */
    int sz = 16 << 20;
    if (setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &sz, sizeof sz) != 0)
        setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &sz, sizeof sz);
    if (sll.sll_ifindex == 0 || bind(fd, (struct sockaddr *)&sll, sizeof sll) != 0) {
        close(fd);
        return -1;
    }
    return fd;
}

static int contains(const unsigned char *p, size_t n, const char *s)
{
    size_t k = strlen(s);
    for (size_t i = 0; i + k <= n; i++)
        if (memcmp(p + i, s, k) == 0)
            return 1;
    return 0;
}

/* A packet of the authentication handshake: an RTPS message with a DATA or
 * DATA_FRAG submessage of the ParticipantStatelessMessage writer (entity id
 * 00 02 01 c3). Matching the permissions document's text instead missed
 * the fragments of it (Cyclone fragments samples at 1344 bytes) that name
 * topics but neither "<permissions>" nor "dds.perm": resent handshakes on
 * a loaded machine made them count as leaked topic names. */
static int is_handshake(const unsigned char *p, size_t n)
{
    static const unsigned char stateless_writer[4] = { 0x00, 0x02, 0x01, 0xc3 };
    if (n < 20 || memcmp(p, "RTPS", 4) != 0)
        return 0;
    for (size_t off = 20; off + 4 <= n;) {
        unsigned id = p[off], little = p[off + 1] & 1u;
        size_t len = little ? (size_t)p[off + 2] | (size_t)p[off + 3] << 8 : (size_t)p[off + 2] << 8 | p[off + 3];
        /* DATA 0x15, DATA_FRAG 0x16: extraFlags, octetsToInlineQos, readerId, writerId */
        if ((id == 0x15 || id == 0x16) && off + 16 <= n && memcmp(p + off + 12, stateless_writer, 4) == 0)
            return 1;
        if (len == 0)
            break;  /* the last submessage runs to the end of the message */
        off += 4 + len;
    }
    return 0;
}

/* "id:writerId" of each submessage, so that a failure says which writer
 * sent topic names in the clear. */
static void describe(const unsigned char *p, size_t n, char *out, size_t cap)
{
    size_t used = (size_t)snprintf(out, cap, "%zu bytes:", n);
    if (n < 20 || memcmp(p, "RTPS", 4) != 0) {
        snprintf(out + used, cap - used, " not RTPS");
        return;
    }
    for (size_t off = 20; off + 4 <= n && used + 24 < cap;) {
        unsigned id = p[off], little = p[off + 1] & 1u;
        size_t len = little ? (size_t)p[off + 2] | (size_t)p[off + 3] << 8 : (size_t)p[off + 2] << 8 | p[off + 3];
        if ((id == 0x15 || id == 0x16) && off + 16 <= n)
            used += (size_t)snprintf(out + used, cap - used, " %02x:%02x%02x%02x%02x", id, p[off + 12], p[off + 13],
                                     p[off + 14], p[off + 15]);
        else
            used += (size_t)snprintf(out + used, cap - used, " %02x", id);
        if (len == 0)
            break;
        off += 4 + len;
    }
}

/* Reads packets for secs, counting those of the domain's port range. */
static void sniff(int fd, int domain, const char *marker, double secs, capture *cap)
{
    unsigned lo = 7400u + 250u * (unsigned)domain, hi = lo + 249u;
    unsigned char buf[70000];
    double t_end = fv_monotonic_seconds() + secs;
    while (fv_monotonic_seconds() < t_end) {
        struct pollfd pfd = { fd, POLLIN, 0 };
        if (poll(&pfd, 1, 50) <= 0)
            continue;
        ssize_t n = recv(fd, buf, sizeof buf, 0);
        if (n < 14 + 20 + 8)
            continue;
        const unsigned char *ip = buf + 14;  /* lo carries a zeroed Ethernet header */
        if (buf[12] != 0x08 || buf[13] != 0x00 || (ip[0] >> 4) != 4 || ip[9] != 17)
            continue;
        size_t ihl = (size_t)(ip[0] & 15) * 4;
        if ((size_t)n < 14 + ihl + 8)
            continue;
        const unsigned char *udp = ip + ihl;
        unsigned sport = (unsigned)udp[0] << 8 | udp[1], dport = (unsigned)udp[2] << 8 | udp[3];
        if (!((dport >= lo && dport <= hi) || (sport >= lo && sport <= hi)))
            continue;
        const unsigned char *pl = udp + 8;
        size_t len = (size_t)n - (size_t)(pl - buf);
        cap->packets++;
        cap->bytes += (long)len;
        cap->marker_hits += contains(pl, len, marker);
        /* The authentication handshake (ParticipantStatelessMessage, clear
         * by design of DDS Security) carries the identity certificate and
         * the signed permissions document, which names the topics. */
        if (contains(pl, len, "flexvlm_")) {
            int text = contains(pl, len, "<permissions>") || contains(pl, len, "dds.perm");
            if (is_handshake(pl, len) || text) {
                cap->handshake_topic_hits++;
                cap->handshake_fragments += !text;
            } else if (cap->topic_hits++ == 0) {
                describe(pl, len, cap->first_leak, sizeof cap->first_leak);
            }
        }
    }
}

/* Server + a status reader for secs while capturing. */
static int run_case(int fd, const char *server_cfg, const char *reader_cfg, int domain, const char *marker,
                    const char *tag, const char *work, capture *cap, double *status_seen)
{
    char f_srv[2048], f_rd[2048], dom[16], env_marker[128];
    snprintf(f_srv, sizeof f_srv, "%.1024s/%s-server.out", work, tag);
    snprintf(f_rd, sizeof f_rd, "%.1024s/%s-reader.out", work, tag);
    snprintf(dom, sizeof dom, "%d", domain);
    snprintf(env_marker, sizeof env_marker, "SECPROBE_MARKER=%s", marker);
    char *a_srv[] = { FV_SECPROBE, "server", dom, "30", NULL };
    char *e_srv[] = { env_marker, NULL };
    char *a_rd[] = { FV_SECPROBE, "monitor", dom, "4", NULL };
    memset(cap, 0, sizeof *cap);
    pid_t srv = sp_spawn_env(server_cfg, f_srv, a_srv, e_srv);
    pid_t rd = sp_spawn(reader_cfg, f_rd, a_rd);
    sniff(fd, domain, marker, 4.0, cap);
    int rc = sp_wait(rd, 30);
    sp_stop(srv, 30);
    *status_seen = sp_value(f_rd, "status_seen");
    return rc;
}

int main(void)
{
    setenv("OPENBLAS_NUM_THREADS", "1", 1);
    unsetenv("FLEXVLM_SERVICE");
    int fd = open_capture();
    if (fd < 0) {
        printf("SKIP: cannot capture on lo (AF_PACKET: %s; needs CAP_NET_RAW)\n", strerror(errno));
        return 77;
    }
    const char *bin = getenv("FLEXVLM_BINARY_DIR");
    char work[1024], pki[1200];
    snprintf(work, sizeof work, "%.900s/tests/security/wire-work", bin ? bin : ".");
    sp_mkdirs(work);
    snprintf(pki, sizeof pki, "%.1100s/pki", work);
    int rc = sp_make_pki(pki, NULL);
    if (rc == 77) {
        close(fd);
        printf("SKIP: DDS Security plugins not available\n");
        return 77;
    }
    FVT_CHECK(rc == 0);
    char marker[64], loopback[2048], c_srv[2048], c_mon[2048];
    unsigned char rnd[8];
    FILE *ur = fopen("/dev/urandom", "rb");
    if (!ur || fread(rnd, 1, sizeof rnd, ur) != sizeof rnd)
        memset(rnd, 0x5a, sizeof rnd);
    if (ur)
        fclose(ur);
    snprintf(marker, sizeof marker, "fvsec-marker-%02x%02x%02x%02x%02x%02x%02x%02x", rnd[0], rnd[1], rnd[2],
             rnd[3], rnd[4], rnd[5], rnd[6], rnd[7]);
    snprintf(loopback, sizeof loopback, "%.1900s/deploy/dds/loopback.xml", sp_source_dir());
    snprintf(c_srv, sizeof c_srv, "%.1200s/server/cyclonedds.xml", pki);
    snprintf(c_mon, sizeof c_mon, "%.1200s/monitor/cyclonedds.xml", pki);

    capture plain, secure;
    double seen_plain = 0, seen_secure = 0;
    int rc_p = run_case(fd, loopback, loopback, DOMAIN_PLAIN, marker, "plain", work, &plain, &seen_plain);
    int rc_s = run_case(fd, c_srv, c_mon, DOMAIN_SECURE, marker, "secure", work, &secure, &seen_secure);
    close(fd);

    printf("unsecured: %ld packets, %ld bytes; marker in %ld, topic names in %ld; reader got %.0f status samples\n",
           plain.packets, plain.bytes, plain.marker_hits, plain.topic_hits, seen_plain);
    printf("secure   : %ld packets, %ld bytes; marker in %ld, topic names in %ld (+ %ld handshakes carrying the "
           "permissions document, %ld of them fragments without its markers); reader got %.0f status samples\n",
           secure.packets, secure.bytes, secure.marker_hits, secure.topic_hits, secure.handshake_topic_hits,
           secure.handshake_fragments,
           seen_secure);
    /* the capture works: in the clear, both are visible */
    FVT_CHECK(rc_p == 0);
    FVT_CHECK(seen_plain >= 1);
    FVT_CHECK(plain.marker_hits >= 1);
    FVT_CHECK(plain.topic_hits >= 1);
    /* with security, the data flowed but nothing readable was on the wire */
    FVT_CHECK(rc_s == 0);
    FVT_CHECK(seen_secure >= 1);
    FVT_CHECK(secure.packets >= 10);
    FVT_NEAR(secure.marker_hits, 0, 0);
    if (secure.topic_hits)
        printf("first packet with topic names in the secure run (submessage id:writer entity id): %s\n",
               secure.first_leak);
    FVT_NEAR(secure.topic_hits, 0, 0);
    if (fvt_failures)
        sp_dump_dir(work, ".out");
    return fvt_finish("security_wire");
}
