/* One flutter analysis in process. Fixed geometry: one static solve (when
 * deformed), one set of modes and one Q(k) table, then the sweep. Matched:
 * the sweep's system provider re-solves the static equilibrium at each
 * speed asked (warm-started: only the last load increment, from the
 * previous shape and the structure's last state), recomputes the modes,
 * orders and signs them by MAC against the first set so that the modal
 * basis stays one basis across speeds, and Q(k) on the new shape. Loads,
 * Q(k) and the structure come through the seams of fv_flutter_analysis_opts, so
 * the same code runs in process and as a client of flexvlm-server.
 *
 * What a matched speed costs is Q(k): one doublet-lattice assembly and
 * factorisation per k, the equilibrium and the modes being cheap beside
 * it. So (unless opts.matched_exact) every speed gets its own equilibrium
 * and modes, but Q(k) is computed only at anchor speeds, every
 * MATCHED_V_EVERY-th sweep speed and the last, and interpolated in speed
 * between them (Lagrange through the two anchors below and the two above,
 * entry by entry: refinement trials and the sweep points between anchors)
 * where that is safe: each anchor's Q is checked against its extrapolation
 * from the anchors below, and below an anchor that misses (MATCHED_V_TOL)
 * every speed asked computes its own Q.
 * The first anchor computes the whole k list (the reference); later ones
 * compute Q exactly at a subset of it (k = 0, every MATCHED_K_EVERY-th, the
 * last two) and take the other k from the reference plus the change since
 * it, Q(k) - Q_ref(k), splined along k by the same natural spline the
 * solvers use: that change is small and smooth in k, while Q itself is not
 * at small k. Its error is estimated at every anchor (subset_gaf) and the
 * subset refined where it exceeds MATCHED_ERR_TOL. Solved speeds are kept
 * (MATCHED_KEEP): the sweep comes back to a speed after refining a
 * crossing, and the analysis ends at the flutter point it has just
 * solved. docs/PERFORMANCE.md, "Matched-point flutter", has the figures. */
#define _POSIX_C_SOURCE 200809L
#include "flexvlm/flutter_analysis.h"
#include "flexvlm/nastran.h"

#include "flexvlm/clock.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

double fv_flutter_semichord(const fv_case *c)
{
    return c->flutter.semichord > 0.0 ? c->flutter.semichord : 0.5 * c->c_ref;
}

void fv_flutter_analysis_free(fv_flutter_analysis *f)
{
    if (!f)
        return;
    free(f->xyz);
    free(f->nastran);
    fv_modes_free(&f->modes);
    fv_gaf_free(&f->gaf);
    fv_flutter_result_free(&f->res);
    memset(f, 0, sizeof *f);
}

/* The Q(k) producer the case names; a doublet lattice is made in *dlm
 * (the caller destroys it). */
static int gaf_producer(const fv_case *c, const fv_flutter_analysis_opts *o, fv_gaf_fn *fn, void **ctx,
                        fv_strip_options *strip, fv_dlm **dlm, fv_error *err)
{
    if (o->gaf_fn) {
        *fn = o->gaf_fn;
        *ctx = o->gaf_ctx;
        return FV_OK;
    }
    switch (c->flutter.aero) {
    case FV_FLUTTER_AERO_STRIP:
        strip->axis_chord_fraction = c->structure.axis_chord_fraction;
        *fn = fv_strip_gaf;
        *ctx = strip;
        return FV_OK;
    case FV_FLUTTER_AERO_DLM: {
        fv_dlm_options o;
        fv_dlm_options_default(&o);
        o.mirror = 1;
        o.y_sym = c->root_gap == FV_ROOT_GAP_OFFSET ? c->y_offset : 0.0;
        long nc = sysconf(_SC_NPROCESSORS_ONLN); /* the results do not depend on it */
        o.threads = nc > 0 ? (int)nc : 1;
        int rc = fv_dlm_create(&o, dlm, err);
        if (rc)
            return rc;
        *fn = fv_dlm_gaf;
        *ctx = *dlm;
        return FV_OK;
    }
    default:
        return fv_fail(err, FV_ERR_INVALID, "flutter.aero: unknown producer");
    }
}

/* Subset of the k list computed exactly at every anchor after the
 * reference one, and the largest estimated error of the splined Q there
 * (relative to the norm of Q at that k) before the subset is refined. A
 * relative error e of Q moves a root by about e times the aerodynamic
 * share of its stiffness; the estimate runs 3-5 times below the true error
 * where the spacing grows (geometric lists), and 5e-5 left AE-249/B's
 * flutter frequency 1.6e-4 off where 1e-5 leaves 4e-6 (measured:
 * docs/PERFORMANCE.md). */
#define MATCHED_K_EVERY 4
#define MATCHED_ERR_TOL 1e-5
/* A list this short is computed whole at every speed. */
#define MATCHED_K_MIN 12
#define MATCHED_KEEP 64
/* Every MATCHED_V_EVERY-th sweep speed (and the last) computes Q(k). An
 * anchor's Q is also extrapolated from the anchors below it (up to three);
 * where that misses by more than MATCHED_V_TOL (relative, the worst k) the
 * speeds below it are computed rather than interpolated: the modes change
 * too fast there (a wing curling into a new mode shape, modes crossing)
 * for a polynomial in speed. Interpolation is much closer than this
 * extrapolation. */
