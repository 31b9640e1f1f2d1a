/* Normal modes of the built-in beam against closed forms:
 * - cantilever flap bending, beta_n L = 1.875104, 4.694091, 7.854757
 *   (omega = (beta L)^2 sqrt(EI/m) / L^2), at 10, 20 and 40 elements;
 * - cantilever torsion omega = (2n - 1) pi/2 sqrt(GJ/I) / L;
 * - an offset tip mass coupling plunge and twist (a two-dof problem derived
 *   below);
 * - lateral-torsional buckling of a narrow cantilever (the load at which the
 *   prestressed tangent turns indefinite) against 4.0126 sqrt(EI GJ) / L^2;
 * - an axially tensioned and compressed cantilever (geometric stiffness)
 *   against the roots of its frequency equation (derived below);
 * - a tip-loaded cantilever (large deflection) whose modes shift the way
 *   CalculiX NLGEOM + PERTURBATION shifts those of the same plate;
 * - mass and stiffness orthogonality, and the input errors. */
#include "fvtest.h"

#include <flexvlm/beam.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXN 81
#define PI 3.14159265358979323846

typedef struct {
    int ne;
    double L;
    fv_section sec;
    int n_pm;
    fv_beam_point_mass pm[2];
} setup;

/* rotation of the whole problem (frame invariance), row-major; NULL = none */
static const double *g_rot = NULL;

