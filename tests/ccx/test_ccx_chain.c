/* The dissertation's modal chain with real ccx (docs/CALCULIX_CLIENT.md,
 * "Linear modes of the deformed shape" and "The ballast's inertia"):
 * - the ballast as six mass points on a rigid body: the first torsion of a
 *   cantilever plate with a tip body whose polar inertia dominates against
 *   the closed form of a shaft with a tip inertia (beta tan beta = I_shaft /
 *   I_tip), with the plate's own torsional stiffness measured on the same
 *   mesh and with St Venant's G b t^3 / 3; the first bending against the
 *   cantilever with a tip mass;
 * - frame invariance: the same plate and body turned rigidly (the body's
 *   points turn with its chord) has the same frequencies;
 * - fvccx_structure_modes_linear (flutter.prestress false): before a solve
 *   the undeformed modal run bit for bit; after a loaded solve the modes of
 *   a deck written here by hand on the solve's deformed coordinates (no
 *   static step), and the stress stiffening of a plate bent up by a tip
 *   load shows as prestressed > stress-free first bending, by the same
 *   fraction as the beam's two stiffnesses give (test_beam_modes_prestress);
 * - the beam/shell gap of the loaded lateral-torsion mode on finer shells,
 *   and the prestress factor of the first bending under a follower pressure
 *   (CalculiX's follower load stiffness against the beam's dead-force
 *   tangent);
 * - the chain's examples (examples/ae249_flutter_{ccx,beam}.json) parse, and
 *   prestress false is refused for the user's own model. */
#include "fvccx.h"
#include "fvtest.h"
#include "plate.h"

#include "flexvlm/beam.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.283185307179586

static double hz(const fv_modes *md, int k) { return md->omega[k] / TWO_PI; }
static const double *shape(const fv_modes *md, int k) { return md->shape + 3 * (size_t)k * md->n_nodes; }

/* |twist| / |mean w| at the tip chord of mode k: large for torsion. */
static double twist_ratio(const plate *p, const fv_modes *md, int k)
{
    const double *s = shape(md, k);
    const fv_mesh *m = &p->m;
    double w = 0.0;
    for (int j = 0; j <= m->npc; j++)
        w += s[3 * fv_mesh_node(m, m->nb, j) + 2];
    w /= m->npc + 1;
    double tw = s[3 * fv_mesh_node(m, m->nb, m->npc) + 2] - s[3 * fv_mesh_node(m, m->nb, 0) + 2];
    return fabs(tw) / (fabs(w) + 1e-300);
}

static int first_torsion(const plate *p, const fv_modes *md)
{
    for (int k = 0; k < md->n_modes; k++)
        if (twist_ratio(p, md, k) > 20.0)
            return k;
    return -1;
}

/* model text + one *FREQUENCY step, run by ccx in a job folder, modes read */
static int run_modal(const char *model, size_t len, int nn, int n_modes, fv_modes *out)
{
    char dir[512], path[600];
    fv_error err;
    int rc = fvccx_job_create(NULL, dir, sizeof dir, &err);
    if (rc) {
        fprintf(stderr, "job: %s\n", err.msg);
        return rc;
    }
    snprintf(path, sizeof path, "%s/job.inp", dir);
    FILE *f = fopen(path, "w");
    rc = f ? FV_OK : FV_ERR_IO;
    if (f) {
        fwrite(model, 1, len, f);
        rc = fvccx_write_frequency_step(f, n_modes, 0, &err);
        fclose(f);
    }
    char *dat = NULL;
    if (!rc)
        rc = fvccx_run("ccx", dir, "job", 120.0, 1, NULL, &err);
    snprintf(path, sizeof path, "%s/job.dat", dir);
    if (!rc)
        rc = fvccx_read_file(path, &dat, &err);
    if (!rc)
        rc = fvccx_parse_modes(dat, nn, n_modes, out, NULL, &err);
    if (rc)
        fprintf(stderr, "modal run in %s: %s\n", dir, err.msg);
    free(dat);
    fvccx_job_remove(dir, &err);
    return rc;
}