#define MATCHED_V_EVERY 2
#define MATCHED_V_TOL 1e-2

/* One matched speed solved: its equilibrium, modes and Q(k). */
typedef struct {
    int valid, anchor;          /* anchor: Q(k) computed here (else interpolated in V) */
    int trusted;                /* anchor: its Q was predicted from the anchors below within MATCHED_V_TOL */
    double speed;
    long used;
    double *xyz;
    double tip[3], CL;
    fv_modes modes;
    fv_gaf gaf;
} matched_point;

/* Everything a state needs: the structure (keeps its deformed state), the
 * aero solver for the static solves, and the current modes / Q(k). */
typedef struct {
    fv_case cs;                 /* own copy: matched changes flow.speed */
    const fv_mesh *m;
    const fv_flutter_analysis_opts *o;
    fv_structure_solver st;
    int own_st;                 /* st built here (else the borrowed equilibrium's) */
    fv_aero_fn aero_fn;
    void *aero_ctx;
    fv_solver *solver;          /* in-process loads when no aero_fn was given */
    fv_gaf_fn gaf_fn;
    void *gaf_ctx;
    fv_strip_options strip;
    fv_dlm *dlm;
    double b_ref;
    int n_k;
    double k[FV_FLUTTER_MAX_K];
    int n_modes;
    /* current state */
    int have_state;
    double speed;
    double *xyz;
    double tip[3], CL;
    fv_modes modes, ref;        /* ref: the first modes (MAC basis of a matched run) */
    fv_gaf gaf;
    int solves;
    /* matched */
    int exact;                  /* every k at every speed (the straightforward sweep) */
    double st_speed;            /* speed of the structure's state (-1: none yet) */
    matched_point pts[MATCHED_KEEP];
    int cur;                    /* pts[] of the speed asked last */
    long clock;
    fv_gaf full;                /* reference: the whole table at some speed, n_k = 0 until made */
    int n_sub, sub[FV_FLUTTER_MAX_K];
    fv_flutter_matched_stats ms;
} state;

static int static_solve(state *s, double speed, fv_error *err)
{
    fv_coupled_result r;
    memset(&r, 0, sizeof r);
    s->cs.flow.speed = speed;
    fv_coupled_hooks hooks;
    memset(&hooks, 0, sizeof hooks);
    if (s->have_state && s->xyz) {
        /* warm start: only the last increment, at full q, from the last shape */
        hooks.start_increment = s->cs.coupling.increments - 1;
        hooks.start_xyz = s->xyz;
    }
    int rc = fv_coupled_run(&s->cs, s->m, s->aero_fn, s->aero_ctx, &s->st, &hooks, &r, err);
    if (rc == FV_OK && !r.converged)
        rc = fv_fail(err, FV_ERR_CONVERGENCE, "static equilibrium at %g m/s did not converge", speed);
    if (rc == FV_OK) {
        memcpy(s->xyz, r.xyz, 3 * (size_t)s->m->n_nodes * sizeof *s->xyz);
        memcpy(s->tip, r.tip_displacement, sizeof s->tip);
        s->CL = r.CL;
        s->solves++;
    } else {
        char msg[FV_ERROR_MSG_LEN];
        snprintf(msg, sizeof msg, "%s", err->msg);
        fv_fail(err, rc, "static equilibrium at %g m/s: %s", speed, msg);
    }
    fv_coupled_result_free(&r);
    return rc;
}

/* Order and sign the new modes like the reference ones (MAC tracking). */
static int track_modes(const fv_modes *ref, fv_modes *md, fv_error *err)
{
    int *perm = malloc((size_t)md->n_modes * sizeof *perm);
    if (!perm)
        return fv_fail(err, FV_ERR_NOMEM, "mode tracking");
    fv_modes out;
    int rc = fv_modes_track(ref, md, perm, NULL, err);
    if (rc == FV_OK)
        rc = fv_modes_select(ref, md, perm, &out, err);
    free(perm);
    if (rc == FV_OK) {
        fv_modes_free(md);
        *md = out;
    }
    return rc;
}

/* The modes about the current state into s->modes (matched: ordered and
 * signed like the first set), and the default k list on the first call. */
static int state_modes(state *s, fv_error *err)
{
    fv_modes md;
    int rc = s->o->structure_modes ? s->o->structure_modes(s->o->structure_ctx, &s->cs, &s->st, s->n_modes, &md, err)
                                   : fv_analysis_beam_modes(NULL, &s->cs, &s->st, s->n_modes, &md, err);
    if (rc == FV_ERR_SINGULAR) {
        /* a singular mass matrix is the case's fault (missing masses): bad input */
        char msg[FV_ERROR_MSG_LEN];
        snprintf(msg, sizeof msg, "%s", err->msg);
        return fv_fail(err, FV_ERR_INVALID, "%s", msg);
    }
    if (rc)
        return rc;
    for (int i = 0; i < md.n_modes; i++)
        if (!(md.omega[i] > 0.0)) {
            fv_modes_free(&md);
            return fv_fail(err, FV_ERR_INVALID, "modes: mode %d is unstable (omega^2 <= 0) about this state", i + 1);
        }
    if (s->ref.n_modes) {
        if ((rc = track_modes(&s->ref, &md, err))) {
            fv_modes_free(&md);
            return rc;
        }
    } else if ((rc = fv_modes_copy(&s->ref, &md, err))) {
        fv_modes_free(&md);
        return rc;
    }
    fv_modes_free(&s->modes);
    s->modes = md;
    if (s->n_k == 0)
        s->n_k = fv_default_reduced_frequencies(md.omega[md.n_modes - 1], s->b_ref, s->cs.flutter.v_min, s->k,
                                                FV_FLUTTER_MAX_K);
    return FV_OK;
}

