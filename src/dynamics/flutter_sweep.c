/* The speed sweep: every branch tracked from speed to speed (one root per
 * branch, flutter_roots.c), damping zero crossings refined by the Illinois
 * method (bracketing regula falsi) between sweep points (the branch
 * re-solved at each trial speed from the state of all branches at the sweep
 * point before), the flutter point = the lowest upward crossing of the
 * criterion g (damping_threshold, default 0), the humps that stay below it
 * listed apart, and divergence from the steady eigenproblem
 * (K - q Q(0)) eta = 0. */
#include "flutter_impl.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* |g| below this is zero damping (round-off of an undamped branch) */
#define FVF_G_ZERO 1e-9

void fv_flutter_result_free(fv_flutter_result *r)
{
    if (!r)
        return;
    free(r->speed);
    free(r->damping);
    free(r->omega);
    free(r->k);
    free(r->crossings);
    free(r->participation);
    free(r->flutter_vec);
    free(r->weak_humps);
    memset(r, 0, sizeof *r);
}

int fv_divergence(const fv_modes *md, const fv_gaf *gaf, double density, int *found, double *q_div, double *v_div,
                  fv_error *err)
{
    *found = 0;
    *q_div = *v_div = 0.0;
    int n = md->n_modes;
    double *Q = malloc(2 * (size_t)n * n * sizeof *Q), *A = malloc((size_t)n * n * sizeof *A);
    double *wr = malloc((size_t)n * sizeof *wr), *wi = malloc((size_t)n * sizeof *wi);
    int rc = FV_OK;
    if (!Q || !A || !wr || !wi) {
        rc = fv_fail(err, FV_ERR_NOMEM, "divergence: %d modes", n);
        goto done;
    }
    if ((rc = fv_gaf_interpolate(gaf, 0.0, Q, NULL, err)))
        goto done;
    /* K^-1 Q(0) eta = (1/q) eta: the largest positive real eigenvalue gives
     * the lowest divergence pressure */
    for (int i = 0; i < n; i++) {
        double Ki = md->omega[i] * md->omega[i] * md->gen_mass[i];
        for (int j = 0; j < n; j++)
            A[i + n * j] = Q[2 * (i + n * j)] / Ki;
    }
    lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', n, A, n, wr, wi, NULL, 1, NULL, 1);
    if (info != 0) {
        rc = fv_fail(err, FV_ERR_SINGULAR, "divergence: eigenvalue solve failed (info %d)", (int)info);
        goto done;
    }
    double best = 0.0;
    for (int i = 0; i < n; i++)
        if (wr[i] > best && fabs(wi[i]) <= 1e-9 * fabs(wr[i]))
            best = wr[i];
    if (best > 0.0) {
        *found = 1;
        *q_div = 1.0 / best;
        *v_div = sqrt(2.0 * *q_div / density);
    }
done:
    free(Q);
    free(A);
    free(wr);
    free(wi);
    return rc;
}

typedef struct {
    fv_flutter_system_fn system;
    void *ctx;
    const fv_flutter_options *o;
    fvf_work w;
    int n;
    fvf_track tr;               /* all branches at the sweep point before */
    double complex *vec;
    /* The modal basis of the sweep point before (shapes, 3 n_nodes each):
     * when the system's modes change with speed (matched), the branches'
     * eigenvectors are carried into the new basis before they are compared */
    int n_nodes;
    double *prev_shape, *cur_shape; /* cur: the basis the roots of this sweep point are in */
    const double complex *prev_vec; /* the branches' eigenvectors in that basis */
    double complex *mapped;         /* n x n: the same in the current basis */
    double *gram, *cross, *rhs;     /* n x n, n x n, n x 2n */
} sweep;

