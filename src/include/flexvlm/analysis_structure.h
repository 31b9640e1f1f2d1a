/* The seams the flutter and gust analyses (flutter_analysis.h,
 * gust_analysis.h) take their structure and their progress lines through.
 * The library builds only the beam; a program that offers CalculiX (or
 * another fv_structure_solver) passes its own builder and modes here, so the
 * analyses never depend on a structural client, and prints the lines where it
 * wants them, so the library never prints. */
#ifndef FLEXVLM_ANALYSIS_STRUCTURE_H
#define FLEXVLM_ANALYSIS_STRUCTURE_H

#include "flexvlm.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Builds the fresh, undeformed structure of case c on mesh m into *out. */
typedef int (*fv_structure_make_fn)(void *ctx, const fv_case *c, const fv_mesh *m, fv_structure_solver *out,
                                    fv_error *err);
/* n_modes normal modes of st about the state of its last solve (the
 * undeformed linear modes before any; prestressed or not per
 * c->flutter.prestress), on the aerodynamic nodes. */
typedef int (*fv_structure_modes_fn)(void *ctx, const fv_case *c, fv_structure_solver *st, int n_modes,
                                     fv_modes *out, fv_error *err);
/* One progress line (no newline), valid only during the call. */
typedef void (*fv_line_fn)(void *ctx, const char *line);

/* The defaults of both seams (ctx unused): the built-in beam of the case,
 * FV_ERR_INVALID naming structure.model for any other model. */
int fv_analysis_beam_make(void *ctx, const fv_case *c, const fv_mesh *m, fv_structure_solver *out, fv_error *err);
int fv_analysis_beam_modes(void *ctx, const fv_case *c, fv_structure_solver *st, int n_modes, fv_modes *out,
                           fv_error *err);

#ifdef __cplusplus
}
#endif

#endif
