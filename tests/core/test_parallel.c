/* fv_parallel_for: every index is run exactly once, chunk boundaries depend
 * only on (n, chunk), worker indices stay in range, and a computation that is
 * partitioned by output gives the same bits for 1, 2, 3 and 7 threads. */
#include "fvtest.h"
#include "parallel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const double *x;
    double *y;
    int *hits;       /* per index */
    int *chunk_end;  /* end of the chunk that begins at index b (else -1) */
    int n_threads;
    int bad_worker;  /* written only by the chunk that sees it, any value means bad */
    double *block_sum; /* per chunk: a sum whose rounding depends on the chunk */
    int chunk;
} job;

static void body(void *p, int b, int e, int worker)
{
    job *j = p;
    if (worker < 0 || worker >= j->n_threads)
        j->bad_worker = 1;
    j->chunk_end[b] = e;
    double s = 0.0;
    for (int i = b; i < e; i++) {
        j->hits[i]++;
        double v = j->x[i];
        j->y[i] = sin(v) * exp(-0.1 * v) + sqrt(v + 1.0) / 3.0;
        s += j->y[i];
    }
    j->block_sum[b / j->chunk] = s;
}

static void run(int n, int chunk, int nt, const double *x, double *y, int *ends, double *sums)
{
    job j;
    memset(&j, 0, sizeof j);
    j.x = x;
    j.y = y;
    j.hits = calloc((size_t)n + 1, sizeof(int));
    j.chunk_end = ends;
    j.n_threads = nt;
    j.block_sum = sums;
    j.chunk = chunk;
    for (int i = 0; i < n; i++)
        ends[i] = -1;
    int used = fv_parallel_for(n, chunk, nt, body, &j);
    FVT_CHECK(used >= 1 && used <= nt);
    int once = 1;
    for (int i = 0; i < n; i++)
        once &= j.hits[i] == 1;
    FVT_CHECK(once);
    FVT_CHECK(!j.bad_worker);
    free(j.hits);
}

int main(void)
{
    const int n = 10007, chunk = 97, n_chunks = (n + chunk - 1) / chunk;
    double *x = malloc(sizeof(double) * n);
    for (int i = 0; i < n; i++)
        x[i] = 0.37 * i + 1e-3 * (double)(i % 13);
    double *y1 = malloc(sizeof(double) * n), *yk = malloc(sizeof(double) * n);
    int *e1 = malloc(sizeof(int) * n), *ek = malloc(sizeof(int) * n);
    double *s1 = malloc(sizeof(double) * n_chunks), *sk = malloc(sizeof(double) * n_chunks);
    run(n, chunk, 1, x, y1, e1, s1);
    int threads[] = {2, 3, 7};
    for (int t = 0; t < 3; t++) {
        memset(yk, 0, sizeof(double) * n);
        run(n, chunk, threads[t], x, yk, ek, sk);
        FVT_CHECK(memcmp(y1, yk, sizeof(double) * n) == 0);
        FVT_CHECK(memcmp(e1, ek, sizeof(int) * n) == 0);
        FVT_CHECK(memcmp(s1, sk, sizeof(double) * n_chunks) == 0);
    }
    /* the boundaries are the fixed ones: multiples of chunk, the last one short */
    FVT_CHECK(e1[0] == chunk && e1[chunk] == 2 * chunk && e1[(n_chunks - 1) * chunk] == n);
    FVT_CHECK(e1[1] == -1);
    /* a chunk larger than n is one call; more threads than chunks are not started */
    run(5, 100, 4, x, yk, ek, sk);
    FVT_CHECK(ek[0] == 5);
    int hits[5] = {0};
    job one = {x, yk, hits, ek, 4, 0, sk, 100};
    FVT_CHECK(fv_parallel_for(5, 100, 4, body, &one) == 1);
    /* nothing to do, nonsense arguments: no call, no crash */
    FVT_CHECK(fv_parallel_for(0, 10, 3, body, NULL) == 1);
    FVT_CHECK(fv_parallel_online_cores() >= 1);
    free(x); free(y1); free(yk); free(e1); free(ek); free(s1); free(sk);
    return fvt_finish("core_parallel");
}
