/* Uniform cell list for the mapping's neighbour searches (map_grid.h). */
#include "map_grid.h"

#include <math.h>
#include <stdlib.h>

static double cells_for(const double e[3], double c)
{
    double p = 1;
    for (int d = 0; d < 3; d++)
        p *= fmax(1.0, ceil(e[d] / c));
    return p;
}

static int cell_of(const fv_map_grid *g, int d, double v)
{
    double t = floor((v - g->lo[d]) / g->cell);
    if (!(t >= 0))
        return 0;
    if (t >= g->dim[d])
        return g->dim[d] - 1;
    return (int)t;
}

int fv_map_grid_build(fv_map_grid *g, const double *x, int n)
{
    double hi[3], e[3], emax = 0;
    g->x = x;
    g->n = n;
    g->start = NULL;
    g->idx = NULL;
    for (int d = 0; d < 3; d++) {
        g->lo[d] = n > 0 ? x[d] : 0;
        hi[d] = g->lo[d];
    }
    for (int i = 1; i < n; i++)
        for (int d = 0; d < 3; d++) {
            g->lo[d] = fmin(g->lo[d], x[3 * i + d]);
            hi[d] = fmax(hi[d], x[3 * i + d]);
        }
    for (int d = 0; d < 3; d++) {
        e[d] = hi[d] - g->lo[d];
        emax = fmax(emax, e[d]);
    }
    /* about two points per cell: the smallest cell size whose cell count
     * (at least one cell per axis) is n / 2, by bisection */
    double target = fmax(1.0, 0.5 * n);
    if (emax <= 0) {
        g->cell = 1.0;
    } else {
        double a = emax * 1e-9, b = emax * 1.0000001;
        if (cells_for(e, a) <= target)
            b = a;
        for (int it = 0; it < 100 && b - a > 1e-12 * b; it++) {
            double m = 0.5 * (a + b);
            if (cells_for(e, m) <= target)
                b = m;
            else
                a = m;
        }
        g->cell = b;
    }
    size_t nc = 1;
    for (int d = 0; d < 3; d++) {
        g->dim[d] = (int)fmax(1.0, ceil(e[d] / g->cell));
        nc *= (size_t)g->dim[d];
    }
    g->start = calloc(nc + 1, sizeof(int));
    g->idx = malloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
    int *cid = malloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
    if (!g->start || !g->idx || !cid) {
        free(cid);
        fv_map_grid_free(g);
        return -1;
    }
    /* counting sort of the points by cell */
    for (int i = 0; i < n; i++) {
        const double *p = &x[3 * i];
        cid[i] = (cell_of(g, 2, p[2]) * g->dim[1] + cell_of(g, 1, p[1])) * g->dim[0] + cell_of(g, 0, p[0]);
        g->start[cid[i] + 1]++;
    }
    for (size_t c = 0; c < nc; c++)
        g->start[c + 1] += g->start[c];
    int *fill = malloc(sizeof(int) * nc);
    if (!fill) {
        free(cid);
        fv_map_grid_free(g);
        return -1;
    }
    for (size_t c = 0; c < nc; c++)
        fill[c] = g->start[c];
    for (int i = 0; i < n; i++)
        g->idx[fill[cid[i]]++] = i;
    free(fill);
    free(cid);
    return 0;
}

void fv_map_grid_free(fv_map_grid *g)
{
    free(g->start);
    free(g->idx);
    g->start = NULL;
    g->idx = NULL;
}

static double dist2(const double *a, const double *b)
{
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return dx * dx + dy * dy + dz * dz;
}

int fv_map_grid_nearest(const fv_map_grid *g, const double q[3], int exclude, double *d)
{
    int i = -1;
    double di = INFINITY;
    if (fv_map_grid_knearest(g, q, exclude, 1, &i, &di) < 1) {
        *d = INFINITY;
        return -1;
    }
    *d = di;
    return i;
}

int fv_map_grid_knearest(const fv_map_grid *g, const double q[3], int exclude, int k, int *idx, double *d)
{
    int c[3], found = 0;
    for (int a = 0; a < 3; a++)
        c[a] = cell_of(g, a, q[a]);
    int kmax = g->dim[0];
    if (g->dim[1] > kmax)
        kmax = g->dim[1];
    if (g->dim[2] > kmax)
        kmax = g->dim[2];
    /* Chebyshev rings of cells around q's (clamped) cell: a point in ring
     * r + 1 or beyond is at least r cells from q, so the search stops once
     * the k-th best distance is within r cell sizes. The k best (squared
     * distances in d until the end) are kept sorted by insertion, ties to
     * the lower index. */
    for (int ring = 0; ring <= kmax; ring++) {
        int lo[3], hi[3];
        for (int a = 0; a < 3; a++) {
            lo[a] = c[a] - ring < 0 ? 0 : c[a] - ring;
            hi[a] = c[a] + ring >= g->dim[a] ? g->dim[a] - 1 : c[a] + ring;
        }
        for (int iz = lo[2]; iz <= hi[2]; iz++)
            for (int iy = lo[1]; iy <= hi[1]; iy++)
                for (int ix = lo[0]; ix <= hi[0]; ix++) {
                    int cx = abs(ix - c[0]), cy = abs(iy - c[1]), cz = abs(iz - c[2]);
                    int cheb = cx > cy ? cx : cy;
                    if (cz > cheb)
                        cheb = cz;
                    if (cheb != ring)
                        continue;
                    int cell = (iz * g->dim[1] + iy) * g->dim[0] + ix;
                    for (int s = g->start[cell]; s < g->start[cell + 1]; s++) {
                        int i = g->idx[s];
                        if (i == exclude)
                            continue;
                        double d2 = dist2(&g->x[3 * i], q);
                        if (found == k && !(d2 < d[k - 1] || (d2 == d[k - 1] && i < idx[k - 1])))
                            continue;
                        int p = found < k ? found++ : k - 1;
                        while (p > 0 && (d[p - 1] > d2 || (d[p - 1] == d2 && idx[p - 1] > i))) {
                            d[p] = d[p - 1];
                            idx[p] = idx[p - 1];
                            p--;
                        }
                        d[p] = d2;
                        idx[p] = i;
                    }
                }
        double reach = ring * g->cell;
        if (found == k && d[k - 1] < reach * reach)
            break;
    }
    for (int a = 0; a < found; a++)
        d[a] = sqrt(d[a]);
    return found;
}

int fv_map_grid_range(const fv_map_grid *g, const double q[3], double r, int **out, int *n, int *cap)
{
    int lo[3], hi[3];
    for (int k = 0; k < 3; k++) {
        lo[k] = cell_of(g, k, q[k] - r);
        hi[k] = cell_of(g, k, q[k] + r);
    }
    double r2 = r * r;
    for (int iz = lo[2]; iz <= hi[2]; iz++)
        for (int iy = lo[1]; iy <= hi[1]; iy++)
            for (int ix = lo[0]; ix <= hi[0]; ix++) {
                int cell = (iz * g->dim[1] + iy) * g->dim[0] + ix;
                for (int s = g->start[cell]; s < g->start[cell + 1]; s++) {
                    int i = g->idx[s];
                    if (dist2(&g->x[3 * i], q) >= r2)
                        continue;
                    if (*n == *cap) {
                        int nc = *cap ? 2 * *cap : 64;
                        int *p = realloc(*out, sizeof(int) * (size_t)nc);
                        if (!p)
                            return -1;
                        *out = p;
                        *cap = nc;
                    }
                    (*out)[(*n)++] = i;
                }
            }
    return 0;
}
