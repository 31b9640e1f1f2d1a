/* Panel geometry from the current (deformed or not) node coordinates:
 * quarter-chord points, control points, normals from the diagonals, chords,
 * angles, the dummy root strip and the on-wing leg pieces. Everything the
 * influence sweeps and the loads need is computed here once per geometry,
 * so that the O(N^2) loops only read arrays. The 3-D quarter-chord form
 * (A = LE_A + 0.25 (TE_A - LE_A)) is used, correct for twisted panels. */
#include "panel_geometry.h"
#include "vec3.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define N_SYS_ARR 6
#define N_WING_ARR 22
#define N_PIECE_ARR 7

void fv_panels_free(fv_panels *g)
{
    if (!g)
        return;
    free(g->qx); /* one block holds every array */
    memset(g, 0, sizeof *g);
}

size_t fv_panels_bytes(const fv_panels *g)
{
    return sizeof(double) * ((size_t)3 * g->nq * g->npc + (size_t)N_SYS_ARR * g->n_sys +
                             (size_t)N_WING_ARR * g->n_wing + (size_t)N_PIECE_ARR * g->n_piece);
}

static int alloc_arrays(fv_panels *g, fv_error *err)
{
    size_t nq = (size_t)g->nq * g->npc;
    size_t total = 3 * nq + N_SYS_ARR * (size_t)g->n_sys + N_WING_ARR * (size_t)g->n_wing +
                   N_PIECE_ARR * (size_t)g->n_piece;
    double *b = calloc(total, sizeof *b);
    if (!b)
        return fv_fail(err, FV_ERR_NOMEM, "panel geometry: %zu doubles", total);
    double **q[] = {&g->qx, &g->qy, &g->qz};
    for (int k = 0; k < 3; k++, b += nq)
        *q[k] = b;
    double **sys[N_SYS_ARR] = {&g->cx, &g->cy, &g->cz, &g->nx, &g->ny, &g->nz};
    for (int k = 0; k < N_SYS_ARR; k++, b += g->n_sys)
        *sys[k] = b;
    double **w[N_WING_ARR] = {&g->mx, &g->my, &g->mz, &g->sx, &g->sy, &g->sz, &g->row_mask,
                              &g->edge_line, &g->abx, &g->aby, &g->abz, &g->cA, &g->cB,
                              &g->cmean, &g->s, &g->phi, &g->theta, &g->psi, &g->area,
                              &g->pnx, &g->pny, &g->pnz};
    for (int k = 0; k < N_WING_ARR; k++, b += g->n_wing)
        *w[k] = b;
    double **p[N_PIECE_ARR] = {&g->px, &g->py, &g->pz, &g->pdx, &g->pdy, &g->pdz, &g->piece_line};
    for (int k = 0; k < N_PIECE_ARR; k++, b += g->n_piece)
        *p[k] = b;
    return FV_OK;
}

/* Corner of system panel (is, j): corner 0 LE_A, 1 LE_B, 2 TE_A, 3 TE_B. */
static void sys_corner(const fv_panels *g, const double *xyz, int is, int j, int corner, double out[3])
{
    int edge = is + (corner == 1 || corner == 3); /* system node line */
    int jj = j + (corner >= 2);
    int i = edge - g->dummy;                      /* real node line */
    int inb = i < 0;
    if (inb)
        i = 0;
    const double *p = xyz + 3 * (size_t)(i + jj * (g->nb + 1));
    out[0] = p[0];
    out[1] = inb ? g->ysym : p[1];
    out[2] = p[2];
}


static void lerp(const double a[3], const double b[3], double t, double o[3])
{
    for (int k = 0; k < 3; k++)
        o[k] = a[k] + t * (b[k] - a[k]);
}


/* Region of real strip i (regions in order, n_span strips each). */
static int region_of_strip(const fv_case *c, int i)
{
    int first = 0;
    for (int r = 0; r < c->n_regions; r++) {
        first += c->regions[r].n_span;
        if (i < first)
            return r;
    }
    return c->n_regions - 1;
}

static int check_nodes(const fv_panels *g, const double *xyz, double *extent, fv_error *err)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int k = 0; k < g->n_nodes; k++) {
        const double *p = xyz + 3 * (size_t)k;
        if (!isfinite(p[0]) || !isfinite(p[1]) || !isfinite(p[2])) {
            int i = k % (g->nb + 1), j = k / (g->nb + 1);
            int pi = i < g->nb ? i : g->nb - 1, pj = j < g->npc ? j : g->npc - 1;
            return fv_fail(err, FV_ERR_GEOMETRY,
                           "panel %d (strip %d, row %d): node %d has a non-finite coordinate",
                           pi + pj * g->nb, pi, pj, k);
        }
        for (int c = 0; c < 3; c++) {
            lo[c] = p[c] < lo[c] ? p[c] : lo[c];
            hi[c] = p[c] > hi[c] ? p[c] : hi[c];
        }
    }
    double e = 0.0;
    for (int c = 0; c < 3; c++)
        e = hi[c] - lo[c] > e ? hi[c] - lo[c] : e;
    *extent = e;
    return e > 0.0 ? FV_OK : fv_fail(err, FV_ERR_GEOMETRY, "mesh: all nodes coincide");
}

