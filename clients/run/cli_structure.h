/* The structure a case names, for the in-process runs (`flexvlm coupled`,
 * `flexvlm flutter`, `flexvlm gust`): the built-in beam, or CalculiX when
 * this program was built with the flexvlm_ccx library; and its normal modes
 * about its current state. The flutter and gust analyses of the library take
 * it through their structure seams (flexvlm/analysis_structure.h). */
#ifndef FLEXVLM_RUN_CLI_STRUCTURE_H
#define FLEXVLM_RUN_CLI_STRUCTURE_H

#include "flexvlm/flexvlm.h"

/* ccx: the ccx program (NULL = from PATH). */
int fv_run_make_structure(const fv_case *c, const fv_mesh *m, const char *ccx, fv_structure_solver *st, fv_error *err);
/* n_modes normal modes about the state of the last solve (the undeformed
 * linear modes before any), on the aerodynamic nodes. */
int fv_run_structure_modes(const fv_case *c, fv_structure_solver *st, int n_modes, fv_modes *out, fv_error *err);
/* The two above as fv_structure_make_fn / fv_structure_modes_fn, ctx the
 * ccx program (a const char *, NULL = from PATH). */
int fv_run_structure_make_seam(void *ccx, const fv_case *c, const fv_mesh *m, fv_structure_solver *st, fv_error *err);
int fv_run_structure_modes_seam(void *ccx, const fv_case *c, fv_structure_solver *st, int n_modes, fv_modes *out,
                                fv_error *err);

#endif
