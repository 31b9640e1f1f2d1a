/* The library's one set of 3-vector and row-major 3x3 helpers (internal
 * header). They were written out in about ten files; one copy keeps the
 * operation order in one place, and that order is part of every result's
 * bits: dot is a0 b0 + a1 b1 + a2 b2 summed left to right, the matrix
 * products the same per row. The products are formed in temporaries before
 * the output is written, so an output may alias an input. Inline: the beam
 * element calls them tens of times per force evaluation, and a call costs
 * about as much as the arithmetic. */
#ifndef FV_VEC3_H
#define FV_VEC3_H

#include <math.h>

static inline double fv_v3_dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static inline double fv_v3_norm(const double a[3]) { return sqrt(fv_v3_dot(a, a)); }

static inline void fv_v3_cross(const double a[3], const double b[3], double out[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* out = a - b */
static inline void fv_v3_sub(const double a[3], const double b[3], double out[3])
{
    for (int k = 0; k < 3; k++)
        out[k] = a[k] - b[k];
}

/* Scales v to unit length when its norm is positive (a zero vector stays
 * zero; the caller decides whether that is an error) and returns the norm. */
static inline double fv_v3_unit(double v[3])
{
    double n = fv_v3_norm(v);
    if (n > 0.0)
        for (int k = 0; k < 3; k++)
            v[k] /= n;
    return n;
}

/* out_i = A[si i] v0 + A[si i + sj] v1 + A[si i + 2 sj] v2: A v with
 * (si, sj) = (3, 1), A^T v with (1, 3). */
static inline void fv_m3_apply(const double A[9], int si, int sj, const double v[3], double out[3])
{
    double x = A[0] * v[0] + A[sj] * v[1] + A[2 * sj] * v[2];
    double y = A[si] * v[0] + A[si + sj] * v[1] + A[si + 2 * sj] * v[2];
    double z = A[2 * si] * v[0] + A[2 * si + sj] * v[1] + A[2 * si + 2 * sj] * v[2];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* A v */
static inline void fv_m3_vec(const double A[9], const double v[3], double out[3]) { fv_m3_apply(A, 3, 1, v, out); }

/* A^T v */
static inline void fv_m3_tvec(const double A[9], const double v[3], double out[3]) { fv_m3_apply(A, 1, 3, v, out); }

#endif