/* Sizes the arrays for this mesh and root (kept when they already fit). */
static int panels_shape(fv_panels *g, const fv_case *c, const fv_mesh *m, fv_error *err)
{
    int dummy = c->root_gap == FV_ROOT_GAP_DUMMY;
    if (!g->qx || g->nb != m->nb || g->npc != m->npc || g->dummy != dummy) {
        fv_panels_free(g);
        g->nb = m->nb;
        g->npc = m->npc;
        g->dummy = dummy;
        g->ns = m->nb + dummy;
        g->nq = g->ns + 1;
        g->n_sys = g->ns * m->npc;
        g->n_wing = m->nb * m->npc;
        g->n_nodes = m->n_nodes;
        g->n_piece = (m->nb + 1) * m->npc;
        int rc = alloc_arrays(g, err);
        if (rc)
            return rc;
    }
    return FV_OK;
}

/* Quarter-chord points of every system node line. */
static void quarter_chord_lines(fv_panels *g, const double *xyz)
{
    const int npc = g->npc, ns = g->ns, nq = g->nq;
    for (int j = 0; j < npc; j++)
        for (int l = 0; l < nq; l++) {
            double le[3], te[3], q[3];
            int is = l < ns ? l : ns - 1;
            sys_corner(g, xyz, is, j, l < ns ? 0 : 1, le);
            sys_corner(g, xyz, is, j, l < ns ? 2 : 3, te);
            lerp(le, te, 0.25, q);
            size_t k = (size_t)l + (size_t)j * nq;
            g->qx[k] = q[0]; g->qy[k] = q[1]; g->qz[k] = q[2];
        }
}

/* Control points, normals, the real panels' geometry and the vortex core
 * of every system panel, each checked against tol. */
static int system_panels(fv_panels *g, const fv_case *c, const double *xyz, double tol, fv_error *err)
{
    const int nb = g->nb, npc = g->npc, ns = g->ns, dummy = g->dummy;
    double hmin = INFINITY;
    for (int j = 0; j < npc; j++)
        for (int is = 0; is < ns; is++) {
            double la[3], lb[3], ta[3], tb[3], a3[3], b3[3], cp[3], d1[3], d2[3], n[3];
            sys_corner(g, xyz, is, j, 0, la);
            sys_corner(g, xyz, is, j, 1, lb);
            sys_corner(g, xyz, is, j, 2, ta);
            sys_corner(g, xyz, is, j, 3, tb);
            lerp(la, ta, 0.75, a3);
            lerp(lb, tb, 0.75, b3);
            for (int k = 0; k < 3; k++)
                cp[k] = 0.5 * (a3[k] + b3[k]);
            fv_v3_sub(tb, la, d1);
            fv_v3_sub(lb, ta, d2);
            fv_v3_cross(d1, d2, n);
            double nn = fv_v3_norm(n);
            double ca[3], cb[3], ab[3];
            fv_v3_sub(ta, la, ca);
            fv_v3_sub(tb, lb, cb);
            double qa[3], qb[3];
            lerp(la, ta, 0.25, qa);
            lerp(lb, tb, 0.25, qb);
            fv_v3_sub(qb, qa, ab);
            double cA = fv_v3_norm(ca), cB = fv_v3_norm(cb), sAB = sqrt(ab[1] * ab[1] + ab[2] * ab[2]);
            int i = is - dummy;
            const char *what = NULL;
            if (!(cA > tol) || !(cB > tol))
                what = "zero chord";
            else if (!(0.5 * nn > tol * tol) || !(0.5 * nn > 1e-6 * 0.5 * (cA + cB) * fv_v3_norm(ab)))
                what = "collapsed (zero area)";
            else if (!(sAB > tol))
                what = "bound vortex parallel to the x axis";
            /* A panel whose control point lies on the symmetry plane (to 1e-6
             * of its size) coincides with its own mirror image: the system is
             * singular, or nearly so and its answers absurd. */
            if (!what && i >= 0 && fabs(cp[1] - g->ysym) <= 1e-6 * fmin(0.5 * (cA + cB), fv_v3_norm(ab)))
                return fv_fail(err, FV_ERR_GEOMETRY,
                               "wing.regions[%d]: panel %d (strip %d, row %d) lies on the symmetry plane y = %g "
                               "(control point %.3g m off it): it coincides with its mirror image, which the "
                               "symmetric half-model cannot solve (move the surface off the plane or use root_gap)",
                               region_of_strip(c, i), i + j * nb, i, j, g->ysym, fabs(cp[1] - g->ysym));
            if (what) {
                if (i < 0)
                    return fv_fail(err, FV_ERR_GEOMETRY, "dummy root panel (row %d): %s", j, what);
                return fv_fail(err, FV_ERR_GEOMETRY, "panel %d (strip %d, row %d): %s",
                               i + j * nb, i, j, what);
            }
            size_t ps = (size_t)is + (size_t)j * ns;
            g->cx[ps] = cp[0]; g->cy[ps] = cp[1]; g->cz[ps] = cp[2];
            g->nx[ps] = n[0] / nn; g->ny[ps] = n[1] / nn; g->nz[ps] = n[2] / nn;
            double h = 0.5 * (cA + cB) < sAB ? 0.5 * (cA + cB) : sAB;
            hmin = h < hmin ? h : hmin;
            if (i < 0)
                continue;
            size_t p = (size_t)i + (size_t)j * nb;
            g->mx[p] = 0.5 * (qa[0] + qb[0]);
            g->my[p] = 0.5 * (qa[1] + qb[1]);
            g->mz[p] = 0.5 * (qa[2] + qb[2]);
            double sw[3];
            lerp(lb, tb, 0.75, sw);
            g->sx[p] = sw[0]; g->sy[p] = sw[1]; g->sz[p] = sw[2];
            g->row_mask[p] = (double)j;
            g->edge_line[p] = (double)(is + 1);
            g->abx[p] = ab[0]; g->aby[p] = ab[1]; g->abz[p] = ab[2];
            g->cA[p] = cA; g->cB[p] = cB; g->cmean[p] = 0.5 * (cA + cB);
            g->s[p] = sAB;
            g->phi[p] = atan2(ab[2], ab[1]);
            g->psi[p] = atan2(ab[0], ab[1]);
            double cv[3] = {0.5 * (ca[0] + cb[0]), 0.5 * (ca[1] + cb[1]), 0.5 * (ca[2] + cb[2])};
            g->theta[p] = atan2(-cv[2], cv[0]);
            g->area[p] = 0.5 * nn;
            g->pnx[p] = g->nx[ps]; g->pny[p] = g->ny[ps]; g->pnz[p] = g->nz[ps];
        }
    g->rc2 = (1e-4 * hmin) * (1e-4 * hmin);
    return FV_OK;
}

