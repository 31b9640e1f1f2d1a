/* The fv_dlm handle: the boxes and steady part of the current geometry and
 * Mach number, a cache of LU factorisations of D(k) per (Mach, k, b_ref)
 * within the handle's byte budget (least recently used dropped first), the
 * normalwash of modes, the pressures and the generalized forces. A new
 * geometry (any node coordinate changes bit-wise) drops everything. */
#include "dlm_internal.h"
#include "flexvlm/clock.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct {
    double mach, k, b_ref;
    double complex *lu;
    lapack_int *ipiv;
    long used;
} factor_entry;

struct fv_dlm {
    fv_dlm_options o;
    /* geometry key and what depends on it */
    int nb, npc, n_nodes;
    double *xyz;
    fv_dlm_boxes bx;
    int have_geo;
    double d0_mach;
    double *d0;           /* n x n, NULL until built */
    factor_entry *cache;
    int n_cache, cap_cache;
    long clock;
    fv_dlm_stats st;
};

void fv_dlm_options_default(fv_dlm_options *o)
{
    o->mirror = 1;
    o->y_sym = 0.0;
    o->threads = 1;
    o->max_bytes = (size_t)256 << 20;
}

int fv_dlm_create(const fv_dlm_options *o, fv_dlm **out, fv_error *err)
{
    if (!out)
        return fv_fail(err, FV_ERR_INVALID, "fv_dlm_create: NULL argument");
    *out = NULL;
    fv_dlm_options def;
    fv_dlm_options_default(&def);
    if (!o)
        o = &def;
    if (!isfinite(o->y_sym))
        return fv_fail(err, FV_ERR_INVALID, "dlm.y_sym: must be finite");
    fv_dlm *d = calloc(1, sizeof *d);
    if (!d)
        return fv_fail(err, FV_ERR_NOMEM, "doublet-lattice handle");
    d->o = *o;
    d->o.mirror = o->mirror ? 1 : 0;
    if (d->o.threads < 1)
        d->o.threads = 1;
    *out = d;
    return FV_OK;
}

static size_t entry_bytes(int n)
{
    return (size_t)n * (size_t)n * sizeof(double complex) + (size_t)n * sizeof(lapack_int);
}

static void drop_cache(fv_dlm *d)
{
    for (int c = 0; c < d->n_cache; c++) {
        free(d->cache[c].lu);
        free(d->cache[c].ipiv);
    }
    d->n_cache = 0;
}

static void drop_geometry(fv_dlm *d)
{
    drop_cache(d);
    free(d->d0);
    d->d0 = NULL;
    fv_dlm_boxes_free(&d->bx);
    free(d->xyz);
    d->xyz = NULL;
    d->have_geo = 0;
}

void fv_dlm_destroy(fv_dlm *d)
{
    if (!d)
        return;
    drop_geometry(d);
    free(d->cache);
    free(d);
}

static size_t held_bytes(const fv_dlm *d)
{
    size_t b = sizeof *d + (size_t)d->cap_cache * sizeof(factor_entry);
    if (d->have_geo) {
        size_t n = (size_t)d->bx.n;
        b += fv_dlm_boxes_bytes(&d->bx) + 3 * (size_t)d->n_nodes * sizeof(double);
        if (d->d0)
            b += n * n * sizeof(double);
        b += (size_t)d->n_cache * entry_bytes(d->bx.n);
    }
    return b;
}

void fv_dlm_get_stats(const fv_dlm *d, fv_dlm_stats *st)
{
    *st = d->st;
    st->bytes = held_bytes(d);
}

static int check_mesh(const fv_mesh *m, const double *xyz, fv_error *err)
{
    if (!m || !xyz || m->nb < 1 || m->npc < 1 || m->n_nodes != (m->nb + 1) * (m->npc + 1))
        return fv_fail(err, FV_ERR_INVALID, "doublet lattice: inconsistent mesh");
    return FV_OK;
}