/* Q of s->modes on the current shape at the n_k values k[] into *g
 * (allocated here). */
static int gaf_table(state *s, int n_k, const double *k, fv_gaf *g, fv_error *err)
{
    fv_gaf_free(g);
    int rc = fv_gaf_alloc(g, s->modes.n_modes, n_k, err);
    if (rc)
        return rc;
    memcpy(g->k, k, (size_t)n_k * sizeof *k);
    g->b_ref = s->b_ref;
    g->mach = s->cs.flutter.mach;
    return s->gaf_fn(s->gaf_ctx, s->m, s->xyz, &s->modes, g, err);
}

static int modes_and_gaf(state *s, fv_error *err)
{
    int rc = state_modes(s, err);
    return rc ? rc : gaf_table(s, s->n_k, s->k, &s->gaf, err);
}

/* The subset of the k list computed at every anchor speed: k[0], every
 * MATCHED_K_EVERY-th and the last two (the natural spline's end is its
 * least accurate part), in sub[], ascending; 0 when the list is too short
 * to gain from it. */
static int matched_subset(int n_k, int *sub)
{
    if (n_k < MATCHED_K_MIN)
        return 0;
    int n = 0;
    for (int l = 0; l < n_k - 2; l += MATCHED_K_EVERY)
        sub[n++] = l;
    sub[n++] = n_k - 2;
    sub[n++] = n_k - 1;
    return n;
}

/* Relative difference of two n x n complex matrices in the Frobenius norm
 * of b. */
static double rel_diff(const double *a, const double *b, size_t len)
{
    double d = 0.0, nb = 0.0;
    for (size_t e = 0; e < len; e++) {
        d += (a[e] - b[e]) * (a[e] - b[e]);
        nb += b[e] * b[e];
    }
    return nb > 0.0 ? sqrt(d / nb) : sqrt(d);
}

/* The change since the reference, dQ = Q(k) - Q_ref(k), at points sub[0],
 * sub[step], ... of the subset (exact values in ex, of the subset's k),
 * splined and evaluated at k into q; returns dQ's spline in dQ as a
 * table of those points. */
static int delta_spline(const state *s, const fv_gaf *ex, int step, double k, double *q, fv_error *err)
{
    size_t len = 2 * (size_t)ex->n_modes * ex->n_modes;
    fv_gaf d;
    int n = 0;
    for (int j = 0; j < s->n_sub; j += step)
        n++;
    if (step > 1 && (s->n_sub - 1) % step)
        n++; /* the last point always */
    int rc = fv_gaf_alloc(&d, ex->n_modes, n, err);
    if (rc)
        return rc;
    d.b_ref = ex->b_ref;
    d.mach = ex->mach;
    n = 0;
    for (int j = 0; j < s->n_sub; j++) {
        if (j % step && j != s->n_sub - 1)
            continue;
        d.k[n] = ex->k[j];
        const double *e = ex->Q + len * j, *r = s->full.Q + len * s->sub[j];
        for (size_t x = 0; x < len; x++)
            d.Q[len * n + x] = e[x] - r[x];
        n++;
    }
    rc = fv_gaf_interpolate(&d, k, q, NULL, err);
    fv_gaf_free(&d);
    return rc;
}

/* The subset's exact values ex (of s->sub[]) and those at the n_add list
 * indices add[] (ascending, none in the subset), merged into ex and sub[]
 * in the list's order. */
static int subset_add(state *s, fv_gaf *ex, const int *add, int n_add, fv_error *err)
{
    const int nm = s->modes.n_modes, n = s->n_sub + n_add;
    const size_t len = 2 * (size_t)nm * nm;
    double ks[FV_FLUTTER_MAX_K];
    int sub[FV_FLUTTER_MAX_K];
    for (int j = 0; j < n_add; j++)
        ks[j] = s->k[add[j]];
    fv_gaf nw, mg;
    memset(&nw, 0, sizeof nw);
    int rc = gaf_table(s, n_add, ks, &nw, err);
    s->ms.k_evaluated += n_add;
    if (rc == FV_OK)
        rc = fv_gaf_alloc(&mg, nm, n, err);
    if (rc) {
        fv_gaf_free(&nw);
        return rc;
    }
    mg.b_ref = nw.b_ref;
    mg.mach = nw.mach;
    for (int i = 0, j = 0, q = 0; q < n; q++) {
        int from_sub = j >= n_add || (i < s->n_sub && s->sub[i] < add[j]);
        const fv_gaf *g = from_sub ? ex : &nw;
        int r = from_sub ? i++ : j++;
        sub[q] = from_sub ? s->sub[r] : add[r];
        mg.k[q] = g->k[r];
        memcpy(mg.Q + len * q, g->Q + len * r, len * sizeof *mg.Q);
    }
    fv_gaf_free(&nw);
    fv_gaf_free(ex);
    *ex = mg;
    memcpy(s->sub, sub, (size_t)n * sizeof *sub);
    s->n_sub = n;
    return FV_OK;
}

