/* Geometric and range checks of a case, shared by the JSON reader and by
 * cases built in C (tests, server). Every message starts with the JSON key
 * path of the field at fault, so a user can find it in the case file. The
 * checks are the ones the mesher and solver rely on: after this passes,
 * fv_mesh_build cannot fail except for memory. */
#include "flexvlm/case.h"
#include "flexvlm/load_cases.h"
#include "induced_drag_parts.h"
#include "../mesh/mesh_parts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Relative tolerance for "the same point" (region junctions, an elastic-axis
 * point lying on its chord). */
#define JOIN_RTOL 1e-9
#define ON_CHORD_RTOL 1e-6

static double dist3(const double a[3], const double b[3])
{
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return sqrt(dx * dx + dy * dy + dz * dz);
}

static int finite3(const double p[3])
{
    return isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]);
}

static int check_point(const double p[3], int r, const char *what, fv_error *err)
{
    if (!finite3(p))
        return fv_fail(err, FV_ERR_INVALID, "wing.regions[%d].%s: coordinates must be finite", r, what);
    return FV_OK;
}

/* A chord must run aft (x grows from leading to trailing edge). */
static int check_chord(const double le[3], const double te[3], int r, const char *which, fv_error *err)
{
    if (!(te[0] - le[0] > 0.0) || !(dist3(le, te) > 0.0))
        return fv_fail(err, FV_ERR_GEOMETRY,
                       "wing.regions[%d].%s_te: %s chord must be positive (trailing edge aft of the leading edge, got %g m in x)",
                       r, which, which, te[0] - le[0]);
    return FV_OK;
}

/* Span of an edge measured in the y-z plane, so that dihedral counts. */
static int check_span(const double root[3], const double tip[3], int r, const char *edge, fv_error *err)
{
    double dy = tip[1] - root[1], dz = tip[2] - root[2];
    double s = sqrt(dy * dy + dz * dz);
    if (!(s > 0.0) || dy < 0.0)
        return fv_fail(err, FV_ERR_GEOMETRY,
                       "wing.regions[%d].tip_%s: span must be positive (tip outboard of the root, got dy = %g m, length %g m in the y-z plane)",
                       r, edge, dy, s);
    return FV_OK;
}

/* The elastic-axis point must lie on its chord, strictly between LE and TE. */
static int check_on_chord(const double p[3], const double le[3], const double te[3],
                          int r, const char *key, fv_error *err)
{
    double c[3] = { te[0] - le[0], te[1] - le[1], te[2] - le[2] };
    double d[3] = { p[0] - le[0], p[1] - le[1], p[2] - le[2] };
    double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    double t = (d[0] * c[0] + d[1] * c[1] + d[2] * c[2]) / cc;
    double off[3] = { d[0] - t * c[0], d[1] - t * c[1], d[2] - t * c[2] };
    double o = sqrt(off[0] * off[0] + off[1] * off[1] + off[2] * off[2]);
    if (!(t > 0.0 && t < 1.0) || o > ON_CHORD_RTOL * sqrt(cc))
        return fv_fail(err, FV_ERR_GEOMETRY,
                       "wing.regions[%d].elastic_axis.%s: point must lie on the %s chord between leading and trailing edge "
                       "(chord fraction %g, %g m off the chord line)", r, key, key, t, o);
    return FV_OK;
}

static int check_region(const fv_case *c, int r, double y_plane, fv_error *err)
{
    const fv_region *g = &c->regions[r];
    int rc;
    if ((rc = check_point(g->root_le, r, "root_le", err)) || (rc = check_point(g->root_te, r, "root_te", err)) ||
        (rc = check_point(g->tip_le, r, "tip_le", err)) || (rc = check_point(g->tip_te, r, "tip_te", err)))
        return rc;
    if (g->n_span < 1)
        return fv_fail(err, FV_ERR_INVALID, "wing.regions[%d].n_span: must be >= 1 (got %d)", r, g->n_span);
    if ((rc = check_chord(g->root_le, g->root_te, r, "root", err)) ||
        (rc = check_chord(g->tip_le, g->tip_te, r, "tip", err)) ||
        (rc = check_span(g->root_le, g->tip_le, r, "le", err)) ||
        (rc = check_span(g->root_te, g->tip_te, r, "te", err)))
        return rc;
    const double *pts[4] = { g->root_le, g->root_te, g->tip_le, g->tip_te };
    const char *names[4] = { "root_le", "root_te", "tip_le", "tip_te" };
    double tol = JOIN_RTOL * (1.0 + fabs(y_plane));
    for (int k = 0; k < 4; k++)
        if (pts[k][1] < y_plane - tol)
            return fv_fail(err, FV_ERR_GEOMETRY,
                           "wing.regions[%d].%s: y = %g lies left of the symmetry plane y = %g (only the right semi-wing is given)",
                           r, names[k], pts[k][1], y_plane);
    if (g->has_elastic_axis) {
        if (!finite3(g->ea_root) || !finite3(g->ea_tip))
            return fv_fail(err, FV_ERR_INVALID, "wing.regions[%d].elastic_axis: coordinates must be finite", r);
        if ((rc = check_on_chord(g->ea_root, g->root_le, g->root_te, r, "root", err)) ||
            (rc = check_on_chord(g->ea_tip, g->tip_le, g->tip_te, r, "tip", err)))
            return rc;
    }
    return FV_OK;
}