/* The modal model of p (bodies included) on the nodes xyz (NULL: its own). */
static int modal_on(const plate *p, const double *xyz, int n_modes, fv_modes *out)
{
    char *text = NULL;
    size_t len = 0;
    fv_error err;
    FILE *f = open_memstream(&text, &len);
    int rc = fvccx_write_modal_model_data(f, &p->c, &p->m, xyz, &err);
    fclose(f);
    if (rc)
        fprintf(stderr, "modal model: %s\n", err.msg);
    else
        rc = run_modal(text, len, p->m.n_nodes, n_modes, out);
    free(text);
    return rc;
}

/* Shaft with a tip inertia: beta tan beta = r (bisection on (0, pi/2)). */
static double tip_inertia_beta(double r)
{
    double lo = 0.0, hi = 1.5707963267948966 - 1e-12;
    for (int it = 0; it < 200; it++) {
        double b = 0.5 * (lo + hi);
        if (b * tan(b) < r)
            lo = b;
        else
            hi = b;
    }
    return 0.5 * (lo + hi);
}

/* Cantilever with a tip mass, first root of 1 + cos b cosh b + mu b (cos b
 * sinh b - sin b cosh b) = 0, mu = M / (m L). */
static double tip_mass_beta(double mu)
{
    double lo = 0.5, hi = 1.875;
    for (int it = 0; it < 200; it++) {
        double b = 0.5 * (lo + hi);
        double f = 1.0 + cos(b) * cosh(b) + mu * b * (cos(b) * sinh(b) - sin(b) * cosh(b));
        if (f > 0.0)
            lo = b;
        else
            hi = b;
    }
    return 0.5 * (lo + hi);
}

static const double BALLAST_M = 0.03458;                   /* AE-249/B, Table 5.5 */
static const double BALLAST_I[3] = {2.8e-7, 1.858e-5, 1.858e-5}; /* chordwise brass rod */

static void test_tip_body(void)
{
    plate p;
    FVT_CHECK(plate_build(&p, 8, 40, 0.0) == 0);
    /* on the mid-chord axis: torsion and bending decouple */
    fv_point_mass pm = {{0.5 * PLATE_CHORD, PLATE_SPAN, 0.0}, BALLAST_M, {BALLAST_I[0], BALLAST_I[1], BALLAST_I[2]}};
    fv_modes bare, body;
    int rc = modal_on(&p, NULL, 6, &bare);
    p.c.structure.n_point_masses = 1;
    p.c.structure.point_masses = &pm;
    rc |= modal_on(&p, NULL, 6, &body);
    FVT_CHECK(rc == FV_OK);
    if (rc == FV_OK) {
        int t0 = first_torsion(&p, &bare), t1 = first_torsion(&p, &body);
        for (int k = 0; k < 6; k++)
            printf("mode %d: bare %.4f Hz (twist/w %.3g), tip body %.4f Hz (twist/w %.3g)\n", k + 1, hz(&bare, k),
                   twist_ratio(&p, &bare, k), hz(&body, k), twist_ratio(&p, &body, k));
        FVT_CHECK(t0 >= 0 && t1 >= 0);
        if (t0 >= 0 && t1 >= 0) {
            double L = PLATE_SPAN, b = PLATE_CHORD, t = PLATE_T;
            double rIp = PLATE_RHO * t * b * (b * b + t * t) / 12.0; /* polar mass per length */
            /* the shell's own torsional stiffness from its bare torsion,
             * f = sqrt(GJ / rIp) / (4 L) */
            double GJ_shell = pow(4.0 * L * hz(&bare, t0), 2) * rIp;
            double GJ_sv = 0.5 * PLATE_E * b * t * t * t / 3.0; /* nu = 0: G = E / 2 */
            double r = rIp * L / BALLAST_I[1];
            double beta = tip_inertia_beta(r);
            double f_shell = beta / L * sqrt(GJ_shell / rIp) / TWO_PI, f_sv = beta / L * sqrt(GJ_sv / rIp) / TWO_PI;
            /* the body dominating: k_t / I with k_t = GJ / L */
            double f_kI = sqrt(GJ_shell / L / BALLAST_I[1]) / TWO_PI;
            printf("torsion with the tip body: ccx %.4f Hz; closed form %.4f Hz (GJ of the bare shell %.5g), "
                   "%.4f Hz (St Venant GJ %.5g), sqrt(k_t/I)/2pi %.4f Hz; I_shaft/I_tip %.4f\n",
                   hz(&body, t1), f_shell, GJ_shell, f_sv, GJ_sv, f_kI, r);
            printf("  ratio ccx / closed form: %.5f (shell GJ), %.5f (St Venant)\n", hz(&body, t1) / f_shell,
                   hz(&body, t1) / f_sv);
            /* measured 8 x 40: 0.99x (shell GJ): the bare torsion's
             * stiffness weights the root's warping restraint by a sine
             * twist, the body's nearly linear twist a little less */
            FVT_REL(hz(&body, t1), f_shell, 0.02);
            FVT_REL(hz(&body, t1), f_sv, 0.05);
            /* first bending: cantilever with a tip mass (the body's Ixx is
             * small: 2.8e-7 kg m^2) */
            double mpl = PLATE_RHO * t * b, EI = PLATE_E * b * t * t * t / 12.0;
            double bl = tip_mass_beta(BALLAST_M / (mpl * L));
            double f1 = bl * bl / (L * L) * sqrt(EI / mpl) / TWO_PI;
            printf("first bending with the body %.4f Hz vs tip-mass cantilever %.4f Hz (ratio %.5f)\n", hz(&body, 0),
                   f1, hz(&body, 0) / f1);
            FVT_REL(hz(&body, 0), f1, 0.005);
        }
        fv_modes_free(&bare);
        fv_modes_free(&body);
    }
    plate_free(&p);
}

