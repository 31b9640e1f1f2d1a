/* Lattice <-> structure mapping (flexvlm/mapping.h): options, validation of
 * the point sets, the choice of method and support radius, the nearest and
 * beam links, and the application of H and H^T (docs/MAPPING.md). */
#include "map_grid.h"
#include "map_internal.h"
#include "flexvlm/clock.h"
#include "../core/vec3.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Structural points closer than this fraction of their bounding-box
 * diagonal are the same point (a duplicated node of a merged mesh). */
#define FV_MAP_DUP_TOL 1e-10
/* Auto Wendland radius: this many times the median distance from a
 * structural point to its FV_MAP_RADIUS_K-th nearest neighbour (on a uniform
 * surface mesh the 10th neighbour is two spacings away, so R is three
 * spacings: about 28 neighbours inside, 14 at an edge; the median, not the
 * largest, because a mesh's edge and corner points would otherwise set R
 * and the factor's fill grows with R^2 or faster) ... */
#define FV_MAP_RADIUS_K 10
#define FV_MAP_RADIUS_SPACINGS 1.5
/* ... and at least this many times the largest aero-to-structure distance,
 * so every aero point sees several structural points. */
#define FV_MAP_RADIUS_AERO 2.0

void fv_mapping_options_default(fv_mapping_options *o)
{
    memset(o, 0, sizeof *o);
    o->method = FV_MAP_RBF;
    o->kernel = FV_RBF_AUTO;
    o->support_radius = 0.0;
    o->dense_max = 4000;
    o->max_distance = 0.0;
}

static const char *const method_names[] = {"rbf", "ips", "nearest", "beam"};
static const char *const kernel_names[] = {"auto", "tps", "wendland"};

int fv_map_method_from_name(const char *name)
{
    for (int i = 0; name && i < 4; i++)
        if (strcmp(name, method_names[i]) == 0)
            return i;
    return -1;
}

const char *fv_map_method_name(fv_map_method m)
{
    return (int)m >= 0 && (int)m < 4 ? method_names[m] : "unknown";
}

int fv_rbf_kernel_from_name(const char *name)
{
    for (int i = 0; name && i < 3; i++)
        if (strcmp(name, kernel_names[i]) == 0)
            return i;
    return -1;
}

const char *fv_rbf_kernel_name(fv_rbf_kernel k)
{
    return (int)k >= 0 && (int)k < 3 ? kernel_names[k] : "unknown";
}

void fv_mapping_destroy(fv_mapping *m)
{
    if (!m)
        return;
    free(m->near);
    free(m->arm);
    free(m->H);
    fv_map_wendland_free(m->w);
    free(m);
}

static int check_options(const fv_mapping_options *o, fv_error *err)
{
    if ((int)o->method < 0 || (int)o->method > FV_MAP_BEAM)
        return fv_fail(err, FV_ERR_INVALID, "mapping.method: %d is not one of rbf, ips, nearest, beam",
                       (int)o->method);
    if ((int)o->kernel < 0 || (int)o->kernel > FV_RBF_WENDLAND_C2)
        return fv_fail(err, FV_ERR_INVALID, "mapping.kernel: %d is not one of auto, tps, wendland", (int)o->kernel);
    if (!isfinite(o->support_radius) || o->support_radius < 0)
        return fv_fail(err, FV_ERR_INVALID, "mapping.support_radius: %g must be a finite length >= 0 (0 = auto)",
                       o->support_radius);
    if (o->dense_max < 0)
        return fv_fail(err, FV_ERR_INVALID, "mapping.dense_max: %d must be >= 0", o->dense_max);
    if (isnan(o->max_distance) || o->max_distance == INFINITY)
        return fv_fail(err, FV_ERR_INVALID, "mapping.max_distance: %g must be finite (< 0 = no check, 0 = auto)",
                       o->max_distance);
    return FV_OK;
}

static int check_points(const char *what, int n, const double *x, fv_error *err)
{
    static const char axis[3] = {'x', 'y', 'z'};
    for (int i = 0; i < n; i++)
        for (int d = 0; d < 3; d++)
            if (!isfinite(x[3 * i + d]))
                return fv_fail(err, FV_ERR_INVALID, "mapping: %s point %d has a non-finite coordinate (%c = %g)", what,
                               i, axis[d], x[3 * i + d]);
    return FV_OK;
}

