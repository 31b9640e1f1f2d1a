/* Flow values every solve must refuse, wherever the flow comes from (the
 * case file, a load case, a server request): a Mach number outside the
 * subsonic range of the linear compressible model, sideslip, which the
 * symmetric half-model cannot represent (the left semi-wing is the mirror
 * image of the right one with the same circulations, so the flow must be
 * symmetric too), and a speed and density whose dynamic pressure is not an
 * ordinary number; fv_flow_check puts them together for a whole flow, so
 * that a case file, a library caller and a server request are held to the
 * same rules with the same messages. */
#include "flexvlm/case.h"

#include <math.h>
#include <stdio.h>

int fv_check_mach(double mach, const char *key, fv_error *err)
{
    if (!isfinite(mach) || mach < 0.0)
        return fv_fail(err, FV_ERR_INVALID, "%s: must be a finite number >= 0 (got %g)", key, mach);
    if (!(mach < 1.0))
        return fv_fail(err, FV_ERR_INVALID,
                       "%s: %g is not subsonic; the Prandtl-Glauert (Goethert) similarity of the steady "
                       "lattice holds only for M < 1 (and is accurate below about %g)",
                       key, mach, FV_MACH_VALIDITY_LIMIT);
    return FV_OK;
}

int fv_check_sideslip(double beta_deg, const char *key, fv_error *err)
{
    if (!isfinite(beta_deg))
        return fv_fail(err, FV_ERR_INVALID, "%s: must be finite", key);
    if (beta_deg != 0.0)
        return fv_fail(err, FV_ERR_INVALID,
                       "%s: sideslip %g deg cannot be represented: flexvlm solves the right semi-wing and "
                       "mirrors it (symmetric flow only); give 0 or leave the key out",
                       key, beta_deg);
    return FV_OK;
}

int fv_check_dynamic_pressure(double speed, double density, const char *speed_key, const char *density_key,
                              fv_error *err)
{
    if (!isfinite(speed) || !(speed > 0.0))
        return fv_fail(err, FV_ERR_INVALID, "%s: must be a finite number > 0 (got %g)", speed_key, speed);
    if (!isfinite(density) || !(density > 0.0))
        return fv_fail(err, FV_ERR_INVALID, "%s: must be a finite number > 0 (got %g)", density_key, density);
    double q = 0.5 * density * speed * speed;
    if (!(q >= FV_Q_MIN && q <= FV_Q_MAX))
        return fv_fail(err, FV_ERR_INVALID,
                       "%s, %s: the dynamic pressure 0.5 density speed^2 = 0.5 * %g kg/m^3 * (%g m/s)^2 = %g Pa is "
                       "outside [%g, %g] Pa: the pressures and coefficients (loads / q) would not be ordinary numbers",
                       density_key, speed_key, density, speed, q, FV_Q_MIN, FV_Q_MAX);
    return FV_OK;
}

int fv_flow_check(const fv_flow *f, const char *path, fv_error *err)
{
    char speed[96], density[96], key[96];
    snprintf(speed, sizeof speed, "%s.speed", path);
    snprintf(density, sizeof density, "%s.density", path);
    int rc = fv_check_dynamic_pressure(f->speed, f->density, speed, density, err);
    if (rc)
        return rc;
    if (!(isfinite(f->alpha_deg) && fabs(f->alpha_deg) < 90.0))
        return fv_fail(err, FV_ERR_INVALID, "%s.alpha_deg: must lie in (-90, 90) (got %g)", path, f->alpha_deg);
    snprintf(key, sizeof key, "%s.beta_deg", path);
    if ((rc = fv_check_sideslip(f->beta_deg, key, err)))
        return rc;
    snprintf(key, sizeof key, "%s.mach", path);
    if ((rc = fv_check_mach(f->mach, key, err)))
        return rc;
    if (!isfinite(f->cd0) || f->cd0 < 0.0)
        return fv_fail(err, FV_ERR_INVALID, "%s.cd0: must be a finite number >= 0 (got %g)", path, f->cd0);
    return FV_OK;
}

double fv_mach_beta(double mach)
{
    return sqrt((1.0 - mach) * (1.0 + mach));
}

int fv_mach_warning(double mach, const char *key, char *buf, size_t n)
{
    if (!(mach > FV_MACH_VALIDITY_LIMIT))
        return 0;
    snprintf(buf, n, "%s %g is above %g: Prandtl-Glauert similarity ignores the transonic effects "
             "(shocks, local supersonic flow) that matter there; treat the loads as indicative",
             key, mach, FV_MACH_VALIDITY_LIMIT);
    return 1;
}