/* The plate with the ballast 5 mm aft of mid-chord turned rigidly (30 deg
 * about x, then 40 deg about z): the same frequencies. The body's points
 * must turn with the chord: left in global axes, its Iyy and Ixx would
 * swap partly and the torsion change by ~25 %. */
static void test_turned_body(void)
{
    plate p;
    FVT_CHECK(plate_build(&p, 6, 20, 0.33) == 0);
    fv_point_mass pm = {{0.025, PLATE_SPAN, 0.0}, BALLAST_M, {BALLAST_I[0], BALLAST_I[1], BALLAST_I[2]}};
    p.c.structure.n_point_masses = 1;
    p.c.structure.point_masses = &pm;
    double ax = 30.0 * TWO_PI / 360.0, az = 40.0 * TWO_PI / 360.0;
    double *xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz);
    for (int n = 0; n < p.m.n_nodes; n++) {
        const double *x = p.m.xyz + 3 * n;
        double y1 = cos(ax) * x[1] - sin(ax) * x[2], z1 = sin(ax) * x[1] + cos(ax) * x[2];
        xyz[3 * n] = cos(az) * x[0] - sin(az) * y1 + 0.1;
        xyz[3 * n + 1] = sin(az) * x[0] + cos(az) * y1 - 0.2;
        xyz[3 * n + 2] = z1 + 0.05;
    }
    fv_modes a, b;
    int rc = modal_on(&p, NULL, 6, &a);
    rc |= modal_on(&p, xyz, 6, &b);
    FVT_CHECK(rc == FV_OK);
    if (rc == FV_OK) {
        double worst = 0.0;
        for (int k = 0; k < 6; k++) {
            printf("mode %d: flat %.6f Hz, turned %.6f Hz\n", k + 1, hz(&a, k), hz(&b, k));
            worst = fmax(worst, fabs(hz(&b, k) / hz(&a, k) - 1.0));
        }
        printf("turned rigidly: largest frequency change %.3g (relative)\n", worst);
        FVT_CHECK(worst < 1e-5);
        fv_modes_free(&a);
        fv_modes_free(&b);
    }
    free(xyz);
    plate_free(&p);
}

/* A deck written here, independently of the client's writer: nodes at
 * xyz, S4 elements, clamped root, material; no static step. */