static double region_scale(const fv_region *g)
{
    double s = dist3(g->root_le, g->root_te);
    double t = dist3(g->tip_le, g->tip_te);
    double u = dist3(g->root_le, g->tip_le);
    return fmax(s, fmax(t, u));
}

static int check_joins(const fv_case *c, fv_error *err)
{
    for (int r = 0; r + 1 < c->n_regions; r++) {
        const fv_region *a = &c->regions[r], *b = &c->regions[r + 1];
        double tol = JOIN_RTOL * fmax(region_scale(a), region_scale(b));
        if (dist3(a->tip_le, b->root_le) > tol)
            return fv_fail(err, FV_ERR_GEOMETRY,
                           "wing.regions[%d].root_le: region does not join the previous one (regions[%d].tip_le is %g m away)",
                           r + 1, r, dist3(a->tip_le, b->root_le));
        if (dist3(a->tip_te, b->root_te) > tol)
            return fv_fail(err, FV_ERR_GEOMETRY,
                           "wing.regions[%d].root_te: region does not join the previous one (regions[%d].tip_te is %g m away)",
                           r + 1, r, dist3(a->tip_te, b->root_te));
        if (a->has_elastic_axis != b->has_elastic_axis)
            return fv_fail(err, FV_ERR_INVALID,
                           "wing.regions[%d].elastic_axis: give an elastic axis for every region or for none", r + 1);
        if (a->has_elastic_axis && dist3(a->ea_tip, b->ea_root) > tol)
            return fv_fail(err, FV_ERR_GEOMETRY,
                           "wing.regions[%d].elastic_axis.root: does not meet regions[%d].elastic_axis.tip (%g m away)",
                           r + 1, r, dist3(a->ea_tip, b->ea_root));
    }
    return FV_OK;
}

/* A surface that leans onto its own mirror image (a dihedral near 90 deg at
 * the symmetry plane, a region folded back towards it) is refused before any
 * work: the lattice strip chain, seen in the Trefftz plane as the drag sees
 * it (node lines' mean quarter-chord points, mesher's spacing), must keep
 * every strip centre at least FV_KGR_MIRROR_MIN half-widths from the image.
 * Past that the induced drag and angles are absurd (measured on a 0.35 m
 * plate of 10 and 40 strips against a discrete Trefftz-plane sum: within
 * 4-11 % up to 75 deg of dihedral at the plane, 3 times too large at 80,
 * 100 times at 85). */
static int check_mirror(const fv_case *c, double y_plane, int nb, fv_error *err)
{
    int dummy = c->root_gap == FV_ROOT_GAP_DUMMY, n = nb + dummy;
    double *ey = malloc(2 * (size_t)(n + 1) * sizeof *ey);
    if (!ey)
        return fv_fail(err, FV_ERR_NOMEM, "wing: strip chain of %d strips", n);
    double *ez = ey + n + 1;
    double t = 0.5 - 0.25 / c->n_chord; /* mean quarter-chord point of a chord */
    int l = 0;
    if (dummy) {
        ey[0] = 0.0;
        ez[0] = c->regions[0].root_le[2] + t * (c->regions[0].root_te[2] - c->regions[0].root_le[2]);
        l = 1;
    }
    for (int r = 0; r < c->n_regions; r++) {
        const fv_region *g = &c->regions[r];
        for (int k = r == 0 ? 0 : 1; k <= g->n_span; k++) {
            double s = fv_mesh_span_fraction(k, g->n_span, c->solver.span_spacing), p[2];
            for (int a = 0; a < 2; a++) {
                double root = g->root_le[1 + a] + t * (g->root_te[1 + a] - g->root_le[1 + a]);
                double tip = g->tip_le[1 + a] + t * (g->tip_te[1 + a] - g->tip_le[1 + a]);
                p[a] = root + s * (tip - root);
            }
            ey[l] = fabs(p[0] - y_plane);
            ez[l] = p[1];
            l++;
        }
    }
    double ratio = 0.0;
    int i = fv_kgr_mirror_close(n, ey, ez, FV_KGR_MIRROR_MIN, &ratio);
    free(ey);
    if (i < dummy)
        return FV_OK; /* none (-1), or the flat dummy strip, which cannot lean */
    int strip = i - dummy, r = 0, first = 0;
    while (r + 1 < c->n_regions && strip >= first + c->regions[r].n_span)
        first += c->regions[r++].n_span;
    const fv_region *g = &c->regions[r];
    double dihedral = atan2(g->tip_le[2] - g->root_le[2], g->tip_le[1] - g->root_le[1]) * 180.0 / 3.14159265358979323846;
    return fv_fail(err, FV_ERR_GEOMETRY,
                   "wing.regions[%d].tip_le: the region (dihedral %.6g deg) comes too close to its own mirror "
                   "image across the symmetry plane y = %g: strip %d's centre is %.3g of its half-width from the "
                   "image (at least %g needed; a root on the plane allows at most 75 deg of dihedral). The lattice's "
                   "image vortices and the Trefftz-plane induced drag cannot be resolved there; lower the dihedral "
                   "or move the root off the plane (root_gap)",
                   r, dihedral, y_plane, strip, ratio, FV_KGR_MIRROR_MIN);
}

