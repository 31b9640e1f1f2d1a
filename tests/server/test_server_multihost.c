/* Multi-host integration test on one machine: two network namespaces joined
 * by a veth pair (198.51.100.1/24 and 198.51.100.2/24, documentation range),
 * each with its own Cyclone DDS config generated from
 * deploy/dds/multihost-template.xml (interface = its veth, multicast off,
 * peers = both addresses). The server runs in one namespace, clients in the
 * other: a small case and a 2000-panel case complete their requests with
 * bitwise in-process agreement. The namespaces are deleted at the end, also
 * when a step fails; where `ip netns add` is not permitted the test prints a
 * visible SKIP and exits 77 (ctest SKIP_RETURN_CODE). */
#include "driver.h"
#include "fvtest.h"

#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define SKIP_CODE 77

static char ns_a[32], ns_b[32], veth_a[16], veth_b[16];
static int created = 0;

static int sh(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int sh(const char *fmt, ...)
{
    char cmd[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    int rc = system(cmd);
    if (rc != 0)
        fprintf(stderr, "command failed (%d): %s\n", rc, cmd);
    return rc;
}

static void cleanup(void)
{
    if (!created)
        return;
    created = 0;
    /* Deleting a namespace deletes its end of the veth pair and the peer. */
    sh("ip netns del %s 2>/dev/null; ip netns del %s 2>/dev/null; true", ns_a, ns_b);
}

static void on_signal(int sig)
{
    cleanup();
    signal(sig, SIG_DFL);
    raise(sig);
}

/* Config for one side from the template: its interface, both peers. */
static int write_config(const char *tmpl_path, const char *iface, const char *out)
{
    FILE *f = fopen(tmpl_path, "rb");
    if (!f)
        return 0;
    static char t[16384], o[20000];
    size_t n = fread(t, 1, sizeof t - 1, f);
    fclose(f);
    t[n] = '\0';
    const char *peers = "<Peer address=\"198.51.100.1\"/><Peer address=\"198.51.100.2\"/>";
    size_t k = 0;
    for (const char *p = t; *p && k < sizeof o - 200;) {
        if (!strncmp(p, "@INTERFACE@", 11)) {
            k += (size_t)snprintf(o + k, sizeof o - k, "%s", iface);
            p += 11;
        } else if (!strncmp(p, "@PEERS@", 7)) {
            k += (size_t)snprintf(o + k, sizeof o - k, "%s", peers);
            p += 7;
        } else {
            o[k++] = *p++;
        }
    }
    o[k] = '\0';
    f = fopen(out, "wb");
    if (!f)
        return 0;
    fputs(o, f);
    fclose(f);
    return 1;
}

int main(void)
{
    fvp_test_env(76);
    long pid = (long)getpid();
    snprintf(ns_a, sizeof ns_a, "fvs_mh_a_%ld", pid);
    snprintf(ns_b, sizeof ns_b, "fvs_mh_b_%ld", pid);
    snprintf(veth_a, sizeof veth_a, "fvsa%ld", pid % 100000);
    snprintf(veth_b, sizeof veth_b, "fvsb%ld", pid % 100000);
    if (system("ip netns add fvs_mh_probe_$$ >/dev/null 2>&1 && ip netns del fvs_mh_probe_$$") != 0) {
        printf("SKIP: `ip netns add` is not permitted here (needs root / CAP_SYS_ADMIN); multi-host test skipped\n");
        return SKIP_CODE;
    }
    atexit(cleanup);
    signal(SIGTERM, on_signal);
    signal(SIGINT, on_signal);
    created = 1;
    int ok = sh("ip netns add %s", ns_a) == 0 && sh("ip netns add %s", ns_b) == 0 &&
             sh("ip link add %s type veth peer name %s", veth_a, veth_b) == 0 &&
             sh("ip link set %s netns %s", veth_a, ns_a) == 0 && sh("ip link set %s netns %s", veth_b, ns_b) == 0 &&
             sh("ip -n %s addr add 198.51.100.1/24 dev %s", ns_a, veth_a) == 0 &&
             sh("ip -n %s addr add 198.51.100.2/24 dev %s", ns_b, veth_b) == 0 &&
             sh("ip -n %s link set lo up && ip -n %s link set %s up", ns_a, ns_a, veth_a) == 0 &&
             sh("ip -n %s link set lo up && ip -n %s link set %s up", ns_b, ns_b, veth_b) == 0;
    FVT_CHECK(ok);
    char tmpl[1024], cfg_a[256], cfg_b[256], uri_a[300], uri_b[300];
    fvt_source_path("deploy/dds/multihost-template.xml", tmpl, sizeof tmpl);
    snprintf(cfg_a, sizeof cfg_a, "/tmp/fvs_mh_%ld_a.xml", pid);
    snprintf(cfg_b, sizeof cfg_b, "/tmp/fvs_mh_%ld_b.xml", pid);
    snprintf(uri_a, sizeof uri_a, "CYCLONEDDS_URI=file://%s", cfg_a);
    snprintf(uri_b, sizeof uri_b, "CYCLONEDDS_URI=file://%s", cfg_b);
    ok = ok && write_config(tmpl, veth_a, cfg_a) && write_config(tmpl, veth_b, cfg_b);
    FVT_CHECK(ok);
    if (ok) {
        const char *srv_argv[] = { "/usr/bin/env", uri_a, "ip", "netns", "exec", ns_a, fvp_server_exe(),
                                   "--id", "test-multihost", "--workers", "2", NULL };
        fvp_child srv;
        FVT_CHECK(fvp_spawn(&srv, (char *const *)srv_argv, 0));
        char path[1024];
        fvp_example("ae249_6x20.json", path, sizeof path);
        const char *c1[] = { "/usr/bin/env", uri_b, "ip", "netns", "exec", ns_b, fvp_client_exe(),
                             "interleave", path, "MH1", "6", NULL };
        const char *c2[] = { "/usr/bin/env", uri_b, "ip", "netns", "exec", ns_b, fvp_client_exe(),
                             "generated", "8", "250", "MH2", "4", NULL };
        fvp_child a, b;
        FVT_CHECK(fvp_spawn(&a, (char *const *)c1, 0));
        FVT_CHECK(fvp_spawn(&b, (char *const *)c2, 0));
        int ra = fvp_wait(&a, 240.0), rb = fvp_wait(&b, 240.0);
        printf("client across the veth (120 panels): exit %d; (2000 panels): exit %d\n", ra, rb);
        FVT_CHECK(ra == 0);
        FVT_CHECK(rb == 0);
        int rs = fvd_stop_server(&srv);
        printf("server (namespace %s) exit status %d\n", ns_a, rs);
        FVT_CHECK(rs == 0);
    }
    cleanup();
    unlink(cfg_a);
    unlink(cfg_b);
    char check[128];
    snprintf(check, sizeof check, "ip netns list | grep -q '_%ld\\b'", pid);
    FVT_CHECK(system(check) != 0);  /* namespaces gone */
    return fvt_finish("server multi-host");
}