/* Q(k) of an anchor speed after the reference one: exact on the subset,
 * the reference plus the splined change elsewhere. The error of the
 * splined change is estimated at every other subset point j from the
 * spline on the points between (spacing twice the subset's; a cubic
 * spline's error falls as h^4: 1/16 of the difference there); where it
 * is above MATCHED_ERR_TOL the list points halfway to both neighbours of j
 * are computed too and the estimate repeated, until it holds everywhere
 * (at worst every k of the list is computed). The subset stays refined
 * for the following anchors. *err_est: the largest estimate left. */
static int subset_gaf(state *s, double *err_est, fv_error *err)
{
    const int nm = s->modes.n_modes;
    const size_t len = 2 * (size_t)nm * nm;
    double ks[FV_FLUTTER_MAX_K];
    for (int j = 0; j < s->n_sub; j++)
        ks[j] = s->k[s->sub[j]];
    fv_gaf ex;
    memset(&ex, 0, sizeof ex);
    double *q = malloc(len * sizeof *q);
    int rc = q ? gaf_table(s, s->n_sub, ks, &ex, err) : fv_fail(err, FV_ERR_NOMEM, "matched Q(k)");
    s->ms.k_evaluated += s->n_sub;
    for (int round = 0; rc == FV_OK; round++) {
        int add[FV_FLUTTER_MAX_K], n_add = 0;
        *err_est = 0.0;
        for (int j = 1; rc == FV_OK && j < s->n_sub - 1; j += 2) {
            if (s->sub[j + 1] - s->sub[j - 1] <= 2)
                continue; /* every list point around j is exact */
            if ((rc = delta_spline(s, &ex, 2, ex.k[j], q, err)))
                break;
            for (size_t x = 0; x < len; x++)
                q[x] += s->full.Q[len * s->sub[j] + x];
            double e = rel_diff(q, ex.Q + len * j, len) / 16.0;
            if (e > *err_est)
                *err_est = e;
            if (e <= MATCHED_ERR_TOL)
                continue;
            int lo = (s->sub[j - 1] + s->sub[j]) / 2, hi = (s->sub[j] + s->sub[j + 1]) / 2;
            if (lo > s->sub[j - 1] && (n_add == 0 || add[n_add - 1] < lo))
                add[n_add++] = lo;
            if (hi > s->sub[j])
                add[n_add++] = hi;
        }
        if (rc || n_add == 0)
            break;
        s->ms.refined += n_add;
        rc = subset_add(s, &ex, add, n_add, err);
    }
    if (rc == FV_OK)
        rc = fv_gaf_alloc(&s->gaf, nm, s->n_k, err);
    if (rc == FV_OK) {
        memcpy(s->gaf.k, s->k, (size_t)s->n_k * sizeof *s->k);
        s->gaf.b_ref = ex.b_ref;
        s->gaf.mach = ex.mach;
    }
    for (int l = 0, j = 0; rc == FV_OK && l < s->n_k; l++) {
        double *Q = s->gaf.Q + len * l;
        if (j < s->n_sub && s->sub[j] == l) {
            memcpy(Q, ex.Q + len * j++, len * sizeof *Q);
            continue;
        }
        if ((rc = delta_spline(s, &ex, 1, s->k[l], Q, err)))
            break;
        for (size_t x = 0; x < len; x++)
            Q[x] += s->full.Q[len * l + x];
    }
    fv_gaf_free(&ex);
    free(q);
    return rc;
}

static int copy_gaf(fv_gaf *dst, const fv_gaf *src, fv_error *err)
{
    int rc = fv_gaf_alloc(dst, src->n_modes, src->n_k, err);
    if (rc)
        return rc;
    dst->b_ref = src->b_ref;
    dst->mach = src->mach;
    memcpy(dst->k, src->k, (size_t)src->n_k * sizeof *src->k);
    memcpy(dst->Q, src->Q, 2 * (size_t)src->n_k * src->n_modes * src->n_modes * sizeof *src->Q);
    return FV_OK;
}

/* Modes and Q(k) of an anchor speed whose equilibrium was just solved. */
static int matched_modes_gaf(state *s, fv_error *err)
{
    int rc = state_modes(s, err);
    if (rc)
        return rc;
    if (s->exact || s->full.n_k == 0 || !s->n_sub) {
        rc = gaf_table(s, s->n_k, s->k, &s->gaf, err);
        s->ms.full_tables++;
        s->ms.k_evaluated += s->n_k;
        if (rc == FV_OK && !s->exact && s->full.n_k == 0) {
            rc = copy_gaf(&s->full, &s->gaf, err);
            s->ms.full_speed = s->speed;
            s->n_sub = matched_subset(s->n_k, s->sub);
        }
        return rc;
    }
    double e;
    fv_gaf_free(&s->gaf);
    if ((rc = subset_gaf(s, &e, err)))
        return rc;
    s->ms.subset_tables++;
    if (e > s->ms.max_err_est)
        s->ms.max_err_est = e;
    if (s->n_sub < s->n_k)
        return FV_OK;
    /* refined to the whole list: this speed is the new reference */
    s->ms.full_speed = s->speed;
    s->n_sub = matched_subset(s->n_k, s->sub);
    fv_gaf_free(&s->full);
    return copy_gaf(&s->full, &s->gaf, err);
}

