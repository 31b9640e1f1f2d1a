/* Load test: C client processes, each with its own NC x NS plate case, R
 * loads requests each with changing geometry; every reply is matched to its
 * request (seq) and compared bit for bit with an in-process fv_solver by the
 * client itself. The server's cache budget is set to half of what the C
 * cases' factorisations need, so least-recently-used eviction runs all the
 * time; ServerStatus.cache_bytes is sampled throughout and must stay within
 * the budget plus one case per worker (the server enforces the budget after
 * each solve, and while it releases a victim outside its lock the status
 * still counts the victim: a transient overshoot of at most one case per
 * worker, printed), and evictions must happen. Throughput and latency percentiles
 * (all requests of all clients) are printed.
 *
 * Phase 2 (BIG_NC BIG_NS > 0): one big case (BIG_R requests with the same
 * pattern, no in-process copy so that the CPU goes to the server); once its
 * first factorisation runs, the C small clients run again with R/4 requests
 * (at least 10) so that they overlap it; their latency is
 * printed beside phase 1's and must stay well below one big factorisation
 * (a long factorisation of one case does not hold up cheap requests of
 * others). The budget then also covers the big case.
 *
 *   test_rel_load [C R NC NS [BIG_NC BIG_NS BIG_R [WORKERS]]]
 * Default (ctest, fast): 4 clients x 30 requests x 200 panels, big case
 * 8 x 128 = 1024 panels x 4 requests. scripts/reliability.sh runs
 * 8 x 300 x 1000 panels and an 8192-panel case. */
#include "reldriver.h"
#include "relcommon.h"
#include "fvtest.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/wait.h>
#include <unistd.h>

#define MAX_CLIENTS 64

static char lat_dir[256];
static int server_died;

/* 1 (and a message) if the server process is gone: the clients would only
 * wait out their timeouts. */
static int server_gone(fvp_child *srv)
{
    int st = 0;
    if (server_died || waitpid(srv->pid, &st, WNOHANG) != srv->pid)
        return server_died;
    server_died = 1;
    fprintf(stderr, "flexvlm-server DIED during the load (%s %d)\n", WIFSIGNALED(st) ? "signal" : "exit status",
            WIFSIGNALED(st) ? WTERMSIG(st) : WEXITSTATUS(st));
    printf("flexvlm-server died during the load (%s %d)\n", WIFSIGNALED(st) ? "signal" : "exit status",
           WIFSIGNALED(st) ? WTERMSIG(st) : WEXITSTATUS(st));
    return 1;
}

/* Memory one case's solver holds after a deformed solve (factors of the
 * current and of the previous geometry). */
static size_t case_bytes(int nc, int ns)
{
    char *json = rel_plate_json("probe", nc, ns);
    fv_case cs;
    fv_mesh m;
    fv_solver *s = NULL;
    fv_results r;
    fv_error err;
    memset(&m, 0, sizeof m);
    memset(&r, 0, sizeof r);
    fv_case_init(&cs);
    size_t b = 0;
    if (!fv_case_parse_json(json, &cs, &err) && !fv_mesh_build(&cs, &m, &err) &&
        !fv_solver_create(&cs, &m, &s, &err) && !fv_solver_results_alloc(s, &r, &err)) {
        double *x = malloc(sizeof(double) * 3 * (size_t)m.n_nodes);
        fv_solver_solve(s, NULL, NULL, &r, &err);
        rel_deform(m.xyz, m.n_nodes, 1, 1, x);
        fv_solver_solve(s, x, NULL, &r, &err);
        b = fv_solver_bytes(s);
        free(x);
    }
    fv_solver_destroy(s);
    fv_results_free(&r);
    fv_mesh_free(&m);
    fv_case_free(&cs);
    free(json);
    return b;
}

typedef struct {
    uint64_t max_bytes;
    fvc_server_info last;
    int samples, over;
} watch_state;

