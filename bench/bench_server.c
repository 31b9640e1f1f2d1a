/* bench_server: what the DDS service costs. For 100, 1000 and 4000 panels it
 * times, in one run,
 *   - the direct library call (fv_solver_solve in this process),
 *   - the same request through flexvlm-server (client library round trip),
 *   - the transport floor: a minimal echo of the same request and reply
 *     sizes (LoadsRequest -> LoadsReply) through the same topics' QoS and a
 *     per-client partition, with no solving at all,
 * for three kinds of request: cached geometry (same nodes and flow), a
 * flow-only change, and changed geometry (refactorisation). Then 8 client
 * processes hammer one server at once and every reply is checked bit for bit
 * against each client's own in-process answer (lost / misrouted counted).
 * Figures are printed, nothing is asserted on time.
 *
 *   CYCLONEDDS_URI=file://$PWD/deploy/dds/loopback.xml build/bench/bench_server [--quick]
 *
 * --pool [workers] instead measures  the server pool: the same 8 clients
 * against 1, 2 and 3 servers (each with that many worker threads, default
 * 1), placed by the pool's policy; it prints the aggregate replies/s and
 * each server's CPU time (utime + stime from /proc/<pid>/stat) to show
 * how the work is split.
 */
#include "flexvlm_client.h"
#include "flexvlm_wire.h"
#include "flexvlm/clock.h"

#include <dds/dds.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_d);
    return n ? v[n / 2] : 0;
}

static double pct(double *v, int n, double p)
{
    qsort(v, (size_t)n, sizeof *v, cmp_d);
    int k = (int)(p * (n - 1) + 0.5);
    return n ? v[k] : 0;
}

static char *case_json(int n_chord, int n_span)
{
    char *t = malloc(1024);
    snprintf(t, 1024,
             "{\"name\": \"bench_%dx%d\", \"wing\": {\"regions\": [{\"root_le\": [0, 0, 0], "
             "\"root_te\": [1, 0, 0], \"tip_le\": [0.3, 8, 0.2], \"tip_te\": [1.2, 8, 0.2], \"n_span\": %d}], "
             "\"n_chord\": %d}, \"reference\": {\"area\": 15.6, \"chord\": 1, \"span\": 16}, "
             "\"flow\": {\"speed\": 30, \"density\": 1.225, \"alpha_deg\": 4}}",
             n_chord, n_span, n_span, n_chord);
    return t;
}

static void deform(const double *x0, int n, double amp, double *x)
{
    for (int i = 0; i < n; i++) {
        double eta = x0[3 * i + 1] / 8.0;
        x[3 * i] = x0[3 * i];
        x[3 * i + 1] = x0[3 * i + 1];
        x[3 * i + 2] = x0[3 * i + 2] + amp * eta * eta;
    }
}

/* ---- Transport floor: a minimal echo ------------------------------------ */

typedef struct {
    dds_entity_t pp, w_req, r_rep, ws;
    flexvlm_LoadsRequest req;
    flexvlm_LoadsReply rep;
} echo_client;

static const uint8_t echo_id[16] = { 0xec, 0x40 };

/* The echo runs in the bench's domain, on its own topics. */
static dds_domainid_t bench_domain(void)
{
    const char *d = getenv("FLEXVLM_DOMAIN_ID");
    return d && *d ? (dds_domainid_t)atoi(d) : DDS_DOMAIN_DEFAULT;
}

static void fill_seq(dds_sequence_double *s, size_t n)
{
    s->_buffer = dds_alloc(n * sizeof(double) + 8);
    for (size_t i = 0; i < n; i++)
        s->_buffer[i] = 1.0 + (double)i;
    s->_length = s->_maximum = (uint32_t)n;
    s->_release = true;
}

/* Echo server child: answers every LoadsRequest on the echo service with a
 * LoadsReply whose arrays have the sizes the request asks for (panels in
 * case_handle, nodes from the request). */