static void point_free(matched_point *p)
{
    free(p->xyz);
    fv_modes_free(&p->modes);
    fv_gaf_free(&p->gaf);
    memset(p, 0, sizeof *p);
}

/* The sweep's speeds (fv_flutter_sweep's list): min + i step, the last
 * max; index of speed in it, or -1. */
static int sweep_index(const state *s, double speed, int *n_speeds)
{
    const fv_flutter_case *f = &s->cs.flutter;
    double span = (f->v_max - f->v_min) / f->v_step;
    int ns = (int)floor(span + 1e-9) + 1;
    if (f->v_min + (ns - 1) * f->v_step < f->v_max * (1.0 - 1e-12))
        ns++;
    *n_speeds = ns;
    for (int i = 0; i < ns; i++)
        if (speed == (i == ns - 1 ? f->v_max : f->v_min + i * f->v_step))
            return i;
    return -1;
}

/* Anchors: every other sweep speed from the first, and the last one. */
static int anchor_speed(const state *s, int i, int ns)
{
    (void)s;
    return i % MATCHED_V_EVERY == 0 || i == ns - 1;
}

static double anchor_above(const state *s, double speed)
{
    int ns;
    sweep_index(s, speed, &ns);
    const fv_flutter_case *f = &s->cs.flutter;
    for (int i = 0; i < ns; i++) {
        double v = i == ns - 1 ? f->v_max : f->v_min + i * f->v_step;
        if (v > speed && anchor_speed(s, i, ns))
            return v;
    }
    return -1.0;
}

/* Lagrange weights at speed of the n anchors idx[] into w[]. */
static void lagrange(const state *s, const int *idx, int n, double speed, double *w)
{
    for (int a = 0; a < n; a++) {
        w[a] = 1.0;
        for (int b = 0; b < n; b++)
            if (b != a)
                w[a] *= (speed - s->pts[idx[b]].speed) / (s->pts[idx[a]].speed - s->pts[idx[b]].speed);
    }
}

/* Q(k) at a speed between anchors: Lagrange in V through the (up to) two
 * anchors below and two above it, entry by entry. */
static int interpolate_gaf(state *s, double speed, fv_error *err)
{
    int idx[4], n = 0, below[2] = {-1, -1}, above[2] = {-1, -1};
    for (int i = 0; i < MATCHED_KEEP; i++) {
        const matched_point *p = &s->pts[i];
        if (!p->valid || !p->anchor)
            continue;
        int *side = p->speed <= speed ? below : above;
        double d = fabs(p->speed - speed);
        if (side[0] < 0 || d < fabs(s->pts[side[0]].speed - speed)) {
            side[1] = side[0];
            side[0] = i;
        } else if (side[1] < 0 || d < fabs(s->pts[side[1]].speed - speed))
            side[1] = i;
    }
    for (int j = 0; j < 2; j++) {
        if (below[j] >= 0)
            idx[n++] = below[j];
        if (above[j] >= 0)
            idx[n++] = above[j];
    }
    if (n == 0)
        return fv_fail(err, FV_ERR_INVALID, "matched: no Q(k) to interpolate at %g m/s", speed);
    const fv_gaf *g0 = &s->pts[idx[0]].gaf;
    fv_gaf_free(&s->gaf);
    int rc = copy_gaf(&s->gaf, g0, err);
    if (rc)
        return rc;
    size_t len = 2 * (size_t)g0->n_k * g0->n_modes * g0->n_modes;
    memset(s->gaf.Q, 0, len * sizeof *s->gaf.Q);
    double w[4];
    lagrange(s, idx, n, speed, w);
    for (int a = 0; a < n; a++) {
        const double *Q = s->pts[idx[a]].gaf.Q;
        for (size_t e = 0; e < len; e++)
            s->gaf.Q[e] += w[a] * Q[e];
    }
    s->ms.interpolated++;
    return FV_OK;
}

/* Whether s->gaf (just computed at speed) is what the (up to three)
 * anchors below predict, within MATCHED_V_TOL at every k. */
static int predicted(state *s, double speed)
{
    int idx[3], n = 0;
    for (int i = 0; i < MATCHED_KEEP; i++) {
        const matched_point *p = &s->pts[i];
        if (!p->valid || !p->anchor || !(p->speed < speed))
            continue;
        int at = n < 3 ? n++ : -1;
        if (at < 0) { /* replace the farthest if this one is nearer */
            at = 0;
            for (int j = 1; j < 3; j++)
                if (s->pts[idx[j]].speed < s->pts[idx[at]].speed)
                    at = j;
            if (!(p->speed > s->pts[idx[at]].speed))
                continue;
        }
        idx[at] = i;
    }
    if (n == 0)
        return 0;
    double w[3];
    lagrange(s, idx, n, speed, w);
    const fv_gaf *g = &s->gaf;
    const size_t len = 2 * (size_t)g->n_modes * g->n_modes;
    double worst = 0.0, *q = malloc(len * sizeof *q);
    if (!q)
        return 0;
    for (int l = 0; l < g->n_k; l++) {
        memset(q, 0, len * sizeof *q);
        for (int a = 0; a < n; a++) {
            const double *Q = s->pts[idx[a]].gaf.Q + len * l;
            for (size_t e = 0; e < len; e++)
                q[e] += w[a] * Q[e];
        }
        double r = rel_diff(q, g->Q + len * l, len);
        if (r > worst)
            worst = r;
    }
    free(q);
    if (worst > s->ms.max_v_miss)
        s->ms.max_v_miss = worst;
    return worst <= MATCHED_V_TOL;
}