/* s->tr.vec = the previous eigenvectors in md's basis. Same shapes: the
 * vectors themselves (fixed geometry, bit for bit). Else the least-squares
 * fit of each previous physical eigenvector Phi_prev eta by the new shapes:
 * (Phi^T Phi) eta' = Phi^T Phi_prev eta, so that the MAC compares motions
 * of the wing, not coordinates of two bases whose order or sign can differ
 * (a matched sweep orders its modes against the first set; when the modes
 * change much that order can flip between neighbouring speeds). */
static int map_refs(sweep *s, const fv_modes *md, fv_error *err)
{
    int n = s->n;
    size_t len = 3 * (size_t)md->n_nodes;
    s->tr.vec = s->prev_vec;
    if (!s->prev_shape || md->n_nodes != s->n_nodes || !memcmp(md->shape, s->prev_shape, n * len * sizeof *md->shape))
        return FV_OK;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            const double *a = md->shape + len * (size_t)i, *b = md->shape + len * (size_t)j,
                         *c = s->prev_shape + len * (size_t)j;
            double g = 0.0, x = 0.0;
            for (size_t e = 0; e < len; e++) {
                g += a[e] * b[e];
                x += a[e] * c[e];
            }
            s->gram[i + (size_t)n * j] = g;
            s->cross[i + (size_t)n * j] = x;
        }
    for (int b = 0; b < n; b++)
        for (int i = 0; i < n; i++) {
            double re = 0.0, im = 0.0;
            for (int j = 0; j < n; j++) {
                re += s->cross[i + (size_t)n * j] * creal(s->prev_vec[(size_t)n * b + j]);
                im += s->cross[i + (size_t)n * j] * cimag(s->prev_vec[(size_t)n * b + j]);
            }
            s->rhs[i + (size_t)n * (2 * b)] = re;
            s->rhs[i + (size_t)n * (2 * b + 1)] = im;
        }
    lapack_int info = LAPACKE_dposv(LAPACK_COL_MAJOR, 'U', n, 2 * n, s->gram, n, s->rhs, n);
    if (info != 0)
        return fv_fail(err, FV_ERR_SINGULAR, "flutter: the mode shapes at one speed are linearly dependent (%d)",
                       (int)info);
    for (int b = 0; b < n; b++)
        for (int i = 0; i < n; i++)
            s->mapped[(size_t)n * b + i] = s->rhs[i + (size_t)n * (2 * b)] + I * s->rhs[i + (size_t)n * (2 * b + 1)];
    s->tr.vec = s->mapped;
    return FV_OK;
}

/* The basis of the sweep point just finished becomes the previous one. */
static int promote_basis(sweep *s, fv_error *err)
{
    size_t sz = (size_t)s->n * 3 * (size_t)s->n_nodes * sizeof *s->cur_shape;
    if (!s->prev_shape && !(s->prev_shape = malloc(sz ? sz : 1)))
        return fv_fail(err, FV_ERR_NOMEM, "flutter: mode shapes");
    memcpy(s->prev_shape, s->cur_shape, sz);
    return FV_OK;
}

/* Keeps md's shapes, the basis of the roots just solved, in s->cur_shape
 * (the provider may hand over another basis when it is called again at the
 * same speed after a refinement); to_prev: and makes it the previous one. */
static int keep_basis(sweep *s, const fv_modes *md, int to_prev, fv_error *err)
{
    size_t sz = (size_t)s->n * 3 * (size_t)md->n_nodes * sizeof *md->shape;
    if (!s->cur_shape || md->n_nodes != s->n_nodes) {
        free(s->cur_shape);
        free(s->prev_shape);
        s->prev_shape = NULL;
        s->cur_shape = malloc(sz ? sz : 1);
        if (!s->cur_shape)
            return fv_fail(err, FV_ERR_NOMEM, "flutter: mode shapes");
        s->n_nodes = md->n_nodes;
    }
    memcpy(s->cur_shape, md->shape, sz);
    return to_prev ? promote_basis(s, err) : FV_OK;
}

