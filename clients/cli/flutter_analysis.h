/* The analyses behind `flexvlm flutter`: the static aeroelastic equilibrium
 * when asked (fv_coupled_run, as `flexvlm coupled`), the normal modes about
 * the state, Q(k) of the case's unsteady aerodynamics on the analysed
 * geometry, and the p-k / g sweep; or, matched, all of it again at every
 * speed of the sweep. */
#ifndef FLEXVLM_CLI_FLUTTER_ANALYSIS_H
#define FLEXVLM_CLI_FLUTTER_ANALYSIS_H

#include "flexvlm/flexvlm.h"

typedef struct {
    int deformed;               /* about a static equilibrium */
    int matched;                /* re-solved at every speed */
    int has_static;
    double static_speed;        /* speed of the static state reported */
    double tip[3], CL;          /* static state (deformed: of the case's flow; matched: at flutter) */
    int n_nodes;
    double *xyz;                /* 3 n_nodes geometry the modes and Q(k) are about (owned) */
    fv_modes modes;
    fv_gaf gaf;
    fv_flutter_result res;
    double seconds;             /* wall-clock of the analysis */
    char *nastran;              /* Nastran SOL 145 deck of the analysed wing when asked (owned) */
} fv_cli_flutter;

typedef struct {
    const char *ccx;            /* ccx program for CalculiX structures, NULL = PATH */
    int quiet;                  /* no progress lines */
    const char *label;          /* progress prefix ("deformed", "undeformed") */
    int nastran;                /* 1: also render the Nastran deck (beam structures) */
} fv_cli_flutter_opts;

/* deformed / matched override the case's flags (compare runs both). Errors
 * of the input name the key (FV_ERR_INVALID), others the failing step. */
int fv_cli_flutter_run(const fv_case *c, const fv_mesh *m, int deformed, int matched, const fv_cli_flutter_opts *o,
                       fv_cli_flutter *out, fv_error *err);
void fv_cli_flutter_free(fv_cli_flutter *f);
/* Reference semichord of the case (flutter.semichord or reference.chord / 2). */
double fv_cli_flutter_semichord(const fv_case *c);

#endif
