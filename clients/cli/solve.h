/* `flexvlm solve`: the options (cmd_solve.c parses them) and the run of a
 * case with load_cases (solve_load_cases.c). */
#ifndef FLEXVLM_CLI_SOLVE_H
#define FLEXVLM_CLI_SOLVE_H

#include "flexvlm/flexvlm.h"

typedef struct {
    const char *case_path, *nodes_path, *out_dir, *json_path;
    int quiet, no_files;
} cli_solve_options;

/* Every load case of c (read from o->case_path) solved rigidly on the case's
 * nodes (or --nodes), one solver per Mach number so that the load cases of
 * one Mach share one factorisation; per-case files as `flexvlm solve` of the
 * load case's own case, then the tables and the envelope. Returns the exit
 * status. */
int cli_solve_load_cases(const cli_solve_options *o, const fv_case *c);

#endif
