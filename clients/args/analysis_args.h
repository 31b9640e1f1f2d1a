/* The command line the analysis sub-commands of `flexvlm` share (flutter,
 * gust): CASE.json, --json, --out, --gnuplot, the command's own options,
 * --quiet, in that order in the table and the help, parsed by fva_parse. */
#ifndef FLEXVLM_ARGS_ANALYSIS_ARGS_H
#define FLEXVLM_ARGS_ANALYSIS_ARGS_H

#include "fvargs.h"

typedef struct {
    const char *case_path, *json_path, *out_dir, *gnuplot;
    int quiet;
} fva_analysis_args;

/* What differs between the commands: the spec's program and about text,
 * the help of --json and --out, and the command's own options between
 * --gnuplot and --quiet (a table ending with FVA_END; NULL = none). */
typedef struct {
    const char *program, *about, *json_help, *out_help;
    const fva_option *extra;
} fva_analysis_spec;

/* *a cleared (gnuplot "gnuplot"), then fva_parse. */
fva_result fva_parse_analysis(const fva_analysis_spec *as, int argc, char **argv, fva_analysis_args *a);

#endif