static int run_echo(void)
{
    dds_entity_t pp = dds_create_participant(bench_domain(), NULL, NULL);
    if (pp < 0)
        return 2;
    dds_qos_t *qreq = fvw_qos_request(), *qrep = fvw_qos_reply();
    dds_entity_t treq = dds_create_topic(pp, &flexvlm_LoadsRequest_desc, "bench_echo_req", qreq, NULL);
    dds_entity_t trep = dds_create_topic(pp, &flexvlm_LoadsReply_desc, "bench_echo_rep", qrep, NULL);
    char part[FVW_PARTITION_LEN];
    fvw_client_partition(echo_id, part);
    dds_entity_t rd = dds_create_reader(pp, treq, qreq, NULL);
    dds_entity_t wr = dds_create_writer(fvw_publisher(pp, part), trep, qrep, NULL);
    dds_entity_t ws = dds_create_waitset(pp);
    dds_waitset_attach(ws, dds_create_readcondition(rd, DDS_ANY_STATE), 0);
    flexvlm_LoadsReply rep;
    memset(&rep, 0, sizeof rep);
    int cur_panels = -1;
    for (;;) {
        dds_waitset_wait(ws, NULL, 0, DDS_SECS(1));
        void *buf[1] = { NULL };
        dds_sample_info_t info;
        while (dds_take(rd, buf, &info, 1, 1) > 0) {
            const flexvlm_LoadsRequest *q = buf[0];
            if (info.valid_data) {
                if (q->case_handle == 0) {
                    dds_return_loan(rd, buf, 1);
                    dds_delete(pp);
                    return 0;
                }
                int np = (int)q->case_handle, nn = (int)(q->nodes._length / 3), ns = q->increment;
                if (np != cur_panels || ns != (int)rep.strip_y._length) {
                    dds_sample_free(&rep, &flexvlm_LoadsReply_desc, DDS_FREE_CONTENTS);
                    memset(&rep, 0, sizeof rep);
                    dds_sequence_double *p1[] = { &rep.gamma, &rep.panel_dp, &rep.panel_dcp };
                    dds_sequence_double *p3[] = { &rep.panel_force, &rep.panel_point, &rep.panel_normal };
                    dds_sequence_double *s1[] = { &rep.strip_y, &rep.strip_chord, &rep.strip_cl,
                                                  &rep.strip_cl_span, &rep.strip_cl_chord, &rep.strip_load,
                                                  &rep.strip_cdi, &rep.strip_alpha_i_deg,
                                                  &rep.strip_alpha_eff_deg };
                    for (int i = 0; i < 3; i++) fill_seq(p1[i], (size_t)np);
                    for (int i = 0; i < 3; i++) fill_seq(p3[i], 3 * (size_t)np);
                    for (int i = 0; i < 9; i++) fill_seq(s1[i], (size_t)ns);
                    fill_seq(&rep.node_force, 3 * (size_t)nn);
                    rep.message = dds_string_dup("ok");
                    cur_panels = np;
                }
                memcpy(rep.client_id, q->client_id, 16);
                rep.seq = q->seq;
                dds_write(wr, &rep);
            }
            dds_return_loan(rd, buf, 1);
            buf[0] = NULL;
        }
    }
}

static int echo_open(echo_client *e)
{
    memset(e, 0, sizeof *e);
    e->pp = dds_create_participant(bench_domain(), NULL, NULL);
    if (e->pp < 0)
        return 0;
    dds_qos_t *qreq = fvw_qos_request(), *qrep = fvw_qos_reply();
    dds_entity_t treq = dds_create_topic(e->pp, &flexvlm_LoadsRequest_desc, "bench_echo_req", qreq, NULL);
    dds_entity_t trep = dds_create_topic(e->pp, &flexvlm_LoadsReply_desc, "bench_echo_rep", qrep, NULL);
    char part[FVW_PARTITION_LEN];
    fvw_client_partition(echo_id, part);
    e->w_req = dds_create_writer(e->pp, treq, qreq, NULL);
    e->r_rep = dds_create_reader(fvw_subscriber(e->pp, part), trep, qrep, NULL);
    e->ws = dds_create_waitset(e->pp);
    dds_waitset_attach(e->ws, dds_create_readcondition(e->r_rep, DDS_ANY_STATE), 0);
    double t_end = fv_monotonic_seconds() + 10;
    for (;;) {
        dds_publication_matched_status_t a;
        dds_subscription_matched_status_t b;
        dds_get_publication_matched_status(e->w_req, &a);
        dds_get_subscription_matched_status(e->r_rep, &b);
        if (a.current_count > 0 && b.current_count > 0)
            break;
        if (fv_monotonic_seconds() > t_end)
            return 0;
        dds_sleepfor(DDS_MSECS(5));
    }
    memcpy(e->req.client_id, echo_id, 16);
    return 1;
}