/* Damping of branch b at speed V, from the branches at the sweep point
 * before (s->tr) and its own frequency there. */
static int branch_at(sweep *s, int b, double V, double omega0, double *g, double *omega, double complex *vec,
                     fv_error *err)
{
    const fv_modes *md;
    const fv_gaf *gaf;
    int rc = s->system(s->ctx, V, &md, &gaf, err);
    if (rc)
        return rc;
    double complex p;
    int conv;
    if ((rc = map_refs(s, md, err)) || (rc = fvf_branch_root(md, gaf, s->o, V, b, omega0, &s->tr, &s->w, &p, vec, &conv, err)))
        return rc;
    fvf_root_values(p, gaf->b_ref, V, g, omega);
    return FV_OK;
}

/* Illinois (modified regula falsi) on g_b(V) = level in [va, vb], g(va) = ga
 * and g(vb) = gb on opposite sides: bracketing, superlinear, to rel_tol. */
static int refine(sweep *s, int b, double level, double va, double ga, double vb, double gb, double omega0,
                  fv_flutter_crossing *out, double complex *vec_out, fv_error *err)
{
    double tol = (s->o->rel_tol > 0 ? s->o->rel_tol : 1e-4) * vb;
    double a = va, fa = ga - level, c = vb, fc = gb - level, x = va, omega = omega0;
    int side = 0, rc;
    for (int it = 0; it < 200 && fabs(c - a) > 0.5 * tol; it++) {
        x = (a * fc - c * fa) / (fc - fa);
        /* keep x inside and off the ends: a bisection step when regula falsi stalls */
        if (!(x > a && x < c) || it % 8 == 7)
            x = 0.5 * (a + c);
        double fx;
        if ((rc = branch_at(s, b, x, omega0, &fx, &omega, s->vec, err)))
            return rc;
        fx -= level;
        if (fx == 0.0) {
            a = c = x;
            break;
        }
        if ((fx > 0) == (fc > 0)) {
            c = x;
            fc = fx;
            if (side == -1)
                fa *= 0.5;
            side = -1;
        } else {
            a = x;
            fa = fx;
            if (side == 1)
                fc *= 0.5;
            side = 1;
        }
    }
    /* the root: the midpoint of the final bracket */
    x = 0.5 * (a + c);
    double fx;
    if ((rc = branch_at(s, b, x, omega0, &fx, &omega, vec_out, err)))
        return rc;
    const fv_gaf *gaf;
    const fv_modes *md;
    if ((rc = s->system(s->ctx, x, &md, &gaf, err)))
        return rc;
    out->branch = b;
    out->speed = x;
    out->omega = omega;
    out->k = omega * gaf->b_ref / x;
    out->rising = ga <= level;
    return FV_OK;
}

static int alloc_result(fv_flutter_result *r, int n, int ns, fv_error *err)
{
    size_t m = (size_t)n * ns;
    r->n_modes = n;
    r->n_speeds = ns;
    r->speed = calloc((size_t)ns, sizeof *r->speed);
    r->damping = calloc(m, sizeof *r->damping);
    r->omega = calloc(m, sizeof *r->omega);
    r->k = calloc(m, sizeof *r->k);
    r->participation = calloc((size_t)n, sizeof *r->participation);
    r->flutter_vec = calloc(2 * (size_t)n, sizeof *r->flutter_vec);
    if (!r->speed || !r->damping || !r->omega || !r->k || !r->participation || !r->flutter_vec)
        return fv_fail(err, FV_ERR_NOMEM, "flutter: %d modes x %d speeds", n, ns);
    return FV_OK;
}

static int add_crossing(fv_flutter_result *r, const fv_flutter_crossing *c, fv_error *err)
{
    fv_flutter_crossing *nc = realloc(r->crossings, (size_t)(r->n_crossings + 1) * sizeof *nc);
    if (!nc)
        return fv_fail(err, FV_ERR_NOMEM, "flutter: crossings");
    r->crossings = nc;
    r->crossings[r->n_crossings++] = *c;
    return FV_OK;
}

