/* Namespace setup shared by the multi-host tests (see netns.h). Shells out
 * to ip(8): the tests need root anyway, and ip is what an operator would
 * use to reproduce a failing step by hand. */
#include "netns.h"
#include "fvtest.h"

#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The one set of namespaces of this process, for the atexit/signal path. */
static fvns_net *active;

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

void fvns_cleanup(void)
{
    fvns_net *net = active;
    if (!net)
        return;
    active = NULL;
    /* Deleting a namespace deletes the links in it and their veth peers.
     * Processes still inside (a test stopped half-way, e.g. by the ctest
     * timeout) would keep it alive unnamed: they are this test's children,
     * stopped first. */
    for (int i = 0; i < net->n; i++) {
        sh("ip netns pids %s 2>/dev/null | xargs -r kill -KILL 2>/dev/null; true", net->ns[i]);
        sh("ip netns del %s 2>/dev/null; true", net->ns[i]);
        unlink(net->cfg[i]);
    }
}

static void on_signal(int sig)
{
    fvns_cleanup();
    signal(sig, SIG_DFL);
    raise(sig);
}

int fvns_permitted(void)
{
    return system("ip netns add fvs_ns_probe_$$ >/dev/null 2>&1 && ip netns del fvs_ns_probe_$$") == 0;
}

int fvns_gone(void)
{
    char check[128];
    snprintf(check, sizeof check, "ip netns list | grep -q '_%ld\\b'", (long)getpid());
    return system(check) != 0;
}

/* Config for one namespace from the template: its interface, all peers. */
static int write_config(const fvns_net *net, const char *tmpl_path, int i)
{
    FILE *f = fopen(tmpl_path, "rb");
    if (!f)
        return 0;
    static char t[16384], o[20000];
    size_t n = fread(t, 1, sizeof t - 1, f);
    fclose(f);
    t[n] = '\0';
    char peers[256] = "";
    for (int j = 0; j < net->n; j++) {
        size_t l = strlen(peers);
        snprintf(peers + l, sizeof peers - l, "<Peer address=\"%s\"/>", net->addr[j]);
    }
    size_t k = 0;
    for (const char *p = t; *p && k < sizeof o - 300;) {
        if (!strncmp(p, "@INTERFACE@", 11)) {
            k += (size_t)snprintf(o + k, sizeof o - k, "%s", net->iface[i]);
            p += 11;
        } else if (!strncmp(p, "@PEERS@", 7)) {
            k += (size_t)snprintf(o + k, sizeof o - k, "%s", peers);
            p += 7;
        } else {
            o[k++] = *p++;
        }
    }
    o[k] = '\0';
    f = fopen(net->cfg[i], "wb");
    if (!f)
        return 0;
    int ok = fputs(o, f) >= 0;
    return fclose(f) == 0 && ok;
}

/* Links: with 2 namespaces one veth pair, each end carrying the address;
 * with 3 a bridge in namespace 0 (holding address .1) and a veth from each
 * other namespace into it. */
static int make_links(fvns_net *net, const char *tag)
{
    unsigned pid = (unsigned)getpid() % 100000u;
    const char *a = net->ns[0];
    int ok = 1;
    if (net->n == 2) {
        snprintf(net->iface[0], sizeof net->iface[0], "fv%sa%u", tag, pid);
        snprintf(net->iface[1], sizeof net->iface[1], "fv%sb%u", tag, pid);
        ok = sh("ip link add %s type veth peer name %s", net->iface[0], net->iface[1]) == 0 &&
             sh("ip link set %s netns %s", net->iface[0], a) == 0 &&
             sh("ip link set %s netns %s", net->iface[1], net->ns[1]) == 0;
    } else {
        snprintf(net->iface[0], sizeof net->iface[0], "fv%sbr%u", tag, pid);
        ok = sh("ip -n %s link add %s type bridge", a, net->iface[0]) == 0 &&
             sh("ip -n %s link set %s up", a, net->iface[0]) == 0;
        for (int i = 1; ok && i < net->n; i++) {
            char port[32];
            snprintf(port, sizeof port, "fv%sp%d%u", tag, i, pid);
            snprintf(net->iface[i], sizeof net->iface[i], "fv%s%d%u", tag, i, pid);
            ok = sh("ip link add %s type veth peer name %s", port, net->iface[i]) == 0 &&
                 sh("ip link set %s netns %s", port, a) == 0 &&
                 sh("ip link set %s netns %s", net->iface[i], net->ns[i]) == 0 &&
                 sh("ip -n %s link set %s master %s up", a, port, net->iface[0]) == 0;
        }
    }
    for (int i = 0; ok && i < net->n; i++)
        ok = sh("ip -n %s addr add %s/24 dev %s", net->ns[i], net->addr[i], net->iface[i]) == 0 &&
             sh("ip -n %s link set lo up && ip -n %s link set %s up", net->ns[i], net->ns[i], net->iface[i]) == 0;
    return ok;
}

int fvns_setup(fvns_net *net, const char *tag, int n)
{
    if (n < 2 || n > FVNS_MAX || strlen(tag) > 3)
        return 0;
    memset(net, 0, sizeof *net);
    net->n = n;
    long pid = (long)getpid();
    for (int i = 0; i < n; i++) {
        snprintf(net->ns[i], sizeof net->ns[i], "fvs_%s_%d_%ld", tag, i, pid);
        snprintf(net->addr[i], sizeof net->addr[i], "198.51.100.%d", i + 1);
        snprintf(net->cfg[i], sizeof net->cfg[i], "/tmp/fvs_%s_%ld_%d.xml", tag, pid, i);
        snprintf(net->uri[i], sizeof net->uri[i], "CYCLONEDDS_URI=file://%s", net->cfg[i]);
    }
    active = net;
    atexit(fvns_cleanup);
    signal(SIGTERM, on_signal);
    signal(SIGINT, on_signal);
    int ok = 1;
    for (int i = 0; ok && i < n; i++)
        ok = sh("ip netns add %s", net->ns[i]) == 0;
    ok = ok && make_links(net, tag);
    char tmpl[1024];
    fvt_source_path("deploy/dds/multihost-template.xml", tmpl, sizeof tmpl);
    for (int i = 0; ok && i < n; i++)
        ok = write_config(net, tmpl, i);
    return ok;
}
