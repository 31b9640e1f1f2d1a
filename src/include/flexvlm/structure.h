/* The interface every structural solver offers the coupling loop: given the
 * aerodynamic loads computed on a node set, return the deformed aerodynamic
 * node coordinates at structural equilibrium. The built-in beam (src/beam)
 * and the CalculiX client (clients/ccx) both implement it, so the in-process
 * run and the client-server run share one coupling loop. */
#ifndef FLEXVLM_STRUCTURE_H
#define FLEXVLM_STRUCTURE_H

#include "error.h"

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
} fv_structure_solver;

#endif