/* The flutter point from crossing c (eigenvector vec at it): its speed,
 * frequency, pressure, the eigenvector and the modes' shares of it. */
/* The onsets of the default criterion, kept with their eigenvectors so
 * that one found later to be a weak hump can give way to the next. */
typedef struct {
    int n, cap, n_modes;
    fv_flutter_crossing *c;
    double complex *vec;
} onsets;

static int onsets_add(onsets *o, const fv_flutter_crossing *c, const double complex *vec, fv_error *err)
{
    if (o->n == o->cap) {
        int cap = o->cap ? 2 * o->cap : 8;
        fv_flutter_crossing *nc = realloc(o->c, (size_t)cap * sizeof *nc);
        if (nc)
            o->c = nc;
        double complex *nv = nc ? realloc(o->vec, (size_t)cap * o->n_modes * sizeof *nv) : NULL;
        if (!nv)
            return fv_fail(err, FV_ERR_NOMEM, "flutter: onsets");
        o->vec = nv;
        o->cap = cap;
    }
    o->c[o->n] = *c;
    memcpy(o->vec + (size_t)o->n * o->n_modes, vec, (size_t)o->n_modes * sizeof *vec);
    o->n++;
    return FV_OK;
}

static int set_flutter(fv_flutter_system_fn system, void *system_ctx, const fv_flutter_options *o,
                       fv_flutter_result *out, const fv_flutter_crossing *c, const double complex *fvec, fv_error *err)
{
    int n = out->n_modes;
    out->has_flutter = 1;
    out->flutter_speed = c->speed;
    out->flutter_omega = c->omega;
    out->flutter_k = c->k;
    out->flutter_q = 0.5 * o->density * c->speed * c->speed;
    out->flutter_branch = c->branch;
    const fv_modes *mf;
    const fv_gaf *gf;
    int rc = system(system_ctx, c->speed, &mf, &gf, err);
    if (rc)
        return rc;
    double sum = 0.0;
    for (int i = 0; i < n; i++)
        sum += (out->participation[i] = creal(fvec[i] * conj(fvec[i])) * mf->gen_mass[i]);
    for (int i = 0; i < n; i++)
        out->participation[i] = sum > 0 ? out->participation[i] / sum : 0.0;
    /* phase and scale: the largest modal coordinate is 1 */
    int imax = 0;
    for (int i = 1; i < n; i++)
        if (cabs(fvec[i]) > cabs(fvec[imax]))
            imax = i;
    double complex sc = cabs(fvec[imax]) > 0 ? 1.0 / fvec[imax] : 1.0;
    for (int i = 0; i < n; i++) {
        out->flutter_vec[2 * i] = creal(fvec[i] * sc);
        out->flutter_vec[2 * i + 1] = cimag(fvec[i] * sc);
    }
    return FV_OK;
}

/* The zero crossing of branch b between sweep speeds va and vb, or 0. */
static double crossing_in(const fv_flutter_result *r, int b, int rising, double va, double vb)
{
    for (int i = 0; i < r->n_crossings; i++) {
        const fv_flutter_crossing *c = &r->crossings[i];
        if (c->branch == b && c->rising == rising && c->speed >= va && c->speed <= vb)
            return c->speed;
    }
    return 0.0;
}

/* Every run of sweep points where a branch's damping is above zero (at a
 * non-zero frequency) and whose peak stays below `limit` (the criterion, or
 * the weak-hump limit of the default criterion, which counts only humps
 * that close again in the range: one still open may be the real onset).
 * The peak is the vertex of the parabola through the largest sample and
 * its two neighbours (the sample itself at the ends of the range). */