static int hand_deck(const plate *p, const double *xyz, int n_modes, fv_modes *out)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    const fv_mesh *m = &p->m;
    fprintf(f, "*NODE, NSET=NALL\n");
    for (int n = 0; n < m->n_nodes; n++)
        fprintf(f, "%d, %.15g, %.15g, %.15g\n", n + 1, xyz[3 * n], xyz[3 * n + 1], xyz[3 * n + 2]);
    fprintf(f, "*ELEMENT, TYPE=S4, ELSET=PLATE\n");
    for (int j = 0; j < m->npc; j++)
        for (int i = 0; i < m->nb; i++)
            fprintf(f, "%d, %d, %d, %d, %d\n", 1 + i + j * m->nb, fv_mesh_node(m, i, j) + 1,
                    fv_mesh_node(m, i, j + 1) + 1, fv_mesh_node(m, i + 1, j + 1) + 1, fv_mesh_node(m, i + 1, j) + 1);
    fprintf(f, "*BOUNDARY\n");
    for (int j = 0; j <= m->npc; j++)
        fprintf(f, "%d, 1, 6\n", fv_mesh_node(m, 0, j) + 1);
    fprintf(f, "*MATERIAL, NAME=AL\n*ELASTIC\n%.15g, %.15g\n*DENSITY\n%.15g\n*SHELL SECTION, ELSET=PLATE, "
               "MATERIAL=AL\n%.15g\n",
            PLATE_E, p->section.nu, PLATE_RHO, PLATE_T);
    fclose(f);
    int rc = run_modal(text, len, m->n_nodes, n_modes, out);
    free(text);
    return rc;
}

static void test_prestress_false(void)
{
    plate p;
    FVT_CHECK(plate_build(&p, 4, 20, 0.33) == 0);
    fvccx_options o;
    fvccx_options_init(&o);
    fv_structure_solver s;
    fv_error err;
    if (fvccx_structure_create(&p.c, &p.m, &o, &s, &err)) {
        fprintf(stderr, "create: %s\n", err.msg);
        FVT_CHECK(0);
        plate_free(&p);
        return;
    }
    enum { NM = 6 };
    fv_modes lin0, pre0, pre, lin, hand;
    int rc = fvccx_structure_modes_linear(&s, NM, &lin0, NULL, &err);
    rc |= fvccx_structure_modes(&s, NULL, NM, &pre0, NULL, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc == FV_OK) {
        int same = lin0.n_modes == pre0.n_modes;
        for (int k = 0; same && k < NM; k++)
            same = lin0.omega[k] == pre0.omega[k];
        for (size_t k = 0; same && k < 3 * (size_t)NM * lin0.n_nodes; k++)
            same = lin0.shape[k] == pre0.shape[k];
        printf("undeformed: prestress false = the undeformed modal run bit for bit: %s (%.4f Hz ...)\n",
               same ? "yes" : "NO", hz(&lin0, 0));
        FVT_CHECK(same);
        fv_modes_free(&lin0);
        fv_modes_free(&pre0);
    }
    /* bent up by a 1 N tip force (five point loads of 0.2 N) */
    fv_point_load pl[5];
    for (int j = 0; j < 5; j++)
        pl[j] = (fv_point_load){{PLATE_CHORD * j / 4.0, PLATE_SPAN, 0.0}, {0.0, 0.0, 0.2}};
    s.destroy(s.ctx);
    p.c.structure.n_point_loads = 5;
    p.c.structure.point_loads = pl;
    if (fvccx_structure_create(&p.c, &p.m, &o, &s, &err)) {
        fprintf(stderr, "create: %s\n", err.msg);
        FVT_CHECK(0);
        plate_free(&p);
        return;
    }
    double *dp = calloc((size_t)p.m.n_panels, sizeof *dp);
    double *xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz);
    double *shape_xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *shape_xyz);
    fv_struct_loads L = {p.m.n_nodes, p.m.n_panels, p.m.xyz, NULL, dp, 1.0};
    rc = s.solve(s.ctx, &L, xyz, &err);
    if (rc == FV_OK)
        rc = fvccx_structure_modes(&s, NULL, NM, &pre, NULL, &err);
    if (rc == FV_OK && (rc = fvccx_structure_modes_linear(&s, NM, &lin, shape_xyz, &err)))
        fv_modes_free(&pre);
    if (rc)
        fprintf(stderr, "bent plate: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    if (rc == FV_OK) {
        double tip = plate_tip_w(&p, xyz), dmax = 0.0;
        for (int k = 0; k < 3 * p.m.n_nodes; k++)
            dmax = fmax(dmax, fabs(shape_xyz[k] - xyz[k]));
        FVT_CHECK(dmax == 0.0); /* the shape is the solve's */
        int hrc = hand_deck(&p, xyz, NM, &hand);
        FVT_CHECK(hrc == FV_OK);
        double worst = 0.0;
        for (int k = 0; k < NM; k++) {
            printf("bent (tip w %.4f m) mode %d: prestressed %.4f Hz, stress free %.4f Hz, hand deck %.4f Hz\n", tip,
                   k + 1, hz(&pre, k), hz(&lin, k), hrc ? 0.0 : hz(&hand, k));
            if (!hrc)
                worst = fmax(worst, fabs(hz(&lin, k) / hz(&hand, k) - 1.0));
        }
        if (!hrc) {
            printf("stress free vs hand deck: largest difference %.3g (relative)\n", worst);
            FVT_CHECK(worst < 1e-9);
            fv_modes_free(&hand);
        }
        /* The tip force's stress stiffness raises the first bending of the
         * bent cantilever (the beam: TANGENT / DEFORMED_LINEAR = 1.08 at
         * w/L 0.27 in test_beam_modes_prestress; ccx measured here). */
        double ratio = hz(&pre, 0) / hz(&lin, 0);
        printf("first bending prestressed / stress free: %.5f\n", ratio);
        FVT_CHECK(ratio > 1.02 && ratio < 1.15);
        fv_modes_free(&pre);
        fv_modes_free(&lin);
    }
    free(dp);
    free(xyz);
    free(shape_xyz);
    s.destroy(s.ctx);
    plate_free(&p);
}