/* One echo round trip of a request with n_nodes nodes asking for a reply of
 * n_panels panels. */
static double echo_once(echo_client *e, int n_panels, int n_strips, int n_nodes, const double *xyz)
{
    e->req.seq++;
    e->req.increment = n_strips;
    e->req.case_handle = (uint64_t)n_panels;
    e->req.nodes._buffer = (double *)xyz;
    e->req.nodes._length = e->req.nodes._maximum = (uint32_t)(3 * n_nodes);
    double t0 = fv_monotonic_seconds();
    dds_write(e->w_req, &e->req);
    for (;;) {
        void *buf[1] = { NULL };
        dds_sample_info_t info;
        if (dds_take(e->r_rep, buf, &info, 1, 1) > 0) {
            const flexvlm_LoadsReply *r = buf[0];
            int mine = info.valid_data && r->seq == e->req.seq;
            dds_return_loan(e->r_rep, buf, 1);
            if (mine)
                return fv_monotonic_seconds() - t0;
            continue;
        }
        if (fv_monotonic_seconds() - t0 > 30)
            return NAN;
        dds_waitset_wait(e->ws, NULL, 0, DDS_SECS(1));
    }
}

static void echo_stop(echo_client *e)
{
    e->req.case_handle = 0;
    e->req.nodes._length = 0;
    dds_write(e->w_req, &e->req);
    dds_sleepfor(DDS_MSECS(100));
    dds_delete(e->pp);
}

/* ---- Concurrent clients ------------------------------------------------- */

static int run_client(int k, int m)
{
    char *json = case_json(10, 100);
    fv_case cs;
    fv_mesh mesh;
    fv_solver *sol = NULL;
    fv_results lr, r;
    fv_error err;
    memset(&r, 0, sizeof r);
    fv_case_init(&cs);
    if (fv_case_parse_json(json, &cs, &err) || fv_mesh_build(&cs, &mesh, &err) ||
        fv_solver_create(&cs, &mesh, &sol, &err) || fv_solver_results_alloc(sol, &lr, &err))
        return 2;
    fv_flow fl = cs.flow;
    fl.alpha_deg = 1.0 + 0.5 * k;  /* each client its own answer */
    fvc_flow ff = { fl.alpha_deg, fl.speed, fl.density, fl.mach };
    fv_solver_solve(sol, NULL, &fl, &lr, &err);
    fvc_options o;
    fvc_options_init(&o);
    char name[32];
    snprintf(name, sizeof name, "bench-%d", k);
    o.name = name;
    fvc_client *c = NULL;
    if (fvc_connect(&o, &c, &err)) {
        fprintf(stderr, "%s: %s\n", name, err.msg);
        return 2;
    }
    fvc_case_info ci;
    if (fvc_open_case(c, json, NULL, &ci, &err))
        return 2;
    int lost = 0, wrong = 0;
    double *t = malloc(sizeof(double) * (size_t)m);
    fvc_call call = { 10.0, 2 };
    int n_t = 0;
    for (int i = 0; i < m; i++) {
        fvc_loads_info info;
        if (fvc_request_loads(c, ci.handle, 1, i, NULL, 0, &ff, &call, &r, &info, &err)) {
            lost++;
            continue;
        }
        if (info.attempts > 1)
            lost++;
        if (r.CL != lr.CL || memcmp(r.node_force, lr.node_force, sizeof(double) * 3 * (size_t)lr.n_nodes))
            wrong++;
        t[n_t++] = info.t_round_trip;
    }
    printf("client %d (on %s): %d requests, %d lost/retried, %d wrong, median %.3f ms, p95 %.3f ms\n", k,
           fvc_server_id(c), m, lost, wrong, 1e3 * median(t, n_t), 1e3 * pct(t, n_t, 0.95));
    fflush(stdout);
    fvc_close_case(c, ci.handle, NULL, &err);
    fvc_case_info_free(&ci);
    fvc_disconnect(c);
    fv_results_free(&r);
    fv_results_free(&lr);
    fv_solver_destroy(sol);
    fv_mesh_free(&mesh);
    fv_case_free(&cs);
    free(t);
    free(json);
    return lost || wrong ? 1 : 0;
}

