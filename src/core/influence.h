/* The influence system and induced velocity fields of a panel geometry
 * (internal header): both are sweeps of the one kernel over the chordwise
 * rows of horseshoes (biot_savart.h). */
#ifndef FV_INFLUENCE_H
#define FV_INFLUENCE_H

#include "panel_geometry.h"

/* a: n_sys x n_sys, column-major (LAPACK), a[m + n n_sys] = normal velocity
 * at control point m due to the unit horseshoe n, image included.
 * The targets are split over n_threads threads (fv_parallel_for): the
 * matrix is bitwise the same for any thread count. */
void fv_influence_assemble(const fv_panels *g, double *a, int n_threads);

/* Which target set a field is evaluated on. */
typedef enum {
    FV_FIELD_BACKWASH,  /* AB mid-points, same-row bound vortices excluded */
    FV_FIELD_SIDEWASH,  /* 3/4 chord of outboard edges, legs on that edge excluded */
    FV_FIELD_BOUND_MID, /* AB mid-points, nothing excluded (KJ) */
    FV_FIELD_PIECES     /* on-wing leg pieces, legs on the same line excluded (KJ) */
} fv_field_kind;

int fv_field_size(const fv_panels *g, fv_field_kind kind);
/* u: 6 n doubles (two circulation sets x three components, see
 * fv_bs_row_field), zeroed here. gam0/gam1: n_sys circulations. Threads
 * as for the assembly, bitwise independent of n_threads. */
void fv_influence_field(const fv_panels *g, fv_field_kind kind, const double *gam0,
                        const double *gam1, double *u, int n_threads);

#endif
