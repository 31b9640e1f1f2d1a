/* Point sets and checks shared by the mapping tests (tests/mapping). */
#ifndef MAP_SETS_H
#define MAP_SETS_H

#include <flexvlm/mapping.h>

/* Deterministic uniform numbers in [0, 1). */
double ms_rand(unsigned *seed);
/* nx x ny grid over [0, a] x [0, b] in the plane z = 0, rotated by the
 * dihedral angle dih [rad] about x and lifted by z0; 3 nx ny values. */
void ms_plate(int nx, int ny, double a, double b, double dih, double z0, double *x);
/* A wing box: upper and lower skins (nx x ny each, z = +-t/2) over
 * [0, a] x [0, b] and a front and rear spar (nx x nz each between them,
 * their skin rows left out); returns the count, x holds 3 count values
 * (x NULL: count only). */
int ms_box(int nx, int ny, int nz, double a, double b, double t, double *x);
/* u = t + theta x (x - x0) at n points (stride 3 or 6: 6 adds theta). */
void ms_rigid(int n, const double *x, const double t[3], const double th[3], const double x0[3], int stride,
              double *u);
/* Largest |a - b| over n values. */
double ms_maxdiff(int n, const double *a, const double *b);
/* Total force and moment about P of the forces f (stride 3, or 6 with
 * moments) at the points x. */
void ms_resultant(int n, const double *x, const double *f, int stride, const double P[3], double F[3], double M[3]);

#endif