static int check_wing(const fv_case *c, fv_error *err)
{
    if (c->n_regions < 1 || !c->regions)
        return fv_fail(err, FV_ERR_INVALID, "wing.regions: at least one region is required");
    if (c->n_regions > FV_CASE_MAX_REGIONS)
        return fv_fail(err, FV_ERR_LIMIT, "wing.regions: %d regions, at most %d allowed", c->n_regions, FV_CASE_MAX_REGIONS);
    if (c->n_chord < 1)
        return fv_fail(err, FV_ERR_INVALID, "wing.n_chord: must be >= 1 (got %d)", c->n_chord);
    if (c->n_chord > FV_CASE_MAX_PANELS)
        return fv_fail(err, FV_ERR_LIMIT, "wing.n_chord: %d chordwise panels, at most %d panels allowed", c->n_chord, FV_CASE_MAX_PANELS);
    if ((unsigned)c->root_gap > FV_ROOT_GAP_OFFSET)
        return fv_fail(err, FV_ERR_INVALID, "wing.root_gap: unknown value %d", (int)c->root_gap);
    if (c->root_gap == FV_ROOT_GAP_OFFSET && !isfinite(c->y_offset))
        return fv_fail(err, FV_ERR_INVALID, "wing.root_gap: y offset must be finite");
    double y_plane = c->root_gap == FV_ROOT_GAP_OFFSET ? c->y_offset : 0.0;

    long long nb = 0;
    for (int r = 0; r < c->n_regions; r++) {
        int rc = check_region(c, r, y_plane, err);
        if (rc)
            return rc;
        nb += c->regions[r].n_span;
        if (nb * (long long)c->n_chord > FV_CASE_MAX_PANELS)
            return fv_fail(err, FV_ERR_LIMIT,
                           "wing.regions[%d].n_span: the mesh would have more than %d panels", r, FV_CASE_MAX_PANELS);
    }
    if (c->regions[0].has_elastic_axis && c->n_chord % 2)
        return fv_fail(err, FV_ERR_INVALID,
                       "wing.n_chord: must be even with an elastic axis (half the panels ahead of it, half behind; got %d)", c->n_chord);
    if (c->root_gap == FV_ROOT_GAP_DUMMY) {
        const fv_region *g = &c->regions[0];
        if (!(g->root_le[1] > 0.0) || !(g->root_te[1] > 0.0))
            return fv_fail(err, FV_ERR_GEOMETRY,
                           "wing.root_gap: \"dummy\" panels need the root off the x axis (wing.regions[0].root_le/root_te y > 0)");
    }
    int rc = check_joins(c, err);
    return rc ? rc : check_mirror(c, y_plane, (int)nb, err);
}

static int positive(double v, const char *key, fv_error *err)
{
    if (!isfinite(v) || !(v > 0.0))
        return fv_fail(err, FV_ERR_INVALID, "%s: must be a finite number > 0 (got %g)", key, v);
    return FV_OK;
}

static int nonnegative(double v, const char *key, fv_error *err)
{
    if (!isfinite(v) || v < 0.0)
        return fv_fail(err, FV_ERR_INVALID, "%s: must be a finite number >= 0 (got %g)", key, v);
    return FV_OK;
}

static int finite(double v, const char *key, fv_error *err)
{
    if (!isfinite(v))
        return fv_fail(err, FV_ERR_INVALID, "%s: must be finite", key);
    return FV_OK;
}