static int ensure_geometry(fv_dlm *d, const fv_mesh *m, const double *xyz, fv_error *err)
{
    size_t nn = 3 * (size_t)m->n_nodes;
    if (d->have_geo && d->nb == m->nb && d->npc == m->npc &&
        memcmp(d->xyz, xyz, nn * sizeof *xyz) == 0)
        return FV_OK;
    drop_geometry(d);
    d->xyz = malloc(nn * sizeof *xyz);
    if (!d->xyz)
        return fv_fail(err, FV_ERR_NOMEM, "doublet lattice: node copy");
    memcpy(d->xyz, xyz, nn * sizeof *xyz);
    int rc = fv_dlm_boxes_build(&d->bx, m, xyz, d->o.mirror, d->o.y_sym, err);
    if (rc) {
        free(d->xyz);
        d->xyz = NULL;
        return rc;
    }
    d->nb = m->nb;
    d->npc = m->npc;
    d->n_nodes = m->n_nodes;
    d->have_geo = 1;
    return FV_OK;
}

static int ensure_steady(fv_dlm *d, const fv_mesh *m, double mach, fv_error *err)
{
    if (d->d0 && d->d0_mach == mach)
        return FV_OK;
    drop_cache(d); /* factors of another Mach number are of no use now */
    size_t n = (size_t)d->bx.n;
    if (!d->d0)
        d->d0 = malloc(n * n * sizeof(double));
    if (!d->d0)
        return fv_fail(err, FV_ERR_NOMEM, "doublet lattice: steady part %zu x %zu", n, n);
    double t0 = fv_monotonic_seconds();
    int rc = fv_dlm_steady(m, d->xyz, &d->bx, mach, d->o.mirror, d->o.y_sym, d->d0, err);
    d->st.t_steady += fv_monotonic_seconds() - t0;
    if (rc) {
        free(d->d0);
        d->d0 = NULL;
        return rc;
    }
    d->d0_mach = mach;
    d->st.n_steady++;
    return FV_OK;
}

static int check_flow(double mach, double k, double b_ref, fv_error *err)
{
    if (!(mach >= 0.0 && mach < 1.0))
        return fv_fail(err, FV_ERR_INVALID, "flutter.mach: %g is not in [0, 1) (subsonic doublet lattice)", mach);
    if (!(k >= 0.0) || !isfinite(k))
        return fv_fail(err, FV_ERR_INVALID, "reduced frequency k = %g: must be finite and >= 0", k);
    if (!(b_ref > 0.0) || !isfinite(b_ref))
        return fv_fail(err, FV_ERR_INVALID, "reference semichord b_ref = %g: must be > 0", b_ref);
    return FV_OK;
}

/* Make room for one more entry within the budget; 0 if it cannot be kept. */
static int make_room(fv_dlm *d)
{
    size_t eb = entry_bytes(d->bx.n);
    if (eb > d->o.max_bytes)
        return 0;
    while (d->n_cache > 0 && (size_t)(d->n_cache + 1) * eb > d->o.max_bytes) {
        int old = 0;
        for (int c = 1; c < d->n_cache; c++)
            if (d->cache[c].used < d->cache[old].used)
                old = c;
        free(d->cache[old].lu);
        free(d->cache[old].ipiv);
        d->cache[old] = d->cache[--d->n_cache];
    }
    if (d->n_cache == d->cap_cache) {
        int cap = d->cap_cache ? 2 * d->cap_cache : 8;
        factor_entry *c = realloc(d->cache, (size_t)cap * sizeof *c);
        if (!c)
            return 0;
        d->cache = c;
        d->cap_cache = cap;
    }
    return 1;
}

/* The factorisation for (mach, k, b_ref): from the cache, or assembled and
 * factorised (into *scratch when it cannot be cached; the caller frees).
 * A buffer already in *scratch is reused: a fresh N x N buffer per k cost
 * its page faults again every time (glibc maps blocks this large anew). */
