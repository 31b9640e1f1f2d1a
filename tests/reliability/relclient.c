/* fvrel_client: a client process of the reliability tests, driven by the
 * test drivers through its command line.
 *
 *   load TAG SEED NC NS N [CHECK [LATFILE]]  open an NC x NS plate, N loads requests with
 *       changing geometry (every 4th repeats the nodes, every 4th a flow-only
 *       change, the rest new deformations from rel_deform(k, SEED)); with
 *       CHECK (default 1) every reply is compared bit for bit with an
 *       in-process fv_solver given the same sequence. Prints "started" after
 *       the first reply, then one line
 *       "done N BAD p50 p90 p99 max wall_s" (latencies in ms, BAD = replies
 *       that failed or differed); LATFILE gets every round trip in ms, one
 *       a line. Exit 0 when BAD is 0.
 *   stall NC NS N  open a plate, then write N loads requests straight to the
 *       request writer WITHOUT ever taking a reply (pipelined, seqs in order),
 *       print "sent" and stop itself with SIGSTOP (frozen: its DDS stack does
 *       not acknowledge either), until the driver kills it.
 * Exit status: 0 all checks passed, 1 a check failed, 2 could not run. */
#include "client_internal.h"
#include "fvtest.h"
#include "relcommon.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static fvc_client *connect_as(const char *name)
{
    fvc_options o;
    fvc_options_init(&o);
    o.name = name;
    o.connect_timeout = 60;
    fvc_client *c = NULL;
    fv_error err;
    if (fvc_connect(&o, &c, &err)) {
        fprintf(stderr, "[%s] connect: %s\n", name, err.msg);
        return NULL;
    }
    return c;
}

static void write_latencies(const char *path, const double *lat, int n)
{
    FILE *f = path ? fopen(path, "w") : NULL;
    if (!f)
        return;
    for (int i = 0; i < n; i++)
        fprintf(f, "%.6f\n", 1e3 * lat[i]);
    fclose(f);
}

static int run_load(const char *tag, int seed, int nc, int ns, int n_req, int check, const char *lat_path)
{
    char *json = rel_plate_json(tag, nc, ns);
    fv_error err;
    fvt_local_case lc;
    int have_local = 0;
    if (check) {
        if (fvt_local_open(json, &lc, &err)) {
            fprintf(stderr, "[%s] in-process: %s\n", tag, err.msg);
            free(json);
            return 2;
        }
        have_local = 1;
    }
    fvc_client *c = connect_as(tag);
    if (!c) {
        if (have_local)
            fvt_local_free(&lc);
        free(json);
        return 2;
    }
    fvc_case_info ci;
    fvc_call call = { 120.0, 2 };
    if (fvc_open_case(c, json, &call, &ci, &err)) {
        fprintf(stderr, "[%s] open: %s\n", tag, err.msg);
        fvc_disconnect(c);
        if (have_local)
            fvt_local_free(&lc);
        free(json);
        return 2;
    }
    int nn = ci.n_nodes;
    double *x = malloc(sizeof(double) * 3 * (size_t)nn);
    double *lat = malloc(sizeof(double) * (size_t)(n_req > 0 ? n_req : 1));
    fv_results r;
    memset(&r, 0, sizeof r);
    int bad = 0, done = 0;
    double t0 = fv_monotonic_seconds();
    const double *xyz = NULL;
    for (int k = 0; k < n_req; k++) {
        fvc_flow flow = { ci.alpha_deg, ci.speed, ci.density, ci.mach }, *fl = NULL;
        if (k % 4 == 2) {                        /* flow-only change */
            flow.alpha_deg += 0.25 * (double)(k % 7);
            fl = &flow;
        } else if (k % 4 != 1) {                 /* new shape (k % 4 == 1 repeats it) */
            rel_deform(ci.nodes, nn, k, seed, x);
            xyz = x;
        }
        fvc_loads_info info;
        int rc = fvc_request_loads(c, ci.handle, 1, k, xyz, xyz ? 3 * nn : 0, fl, &call, &r, &info, &err);
        double t = fv_monotonic_seconds();
        if (rc) {
            fprintf(stderr, "[%s] request %d: %s\n", tag, k, err.msg);
            bad++;
            lat[done++] = 0;
            continue;
        }
        lat[done++] = info.t_round_trip;
        if (have_local) {
            fv_flow lf = lc.cs.flow;
            if (fl) {
                lf.alpha_deg = fl->alpha_deg;
                lf.speed = fl->speed;
                lf.density = fl->density;
            }
            if (fv_solver_solve(lc.solver, xyz, &lf, &lc.res, &err)) {
                fprintf(stderr, "[%s] in-process request %d: %s\n", tag, k, err.msg);
                bad++;
            } else {
                const char *d = rel_results_differ(&r, &lc.res);
                if (d || info.seq != c->next_seq - 1) {
                    fprintf(stderr, "[%s] request %d (seq %llu): reply differs in %s\n", tag, k,
                            (unsigned long long)info.seq, d ? d : "seq");
                    bad++;
                }
            }
        }
        if (k == 0) {
            printf("started\n");
            fflush(stdout);
        }
        (void)t;
    }
    double wall = fv_monotonic_seconds() - t0;
    write_latencies(lat_path, lat, done);
    double p50 = rel_percentile(lat, done, 50), p90 = rel_percentile(lat, done, 90),
           p99 = rel_percentile(lat, done, 99), pmax = rel_percentile(lat, done, 100);
    printf("done %d %d %.3f %.3f %.3f %.3f %.3f\n", done, bad, 1e3 * p50, 1e3 * p90, 1e3 * p99, 1e3 * pmax, wall);
    fflush(stdout);
    fvc_close_case(c, ci.handle, &call, &err);
    fv_results_free(&r);
    fvc_case_info_free(&ci);
    fvc_disconnect(c);
    if (have_local)
        fvt_local_free(&lc);
    free(lat);
    free(x);
    free(json);
    return bad ? 1 : 0;
}