static int weak_humps(fv_flutter_result *r, double limit, int must_close, fv_error *err)
{
    int ns = r->n_speeds;
    if (!(limit > 0.0))
        return FV_OK;
    for (int b = 0; b < r->n_modes; b++) {
        const double *g = r->damping + (size_t)b * ns, *w = r->omega + (size_t)b * ns, *V = r->speed;
        for (int s0 = 0; s0 < ns;) {
            if (!(g[s0] > FVF_G_ZERO && r->k[(size_t)b * ns + s0] > 1e-6)) {
                s0++;
                continue;
            }
            int s1 = s0, ip = s0;
            while (s1 + 1 < ns && g[s1 + 1] > FVF_G_ZERO && r->k[(size_t)b * ns + s1 + 1] > 1e-6)
                s1++;
            for (int i = s0; i <= s1; i++)
                if (g[i] > g[ip])
                    ip = i;
            fv_flutter_hump h = { .branch = b, .peak_damping = g[ip], .speed = V[ip], .omega = w[ip] };
            if (ip > 0 && ip + 1 < ns) {
                /* vertex of the parabola through (V, g) at ip - 1, ip, ip + 1 */
                double x0 = V[ip - 1], x1 = V[ip], x2 = V[ip + 1], y0 = g[ip - 1], y1 = g[ip], y2 = g[ip + 1];
                double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1), a2 = (d12 - d01) / (x2 - x0);
                if (a2 < 0.0) {
                    double xv = 0.5 * (x0 + x1) - d01 / (2.0 * a2);
                    if (xv > x0 && xv < x2) {
                        h.speed = xv;
                        h.peak_damping = y1 + d01 * (xv - x1) + a2 * (xv - x0) * (xv - x1);
                        int lo = xv < x1 ? ip - 1 : ip;
                        double t = (xv - V[lo]) / (V[lo + 1] - V[lo]);
                        h.omega = (1.0 - t) * w[lo] + t * w[lo + 1];
                    }
                }
            }
            if (h.peak_damping < limit && (!must_close || s1 + 1 < ns)) {
                h.onset = s0 > 0 ? crossing_in(r, b, 1, V[s0 - 1], V[s0]) : 0.0;
                h.offset = s1 + 1 < ns ? crossing_in(r, b, 0, V[s1], V[s1 + 1]) : 0.0;
                fv_flutter_hump *nh = realloc(r->weak_humps, (size_t)(r->n_weak_humps + 1) * sizeof *nh);
                if (!nh)
                    return fv_fail(err, FV_ERR_NOMEM, "flutter: weak humps");
                r->weak_humps = nh;
                /* ascending speed of the peak */
                int at = r->n_weak_humps;
                while (at > 0 && nh[at - 1].speed > h.speed) {
                    nh[at] = nh[at - 1];
                    at--;
                }
                nh[at] = h;
                r->n_weak_humps++;
            }
            s0 = s1 + 1;
        }
    }
    return FV_OK;
}

/* The sweep's speed options checked, and how many speeds it has: v_min,
 * v_min + step, ... and v_max last. */
static int sweep_speeds(const fv_flutter_options *o, int *ns, fv_error *err)
{
    if (!(o->v_min > 0.0) || !isfinite(o->v_min))
        return fv_fail(err, FV_ERR_INVALID, "flutter.speeds.min: must be > 0 (got %g)", o->v_min);
    if (!(o->v_max > o->v_min) || !isfinite(o->v_max))
        return fv_fail(err, FV_ERR_INVALID, "flutter.speeds.max: must be > speeds.min (got %g, min %g)", o->v_max, o->v_min);
    if (!(o->v_step > 0.0) || !isfinite(o->v_step))
        return fv_fail(err, FV_ERR_INVALID, "flutter.speeds.step: must be > 0 (got %g)", o->v_step);
    if (!(o->damping_threshold >= 0.0) || !isfinite(o->damping_threshold))
        return fv_fail(err, FV_ERR_INVALID, "flutter.damping_threshold: must be >= 0 (got %g)", o->damping_threshold);
    if (!(o->weak_hump_limit >= 0.0) || !isfinite(o->weak_hump_limit))
        return fv_fail(err, FV_ERR_INVALID, "flutter.weak_hump_limit: must be >= 0 (got %g)", o->weak_hump_limit);
    double span = (o->v_max - o->v_min) / o->v_step;
    if (span > 1e5)
        return fv_fail(err, FV_ERR_LIMIT, "flutter.speeds.step: more than 100000 speeds");
    *ns = (int)floor(span + 1e-9) + 1;
    if (o->v_min + (*ns - 1) * o->v_step < o->v_max * (1.0 - 1e-12))
        (*ns)++;
    return FV_OK;
}

