/* The server's shared state: clients, cases, jobs and the worker pool.
 *
 * One mutex (srv->lock) guards every list and flag here; solving happens
 * outside it. A case is a FIFO of jobs plus a busy flag: only the worker that
 * set busy touches the case's solver, so requests of one case run in order
 * while different cases run concurrently on the pool. The ready queue holds
 * cases that have jobs and no worker. A case's first job is its OpenCase, so
 * loads requests never race the open. Clients and cases are reference-counted
 * (jobs, cases and the registry hold references) because a client can vanish
 * (liveliness lost) while its jobs are still queued or running. */
#ifndef FVS_SERVER_H
#define FVS_SERVER_H

#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <dds/dds.h>

#include "flexvlm/flexvlm.h"
#include "flexvlm_wire.h"
#include "config.h"
#include "flexvlm/clock.h"

typedef enum { FVS_JOB_OPEN = 0, FVS_JOB_LOADS, FVS_JOB_CLOSE, FVS_JOB_GAF, FVS_JOB_KINDS } fvs_job_kind;

typedef struct fvs_client fvs_client;
typedef struct fvs_case fvs_case;

typedef struct fvs_job {
    fvs_job_kind kind;
    fvs_client *client;          /* reference held */
    uint64_t seq;
    void *request;               /* owned sample: OpenCase/Loads/CloseCaseRequest */
    double t_taken;              /* monotonic seconds when taken from DDS */
    uint64_t handle;             /* dropped jobs: the case they were queued on */
    const char *dropped_why;     /* dropped jobs: why, for the error reply */
    struct fvs_job *next;
} fvs_job;

typedef struct {
    uint64_t seq;
    fvs_job_kind kind;
    void *reply;                 /* owned sample of the matching reply type */
} fvs_cached_reply;

/* Where a hello came from (origin.c): its writer's participant and the
 * host and process of that participant ("host:pid" from the DDS discovery
 * data, or the participant's GUID where it says nothing). */
typedef struct {
    dds_guid_t participant;
    char host[128];
    char process[160];
} fvs_origin;

struct fvs_client {
    uint8_t id[16];
    char hex[33];
    char name[64];
    int refs;
    int accepted;                /* handshake succeeded */
    double reap_at;              /* rejected: freed at this time (fv_monotonic_seconds) */
    int gone;                    /* liveliness lost or disposed */
    dds_instance_handle_t hello_ih;
    uint64_t session;            /* of the ClientHello that created the record */
    /* The participant that wrote the hello: requests carrying this client's
     * id from any other participant are dropped (an id in a sample is only a
     * claim; the writer's participant is what DDS, and DDS Security,
     * vouch for). verified_pub caches the last request writer checked per
     * request kind. */
    dds_guid_t participant;
    int has_participant;
    fvs_origin origin;           /* counted against max_clients_per_process / _per_host */
    dds_instance_handle_t verified_pub[FVS_JOB_KINDS];
    dds_entity_t publisher;      /* in the client's partition */
    dds_entity_t w_hello, w_open, w_loads, w_close, w_gaf;
    int n_cases;
    fvs_cached_reply *cache;     /* ring of cache_size entries */
    int cache_size;
    int cache_next;
    uint64_t *inflight;          /* seqs queued or running, cfg.max_inflight */
    double rate_tokens, rate_time;  /* token bucket of cfg.max_request_rate */
    int n_inflight;
    fvs_client *next;
};

struct fvs_case {
    uint64_t handle;
    fvs_client *owner;           /* reference held */
    char name[128];
    fv_solver *solver;           /* NULL until the OpenCase job ran */
    fv_results res;              /* reused for every solve */
    fv_dlm *dlm;                 /* doublet-lattice context of GafRequests ("dlm"), NULL until one */
    int n_nodes, n_panels;
    fvs_job *head, *tail;
    int busy;                    /* a worker holds it */
    int in_ready;                /* on the ready queue */
    int doomed;                  /* closed, failed to open, or owner gone */
    const char *doomed_why;      /* told to the requests still queued when it is freed */
    int released;                /* factorisation dropped by the budget since the last solve */
    size_t bytes;                /* fv_solver_bytes + the dlm's bytes after the last job */
    uint64_t last_used;          /* LRU stamp */
    fvs_case *next;              /* registry list */
    fvs_case *next_ready;
};