/* prefix: "trim" or "load_cases[2].trim", the key path of the object. */
static int check_trim(const fv_trim *t, double weight, const char *prefix, fv_error *err)
{
    if (t->kind == FV_TRIM_NONE)
        return FV_OK;
    if ((unsigned)t->kind > FV_TRIM_LIFT)
        return fv_fail(err, FV_ERR_INVALID, "%s: unknown kind %d", prefix, (int)t->kind);
    char key[96];
    int rc;
    if (t->kind == FV_TRIM_NZ) {
        snprintf(key, sizeof key, "%s.nz", prefix);
        if ((rc = finite(t->nz, key, err)))
            return rc;
        if (!(weight > 0.0))
            return fv_fail(err, FV_ERR_INVALID, "%s: needs the aircraft weight (top-level \"weight\" > 0)", key);
        if (t->nz == 0.0)
            return fv_fail(err, FV_ERR_INVALID, "%s: must not be 0 (zero lift: give the alpha_deg of zero lift instead)", key);
    } else {
        snprintf(key, sizeof key, "%s.lift", prefix);
        if ((rc = finite(t->lift, key, err)))
            return rc;
        if (t->lift == 0.0)
            return fv_fail(err, FV_ERR_INVALID, "%s: must not be 0", key);
    }
    if (!isfinite(t->alpha_max_deg) || !(t->alpha_max_deg > 0.0 && t->alpha_max_deg < 90.0))
        return fv_fail(err, FV_ERR_INVALID, "%s.alpha_max_deg: must lie in (0, 90) (got %g)", prefix, t->alpha_max_deg);
    if (!isfinite(t->tolerance) || !(t->tolerance > 0.0 && t->tolerance < 0.1))
        return fv_fail(err, FV_ERR_INVALID, "%s.tolerance: must lie in (0, 0.1) (got %g)", prefix, t->tolerance);
    if (t->max_iterations < 1 || t->max_iterations > 1000)
        return fv_fail(err, FV_ERR_INVALID, "%s.max_iterations: must be in 1..1000 (got %d)", prefix, t->max_iterations);
    return FV_OK;
}

/* Every load case is a flight point of its own (flow and trim), named
 * uniquely after sanitising (its files carry the name). */
static int check_load_case(const fv_case *c, int k, fv_error *err)
{
    const fv_load_case *lc = &c->load_cases[k];
    char key[96], prefix[48];
    snprintf(prefix, sizeof prefix, "load_cases[%d]", k);
#define LKEY(name) (snprintf(key, sizeof key, "%s.%s", prefix, name), key)
    if (!lc->name[0] || memchr(lc->name, '\0', sizeof lc->name) == NULL)
        return fv_fail(err, FV_ERR_INVALID, "%s: must be a non-empty string (< %d chars)", LKEY("name"),
                       FV_LOAD_CASE_NAME_LEN);
    char file[FV_LOAD_CASE_NAME_LEN], other[FV_LOAD_CASE_NAME_LEN];
    fv_load_case_file_name(lc->name, file);
    for (int j = 0; j < k; j++) {
        fv_load_case_file_name(c->load_cases[j].name, other);
        if (!strcmp(file, other))
            return fv_fail(err, FV_ERR_INVALID, "%s: \"%s\" names the same files (\"%s\") as load_cases[%d] \"%s\"; "
                           "load case names must be unique", LKEY("name"), lc->name, file, j, c->load_cases[j].name);
    }
    char case_name[sizeof c->name];
    int rc;
    if ((rc = fv_load_case_case_name(c, k, case_name, sizeof case_name, err)) ||
        (rc = positive(lc->speed, LKEY("speed"), err)) ||
        (rc = positive(lc->density, LKEY(lc->has_altitude ? "altitude" : "density"), err)))
        return rc;
    if (lc->has_altitude) {
        fv_atmosphere a;
        if ((rc = fv_isa(lc->altitude, LKEY("altitude"), &a, err)))
            return rc;
    }
    char speed_key[96];
    snprintf(speed_key, sizeof speed_key, "%s.speed", prefix);
    if ((rc = fv_check_dynamic_pressure(lc->speed, lc->density, speed_key,
                                        LKEY(lc->has_altitude ? "density (ISA at altitude)" : "density"), err)))
        return rc;
    if ((rc = fv_check_mach(lc->mach, LKEY(lc->mach_given ? "mach" : "mach (speed / ISA speed of sound)"), err)))
        return rc;
    if (lc->has_alpha && !(isfinite(lc->alpha_deg) && fabs(lc->alpha_deg) < 90.0))
        return fv_fail(err, FV_ERR_INVALID, "%s: must lie in (-90, 90) (got %g)", LKEY("alpha_deg"), lc->alpha_deg);
    if (!lc->has_alpha && lc->trim.kind == FV_TRIM_NONE)
        return fv_fail(err, FV_ERR_INVALID, "%s: give \"alpha_deg\" or \"trim\" (the load case has neither)", prefix);
    snprintf(key, sizeof key, "%s.trim", prefix);
#undef LKEY
    return check_trim(&lc->trim, c->weight, key, err);
}

static int check_load_cases(const fv_case *c, fv_error *err)
{
    if (c->n_load_cases == 0)
        return FV_OK;
    if (c->n_load_cases < 0 || c->n_load_cases > FV_CASE_MAX_LOAD_CASES || !c->load_cases)
        return fv_fail(err, FV_ERR_LIMIT, "load_cases: %d load cases, 1..%d allowed", c->n_load_cases,
                       FV_CASE_MAX_LOAD_CASES);
    if (c->trim.kind != FV_TRIM_NONE)
        return fv_fail(err, FV_ERR_INVALID,
                       "trim: a case with load_cases trims per load case (load_cases[i].trim), not at the top level");
    int rc = FV_OK;
    for (int k = 0; k < c->n_load_cases && rc == FV_OK; k++)
        rc = check_load_case(c, k, err);
    return rc;
}