static void sample(fvc_client *w, watch_state *ws, double budget_bytes)
{
    fvc_server_info st;
    if (fvc_server_status(w, &st, 1, 0.2, NULL) != 0)
        return;
    ws->samples++;
    ws->last = st;
    if (st.cache_bytes > ws->max_bytes)
        ws->max_bytes = st.cache_bytes;
    if ((double)st.cache_bytes > budget_bytes)
        ws->over++;
}

typedef struct {
    fvp_child ch;
    rel_done d;
    int finished, ok;
    char lat[400];
} run_client;

/* Spawns n clients, samples the server status until all are done (or the
 * timeout), collects every latency into *all. */
static int run_phase(fvp_child *srv, const char *phase, int n, int r, int nc, int ns, int seed0, fvc_client *w, watch_state *ws,
                     double budget, double **all, int *n_all, double *wall, double timeout)
{
    run_client cl[MAX_CLIENTS];
    memset(cl, 0, sizeof cl);
    double t0 = fv_monotonic_seconds();
    int ok = 1;
    for (int i = 0; i < n; i++) {
        char tag[40];
        snprintf(tag, sizeof tag, "%s-%d", phase, i);
        snprintf(cl[i].lat, sizeof cl[i].lat, "%s/%s.lat", lat_dir, tag);
        ok &= rel_spawn_load_lat(&cl[i].ch, tag, seed0 + i, nc, ns, r, 1, cl[i].lat);
    }
    int left = n;
    while (left > 0 && fv_monotonic_seconds() - t0 < timeout && !server_gone(srv)) {
        sample(w, ws, budget);
        for (int i = 0; i < n; i++) {
            if (cl[i].finished)
                continue;
            /* Non-blocking peek: a zero timeout read of the summary line. */
            if (rel_read_done(&cl[i].ch, &cl[i].d, 0.001)) {
                cl[i].finished = 1;
                left--;
                int rc = fvp_wait(&cl[i].ch, 30.0);
                cl[i].ok = rc == 0 && cl[i].d.bad == 0 && cl[i].d.n == r;
                if (!cl[i].ok)
                    fprintf(stderr, "%s client %d: exit %d, %d replies, %d bad\n", phase, i, rc, cl[i].d.n,
                            cl[i].d.bad);
            }
        }
    }
    *wall = fv_monotonic_seconds() - t0;
    for (int i = 0; i < n; i++) {
        if (!cl[i].finished) {
            if (!server_died)
                fprintf(stderr, "%s client %d did not finish in %.0f s\n", phase, i, timeout);
            fvp_signal(&cl[i].ch, SIGKILL);
            fvp_wait(&cl[i].ch, 10.0);
        }
        ok &= cl[i].ok;
        rel_read_latencies(cl[i].lat, all, n_all);
        unlink(cl[i].lat);
    }
    return ok;
}

static void print_latency(const char *what, double *v, int n, double wall)
{
    double p50 = rel_percentile(v, n, 50), p90 = rel_percentile(v, n, 90), p99 = rel_percentile(v, n, 99),
           mx = rel_percentile(v, n, 100);
    printf("%-34s %6d replies in %7.2f s = %8.1f replies/s; latency p50 %8.2f p90 %8.2f p99 %8.2f max %8.2f ms\n",
           what, n, wall, wall > 0 ? n / wall : 0, p50, p90, p99, mx);
}