typedef struct {
    uint64_t requests, solves, cache_hits, evictions, errors, hellos_dropped;
    /* Successful loads solves by path (published in ServerPeers). */
    uint64_t factorisations, krylov_solves, krylov_steps, flow_only, same_geometry;
} fvs_counters;

/* Counts one successful loads solve by its path (under the server lock). */
static inline void fvs_count_path(fvs_counters *c, const fv_results *r)
{
    c->factorisations += r->refactorised != 0;
    c->krylov_solves += r->path == FV_PATH_KRYLOV;
    c->krylov_steps += (uint64_t)r->krylov_iterations;
    c->flow_only += r->path == FV_PATH_FLOW_ONLY;
    c->same_geometry += r->path == FV_PATH_REUSED;
}

/* Rejected handshakes: the record that carries the HelloReply lives this
 * long (the client reads the TRANSIENT_LOCAL reply once its reader matched),
 * and at most this many exist (a hello flood beyond it gets no reply). */
#define FVS_REJECT_LINGER_SEC 10.0
#define FVS_MAX_REJECTED 64

/* Another server of the pool, as seen in its ServerStatus. */
typedef struct fvs_peer {
    char id[128];
    dds_instance_handle_t ih;    /* of its ServerStatus instance in our reader */
    unsigned protocol;
    int clients;
    struct fvs_peer *next;
} fvs_peer;

typedef struct fvs_server {
    fvs_config cfg;
    pthread_mutex_t lock;
    pthread_cond_t wake;         /* workers: ready queue not empty, or stop */
    int stop;
    fvs_client *clients;
    int n_clients;
    fvs_case *cases;
    int n_cases;
    fvs_case *ready_head, *ready_tail;
    int busy_workers;
    uint64_t next_handle;
    uint64_t handle_epoch;       /* high bits of handles: differ across restarts */
    uint64_t lru_clock;
    size_t cache_bytes;
    fvs_counters count;
    double t_start;
    pthread_t *threads;
    int n_threads;
    pthread_t reaper;
    int reaper_running, reaper_stop;
    pthread_cond_t reap_wake;
    fvs_client *reap_list;
    fvs_job *dropped;            /* jobs of freed cases waiting for their error reply */

    dds_entity_t participant, domain;
    dds_domainid_t domain_id;    /* effective */
    dds_entity_t t_hello, t_hello_reply, t_open, t_open_reply, t_loads, t_loads_reply;
    dds_entity_t t_close, t_close_reply, t_gaf, t_gaf_reply, t_status, t_peers;
    dds_entity_t r_hello, r_open, r_loads, r_close, r_gaf, w_status;
    dds_entity_t r_hello_legacy;  /* hellos in the service partition: protocol-1 clients */
    dds_entity_t r_status, w_peers;  /* the pool: other servers' status, ours seen by them */
    dds_entity_t r_participants;     /* DDS discovery: the host and pid of a hello's participant */
    dds_instance_handle_t own_status_writer;
    char request_partition[FVW_PARTITION_LEN];
    fvs_peer *peers;
    int n_peers, peers_changed;
    int duplicate_id;              /* another live server has our id: we stop */
    int status_dirty;              /* publish ServerStatus now (dispatcher only) */
    double t_flood_log;
    dds_entity_t waitset, gc_wake;
} fvs_server;


/* kinds.c: one row per job kind, everything that differs between them.
 * Offsets are in bytes into the structure named; an optional field's offset
 * is 0 where the kind has none (no wire type has one at offset 0: the client
 * id is there). */
