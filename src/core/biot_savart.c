/* Evaluations of the one kernel (biot_savart.h): single filaments for tests
 * and odd uses, and the two sweeps that carry the O(N^2) work, influence
 * matrix columns and induced velocity fields. A sweep walks one chordwise
 * row of horseshoes along its quarter-chord points Q[0..nq-1]: the bound
 * segments Q[l] -> Q[l+1] and the legs from Q[l] share |P - Q[l]|, and
 * each leg is evaluated once for the two horseshoes that meet at it, so the
 * cost per (target, horseshoe) pair is one square root and one division
 * per side (right wing and image), see fv_bs_node. Loops run over target points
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
        double ax = p[0] - a[0], ay = py - a[1], az = p[2] - a[2];
        double vl[3], vs[3], ir;
        fv_bs_node(ax, ay, az, fv_bs_inv_norm(ax, ay, az), p[0] - b[0], py - b[1], p[2] - b[2],
                   t[0], t[1], t[2], rc2, vl, vs, &ir);
        v[0] += vs[0];
        v[1] += side ? -vs[1] : vs[1];
        v[2] += vs[2];
    }
}

void fv_bs_leg(const double p[3], const double a[3],
               int mirror, double ysym, double rc2, double v[3])
{
    for (int side = 0; side <= (mirror ? 1 : 0); side++) {
        double py = side ? 2.0 * ysym - p[1] : p[1];
        double vl[3], vs[3], ir;
        fv_bs_node(0.0, 0.0, 0.0, 0.0, p[0] - a[0], py - a[1], p[2] - a[2], 0.0, 0.0, 0.0, rc2,
                   vl, vs, &ir);
        v[0] += vl[0];
        v[1] += side ? -vl[1] : vl[1];
        v[2] += vl[2];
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

/* Start and unit direction of the segment that ends at node line l of a
 * row; the first line has none (direction zero, start at line 0). */
typedef struct {
    double px, py, pz, tx, ty, tz;
} seg_before;

static inline seg_before segment_before(const fv_bs_row *row, int l)
{
    double t[3] = {0.0, 0.0, 0.0};
    int lp = l > 0 ? l - 1 : 0;
    if (l > 0)
        seg_dir(row, l - 1, t);
    seg_before s = {row->qx[lp], row->qy[lp], row->qz[lp], t[0], t[1], t[2]};
    return s;
}

/* Both sweeps are written without branches in the target loop: the first
 * node line has no segment before it (its direction is zero, which the
 * kernel maps to zero) and the column after the last line goes to scratch,
 * so that GCC vectorises the loops. */
/* The column sweep, with or without the product y += A x of the columns
 * just made (the initial residual of a Krylov solve, for free while the
 * columns are in registers). Column l-1 is final at node line l, so the
 * product adds the columns of a row in increasing order, each once, to a
 * sum started at zero: exactly the order of fv_matvec, hence the same bits.
 * At l = 0 the finished "column" is scratch with weight 0, which leaves the
 * +0 sum at +0. */
