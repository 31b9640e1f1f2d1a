/* The in-process aerodynamics of the coupling loop: an fv_solver behind the
 * fv_aero_fn callback, so that `flexvlm coupled` and the tests run the same
 * loop as the DDS clients without a server. */
#include "flexvlm/coupling.h"
#include "flexvlm/solver.h"

int fv_aero_solver_fn(void *ctx, const double *xyz, const fv_flow *flow,
                      int increment, int iteration, fv_results *res,
                      fv_error *err)
{
    (void)increment;
    (void)iteration;
    if (!ctx)
        return fv_fail(err, FV_ERR_INVALID, "fv_aero_solver_fn: no solver in ctx");
    return fv_solver_solve((fv_solver *)ctx, xyz, flow, res, err);
}