/* On-wing leg pieces along the real node lines. */
static void leg_pieces(fv_panels *g, const double *xyz)
{
    const int nb = g->nb, npc = g->npc, nq = g->nq, dummy = g->dummy;
    for (int j = 0; j < npc; j++)
        for (int i = 0; i <= nb; i++) {
            int l = i + dummy;
            size_t kq = (size_t)l + (size_t)j * nq;
            double a[3] = {g->qx[kq], g->qy[kq], g->qz[kq]}, b[3];
            if (j + 1 < npc) {
                size_t k2 = kq + nq;
                b[0] = g->qx[k2]; b[1] = g->qy[k2]; b[2] = g->qz[k2];
            } else {
                const double *te = xyz + 3 * (size_t)(i + npc * (nb + 1));
                b[0] = te[0]; b[1] = te[1]; b[2] = te[2];
            }
            size_t k = (size_t)i + (size_t)j * (nb + 1);
            g->px[k] = 0.5 * (a[0] + b[0]);
            g->py[k] = 0.5 * (a[1] + b[1]);
            g->pz[k] = 0.5 * (a[2] + b[2]);
            /* The legs run along +x from every Q, so the chordwise vortex
             * on the wing is taken along x with the piece's x extent; the
             * node-line piece would give the free stream a spurious lift on
             * tapered or swept wings. */
            g->pdx[k] = b[0] - a[0];
            g->pdy[k] = 0.0;
            g->pdz[k] = 0.0;
            g->piece_line[k] = (double)l;
        }
}

int fv_panels_build(fv_panels *g, const fv_case *c, const fv_mesh *m,
                    const double *xyz, fv_error *err)
{
    if (m->nb < 1 || m->npc < 1)
        return fv_fail(err, FV_ERR_INVALID, "mesh: nb and npc must be >= 1");
    int rc = panels_shape(g, c, m, err);
    if (rc)
        return rc;
    g->ysym = c->root_gap == FV_ROOT_GAP_OFFSET ? c->y_offset : 0.0;

    double extent = 0.0;
    rc = check_nodes(g, xyz, &extent, err);
    if (rc)
        return rc;
    const double tol = 1e-9 * extent;
    quarter_chord_lines(g, xyz);
    rc = system_panels(g, c, xyz, tol, err);
    if (rc)
        return rc;
    leg_pieces(g, xyz);
    return FV_OK;
}