/* Best MAC partner in b of mode i of a (n modes each). */
static int partner(const fv_modes *a, const fv_modes *b, int i, double *mac_out)
{
    double mac[64];
    fv_error err;
    if (fv_modes_mac(a, b, mac, &err))
        return -1;
    int n = a->n_modes, jb = 0;
    for (int j = 1; j < n; j++)
        if (mac[i + n * j] > mac[i + n * jb])
            jb = j;
    *mac_out = mac[i + n * jb];
    return jb;
}

/* The plate's CalculiX solver and its beam twin (nu = 0: the plate is a
 * beam; test_ccx_point's sections: mid-chord axis, one element per strip,
 * EI_flap = E b t^3/12, GJ = G b t^3/3, m = rho b t, torsional inertia
 * rho t b (b^2 + t^2)/12) in *sb, which must outlive the solvers.
 * Nonzero with the message in err on failure. */
static int make_pair(plate *p, fv_section *sb, fv_structure_solver *sc, fv_structure_solver *sbm, fv_error *err)
{
    fv_case cb = p->c;
    double b = PLATE_CHORD, t = PLATE_T, E = PLATE_E, G = E / 2.0;
    *sb = p->section;
    sb->EA = E * b * t;
    sb->EI_flap = E * b * t * t * t / 12.0;
    sb->EI_chord = E * t * b * b * b / 12.0;
    sb->GJ = G * b * t * t * t / 3.0;
    sb->mass_per_length = PLATE_RHO * b * t;
    sb->torsional_inertia = PLATE_RHO * t * b * (b * b + t * t) / 12.0;
    cb.structure.model = FV_STRUCT_BEAM;
    cb.structure.sections = sb;
    cb.structure.axis_chord_fraction = 0.5;
    fvccx_options o;
    fvccx_options_init(&o);
    int rc = fvccx_structure_create(&p->c, &p->m, &o, sc, err);
    if (!rc && (rc = fv_beam_structure_create(&cb, &p->m, NULL, sbm, err)))
        sc->destroy(sc->ctx);
    FVT_CHECK(rc == FV_OK);
    return rc;
}

/* The tip-loaded plate (nu = 0, 1 N at the tip as five point loads) as
 * shells and as the beam twin of test_ccx_point, prestressed and stress
 * free, on a coarse and a finer chord: how much of the beam/shell gap in
 * the loaded lateral-torsion mode is mesh, how much is the stress. */
