/* The mapping's operator pair on structural sets that share no point with
 * the aero set: rigid translations and linearised rigid rotations
 * reproduced exactly, total force and moment about an arbitrary point
 * conserved by the transpose, and virtual work f_a . (H u) = (H^T f_a) . u,
 * for every method (rbf with the thin-plate and the Wendland kernel, ips,
 * beam; nearest for what it conserves: translations and total force). On a
 * flat structural set the linear fields are reproduced at the aero point's
 * foot on the plane (the field is extended constant along the normal), so
 * off-plane aero points move with their projection and their forces act
 * there: the test checks exactly that claim. The plate spline on a
 * cambered plate conserves the force and the moment about the plane's
 * normal only (checked; the rest printed). */
#include "fvtest.h"
#include "map_sets.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TOL 1e-12

typedef struct {
    const char *name;
    fv_mapping_options o;
    int ns, na;
    const double *xs, *xa;
    const double *xeff; /* where linear fields are reproduced: xa, or its foot on a flat structure */
    int rigid_rotation; /* 0 for nearest */
    int dense_np;       /* tps/ips: expected polynomial columns (0 = not checked) */
} map_case;

static void run(const map_case *c)
{
    fv_mapping *m = NULL;
    fv_error err;
    int rc = fv_mapping_create(&c->o, c->ns, c->xs, c->na, c->xa, &m, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc) {
        printf("%s: create: %s\n", c->name, err.msg);
        return;
    }
    const int dof = fv_mapping_struct_dof(m), ns = c->ns, na = c->na;
    FVT_CHECK(dof == (c->o.method == FV_MAP_BEAM ? 6 : 3));
    FVT_CHECK(fv_mapping_n_struct(m) == ns && fv_mapping_n_aero(m) == na);
    fv_mapping_info info;
    fv_mapping_get_info(m, &info);
    if (c->dense_np) /* the polynomial's rank: 4 on a 3-D set, 3 on a flat one */
        FVT_CHECK(info.nnz == (long)(ns + c->dense_np) * (ns + c->dense_np));
    double *us = malloc(sizeof(double) * (size_t)dof * ns), *fs = malloc(sizeof(double) * (size_t)dof * ns);
    double *ua = malloc(sizeof(double) * 3 * na), *fa = malloc(sizeof(double) * 3 * na);
    double *want = malloc(sizeof(double) * 3 * na);
    const double t[3] = {0.3, -0.7, 1.1}, th[3] = {0.02, -0.05, 0.03}, x0[3] = {1.3, 0.4, -0.6},
                 zero[3] = {0, 0, 0};
    /* translation */
    ms_rigid(ns, c->xs, t, zero, x0, dof, us);
    FVT_CHECK(fv_mapping_displace(m, us, ua, &err) == FV_OK);
    ms_rigid(na, c->xa, t, zero, x0, 3, want);
    double et = ms_maxdiff(3 * na, ua, want) / 1.1;
    FVT_CHECK(et <= TOL);
    /* rotation (plus translation) */
    double er = 0;
    if (c->rigid_rotation) {
        ms_rigid(ns, c->xs, t, th, x0, dof, us);
        FVT_CHECK(fv_mapping_displace(m, us, ua, &err) == FV_OK);
        ms_rigid(na, c->xeff, t, th, x0, 3, want);
        double scale = 0;
        for (int p = 0; p < 3 * na; p++)
            scale = fmax(scale, fabs(want[p]));
        er = ms_maxdiff(3 * na, ua, want) / scale;
        FVT_CHECK(er <= TOL);
    }
    /* force and moment about P of random aero forces */
    unsigned seed = 777;
    for (int p = 0; p < 3 * na; p++)
        fa[p] = (p % 3 == 2 ? 5.0 : 0.0) + 2.0 * ms_rand(&seed) - 1.0;
    FVT_CHECK(fv_mapping_forces(m, fa, fs, &err) == FV_OK);
    const double P[3] = {-2.1, 3.3, 0.9};
    double Fa[3], Ma[3], Fs[3], Ms[3], fscale = 0, mscale = 0;
    ms_resultant(na, c->xeff, fa, 3, P, Fa, Ma);
    ms_resultant(ns, c->xs, fs, dof, P, Fs, Ms);
    for (int j = 0; j < na; j++) {
        double r = sqrt(pow(c->xeff[3 * j] - P[0], 2) + pow(c->xeff[3 * j + 1] - P[1], 2) +
                        pow(c->xeff[3 * j + 2] - P[2], 2));
        double f = sqrt(fa[3 * j] * fa[3 * j] + fa[3 * j + 1] * fa[3 * j + 1] + fa[3 * j + 2] * fa[3 * j + 2]);
        fscale += f;
        mscale += r * f;
    }
    double ef = 0, em = 0;
    for (int k = 0; k < 3; k++) {
        ef = fmax(ef, fabs(Fs[k] - Fa[k]) / fscale);
        em = fmax(em, fabs(Ms[k] - Ma[k]) / mscale);
    }
    FVT_CHECK(ef <= TOL);
    if (c->rigid_rotation)
        FVT_CHECK(em <= TOL);
    /* virtual work for random u and f */
    for (int p = 0; p < dof * ns; p++)
        us[p] = 2.0 * ms_rand(&seed) - 1.0;
    FVT_CHECK(fv_mapping_displace(m, us, ua, &err) == FV_OK);
    double wa = 0, ws = 0, wscale = 0;
    for (int p = 0; p < 3 * na; p++) {
        wa += fa[p] * ua[p];
        wscale += fabs(fa[p] * ua[p]);
    }
    for (int p = 0; p < dof * ns; p++)
        ws += fs[p] * us[p];
    double ew = fabs(wa - ws) / wscale;
    FVT_CHECK(ew <= TOL);
    printf("%-34s ns %5d na %4d  kernel %-8s R %.4f cond %.2e nnz %9ld | translation %.1e rotation %.1e "
           "force %.1e moment %.1e work %.1e (relative)\n",
           c->name, ns, na, fv_rbf_kernel_name(info.kernel), info.support_radius, info.condition, info.nnz, et,
           er, ef, em, ew);
    free(us);
    free(fs);
    free(ua);
    free(fa);
    free(want);
    fv_mapping_destroy(m);
}

