/* The structural client programs (flexvlm-beam, flexvlm-ccx) are one program
 * with a different structure solver: read the case, mesh it, connect to the
 * server, open the case, check the server's mesh is ours, run the shared
 * coupling loop with the DDS aero adapter, publish every iteration on the
 * monitor topic, write the JSON summary and the VTK series. This library is
 * that program; each client supplies only how to build its structure and
 * its own command-line options. */
#ifndef FLEXVLM_COSIM_H
#define FLEXVLM_COSIM_H

#include "flexvlm/flexvlm.h"
#include "flexvlm/coupling.h"
#include "flexvlm/analysis_structure.h"
#include "coupling_opts.h"

#include <stdio.h>

typedef struct {
    const char *case_path, *json_path, *out_dir;
    const char *name;           /* client name shown by the server and monitor */
    fva_coupling overrides;     /* --acceleration ... --max-iterations */
    double call_timeout;        /* s per server request attempt, > 0 overrides */
    double connect_timeout;     /* s to find the server, > 0 overrides */
    int domain_id;              /* -1 = FLEXVLM_DOMAIN_ID or the DDS default */
    const char *server;         /* server of the pool to use; NULL = FLEXVLM_SERVER or least loaded */
    double reconnect_timeout;   /* s to wait for a restarted server; 0 = give up at once */
    const char *checkpoint;     /* checkpoint file (default DIR/<case>.checkpoint.json with --out) */
    int resume;                 /* continue from the checkpoint's converged increment */
    int flutter;                /* the case's flutter analyses after the equilibrium */
    int gust;                   /* the case's gust analysis after the equilibrium (needs out_dir) */
    const char *gnuplot;        /* gnuplot program for the flutter plots; NULL = from PATH */
    int quiet;
} fvcosim_args;

/* What a structural client plugs in. */
typedef struct {
    const char *program;        /* "flexvlm-beam" (messages, default name) */
    fv_struct_model model;      /* the structure.model the case must have */
    const char *model_name;     /* "beam", "calculix" */
    void *ctx;
    int (*create)(void *ctx, const fv_case *c, const fv_mesh *m, fv_structure_solver *out, fv_error *err);
    /* Its normal modes for --flutter / --gust (NULL = the beam's, fv_analysis_beam_modes). */
    fv_structure_modes_fn modes;
    /* Extra summary lines after the run, to say (may be NULL). */
    void (*summary)(void *ctx, const fv_structure_solver *st, FILE *say);
} fvcosim_structure;

/* The options every structural client shares (--json, --out, --name,
 * --domain, timeouts, --checkpoint, --resume, --flutter, --gust, --gnuplot,
 * --quiet), targets in a; the coupling overrides are
 * fva_coupling_table(&a->overrides, ...). */
enum { FVCOSIM_TABLE_LEN = 15 };
void fvcosim_args_init(fvcosim_args *a);
void fvcosim_option_table(fvcosim_args *a, fva_option out[FVCOSIM_TABLE_LEN]);
/* Parses argv for a client: its own options (may be NULL), the shared ones
 * and the coupling overrides; returns the fva_parse result. */
fva_result fvcosim_parse(const char *program, const char *about, const fva_option *own, int argc, char **argv,
                         fvcosim_args *a);

/* SIGINT/SIGTERM handling (cosim_signal.c): fvcosim_run installs it; the
 * signal number received, 0 if none. */
void fvcosim_catch_signals(void);
int fvcosim_signal(void);
const char *fvcosim_signal_name(int sig);

/* Exit status: 0 converged (and with --flutter the flutter analyses done,
 * flutter found or not), 1 failed (message on stderr), 2 bad usage, case or
 * output path (or a flutter analysis refusing the case, as `flexvlm
 * flutter` exits 2); 128 + the signal after SIGINT/SIGTERM (130, 143), with
 * the partial summary written and the resume command printed. */
int fvcosim_run(const fvcosim_args *a, const fvcosim_structure *s);

/* The main of a structural client program: fva_program_start, its
 * arguments (own: its own options, may be NULL) through fvcosim_parse,
 * ready (may be NULL) checking its own options before any work (a non-zero
 * exit status ends the program there), fvcosim_run, then fva_finish.
 * Returns the exit status. */
int fvcosim_main(const fvcosim_structure *s, const char *about, const fva_option *own, int (*ready)(void *ctx),
                 int argc, char **argv);

#endif