static int check_flow(const fv_case *c, fv_error *err)
{
    int rc;
    if ((rc = positive(c->s_ref, "reference.area", err)) || (rc = positive(c->c_ref, "reference.chord", err)) ||
        (rc = positive(c->b_ref, "reference.span", err)) ||
        (rc = fv_flow_check(&c->flow, "flow", err)) || (rc = nonnegative(c->weight, "weight", err)) || (rc = check_trim(&c->trim, c->weight, "trim", err)) ||
        (rc = check_load_cases(c, err)))
        return rc;
    if ((unsigned)c->solver.loads > FV_LOADS_KJ)
        return fv_fail(err, FV_ERR_INVALID, "solver.loads: unknown method %d", (int)c->solver.loads);
    if ((unsigned)c->solver.span_spacing > FV_SPACING_COSINE)
        return fv_fail(err, FV_ERR_INVALID, "wing.span_spacing: unknown spacing %d", (int)c->solver.span_spacing);
    if (c->solver.tip_correction != 0 && c->solver.tip_correction != 1)
        return fv_fail(err, FV_ERR_INVALID, "solver.tip_correction: must be 0 or 1");
    if ((unsigned)c->solver.resolve > FV_RESOLVE_KRYLOV)
        return fv_fail(err, FV_ERR_INVALID, "solver.resolve: unknown mode %d", (int)c->solver.resolve);
    if (c->solver.threads < 0 || c->solver.threads > FV_MAX_THREADS)
        return fv_fail(err, FV_ERR_INVALID, "solver.threads: %d is not in 0..%d (0 = online cores)",
                       c->solver.threads, FV_MAX_THREADS);
    return nonnegative(c->solver.geometry_tolerance, "solver.geometry_tolerance", err);
}

static int check_section(const fv_structure *s, int r, fv_error *err)
{
    const fv_section *x = &s->sections[r];
    char key[64];
    int rc = FV_OK;
#define KEY(name) (snprintf(key, sizeof key, "structure.%s[%d]", name, r), key)
    if (s->model == FV_STRUCT_BEAM) {
        if ((rc = positive(x->EA, KEY("EA"), err)) || (rc = positive(x->GJ, KEY("GJ"), err)) ||
            (rc = positive(x->EI_flap, KEY("EI_flap"), err)) || (rc = positive(x->EI_chord, KEY("EI_chord"), err)) ||
            (rc = nonnegative(x->mass_per_length, KEY("mass_per_length"), err)) ||
            (rc = finite(x->mass_offset, KEY("mass_offset"), err)) ||
            (rc = nonnegative(x->torsional_inertia, KEY("torsional_inertia"), err)) ||
            (rc = nonnegative(x->flap_rotary_inertia, KEY("flap_rotary_inertia"), err)) ||
            (rc = nonnegative(x->chord_rotary_inertia, KEY("chord_rotary_inertia"), err)))
            return rc;
        /* about the axis it contains the offset mass's own m x_cg^2; 0 = not given */
        double own = x->mass_per_length * x->mass_offset * x->mass_offset;
        if (x->torsional_inertia > 0.0 && x->torsional_inertia < own * (1.0 - 1e-12))
            return fv_fail(err, FV_ERR_INVALID,
                           "%s: %g kg m is less than mass_per_length * mass_offset^2 = %g kg m (it is taken about "
                           "the beam axis and includes the offset mass)",
                           KEY("torsional_inertia"), x->torsional_inertia, own);
    } else {
        if ((rc = positive(x->thickness, KEY("thickness"), err)) || (rc = positive(x->E, KEY("E"), err)) ||
            (rc = nonnegative(x->density, KEY("density"), err)))
            return rc;
        if (!(x->nu > -1.0 && x->nu < 0.5))
            return fv_fail(err, FV_ERR_INVALID, "%s: Poisson ratio must lie in (-1, 0.5) (got %g)", KEY("nu"), x->nu);
    }
#undef KEY
    return rc;
}

