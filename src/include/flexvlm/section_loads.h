/* Spanwise section loads: shear force, bending moment and torque of
 * everything outboard of a station, integrated from the tip inward, from the
 * panel forces of a solve (src/core/section_loads.c). */
#ifndef FLEXVLM_SECTION_LOADS_H
#define FLEXVLM_SECTION_LOADS_H

#include "case.h"
#include "mesh.h"
#include "results.h"
#include "section_item.h"

#ifdef __cplusplus
extern "C" {
#endif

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

/* A station with everything: its reference point and local axes on the
 * node set, the resultant of the loads outboard of it in body axes, and the
 * same in the local axes. Local axes (unit, right-handed): axis along the
 * reference line (the elastic or load reference axis of that node set,
 * outboard +), chord the station's chord (leading to trailing edge) made
 * normal to axis, normal = chord x axis (up on a plain right wing). */
typedef struct {
    double y;                   /* y of the reference point [m] */
    double s;                   /* arc length of the reference line from the root [m] */
    double point[3];            /* reference point [m] */
    double axis[3], chord[3], normal[3];
    double force[3], moment[3]; /* body axes, moment about point [N, N m] */
    double axial;               /* force . axis [N] (tension +) */
    double shear;               /* force . normal [N] (up +) */
    double shear_chord;         /* force . chord [N] (aft +) */
    double bending;             /* moment . chord [N m]: bending out of the wing plane (tip up +) */
    double bending_chord;       /* moment . normal [N m]: bending in the wing plane (tip forward +) */
    double torque;              /* moment . axis [N m] (nose up +) */
} fv_section_station;

/* The stations i = 0..nb (out: nb + 1) of the items on node set xyz (NULL =
 * m->xyz): at station i the force and moment about its reference point of
 * every item with station >= i (items before the root count at the root, so
 * the root holds every item). Reference points as fv_section_loads. Items
 * may be NULL when n_items is 0. */
int fv_section_stations(const fv_mesh *m, const double *xyz, double axis_fraction, const fv_section_item *items,
                        int n_items, fv_section_station *out, fv_error *err);

/* The panel forces of r as items (out: r->n_panels), each at its point of
 * action, strip i at station i + 0.5. */
int fv_section_panel_items(const fv_mesh *m, const fv_results *r, fv_section_item *out, fv_error *err);

/* The aerodynamic stations of r on xyz (aero, nb + 1) and, when total is
 * not NULL, those of the aerodynamic loads plus the extra items (the
 * structure's weight and point loads). */
int fv_section_loads_full(const fv_mesh *m, const double *xyz, const fv_results *r, double axis_fraction,
                          const fv_section_item *extra, int n_extra, fv_section_station *aero,
                          fv_section_station *total, fv_error *err);

/* The structure's own loads of a case as the CalculiX shell model applies
 * them (the default for a structural solver without section_items, and the
 * CalculiX client's): each panel's shell weight (density x thickness x area
 * x nz g x gravity_scale) at its centre on xyz (NULL = m->xyz), point
 * masses' weight (x gravity_scale) and point loads at their nearest node on
 * xyz, all times ramp. *n = their count; items NULL or cap < *n: the count
 * only. (src/coupling/section_structure.c) */
int fv_section_structure_items(const fv_case *c, const fv_mesh *m, const double *xyz, double ramp,
                               double gravity_scale, fv_section_item *items, int cap, int *n, fv_error *err);

/* The body-axes summary of a station (the fv_section_load of it). */
fv_section_load fv_section_station_body(const fv_section_station *s);

#ifdef __cplusplus
}
#endif

#endif
