/* What the monitor remembers of each run it has seen: one run is one
 * (client, case) pair; its iteration history (for the convergence plot and
 * the CSV) and its latest span loading (for the span-load plot). */
#ifndef FLEXVLM_MONITOR_RUNS_H
#define FLEXVLM_MONITOR_RUNS_H

#include "flexvlm_monitor.h"

typedef struct {
    int increment, iteration;
    double residual, CL, CDi, tip_deflection, solve_time;
    int refactorised, converged;
} mon_point;

typedef struct {
    char client_hex[33];
    char client_name[64];
    uint64_t case_handle;
    char case_name[128];
    mon_point *points;
    int n_points, cap_points;
    int converged;              /* the final increment converged */
    double CL_rigid;            /* increment 0 (rigid solve), NaN if not seen */
    int n_strips;
    double *strip_y, *strip_load;     /* latest span loading, cl c/(CL c_ref) */
    double span_CL;                   /* CL of that iteration */
    int n_rigid;
    double *rigid_y, *rigid_load;     /* span loading of the rigid solve */
} mon_run;

typedef struct {
    mon_run *runs;
    int n_runs, cap_runs;
} mon_runs;

void mon_runs_free(mon_runs *r);
/* Records one sample; returns the run it belongs to (NULL: out of memory).
 * *is_new says whether the sample is new to the run (a TRANSIENT_LOCAL
 * replay of a point already seen is not). */
mon_run *mon_runs_add(mon_runs *r, const fvc_iteration_sample *s, int *is_new);

#endif
