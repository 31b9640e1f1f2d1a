/* The coupling overrides every coupled program accepts (`flexvlm coupled`,
 * flexvlm-beam, flexvlm-ccx): --acceleration, --relaxation, --tolerance,
 * --increments, --max-iterations. One table, one place that applies them to
 * a case and re-validates it. */
#ifndef FLEXVLM_ARGS_COUPLING_OPTS_H
#define FLEXVLM_ARGS_COUPLING_OPTS_H

#include "fvargs.h"

#include "flexvlm/case.h"

typedef struct {
    int acceleration;             /* fv_accel, -1 = the case's */
    double relaxation, tolerance; /* NAN = the case's */
    int increments, max_iterations;  /* -1 = the case's */
} fva_coupling;

enum { FVA_COUPLING_TABLE_LEN = 6 };

void fva_coupling_init(fva_coupling *k);
/* Fills out[] (FVA_COUPLING_TABLE_LEN entries, the last FVA_END) with the
 * options, their targets in k. */
void fva_coupling_table(fva_coupling *k, fva_option out[FVA_COUPLING_TABLE_LEN]);
/* Applies the given overrides to c->coupling and validates the case again
 * (e.g. --max-iterations below the case's min_iterations lowers the latter;
 * what else is inconsistent is named). */
int fva_coupling_apply(const fva_coupling *k, fv_case *c, fv_error *err);

#endif
