/* Induced drag from the span loading by the method of Kalman, Giesing and
 * Rodden (1970), dissertation Eq. 3.31-3.45: parabolic fit of cl c/(CL c_ref)
 * over each strip, induced angle from the integrated Multhopp integral, and
 * CDi = (4/AR) CL^2 sum_i e_i [ (y_i^2 + e_i^2/3) a_i + y_i b_i + c_i ]. */
#ifndef FLEXVLM_DRAG_H
#define FLEXVLM_DRAG_H

#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    int n;                 /* strips, root to tip */
    const double *eta;     /* strip centre, distance from the symmetry plane (Eq. 3.39
                              measures it from the root, which is the same for a
                              wing rooted on the plane) */
    const double *e;       /* strip semi-width */
    const double *load;    /* cl c / (CL c_ref) per strip */
    double CL;
    double aspect_ratio;   /* b^2 / S */
    double c_ref;
    int tip_correction;    /* corraitip: cubic extrapolation of the last two points */
    /* Added fields (zero = the dissertation's behaviour): */
    int root_correction;   /* corraitip at the root too (root off the x axis); n >= 6 */
    double s_ref;          /* reference area, full wing; > 0: CDi uses 4 c_ref^2/S
                              (exact for any c_ref); 0: Eq. 3.45's 4/AR, which
                              assumes c_ref = S/b */
    const double *chord;   /* strip chord, for out->cdi only (may be NULL otherwise) */
    double root_y;         /* inboard edge of strip 0 from the symmetry plane (>= 0;
                              0: the wing or its dummy strip reaches the plane). > 0:
                              a gap with no circulation; the root fit still mirrors
                              strip 0 about its edge (Eq. 3.37), the load's jump to
                              the gap and its image enter through the kernel */
    const double *edge_y;  /* n + 1 strip edges of the chain in the Trefftz plane: y from */
    const double *edge_z;  /* the symmetry plane, z. NULL: planar (the dissertation's
                              Eq. 3.40); given: the nonplanar kernel of that chain */
    int n_induce_only;     /* the first strips induce but are not integrated into CDi
                              (the dummy root strip: its wake turns the wing's induced
                              angles, its own lift is not part of CL); < n */
} fv_drag_input;

typedef struct {
    double CDi;            /* with the tip/root correction if requested */
    double CDi_uncorrected;
    /* Caller-provided arrays of n entries (may be NULL). */
    double *alpha_i;       /* induced angle per strip [rad] (all n, induce-only ones too) */
    double *cdi;           /* section induced drag coefficient per strip */
} fv_drag_output;

int fv_induced_drag(const fv_drag_input *in, fv_drag_output *out, fv_error *err);

#ifdef __cplusplus
}
#endif

#endif