/* Solves a new matched speed into a free (or the least recently used)
 * slot: *slot. */
static int matched_point_at(state *s, double speed, int anchor, int *slot, fv_error *err)
{
    int rc = static_solve(s, speed, err);
    s->st_speed = rc == FV_OK ? speed : -1.0;
    s->speed = speed;
    if (rc == FV_OK)
        rc = anchor ? matched_modes_gaf(s, err) : state_modes(s, err);
    if (rc == FV_OK && !anchor)
        rc = interpolate_gaf(s, speed, err);
    if (rc)
        return rc;
    int trusted = anchor && !s->exact && predicted(s, speed);
    s->have_state = 1;
    s->ms.speeds++;
    int k = 0; /* the least recently used */
    for (int i = 1; i < MATCHED_KEEP; i++)
        if (s->pts[i].used < s->pts[k].used)
            k = i;
    matched_point *p = &s->pts[k];
    point_free(p);
    size_t nx = 3 * (size_t)s->m->n_nodes;
    if (!(p->xyz = malloc(nx * sizeof *p->xyz)))
        return fv_fail(err, FV_ERR_NOMEM, "matched: nodes");
    memcpy(p->xyz, s->xyz, nx * sizeof *p->xyz);
    memcpy(p->tip, s->tip, sizeof p->tip);
    p->CL = s->CL;
    p->modes = s->modes; /* moved */
    p->gaf = s->gaf;
    memset(&s->modes, 0, sizeof s->modes);
    memset(&s->gaf, 0, sizeof s->gaf);
    p->speed = speed;
    p->anchor = anchor;
    p->trusted = trusted;
    p->valid = 1;
    p->used = ++s->clock;
    *slot = k;
    return FV_OK;
}

static int find_point(const state *s, double speed)
{
    for (int i = 0; i < MATCHED_KEEP; i++)
        if (s->pts[i].valid && s->pts[i].speed == speed)
            return i;
    return -1;
}

static int matched_system(void *ctx, double speed, const fv_modes **modes, const fv_gaf **gaf, fv_error *err)
{
    state *s = ctx;
    int slot = find_point(s, speed), rc = FV_OK;
    if (slot < 0) {
        int ns, i = sweep_index(s, speed, &ns);
        int anchor = s->exact || s->full.n_k == 0 || (i >= 0 && anchor_speed(s, i, ns));
        if (!anchor) {
            /* an anchor above it first (the sweep asks for it next anyway) */
            double va = anchor_above(s, speed);
            int have_above = 0;
            for (int j = 0; j < MATCHED_KEEP; j++)
                have_above |= s->pts[j].valid && s->pts[j].anchor && s->pts[j].speed > speed;
            if (!have_above && va > 0.0 && find_point(s, va) < 0)
                rc = matched_point_at(s, va, 1, &slot, err);
            else if (!have_above)
                anchor = 1; /* beyond the last anchor: an anchor itself */
            /* the nearest anchor above says whether its interval interpolates */
            int hi = -1;
            for (int j = 0; rc == FV_OK && !anchor && j < MATCHED_KEEP; j++)
                if (s->pts[j].valid && s->pts[j].anchor && s->pts[j].speed > speed &&
                    (hi < 0 || s->pts[j].speed < s->pts[hi].speed))
                    hi = j;
            if (rc == FV_OK && !anchor && (hi < 0 || !s->pts[hi].trusted))
                anchor = 1;
        }
        if (rc == FV_OK)
            rc = matched_point_at(s, speed, anchor, &slot, err);
        if (rc)
            return rc;
    }
    s->pts[slot].used = ++s->clock;
    s->cur = slot;
    *modes = &s->pts[slot].modes;
    *gaf = &s->pts[slot].gaf;
    return FV_OK;
}

/* The matched analysis ends at the speed asked last: its state becomes the
 * analysis' (xyz, tip, CL, modes, Q), the structure re-solved there when
 * the Nastran deck describes it. */
static int matched_finish(state *s, double v, fv_error *err)
{
    const fv_modes *md;
    const fv_gaf *g;
    int rc = matched_system(s, v, &md, &g, err);
    if (rc)
        return rc;
    matched_point *p = &s->pts[s->cur];
    if (s->o->nastran && s->st_speed != v) {
        if ((rc = static_solve(s, v, err)))
            return rc;
        s->st_speed = v;
    }
    memcpy(s->xyz, p->xyz, 3 * (size_t)s->m->n_nodes * sizeof *s->xyz);
    memcpy(s->tip, p->tip, sizeof s->tip);
    s->CL = p->CL;
    fv_modes_free(&s->modes);
    fv_gaf_free(&s->gaf);
    s->modes = p->modes;
    s->gaf = p->gaf;
    memset(&p->modes, 0, sizeof p->modes);
    memset(&p->gaf, 0, sizeof p->gaf);
    p->valid = 0;
    return FV_OK;
}

typedef struct {
    const char *label;
    double t0;
    int quiet;
    fv_flutter_progress_fn user;
    void *user_ctx;
    fv_line_fn say;
    void *say_ctx;
} progress_ctx;