/* A client that keeps one worker busy with 4000-panel refactorisations. */
static int run_hog(int n)
{
    char *json = case_json(10, 400);
    fvc_options o;
    fvc_options_init(&o);
    o.name = "hog";
    fvc_client *c = NULL;
    fv_error err;
    fvc_case_info ci;
    if (fvc_connect(&o, &c, &err) || fvc_open_case(c, json, NULL, &ci, &err))
        return 2;
    double *x = malloc(sizeof(double) * 3 * (size_t)ci.n_nodes);
    fv_results r;
    memset(&r, 0, sizeof r);
    fvc_call call = { 120.0, 0 };
    printf("hog: started\n");
    fflush(stdout);
    for (int i = 0; i < n; i++) {
        deform(ci.nodes, ci.n_nodes, 0.02 * (i + 1), x);
        fvc_request_loads(c, ci.handle, 1, i, x, 3 * ci.n_nodes, NULL, &call, &r, NULL, &err);
    }
    fv_results_free(&r);
    free(x);
    fvc_case_info_free(&ci);
    fvc_disconnect(c);
    free(json);
    return 0;
}

/* Cheap requests on a small case while the hog refactorises a big one: with
 * two workers they must not wait for the big factorisation. */
static void bench_head_of_line(fvc_client *c, char *self)
{
    char *json = case_json(4, 25);
    fv_error err;
    fvc_case_info ci;
    if (fvc_open_case(c, json, NULL, &ci, &err)) {
        free(json);
        return;
    }
    fv_results r;
    memset(&r, 0, sizeof r);
    fvc_request_loads(c, ci.handle, 0, 0, NULL, 0, NULL, NULL, &r, NULL, &err);
    char *a[] = { self, "--hog", "3", NULL };
    fflush(NULL);
    pid_t hog = fork();
    if (hog == 0) {
        execv(a[0], a);
        _exit(127);
    }
    int cap = 200000, n = 0;
    double *t = malloc(sizeof(double) * (size_t)cap), worst = 0;
    double t_end = fv_monotonic_seconds() + 60;
    int st = 0;
    dds_sleepfor(DDS_MSECS(1500));  /* let the hog connect and start solving */
    while (n < cap && fv_monotonic_seconds() < t_end) {
        fvc_loads_info info;
        double t0 = fv_monotonic_seconds();
        fvc_request_loads(c, ci.handle, 1, n, NULL, 0, NULL, NULL, &r, &info, &err);
        t[n] = fv_monotonic_seconds() - t0;
        if (t[n] > worst)
            worst = t[n];
        n++;
        if (waitpid(hog, &st, WNOHANG) == hog)
            break;
    }
    printf("\nhead-of-line: %d cached 100-panel requests while another client refactorised 4000 panels "
           "3 times: median %.3f ms, max %.3f ms\n", n, 1e3 * median(t, n), 1e3 * worst);
    if (waitpid(hog, &st, WNOHANG) == 0)
        waitpid(hog, &st, 0);
    fvc_close_case(c, ci.handle, NULL, &err);
    fvc_case_info_free(&ci);
    fv_results_free(&r);
    free(t);
    free(json);
}

/* ---- Main --------------------------------------------------------------- */

static pid_t spawn(char *const argv[])
{
    fflush(NULL);
    pid_t p = fork();
    if (p == 0) {
        execv(argv[0], argv);
        _exit(127);
    }
    return p;
}

typedef struct { double lib[3], srv[3], floor; int reps[3]; } row;

