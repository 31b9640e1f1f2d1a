/* Per-panel lift of the two load methods (internal header): the interface
 * between loads.c, which calls them, and loads_tnd.c / loads_kj.c, which
 * implement them (their shared field helpers are in panel_field.h, so
 * neither method depends on loads.c). Both fill the same arrays, in
 * coefficients per q_inf S_ref: ls/lt the lift (wind-axis vertical force)
 * of the spanwise and chordwise vortices of each wing panel, which the span
 * loading (Eq. 3.28) sums per strip. The KJ method also returns the panel
 * force vectors. */
#ifndef FV_PANEL_LIFT_H
#define FV_PANEL_LIFT_H

#include "solver_internal.h"

typedef struct {
    double V, rho, q, ca, sa, S;
    const double *gam;          /* n_sys circulations of this flow */
    double *ls, *lt;            /* n_wing each */
    double *force;              /* 3 n_wing [N], KJ only */
} fv_panel_lift;

void fv_loads_tnd(const fv_solver *s, fv_panel_lift *pl);
void fv_loads_kj(const fv_solver *s, fv_panel_lift *pl);

#endif