static int get_factor(fv_dlm *d, const fv_mesh *m, double mach, double k, double b_ref,
                      const double complex **lu, const lapack_int **ipiv, factor_entry *scratch,
                      fv_error *err)
{
    int rc = ensure_steady(d, m, mach, err);
    if (rc)
        return rc;
    for (int c = 0; c < d->n_cache; c++) {
        factor_entry *f = &d->cache[c];
        if (f->mach == mach && f->k == k && f->b_ref == b_ref) {
            f->used = ++d->clock;
            d->st.n_cache_hits++;
            *lu = f->lu;
            *ipiv = f->ipiv;
            return FV_OK;
        }
    }
    const int n = d->bx.n;
    factor_entry e = {mach, k, b_ref, scratch->lu, scratch->ipiv, ++d->clock};
    scratch->lu = NULL;
    scratch->ipiv = NULL;
    if (!e.lu)
        e.lu = malloc((size_t)n * (size_t)n * sizeof(double complex));
    if (!e.ipiv)
        e.ipiv = malloc((size_t)n * sizeof(lapack_int));
    if (!e.lu || !e.ipiv) {
        free(e.lu);
        free(e.ipiv);
        return fv_fail(err, FV_ERR_NOMEM, "doublet lattice: matrix %d x %d (complex)", n, n);
    }
    double t0 = fv_monotonic_seconds();
    long n_kernel = 0;
    rc = fv_dlm_assemble(&d->bx, d->d0, k / b_ref, mach, d->o.threads, 0, e.lu, &n_kernel, err);
    double t1 = fv_monotonic_seconds();
    d->st.n_kernel += n_kernel;
    if (rc) {
        free(e.lu);
        free(e.ipiv);
        return rc;
    }
    lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, e.lu, n, e.ipiv);
    d->st.t_kernel += t1 - t0;
    d->st.t_factor += fv_monotonic_seconds() - t1;
    d->st.n_assemble++;
    if (info != 0) {
        free(e.lu);
        free(e.ipiv);
        return fv_fail(err, FV_ERR_SINGULAR, "doublet-lattice matrix at k = %g, M = %g: singular (zgetrf info %d)",
                       k, mach, (int)info);
    }
    if (make_room(d)) {
        d->cache[d->n_cache++] = e;
        scratch->lu = NULL;
        scratch->ipiv = NULL;
    } else {
        *scratch = e;
    }
    *lu = e.lu;
    *ipiv = e.ipiv;
    return FV_OK;
}

/* fv_dlm_pressures with the caller's scratch factorisation (one geometry) */
static int pressures(fv_dlm *d, const fv_mesh *m, const double *xyz, double mach, double k,
                     double b_ref, int n_rhs, const double *w, double *dcp, factor_entry *scratch,
                     fv_error *err)
{
    if (!d || !w || !dcp || n_rhs < 1)
        return fv_fail(err, FV_ERR_INVALID, "fv_dlm_pressures: NULL argument or n_rhs < 1");
    const double *nodes = xyz ? xyz : (m ? m->xyz : NULL);
    int rc = check_mesh(m, nodes, err);
    if (!rc)
        rc = check_flow(mach, k, b_ref, err);
    if (!rc)
        rc = ensure_geometry(d, m, nodes, err);
    if (rc)
        return rc;
    const int n = d->bx.n;
    for (size_t q = 0; q < 2 * (size_t)n * n_rhs; q++)
        if (!isfinite(w[q]))
            return fv_fail(err, FV_ERR_INVALID, "downwash: non-finite value at panel %d (column %d)",
                           (int)(q / 2 % n), (int)(q / 2 / n));
    const double complex *lu = NULL;
    const lapack_int *ipiv = NULL;
    rc = get_factor(d, m, mach, k, b_ref, &lu, &ipiv, scratch, err);
    if (rc)
        return rc;
    if (dcp != w)
        memcpy(dcp, w, sizeof(double) * 2 * (size_t)n * n_rhs);
    lapack_int info = LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', n, n_rhs, lu, n, ipiv,
                                     (double complex *)dcp, n);
    if (info != 0)
        return fv_fail(err, FV_ERR_SINGULAR, "doublet lattice: zgetrs info %d", (int)info);
    return FV_OK;
}