typedef struct {
    const char *name;                          /* in logs: "open", "loads", "close", "gaf" */
    const char *payload;                       /* what max_message_kb limits, named in its refusal */
    int opens_case;                            /* makes a new case, else names one by case_handle */
    int needs_solver;                          /* refused on a case still opening */
    const dds_topic_descriptor_t *request_type, *reply_type;
    size_t request_size, reply_size;
    size_t request_client, request_seq;        /* in the request */
    size_t request_handle;                     /* in the request; 0: none */
    size_t (*payload_bytes)(const void *request);  /* NULL: none */
    const char *request_name;                  /* the request type, in DDS errors */
    const char *request_topic_name, *reply_topic_name;  /* FVW_TOPIC_* */
    size_t request_topic, reply_topic;         /* its topics in fvs_server */
    size_t reader;                             /* its request reader in fvs_server */
    size_t writer;                             /* its reply writer in fvs_client */
    size_t reply_seq, reply_status, reply_message;
    size_t reply_handle;                       /* filled by an error reply; 0: not */
    size_t reply_case_name;                    /* an error reply's empty case name; 0: none */
    size_t reply_from_cache;                   /* set on a reply cache hit; 0: none */
} fvs_kind;

/* The row of kind, NULL for a value that is not one. */
const fvs_kind *fvs_kind_of(fvs_job_kind kind);
/* The entity a row's offset names in base (an fvs_server or fvs_client). */
static inline dds_entity_t *fvs_entity_at(void *base, size_t offset)
{
    return (dds_entity_t *)((char *)base + offset);
}
/* A zeroed request sample of the kind (dds_alloc), and the frees of a
 * request and a reply sample (NULL is ignored). */
void *fvs_request_alloc(fvs_job_kind kind);
void fvs_request_free(fvs_job_kind kind, void *request);
void fvs_reply_free(fvs_job_kind kind, void *reply);
/* The reader of the kind's requests; the client's reply writer of the kind;
 * the kind's name for logs. */
dds_entity_t fvs_request_reader(const fvs_server *s, fvs_job_kind kind);
dds_entity_t fvs_reply_writer(const fvs_client *c, fvs_job_kind kind);
const char *fvs_kind_name(fvs_job_kind kind);

/* server_dds.c: entities shared by all clients. */
int fvs_dds_open(fvs_server *s, fv_error *err);
void fvs_dds_close(fvs_server *s);
void fvs_publish_status(fvs_server *s);

/* clients.c (lock held unless said otherwise) */
fvs_client *fvs_client_find(fvs_server *s, const uint8_t id[16]);
/* Creates the record and its reply writers (lock NOT held: DDS calls); a
 * record for a rejected handshake (full = 0) gets only the HelloReply writer. */
fvs_client *fvs_client_create(fvs_server *s, const uint8_t id[16], const char *name, int full, fv_error *err);
void fvs_client_ref(fvs_client *c);
/* Drops one reference; a gone client with none left is unlinked and put on
 * *graveyard for fvs_client_bury outside the lock. */
void fvs_client_unref(fvs_server *s, fvs_client *c, fvs_client **graveyard);
/* Hands dead client records to the reaper thread (lock NOT held): deleting
 * their reply writers can linger up to Cyclone's WriterLingerDuration while
 * unacknowledged replies wait for a reader that is gone, and that must not
 * stall the dispatcher or a worker. Without a reaper (shutdown) inline. */
void fvs_client_bury(fvs_server *s, fvs_client *list);
int fvs_reaper_start(fvs_server *s, fv_error *err);
void fvs_reaper_stop(fvs_server *s);
int fvs_client_inflight_has(const fvs_client *c, uint64_t seq);
int fvs_client_inflight_add(fvs_server *s, fvs_client *c, uint64_t seq);
void fvs_client_inflight_remove(fvs_client *c, uint64_t seq);
const fvs_cached_reply *fvs_client_cache_find(const fvs_client *c, uint64_t seq);
/* Takes ownership of reply. */
void fvs_client_cache_put(fvs_server *s, fvs_client *c, uint64_t seq, fvs_job_kind kind, void *reply);

/* cases.c (lock held) */
fvs_case *fvs_case_find(fvs_server *s, uint64_t handle);
fvs_case *fvs_case_new(fvs_server *s, fvs_client *owner);
/* Appends a job and schedules the case if it is idle. */
void fvs_case_push(fvs_server *s, fvs_case *cs, fvs_job *j);
/* Unlinks a doomed, idle case; moves its queued jobs to s->dropped (each is
 * answered by fvs_answer_dropped once the lock is released); returns it for
 * fvs_case_free. */
