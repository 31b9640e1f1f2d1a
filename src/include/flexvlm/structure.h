/* The interface every structural solver offers the coupling loop: given the
 * aerodynamic loads computed on a node set, return the deformed aerodynamic
 * node coordinates at structural equilibrium. The built-in beam (src/beam)
 * and the CalculiX client (clients/ccx) both implement it, so the in-process
 * run and the client-server run share one coupling loop. */
#ifndef FLEXVLM_STRUCTURE_H
#define FLEXVLM_STRUCTURE_H

#include "error.h"
#include "mesh.h"
#include "section_item.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    int n_nodes, n_panels;
    const double *xyz;         /* 3 n_nodes: nodes the loads were computed on */
    const double *node_force;  /* 3 n_nodes [N], global axes, conservative */
    const double *panel_dp;    /* n_panels [Pa], along the panel normal (+z side up) */
    double ramp;               /* fraction of the full dynamic pressure, (0, 1] */
} fv_struct_loads;

typedef struct {
    const char *name;          /* "beam", "calculix" */
    void *ctx;
    /* xyz_out: 3 n_nodes deformed aerodynamic node coordinates. */
    int (*solve)(void *ctx, const fv_struct_loads *loads, double *xyz_out, fv_error *err);
    void (*destroy)(void *ctx);
    /* Optional (NULL = the section loads take the structure's loads from
     * the case, fv_section_structure_items): the solver's own loads other
     * than the aerodynamic ones (weight at nz g, point masses, point loads)
     * at dynamic-pressure fraction ramp, as section items on the deformed
     * shape (xyz: the run's final aerodynamic nodes, 3 m->n_nodes) or on the
     * undeformed one (xyz NULL). c and m are the run's case and mesh. A
     * solver may place the items on its own shape instead of xyz (the beam
     * does). items NULL or cap too small: only *n is set (the count). */
    int (*section_items)(void *ctx, const fv_case *c, const fv_mesh *m, const double *xyz, double ramp,
                         fv_section_item *items, int cap, int *n, fv_error *err);
} fv_structure_solver;

#ifdef __cplusplus
}
#endif

#endif
