/* The case registry, per-case job FIFOs, the ready queue and the LRU
 * factorisation budget. Everything here runs with srv->lock held but
 * fvs_settle_cache, which takes it. Cases are few (bounded by max_clients x
 * max_cases_per_client), so a linked list is the registry; a lookup is a
 * short scan. */
#include "server.h"
#include "log.h"

#include <stdlib.h>
#include <string.h>

void fvs_job_free(fvs_job *j)
{
    if (!j)
        return;
    fvs_request_free(j->kind, j->request);
    free(j);
}

size_t fvs_case_bytes(const fvs_case *cs)
{
    size_t b = cs->solver ? fv_solver_bytes(cs->solver) : 0;
    if (cs->dlm) {
        fv_dlm_stats st;
        fv_dlm_get_stats(cs->dlm, &st);
        b += st.bytes;
    }
    return b;
}

fvs_case *fvs_case_find(fvs_server *s, uint64_t handle)
{
    for (fvs_case *c = s->cases; c; c = c->next)
        if (c->handle == handle && !c->doomed)
            return c;
    return NULL;
}

fvs_case *fvs_case_new(fvs_server *s, fvs_client *owner)
{
    fvs_case *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    c->handle = s->handle_epoch | (++s->next_handle & 0xffffffffffffULL);
    c->owner = owner;
    fvs_client_ref(owner);
    owner->n_cases++;
    c->next = s->cases;
    s->cases = c;
    s->n_cases++;
    return c;
}

static void ready_append(fvs_server *s, fvs_case *cs)
{
    cs->next_ready = NULL;
    if (s->ready_tail)
        s->ready_tail->next_ready = cs;
    else
        s->ready_head = cs;
    s->ready_tail = cs;
    cs->in_ready = 1;
    pthread_cond_signal(&s->wake);
}

void fvs_case_push(fvs_server *s, fvs_case *cs, fvs_job *j)
{
    j->next = NULL;
    if (cs->tail)
        cs->tail->next = j;
    else
        cs->head = j;
    cs->tail = j;
    if (!cs->busy && !cs->in_ready)
        ready_append(s, cs);
}

void fvs_case_unlink(fvs_server *s, fvs_case *cs, fvs_client **graveyard)
{
    for (fvs_case **pp = &s->cases; *pp; pp = &(*pp)->next)
        if (*pp == cs) {
            *pp = cs->next;
            s->n_cases--;
            break;
        }
    if (cs->in_ready) {
        fvs_case *prev = NULL;
        for (fvs_case *r = s->ready_head; r; prev = r, r = r->next_ready)
            if (r == cs) {
                if (prev)
                    prev->next_ready = r->next_ready;
                else
                    s->ready_head = r->next_ready;
                if (s->ready_tail == r)
                    s->ready_tail = prev;
                break;
            }
        cs->in_ready = 0;
    }
    /* Queued jobs were accepted: they keep their client reference and
     * in-flight seq until fvs_answer_dropped replies (outside the lock). */
    for (fvs_job *j = cs->head; j; j = j->next) {
        j->handle = cs->handle;
        j->dropped_why = cs->doomed_why ? cs->doomed_why : "case closed while this request was queued";
    }
    if (cs->head) {
        cs->tail->next = s->dropped;
        s->dropped = cs->head;
    }
    cs->head = cs->tail = NULL;
    s->cache_bytes -= cs->bytes;
    cs->bytes = 0;
    cs->owner->n_cases--;
    fvs_client_unref(s, cs->owner, graveyard);
    cs->owner = NULL;
}

void fvs_case_free(fvs_case *cs)
{
    if (!cs)
        return;
    fv_solver_destroy(cs->solver);
    fv_dlm_destroy(cs->dlm);
    fv_results_free(&cs->res);
    free(cs);
}

void fvs_case_done(fvs_server *s, fvs_case *cs, fvs_client **graveyard)
{
    cs->busy = 0;
    if (cs->doomed) {
        fvs_case_unlink(s, cs, graveyard);
        fvs_case_free(cs);
    } else if (cs->head && !cs->in_ready) {
        ready_append(s, cs);
    }
}

void fvs_cache_enforce(fvs_server *s, fvs_client **graveyard)
{
    size_t budget = s->cfg.cache_budget_bytes;
    while (s->cache_bytes > budget) {
        fvs_case *victim = NULL;
        for (fvs_case *c = s->cases; c; c = c->next)
            /* A case on the ready queue is about to be taken by a worker,
             * which does not look at busy: releasing its solver under that
             * worker crashed the server under load (tests/reliability). */
            if (!c->busy && !c->in_ready && !c->doomed && !c->released && c->solver &&
                (!victim || c->last_used < victim->last_used))
                victim = c;
        if (!victim)
            return;  /* everything left is in use or already released */
        victim->busy = 1;
        pthread_mutex_unlock(&s->lock);
        fv_solver_release(victim->solver);
        /* the doublet-lattice factorisations go too: rebuilt on the next GafRequest */
        fv_dlm_destroy(victim->dlm);
        victim->dlm = NULL;
        size_t now = fvs_case_bytes(victim);
        pthread_mutex_lock(&s->lock);
        fvs_log(FVS_LOG_DEBUG, "evict case %016llx: %zu -> %zu bytes",
                (unsigned long long)victim->handle, victim->bytes, now);
        s->cache_bytes -= victim->bytes;
        victim->bytes = now;
        s->cache_bytes += now;
        victim->released = 1;
        s->count.evictions++;
        fvs_case_done(s, victim, graveyard);
    }
}

void fvs_case_account(fvs_server *s, fvs_case *cs)
{
    if (cs->doomed || !cs->solver)
        return;
    size_t b = fvs_case_bytes(cs);
    s->cache_bytes = s->cache_bytes - cs->bytes + b;
    cs->bytes = b;
    cs->last_used = ++s->lru_clock;
    cs->released = 0;
}

void fvs_settle_cache(fvs_server *s, fvs_case *cs)
{
    fvs_client *graveyard = NULL;
    pthread_mutex_lock(&s->lock);
    fvs_case_account(s, cs);
    fvs_cache_enforce(s, &graveyard);
    pthread_mutex_unlock(&s->lock);
    fvs_client_bury(s, graveyard);
}