static void rot(const double v[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = g_rot ? g_rot[3 * i] * v[0] + g_rot[3 * i + 1] * v[1] + g_rot[3 * i + 2] * v[2] : v[i];
}

/* beam along x, chord along y (flap deflection along z), turned by g_rot */
static fv_beam *make(const setup *s)
{
    double xyz[3 * MAXN] = {0}, ref[3 * MAXN] = {0};
    for (int k = 0; k <= s->ne; k++) {
        double p[3] = {s->L * k / s->ne, 0, 0};
        rot(p, &xyz[3 * k]);
    }
    for (int e = 0; e < s->ne; e++) {
        double c[3] = {0, 1, 0};
        rot(c, &ref[3 * e]);
    }
    fv_beam_def d = {.n_nodes = s->ne + 1, .xyz = xyz, .chord_ref = ref, .sections = &s->sec, .n_sections = 1,
                     .n_point_masses = s->n_pm, .point_masses = s->pm};
    fv_beam *b = NULL;
    fv_error err;
    if (fv_beam_create(&d, NULL, &b, &err)) {
        printf("create: %s\n", err.msg);
        FVT_CHECK(0);
    }
    return b;
}

/* Share of mode md's kinetic energy in each dof family (phi^T M_f phi, M_f
 * = M restricted to the dofs i % 6 in the family): 0 axial ux, 1 chord
 * (uy, rz), 2 flap (uz, ry), 3 torsion rx. */
static int family(int i) { static const int f[6] = {0, 1, 2, 3, 2, 1}; return f[i % 6]; }

static void shares(const double *M, int nd, const double *phi, int n, double out[4])
{
    const double *p = phi + 6; /* skip the root */
    (void)n;
    for (int f = 0; f < 4; f++)
        out[f] = 0;
    for (int i = 0; i < nd; i++)
        for (int j = 0; j < nd; j++)
            if (family(i) == family(j))
                out[family(i)] += p[i] * M[(size_t)j * nd + i] * p[j];
}

/* The first nwant modes of family f (omega, in order); returns the count. */
static int modes_of(fv_beam *b, int f, int nwant, double *out, int nmodes)
{
    int n = fv_beam_n_nodes(b), nd = fv_beam_n_dof(b);
    double *omega = malloc(sizeof(double) * nmodes), *phi = malloc(sizeof(double) * 6 * n * nmodes);
    double *M = malloc(sizeof(double) * nd * nd);
    fv_error err;
    int rc = fv_beam_modes(b, nmodes, omega, phi, &err);
    if (rc)
        printf("modes: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    fv_beam_modal_matrices(b, NULL, M, &err);
    int got = 0;
    for (int m = 0; !rc && m < nmodes && got < nwant; m++) {
        double s[4];
        shares(M, nd, phi + (size_t)m * 6 * n, n, s);
        if (s[f] > 0.999)
            out[got++] = omega[m];
    }
    free(omega);
    free(phi);
    free(M);
    return got;
}

static setup plain(int ne)
{
    setup s = {.ne = ne, .L = 2.0};
    s.sec = (fv_section){.EA = 1e9, .GJ = 300.0, .EI_flap = 800.0, .EI_chord = 4e5, .mass_per_length = 1.5,
                         .torsional_inertia = 0.002};
    return s;
}

static void bending(void)
{
    static const double bl[3] = {1.8751040687, 4.6940911330, 7.8547574382};
    int nes[3] = {10, 20, 40};
    for (int t = 0; t < 3; t++) {
        setup s = plain(nes[t]);
        fv_beam *b = make(&s);
        double w[3], c = sqrt(s.sec.EI_flap / s.sec.mass_per_length) / (s.L * s.L);
        int got = modes_of(b, 2, 3, w, 24);
        FVT_CHECK(got == 3);
        for (int i = 0; i < got; i++) {
            double ref = bl[i] * bl[i] * c, e = w[i] / ref - 1;
            printf("bending %2d el: mode %d omega %.6f  closed form %.6f  error %+.2e\n", nes[t], i + 1, w[i], ref, e);
            if (nes[t] >= 20)
                FVT_REL(w[i], ref, 1e-3);
            if (nes[t] == 40)
                FVT_REL(w[i], ref, 1e-5);
        }
        fv_beam_destroy(b);
    }
}

static void torsion(void)
{
    int nes[3] = {10, 20, 40};
    for (int t = 0; t < 3; t++) {
        setup s = plain(nes[t]);
        fv_beam *b = make(&s);
        double w[3], c = PI / 2 * sqrt(s.sec.GJ / s.sec.torsional_inertia) / s.L;
        int got = modes_of(b, 3, 3, w, 60);
        FVT_CHECK(got == 3);
        for (int i = 0; i < got; i++) {
            double ref = (2 * i + 1) * c, e = w[i] / ref - 1;
            printf("torsion %2d el: mode %d omega %.4f  closed form %.4f  error %+.2e\n", nes[t], i + 1, w[i], ref, e);
            /* linear twist, consistent mass: error (2n-1)^2 (pi/2 h/L)^2 / 12 */
            double h = s.L / nes[t], k = (2 * i + 1) * PI / (2 * s.L);
            FVT_REL(w[i], ref, 1.2 * (k * h) * (k * h) / 12 + 1e-9);
            if (nes[t] == 40 && i < 2)
                FVT_REL(w[i], ref, 1e-3);
        }
        fv_beam_destroy(b);
    }
}

/* A massless one-element cantilever (along x, chord y) carrying a tip mass m
 * at arm d along the chord, with inertia Ixx about its own c.g. and a
 * vanishing Iyy. Plunge w (along z) and twist theta (about x) of the tip:
 * the c.g. moves by w + d theta, so
 *   T = 1/2 m (w' + d theta')^2 + 1/2 Ixx theta'^2,
 *   M = [[m, m d], [m d, Ixx + m d^2]].
 * The tip slope has no inertia (Iyy -> 0), so it is condensed out: the
 * plunge stiffness of a cantilever with a free tip slope is kw = 3 EI / L^3,
 * the twist stiffness kt = GJ / L, K = diag(kw, kt). det(K - lam M) = 0:
 *   m Ixx lam^2 - (kw (Ixx + m d^2) + kt m) lam + kw kt = 0,
 * lam = omega^2 (the chord/axial family decouples: its stiffness is far
 * higher, and the offset along y couples it only to itself). */
static void offset_mass(void)
{
    setup s = {.ne = 1, .L = 1.0};
    s.sec = (fv_section){.EA = 1e9, .GJ = 200.0, .EI_flap = 1000.0, .EI_chord = 1e7};
    double m = 2.0, d = 0.05, Ixx = 0.002;
    s.n_pm = 1;
    s.pm[0] = (fv_beam_point_mass){.node = 1, .arm = {0, d, 0}, .mass = m, .inertia = {Ixx, 1e-8, 1e-3}};
    fv_beam *b = make(&s);
    double kw = 3 * s.sec.EI_flap / (s.L * s.L * s.L), kt = s.sec.GJ / s.L;
    double A = m * Ixx, B = kw * (Ixx + m * d * d) + kt * m, C = kw * kt;
    double l1 = (B - sqrt(B * B - 4 * A * C)) / (2 * A), l2 = (B + sqrt(B * B - 4 * A * C)) / (2 * A);
    double omega[6], phi[6 * 2 * 6];
    fv_error err;
    FVT_CHECK(fv_beam_modes(b, 2, omega, phi, &err) == FV_OK);
    printf("offset mass: omega %.8f %.8f  two-dof %.8f %.8f  (uncoupled %.4f %.4f)\n", omega[0], omega[1], sqrt(l1),
           sqrt(l2), sqrt(kw / m), sqrt(kt / (Ixx + m * d * d)));
    FVT_REL(omega[0], sqrt(l1), 1e-7);
    FVT_REL(omega[1], sqrt(l2), 1e-7);
    /* mode 1: plunge and twist in phase ratio theta/w = (kw - l1 m) / (l1 m d) */
    double ratio = phi[6 + 3] / phi[6 + 2], want = (kw - l1 * m) / (l1 * m * d);
    printf("offset mass: mode 1 theta/w %.8f  two-dof %.8f\n", ratio, want);
    FVT_REL(ratio, want, 1e-6);
    fv_beam_destroy(b);
    /* zero mass anywhere the mass matrix needs it: named */
    s.n_pm = 0;
    b = make(&s);
    int rc = fv_beam_modes(b, 2, omega, phi, &err);
    printf("massless: %s\n", err.msg);
    FVT_CHECK(rc == FV_ERR_SINGULAR && strstr(err.msg, "mass matrix is singular") && strstr(err.msg, "node 1"));
    rc = fv_beam_modes(b, 7, omega, phi, &err);
    printf("too many: %s\n", err.msg);
    FVT_CHECK(rc == FV_ERR_INVALID && strstr(err.msg, "n_modes 7") && strstr(err.msg, "1..6"));
    FVT_CHECK(fv_beam_modes(b, 0, omega, phi, &err) == FV_ERR_INVALID);
    fv_beam_destroy(b);
}

/* Cantilever under a constant axial force T (tension > 0; a dead tip load
 * along the axis): EI w'''' - T w'' + m w.. = 0, w = A ch(s1 x) + B sh(s1 x)
 * + C cos(s2 x) + D sin(s2 x) with s1^2 = (r + T)/(2 EI), s2^2 = (r - T)/(2 EI),
 * r = sqrt(T^2 + 4 EI m omega^2), so s1^2 - s2^2 = T/EI. Clamped root:
 * C = -A, D = -(s1/s2) B. Free tip: w'' = 0 and no transverse force,
 * EI w''' - T w' = 0, which with s1^2 - T/EI = s2^2 becomes
 * s1 s2^2 (A sh + B ch) + s2 s1^2 (C sin - D cos) = 0. The determinant (over s1):
 *   f = (s1^2 ch + s2^2 c)(s2^2 ch + s1^2 c) - (s1^2 sh + s1 s2 s)(s2^2 sh - s1 s2 s),
 * ch = cosh s1 L, sh = sinh s1 L, c = cos s2 L, s = sin s2 L; T = 0 gives
 * 1 + cosh cos = 0. The first root is found by scan and bisection. */
static double axial_det(double w, double T, double EI, double m, double L)
{
    double r = sqrt(T * T + 4 * EI * m * w * w), s1 = sqrt((r + T) / (2 * EI)), s2 = sqrt((r - T) / (2 * EI));
    double ch = cosh(s1 * L), sh = sinh(s1 * L), c = cos(s2 * L), s = sin(s2 * L);
    return (s1 * s1 * ch + s2 * s2 * c) * (s2 * s2 * ch + s1 * s1 * c) -
           (s1 * s1 * sh + s1 * s2 * s) * (s2 * s2 * sh - s1 * s2 * s);
}

static double axial_first(double T, double EI, double m, double L)
{
    double lo = 1e-3, flo = axial_det(lo, T, EI, m, L), hi = lo;
    for (hi = lo * 1.01;; hi *= 1.01) {
        if ((axial_det(hi, T, EI, m, L) > 0) != (flo > 0))
            break;
        lo = hi;
    }
    for (int it = 0; it < 200; it++) {
        double mid = 0.5 * (lo + hi);
        if ((axial_det(mid, T, EI, m, L) > 0) == (flo > 0))
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

static void axial_prestress(void)
{
    double EI = 800.0, m = 1.5, L = 2.0, Pcr = PI * PI * EI / (4 * L * L);
    double Ts[3] = {0.0, 0.5 * Pcr, -0.5 * Pcr};
    int nes[2] = {20, 40};
    for (int t = 0; t < 3; t++)
        for (int k = 0; k < 2; k++) {
            setup s = plain(nes[k]);
            fv_beam *b = make(&s);
            double F[3 * MAXN] = {0};
            F[3 * s.ne] = Ts[t];
            fv_beam_loads l = {.node_force = F};
            fv_error err;
            FVT_CHECK(fv_beam_solve(b, &l, &err) == FV_OK);
            double w[1], ref = axial_first(Ts[t], EI, m, L);
            FVT_CHECK(modes_of(b, 2, 1, w, 12) == 1);
            printf("axial T = %+8.3f N (%+.2f Pcr) %2d el: omega1 %.6f  closed form %.6f  error %+.2e\n", Ts[t],
                   Ts[t] / Pcr, nes[k], w[0], ref, w[0] / ref - 1);
            FVT_REL(w[0], ref, nes[k] == 40 ? 1e-4 : 5e-4);
            fv_beam_destroy(b);
        }
}

/* The 0.35 x 0.04 m plate of the AE-249/B (t 8.124e-4 m, E 69 GPa, rho
 * 2800) as a beam, clamped, under a dead tip force of 1 N along z (tip w/L
 * ~ 0.27). CalculiX (S4 10 x 2, NLGEOM + PERTURBATION, measured for this
 * project) moves its first flap mode 5.5756 -> 6.0179 Hz (+7.93 %) and its
 * first torsion mode 132.83 -> 105.755 Hz (-20.4 %). The beam has no plate
 * effects (Poisson, warping restraint at the clamp: its torsion is 88 Hz, not
 * 133), so only the first flap mode's rise is compared (to 1 %). The other
 * modes are printed: on the curved (deflected) beam lateral bending and
 * twist couple, and a "swing" mode (the arc rotating about the root axis,
 * held by the torsional stiffness) appears low in the spectrum. */
static void tip_loaded(void)
{
    double E = 69e9, G = 25.94e9, t = 8.124e-4, c = 0.04, rho = 2800;
    setup s = {.ne = 20, .L = 0.35};
    s.sec = (fv_section){.EA = E * c * t, .GJ = G * c * t * t * t / 3, .EI_flap = E * c * t * t * t / 12,
                         .EI_chord = E * t * c * c * c / 12, .mass_per_length = rho * c * t,
                         .torsional_inertia = rho * t * c * c * c / 12};
    fv_beam *b = make(&s);
    double w0[2], w1[2], t0[1], t1[1];
    FVT_CHECK(modes_of(b, 2, 2, w0, 12) == 2);
    FVT_CHECK(modes_of(b, 3, 1, t0, 30) == 1);
    double F[3 * MAXN] = {0};
    F[3 * s.ne + 2] = 1.0;
    fv_beam_loads l = {.node_force = F};
    fv_error err;
    FVT_CHECK(fv_beam_solve(b, &l, &err) == FV_OK);
    double u[3];
    fv_beam_node_displacement(b, s.ne, u);
    /* under load the families couple: take the modes by order */
    int n = fv_beam_n_nodes(b);
    double om[8], *phi = malloc(sizeof(double) * 6 * n * 8);
    FVT_CHECK(fv_beam_modes(b, 8, om, phi, &err) == FV_OK);
    w1[0] = om[0];
    w1[1] = om[1];
    /* the torsion-dominated mode: the largest twist share */
    int nd = fv_beam_n_dof(b), best = 0;
    double *M = malloc(sizeof(double) * nd * nd), bs = 0;
    fv_beam_modal_matrices(b, NULL, M, &err);
    for (int m = 0; m < 8; m++) {
        double sh[4];
        shares(M, nd, phi + (size_t)m * 6 * n, n, sh);
        printf("  loaded mode %d: %8.3f Hz, energy shares axial %.3f chord %.3f flap %.3f twist %.3f\n", m + 1,
               om[m] / (2 * PI), sh[0], sh[1], sh[2], sh[3]);
        if (sh[3] > bs) {
            bs = sh[3];
            best = m;
        }
    }
    t1[0] = om[best];
    printf("tip 1 N: w %.4f m; flap1 %.4f -> %.4f Hz (%+.2f %%, ccx +7.93 %%), flap2 %.3f -> %.3f Hz, "
           "torsion %.3f -> %.3f Hz (%+.1f %%, ccx -20.4 %%, twist share %.2f)\n",
           u[2], w0[0] / (2 * PI), w1[0] / (2 * PI), 100 * (w1[0] / w0[0] - 1), w0[1] / (2 * PI),
           w1[1] / (2 * PI), t0[0] / (2 * PI), t1[0] / (2 * PI), 100 * (t1[0] / t0[0] - 1), bs);
    FVT_CHECK(w1[0] > w0[0]);
    FVT_NEAR(w1[0] / w0[0], 6.0179 / 5.5756, 0.01);
    free(phi);
    free(M);
    fv_beam_destroy(b);
}

/* phi^T M phi = I and phi^T K phi = diag(omega^2), at the undeformed state
 * and deformed by a tip load, with an offset section mass and a point mass. */
static void orthogonality(void)
{
    setup s = plain(12);
    s.sec.mass_offset = 0.03;
    s.sec.torsional_inertia = 0.002 + s.sec.mass_per_length * 0.03 * 0.03;
    s.sec.flap_rotary_inertia = 1e-3;
    s.n_pm = 1;
    s.pm[0] = (fv_beam_point_mass){.node = 7, .arm = {0.01, -0.04, 0.02}, .mass = 0.4, .inertia = {1e-4, 2e-4, 3e-4}};
    for (int pass = 0; pass < 2; pass++) {
        fv_beam *b = make(&s);
        fv_error err;
        if (pass) {
            double F[3 * MAXN] = {0};
            F[3 * s.ne + 2] = 300.0;
            F[3 * s.ne + 1] = 500.0;
            fv_beam_loads l = {.node_force = F, .gravity_scale = 0};
            FVT_CHECK(fv_beam_solve(b, &l, &err) == FV_OK);
        }
        int n = fv_beam_n_nodes(b), nd = fv_beam_n_dof(b), nm = 10;
        double *K = malloc(sizeof(double) * nd * nd), *M = malloc(sizeof(double) * nd * nd);
        double *phi = malloc(sizeof(double) * 6 * n * nm), om[10];
        FVT_CHECK(fv_beam_modal_matrices(b, K, M, &err) == FV_OK);
        FVT_CHECK(fv_beam_modes(b, nm, om, phi, &err) == FV_OK);
        double em = 0, ek = 0, kmax = om[nm - 1] * om[nm - 1];
        for (int i = 0; i < nm; i++) {
            if (i)
                FVT_CHECK(om[i] >= om[i - 1]);
            for (int j = 0; j < nm; j++) {
                const double *a = phi + (size_t)i * 6 * n + 6, *c = phi + (size_t)j * 6 * n + 6;
                double mij = 0, kij = 0;
                for (int p = 0; p < nd; p++)
                    for (int q = 0; q < nd; q++) {
                        mij += a[p] * M[(size_t)q * nd + p] * c[q];
                        kij += a[p] * K[(size_t)q * nd + p] * c[q];
                    }
                em = fmax(em, fabs(mij - (i == j)));
                ek = fmax(ek, fabs(kij - (i == j ? om[i] * om[i] : 0)) / kmax);
            }
        }
        /* symmetric M */
        double asym = 0;
        for (int i = 0; i < nd; i++)
            for (int j = 0; j < nd; j++)
                asym = fmax(asym, fabs(M[(size_t)j * nd + i] - M[(size_t)i * nd + j]));
        printf("orthogonality (%s): |phi^T M phi - I| %.2e, |phi^T K phi - W| / w_max^2 %.2e, M asym %.1e, "
               "omega1 %.4f omega10 %.4f\n", pass ? "loaded" : "unloaded", em, ek, asym, om[0], om[nm - 1]);
        FVT_CHECK(em < 1e-10);
        FVT_CHECK(ek < 1e-10);
        FVT_CHECK(asym < 1e-14);
        free(K);
        free(M);
        free(phi);
        fv_beam_destroy(b);
    }
}

/* The total mass seen by a rigid translation: 1^T M 1 = m L + point masses. */
static void rigid_mass(void)
{
    setup s = plain(8);
    s.sec.mass_offset = 0.03;
    s.sec.torsional_inertia = 0.01;
    s.n_pm = 1;
    s.pm[0] = (fv_beam_point_mass){.node = 8, .arm = {0.0, 0.05, 0.0}, .mass = 0.7, .inertia = {1e-3, 1e-3, 1e-3}};
    fv_beam *b = make(&s);
    int nd = fv_beam_n_dof(b);
    double *M = malloc(sizeof(double) * nd * nd);
    fv_error err;
    FVT_CHECK(fv_beam_modal_matrices(b, NULL, M, &err) == FV_OK);
    /* a rigid z translation of all free nodes; the root holds half an element */
    double tz = 0, rx = 0;
    for (int i = 0; i < nd; i++)
        for (int j = 0; j < nd; j++) {
            if (i % 6 == 2 && j % 6 == 2)
                tz += M[(size_t)j * nd + i];
            if (i % 6 == 2 && j % 6 == 3)
                rx += M[(size_t)j * nd + i];
        }
    /* a rigid translation has no rotation, so it sees the uz-uz block only,
     * which sums to m L over all nodes; the clamped root removes its
     * diagonal 156/420 m l and twice its coupling 54/420 m l */
    double me = s.sec.mass_per_length * s.L / s.ne;
    double want = s.sec.mass_per_length * s.L - (156.0 + 2 * 54.0) / 420.0 * me + 0.7;
    printf("translation mass %.12f want %.12f; z-twist coupling %.12f\n", tz, want, rx);
    FVT_REL(tz, want, 1e-12);
    fv_beam_destroy(b);
    free(M);
}

/* The same beam (offset section mass) along x and turned into a skewed
 * direction, unloaded and under a large rotated tip load: the same
 * frequencies (the spectrum does not depend on the axes). */
static void frame_invariance(void)
{
    static const double Q[9] = {0.36, 0.48, -0.80, -0.80, 0.60, 0.00, 0.48, 0.64, 0.60}; /* orthonormal */
    double om[2][2][8];
    for (int t = 0; t < 2; t++) {
        g_rot = t ? Q : NULL;
        setup s = plain(12);
        s.sec.mass_offset = 0.03;
        s.sec.torsional_inertia = 0.004;
        for (int pass = 0; pass < 2; pass++) {
            fv_beam *b = make(&s);
            fv_error err;
            if (pass) {
                double F[3 * MAXN] = {0}, f[3] = {0, 150.0, 400.0};
                rot(f, &F[3 * s.ne]);
                fv_beam_loads l = {.node_force = F};
                FVT_CHECK(fv_beam_solve(b, &l, &err) == FV_OK);
            }
            int n = fv_beam_n_nodes(b);
            double *phi = malloc(sizeof(double) * 6 * n * 8);
            FVT_CHECK(fv_beam_modes(b, 8, om[t][pass], phi, &err) == FV_OK);
            free(phi);
            fv_beam_destroy(b);
        }
    }
    g_rot = NULL;
    double worst = 0;
    for (int pass = 0; pass < 2; pass++)
        for (int i = 0; i < 8; i++)
            worst = fmax(worst, fabs(om[1][pass][i] / om[0][pass][i] - 1));
    printf("frame invariance: omega1 %.6f / %.6f unloaded, %.6f / %.6f loaded; largest relative difference %.1e\n",
           om[0][0][0], om[1][0][0], om[0][1][0], om[1][1][0], worst);
    FVT_CHECK(worst < 1e-6);
}

/* Lateral-torsional buckling: a narrow cantilever loaded at the tip in its
 * stiff (chord) plane buckles out of that plane with twist at
 * P_cr = 4.0126 sqrt(EI_flap GJ) / L^2 (Prandtl 1899; Timoshenko & Gere,
 * load at the centroid, no warping stiffness; the in-plane pre-buckling
 * deflection raises it by ~1/sqrt(1 - EI_flap/EI_chord), 5e-5 here). The
 * prestressed tangent must turn indefinite there: the lowest omega^2 changes
 * sign. Found by bisection on the load; this checks the geometric stiffness
 * of the bending moments (the coupling of flap and twist under load), where
 * the axial case checks that of the axial force. */
static int lowest_negative(int ne, double P)
{
    setup s = {.ne = ne, .L = 1.0};
    s.sec = (fv_section){.EA = 1e8, .GJ = 1.0, .EI_flap = 1.0, .EI_chord = 1e4, .mass_per_length = 1.0,
                         .torsional_inertia = 0.01};
    fv_beam *b = make(&s);
    double F[3 * MAXN] = {0}, om[1], phi[6 * MAXN];
    F[3 * ne + 1] = P;
    fv_beam_loads l = {.node_force = F};
    fv_error err;
    int rc = fv_beam_solve(b, &l, &err);
    FVT_CHECK(rc == FV_OK);
    FVT_CHECK(fv_beam_modes(b, 1, om, phi, &err) == FV_OK);
    fv_beam_destroy(b);
    return om[0] < 0;
}

static void lateral_torsional(void)
{
    double ref = 4.0126 / sqrt(1 - 1e-4);
    int nes[2] = {10, 20};
    double pcs[2];
    for (int k = 0; k < 2; k++) {
        double lo = 3.5, hi = 4.5;
        FVT_CHECK(!lowest_negative(nes[k], lo) && lowest_negative(nes[k], hi));
        for (int it = 0; it < 30; it++) {
            double mid = 0.5 * (lo + hi);
            if (lowest_negative(nes[k], mid))
                hi = mid;
            else
                lo = mid;
        }
        double pc = 0.5 * (lo + hi);
        printf("lateral-torsional buckling, %d el: P_cr L^2 / sqrt(EI GJ) = %.5f (closed form %.5f, %+.2e)\n", nes[k],
               pc, ref, pc / ref - 1);
        FVT_REL(pc, ref, nes[k] == 20 ? 2.5e-3 : 1e-2);
        pcs[k] = pc;
    }
    /* O(h^2): the Richardson extrapolation of the two lands on the closed form */
    double rich = pcs[1] + (pcs[1] - pcs[0]) / 3;
    printf("lateral-torsional buckling, extrapolated: %.5f (%+.2e)\n", rich, rich / ref - 1);
    FVT_REL(rich, ref, 3e-4);
}

int main(void)
{
    lateral_torsional();
    frame_invariance();
    bending();
    torsion();
    offset_mass();
    axial_prestress();
    tip_loaded();
    orthogonality();
    rigid_mass();
    return fvt_finish("test_beam_modes");
}