/* aero points: a chordwise x spanwise lattice of panel-centre-like points
 * over [0, a] x [0, b] (not on the structural grid), at z from zf, each
 * lifted by up to +-dz at random */
static void aero_lattice(int nc, int nsp, double a, double b, double dih, double dz, double *x)
{
    unsigned seed = 99;
    for (int j = 0; j < nsp; j++)
        for (int i = 0; i < nc; i++) {
            double *p = &x[3 * (i + nc * j)];
            double u = a * (i + 0.37) / nc, v = b * (j + 0.61) / nsp, h = dz * (2 * ms_rand(&seed) - 1);
            p[0] = u;
            p[1] = v * cos(dih) - h * sin(dih);
            p[2] = v * sin(dih) + h * cos(dih);
        }
}

/* foot of x on the plane through the origin with normal (0, -sin dih, cos dih) */
static void foot(int n, const double *x, double dih, double *out)
{
    double nv[3] = {0, -sin(dih), cos(dih)};
    for (int i = 0; i < n; i++) {
        double d = x[3 * i] * nv[0] + x[3 * i + 1] * nv[1] + x[3 * i + 2] * nv[2];
        for (int k = 0; k < 3; k++)
            out[3 * i + k] = x[3 * i + k] - d * nv[k];
    }
}

/* ips on a cambered plate (z = 0.04 sin(pi y): its best-fit plane is
 * z = const by symmetry): the spline sees the in-plane coordinates only, so
 * what it reproduces exactly is what does not depend on the height, the
 * translations and the rotation about the normal; the total force and the
 * moment about the normal are conserved, the in-plane moment components are
 * not (printed) */
static void ips_cambered(void)
{
    enum { CX = 21, CY = 8, NCS = CX * CY, NCA = 7 * 13 };
    double xs[3 * NCS], xa[3 * NCA], us[3 * NCS], ua[3 * NCA], want[3 * NCA], fa[3 * NCA], fs[3 * NCS];
    ms_plate(CX, CY, 4.0, 1.0, 0.0, 0.0, xs);
    for (int i = 0; i < NCS; i++)
        xs[3 * i + 2] = 0.04 * sin(3.14159265358979323846 * xs[3 * i + 1]);
    aero_lattice(7, 13, 4.0, 1.0, 0.0, 0.05, xa);
    fv_mapping_options o;
    fv_mapping_options_default(&o);
    o.method = FV_MAP_IPS;
    fv_mapping *m;
    fv_error err;
    int rc = fv_mapping_create(&o, NCS, xs, NCA, xa, &m, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc) {
        printf("ips cambered: %s\n", err.msg);
        return;
    }
    const double t[3] = {0.3, -0.7, 1.1}, th[3] = {0, 0, 0.04}, x0[3] = {1.3, 0.4, -0.6};
    ms_rigid(NCS, xs, t, th, x0, 3, us);
    FVT_CHECK(fv_mapping_displace(m, us, ua, &err) == FV_OK);
    ms_rigid(NCA, xa, t, th, x0, 3, want);
    double er = ms_maxdiff(3 * NCA, ua, want) / 1.3;
    FVT_CHECK(er <= TOL);
    unsigned seed = 4;
    for (int p = 0; p < 3 * NCA; p++)
        fa[p] = (p % 3 == 2 ? 5.0 : 0.0) + 2.0 * ms_rand(&seed) - 1.0;
    FVT_CHECK(fv_mapping_forces(m, fa, fs, &err) == FV_OK);
    const double P[3] = {-2.1, 3.3, 0.9};
    double Fa[3], Ma[3], Fs[3], Ms[3], sc = 0;
    ms_resultant(NCA, xa, fa, 3, P, Fa, Ma);
    ms_resultant(NCS, xs, fs, 3, P, Fs, Ms);
    for (int k = 0; k < 3; k++)
        sc = fmax(sc, fabs(Ma[k]));
    double ef = 0;
    for (int k = 0; k < 3; k++)
        ef = fmax(ef, fabs(Fs[k] - Fa[k]) / fabs(Fa[2]));
    double emz = fabs(Ms[2] - Ma[2]) / sc, emx = fabs(Ms[0] - Ma[0]) / sc, emy = fabs(Ms[1] - Ma[1]) / sc;
    printf("ips, cambered plate (0.04 m), aero +-0.05 m: rigid motion about the normal %.1e, force %.1e, moment "
           "about the normal %.1e; in-plane moment components off by %.1e, %.1e (not conserved)\n",
           er, ef, emz, emx, emy);
    FVT_CHECK(ef <= TOL);
    FVT_CHECK(emz <= TOL);
    fv_mapping_destroy(m);
}