static void sweep_free(sweep *s)
{
    free(s->vec);
    free(s->mapped);
    free(s->gram);
    free(s->cross);
    free(s->rhs);
    free(s->prev_shape);
    free(s->cur_shape);
    fvf_work_free(&s->w);
}

/* The roots of sweep point is (speed V) into the result's tables. */
static void record_point(fv_flutter_result *out, int is, int ns, double V, double b_ref, const double complex *pcur,
                         const int *conv, int n)
{
    for (int b = 0; b < n; b++) {
        double g, w;
        fvf_root_values(pcur[b], b_ref, V, &g, &w);
        out->damping[(size_t)b * ns + is] = g;
        out->omega[(size_t)b * ns + is] = w;
        out->k[(size_t)b * ns + is] = w * b_ref / V;
        out->unconverged_roots += !conv[b];
    }
}

/* Sweep point is (speed V) to the caller's progress callback. */
static void report_progress(const fv_flutter_options *o, const fv_flutter_result *out, int is, int ns, double V, int n)
{
    double *g = malloc((size_t)n * sizeof *g), *w = malloc((size_t)n * sizeof *w);
    if (g && w) {
        for (int b = 0; b < n; b++) {
            g[b] = out->damping[(size_t)b * ns + is];
            w[b] = out->omega[(size_t)b * ns + is];
        }
        o->progress(o->progress_ctx, is, ns, V, g, w, n);
    }
    free(g);
    free(w);
}

/* The damping crossings of every branch between sweep points is - 1 and is
 * (speed V): refined and recorded, the flutter point kept (the lowest
 * onset; its onsets in on when weak humps are sorted out later); then the
 * system asked at V again (*md, *gaf) when it may have moved. */
static int crossings(sweep *s, onsets *on, int is, int ns, double V, double level, double weak_limit,
                     const double *prev_omega, double complex *fvec, const fv_modes **md, const fv_gaf **gaf,
                     fv_flutter_result *out, fv_error *err)
{
    int rc = FV_OK;
    int moved = 0;
    for (int b = 0; b < s->n; b++) {
        double ga = out->damping[(size_t)b * ns + is - 1], gb = out->damping[(size_t)b * ns + is];
        double wa = out->omega[(size_t)b * ns + is - 1], wb = out->omega[(size_t)b * ns + is];
        /* a zero-frequency root turning unstable is divergence, not flutter */
        if (wa * (*gaf)->b_ref / V < 1e-6 || wb * (*gaf)->b_ref / V < 1e-6)
            continue;
        /* a branch the aerodynamics do not touch (an in-plane mode under
         * strip theory) has damping 0 up to round-off: not a crossing */
        int up = ga <= 0.0 && gb > FVF_G_ZERO, down = ga > FVF_G_ZERO && gb <= 0.0;
        fv_flutter_crossing c;
        if (up || down) {
            moved = 1;
            if ((rc = refine(s, b, 0.0, out->speed[is - 1], ga, V, gb, prev_omega[b], &c, fvec, err)) ||
                (rc = add_crossing(out, &c, err)))
                return rc;
        }
        /* the flutter point: g rising through the criterion (with
         * level 0 the onset just refined) */
        if (level > 0.0 && ga <= level && gb > level) {
            moved = 1;
            if ((rc = refine(s, b, level, out->speed[is - 1], ga, V, gb, prev_omega[b], &c, fvec, err)))
                return rc;
        } else if (!(level == 0.0 && up)) {
            continue;
        }
        if (weak_limit > 0.0 && (rc = onsets_add(on, &c, fvec, err)))
            return rc;
        if (!out->has_flutter || c.speed < out->flutter_speed) {
            if ((rc = set_flutter(s->system, s->ctx, s->o, out, &c, fvec, err)))
                return rc;
        }
    }
    /* the system provider may have moved (refinement): back to V (once
     * a crossing was found, at every later speed too, as a matched
     * provider's warm starts have always seen it) */
    if ((moved || out->n_crossings) && (rc = s->system(s->ctx, V, md, gaf, err)))
        return rc;
    return FV_OK;
}