static void bench_size(fvc_client *c, int n_chord, int n_span, int quick, row *out, echo_client *echo)
{
    char *json = case_json(n_chord, n_span);
    fv_case cs;
    fv_mesh mesh;
    fv_solver *sol = NULL;
    fv_results lr, r;
    fv_error err;
    memset(&r, 0, sizeof r);
    fv_case_init(&cs);
    if (fv_case_parse_json(json, &cs, &err) || fv_mesh_build(&cs, &mesh, &err) ||
        fv_solver_create(&cs, &mesh, &sol, &err) || fv_solver_results_alloc(sol, &lr, &err)) {
        fprintf(stderr, "bench case: %s\n", err.msg);
        exit(2);
    }
    int np = mesh.n_panels, nn = mesh.n_nodes;
    fvc_case_info ci;
    if (fvc_open_case(c, json, NULL, &ci, &err)) {
        fprintf(stderr, "open: %s\n", err.msg);
        exit(2);
    }
    double *x = malloc(sizeof(double) * 3 * (size_t)nn);
    int reps_fast = quick ? 10 : (np <= 100 ? 200 : np <= 1000 ? 50 : 20);
    int reps_geo = quick ? 2 : (np <= 100 ? 50 : np <= 1000 ? 10 : 3);
    double *t = malloc(sizeof(double) * (size_t)(reps_fast + 1));
    fvc_call call = { 120.0, 1 };
    /* Warm both sides up on the undeformed mesh: the first few round trips
     * of a new size are measurably slower (buffers, caches), whichever mode
     * comes first would pay for it. */
    for (int i = 0; i < reps_fast; i++) {
        fv_solver_solve(sol, mesh.xyz, NULL, &lr, &err);
        fvc_request_loads(c, ci.handle, 0, 0, ci.nodes, 3 * nn, NULL, &call, &r, NULL, &err);
        echo_once(echo, np, mesh.nb, nn, mesh.xyz);
    }
    for (int mode = 0; mode < 3; mode++) {
        int reps = mode == 2 ? reps_geo : reps_fast;
        out->reps[mode] = reps;
        for (int side = 0; side < 2; side++) {
            for (int i = 0; i < reps; i++) {
                const double *xyz = mesh.xyz;
                fv_flow fl = cs.flow;
                if (mode == 1)
                    fl.alpha_deg = cs.flow.alpha_deg + (i % 2 ? 1.0 : -1.0);
                if (mode == 2) {
                    deform(mesh.xyz, nn, 0.01 * (i + 1) * (side ? 1 : -1), x);
                    xyz = x;
                }
                fvc_flow ff = { fl.alpha_deg, fl.speed, fl.density, fl.mach };
                double t0 = fv_monotonic_seconds();
                if (side == 0) {
                    fv_solver_solve(sol, xyz, &fl, &lr, &err);
                    t[i] = fv_monotonic_seconds() - t0;
                } else {
                    fvc_loads_info info;
                    if (fvc_request_loads(c, ci.handle, 1, i, xyz, 3 * nn, &ff, &call, &r, &info, &err))
                        fprintf(stderr, "request: %s\n", err.msg);
                    t[i] = fv_monotonic_seconds() - t0;
                }
            }
            (side ? out->srv : out->lib)[mode] = median(t, reps);
        }
    }
    for (int i = 0; i < reps_fast; i++)
        t[i] = echo_once(echo, np, mesh.nb, nn, mesh.xyz);
    out->floor = median(t, reps_fast);
    fvc_close_case(c, ci.handle, NULL, &err);
    fvc_case_info_free(&ci);
    fv_results_free(&r);
    fv_results_free(&lr);
    fv_solver_destroy(sol);
    fv_mesh_free(&mesh);
    fv_case_free(&cs);
    free(x);
    free(t);
    free(json);
}

/* ---- Pool ---------------------------------------------------------------- */