int main(void)
{
    /* a wing box 4 m x 1 m x 0.12 m: skins and spars, full 3-D */
    int nbox = ms_box(17, 6, 4, 4.0, 1.0, 0.12, NULL);
    double *box = malloc(sizeof(double) * 3 * nbox);
    ms_box(17, 6, 4, 4.0, 1.0, 0.12, box);
    enum { NC = 7, NSP = 13, NA = NC * NSP };
    double xa_mid[3 * NA], xa_off[3 * NA], xa_in[3 * NA], feet[3 * NA];
    /* lattice along x = span here: swap roles, the box spans x */
    aero_lattice(NC, NSP, 4.0, 1.0, 0.0, 0.25, xa_mid);
    fv_mapping_options o;
    fv_mapping_options_default(&o);
    map_case c = {.name = "rbf tps, wing box", .o = o, .ns = nbox, .na = NA, .xs = box, .xa = xa_mid,
                  .xeff = xa_mid, .rigid_rotation = 1};
    c.o.kernel = FV_RBF_TPS;
    c.dense_np = 4;
    run(&c);
    c.dense_np = 0;
    c.name = "rbf wendland, wing box";
    c.o.kernel = FV_RBF_WENDLAND_C2;
    run(&c);
    c.name = "rbf wendland R 0.6 m, wing box";
    c.o.support_radius = 0.6;
    run(&c);

    /* a flat plate with 0.3 rad dihedral, 21 x 8 nodes */
    const double dih = 0.3;
    enum { PX = 21, PY = 8, NP = PX * PY };
    double plate[3 * NP];
    ms_plate(PX, PY, 4.0, 1.0, dih, 0.0, plate);
    aero_lattice(NC, NSP, 4.0, 1.0, dih, 0.0, xa_in);
    aero_lattice(NC, NSP, 4.0, 1.0, dih, 0.2, xa_off);
    foot(NA, xa_off, dih, feet);
    c = (map_case){.name = "rbf tps, plate, aero in plane", .o = o, .ns = NP, .na = NA, .xs = plate, .xa = xa_in,
                   .xeff = xa_in, .rigid_rotation = 1};
    c.o.kernel = FV_RBF_AUTO; /* 168 points: tps */
    c.dense_np = 3;
    run(&c);
    c.name = "rbf tps, plate, aero off plane";
    c.xa = xa_off;
    c.xeff = feet;
    run(&c);
    c.name = "rbf wendland, plate, aero off plane";
    c.o.kernel = FV_RBF_WENDLAND_C2;
    c.dense_np = 0;
    run(&c);
    c.name = "ips, plate, aero in plane";
    c.o = o;
    c.o.method = FV_MAP_IPS;
    c.xa = xa_in;
    c.xeff = xa_in;
    c.dense_np = 3;
    run(&c);
    c.name = "ips, plate, aero off plane";
    c.xa = xa_off;
    c.xeff = feet;
    run(&c);

    /* a beam: 11 nodes along an elastic axis at 35 % chord, the aero points
     * around it carry 6-dof links */
    enum { NBN = 11 };
    double beam[3 * NBN];
    for (int k = 0; k < NBN; k++) {
        beam[3 * k] = 4.0 * k / (NBN - 1);
        beam[3 * k + 1] = 0.35;
        beam[3 * k + 2] = 0.01 * k;
    }
    c = (map_case){.name = "beam", .o = o, .ns = NBN, .na = NA, .xs = beam, .xa = xa_mid, .xeff = xa_mid,
                   .rigid_rotation = 1};
    c.o.method = FV_MAP_BEAM;
    c.o.max_distance = 1.0; /* the trailing edge is 0.65 m from the axis: above the auto 0.4 m */
    run(&c);
    c.name = "nearest (translation, force)";
    c.o.method = FV_MAP_NEAREST;
    c.xs = plate;
    c.ns = NP;
    c.xa = xa_in;
    c.xeff = xa_in;
    c.rigid_rotation = 0;
    run(&c);
    ips_cambered();
    free(box);
    return fvt_finish("mapping conservation");
}
