/* Evaluations of the one kernel (biot_savart.h): single filaments for tests
 * and odd uses, and the two sweeps that carry the O(N^2) work, influence
 * matrix columns and induced velocity fields. A sweep walks one chordwise
 * row of horseshoes along its quarter-chord points Q[0..nq-1]: the bound
 * segments Q[l] -> Q[l+1] and the legs from Q[l] share |P - Q[l]|, and
 * each leg is evaluated once for the two horseshoes that meet at it, so the
 * cost per (target, horseshoe) pair is about one square root and three
 * divisions per side (right wing and image). Loops run over target points
 * in structure-of-arrays form so that GCC vectorises them; the hot functions
 * are cloned for AVX2/FMA with a portable default. */
/* src/CMakeLists.txt compiles this file with -O3 -fno-math-errno
 * -fno-trapping-math: without them GCC keeps a branch around sqrt and
 * around the guarded divisions and does not vectorise the sweeps. */
#include "biot_savart.h"

#include <stddef.h>

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define FV_HOT __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define FV_HOT
#endif

/* The target loops only read the target arrays and write arrays of their
 * own (columns, accumulators, the 1/|r| of the previous line), which GCC
 * cannot prove; without this it does not vectorise them. */
#if defined(__GNUC__) && !defined(__clang__)
#define FV_IVDEP _Pragma("GCC ivdep")
#else
#define FV_IVDEP
#endif

