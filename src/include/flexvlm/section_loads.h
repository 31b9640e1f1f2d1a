/* Spanwise section loads: shear force, bending moment and torque of
 * everything outboard of a station, integrated from the tip inward, from the
 * panel forces of a solve (src/core/section_loads.c). */
#ifndef FLEXVLM_SECTION_LOADS_H
#define FLEXVLM_SECTION_LOADS_H

#include "case.h"
#include "mesh.h"
#include "results.h"

typedef struct {
    double y;        /* station: y of the reference point [m] */
    double shear;    /* body z force outboard [N] (lift up +) */
    double bending;  /* body x moment about the reference point [N m] (tip up +) */
    double torque;   /* body y moment about the reference point [N m] (nose up +) */
} fv_section_load;

/* One station per node line i = 0..nb (root first, the tip's is zero). The
 * reference point of station i is the node of line i on the elastic-axis
 * row when the mesh has one, else the point at axis_fraction of the chord
 * from the leading-edge node to the trailing-edge node (the load reference
 * axis). xyz: the node set the loads were computed on (NULL = m->xyz). out:
 * nb + 1 entries. Loads are those of the results' panel forces applied at
 * their points of action (aerodynamic loads of one semi-wing). */
int fv_section_loads(const fv_mesh *m, const double *xyz, const fv_results *r, double axis_fraction,
                     fv_section_load *out, fv_error *err);

/* The load reference axis used for a case: the elastic axis row when the
 * mesh has one, else structure.axis_chord_fraction of a beam model, else the
 * quarter chord. */
double fv_section_axis_fraction(const fv_case *c);
/* Root values of the rigid and flexible results of a coupled run (NaN when
 * a set is missing); the summary line "root bending moment ... rigid, ...
 * flexible" prints them. */
typedef struct {
    fv_section_load rigid, flexible;
} fv_section_root;

#endif
