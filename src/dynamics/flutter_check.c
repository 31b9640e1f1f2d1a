/* The arguments every flutter solver entry point checks (fv_flutter_roots in
 * flutter_roots.c, the sweeps and divergence in flutter_sweep.c), in a file
 * of their own so that the sweep depends on the roots and not the other way
 * round. */
#include "flutter_impl.h"

#include <math.h>

int fvf_check(const fv_modes *md, const fv_gaf *gaf, const fv_flutter_options *o, fv_error *err)
{
    if (!md || !gaf || !o)
        return fv_fail(err, FV_ERR_INVALID, "flutter: NULL argument");
    if (gaf->n_modes != md->n_modes)
        return fv_fail(err, FV_ERR_INVALID, "flutter: Q(k) for %d modes, %d modes given", gaf->n_modes, md->n_modes);
    if (gaf->n_k < 1)
        return fv_fail(err, FV_ERR_INVALID, "flutter.reduced_frequencies: empty list");
    for (int l = 1; l < gaf->n_k; l++)
        if (!(gaf->k[l] > gaf->k[l - 1]))
            return fv_fail(err, FV_ERR_INVALID, "flutter.reduced_frequencies[%d]: must be strictly ascending", l);
    if (!(gaf->b_ref > 0.0))
        return fv_fail(err, FV_ERR_INVALID, "flutter: reference semichord must be > 0 (got %g)", gaf->b_ref);
    if (!(o->density > 0.0) || !isfinite(o->density))
        return fv_fail(err, FV_ERR_INVALID, "flutter.density: must be > 0 (got %g)", o->density);
    if (!(o->structural_damping >= 0.0) || !isfinite(o->structural_damping))
        return fv_fail(err, FV_ERR_INVALID, "flutter.structural_damping: must be >= 0 (got %g)", o->structural_damping);
    for (int i = 0; i < md->n_modes; i++) {
        if (!(md->gen_mass[i] > 0.0) || !isfinite(md->gen_mass[i]))
            return fv_fail(err, FV_ERR_INVALID, "modes[%d].generalized_mass: must be > 0 (got %g)", i, md->gen_mass[i]);
        if (!(md->omega[i] > 0.0) || !isfinite(md->omega[i]))
            return fv_fail(err, FV_ERR_INVALID, "modes[%d].frequency: must be > 0 (got %g rad/s)", i, md->omega[i]);
    }
    return FV_OK;
}