void fv_bs_segment(const double p[3], const double a[3], const double b[3],
                   int mirror, double ysym, double rc2, double v[3])
{
    double t[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double len = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    if (!(len > 0.0))
        return;
    t[0] /= len; t[1] /= len; t[2] /= len;
    for (int side = 0; side <= (mirror ? 1 : 0); side++) {
        double py = side ? 2.0 * ysym - p[1] : p[1];
        double r1[3] = {p[0] - a[0], py - a[1], p[2] - a[2]};
        double r2[3] = {p[0] - b[0], py - b[1], p[2] - b[2]};
        double i1 = fv_bs_inv_norm(r1[0], r1[1], r1[2]);
        double i2 = fv_bs_inv_norm(r2[0], r2[1], r2[2]);
        double c1 = (t[0] * r1[0] + t[1] * r1[1] + t[2] * r1[2]) * i1;
        double c2 = (t[0] * r2[0] + t[1] * r2[1] + t[2] * r2[2]) * i2;
        double w[3] = {0.0, 0.0, 0.0};
        fv_bs_core(r1[0], r1[1], r1[2], t[0], t[1], t[2], c1, c2, rc2, &w[0], &w[1], &w[2]);
        v[0] += w[0];
        v[1] += side ? -w[1] : w[1];
        v[2] += w[2];
    }
}

void fv_bs_leg(const double p[3], const double a[3],
               int mirror, double ysym, double rc2, double v[3])
{
    for (int side = 0; side <= (mirror ? 1 : 0); side++) {
        double py = side ? 2.0 * ysym - p[1] : p[1];
        double r[3] = {p[0] - a[0], py - a[1], p[2] - a[2]};
        double c1 = r[0] * fv_bs_inv_norm(r[0], r[1], r[2]);
        double w[3] = {0.0, 0.0, 0.0};
        fv_bs_core(r[0], r[1], r[2], 1.0, 0.0, 0.0, c1, -1.0, rc2, &w[0], &w[1], &w[2]);
        v[0] += w[0];
        v[1] += side ? -w[1] : w[1];
        v[2] += w[2];
    }
}

void fv_bs_horseshoe(const double p[3], const double a[3], const double b[3],
                     int mirror, double ysym, double rc2, double v[3])
{
    double la[3] = {0.0, 0.0, 0.0};
    fv_bs_segment(p, a, b, mirror, ysym, rc2, v);
    fv_bs_leg(p, b, mirror, ysym, rc2, v);
    fv_bs_leg(p, a, mirror, ysym, rc2, la);
    for (int k = 0; k < 3; k++)
        v[k] -= la[k];
}

/* Unit direction and validity of segment l of a row. */
static void seg_dir(const fv_bs_row *row, int l, double t[3])
{
    double dx = row->qx[l + 1] - row->qx[l];
    double dy = row->qy[l + 1] - row->qy[l];
    double dz = row->qz[l + 1] - row->qz[l];
    double len = sqrt(dx * dx + dy * dy + dz * dz);
    double s = len > 0.0 ? 1.0 / len : 0.0;
    t[0] = dx * s; t[1] = dy * s; t[2] = dz * s;
}

/* Both sweeps are written without branches in the target loop: the first
 * node line has no segment before it (its direction is zero, which the
 * kernel maps to zero) and the column after the last line goes to scratch,
 * so that GCC vectorises the loops. */
FV_HOT
void fv_bs_row_columns(const fv_bs_row *row, const fv_bs_targets *tg,
                       double *first_col, long ld, double *work)
{
    const int n = tg->n, nq = row->nq;
    const double *X = tg->x, *Y = tg->y, *Z = tg->z;
    const double *NX = tg->nx, *NY = tg->ny, *NZ = tg->nz;
    const double ys2 = 2.0 * row->ysym, rc2 = row->rc2;
    double *ip = work, *im = work + n, *scratch = work + 2 * (long)n;

    for (int m = 0; m < n; m++)
        ip[m] = im[m] = 0.0;
    for (int l = 0; l < nq; l++) {
        const double qx = row->qx[l], qy = row->qy[l], qz = row->qz[l];
        double t[3] = {0.0, 0.0, 0.0};
        int lp = l > 0 ? l - 1 : 0;
        if (l > 0)
            seg_dir(row, l - 1, t);
        const double px0 = row->qx[lp], py0 = row->qy[lp], pz0 = row->qz[lp];
        const double tx = t[0], ty = t[1], tz = t[2];
        double *restrict cprev = l > 0 ? first_col + (long)(l - 1) * ld : scratch;
        double *restrict ccur = l < nq - 1 ? first_col + (long)l * ld : scratch;
        if (l == 0 || l == nq - 1) /* scratch is both: keep the writes apart */
            for (int m = 0; m < n; m++)
                scratch[m] = 0.0;
        FV_IVDEP
        for (int m = 0; m < n; m++) {
            double x = X[m], y = Y[m], z = Z[m], yi = ys2 - y;
            /* legs from Q[l]: direct, and image (its y component negated) */
            double rx = x - qx, ry = y - qy, rz = z - qz;
            double inv = fv_bs_inv_norm(rx, ry, rz);
            double lx = 0.0, ly = 0.0, lz = 0.0;
            fv_bs_core(rx, ry, rz, 1.0, 0.0, 0.0, rx * inv, -1.0, rc2, &lx, &ly, &lz);
            double sy = yi - qy;
            double invm = fv_bs_inv_norm(rx, sy, rz);
            double mx = 0.0, my = 0.0, mz = 0.0;
            fv_bs_core(rx, sy, rz, 1.0, 0.0, 0.0, rx * invm, -1.0, rc2, &mx, &my, &mz);
            double leg = (lx + mx) * NX[m] + (ly - my) * NY[m] + (lz + mz) * NZ[m];
            /* bound segment Q[l-1] -> Q[l], direct and image */
            double ax = x - px0, ay = y - py0, az = z - pz0;
            double c1 = (tx * ax + ty * ay + tz * az) * ip[m];
            double c2 = (tx * rx + ty * ry + tz * rz) * inv;
            double bx = 0.0, by = 0.0, bz = 0.0;
            fv_bs_core(ax, ay, az, tx, ty, tz, c1, c2, rc2, &bx, &by, &bz);
            double ay2 = yi - py0;
            double d1 = (tx * ax + ty * ay2 + tz * az) * im[m];
            double d2 = (tx * rx + ty * sy + tz * rz) * invm;
            double ex = 0.0, ey = 0.0, ez = 0.0;
            fv_bs_core(ax, ay2, az, tx, ty, tz, d1, d2, rc2, &ex, &ey, &ez);
            double seg = (bx + ex) * NX[m] + (by - ey) * NY[m] + (bz + ez) * NZ[m];
            cprev[m] += seg + leg;
            ccur[m] = -leg;
            ip[m] = inv;
            im[m] = invm;
        }
    }
}

FV_HOT
void fv_bs_row_field(const fv_bs_row *row, const fv_bs_targets *tg,
                     const double *gam0, const double *gam1,
                     double *u, double *work)
{
    const int n = tg->n, nq = row->nq;
    const double *X = tg->x, *Y = tg->y, *Z = tg->z;
    const double ys2 = 2.0 * row->ysym, rc2 = row->rc2;
    /* A missing mask compares against NaN, which never matches. */
    const double *RM = tg->row ? tg->row : tg->x, *LM = tg->line ? tg->line : tg->x;
    const double rowd = tg->row ? (double)row->row : NAN;
    double *ip = work, *im = work + n;
    double *restrict u0x = u, *restrict u0y = u + n, *restrict u0z = u + 2 * (long)n;
    double *restrict u1x = u + 3 * (long)n, *restrict u1y = u + 4 * (long)n, *restrict u1z = u + 5 * (long)n;

    for (int m = 0; m < n; m++)
        ip[m] = im[m] = 0.0;
    for (int l = 0; l < nq; l++) {
        const double qx = row->qx[l], qy = row->qy[l], qz = row->qz[l];
        /* leg at line l: +gamma of panel l-1 (its B leg), -gamma of panel l */
        const double g0 = (l > 0 ? gam0[l - 1] : 0.0) - (l < nq - 1 ? gam0[l] : 0.0);
        const double g1 = (l > 0 ? gam1[l - 1] : 0.0) - (l < nq - 1 ? gam1[l] : 0.0);
        const double b0 = l > 0 ? gam0[l - 1] : 0.0, b1 = l > 0 ? gam1[l - 1] : 0.0;
        const double lined = tg->line ? (double)l : NAN;
        double t[3] = {0.0, 0.0, 0.0};
        int lp = l > 0 ? l - 1 : 0;
        if (l > 0)
            seg_dir(row, l - 1, t);
        const double px0 = row->qx[lp], py0 = row->qy[lp], pz0 = row->qz[lp];
        const double tx = t[0], ty = t[1], tz = t[2];
        FV_IVDEP
        for (int m = 0; m < n; m++) {
            double x = X[m], y = Y[m], z = Z[m], yi = ys2 - y;
            double legon = LM[m] != lined ? 1.0 : 0.0;
            double bon = RM[m] != rowd ? 1.0 : 0.0;
            double rx = x - qx, ry = y - qy, rz = z - qz;
            double inv = fv_bs_inv_norm(rx, ry, rz);
            double vx = 0.0, vy = 0.0, vz = 0.0;
            fv_bs_core(rx, ry, rz, 1.0, 0.0, 0.0, rx * inv, -1.0, rc2, &vx, &vy, &vz);
            double sy = yi - qy;
            double invm = fv_bs_inv_norm(rx, sy, rz);
            double wx = 0.0, wy = 0.0, wz = 0.0;
            fv_bs_core(rx, sy, rz, 1.0, 0.0, 0.0, rx * invm, -1.0, rc2, &wx, &wy, &wz);
            double lgx = legon * (vx + wx), lgy = legon * (vy - wy), lgz = legon * (vz + wz);
            double ax = x - px0, ay = y - py0, az = z - pz0;
            double c1 = (tx * ax + ty * ay + tz * az) * ip[m];
            double c2 = (tx * rx + ty * ry + tz * rz) * inv;
            double bx = 0.0, by = 0.0, bz = 0.0;
            fv_bs_core(ax, ay, az, tx, ty, tz, c1, c2, rc2, &bx, &by, &bz);
            double ay2 = yi - py0;
            double d1 = (tx * ax + ty * ay2 + tz * az) * im[m];
            double d2 = (tx * rx + ty * sy + tz * rz) * invm;
            double ex = 0.0, ey = 0.0, ez = 0.0;
            fv_bs_core(ax, ay2, az, tx, ty, tz, d1, d2, rc2, &ex, &ey, &ez);
            double sgx = bon * (bx + ex), sgy = bon * (by - ey), sgz = bon * (bz + ez);
            u0x[m] += g0 * lgx + b0 * sgx;
            u0y[m] += g0 * lgy + b0 * sgy;
            u0z[m] += g0 * lgz + b0 * sgz;
            u1x[m] += g1 * lgx + b1 * sgx;
            u1y[m] += g1 * lgy + b1 * sgy;
            u1z[m] += g1 * lgz + b1 * sgz;
            ip[m] = inv;
            im[m] = invm;
        }
    }
}
