/* The analyses a program runs for a case's flutter object, with the mesh
 * they are about, held together so that `flexvlm flutter` and the run
 * layer's fv_run_flutter_json set them up and free them the same way. */
#ifndef FLEXVLM_FLUTTER_RUNS_H
#define FLEXVLM_FLUTTER_RUNS_H

#include "flexvlm/flutter_analysis.h"

typedef struct {
    fv_mesh m;
    fv_flutter_analysis main_run, und;
    int have_und;               /* und holds the undeformed comparison */
} fvfl_flutter_runs;

/* *r cleared, the case's mesh built and fv_flutter_analysis_case_run with
 * o. fvfl_flutter_runs_free *r afterwards, also after a failure. */
int fvfl_flutter_runs_make(const fv_case *c, const fv_flutter_analysis_opts *o, fvfl_flutter_runs *r, fv_error *err);
void fvfl_flutter_runs_free(fvfl_flutter_runs *r);

#endif