static int check_points(const fv_structure *s, fv_error *err)
{
    char key[80];
    int rc = FV_OK;
    if (s->n_point_masses < 0 || s->n_point_masses > FV_CASE_MAX_POINTS || (s->n_point_masses > 0 && !s->point_masses))
        return fv_fail(err, FV_ERR_INVALID, "structure.point_masses: %d entries (at most %d)", s->n_point_masses,
                       FV_CASE_MAX_POINTS);
    if (s->n_point_loads < 0 || s->n_point_loads > FV_CASE_MAX_POINTS || (s->n_point_loads > 0 && !s->point_loads))
        return fv_fail(err, FV_ERR_INVALID, "structure.point_loads: %d entries (at most %d)", s->n_point_loads,
                       FV_CASE_MAX_POINTS);
#define PKEY(arr, i, name) (snprintf(key, sizeof key, "structure.%s[%d].%s", arr, i, name), key)
    for (int i = 0; !rc && i < s->n_point_masses; i++) {
        const fv_point_mass *p = &s->point_masses[i];
        if (!finite3(p->position))
            return fv_fail(err, FV_ERR_INVALID, "%s: coordinates must be finite", PKEY("point_masses", i, "position"));
        rc = nonnegative(p->mass, PKEY("point_masses", i, "mass"), err);
        for (int k = 0; !rc && k < 3; k++)
            if (!isfinite(p->inertia[k]) || p->inertia[k] < 0.0)
                rc = fv_fail(err, FV_ERR_INVALID, "%s: Ixx, Iyy, Izz must be finite and >= 0 (got %g at %d)",
                             PKEY("point_masses", i, "inertia"), p->inertia[k], k);
    }
    for (int i = 0; !rc && i < s->n_point_loads; i++) {
        const fv_point_load *p = &s->point_loads[i];
        if (!finite3(p->position))
            return fv_fail(err, FV_ERR_INVALID, "%s: coordinates must be finite", PKEY("point_loads", i, "position"));
        if (!finite3(p->force))
            return fv_fail(err, FV_ERR_INVALID, "%s: components must be finite", PKEY("point_loads", i, "force"));
    }
#undef PKEY
    return rc;
}

/* CalculiX on the user's .inp: the names and the mapping options; the file
 * itself is the client's to read (this library does no I/O here). */
static int check_user_model(const fv_structure *s, fv_error *err)
{
    if (s->model != FV_STRUCT_CALCULIX)
        return fv_fail(err, FV_ERR_INVALID, "structure.input: only with model \"calculix\"");
    if (memchr(s->input, '\0', sizeof s->input) == NULL || memchr(s->wetted_nset, '\0', sizeof s->wetted_nset) == NULL)
        return fv_fail(err, FV_ERR_INVALID, "structure.input / wetted_nset: not terminated");
    if (!s->wetted_nset[0])
        return fv_fail(err, FV_ERR_INVALID, "structure.wetted_nset: required with structure.input (the node set "
                                            "that carries the aerodynamic forces)");
    /* A set name is one word of the .inp: no separators, no line breaks. */
    for (const char *p = s->wetted_nset; *p; p++)
        if (*p == ',' || *p == '=' || *p == '*' || (unsigned char)*p <= ' ' || (unsigned char)*p >= 127)
            return fv_fail(err, FV_ERR_INVALID, "structure.wetted_nset: \"%s\" is not a CalculiX set name "
                                                "(letters, digits, '_', '-', '.')", s->wetted_nset);
    for (const char *p = s->input; *p; p++)
        if (*p == '\n' || *p == '\r' || *p == ',')
            return fv_fail(err, FV_ERR_INVALID, "structure.input: a line break or comma in the file name cannot be "
                                                "passed to ccx's *INCLUDE");
    const fv_mapping_options *o = &s->mapping;
    if (o->method != FV_MAP_RBF && o->method != FV_MAP_IPS && o->method != FV_MAP_NEAREST)
        return fv_fail(err, FV_ERR_INVALID, "structure.mapping.method: must be \"rbf\", \"ips\" or \"nearest\"");
    if ((unsigned)o->kernel > FV_RBF_WENDLAND_C2)
        return fv_fail(err, FV_ERR_INVALID, "structure.mapping.kernel: must be \"auto\", \"tps\" or \"wendland\"");
    int rc = nonnegative(o->support_radius, "structure.mapping.support_radius", err);
    if (!rc)
        rc = finite(o->max_distance, "structure.mapping.max_distance", err);
    if (!rc && (s->n_point_masses > 0 || s->n_point_loads > 0))
        rc = fv_fail(err, FV_ERR_INVALID, "structure.point_masses / point_loads: not with structure.input (put "
                                          "masses in the .inp as *MASS elements)");
    return rc;
}

static int check_structure(const fv_case *c, fv_error *err)
{
    const fv_structure *s = &c->structure;
    if (s->model != FV_STRUCT_BEAM && s->model != FV_STRUCT_CALCULIX)
        return fv_fail(err, FV_ERR_INVALID, "structure.model: must be \"beam\" or \"calculix\"");
    if (!s->sections)
        return fv_fail(err, FV_ERR_INVALID, "structure: section properties missing (one per region)");
    if (s->model == FV_STRUCT_BEAM) {
        if (s->elements < 1 || s->elements > FV_CASE_MAX_PANELS)
            return fv_fail(err, FV_ERR_INVALID, "structure.elements: must be in 1..%d (got %d)", FV_CASE_MAX_PANELS, s->elements);
        if (!(s->axis_chord_fraction >= 0.0 && s->axis_chord_fraction <= 1.0))
            return fv_fail(err, FV_ERR_INVALID, "structure.axis_chord_fraction: must lie in [0, 1] (got %g)", s->axis_chord_fraction);
    }
    int rc = finite(s->gravity, "structure.gravity", err);
    if (!rc && s->input[0])
        return check_user_model(s, err);
    for (int r = 0; !rc && r < c->n_regions; r++)
        rc = check_section(s, r, err);
    return rc ? rc : check_points(s, err);
}

