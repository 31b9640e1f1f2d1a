/* What every flutter program (`flexvlm flutter`, `flexvlm-beam --flutter`,
 * `flexvlm-ccx --flutter`) does with finished analyses: the summary lines,
 * the files of flutter_write.h under one naming, the results JSON and the
 * Nastran deck; and the check of those paths before any work. */
#ifndef FLEXVLM_CLI_FLUTTER_DELIVER_H
#define FLEXVLM_CLI_FLUTTER_DELIVER_H

#include "flexvlm/flutter_analysis.h"
#include "flexvlm/io.h"

#include <stddef.h>

typedef struct {
    const char *json_path;      /* results JSON, NULL = none, "-" = standard output */
    const char *out_dir;        /* CSV, plots, ParaView series; NULL = none */
    const char *gnuplot;        /* gnuplot program for the plots */
    const char *nastran;        /* Nastran SOL 145 deck path, NULL = none */
    int quiet;                  /* no "wrote ..." lines */
    int stdout_taken;           /* standard output carries another JSON (a client's --json -): lines to stderr */
} fvfl_flutter_outputs;

/* Before the work: json_path defaults to DIR/<case>_flutter.json with
 * out_dir (the name is kept in json_buf); the folder made and writable, the
 * JSON and the deck writable and none of the inputs (NULL-terminated).
 * FV_ERR_INVALID naming the option otherwise. */
int fvfl_flutter_check_outputs(fvfl_flutter_outputs *w, const fv_case *c, const char *const *inputs,
                                 char *json_buf, size_t n, fv_error *err);
/* The same paths added to a run's outputs p (checked there with the run's
 * other outputs: fv_output_plan_check): the folder, every file written
 * into it, the JSON and the deck. */
int fvfl_flutter_plan_outputs(fvfl_flutter_outputs *w, const fv_case *c, fv_output_plan *p, char *json_buf,
                                size_t n, fv_error *err);
/* After the work: summary on standard output (standard error when the JSON
 * goes there), then DIR/<case>_* (und, may be NULL: DIR/<case>_undeformed_*),
 * the JSON, the deck (main_run->nastran). */
int fvfl_flutter_deliver(const fvfl_flutter_outputs *w, const fv_case *c, const fv_mesh *m,
                           const fv_flutter_analysis *main_run, const fv_flutter_analysis *und, fv_error *err);

#endif