int fv_dlm_pressures(fv_dlm *d, const fv_mesh *m, const double *xyz, double mach, double k,
                     double b_ref, int n_rhs, const double *w, double *dcp, fv_error *err)
{
    factor_entry scratch = {0};
    int rc = pressures(d, m, xyz, mach, k, b_ref, n_rhs, w, dcp, &scratch, err);
    free(scratch.lu);
    free(scratch.ipiv);
    return rc;
}

/* Displacement (3) and its x-derivative at chordwise fraction xi of the
 * centre strip of panel p, bilinear in the corners. */
static void panel_interp(const fv_mesh *m, const double *xyz, const double *shape, int p,
                         double xi, double u[3], double du[3])
{
    int c[4];
    fv_mesh_panel_corners(m, p, c); /* LE_A, LE_B, TE_A, TE_B */
    double dxdxi = 0.5 * ((xyz[3 * c[2]] - xyz[3 * c[0]]) + (xyz[3 * c[3]] - xyz[3 * c[1]]));
    for (int k = 0; k < 3; k++) {
        double la = shape[3 * c[0] + k], lb = shape[3 * c[1] + k];
        double ta = shape[3 * c[2] + k], tb = shape[3 * c[3] + k];
        u[k] = 0.5 * ((1.0 - xi) * (la + lb) + xi * (ta + tb));
        du[k] = 0.5 * ((ta - la) + (tb - lb)) / dxdxi;
    }
}

static int mode_downwash(const fv_mesh *m, const double *xyz, const fv_dlm_boxes *bx,
                         const fv_modes *modes, double kb, double *w, fv_error *err)
{
    const int n = bx->n;
    for (int md = 0; md < modes->n_modes; md++) {
        const double *sh = modes->shape + 3 * (size_t)md * modes->n_nodes;
        for (int p = 0; p < n; p++) {
            double u[3], du[3];
            panel_interp(m, xyz, sh, p, 0.75, u, du);
            double h = u[0] * bx->nx[p] + u[1] * bx->ny[p] + u[2] * bx->nz[p];
            double hx = du[0] * bx->nx[p] + du[1] * bx->ny[p] + du[2] * bx->nz[p];
            double *o = w + 2 * ((size_t)md * n + p);
            o[0] = hx;
            o[1] = kb * h;
            if (!isfinite(o[0]) || !isfinite(o[1]))
                return fv_fail(err, FV_ERR_INVALID, "modes: mode %d gives a non-finite downwash at panel %d",
                               md, p);
        }
    }
    return FV_OK;
}

static int check_modes(const fv_mesh *m, const fv_modes *modes, fv_error *err)
{
    if (!modes || modes->n_modes < 1 || !modes->shape)
        return fv_fail(err, FV_ERR_INVALID, "modes: none given");
    if (modes->n_nodes != m->n_nodes)
        return fv_fail(err, FV_ERR_INVALID, "modes: shapes on %d nodes, the lattice has %d",
                       modes->n_nodes, m->n_nodes);
    return FV_OK;
}

int fv_dlm_mode_downwash(const fv_mesh *m, const double *xyz, const fv_modes *modes, double k,
                         double b_ref, double *w, fv_error *err)
{
    const double *nodes = xyz ? xyz : (m ? m->xyz : NULL);
    int rc = check_mesh(m, nodes, err);
    if (!rc)
        rc = check_modes(m, modes, err);
    if (!rc)
        rc = check_flow(0.0, k, b_ref, err);
    if (rc)
        return rc;
    fv_dlm_boxes bx;
    rc = fv_dlm_boxes_build(&bx, m, nodes, 0, 0.0, err);
    if (rc)
        return rc;
    rc = mode_downwash(m, nodes, &bx, modes, k / b_ref, w, err);
    fv_dlm_boxes_free(&bx);
    return rc;
}

