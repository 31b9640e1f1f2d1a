/* fv_parallel_for (parallel.h): threads started per call and joined before it
 * returns, chunks handed out by an atomic counter. Starting a thread costs
 * tens of microseconds, negligible against the O(N^2) sweeps that use it;
 * a persistent pool would need state outside the caller's handle. */
#include "parallel.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <unistd.h>

#define FV_PARALLEL_MAX_THREADS 256

typedef struct {
    int n, chunk, n_chunks;
    fv_range_fn fn;
    void *ctx;
    atomic_int next;
} shared_loop;

typedef struct {
    shared_loop *loop;
    int worker;
} worker_arg;

static void run_chunks(shared_loop *L, int worker)
{
    for (;;) {
        int c = atomic_fetch_add_explicit(&L->next, 1, memory_order_relaxed);
        if (c >= L->n_chunks)
            return;
        int b = c * L->chunk;
        int e = L->n - b < L->chunk ? L->n : b + L->chunk;
        L->fn(L->ctx, b, e, worker);
    }
}

static void *worker_main(void *p)
{
    worker_arg *a = p;
    run_chunks(a->loop, a->worker);
    return NULL;
}

int fv_parallel_for(int n, int chunk, int n_threads, fv_range_fn fn, void *ctx)
{
    if (n <= 0 || !fn)
        return 1;
    if (chunk < 1)
        chunk = 1;
    shared_loop L;
    L.n = n;
    L.chunk = chunk;
    L.n_chunks = (int)(((long)n + chunk - 1) / chunk);
    L.fn = fn;
    L.ctx = ctx;
    atomic_init(&L.next, 0);
    int nt = n_threads < 1 ? 1 : n_threads;
    if (nt > L.n_chunks)
        nt = L.n_chunks;
    if (nt > FV_PARALLEL_MAX_THREADS)
        nt = FV_PARALLEL_MAX_THREADS;
    pthread_t tid[FV_PARALLEL_MAX_THREADS];
    worker_arg arg[FV_PARALLEL_MAX_THREADS];
    int started = 1;
    for (int w = 1; w < nt; w++) {
        arg[w].loop = &L;
        arg[w].worker = w;
        if (pthread_create(&tid[w], NULL, worker_main, &arg[w]) != 0)
            break;
        started++;
    }
    run_chunks(&L, 0);
    for (int w = 1; w < started; w++)
        pthread_join(tid[w], NULL);
    return started;
}

int fv_parallel_online_cores(void)
{
    long c = sysconf(_SC_NPROCESSORS_ONLN);
    return c >= 1 ? (c > FV_PARALLEL_MAX_THREADS ? FV_PARALLEL_MAX_THREADS : (int)c) : 1;
}