static void progress(void *ctx, int index, int n_speeds, double speed, const double *damping, const double *omega,
                     int n_modes)
{
    const progress_ctx *p = ctx;
    if (p->user)
        p->user(p->user_ctx, index, n_speeds, speed, damping, omega, n_modes);
    if (p->quiet || !p->say)
        return;
    int worst = 0;
    for (int b = 1; b < n_modes; b++)
        if (damping[b] > damping[worst])
            worst = b;
    char line[256 + FV_ERROR_MSG_LEN];
    snprintf(line, sizeof line, "%s[%3d/%d] V %8.3f m/s  max damping %+.4f (mode %d, %.3f Hz)  %.2f s", p->label, index + 1,
            n_speeds, speed, damping[worst], worst + 1, omega[worst] / (2.0 * 3.14159265358979323846), fv_monotonic_seconds() - p->t0);
    p->say(p->say_ctx, line);
}

/* The Nastran SOL 145 deck of the wing as analysed here: the beam in its
 * state (deformed: the equilibrium; matched: that of the last speed solved),
 * the lattice the modes and Q(k) were computed on, the sweep's speeds, the
 * k list, modes and damping of this run. */
static int nastran_deck(state *s, const fv_flutter_options *fo, const fv_flutter_result *res, char **text,
                        fv_error *err)
{
    if (s->cs.structure.model != FV_STRUCT_BEAM)
        return fv_fail(err, FV_ERR_INVALID, "--nastran: the deck is written for the beam (structure.model \"beam\")");
    fv_nastran_beam_deck bd;
    int rc = fv_nastran_describe_beam(&s->cs, s->m, &s->st, s->xyz, &bd, err);
    if (rc)
        return rc;
    bd.deck.n_modes = s->modes.n_modes;
    bd.deck.density = fo->density;
    bd.deck.n_speeds = res->n_speeds;
    bd.deck.speeds = res->speed;
    bd.deck.n_k = s->n_k;
    bd.deck.k = s->k;
    bd.deck.structural_damping = fo->structural_damping;
    size_t len = 0;
    FILE *f = open_memstream(text, &len);
    if (!f)
        rc = fv_fail(err, FV_ERR_NOMEM, "--nastran: deck");
    else {
        rc = fv_nastran_flutter_write(f, &bd.deck, err);
        if (fclose(f) != 0 && rc == FV_OK)
            rc = fv_fail(err, FV_ERR_NOMEM, "--nastran: deck");
        if (rc) {
            free(*text);
            *text = NULL;
        }
    }
    fv_nastran_beam_deck_free(&bd);
    return rc;
}

/* The state of an analysis before its first solve: the case copied, the
 * nodes, the Q(k) producer, the structure (built, or the borrowed
 * equilibrium's: *eq) and the loads of the static solves. FV_OK or an error;
 * a failed copy of the case leaves nothing to close (*copied 0). */
static int state_open(state *s, const fv_case *c, const fv_mesh *m, int deformed, int matched,
                      const fv_flutter_analysis_opts *o, const fv_flutter_equilibrium **eq, int *copied, fv_error *err)
{
    memset(s, 0, sizeof *s);
    s->m = m;
    s->o = o;
    s->b_ref = fv_flutter_semichord(c);
    s->n_modes = c->flutter.modes;
    s->n_k = c->flutter.n_k;
    memcpy(s->k, c->flutter.k, sizeof s->k);
    /* strip theory's Q(k) costs next to nothing: computed whole at every speed */
    s->exact = o->matched_exact || c->flutter.aero == FV_FLUTTER_AERO_STRIP;
    s->st_speed = -1.0;
    *eq = NULL;
    int rc = fv_case_copy(&s->cs, c, err);
    *copied = rc == FV_OK;
    if (rc)
        return rc;
    s->xyz = malloc(3 * (size_t)m->n_nodes * sizeof *s->xyz);
    if (!s->xyz)
        rc = fv_fail(err, FV_ERR_NOMEM, "flutter: nodes");
    else
        memcpy(s->xyz, m->xyz, 3 * (size_t)m->n_nodes * sizeof *s->xyz);
    if (rc == FV_OK)
        rc = gaf_producer(c, o, &s->gaf_fn, &s->gaf_ctx, &s->strip, &s->dlm, err);
    *eq = deformed && !matched ? o->equilibrium : NULL;
    if (rc == FV_OK && *eq) {
        s->st = *(*eq)->st;
        memcpy(s->xyz, (*eq)->xyz, 3 * (size_t)m->n_nodes * sizeof *s->xyz);
        memcpy(s->tip, (*eq)->tip, sizeof s->tip);
        s->CL = (*eq)->CL;
    } else if (rc == FV_OK) {
        rc = o->make_structure ? o->make_structure(o->structure_ctx, c, m, &s->st, err)
                               : fv_analysis_beam_make(NULL, c, m, &s->st, err);
        s->own_st = rc == FV_OK;
    }
    if (rc == FV_OK && c->structure.model == FV_STRUCT_BEAM) {
        int nd = fv_beam_n_dof(fv_beam_structure_beam(&s->st));
        if (s->n_modes > nd)
            rc = fv_fail(err, FV_ERR_INVALID, "flutter.modes: %d modes asked, the beam has %d degrees of freedom",
                         s->n_modes, nd);
    }
    s->aero_fn = o->aero_fn;
    s->aero_ctx = o->aero_ctx;
    if (rc == FV_OK && !s->aero_fn && ((deformed && !*eq) || matched)) {
        rc = fv_solver_create(&s->cs, m, &s->solver, err);
        s->aero_fn = fv_aero_solver_fn;
        s->aero_ctx = s->solver;
    }
    return rc;
}

