/* A case with load_cases runs each load case as the case it stands for
 * (fv_load_case_json: the case file with the load case's flow and trim).
 * `flexvlm solve`, `flexvlm coupled` and the structural clients derive those
 * cases with fv_load_case_case (flexvlm/load_cases.h), the coupled ones
 * through fva_load_case_coupled, and warn about their Mach numbers and name
 * their outcomes with fva_load_case_begin: one place for every program. */
#ifndef FLEXVLM_ARGS_LOAD_CASE_EXPAND_H
#define FLEXVLM_ARGS_LOAD_CASE_EXPAND_H

#include "coupling_opts.h"

#include "flexvlm/load_cases.h"

/* Load case k of c (case_text: the file c was read from) as its own case
 * ck (fv_load_case_case) made ready for a coupled run: files relative to
 * the folder of case_path and the coupling overrides applied. On failure ck
 * holds nothing. */
int fva_load_case_coupled(const char *case_text, const fv_case *c, int k, const char *case_path,
                          const fva_coupling *overrides, fv_case *ck, fv_error *err);

/* out named after ck with the load case's flow (not yet computed), and the
 * Mach warning of load case k, if any, on standard error after "program: ". */
void fva_load_case_begin(const char *program, const fv_case *c, int k, const fv_case *ck, fv_load_case_outcome *out);

#endif
