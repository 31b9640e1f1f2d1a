/* A deterministic parallel-for for the library's hot loops (internal header).
 *
 * fv_parallel_for runs fn(ctx, begin, end, worker) over [0, n) cut into
 * contiguous chunks of `chunk` items (the last may be shorter). The chunk
 * boundaries depend only on n and chunk, never on the thread count, and every
 * chunk is run by exactly one thread; so if fn computes each output element
 * from its inputs alone (partition by output, no cross-chunk reductions), the
 * results are bitwise the same for any number of threads, 1 included. Which
 * thread runs which chunk is decided at run time (the next free thread takes
 * the next chunk, which keeps both cores busy on a loaded machine); only
 * per-worker scratch may depend on it: `worker` is in [0, n_threads) and no
 * two concurrent calls of fn share a worker index.
 *
 * n_threads is the caller's explicit choice (no global setting); values < 1
 * mean 1. The calling thread is worker 0 and takes chunks too, and returns
 * once every chunk is done (helper threads that started too late to take
 * one end on their own). If a thread cannot be started, the threads that
 * did start (at least the caller) run every chunk: the results are the
 * same, only slower. */
#ifndef FV_PARALLEL_H
#define FV_PARALLEL_H

typedef void (*fv_range_fn)(void *ctx, int begin, int end, int worker);

/* Returns the number of threads started (>= 1, the caller included). */
int fv_parallel_for(int n, int chunk, int n_threads, fv_range_fn fn, void *ctx);

/* Threads worth starting for `work` units when each thread should get at
 * least `min_work` (a thread costs tens of microseconds to start, and on a
 * loaded machine far more to wait for): min(n_threads, work / min_work),
 * at least 1. */
int fv_parallel_threads_for(int n_threads, double work, double min_work);

/* Online processors (>= 1): the default a caller may offer its users. */
int fv_parallel_online_cores(void);

#endif