static void state_close(state *s)
{
    for (int i = 0; i < MATCHED_KEEP; i++)
        point_free(&s->pts[i]);
    fv_gaf_free(&s->full);
    free(s->xyz);
    fv_modes_free(&s->modes);
    fv_modes_free(&s->ref);
    fv_gaf_free(&s->gaf);
    if (s->own_st && s->st.destroy)
        s->st.destroy(s->st.ctx);
    if (s->solver)
        fv_solver_destroy(s->solver);
    fv_dlm_destroy(s->dlm);
    fv_case_free(&s->cs);
}

/* The sweep's options from the case's flutter object. */
static void sweep_options(const fv_case *c, fv_flutter_options *fo)
{
    fv_flutter_options_default(fo);
    fo->method = c->flutter.method == 1 ? FV_FLUTTER_G : FV_FLUTTER_PK;
    fo->density = c->flutter.density > 0.0 ? c->flutter.density : c->flow.density;
    fo->v_min = c->flutter.v_min;
    fo->v_max = c->flutter.v_max;
    fo->v_step = c->flutter.v_step;
    fo->structural_damping = c->flutter.structural_damping;
    fo->damping_threshold = c->flutter.damping_threshold;
    fo->weak_hump_limit = c->flutter.weak_hump_limit;
}

int fv_flutter_analysis_run(const fv_case *c, const fv_mesh *m, int deformed, int matched, const fv_flutter_analysis_opts *o,
                       fv_flutter_analysis *out, fv_error *err)
{
    memset(out, 0, sizeof *out);
    double t0 = fv_monotonic_seconds();
    state s;
    const fv_flutter_equilibrium *eq;
    int copied;
    int rc = state_open(&s, c, m, deformed, matched, o, &eq, &copied, err);
    if (!copied)
        return rc;

    fv_flutter_options fo;
    sweep_options(c, &fo);
    progress_ctx pc = { o->label ? o->label : "", t0, o->quiet, o->progress, o->progress_ctx, o->say, o->say_ctx };
    if (!o->quiet || o->progress) {
        fo.progress = progress;
        fo.progress_ctx = &pc;
    }
    out->deformed = deformed || matched;
    out->matched = matched;
    if (rc == FV_OK && matched) {
        rc = fv_flutter_sweep(matched_system, &s, &fo, &out->res, err);
        if (rc == FV_OK) {
            /* the static state at the flutter point (or at the last speed) */
            double v = out->res.has_flutter ? out->res.flutter_speed : fo.v_max;
            rc = matched_finish(&s, v, err);
            out->static_speed = v;
        }
    } else if (rc == FV_OK) {
        if (deformed) {
            rc = eq ? FV_OK : static_solve(&s, c->flow.speed, err);
            out->static_speed = c->flow.speed;
        }
        if (rc == FV_OK)
            rc = modes_and_gaf(&s, err);
        if (rc == FV_OK)
            rc = fv_flutter_solve(&s.modes, &s.gaf, &fo, &out->res, err);
    }
    if (rc == FV_OK && o->nastran)
        rc = nastran_deck(&s, &fo, &out->res, &out->nastran, err);
    if (rc == FV_OK) {
        out->has_static = out->deformed;
        memcpy(out->tip, s.tip, sizeof out->tip);
        out->CL = s.CL;
        out->n_nodes = m->n_nodes;
        out->xyz = s.xyz;
        s.xyz = NULL;
        out->modes = s.modes;
        out->gaf = s.gaf;
        memset(&s.modes, 0, sizeof s.modes);
        memset(&s.gaf, 0, sizeof s.gaf);
    }
    out->seconds = fv_monotonic_seconds() - t0;
    out->matched_stats = s.ms;
    state_close(&s);
    if (rc)
        fv_flutter_analysis_free(out);
    return rc;
}

int fv_flutter_analysis_case_run(const fv_case *c, const fv_mesh *m, const fv_flutter_analysis_opts *o, fv_flutter_analysis *main_run,
                            fv_flutter_analysis *und, int *have_und, fv_error *err)
{
    memset(main_run, 0, sizeof *main_run);
    memset(und, 0, sizeof *und);
    *have_und = 0;
    int deformed = c->flutter.deformed || c->flutter.matched;
    fv_flutter_analysis_opts fo = *o;
    fo.label = deformed ? "deformed " : "";
    int rc = fv_flutter_analysis_run(c, m, c->flutter.deformed, c->flutter.matched, &fo, main_run, err);
    if (rc == FV_OK && c->flutter.compare && deformed) {
        fo.label = "undeformed ";
        fo.nastran = 0; /* the deck is of the analysed (deformed) wing */
        rc = fv_flutter_analysis_run(c, m, 0, 0, &fo, und, err);
        *have_und = rc == FV_OK;
        if (rc)
            fv_flutter_analysis_free(main_run);
    }
    return rc;
}
