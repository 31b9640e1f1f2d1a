/* The results of a gust analysis (gust_analysis.h) as `flexvlm gust`
 * writes them and flexvlm-beam --gust writes the same (docs/GUST.md): the
 * envelope of the totals and the --json document. */
#ifndef FLEXVLM_CLI_GUST_WRITE_H
#define FLEXVLM_CLI_GUST_WRITE_H

#include "flexvlm/gust_analysis.h"

#include <stdio.h>

/* Envelope of the totals (1 g + increment) over every gust and sign: value
 * and the gradient giving it. */
typedef struct {
    double max[FV_GQ_N], min[FV_GQ_N], H_max[FV_GQ_N], H_min[FV_GQ_N];
} fvfl_gust_envelope;

void fvfl_gust_envelope_of(const fv_case *c, const fv_gust_analysis *g, fvfl_gust_envelope *e);
/* The --json document (und: the undeformed analysis of compare, may be
 * NULL) to path, "-" = standard output; never half-written. */
int fvfl_gust_write_json(const char *path, const fv_case *c, const fv_gust_analysis *g, const fv_gust_analysis *und,
                           fv_error *err);

/* What `flexvlm gust` and flexvlm-beam --gust write. */
typedef struct {
    const char *out_dir;        /* CSV tables and plots, NULL = none */
    const char *json_path;      /* results JSON, NULL = none, "-" = standard output */
    const char *gnuplot;        /* gnuplot program for the plots */
    int quiet;                  /* no "wrote ..." lines */
    const char *program;        /* prefix of warnings */
} fvfl_gust_outputs;

/* --out's files (DIR/<case>_gust_{time,envelope,stations}.csv and the
 * _gust_{time,envelope,correlated} plots, the undeformed set as
 * <case>_undeformed_gust_*) and the folder added to a run's outputs. */
int fvfl_gust_plan_outputs(fv_output_plan *p, const char *out_dir, const fv_case *c, fv_error *err);
/* After the analyses: the summary lines to say, the files of --out (a plot
 * that cannot be made is a warning), then the JSON. und may be NULL. */
int fvfl_gust_deliver(const fvfl_gust_outputs *w, FILE *say, const fv_case *c, const fv_gust_analysis *g,
                        const fv_gust_analysis *und, fv_error *err);

#endif
