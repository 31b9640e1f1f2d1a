/* Everything one aerodynamic solve produces. Arrays are owned by the struct;
 * fv_results_alloc sizes them once so that a caller (the server, a coupling
 * loop) can reuse one fv_results for many solves of the same mesh. */
#ifndef FLEXVLM_RESULTS_H
#define FLEXVLM_RESULTS_H

#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How a solve got its circulations (fv_results.path, fv_solver_stats). The
 * wire carries it as flexvlm::SolvePath with the same values. */
typedef enum {
    FV_PATH_REUSED = 0,          /* same geometry and flow as the last solve: everything reused */
    FV_PATH_FLOW_ONLY,           /* same geometry, another flow: the two basis solutions recombined, O(N) */
    FV_PATH_REFACTORISED,        /* assembled, dgetrf, dgetrs */
    FV_PATH_KRYLOV,              /* assembled, GMRES preconditioned by older factors */
    FV_PATH_KRYLOV_REFACTORISED, /* GMRES gave up (too slow or stalled): dgetrf of that matrix */
    FV_PATH_COUNT
} fv_solve_path;
/* "same_geometry", "flow_only", "refactorised", "krylov", "krylov_refactorised"
 * (one word each: log lines are key=value); "?" outside the enum. */
const char *fv_solve_path_name(fv_solve_path p);

typedef struct {
    int n_panels, n_strips, n_nodes;
    fv_solve_path path;     /* how this solve got its circulations */
    int refactorised;       /* 1: this solve assembled and factorised */
    int krylov;             /* 1: this solve assembled and used GMRES on older factors */
    int krylov_iterations;  /* GMRES steps of this solve (also of an attempt
                             * that ended in a refactorisation), 0 if none */

    /* Whole wing (both semi-wings), wind axes unless said otherwise. */
    double CL, CL_alpha;    /* CL_alpha = CL / alpha [1/rad] */
    double CL_spanwise, CL_chordwise; /* parts of CL from the two TN D-6142 terms */
    double CDi, CDi_CL2;    /* KGR Eq. 3.45, as published by VLM4FW */
    double CDi_tip_corrected; /* re-integrated with the tip-corrected angles (diagnostic) */
    double lift;            /* N, both semi-wings */
    double induced_drag;    /* N, both semi-wings */
    double nz;              /* lift / weight, 0 if no weight */
    double q;               /* dynamic pressure used */
    double alpha_deg;       /* angle of attack of this solve (the trimmed one when trimmed) */
    double mach;            /* free-stream Mach number of this solve */

    /* Right semi-wing, global body axes; moment about the origin. */
    double force[3], moment[3];

    double *gamma;          /* n_panels circulations [m^2/s] */

    /* Strips (spanwise columns i = 0..nb-1). */
    double *strip_y;        /* mid-span y of the strip */
    double *strip_chord;    /* mean chord */
    double *strip_cl;       /* section lift coefficient */
    double *strip_cl_span;  /* spanwise-vortex part of cl */
    double *strip_cl_chord; /* chordwise-vortex part of cl */
    double *strip_load;     /* cl c / (CL c_ref) */
    double *strip_cdi;      /* section induced drag coefficient */
    double *strip_alpha_i_deg;
    double *strip_alpha_eff_deg;

    /* Panels. */
    double *panel_dp;       /* pressure jump [Pa], along the panel normal */
    double *panel_dcp;      /* dp / q */
    double *panel_force;    /* 3 n_panels [N], global body axes */
    double *panel_point;    /* 3 n_panels, point of action */
    double *panel_normal;   /* 3 n_panels, unit, +z side */

    double *node_force;     /* 3 n_nodes [N]: panel forces distributed to corners */
} fv_results;

int fv_results_alloc(fv_results *r, int n_panels, int n_strips, int n_nodes, fv_error *err);
void fv_results_free(fv_results *r);
/* FV_ERR_GEOMETRY naming the first non-finite value: the last guard so that
 * no NaN or inf ever leaves the solver (or the server). */
int fv_results_check_finite(const fv_results *r, fv_error *err);
/* Deep copy into an already allocated dst of the same sizes. */
int fv_results_copy(fv_results *dst, const fv_results *src, fv_error *err);

#ifdef __cplusplus
}
#endif

#endif