static void lateral_torsion(int npc, int nb, double *ratio_pre, double *ratio_free, double *ratio_t0)
{
    *ratio_pre = *ratio_free = *ratio_t0 = 0.0;
    plate p;
    if (plate_build(&p, npc, nb, 0.0)) {
        FVT_CHECK(0);
        return;
    }
    fv_point_load pl[5];
    for (int j = 0; j <= 4; j++)
        pl[j] = (fv_point_load){{PLATE_CHORD * j / 4.0, PLATE_SPAN, 0.0}, {0, 0, 0.2}};
    p.c.structure.n_point_loads = 5;
    p.c.structure.point_loads = pl;
    fv_structure_solver sc, sbm;
    fv_section sb;
    fv_error err;
    if (make_pair(&p, &sb, &sc, &sbm, &err)) {
        fprintf(stderr, "lateral-torsion: %s\n", err.msg);
        plate_free(&p);
        return;
    }
    double *xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz), *xb = malloc(3 * (size_t)p.m.n_nodes * sizeof *xb);
    double *zero = calloc(3 * (size_t)p.m.n_nodes, sizeof *zero), *dp = calloc((size_t)p.m.n_panels, sizeof *dp);
    fv_struct_loads L = {p.m.n_nodes, p.m.n_panels, p.m.xyz, zero, dp, 1.0};
    enum { N = 4 };
    fv_modes c0, cp, cf, b0, bp, bf;
    int rc = fvccx_structure_modes(&sc, NULL, N, &c0, NULL, &err);
    rc |= fv_beam_structure_modes(&sbm, N, &b0, &err);
    rc |= sc.solve(sc.ctx, &L, xyz, &err);
    rc |= sbm.solve(sbm.ctx, &L, xb, &err);
    rc |= fvccx_structure_modes(&sc, NULL, N, &cp, NULL, &err);
    rc |= fvccx_structure_modes_linear(&sc, N, &cf, NULL, &err);
    rc |= fv_beam_structure_modes_kind(&sbm, FV_BEAM_K_TANGENT, N, &bp, &err);
    rc |= fv_beam_structure_modes_kind(&sbm, FV_BEAM_K_DEFORMED_LINEAR, N, &bf, &err);
    if (rc)
        fprintf(stderr, "lateral-torsion: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    if (rc == FV_OK) {
        printf("%d x %d, 1 N tip: tip w ccx %.5f m, beam %.5f m\n", npc, nb, plate_tip_w(&p, xyz), plate_tip_w(&p, xb));
        const char *label[3] = {"unloaded", "prestressed", "stress free"};
        const fv_modes *cm[3] = {&c0, &cp, &cf}, *bm[3] = {&b0, &bp, &bf};
        for (int st = 0; st < 3; st++)
            for (int i = 0; i < N; i++) {
                double mac;
                int jb = partner(cm[st], bm[st], i, &mac);
                if (jb < 0)
                    continue;
                printf("  %-11s ccx mode %d %9.4f Hz ~ beam mode %d %9.4f Hz (MAC %.3f, beam/ccx %.4f)\n", label[st],
                       i + 1, hz(cm[st], i), jb + 1, hz(bm[st], jb), mac, hz(bm[st], jb) / hz(cm[st], i));
            }
        /* the lateral-torsion mode: the third of the loaded shell */
        double mac;
        int jp = partner(&cp, &bp, 2, &mac), jf = partner(&cf, &bf, 2, &mac);
        *ratio_pre = jp >= 0 ? hz(&bp, jp) / hz(&cp, 2) : 0.0;
        *ratio_free = jf >= 0 ? hz(&bf, jf) / hz(&cf, 2) : 0.0;
        int t0 = first_torsion(&p, &c0);
        *ratio_t0 = t0 >= 0 ? sqrt(sb.GJ / sb.torsional_inertia) / (4.0 * PLATE_SPAN) / hz(&c0, t0) : 0.0;
        printf("  lateral-torsion beam/ccx: prestressed %.4f, stress free %.4f; unloaded torsion beam/ccx %.4f\n",
               *ratio_pre, *ratio_free, *ratio_t0);
        fv_modes_free(&c0);
        fv_modes_free(&cp);
        fv_modes_free(&cf);
        fv_modes_free(&b0);
        fv_modes_free(&bp);
        fv_modes_free(&bf);
    }
    plate_pair_end(&p, &sc, &sbm, xyz, xb, zero, dp);
}

static void test_lateral_torsion(void)
{
    double pre4, free4, t4, pre16, free16, t16;
    lateral_torsion(4, 20, &pre4, &free4, &t4);
    lateral_torsion(16, 40, &pre16, &free16, &t16);
    /* measured: beam/ccx 0.746 (4 x 20) -> 0.919 (16 x 40), prestressed and
     * stress free alike: the gap is the shell's chord mesh (its torsion
     * 11 % too stiff on 4 elements) and the geometry, not the stress */
    FVT_CHECK(fabs(pre4 - free4) < 0.005 && fabs(pre16 - free16) < 0.005);
    FVT_CHECK(pre16 > 0.9 && pre16 > pre4 + 0.1);
}

