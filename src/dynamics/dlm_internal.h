/* The doublet-lattice method's internal pieces (dlm.h is the public face):
 * the incremental kernel (dlm_kernel.c), the quartic line integral
 * (dlm_line.c), the box geometry and steady part (dlm_boxes.c), the
 * assembly of D(k) (dlm_matrix.c) and the handle with its cache, downwash
 * and GAF (dlm_gaf.c). Complex values are C99 double complex. */
#ifndef FV_DLM_INTERNAL_H
#define FV_DLM_INTERNAL_H

#include <complex.h>
#include "flexvlm/dlm.h"

/* Incremental kernel at one sending/receiving pair: with x0, r1 the
 * streamwise and cross-flow distances receiving - sending, kb = omega / U,
 * returns d1 = K1 e^{-i kb x0} - K10 and d2 = K2 e^{-i kb x0} - K20
 * (Rodden, Taylor & McIntosh 1998; I1 and I2 by Laschka's exponential
 * approximation of 1 - u / sqrt(1 + u^2)). */
void fv_dlm_kernel(double x0, double r1, double kb, double mach, double complex *d1,
                   double complex *d2);
/* The same with E = e^{-i kb x0} given (the line integral steps it along
 * the line instead of calling sin and cos at every point). */
void fv_dlm_kernel_e(double x0, double r1, double kb, double mach, double complex E,
                     double complex *d1, double complex *d2);

/* Exact integrals of 1 - u/sqrt(1+u^2) family used by the kernel, exposed
 * for the kernel test: I1(u1, k1) and 3 I2(u1, k1). */
void fv_dlm_i1_i2(double u1, double k1, double complex *i1, double complex *i2x3);

/* One doublet line: ends a (local eta = -e) and b (eta = +e), unit normal
 * of the line in the y-z plane (ny, nz), e = half its y-z length. */
typedef struct {
    double a[3], b[3];
    double ny, nz;
    double e;
} fv_dlm_line;

/* Variants of the line integral: 0 = the method (quartic fit of the
 * incremental kernel). For validation against older formulations: */
#define FV_DLM_PARABOLIC 1     /* three-point fit (Albano & Rodden 1969) */
#define FV_DLM_TOTAL_KERNEL 2  /* steady kernel included (no vortex-lattice D0) */

/* Incremental normalwash at point c (receiving y-z unit normal nry, nrz)
 * per unit dCp and unit chord of the line's box: (1/8 pi) times the
 * integral of the quartic fits of the planar and nonplanar incremental
 * kernels along the line. */
double complex fv_dlm_line_integral(const fv_dlm_line *L, const double c[3], double nry,
                                    double nrz, double kb, double mach, int variant);

/* The boxes of a lattice: every panel's doublet line, collocation point,
 * normals, chord and area (structure of arrays, n panels, mesh order). */
typedef struct {
    int n, nb, npc;
    double *cx, *cy, *cz;       /* collocation point (3/4 chord, centre strip) */
    double *nx, *ny, *nz;       /* unit normal (+z side) */
    double *nry, *nrz;          /* its direction in the y-z plane, unit */
    double *px, *py, *pz;       /* quarter-chord centre: where the box load acts */
    double *dx;                 /* box chord at the centre strip */
    double *area;
    fv_dlm_line *line;          /* n doublet lines */
    fv_dlm_line *image;         /* n mirror images, NULL without mirror */
} fv_dlm_boxes;

int fv_dlm_boxes_build(fv_dlm_boxes *bx, const fv_mesh *m, const double *xyz, int mirror,
                       double y_sym, fv_error *err);
void fv_dlm_boxes_free(fv_dlm_boxes *bx);
size_t fv_dlm_boxes_bytes(const fv_dlm_boxes *bx);

/* Steady part D0 (n x n real, column-major): normalwash per unit dCp of the
 * horseshoes of the lattice with x stretched by 1/beta, times dx/2. */
int fv_dlm_steady(const fv_mesh *m, const double *xyz, const fv_dlm_boxes *bx, double mach,
                  int mirror, double y_sym, double *d0, fv_error *err);

/* D(k) = D0 + D1(k) into d (n x n complex, column-major), rows computed in
 * parallel by target point (bitwise independent of threads). d0 NULL
 * counts as zero (with FV_DLM_TOTAL_KERNEL). */
void fv_dlm_assemble(const fv_dlm_boxes *bx, const double *d0, double kb, double mach,
                     int threads, int variant, double complex *d);

#endif