/* CPU seconds (user + system) a live process has used so far. */
static double cpu_seconds(pid_t pid)
{
    char path[64], buf[1024];
    snprintf(path, sizeof path, "/proc/%ld/stat", (long)pid);
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1.0;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    /* fields after the command name (which may hold spaces): state is 3,
     * utime 14 and stime 15 */
    const char *p = strrchr(buf, ')');
    unsigned long long ut = 0, st = 0;
    if (!p || sscanf(p + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %llu %llu", &ut, &st) != 2)
        return -1.0;
    return (double)(ut + st) / (double)sysconf(_SC_CLK_TCK);
}

static int pool_round(const char *self, int n_servers, const char *workers, int n_clients, int m)
{
    char svc[80];
    snprintf(svc, sizeof svc, "flexvlm.bench.%ld.pool%d", (long)getpid(), n_servers);
    setenv("FLEXVLM_SERVICE", svc, 1);
    pid_t srv[3];
    char ids[3][16];
    for (int s = 0; s < n_servers; s++) {
        snprintf(ids[s], sizeof ids[s], "bench-%c", 'A' + s);
        char *a[] = { FVS_SERVER_EXE, "--id", ids[s], "--workers", (char *)workers, "--status-period-ms", "200",
                      "--log-level", "warn", NULL };
        srv[s] = spawn(a);
    }
    /* All servers seen before the clients come (a client arriving while
     * only one is known rightly picks that one); the probe then leaves so
     * it does not count as a client. */
    fvc_options o;
    fvc_options_init(&o);
    o.name = "pool-probe";
    o.connect_timeout = 20;
    fvc_client *c = NULL;
    fv_error err;
    int seen = 0, failed = 0;
    if (fvc_connect(&o, &c, &err) == FV_OK) {
        fvc_server_info pool[8];
        for (double t_end = fv_monotonic_seconds() + 20.0; fv_monotonic_seconds() < t_end && seen != n_servers;) {
            fvc_pool_list(c, pool, 8, &seen);
            if (seen != n_servers)
                dds_sleepfor(DDS_MSECS(50));
        }
        fvc_disconnect(c);
        dds_sleepfor(DDS_MSECS(500));  /* the servers publish the leave */
    }
    if (seen != n_servers) {
        fprintf(stderr, "bench --pool: %d of %d servers seen\n", seen, n_servers);
        failed = 1;
    }
    double cpu0[3];
    for (int s = 0; s < n_servers; s++)
        cpu0[s] = cpu_seconds(srv[s]);
    pid_t kids[8];
    double t0 = fv_monotonic_seconds();
    for (int k = 0; !failed && k < n_clients; k++) {
        char ks[16], ms[16];
        snprintf(ks, sizeof ks, "%d", k);
        snprintf(ms, sizeof ms, "%d", m);
        char *a[] = { (char *)self, "--client", ks, ms, NULL };
        kids[k] = spawn(a);
    }
    for (int k = 0; !failed && k < n_clients; k++) {
        int st;
        waitpid(kids[k], &st, 0);
        failed += !(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    }
    double dt = fv_monotonic_seconds() - t0;
    printf("%d server(s): %d clients x %d requests in %.2f s = %.0f replies/s (incl. client start-up); "
           "failed clients %d; server CPU s:", n_servers, n_clients, m, dt, n_clients * m / dt, failed);
    for (int s = 0; s < n_servers; s++)
        printf(" %s %.2f", ids[s], cpu_seconds(srv[s]) - cpu0[s]);
    printf("\n");
    fflush(stdout);
    for (int s = 0; s < n_servers; s++) {
        int st;
        kill(srv[s], SIGTERM);
        waitpid(srv[s], &st, 0);
    }
    return failed;
}

static int run_pool(const char *self, const char *workers, int quick)
{
    int n_clients = 8, m = quick ? 20 : 200, failed = 0;
    long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
    printf("server pool: %d client processes, %d requests each (1000 panels, each client its own alpha), servers with "
           "--workers %s, %ld CPU(s) online\n", n_clients, m, workers, ncpu);
    for (int n = 1; n <= 3; n++)
        failed += pool_round(self, n, workers, n_clients, m);
    return failed ? 1 : 0;
}

int main(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "--echo"))
        return run_echo();
    if (argc >= 3 && !strcmp(argv[1], "--hog"))
        return run_hog(atoi(argv[2]));
    if (argc >= 4 && !strcmp(argv[1], "--client"))
        return run_client(atoi(argv[2]), atoi(argv[3]));
    int pool = argc >= 2 && !strcmp(argv[1], "--pool");
    int quick = argc >= 2 && !strcmp(argv[argc - 1], "--quick");
    if (!getenv("CYCLONEDDS_URI")) {
        fprintf(stderr, "set CYCLONEDDS_URI (e.g. file://$PWD/deploy/dds/loopback.xml) first\n");
        return 2;
    }
    char svc[64];
    snprintf(svc, sizeof svc, "flexvlm.bench.%ld", (long)getpid());
    setenv("FLEXVLM_SERVICE", svc, 1);
    setenv("OPENBLAS_NUM_THREADS", "1", 1);
    if (!getenv("FLEXVLM_DOMAIN_ID"))
        setenv("FLEXVLM_DOMAIN_ID", "77", 1);
    if (pool)
        return run_pool(argv[0], argc >= 3 && strcmp(argv[2], "--quick") ? argv[2] : "1", quick);
    char *srv_argv[] = { FVS_SERVER_EXE, "--id", "bench", "--workers", "2", "--log-level", "warn", NULL };
    pid_t srv = spawn(srv_argv);
    char *echo_argv[] = { argv[0], "--echo", NULL };
    pid_t echo_pid = spawn(echo_argv);
    fvc_options o;
    fvc_options_init(&o);
    o.name = "bench";
    o.connect_timeout = 20;
    fvc_client *c = NULL;
    fv_error err;
    echo_client echo;
    if (fvc_connect(&o, &c, &err) || !echo_open(&echo)) {
        fprintf(stderr, "bench: %s\n", c ? "echo not reachable" : err.msg);
        kill(srv, SIGTERM);
        kill(echo_pid, SIGTERM);
        return 2;
    }
    struct { int nc, ns; } sizes[] = { { 4, 25 }, { 10, 100 }, { 10, 400 } };
    printf("flexvlm-server latency (median, ms; OPENBLAS_NUM_THREADS=1; %s)\n", getenv("CYCLONEDDS_URI"));
    printf("%6s %9s | %9s %9s %9s | %9s %9s %9s | %9s | %9s %7s\n", "panels", "reply kB", "lib cache",
           "lib flow", "lib geom", "srv cache", "srv flow", "srv geom", "echo", "target", "ok");
    for (int i = 0; i < 3; i++) {
        row rw;
        bench_size(c, sizes[i].nc, sizes[i].ns, quick, &rw, &echo);
        int np = sizes[i].nc * sizes[i].ns, ns = sizes[i].ns, nn = (sizes[i].nc + 1) * (sizes[i].ns + 1);
        double kb = (double)(12 * np + 9 * ns + 3 * nn) * 8.0 / 1024.0;
        double target = 2.0 * rw.lib[0] + rw.floor;
        printf("%6d %9.1f | %9.3f %9.3f %9.3f | %9.3f %9.3f %9.3f | %9.3f | %9.3f %7s\n", np, kb,
               1e3 * rw.lib[0], 1e3 * rw.lib[1], 1e3 * rw.lib[2], 1e3 * rw.srv[0], 1e3 * rw.srv[1],
               1e3 * rw.srv[2], 1e3 * rw.floor, 1e3 * target, rw.srv[0] <= target ? "yes" : "NO");
        fflush(stdout);
    }
    printf("(target: server cached <= 2 x library cached + echo floor; reps %s)\n", quick ? "quick" : "full");
    echo_stop(&echo);
    bench_head_of_line(c, argv[0]);
    fvc_disconnect(c);

    int n_clients = 8, m = quick ? 20 : 200;
    printf("\n%d concurrent clients, %d requests each (1000 panels, each its own alpha):\n", n_clients, m);
    pid_t kids[8];
    double t0 = fv_monotonic_seconds();
    for (int k = 0; k < n_clients; k++) {
        char ks[16], ms[16];
        snprintf(ks, sizeof ks, "%d", k);
        snprintf(ms, sizeof ms, "%d", m);
        char *a[] = { argv[0], "--client", ks, ms, NULL };
        kids[k] = spawn(a);
    }
    int failed = 0;
    for (int k = 0; k < n_clients; k++) {
        int st;
        waitpid(kids[k], &st, 0);
        failed += !(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    }
    double dt = fv_monotonic_seconds() - t0;
    printf("%d clients x %d requests in %.2f s (%.0f replies/s incl. start-up), clients with a lost or "
           "misrouted reply: %d\n", n_clients, m, dt, n_clients * m / dt, failed);
    kill(srv, SIGTERM);
    int st;
    waitpid(srv, &st, 0);
    kill(echo_pid, SIGTERM);
    waitpid(echo_pid, &st, 0);
    return failed ? 1 : 0;
}