void fvs_case_unlink(fvs_server *s, fvs_case *cs, fvs_client **graveyard);
void fvs_case_free(fvs_case *cs);
void fvs_job_free(fvs_job *j);
/* A worker is done with cs: frees it if doomed, else reschedules it if it
 * has more jobs. */
void fvs_case_done(fvs_server *s, fvs_case *cs, fvs_client **graveyard);
/* Drops factorisations of idle cases, least recently used first, until the
 * budget holds. Lock held; releases it around fv_solver_release. */
void fvs_cache_enforce(fvs_server *s, fvs_client **graveyard);
/* The case's memory after a job, and its LRU stamp (lock held). */
void fvs_case_account(fvs_server *s, fvs_case *cs);
/* A solving job, before it writes its reply (lock NOT held): counts its
 * case's memory and enforces the budget, so that whatever the client sends next
 * meets the evictions this job caused (enforcing only after the reply let
 * a quick next request on the idle case slip in before its eviction:
 * test_server_cache failed 1 run in 3). */
void fvs_settle_cache(fvs_server *s, fvs_case *cs);

/* Memory a case holds now: its solver and its doublet-lattice context. */
size_t fvs_case_bytes(const fvs_case *cs);

/* workers.c */
int fvs_workers_start(fvs_server *s, fv_error *err);
void fvs_workers_stop(fvs_server *s);

/* handlers.c: the runners of OpenCase, Loads and CloseCase requests, and
 * gaf_handler.c: of a GafRequest (lock NOT held, case busy; the worker
 * picks one by the job's kind, and calls the loads and GAF runners only
 * on a case whose solver exists). */
void fvs_run_open(fvs_server *s, fvs_case *cs, fvs_job *j);
void fvs_run_loads(fvs_server *s, fvs_case *cs, fvs_job *j);
void fvs_run_close(fvs_server *s, fvs_case *cs, fvs_job *j);
void fvs_run_gaf(fvs_server *s, fvs_case *cs, fvs_job *j);
/* Writes an error reply for a request that never reaches a case. */
void fvs_reply_error(fvs_server *s, fvs_client *c, fvs_job_kind kind, uint64_t seq,
                     uint64_t handle, int status, const char *msg);
/* The same, cache = 0 for a transient refusal (rate, in-flight limit) that
 * a resend of the seq must not be answered with. */
void fvs_reply_error_opt(fvs_server *s, fvs_client *c, fvs_job_kind kind, uint64_t seq,
                         uint64_t handle, int status, const char *msg, int cache);
/* Answers every job on s->dropped with an error naming why its case went
 * (lock NOT held): an accepted request always gets a reply. */
void fvs_answer_dropped(fvs_server *s);
/* Writes reply and stores it in the client's reply cache (takes ownership). */
void fvs_reply_send(fvs_server *s, fvs_client *c, fvs_job_kind kind, uint64_t seq, void *reply);
void fvs_reply_send_opt(fvs_server *s, fvs_client *c, fvs_job_kind kind, uint64_t seq, void *reply, int cache);

/* origin.c (dispatcher thread only): the builtin participant reader; the
 * origin of the writer pub of a sample taken from rd (0 if the writer is not
 * known); dropping the discovery samples of participants that left. */
int fvs_origin_open(fvs_server *s, fv_error *err);
int fvs_origin_of(fvs_server *s, dds_entity_t rd, dds_instance_handle_t pub, fvs_origin *o);
void fvs_origin_forget(fvs_server *s);

/* pool.c: the other servers of the service (dispatcher thread only). */
void fvs_pool_take(fvs_server *s);
void fvs_pool_publish(fvs_server *s);
void fvs_pool_free(fvs_server *s);

/* dispatcher.c: the DDS loop; returns when *stop_flag is set. */
void fvs_dispatch(fvs_server *s, volatile sig_atomic_t *stop_flag);

#endif