static int run_stall(int nc, int ns, int n_req)
{
    char *json = rel_plate_json("stall", nc, ns);
    fvc_client *c = connect_as("stall");
    if (!c) {
        free(json);
        return 2;
    }
    fv_error err;
    fvc_case_info ci;
    if (fvc_open_case(c, json, NULL, &ci, &err)) {
        fprintf(stderr, "[stall] open: %s\n", err.msg);
        fvc_disconnect(c);
        free(json);
        return 2;
    }
    int nn = ci.n_nodes;
    flexvlm_LoadsRequest req;
    memset(&req, 0, sizeof req);
    double *x = malloc(sizeof(double) * 3 * (size_t)nn);
    req.nodes._buffer = x;
    req.nodes._length = req.nodes._maximum = 3u * (uint32_t)nn;
    memcpy(req.client_id, c->id, 16);
    req.case_handle = ci.handle;
    for (int k = 0; k < n_req; k++) {
        rel_deform(ci.nodes, nn, k, 99, x);   /* every request refactorises */
        req.seq = c->next_seq++;
        req.iteration = k;
        dds_return_t rc = dds_write(c->w_loads, &req);
        if (rc < 0)
            fprintf(stderr, "[stall] write %d: %s\n", k, dds_strretcode(rc));
    }
    printf("sent\n");
    fflush(stdout);
    raise(SIGSTOP);
    for (;;)
        sleep(60);  /* until killed */
}

int main(int argc, char **argv)
{
    if (argc >= 7 && !strcmp(argv[1], "load"))
        return run_load(argv[2], atoi(argv[3]), atoi(argv[4]), atoi(argv[5]), atoi(argv[6]),
                        argc >= 8 ? atoi(argv[7]) : 1, argc >= 9 ? argv[8] : NULL);
    if (argc >= 5 && !strcmp(argv[1], "stall"))
        return run_stall(atoi(argv[2]), atoi(argv[3]), atoi(argv[4]));
    fprintf(stderr, "usage: %s load TAG SEED NC NS N [CHECK [LATFILE]] | stall NC NS N\n", argv[0]);
    return 2;
}