static inline __attribute__((always_inline))
void row_columns(const fv_bs_row *row, const fv_bs_targets *tg, double *first_col, long ld,
                 double *work, const fv_bs_product *pr, const int prod)
{
    const int n = tg->n, nq = row->nq;
    const double *X = tg->x, *Y = tg->y, *Z = tg->z;
    const double *NX = tg->nx, *NY = tg->ny, *NZ = tg->nz;
    const double ys2 = 2.0 * row->ysym, rc2 = row->rc2;
    double *ip = work, *im = work + n, *scratch = work + 2 * (long)n;
    double *restrict y0 = prod ? pr->y0 : NULL, *restrict y1 = prod ? pr->y1 : NULL;

    for (int m = 0; m < n; m++)
        ip[m] = im[m] = 0.0;
    for (int l = 0; l < nq; l++) {
        const double qx = row->qx[l], qy = row->qy[l], qz = row->qz[l];
        const seg_before sg = segment_before(row, l);
        const double px0 = sg.px, py0 = sg.py, pz0 = sg.pz, tx = sg.tx, ty = sg.ty, tz = sg.tz;
        const double w0 = prod && l > 0 ? pr->x0[l - 1] : 0.0, w1 = prod && l > 0 ? pr->x1[l - 1] : 0.0;
        double *restrict cprev = l > 0 ? first_col + (long)(l - 1) * ld : scratch;
        double *restrict ccur = l < nq - 1 ? first_col + (long)l * ld : scratch;
        if (l == 0 || l == nq - 1) /* scratch is both: keep the writes apart */
            for (int m = 0; m < n; m++)
                scratch[m] = 0.0;
        FV_IVDEP
        for (int m = 0; m < n; m++) {
            double x = X[m], y = Y[m], z = Z[m], yi = ys2 - y;
            double vl[3], vs[3], wl[3], ws[3], inv, invm;
            /* direct, and image (its y components negated) */
            fv_bs_node(x - px0, y - py0, z - pz0, ip[m], x - qx, y - qy, z - qz, tx, ty, tz, rc2,
                       vl, vs, &inv);
            fv_bs_node(x - px0, yi - py0, z - pz0, im[m], x - qx, yi - qy, z - qz, tx, ty, tz, rc2,
                       wl, ws, &invm);
            double leg = (vl[0] + wl[0]) * NX[m] + (vl[1] - wl[1]) * NY[m] + (vl[2] + wl[2]) * NZ[m];
            double seg = (vs[0] + ws[0]) * NX[m] + (vs[1] - ws[1]) * NY[m] + (vs[2] + ws[2]) * NZ[m];
            double done = cprev[m] + (seg + leg);
            cprev[m] = done;
            ccur[m] = -leg;
            if (prod) {
                y0[m] += done * w0;
                y1[m] += done * w1;
            }
            ip[m] = inv;
            im[m] = invm;
        }
    }
}

FV_HOT
static void row_columns_plain(const fv_bs_row *row, const fv_bs_targets *tg, double *first_col, long ld,
                              double *work)
{
    row_columns(row, tg, first_col, ld, work, NULL, 0);
}

FV_HOT
static void row_columns_product(const fv_bs_row *row, const fv_bs_targets *tg, double *first_col, long ld,
                                double *work, const fv_bs_product *pr)
{
    row_columns(row, tg, first_col, ld, work, pr, 1);
}

void fv_bs_row_columns(const fv_bs_row *row, const fv_bs_targets *t, double *first_col, long ld,
                       double *work, const fv_bs_product *pr)
{
    if (pr)
        row_columns_product(row, t, first_col, ld, work, pr);
    else
        row_columns_plain(row, t, first_col, ld, work);
}

/* The field sweep, for the components a load method reads (the others are
 * left untouched): TN D-6142 reads u and v at the bound mid-points and v
 * alone at the edge points, Kutta-Joukowski all three. Inlined into one
 * function per component set so that the unused products vanish from the
 * vectorised loop; the components computed are bitwise those of the
 * three-component sweep (same operations, same order). */
