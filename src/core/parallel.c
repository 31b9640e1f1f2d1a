/* fv_parallel_for (parallel.h): threads started per call, chunks handed out
 * by an atomic counter. Starting a thread costs tens of microseconds,
 * negligible against the O(N^2) sweeps that use it; a persistent pool would
 * need state outside the caller's handle.
 *
 * The caller waits for the chunks, not for the threads: on a loaded machine
 * a helper thread may be scheduled only after the caller has done all the
 * work, and joining it would cost a scheduler time slice (measured: ~0.1 s
 * per call at load 14 on 2 cores). So the helpers are detached and the loop
 * state lives on the heap with a reference count: a helper that starts late
 * finds no chunk left, drops its reference and ends without ever touching
 * fn or ctx. */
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
    pthread_mutex_t mu;
    pthread_cond_t all_done;
    int done;   /* chunks finished, under mu */
    int refs;   /* caller + helpers still holding the state, under mu */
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
        pthread_mutex_lock(&L->mu);
        if (++L->done == L->n_chunks)
            pthread_cond_broadcast(&L->all_done);
        pthread_mutex_unlock(&L->mu);
    }
}

static void release(shared_loop *L)
{
    pthread_mutex_lock(&L->mu);
    int last = --L->refs == 0;
    pthread_mutex_unlock(&L->mu);
    if (last) {
        pthread_mutex_destroy(&L->mu);
        pthread_cond_destroy(&L->all_done);
        free(L);
    }
}

static void *worker_main(void *p)
{
    worker_arg a = *(worker_arg *)p;
    free(p);
    run_chunks(a.loop, a.worker);
    release(a.loop);
    return NULL;
}

static void run_alone(int n, int chunk, fv_range_fn fn, void *ctx)
{
    for (int b = 0; b < n; b += chunk)
        fn(ctx, b, n - b < chunk ? n : b + chunk, 0);
}

int fv_parallel_for(int n, int chunk, int n_threads, fv_range_fn fn, void *ctx)
{
    if (n <= 0 || !fn)
        return 1;
    if (chunk < 1)
        chunk = 1;
    int n_chunks = (int)(((long)n + chunk - 1) / chunk);
    int nt = n_threads < 1 ? 1 : n_threads;
    if (nt > n_chunks)
        nt = n_chunks;
    if (nt > FV_PARALLEL_MAX_THREADS)
        nt = FV_PARALLEL_MAX_THREADS;
    shared_loop *L = nt > 1 ? malloc(sizeof *L) : NULL;
    if (!L) { /* one thread (or no memory for more): the same chunks in order */
        run_alone(n, chunk, fn, ctx);
        return 1;
    }
    L->n = n;
    L->chunk = chunk;
    L->n_chunks = n_chunks;
    L->fn = fn;
    L->ctx = ctx;
    atomic_init(&L->next, 0);
    pthread_mutex_init(&L->mu, NULL);
    pthread_cond_init(&L->all_done, NULL);
    L->done = 0;
    L->refs = 1;
    pthread_attr_t attr;
    int have_attr = pthread_attr_init(&attr) == 0 &&
                    pthread_attr_setdetachstate(&attr, PTHREAD_CREATE_DETACHED) == 0;
    int started = 1;
    for (int w = 1; w < nt && have_attr; w++) {
        worker_arg *a = malloc(sizeof *a);
        if (!a)
            break;
        a->loop = L;
        a->worker = w;
        pthread_mutex_lock(&L->mu);
        L->refs++;
        pthread_mutex_unlock(&L->mu);
        pthread_t tid;
        if (pthread_create(&tid, &attr, worker_main, a) != 0) {
            free(a);
            pthread_mutex_lock(&L->mu);
            L->refs--;
            pthread_mutex_unlock(&L->mu);
            break;
        }
        started++;
    }
    if (have_attr)
        pthread_attr_destroy(&attr);
    run_chunks(L, 0);
    pthread_mutex_lock(&L->mu);
    while (L->done < L->n_chunks)
        pthread_cond_wait(&L->all_done, &L->mu);
    pthread_mutex_unlock(&L->mu);
    release(L);
    return started;
}

int fv_parallel_threads_for(int n_threads, double work, double min_work)
{
    if (n_threads <= 1 || !(work > 0.0) || !(min_work > 0.0))
        return 1;
    double k = work / min_work;
    return k < 1.0 ? 1 : (k < (double)n_threads ? (int)k : n_threads);
}

int fv_parallel_online_cores(void)
{
    long c = sysconf(_SC_NPROCESSORS_ONLN);
    return c >= 1 ? (c > FV_PARALLEL_MAX_THREADS ? FV_PARALLEL_MAX_THREADS : (int)c) : 1;
}
