/* Network namespaces for the multi-host tests: n namespaces (2 or 3), each
 * with one address in 198.51.100.0/24 (documentation range), joined
 * point-to-point by veth pairs (2) or through a bridge in the first
 * namespace (3), and one Cyclone DDS config per namespace generated from
 * deploy/dds/multihost-template.xml (interface = that namespace's link,
 * multicast off, peers = every address). The namespaces are deleted by
 * fvns_cleanup, also at exit and on SIGTERM/SIGINT once fvns_setup ran. */
#ifndef FVS_TEST_NETNS_H
#define FVS_TEST_NETNS_H

#define FVNS_SKIP 77
#define FVNS_MAX 3

typedef struct {
    int n;
    char ns[FVNS_MAX][32];     /* namespace names */
    char iface[FVNS_MAX][32];  /* the link DDS uses in each namespace (<= 15 chars) */
    char addr[FVNS_MAX][16];   /* 198.51.100.(i+1) */
    char cfg[FVNS_MAX][64];    /* generated Cyclone config file */
    char uri[FVNS_MAX][96];    /* "CYCLONEDDS_URI=file://<cfg>" for env(1) */
} fvns_net;

/* 1 if `ip netns add` is permitted here (else the caller skips, exit 77). */
int fvns_permitted(void);
/* Creates n namespaces named <tag>_<i>_<pid>, links and configs; 1 on
 * success. Registers the cleanup (atexit, SIGTERM, SIGINT) before creating
 * anything, so a failure half-way still deletes what was made. */
int fvns_setup(fvns_net *net, const char *tag, int n);
/* Kills what still runs in the namespaces, deletes them (their links go
 * with them) and the configs. */
void fvns_cleanup(void);
/* 1 if none of this process's namespaces is listed any more. */
int fvns_gone(void);

#endif