static inline __attribute__((always_inline))
void row_field(const fv_bs_row *row, const fv_bs_targets *tg, const double *gam0, const double *gam1,
               double *u, long us, double *work, const int want_x, const int want_z)
{
    const int n = tg->n, nq = row->nq;
    const double *X = tg->x, *Y = tg->y, *Z = tg->z;
    const double ys2 = 2.0 * row->ysym, rc2 = row->rc2;
    /* A missing mask compares against NaN, which never matches. */
    const double *RM = tg->row ? tg->row : tg->x, *LM = tg->line ? tg->line : tg->x;
    const double rowd = tg->row ? (double)row->row : NAN;
    double *ip = work, *im = work + n;
    double *restrict u0x = u, *restrict u0y = u + us, *restrict u0z = u + 2 * us;
    double *restrict u1x = u + 3 * us, *restrict u1y = u + 4 * us, *restrict u1z = u + 5 * us;

    for (int m = 0; m < n; m++)
        ip[m] = im[m] = 0.0;
    for (int l = 0; l < nq; l++) {
        const double qx = row->qx[l], qy = row->qy[l], qz = row->qz[l];
        /* leg at line l: +gamma of panel l-1 (its B leg), -gamma of panel l */
        const double g0 = (l > 0 ? gam0[l - 1] : 0.0) - (l < nq - 1 ? gam0[l] : 0.0);
        const double g1 = (l > 0 ? gam1[l - 1] : 0.0) - (l < nq - 1 ? gam1[l] : 0.0);
        const double b0 = l > 0 ? gam0[l - 1] : 0.0, b1 = l > 0 ? gam1[l - 1] : 0.0;
        const double lined = tg->line ? (double)l : NAN;
        const seg_before sg = segment_before(row, l);
        const double px0 = sg.px, py0 = sg.py, pz0 = sg.pz, tx = sg.tx, ty = sg.ty, tz = sg.tz;
        FV_IVDEP
        for (int m = 0; m < n; m++) {
            double x = X[m], y = Y[m], z = Z[m], yi = ys2 - y;
            double legon = LM[m] != lined ? 1.0 : 0.0;
            double bon = RM[m] != rowd ? 1.0 : 0.0;
            double vl[3], vs[3], wl[3], ws[3], inv, invm;
            fv_bs_node(x - px0, y - py0, z - pz0, ip[m], x - qx, y - qy, z - qz, tx, ty, tz, rc2,
                       vl, vs, &inv);
            fv_bs_node(x - px0, yi - py0, z - pz0, im[m], x - qx, yi - qy, z - qz, tx, ty, tz, rc2,
                       wl, ws, &invm);
            double lgy = legon * (vl[1] - wl[1]), sgy = bon * (vs[1] - ws[1]);
            u0y[m] += g0 * lgy + b0 * sgy;
            u1y[m] += g1 * lgy + b1 * sgy;
            if (want_x) {
                double lgx = legon * (vl[0] + wl[0]), sgx = bon * (vs[0] + ws[0]);
                u0x[m] += g0 * lgx + b0 * sgx;
                u1x[m] += g1 * lgx + b1 * sgx;
            }
            if (want_z) {
                double lgz = legon * (vl[2] + wl[2]), sgz = bon * (vs[2] + ws[2]);
                u0z[m] += g0 * lgz + b0 * sgz;
                u1z[m] += g1 * lgz + b1 * sgz;
            }
            ip[m] = inv;
            im[m] = invm;
        }
    }
}

FV_HOT
static void row_field_xyz(const fv_bs_row *row, const fv_bs_targets *tg, const double *gam0,
                          const double *gam1, double *u, long us, double *work)
{
    row_field(row, tg, gam0, gam1, u, us, work, 1, 1);
}

FV_HOT
static void row_field_xy(const fv_bs_row *row, const fv_bs_targets *tg, const double *gam0,
                         const double *gam1, double *u, long us, double *work)
{
    row_field(row, tg, gam0, gam1, u, us, work, 1, 0);
}

FV_HOT
static void row_field_y(const fv_bs_row *row, const fv_bs_targets *tg, const double *gam0,
                        const double *gam1, double *u, long us, double *work)
{
    row_field(row, tg, gam0, gam1, u, us, work, 0, 0);
}

void fv_bs_row_field(const fv_bs_row *row, const fv_bs_targets *t, const double *gam0,
                     const double *gam1, double *u, long us, double *work, fv_bs_components comps)
{
    switch (comps) {
    case FV_BS_Y:
        row_field_y(row, t, gam0, gam1, u, us, work);
        break;
    case FV_BS_XY:
        row_field_xy(row, t, gam0, gam1, u, us, work);
        break;
    case FV_BS_XYZ:
        row_field_xyz(row, t, gam0, gam1, u, us, work);
        break;
    }
}