int main(int argc, char **argv)
{
    rel_single_thread_blas(argv);
    int C = argc > 4 ? atoi(argv[1]) : 4, R = argc > 4 ? atoi(argv[2]) : 30;
    int NC = argc > 4 ? atoi(argv[3]) : 4, NS = argc > 4 ? atoi(argv[4]) : 50;
    int BNC = argc > 7 ? atoi(argv[5]) : 8, BNS = argc > 7 ? atoi(argv[6]) : 128, BR = argc > 7 ? atoi(argv[7]) : 4;
    const char *workers = argc > 8 ? argv[8] : "2";
    if (C < 1 || C > MAX_CLIENTS || R < 1 || NC < 1 || NS < 1) {
        fprintf(stderr, "usage: %s [C R NC NS [BIG_NC BIG_NS BIG_R [WORKERS]]]\n", argv[0]);
        return 2;
    }
    fvp_test_env(105);
    const char *tmp = getenv("TMPDIR");
    snprintf(lat_dir, sizeof lat_dir, "%s/fvrel-load-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    FVT_CHECK(mkdtemp(lat_dir) != NULL);

    /* bytes(n) = a n^2 + b n, fitted on the small case and one twice as
     * wide, extrapolates the big case's memory without building it here. */
    size_t small = case_bytes(NC, NS);
    double big = 0;
    if (BNC > 0 && BNS > 0) {
        double n1 = NC * NS, n2 = 2.0 * n1, b1 = (double)small, b2 = (double)case_bytes(NC, 2 * NS);
        double a = (b2 / n2 - b1 / n1) / (n2 - n1), b = b1 / n1 - a * n1, nb = (double)(BNC * BNS);
        big = 1.05 * (a * nb * nb + b * nb);
    }
    double budget = 0.5 * C * (double)small;
    char mb[32];
    snprintf(mb, sizeof mb, "%.6f", budget / 1048576.0);
    printf("load: %d clients x %d requests x %d panels (case %.2f MB after a deformed solve); "
           "cache budget %.2f MB = half of what the %d cases need; %s server workers\n",
           C, R, NC * NS, small / 1048576.0, budget / 1048576.0, C, workers);
    fvp_child srv;
    const char *extra[] = { "--cache-mb", mb, "--max-clients", "128", "--log-level", "warn", "--workers", workers, NULL };
    FVT_CHECK(fvd_start_server(&srv, "rel-load", extra));
    fvc_client *w = fvd_connect("watch", 60.0);
    FVT_CHECK(w != NULL);
    if (!w) {
        fvd_stop_server(&srv);
        return fvt_finish("load");
    }
    watch_state ws;
    memset(&ws, 0, sizeof ws);
    double *lat = NULL, wall = 0;
    int n_lat = 0;
    FVT_CHECK(run_phase(&srv, "small", C, R, NC, NS, 10, w, &ws, budget, &lat, &n_lat, &wall, 1200.0));
    FVT_CHECK(!server_died);
    if (server_died) {
        fvc_disconnect(w);
        return fvt_finish("load");
    }
    FVT_CHECK(n_lat == C * R);
    double p50_a = rel_percentile(lat, n_lat, 50), p99_a = rel_percentile(lat, n_lat, 99);
    print_latency("phase 1, small cases only:", lat, n_lat, wall);
    FVT_CHECK(fvd_wait_status(w, 0, 1, 30.0, &ws.last));
    printf("cache_bytes max %.2f MB (budget %.2f MB, %d samples, %d over), evictions %llu, solves %llu, "
           "cache hits %llu\n",
           ws.max_bytes / 1048576.0, budget / 1048576.0, ws.samples, ws.over, (unsigned long long)ws.last.evictions,
           (unsigned long long)ws.last.solves, (unsigned long long)ws.last.cache_hits);
    int n_workers = atoi(workers);
    double slack = n_workers * (double)small;
    printf("cache_bytes over the budget in %d of %d samples, by at most %.2f MB (allowed: %d worker(s) x %.2f MB)\n",
           ws.over, ws.samples, ws.max_bytes > budget ? (ws.max_bytes - budget) / 1048576.0 : 0.0, n_workers,
           small / 1048576.0);
    FVT_CHECK((double)ws.max_bytes <= budget + slack);
    FVT_CHECK(ws.max_bytes > 0);
    FVT_CHECK(ws.last.evictions > 0);
    FVT_CHECK(ws.last.solves >= (uint64_t)(C * R));

    if (BNC > 0 && BNS > 0 && BR > 0) {
        /* A new server whose budget also holds the big case. */
        fvc_disconnect(w);
        FVT_CHECK(fvd_stop_server(&srv) == 0);
        budget += big;
        snprintf(mb, sizeof mb, "%.6f", budget / 1048576.0);
        printf("phase 2: %d-panel case (about %.1f MB) beside the small ones, budget %.2f MB\n", BNC * BNS,
               big / 1048576.0, budget / 1048576.0);
        FVT_CHECK(fvd_start_server(&srv, "rel-load-2", extra));
        w = fvd_connect("watch", 60.0);
        FVT_CHECK(w != NULL);
        if (!w) {
            fvd_stop_server(&srv);
            return fvt_finish("load");
        }
        memset(&ws, 0, sizeof ws);
        fvp_child bigc;
        rel_done bd;
        char blat[320];
        snprintf(blat, sizeof blat, "%s/big.lat", lat_dir);
        FVT_CHECK(rel_spawn_load_lat(&bigc, "big", 3, BNC, BNS, BR, 0, blat));
        /* Small clients start once the big case's first factorisation is
         * running, and make fewer requests, so that they overlap it. */
        double tw = fv_monotonic_seconds();
        fvc_server_info st;
        while (fv_monotonic_seconds() - tw < 120.0)
            if (fvc_server_status(w, &st, 1, 1.0, NULL) == 0 && st.cases >= 1 && (st.busy_workers >= 1 || st.solves > 0))
                break;
        int R2 = R / 4 > 10 ? R / 4 : 10;
        double *lat_b = NULL, wall_b = 0;
        int n_b = 0;
        FVT_CHECK(run_phase(&srv, "beside", C, R2, NC, NS, 40, w, &ws, budget, &lat_b, &n_b, &wall_b, 1200.0));
        FVT_CHECK(!server_died);
        if (server_died) {
            fvp_signal(&bigc, SIGKILL);
            fvp_wait(&bigc, 10.0);
            fvc_disconnect(w);
            return fvt_finish("load");
        }
        FVT_CHECK(rel_read_done(&bigc, &bd, 3600.0));
        int rc = fvp_wait(&bigc, 60.0);
        FVT_CHECK(rc == 0 && bd.bad == 0 && bd.n == BR);
        double *lat_big = NULL;
        int n_big = 0;
        rel_read_latencies(blat, &lat_big, &n_big);
        unlink(blat);
        print_latency("phase 2, small cases beside big:", lat_b, n_b, wall_b);
        char what[64];
        snprintf(what, sizeof what, "phase 2, the %d-panel case:", BNC * BNS);
        print_latency(what, lat_big, n_big, bd.wall);
        double p50_b = rel_percentile(lat_b, n_b, 50), p99_b = rel_percentile(lat_b, n_b, 99);
        double big_max = rel_percentile(lat_big, n_big, 100);
        printf("small-case latency p50 %.2f -> %.2f ms, p99 %.2f -> %.2f ms beside one %.0f ms big request\n",
               p50_a, p50_b, p99_a, p99_b, big_max);
        FVT_CHECK(p50_b < 0.5 * big_max);
        sample(w, &ws, budget);
        printf("cache_bytes max %.2f MB (budget %.2f MB, %d over), evictions %llu\n", ws.max_bytes / 1048576.0,
               budget / 1048576.0, ws.over, (unsigned long long)ws.last.evictions);
        FVT_CHECK((double)ws.max_bytes <= budget + n_workers * (big > (double)small ? big : (double)small));
        free(lat_b);
        free(lat_big);
    }
    free(lat);
    fvc_server_info st;
    FVT_CHECK(fvd_wait_status(w, 0, 1, 30.0, &st));
    printf("end: cases %d clients %d cache_bytes %llu\n", st.cases, st.clients, (unsigned long long)st.cache_bytes);
    FVT_CHECK(st.cache_bytes == 0);
    fvc_disconnect(w);
    int rc = fvd_stop_server(&srv);
    printf("server exit status %d\n", rc);
    FVT_CHECK(rc == 0);
    rmdir(lat_dir);
    return fvt_finish("load");
}
