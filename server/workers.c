/* The worker pool: each thread takes the case at the head of the ready
 * queue, runs that case's oldest job without the lock, then reschedules the
 * case behind the others if it has more work. One job at a time per case
 * keeps a case's requests in order; round-robin over cases keeps a long
 * factorisation of one case from holding up the cheap requests of another. */
#include "server.h"
#include "log.h"

#include <stdlib.h>
#include <string.h>

/* The runner of each job kind, the one column of a kind's row that is not
 * in kinds.c: the runners reply through code that reads that table, so they
 * are named here, above both. */
static void (*const RUN[FVS_JOB_KINDS])(fvs_server *s, fvs_case *cs, fvs_job *j) = {
    [FVS_JOB_OPEN] = fvs_run_open,
    [FVS_JOB_LOADS] = fvs_run_loads,
    [FVS_JOB_CLOSE] = fvs_run_close,
    [FVS_JOB_GAF] = fvs_run_gaf,
};

/* One job by its kind (lock NOT held, case busy). */
static void run_job(fvs_server *s, fvs_case *cs, fvs_job *j)
{
    const fvs_kind *k = fvs_kind_of(j->kind);
    if (!k || !RUN[j->kind])
        return;
    if (k->needs_solver && !cs->solver) {  /* a guessed handle of a case still opening */
        fvs_reply_error(s, j->client, j->kind, j->seq, cs->handle, flexvlm_STATUS_UNKNOWN_CASE,
                        "case_handle: case is not open");
        return;
    }
    RUN[j->kind](s, cs, j);
}

static void *worker_main(void *arg)
{
    fvs_server *s = arg;
    pthread_mutex_lock(&s->lock);
    for (;;) {
        while (!s->stop && !s->ready_head)
            pthread_cond_wait(&s->wake, &s->lock);
        if (s->stop)
            break;
        fvs_case *cs = s->ready_head;
        s->ready_head = cs->next_ready;
        if (!s->ready_head)
            s->ready_tail = NULL;
        cs->in_ready = 0;
        cs->busy = 1;
        fvs_job *j = cs->head;
        cs->head = j->next;
        if (!cs->head)
            cs->tail = NULL;
        s->busy_workers++;
        pthread_mutex_unlock(&s->lock);

        run_job(s, cs, j);

        fvs_client *graveyard = NULL;
        pthread_mutex_lock(&s->lock);
        s->busy_workers--;
        fvs_client_inflight_remove(j->client, j->seq);
        fvs_client_unref(s, j->client, &graveyard);
        fvs_case_account(s, cs);
        fvs_case_done(s, cs, &graveyard);
        fvs_cache_enforce(s, &graveyard);
        pthread_mutex_unlock(&s->lock);
        fvs_job_free(j);
        fvs_answer_dropped(s);
        fvs_client_bury(s, graveyard);
        dds_set_guardcondition(s->gc_wake, true);  /* status changed */
        pthread_mutex_lock(&s->lock);
    }
    pthread_mutex_unlock(&s->lock);
    return NULL;
}

int fvs_workers_start(fvs_server *s, fv_error *err)
{
    s->threads = calloc((size_t)s->cfg.workers, sizeof *s->threads);
    if (!s->threads)
        return fv_fail(err, FV_ERR_NOMEM, "worker threads: out of memory");
    for (int i = 0; i < s->cfg.workers; i++) {
        if (pthread_create(&s->threads[i], NULL, worker_main, s) != 0) {
            fvs_workers_stop(s);
            return fv_fail(err, FV_ERR_EXTERNAL, "worker thread %d could not be started", i);
        }
        s->n_threads++;
    }
    return FV_OK;
}

void fvs_workers_stop(fvs_server *s)
{
    pthread_mutex_lock(&s->lock);
    s->stop = 1;
    pthread_cond_broadcast(&s->wake);
    pthread_mutex_unlock(&s->lock);
    for (int i = 0; i < s->n_threads; i++)
        pthread_join(s->threads[i], NULL);
    free(s->threads);
    s->threads = NULL;
    s->n_threads = 0;
}