/* With weak humps sorted out: the flutter point moved to the lowest onset
 * that does not open one, or none. */
static int flutter_past_weak_humps(sweep *s, const onsets *on, fv_flutter_result *out, fv_error *err)
{
    /* the lowest onset that does not open a weak hump; only a change of
     * the flutter point asks the system again, so results without weak
     * humps keep their bits */
    int pick = -1;
    for (int i = 0; i < on->n && pick < 0; i++) {
        int weak = 0;
        for (int h = 0; h < out->n_weak_humps; h++)
            weak |= out->weak_humps[h].branch == on->c[i].branch && out->weak_humps[h].onset == on->c[i].speed;
        if (!weak)
            pick = i;
    }
    if (pick < 0) {
        out->has_flutter = 0;
        out->flutter_speed = out->flutter_omega = out->flutter_k = out->flutter_q = 0.0;
        out->flutter_branch = 0;
    }
    else if (on->c[pick].speed != out->flutter_speed || on->c[pick].branch != out->flutter_branch)
        return set_flutter(s->system, s->ctx, s->o, out, &on->c[pick], on->vec + (size_t)pick * s->n, err);
    return FV_OK;
}

int fv_flutter_sweep(fv_flutter_system_fn system, void *system_ctx, const fv_flutter_options *o,
                     fv_flutter_result *out, fv_error *err)
{
    memset(out, 0, sizeof *out);
    if (!system || !o || !out)
        return fv_fail(err, FV_ERR_INVALID, "flutter: NULL argument");
    int ns = 0, rc = sweep_speeds(o, &ns, err);
    if (rc)
        return rc;
    const fv_modes *md;
    const fv_gaf *gaf;
    rc = system(system_ctx, o->v_min, &md, &gaf, err);
    if (rc || (rc = fvf_check(md, gaf, o, err)))
        return rc;
    int n = md->n_modes;
    sweep s = { .system = system, .ctx = system_ctx, .o = o, .n = n };
    double complex *prev = malloc((size_t)n * n * sizeof *prev), *cur = malloc((size_t)n * n * sizeof *cur);
    double complex *pcur = malloc((size_t)n * sizeof *pcur);
    double *prev_omega = malloc((size_t)n * sizeof *prev_omega);
    int *conv = malloc((size_t)n * sizeof *conv);
    s.vec = malloc((size_t)n * sizeof *s.vec);
    double complex *fvec = malloc((size_t)n * sizeof *fvec);
    double level = o->damping_threshold > 0.0 ? o->damping_threshold : 0.0;
    double weak_limit = level == 0.0 && o->weak_hump_limit > 0.0 ? o->weak_hump_limit : 0.0;
    onsets on = { .n_modes = n };
    s.mapped = malloc((size_t)n * n * sizeof *s.mapped);
    s.gram = malloc((size_t)n * n * sizeof *s.gram);
    s.cross = malloc((size_t)n * n * sizeof *s.cross);
    s.rhs = malloc(2 * (size_t)n * n * sizeof *s.rhs);
    if (!prev || !cur || !pcur || !prev_omega || !conv || !s.vec || !fvec || !s.mapped || !s.gram || !s.cross || !s.rhs ||
        (rc = fvf_work_alloc(&s.w, n, err)) ||
        (rc = alloc_result(out, n, ns, err))) {
        if (!rc)
            rc = fv_fail(err, FV_ERR_NOMEM, "flutter: %d modes", n);
        goto done;
    }
    out->criterion = level;
    out->weak_hump_limit = weak_limit;
    out->structural_damping = o->structural_damping;
    if ((rc = fv_divergence(md, gaf, o->density, &out->has_divergence, &out->divergence_q, &out->divergence_speed, err)))
        goto done;
    /* branch b starts as structural mode b of this first set of modes */
    for (int b = 0; b < n; b++) {
        prev_omega[b] = md->omega[b];
        for (int i = 0; i < n; i++)
            prev[(size_t)n * b + i] = i == b ? 1.0 : 0.0;
    }
    if ((rc = keep_basis(&s, md, 1, err)))
        goto done;
    for (int is = 0; is < ns; is++) {
        double V = is == ns - 1 ? o->v_max : o->v_min + is * o->v_step;
        out->speed[is] = V;
        if ((rc = system(system_ctx, V, &md, &gaf, err)) || (rc = fvf_check(md, gaf, o, err)))
            goto done;
        if (md->n_modes != n) {
            rc = fv_fail(err, FV_ERR_INVALID, "flutter: the system changed from %d to %d modes at V = %g", n, md->n_modes, V);
            goto done;
        }
        s.tr = (fvf_track){ .n = n, .omega = prev_omega, .vec = prev };
        s.prev_vec = prev;
        int repaired;
        if ((rc = map_refs(&s, md, err)) || (rc = fvf_roots_all(md, gaf, o, V, &s.tr, &s.w, pcur, cur, conv, &repaired, err)))
            goto done;
        out->repaired_roots += repaired;
        if ((rc = keep_basis(&s, md, 0, err)))
            goto done;
        record_point(out, is, ns, V, gaf->b_ref, pcur, conv, n);
        if (o->progress)
            report_progress(o, out, is, ns, V, n);
        /* crossings between the previous sweep point and this one */
        if (is > 0 && (rc = crossings(&s, &on, is, ns, V, level, weak_limit, prev_omega, fvec, &md, &gaf, out, err)))
            goto done;
        for (int b = 0; b < n; b++)
            prev_omega[b] = out->omega[(size_t)b * ns + is];
        if ((rc = promote_basis(&s, err)))
            goto done;
        double complex *t = prev;
        prev = cur;
        cur = t;
    }
    if ((rc = weak_humps(out, level > 0.0 ? level : weak_limit, level == 0.0, err)))
        goto done;
    if (weak_limit > 0.0 && out->has_flutter)
        rc = flutter_past_weak_humps(&s, &on, out, err);
done:
    free(on.c);
    free(on.vec);
    free(prev);
    free(cur);
    free(pcur);
    free(prev_omega);
    free(conv);
    free(fvec);
    sweep_free(&s);
    return rc;
}

typedef struct {
    const fv_modes *md;
    const fv_gaf *gaf;
} fixed_system;

static int fixed(void *ctx, double speed, const fv_modes **modes, const fv_gaf **gaf, fv_error *err)
{
    (void)speed;
    (void)err;
    const fixed_system *f = ctx;
    *modes = f->md;
    *gaf = f->gaf;
    return FV_OK;
}

int fv_flutter_solve(const fv_modes *modes, const fv_gaf *gaf, const fv_flutter_options *o, fv_flutter_result *out,
                     fv_error *err)
{
    fixed_system f = { modes, gaf };
    return fv_flutter_sweep(fixed, &f, o, out, err);
}