static int check_coupling(const fv_coupling *k, fv_error *err)
{
    if (k->increments < 1 || k->increments > 100000)
        return fv_fail(err, FV_ERR_INVALID, "coupling.increments: must be in 1..100000 (got %d)", k->increments);
    if (k->min_iterations < 1)
        return fv_fail(err, FV_ERR_INVALID, "coupling.min_iterations: must be >= 1 (got %d)", k->min_iterations);
    if (k->max_iterations < k->min_iterations || k->max_iterations > 100000)
        return fv_fail(err, FV_ERR_INVALID, "coupling.max_iterations: must be in min_iterations..100000 (got %d)", k->max_iterations);
    int rc;
    if ((rc = nonnegative(k->tolerance, "coupling.tolerance", err)) ||
        (rc = nonnegative(k->abs_tolerance, "coupling.abs_tolerance", err)))
        return rc;
    if (k->tolerance == 0.0 && k->abs_tolerance == 0.0)
        return fv_fail(err, FV_ERR_INVALID, "coupling.tolerance: tolerance and abs_tolerance cannot both be 0 (no convergence test)");
    /* Up to 2: over-relaxation of a constant scheme or Aitken's start value. */
    if (!(k->relaxation > 0.0 && k->relaxation <= 2.0))
        return fv_fail(err, FV_ERR_INVALID, "coupling.relaxation: must lie in (0, 2] (got %g)", k->relaxation);
    if ((unsigned)k->acceleration > FV_ACCEL_IQN_ILS)
        return fv_fail(err, FV_ERR_INVALID, "coupling.acceleration: unknown scheme %d", (int)k->acceleration);
    if (k->iqn_reuse < 0 || k->iqn_reuse > 1000)
        return fv_fail(err, FV_ERR_INVALID, "coupling.iqn_reuse: must be in 0..1000 (got %d)", k->iqn_reuse);
    if (!isfinite(k->divergence_factor) || !(k->divergence_factor > 1.0))
        return fv_fail(err, FV_ERR_INVALID, "coupling.divergence_factor: must be a finite number > 1 (got %g)", k->divergence_factor);
    return FV_OK;
}

/* Bounds of the flutter keys that keep omega = k V / b and Q(k) finite:
 * a reduced frequency of a few units is already far beyond flutter (k < 2
 * in practice), a semichord is the wing's within a factor of 100. */
#define FLUTTER_K_MAX 1000.0
#define FLUTTER_SEMICHORD_FACTOR 100.0