static double diagonal(int n, const double *x)
{
    double lo[3], hi[3];
    for (int d = 0; d < 3; d++) {
        lo[d] = hi[d] = x[d];
        for (int i = 1; i < n; i++) {
            lo[d] = fmin(lo[d], x[3 * i + d]);
            hi[d] = fmax(hi[d], x[3 * i + d]);
        }
    }
    return sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/* The nearest other points of every point of the set in g: duplicates
 * (closer than tol) refused naming both; *hk the largest distance from a
 * point to its k-th nearest neighbour (k nearest or all of the others). */
static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The nearest other points of every point of the set in g: duplicates
 * (closer than tol) refused naming both; *hk the median over the points of
 * the distance to the k-th nearest neighbour (or the farthest, in a set of
 * k or fewer others). */
static int spacing(const fv_map_grid *g, const char *what, double tol, int k, double *hk, fv_error *err)
{
    int idx[FV_MAP_RADIUS_K];
    double d[FV_MAP_RADIUS_K];
    double *dk = malloc(sizeof(double) * (size_t)g->n);
    int nk = 0;
    *hk = 0;
    if (!dk)
        return fv_fail(err, FV_ERR_NOMEM, "mapping: spacings");
    for (int i = 0; i < g->n; i++) {
        int f = fv_map_grid_knearest(g, &g->x[3 * i], i, k, idx, d);
        if (f < 1)
            continue;
        if (d[0] <= tol) {
            int j = idx[0];
            free(dk);
            return fv_fail(err, FV_ERR_GEOMETRY, "mapping: structural points %d and %d coincide%s (%.3g m apart)",
                           i < j ? i : j, i < j ? j : i, what, d[0]);
        }
        dk[nk++] = d[f - 1];
    }
    if (nk) {
        qsort(dk, (size_t)nk, sizeof(double), cmp_double);
        *hk = dk[nk / 2];
    }
    free(dk);
    return FV_OK;
}

static int build_rbf(fv_mapping *m, const fv_mapping_options *o, const double *xs, const double *xa, double h10,
                     fv_error *err)
{
    const int n = m->ns, na = m->na;
    fv_map_frame f;
    int rc = fv_map_frame_build(xs, n, &f, err);
    if (rc)
        return rc;
    if (f.rank < 2)
        return fv_fail(err, FV_ERR_GEOMETRY,
                       "mapping: the %d structural points are collinear (spreads %.3g, %.3g, %.3g m): %s needs a "
                       "surface; use method beam or nearest for a line of points",
                       n, f.sig[0], f.sig[1], f.sig[2], m->method == FV_MAP_IPS ? "the infinite-plate spline"
                                                                                : "the radial-basis spline");
    double *ys = malloc(sizeof(double) * 3 * (size_t)n), *ya = malloc(sizeof(double) * 3 * (size_t)na);
    if (!ys || !ya) {
        free(ys);
        free(ya);
        return fv_fail(err, FV_ERR_NOMEM, "mapping: frame coordinates");
    }
    for (int i = 0; i < n; i++)
        fv_map_frame_apply(&f, &xs[3 * i], &ys[3 * i]);
    for (int j = 0; j < na; j++)
        fv_map_frame_apply(&f, &xa[3 * j], &ya[3 * j]);
    if (m->method == FV_MAP_IPS) {
        /* the plate spline sees the in-plane coordinates only: two points
         * over each other (the skins of a box) are one point to it */
        double *yp = malloc(sizeof(double) * 3 * (size_t)n), h;
        if (!yp)
            rc = fv_fail(err, FV_ERR_NOMEM, "mapping: plane coordinates");
        fv_map_grid g;
        if (!rc) {
            for (int i = 0; i < n; i++) {
                yp[3 * i] = ys[3 * i];
                yp[3 * i + 1] = ys[3 * i + 1];
                yp[3 * i + 2] = 0;
            }
            if (fv_map_grid_build(&g, yp, n))
                rc = fv_fail(err, FV_ERR_NOMEM, "mapping: neighbour grid");
            else {
                rc = spacing(&g, " in the plane of the infinite-plate spline", FV_MAP_DUP_TOL, 1, &h, err);
                fv_map_grid_free(&g);
            }
        }
        free(yp);
        if (!rc)
            rc = fv_map_dense_build(m, 1, ys, ya, 3, err);
    } else {
        int np = 1 + (f.rank < 3 ? f.rank : 3);
        fv_rbf_kernel k = o->kernel;
        if (k == FV_RBF_AUTO)
            k = n <= o->dense_max ? FV_RBF_TPS : FV_RBF_WENDLAND_C2;
        m->kernel = k;
        if (k == FV_RBF_TPS)
            rc = fv_map_dense_build(m, 0, ys, ya, np, err);
        else {
            double R = o->support_radius;
            if (R == 0)
                R = fmax(FV_MAP_RADIUS_SPACINGS * h10, FV_MAP_RADIUS_AERO * m->max_dist);
            else if (m->max_dist >= R)
                rc = fv_fail(err, FV_ERR_INVALID,
                             "mapping.support_radius: %g m leaves aero point %d with no structural point within it "
                             "(it is %.3g m from the nearest)",
                             R, m->far_aero, m->max_dist);
            m->radius = R;
            if (!rc)
                rc = fv_map_wendland_build(m, ys, ya, np, R / f.L, err);
        }
    }
    free(ys);
    free(ya);
    return rc;
}

int fv_mapping_create(const fv_mapping_options *o, int n_struct, const double *xs, int n_aero, const double *xa,
                      fv_mapping **out, fv_error *err)
{
    fv_mapping_options def;
    if (!out)
        return fv_fail(err, FV_ERR_INVALID, "mapping: NULL output");
    *out = NULL;
    if (!o) {
        fv_mapping_options_default(&def);
        o = &def;
    }
    int rc = check_options(o, err);
    if (rc)
        return rc;
    const int spline = o->method == FV_MAP_RBF || o->method == FV_MAP_IPS;
    if (n_struct < (spline ? 3 : 1))
        return fv_fail(err, FV_ERR_INVALID, "mapping: %d structural points; method %s needs at least %d", n_struct,
                       fv_map_method_name(o->method), spline ? 3 : 1);
    if (n_aero < 1)
        return fv_fail(err, FV_ERR_INVALID, "mapping: %d aero points; at least 1 is needed", n_aero);
    if (!xs || !xa)
        return fv_fail(err, FV_ERR_INVALID, "mapping: NULL %s points", !xs ? "structural" : "aero");
    if ((rc = check_points("structural", n_struct, xs, err)) || (rc = check_points("aero", n_aero, xa, err)))
        return rc;
    double t0 = fv_monotonic_seconds();
    fv_mapping *m = calloc(1, sizeof *m);
    if (!m)
        return fv_fail(err, FV_ERR_NOMEM, "mapping");
    m->method = o->method;
    m->kernel = o->method == FV_MAP_RBF ? o->kernel : FV_RBF_AUTO;
    m->ns = n_struct;
    m->na = n_aero;
    m->dof = o->method == FV_MAP_BEAM ? 6 : 3;
    m->near = malloc(sizeof(int) * (size_t)n_aero);
    if (o->method == FV_MAP_BEAM)
        m->arm = malloc(sizeof(double) * 3 * (size_t)n_aero);
    fv_map_grid g;
    int have_grid = 0;
    if (!m->near || (o->method == FV_MAP_BEAM && !m->arm))
        rc = fv_fail(err, FV_ERR_NOMEM, "mapping: links");
    else if (fv_map_grid_build(&g, xs, n_struct))
        rc = fv_fail(err, FV_ERR_NOMEM, "mapping: neighbour grid");
    else
        have_grid = 1;
    double ds = diagonal(n_struct, xs), h10 = 0;
    if (!rc)
        rc = spacing(&g, "", FV_MAP_DUP_TOL * ds, spline ? FV_MAP_RADIUS_K : 1, &h10, err);
    /* every aero point's nearest structural point: the link of nearest and
     * beam, the distance check of all */
    double limit = o->max_distance;
    if (limit == 0)
        limit = 0.1 * fmax(ds, diagonal(n_aero, xa));
    for (int j = 0; !rc && j < n_aero; j++) {
        double d;
        m->near[j] = fv_map_grid_nearest(&g, &xa[3 * j], -1, &d);
        if (d > m->max_dist) {
            m->max_dist = d;
            m->far_aero = j;
        }
        if (limit >= 0 && d > limit)
            rc = fv_fail(err, FV_ERR_GEOMETRY,
                         "mapping: aero point %d is %.3g m from the nearest structural point %d (limit %.3g m, "
                         "mapping.max_distance): units?",
                         j, d, m->near[j], limit);
        if (m->arm)
            for (int k = 0; k < 3; k++)
                m->arm[3 * j + k] = xa[3 * j + k] - xs[3 * m->near[j] + k];
    }
    if (have_grid)
        fv_map_grid_free(&g);
    if (!rc && spline)
        rc = build_rbf(m, o, xs, xa, h10, err);
    if (rc) {
        fv_mapping_destroy(m);
        return rc;
    }
    m->t_build = fv_monotonic_seconds() - t0;
    *out = m;
    return FV_OK;
}

int fv_mapping_struct_dof(const fv_mapping *m)
{
    return m ? m->dof : 0;
}

int fv_mapping_n_struct(const fv_mapping *m)
{
    return m ? m->ns : 0;
}

int fv_mapping_n_aero(const fv_mapping *m)
{
    return m ? m->na : 0;
}

int fv_mapping_displace(const fv_mapping *m, const double *us, double *ua, fv_error *err)
{
    if (!m || !us || !ua)
        return fv_fail(err, FV_ERR_INVALID, "mapping displace: NULL %s", !m ? "mapping" : !us ? "u_struct" : "u_aero");
    const int na = m->na, ns = m->ns;
    switch (m->method) {
    case FV_MAP_NEAREST:
        for (int j = 0; j < na; j++)
            for (int c = 0; c < 3; c++)
                ua[3 * j + c] = us[3 * m->near[j] + c];
        return FV_OK;
    case FV_MAP_BEAM:
        for (int j = 0; j < na; j++) {
            const double *u = &us[6 * m->near[j]], *t = u + 3, *r = &m->arm[3 * j];
            ua[3 * j] = u[0] + t[1] * r[2] - t[2] * r[1];
            ua[3 * j + 1] = u[1] + t[2] * r[0] - t[0] * r[2];
            ua[3 * j + 2] = u[2] + t[0] * r[1] - t[1] * r[0];
        }
        return FV_OK;
    default:
        break;
    }
    if (m->w)
        return fv_map_wendland_displace(m, us, ua, err);
    for (int j = 0; j < na; j++) {
        const double *h = &m->H[(size_t)j * m->ldh];
        double u0 = 0, u1 = 0, u2 = 0;
        for (int i = 0; i < ns; i++) {
            u0 += h[i] * us[3 * i];
            u1 += h[i] * us[3 * i + 1];
            u2 += h[i] * us[3 * i + 2];
        }
        ua[3 * j] = u0;
        ua[3 * j + 1] = u1;
        ua[3 * j + 2] = u2;
    }
    return FV_OK;
}

int fv_mapping_forces(const fv_mapping *m, const double *fa, double *fs, fv_error *err)
{
    if (!m || !fa || !fs)
        return fv_fail(err, FV_ERR_INVALID, "mapping forces: NULL %s", !m ? "mapping" : !fa ? "f_aero" : "f_struct");
    const int na = m->na, ns = m->ns;
    if (m->w)
        return fv_map_wendland_forces(m, fa, fs, err);
    memset(fs, 0, sizeof(double) * (size_t)m->dof * (size_t)ns);
    switch (m->method) {
    case FV_MAP_NEAREST:
        for (int j = 0; j < na; j++)
            for (int c = 0; c < 3; c++)
                fs[3 * m->near[j] + c] += fa[3 * j + c];
        return FV_OK;
    case FV_MAP_BEAM:
        for (int j = 0; j < na; j++) {
            double *F = &fs[6 * m->near[j]], *M = F + 3;
            const double *f = &fa[3 * j], *r = &m->arm[3 * j];
            double rf[3];
            fv_v3_cross(r, f, rf);
            for (int c = 0; c < 3; c++) {
                F[c] += f[c];
                M[c] += rf[c];
            }
        }
        return FV_OK;
    default:
        break;
    }
    for (int j = 0; j < na; j++) {
        const double *h = &m->H[(size_t)j * m->ldh];
        const double f0 = fa[3 * j], f1 = fa[3 * j + 1], f2 = fa[3 * j + 2];
        for (int i = 0; i < ns; i++) {
            fs[3 * i] += h[i] * f0;
            fs[3 * i + 1] += h[i] * f1;
            fs[3 * i + 2] += h[i] * f2;
        }
    }
    return FV_OK;
}

void fv_mapping_get_info(const fv_mapping *m, fv_mapping_info *info)
{
    memset(info, 0, sizeof *info);
    if (!m)
        return;
    info->method = m->method;
    info->kernel = m->kernel;
    info->support_radius = m->radius;
    info->condition = m->condition;
    info->nnz = m->nnz;
    info->max_distance = m->max_dist;
    info->t_build = m->t_build;
}