/* Node forces of a uniform pressure dp along the normals of the panels of
 * the shape xyz (a quarter of each panel's force at each corner). */
static void follower_forces(const fv_mesh *m, const double *xyz, double dp, double *f)
{
    memset(f, 0, 3 * (size_t)m->n_nodes * sizeof *f);
    for (int j = 0; j < m->npc; j++)
        for (int i = 0; i < m->nb; i++) {
            int la = fv_mesh_node(m, i, j), ta = fv_mesh_node(m, i, j + 1), tb = fv_mesh_node(m, i + 1, j + 1),
                lb = fv_mesh_node(m, i + 1, j);
            double d1[3], d2[3];
            for (int d = 0; d < 3; d++) {
                d1[d] = xyz[3 * tb + d] - xyz[3 * la + d];
                d2[d] = xyz[3 * lb + d] - xyz[3 * ta + d];
            }
            double c[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
            int n4[4] = {la, ta, tb, lb};
            for (int k = 0; k < 4; k++)
                for (int d = 0; d < 3; d++)
                    f[3 * n4[k] + d] += dp * c[d] / 8.0; /* dp area n / 4 */
        }
}

/* The plate under a uniform follower pressure: CalculiX with its *DLOAD
 * (follower in the tangent too), the beam twin with the same pressure as
 * node forces along the current normals, iterated to its equilibrium (as
 * the coupling loop gives them; its tangent takes them as dead forces).
 * The prestress factor of the first bending (prestressed / stress free)
 * of each shows what the follower load stiffness does. */
static void follower_prestress(double dp, double *pre_ccx, double *pre_beam)
{
    *pre_ccx = *pre_beam = 0.0;
    plate p;
    if (plate_build(&p, 4, 20, 0.0)) {
        FVT_CHECK(0);
        return;
    }
    fv_structure_solver sc, sbm;
    fv_section sb;
    fv_error err;
    if (make_pair(&p, &sb, &sc, &sbm, &err)) {
        fprintf(stderr, "follower plate: %s\n", err.msg);
        plate_free(&p);
        return;
    }
    size_t n3 = 3 * (size_t)p.m.n_nodes;
    double *xc = malloc(n3 * sizeof *xc), *xb = malloc(n3 * sizeof *xb), *xn = malloc(n3 * sizeof *xn);
    double *f = malloc(n3 * sizeof *f), *dps = malloc((size_t)p.m.n_panels * sizeof *dps);
    for (int k = 0; k < p.m.n_panels; k++)
        dps[k] = dp;
    fv_struct_loads Lc = {p.m.n_nodes, p.m.n_panels, p.m.xyz, NULL, dps, 1.0};
    fv_struct_loads Lb = {p.m.n_nodes, p.m.n_panels, p.m.xyz, f, NULL, 1.0};
    int rc = sc.solve(sc.ctx, &Lc, xc, &err);
    memcpy(xb, p.m.xyz, n3 * sizeof *xb);
    double change = 1.0;
    for (int it = 0; !rc && it < 200 && change > 1e-10; it++) {
        follower_forces(&p.m, xb, dp, f);
        rc = sbm.solve(sbm.ctx, &Lb, xn, &err);
        change = 0.0;
        for (size_t k = 0; k < n3; k++) {
            double v = 0.5 * (xb[k] + xn[k]); /* relaxed fixed point */
            change = fmax(change, fabs(v - xb[k]));
            xb[k] = v;
        }
    }
    if (!rc) { /* the beam's state at the converged shape's forces */
        follower_forces(&p.m, xb, dp, f);
        rc = sbm.solve(sbm.ctx, &Lb, xn, &err);
    }
    fv_modes cp, cf, bp, bf;
    if (!rc)
        rc = fvccx_structure_modes(&sc, NULL, 2, &cp, NULL, &err);
    if (!rc && (rc = fvccx_structure_modes_linear(&sc, 2, &cf, NULL, &err)))
        fv_modes_free(&cp);
    if (!rc && (rc = fv_beam_structure_modes_kind(&sbm, FV_BEAM_K_TANGENT, 2, &bp, &err))) {
        fv_modes_free(&cp);
        fv_modes_free(&cf);
    }
    if (!rc && (rc = fv_beam_structure_modes_kind(&sbm, FV_BEAM_K_DEFORMED_LINEAR, 2, &bf, &err))) {
        fv_modes_free(&cp);
        fv_modes_free(&cf);
        fv_modes_free(&bp);
    }
    if (rc)
        fprintf(stderr, "follower plate: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK && change <= 1e-10);
    if (!rc) {
        *pre_ccx = hz(&cp, 0) / hz(&cf, 0);
        *pre_beam = hz(&bp, 0) / hz(&bf, 0);
        printf("follower dp %g Pa, 4 x 20: tip w ccx %.4f m, beam %.4f m; first bending prestressed / stress free: "
               "ccx %.4f / %.4f = %.4f, beam %.4f / %.4f = %.4f\n",
               dp, plate_tip_w(&p, xc), plate_tip_w(&p, xn), hz(&cp, 0), hz(&cf, 0), *pre_ccx, hz(&bp, 0), hz(&bf, 0),
               *pre_beam);
        fv_modes_free(&cp);
        fv_modes_free(&cf);
        fv_modes_free(&bp);
        fv_modes_free(&bf);
    }
    free(xc);
    free(xb);
    free(xn);
    free(f);
    free(dps);
    sc.destroy(sc.ctx);
    sbm.destroy(sbm.ctx);
    plate_free(&p);
}

static void test_follower_prestress(void)
{
    double c1, b1, c2, b2;
    follower_prestress(200.0, &c1, &b1);
    follower_prestress(600.0, &c2, &b2);
    /* measured (tips agree to 0.3 %): ccx 1.0059 / 1.0548, beam 0.9895 /
     * 0.9048: the follower pressure's load stiffness raises the shell's
     * first bending, the beam's dead-force tangent lowers it, more the
     * more the wing is bent (docs/FLUTTER.md, "The dissertation's chain") */
    FVT_CHECK(c1 > 1.0 && b1 < 1.0);
    FVT_CHECK(c2 > 1.03 && b2 < 0.95);
}

/* The chain's examples parse with prestress false and the CalculiX shell;
 * prestress false on the user's own model (structure.input) is refused,
 * naming the key. */
static void test_examples(void)
{
    const char *names[2] = {"examples/ae249_flutter_ccx.json", "examples/ae249_flutter_beam.json"};
    for (int e = 0; e < 2; e++) {
        fv_case c;
        fv_mesh m;
        int ok = fvt_case_mesh(names[e], &c, &m) == 0;
        FVT_CHECK(ok);
        if (!ok)
            continue;
        FVT_CHECK(c.has_flutter && !c.flutter.prestress && c.flutter.deformed && c.flutter.compare);
        FVT_CHECK(c.structure.model == (e == 0 ? FV_STRUCT_CALCULIX : FV_STRUCT_BEAM));
        FVT_CHECK(c.structure.n_point_masses == 1 && c.structure.point_masses[0].inertia[1] == 1.858e-5);
        FVT_CHECK(m.nb == 20 && m.npc == 6);
        if (e == 0) {
            fv_error err;
            FVT_CHECK(fv_case_validate(&c, &err) == FV_OK);
            fv_structure *st = &c.structure;
            snprintf(st->input, sizeof st->input, "box.inp");
            snprintf(st->wetted_nset, sizeof st->wetted_nset, "WETTED");
            int n_pm = st->n_point_masses;
            st->n_point_masses = 0; /* not with structure.input */
            int rc = fv_case_validate(&c, &err);
            printf("prestress false with structure.input: %s\n", rc ? err.msg : "accepted");
            FVT_CHECK(rc == FV_ERR_INVALID && strstr(err.msg, "flutter.prestress"));
            st->n_point_masses = n_pm;
        }
        fv_mesh_free(&m);
        fv_case_free(&c);
    }
}

int main(void)
{
    test_examples();
    test_turned_body();
    test_tip_body();
    test_prestress_false();
    test_lateral_torsion();
    test_follower_prestress();
    return fvt_finish("test_ccx_chain");
}
