/* bench_client: the C side of bench_python.py. Connects to the server of
 * FLEXVLM_SERVER, opens the case file given, and times N loads requests
 * (fvc_request_loads, results buffer reused) of one kind: "same" (the
 * undeformed nodes every time: the server reuses its factors, so the
 * figure is the round trip and the client's own cost) or "changed" (the
 * nodes moved a little each time: the server re-solves). Prints
 * {"median_s": ..., "p90_s": ..., "n": ...} on standard output. Nothing is
 * asserted (a benchmark). */
#include "flexvlm_client.h"
#include "flexvlm/clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define WARMUP 10 /* as bench_python.py */

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: bench_client CASE.json N same|changed\n");
        return 2;
    }
    int n = atoi(argv[2]), changed = !strcmp(argv[3], "changed");
    fv_error err;
    char *text = NULL;
    if (n < 1 || fv_read_text_file(argv[1], 0, &text, &err) != FV_OK) {
        fprintf(stderr, "bench_client: %s\n", n < 1 ? "N must be >= 1" : err.msg);
        return 2;
    }
    fvc_options o;
    fvc_options_init(&o);
    o.name = "bench-c";
    fvc_client *c = NULL;
    fvc_case_info ci;
    memset(&ci, 0, sizeof ci);
    if (fvc_connect(&o, &c, &err) != FV_OK || fvc_open_case(c, text, NULL, &ci, &err) != FV_OK) {
        fprintf(stderr, "bench_client: %s\n", err.msg);
        fvc_disconnect(c);
        free(text);
        return 1;
    }
    double *x = malloc(3 * (size_t)ci.n_nodes * sizeof *x), *t = malloc((size_t)n * sizeof *t);
    fv_results r;
    memset(&r, 0, sizeof r);
    int rc = x && t ? FV_OK : FV_ERR_NOMEM;
    /* warm-up requests (unmeasured): allocate r, factorise the case, let
     * the new participant's discovery traffic settle */
    if (rc == FV_OK)
        memcpy(x, ci.nodes, 3 * (size_t)ci.n_nodes * sizeof *x);
    for (int k = 0; k < WARMUP && rc == FV_OK; k++)
        rc = fvc_request_loads(c, ci.handle, 0, k, x, 3 * ci.n_nodes, NULL, NULL, &r, NULL, &err);
    for (int k = 0; k < n && rc == FV_OK; k++) {
        if (changed)
            for (int i = 0; i < ci.n_nodes; i++)
                x[3 * i + 2] = ci.nodes[3 * i + 2] + 1e-4 * (k + 1) * ci.nodes[3 * i + 1];
        double t0 = fv_monotonic_seconds();
        rc = fvc_request_loads(c, ci.handle, 1, k + 1, x, 3 * ci.n_nodes, NULL, NULL, &r, NULL, &err);
        t[k] = fv_monotonic_seconds() - t0;
    }
    if (rc != FV_OK)
        fprintf(stderr, "bench_client: %s\n", err.msg);
    else {
        qsort(t, (size_t)n, sizeof *t, cmp_d);
        printf("{\"median_s\": %.9g, \"p90_s\": %.9g, \"n\": %d, \"n_panels\": %d}\n", t[n / 2],
               t[(int)(0.9 * (n - 1) + 0.5)], n, ci.n_panels);
    }
    fv_results_free(&r);
    free(x);
    free(t);
    fvc_close_case(c, ci.handle, NULL, &err);
    fvc_case_info_free(&ci);
    fvc_disconnect(c);
    free(text);
    return rc == FV_OK ? 0 : 1;
}
