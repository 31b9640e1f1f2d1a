/* Uniform cell list over a point set (src/mapping, internal): nearest-point
 * and fixed-radius queries without O(n^2) loops. The cell size is chosen
 * from the point count and the bounding box so that there are about two
 * points per occupied cell whatever the set's dimension (a plate, a wing box,
 * a beam line): the box is cut along each axis only as far as its extent
 * there allows. */
#ifndef FV_MAP_GRID_H
#define FV_MAP_GRID_H

typedef struct {
    const double *x; /* 3 n points (not owned) */
    int n;
    double lo[3], cell;
    int dim[3];
    int *start; /* dim0 dim1 dim2 + 1 offsets into idx */
    int *idx;   /* point indices, grouped by cell */
} fv_map_grid;

/* 0 or -1 (out of memory). The points must be finite. */
int fv_map_grid_build(fv_map_grid *g, const double *x, int n);
void fv_map_grid_free(fv_map_grid *g);
/* Nearest point to q other than `exclude` (-1 = none): its index (or -1 if
 * the set has no other point), *d its distance. */
int fv_map_grid_nearest(const fv_map_grid *g, const double q[3], int exclude, double *d);
/* The k nearest points to q other than `exclude`, nearest first: their
 * indices in idx[], distances in d[] (k entries each); returns how many were
 * found (fewer than k if the set is smaller). */
int fv_map_grid_knearest(const fv_map_grid *g, const double q[3], int exclude, int k, int *idx, double *d);
/* Indices of the points within distance r of q (|x - q| < r) appended to the
 * growable array *out (*n used, *cap allocated). 0 or -1 (out of memory). */
int fv_map_grid_range(const fv_map_grid *g, const double q[3], double r, int **out, int *n, int *cap);

#endif