static int check_flutter(const fv_case *c, fv_error *err)
{
    const fv_flutter_case *f = &c->flutter;
    if ((unsigned)f->aero > FV_FLUTTER_AERO_DLM)
        return fv_fail(err, FV_ERR_INVALID, "flutter.aero: must be \"strip\" or \"dlm\"");
    if (f->method != 0 && f->method != 1)
        return fv_fail(err, FV_ERR_INVALID, "flutter.method: must be \"pk\" or \"g\"");
    if (f->modes < 1 || f->modes > 1000)
        return fv_fail(err, FV_ERR_INVALID, "flutter.modes: must be in 1..1000 (got %d)", f->modes);
    if (!(f->v_min >= 0.0) || !isfinite(f->v_min))
        return fv_fail(err, FV_ERR_INVALID, "flutter.speeds.min: must be a finite number >= 0 (got %g)", f->v_min);
    if (!(f->v_max > f->v_min) || !isfinite(f->v_max))
        return fv_fail(err, FV_ERR_INVALID, "flutter.speeds.max: must be finite and > speeds.min (got %g, min %g)",
                       f->v_max, f->v_min);
    if (!(f->v_step > 0.0) || !isfinite(f->v_step))
        return fv_fail(err, FV_ERR_INVALID, "flutter.speeds.step: must be > 0 (got %g)", f->v_step);
    if ((f->v_max - f->v_min) / f->v_step > 100000.0)
        return fv_fail(err, FV_ERR_LIMIT, "flutter.speeds.step: more than 100000 speeds");
    if (f->v_min == 0.0)
        return fv_fail(err, FV_ERR_INVALID, "flutter.speeds.min: must be > 0 (k = omega b / V)");
    if (!(f->density >= 0.0) || !isfinite(f->density))
        return fv_fail(err, FV_ERR_INVALID, "flutter.density: must be > 0 (got %g)", f->density);
    if (!(f->semichord >= 0.0) || !isfinite(f->semichord))
        return fv_fail(err, FV_ERR_INVALID, "flutter.semichord: must be > 0 (got %g)", f->semichord);
    /* k = omega b / V: a speed, density, semichord or k the math cannot carry
     * (omega = k V / b overflows, Q(k) ~ k^2 q overflows) is refused here,
     * not found late as a failed eigenvalue solve. */
    double rho = f->density > 0.0 ? f->density : c->flow.density;
    const char *rho_key = f->density > 0.0 ? "flutter.density" : "flow.density (the sweep's density)";
    int rcq = fv_check_dynamic_pressure(f->v_min, rho, "flutter.speeds.min", rho_key, err);
    if (!rcq)
        rcq = fv_check_dynamic_pressure(f->v_max, rho, "flutter.speeds.max", rho_key, err);
    if (rcq)
        return rcq;
    double b0 = 0.5 * c->c_ref;
    if (f->semichord > 0.0 && !(f->semichord >= b0 / FLUTTER_SEMICHORD_FACTOR && f->semichord <= b0 * FLUTTER_SEMICHORD_FACTOR))
        return fv_fail(err, FV_ERR_INVALID,
                       "flutter.semichord: %g m is not within a factor %g of reference.chord / 2 = %g m (the "
                       "reference semichord scales k = omega b / V; one this far from the wing's chord makes omega "
                       "or k overflow)", f->semichord, FLUTTER_SEMICHORD_FACTOR, b0);
    if (!(f->mach >= 0.0 && f->mach < 1.0))
        return fv_fail(err, FV_ERR_INVALID, "flutter.mach: must lie in [0, 1) (subsonic doublet lattice; got %g)", f->mach);
    if (f->mach > 0.0 && f->aero != FV_FLUTTER_AERO_DLM)
        return fv_fail(err, FV_ERR_INVALID, "flutter.mach: strip theory is incompressible; a Mach number needs \"aero\": \"dlm\"");
    if (f->aero == FV_FLUTTER_AERO_DLM && c->root_gap == FV_ROOT_GAP_DUMMY)
        return fv_fail(err, FV_ERR_INVALID, "flutter.aero: the doublet lattice has no dummy root strip (wing.root_gap \"dummy\"); use \"offset\" or none");
    if (f->prestress != 0 && f->prestress != 1)
        return fv_fail(err, FV_ERR_INVALID, "flutter.prestress: must be true or false");
    if (!f->prestress && c->has_structure && c->structure.model == FV_STRUCT_CALCULIX && c->structure.input[0])
        return fv_fail(err, FV_ERR_INVALID,
                       "flutter.prestress: false (linear modes of the deformed shape) needs the built-in CalculiX "
                       "plate; with structure.input the modes are the prestressed ones");
    if (!(f->structural_damping >= 0.0 && f->structural_damping <= 1.0))
        return fv_fail(err, FV_ERR_INVALID, "flutter.structural_damping: must lie in [0, 1] (got %g)", f->structural_damping);
    if (f->n_k < 0 || f->n_k > FV_FLUTTER_MAX_K)
        return fv_fail(err, FV_ERR_INVALID, "flutter.reduced_frequencies: %d values, 1..%d allowed", f->n_k, FV_FLUTTER_MAX_K);
    for (int i = 0; i < f->n_k; i++) {
        if (!(f->k[i] >= 0.0 && f->k[i] <= FLUTTER_K_MAX))
            return fv_fail(err, FV_ERR_INVALID,
                           "flutter.reduced_frequencies[%d]: must lie in [0, %g] (got %g; k = omega b / V, and Q(k) "
                           "grows as k^2)", i, FLUTTER_K_MAX, f->k[i]);
        if (i > 0 && !(f->k[i] > f->k[i - 1]))
            return fv_fail(err, FV_ERR_INVALID, "flutter.reduced_frequencies[%d]: must be strictly ascending (%g after %g)", i, f->k[i], f->k[i - 1]);
    }
    if (!c->has_structure)
        return fv_fail(err, FV_ERR_INVALID, "flutter: the case needs a structure section (the modes come from it)");
    return FV_OK;
}

int fv_case_validate(const fv_case *c, fv_error *err)
{
    if (!c)
        return fv_fail(err, FV_ERR_INVALID, "case: NULL");
    if (!c->name[0] || memchr(c->name, '\0', sizeof c->name) == NULL || strchr(c->name, '/'))
        return fv_fail(err, FV_ERR_INVALID, "name: must be a non-empty file-name-safe string (no '/')");
    int rc = check_wing(c, err);
    if (!rc)
        rc = check_flow(c, err);
    if (!rc && c->has_structure)
        rc = check_structure(c, err);
    if (!rc && c->has_coupling)
        rc = check_coupling(&c->coupling, err);
    if (!rc && c->has_flutter)
        rc = check_flutter(c, err);
    return rc;
}
