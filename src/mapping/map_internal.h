/* The mapping handle and the builders of its operators (src/mapping,
 * internal). One operator H per handle, kept in the form its method applies
 * fastest: an index and an arm per aero point (nearest, beam), an explicit
 * dense H (thin-plate and infinite-plate splines), or the sparse Cholesky
 * factor of the Wendland matrix with the Schur complement of the polynomial
 * part (Wendland). */
#ifndef FV_MAP_INTERNAL_H
#define FV_MAP_INTERNAL_H

#include "flexvlm/mapping.h"

/* Principal frame of the structural points: y = Q (x - c) / L with Q's rows
 * the principal axes (largest spread first) and L the bounding-box diagonal;
 * sig the spreads (root mean square of y along each axis, times L). */
typedef struct {
    double c[3], Q[9], L, sig[3];
    int rank; /* axes with sig_k > FV_MAP_RANK_TOL sig_0 */
} fv_map_frame;

/* A direction whose spread is below this fraction of the largest is treated
 * as absent (a flat plate's normal, a straight line's cross directions). */
#define FV_MAP_RANK_TOL 1e-6

/* A spline system whose condition estimate exceeds this is refused: its
 * solution would carry no correct digit. The Wendland figure (CHOLMOD's
 * diagonal ratio) is a lower bound that round-off caps near 1e16, so its
 * limit is lower; healthy Wendland systems are below 1e3. */
#define FV_MAP_COND_MAX 1e15
#define FV_MAP_COND_MAX_SPARSE 1e12
/* The dense splines hold the system and H: 8 (n + np)(n + np + n_aero)
 * bytes. Above this many GB they are refused rather than left to swap for
 * minutes (20 000 points: 4.9 GB and, estimated, 10 min of LU on two cores). */
#define FV_MAP_DENSE_MAX_GB 2.0

int fv_map_frame_build(const double *x, int n, fv_map_frame *f, fv_error *err);
void fv_map_frame_apply(const fv_map_frame *f, const double x[3], double y[3]);

typedef struct fv_map_wendland fv_map_wendland;

struct fv_mapping {
    fv_map_method method;
    fv_rbf_kernel kernel;
    int ns, na, dof;
    double radius, condition, max_dist, t_build;
    int far_aero; /* the aero point at max_dist */
    long nnz;
    /* nearest, beam: aero point j follows structural point near[j] with the
     * arm x_a - x_s (beam) */
    int *near;
    double *arm;
    /* tps, ips: H (n_aero rows of n_struct, row j at H + j * ldh) */
    double *H;
    int ldh;
    fv_map_wendland *w;
};

/* Dense spline: kernel 0 = r^2 log r (3-D, y of all three axes), 1 = r^2 ln r^2
 * (infinite plate: y of the first two axes only); polynomial 1 and the first
 * np - 1 y components. ys: 3 n, ya: 3 na (frame coordinates). */
int fv_map_dense_build(fv_mapping *m, int kernel, const double *ys, const double *ya, int np, fv_error *err);
/* Wendland C2 with support radius r (frame units), polynomial as above. */
int fv_map_wendland_build(fv_mapping *m, const double *ys, const double *ya, int np, double r, fv_error *err);
void fv_map_wendland_free(fv_map_wendland *w);
int fv_map_wendland_displace(const fv_mapping *m, const double *us, double *ua, fv_error *err);
int fv_map_wendland_forces(const fv_mapping *m, const double *fa, double *fs, fv_error *err);

#endif