int fv_dlm_gaf(void *ctx, const fv_mesh *m, const double *xyz, const fv_modes *modes,
               fv_gaf *gaf, fv_error *err)
{
    fv_dlm *d = ctx;
    if (!d || !gaf || !gaf->Q || !gaf->k)
        return fv_fail(err, FV_ERR_INVALID, "fv_dlm_gaf: NULL argument");
    const double *nodes = xyz ? xyz : (m ? m->xyz : NULL);
    int rc = check_mesh(m, nodes, err);
    if (!rc)
        rc = check_modes(m, modes, err);
    if (rc)
        return rc;
    if (gaf->n_modes != modes->n_modes)
        return fv_fail(err, FV_ERR_INVALID, "gaf: sized for %d modes, %d given", gaf->n_modes,
                       modes->n_modes);
    for (int l = 0; l < gaf->n_k; l++) {
        rc = check_flow(gaf->mach, gaf->k[l], gaf->b_ref, err);
        if (rc)
            return rc;
    }
    for (size_t q = 0; q < 3 * (size_t)modes->n_modes * modes->n_nodes; q++)
        if (!isfinite(modes->shape[q]))
            return fv_fail(err, FV_ERR_INVALID, "modes: non-finite shape value (mode %d, node %d)",
                           (int)(q / 3 / modes->n_nodes), (int)(q / 3 % modes->n_nodes));
    rc = ensure_geometry(d, m, nodes, err);
    if (rc)
        return rc;
    const int n = d->bx.n, nm = modes->n_modes;
    factor_entry scratch = {0}; /* one buffer for every k that is not cached */
    double *w = malloc(sizeof(double) * 2 * (size_t)n * nm);
    double *hp = malloc(sizeof(double) * (size_t)n * nm); /* phi_i . n A at the load points */
    if (!w || !hp) {
        free(w);
        free(hp);
        return fv_fail(err, FV_ERR_NOMEM, "doublet lattice: %d modes x %d panels", nm, n);
    }
    for (int md = 0; md < nm; md++) {
        const double *sh = modes->shape + 3 * (size_t)md * modes->n_nodes;
        for (int p = 0; p < n; p++) {
            double u[3], du[3];
            panel_interp(m, nodes, sh, p, 0.25, u, du);
            hp[(size_t)md * n + p] =
                (u[0] * d->bx.nx[p] + u[1] * d->bx.ny[p] + u[2] * d->bx.nz[p]) * d->bx.area[p];
        }
    }
    for (int l = 0; l < gaf->n_k && !rc; l++) {
        double kb = gaf->k[l] / gaf->b_ref;
        rc = mode_downwash(m, nodes, &d->bx, modes, kb, w, err);
        if (!rc)
            rc = pressures(d, m, nodes, gaf->mach, gaf->k[l], gaf->b_ref, nm, w, w, &scratch, err);
        if (rc)
            break;
        double t0 = fv_monotonic_seconds();
        double *Q = gaf->Q + 2 * (size_t)l * nm * nm;
        for (int j = 0; j < nm; j++)
            for (int i = 0; i < nm; i++) {
                double re = 0.0, im = 0.0;
                const double *h = hp + (size_t)i * n, *cp = w + 2 * (size_t)j * n;
                for (int p = 0; p < n; p++) {
                    re += h[p] * cp[2 * p];
                    im += h[p] * cp[2 * p + 1];
                }
                Q[2 * (i + (size_t)nm * j)] = re;
                Q[2 * (i + (size_t)nm * j) + 1] = im;
            }
        d->st.t_gaf += fv_monotonic_seconds() - t0;
        for (size_t q = 0; q < 2 * (size_t)nm * nm; q++)
            if (!isfinite(Q[q]))
                rc = fv_fail(err, FV_ERR_SINGULAR, "doublet lattice: non-finite Q at k = %g", gaf->k[l]);
    }
    free(scratch.lu);
    free(scratch.ipiv);
    free(w);
    free(hp);
    return rc;
}
