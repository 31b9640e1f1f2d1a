/* Shared by the run layer's sources: a case parsed from JSON for one run. */
#ifndef FLEXVLM_RUN_INTERNAL_H
#define FLEXVLM_RUN_INTERNAL_H

#include "flexvlm_run.h"
#include "flexvlm_intree/validated.h"

/* fv_case_parse_json, then the one-flight-point rule (load_cases refused).
 * The case has then passed fv_case_validate: the run layer builds its mesh
 * and solver with the _validated entries. */
int fvr_parse_case(const char *case_json, fv_case *c, fv_error *err);

#endif
