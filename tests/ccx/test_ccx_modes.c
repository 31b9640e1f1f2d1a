/* CalculiX normal modes with real ccx, on the AE-249-size cantilever plate:
 * first bending and torsion against beam/strip theory, mass normalisation
 * (phi^T M phi = 1 with the shell's consistent mass, orthogonality), modes
 * about a loaded state (the preload must count: PERTURBATION), the state
 * of the last solve, and a tip-loaded regression of our own measurement. */
#include "fvccx.h"
#include "fvtest.h"
#include "plate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.283185307179586

/* phi_a^T M phi_b with the consistent translational mass of the bilinear
 * shell, rho t integral N^T N dA over the (possibly deformed) surface xyz,
 * 2 x 2 Gauss points. The rotary part (t^2/12 of it) is ~1e-6 here. */
static double modal_mass(const plate *p, const double *xyz, const double *a, const double *b)
{
    const fv_mesh *m = &p->m;
    const double g = 0.5773502691896258;
    double sum = 0.0;
    for (int j = 0; j < m->npc; j++)
        for (int i = 0; i < m->nb; i++) {
            /* counter-clockwise: (i,j), (i,j+1), (i+1,j+1), (i+1,j) */
            int n[4] = {fv_mesh_node(m, i, j), fv_mesh_node(m, i, j + 1), fv_mesh_node(m, i + 1, j + 1),
                        fv_mesh_node(m, i + 1, j)};
            const double xi_n[4] = {-1, 1, 1, -1}, eta_n[4] = {-1, -1, 1, 1};
            for (int gp = 0; gp < 4; gp++) {
                double xi = (gp & 1 ? g : -g), eta = (gp & 2 ? g : -g);
                double N[4], dxi[3] = {0, 0, 0}, deta[3] = {0, 0, 0};
                for (int k = 0; k < 4; k++) {
                    N[k] = 0.25 * (1 + xi * xi_n[k]) * (1 + eta * eta_n[k]);
                    double nx = 0.25 * xi_n[k] * (1 + eta * eta_n[k]), ne = 0.25 * eta_n[k] * (1 + xi * xi_n[k]);
                    for (int d = 0; d < 3; d++) {
                        dxi[d] += nx * xyz[3 * n[k] + d];
                        deta[d] += ne * xyz[3 * n[k] + d];
                    }
                }
                double cx = dxi[1] * deta[2] - dxi[2] * deta[1], cy = dxi[2] * deta[0] - dxi[0] * deta[2],
                       cz = dxi[0] * deta[1] - dxi[1] * deta[0];
                double J = sqrt(cx * cx + cy * cy + cz * cz);
                double ua[3] = {0, 0, 0}, ub[3] = {0, 0, 0};
                for (int k = 0; k < 4; k++)
                    for (int d = 0; d < 3; d++) {
                        ua[d] += N[k] * a[3 * n[k] + d];
                        ub[d] += N[k] * b[3 * n[k] + d];
                    }
                sum += PLATE_RHO * PLATE_T * J * (ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2]);
            }
        }
    return sum;
}

static const double *shape(const fv_modes *md, int mode) { return md->shape + 3 * (size_t)mode * md->n_nodes; }

/* Twist of a mode at the tip: (w_TE - w_LE) / chord. */
static double tip_twist(const plate *p, const fv_modes *md, int mode)
{
    const double *s = shape(md, mode);
    int le = fv_mesh_node(&p->m, p->m.nb, 0), te = fv_mesh_node(&p->m, p->m.nb, p->m.npc);
    return (s[3 * te + 2] - s[3 * le + 2]) / PLATE_CHORD;
}

static double tip_mean_w(const plate *p, const fv_modes *md, int mode)
{
    const double *s = shape(md, mode);
    double w = 0.0;
    for (int j = 0; j <= p->m.npc; j++)
        w += s[3 * fv_mesh_node(&p->m, p->m.nb, j) + 2];
    return w / (p->m.npc + 1);
}

static int create(plate *p, fv_structure_solver *s)
{
    fvccx_options o;
    fvccx_options_init(&o);
    fv_error err;
    int rc = fvccx_structure_create(&p->c, &p->m, &o, s, &err);
    if (rc)
        fprintf(stderr, "create: %s\n", err.msg);
    return rc;
}

static double hz(const fv_modes *md, int mode) { return md->omega[mode] / TWO_PI; }

/* Unloaded plate with nu = 0 (a beam): bending and torsion against the
 * closed forms, normalisation and orthogonality. */
static void test_linear(void)
{
    plate p;
    FVT_CHECK(plate_build(&p, 8, 40, 0.0) == 0);
    fv_structure_solver s;
    if (create(&p, &s)) {
        FVT_CHECK(0);
        plate_free(&p);
        return;
    }
    fv_modes md;
    fv_error err;
    int rc = fvccx_structure_modes(&s, NULL, 6, &md, NULL, &err);
    if (rc)
        fprintf(stderr, "modes: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    if (rc == FV_OK) {
        /* Euler-Bernoulli: f1 = 1.8751^2 / (2 pi L^2) sqrt(EI / (rho A)),
         * EI / (rho A) = E t^2 / (12 rho). */
        double L = PLATE_SPAN, t = PLATE_T;
        double f_eb = 1.8751 * 1.8751 / (TWO_PI * L * L) * t * sqrt(PLATE_E / (12.0 * PLATE_RHO));
        double f_eb2 = f_eb * pow(4.6941 / 1.8751, 2);
        /* St Venant torsion of a thin strip, free warping: GJ = G b t^3 / 3,
         * polar mass rho t b^3 / 12 per length; f = sqrt(GJ / I) / (4 L). */
        double G = PLATE_E / 2.0, b = PLATE_CHORD;
        double f_t = sqrt(G * b * t * t * t / 3.0 / (PLATE_RHO * t * b * b * b / 12.0)) / (4.0 * L);
        int it = -1;
        for (int k = 0; k < md.n_modes; k++) {
            printf("8x40 nu=0 mode %d: %.4f Hz, tip w %.4f, tip twist %.3f rad/m-chord\n", k + 1, hz(&md, k),
                   tip_mean_w(&p, &md, k), tip_twist(&p, &md, k));
            if (it < 0 && fabs(tip_twist(&p, &md, k)) > 10.0 * fabs(tip_mean_w(&p, &md, k)))
                it = k;
        }
        printf("first bending %.4f Hz vs Euler-Bernoulli %.4f (ratio %.5f); second %.4f vs %.4f (%.5f)\n",
               hz(&md, 0), f_eb, hz(&md, 0) / f_eb, hz(&md, 1), f_eb2, hz(&md, 1) / f_eb2);
        FVT_REL(hz(&md, 0), f_eb, 0.001);
        FVT_REL(hz(&md, 1), f_eb2, 0.003);
        FVT_CHECK(it >= 0);
        if (it >= 0) {
            printf("torsion: mode %d %.4f Hz vs thin-strip St Venant %.4f (ratio %.4f)\n", it + 1, hz(&md, it),
                   f_t, hz(&md, it) / f_t);
            /* The clamped root also holds the warping (E Gamma, Gamma =
             * b^3 t^3 / 144): about +2.4 % here; measured 1.109 (4 x 20),
             * 1.055 (8 x 20), 1.033 (8 x 40), 1.033 (16 x 20). */
            FVT_CHECK(hz(&md, it) > f_t && hz(&md, it) < 1.05 * f_t);
        }
        /* Mass-normalised shapes: phi^T M phi = 1, phi_1^T M phi_2 = 0 with
         * our bilinear mass, up to the difference between it and ccx's
         * expanded-solid mass, which falls as h^2: the 4th bending mode
         * 0.959 on 8 x 20, 0.990 on 8 x 40; the first bending 1.0004, 1.0001. */
        for (int k = 0; k < md.n_modes; k++) {
            double mk = modal_mass(&p, p.m.xyz, shape(&md, k), shape(&md, k));
            printf("mode %d: phi^T M phi = %.6f (gen_mass %g)\n", k + 1, mk, md.gen_mass[k]);
            FVT_NEAR(mk, 1.0, k == 0 ? 5e-4 : 0.015);
            FVT_CHECK(md.gen_mass[k] == 1.0);
        }
        double m12 = modal_mass(&p, p.m.xyz, shape(&md, 0), shape(&md, 1));
        printf("phi_1^T M phi_2 = %.2e\n", m12);
        FVT_NEAR(m12, 0.0, 1e-3);
        /* Tip of the mass-normalised first mode: 2 / sqrt(total mass) for a
         * uniform cantilever (phi(L)^2 = 4 when integral phi^2 = L). */
        double mass = PLATE_RHO * PLATE_T * PLATE_SPAN * PLATE_CHORD;
        printf("tip w of mode 1 %.5f vs 2/sqrt(m) %.5f\n", fabs(tip_mean_w(&p, &md, 0)), 2.0 / sqrt(mass));
        FVT_REL(fabs(tip_mean_w(&p, &md, 0)), 2.0 / sqrt(mass), 0.005);
        for (int k = 1; k < md.n_modes; k++)
            FVT_CHECK(md.omega[k] >= md.omega[k - 1]);
        fv_modes_free(&md);
    }
    s.destroy(s.ctx);
    plate_free(&p);
}

/* Runs one hand-written deck (model data + the given steps) and reads the
 * modes: the deck pieces on their own. */
static int run_deck(const plate *p, const char *steps, const char *loads, int n_modes, fv_modes *md,
                    double *u_static)
{
    fv_error err;
    char dir[4096], path[4200];
    int rc = fvccx_job_create(NULL, dir, sizeof dir, &err);
    if (rc)
        return rc;
    snprintf(path, sizeof path, "%s/job.inp", dir);
    FILE *f = fopen(path, "w");
    rc = f ? fvccx_write_model_data(f, &p->c, &p->m, &err) : FV_ERR_IO;
    if (f) {
        fputs(steps, f);
        fclose(f);
    }
    snprintf(path, sizeof path, "%s/loads.inp", dir);
    f = fopen(path, "w");
    if (f) {
        fputs(loads, f);
        fclose(f);
    }
    if (!rc)
        rc = fvccx_run("ccx", dir, "job", 120.0, 1, NULL, &err);
    char *dat = NULL;
    snprintf(path, sizeof path, "%s/job.dat", dir);
    if (!rc)
        rc = fvccx_read_file(path, &dat, &err);
    if (!rc)
        rc = fvccx_parse_modes(dat, p->m.n_nodes, n_modes, md, u_static, &err);
    if (rc)
        fprintf(stderr, "run_deck: %s\n", err.msg);
    free(dat);
    fvccx_job_remove(dir, &err);
    return rc;
}

static char *step_text(int nlgeom, int perturbation, int n_modes)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    fv_error err;
    fvccx_write_step(f, nlgeom, 1.0, "loads.inp", &err);
    fvccx_write_frequency_step(f, n_modes, perturbation, &err);
    fclose(f);
    return buf;
}

/* Tip force 1 N split over the tip nodes, 10 x 2 plate, nu 0.33: our own
 * measurement of ccx 2.20 (regression values, not a reference): unloaded
 * 5.5756 Hz, NLGEOM + PERTURBATION 6.0179 Hz, linear static +
 * PERTURBATION 5.8108 Hz; without PERTURBATION the preload is ignored. */
static void test_tip_load_regression(void)
{
    plate p;
    FVT_CHECK(plate_build(&p, 2, 10, 0.33) == 0);
    char loads[512];
    int off = snprintf(loads, sizeof loads, "*CLOAD\n");
    for (int j = 0; j <= p.m.npc; j++)
        off += snprintf(loads + off, sizeof loads - (size_t)off, "%d, 3, %.17g\n",
                        fv_mesh_node(&p.m, p.m.nb, j) + 1, 1.0 / (p.m.npc + 1));
    fv_modes lin, nl, lst, ign;
    double *u = malloc(3 * (size_t)p.m.n_nodes * sizeof *u);
    char *s_nl = step_text(1, 1, 6), *s_lin = step_text(0, 1, 6), *s_ign = step_text(1, 0, 6);
    char none[256];
    fv_error err;
    FILE *f = fmemopen(none, sizeof none, "w");
    fvccx_write_frequency_step(f, 6, 0, &err);
    fclose(f);
    int ok = run_deck(&p, none, "", 6, &lin, NULL) == FV_OK;
    ok = ok && run_deck(&p, s_nl, loads, 6, &nl, u) == FV_OK;
    double w_tip = ok ? u[3 * fv_mesh_node(&p.m, p.m.nb, 1) + 2] : NAN;
    ok = ok && run_deck(&p, s_lin, loads, 6, &lst, NULL) == FV_OK;
    ok = ok && run_deck(&p, s_ign, loads, 6, &ign, NULL) == FV_OK;
    FVT_CHECK(ok);
    if (ok) {
        printf("10x2 nu=0.33, 1 N tip: [Hz] unloaded / NLGEOM+PERTURBATION / linear+PERTURBATION / no "
               "PERTURBATION\n");
        for (int k = 0; k < 6; k++)
            printf("  mode %d: %9.4f %9.4f %9.4f %9.4f\n", k + 1, hz(&lin, k), hz(&nl, k), hz(&lst, k),
                   hz(&ign, k));
        printf("  static tip w %.4f m\n", w_tip);
        FVT_REL(hz(&lin, 0), 5.5756, 2e-4);
        FVT_REL(hz(&nl, 0), 6.0179, 2e-4);
        FVT_REL(hz(&lst, 0), 5.8108, 2e-4);
        FVT_REL(w_tip, 0.0969, 0.01);
        /* The trap: without PERTURBATION the frequencies are the unloaded ones. */
        for (int k = 0; k < 6; k++)
            FVT_REL(hz(&ign, k), hz(&lin, k), 1e-5);
        /* The preload visibly counts (+7.9 % measured on mode 1). */
        FVT_CHECK(hz(&nl, 0) > 1.05 * hz(&lin, 0));
        fv_modes_free(&lin);
        fv_modes_free(&nl);
        fv_modes_free(&lst);
        fv_modes_free(&ign);
    }
    free(s_nl);
    free(s_lin);
    free(s_ign);
    free(u);
    plate_free(&p);
}

/* Through the solver: modes about the state of the last solve equal those
 * about the same loads given explicitly, the static state equals solve()'s
 * answer, the preload counts, and the shapes stay mass-normalised on the
 * deformed surface. */
static void test_solver_state(void)
{
    plate p;
    FVT_CHECK(plate_build(&p, 2, 10, 0.33) == 0);
    fv_structure_solver s;
    if (create(&p, &s)) {
        FVT_CHECK(0);
        plate_free(&p);
        return;
    }
    fv_error err;
    double *dps = malloc((size_t)p.m.n_panels * sizeof *dps);
    double *xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz);
    double *xyz_m = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz_m);
    for (int k = 0; k < p.m.n_panels; k++)
        dps[k] = 200.0; /* 2.8 N in all */
    fv_struct_loads L = {p.m.n_nodes, p.m.n_panels, p.m.xyz, NULL, dps, 1.0};
    fv_modes m0, m1, m2;
    int rc = fvccx_structure_modes(&s, NULL, 4, &m0, NULL, &err); /* before any solve: linear */
    FVT_CHECK(rc == FV_OK);
    FVT_CHECK(s.solve(s.ctx, &L, xyz, &err) == FV_OK);
    rc |= fvccx_structure_modes(&s, NULL, 4, &m1, xyz_m, &err);
    rc |= fvccx_structure_modes(&s, &L, 4, &m2, NULL, &err);
    if (rc)
        fprintf(stderr, "modes: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    if (rc == FV_OK) {
        double dmax = 0.0;
        for (int k = 0; k < 3 * p.m.n_nodes; k++)
            dmax = fmax(dmax, fabs(xyz_m[k] - xyz[k]));
        printf("dp 200 Pa, tip w %.4f m: f1 %.4f -> %.4f Hz, f2 %.4f -> %.4f Hz; static state vs solve() max "
               "|dx| %.1e m\n",
               plate_tip_w(&p, xyz), hz(&m0, 0), hz(&m1, 0), hz(&m0, 1), hz(&m1, 1), dmax);
        FVT_NEAR(dmax, 0.0, 1e-12);
        FVT_CHECK(hz(&m1, 0) > 1.03 * hz(&m0, 0));
        for (int k = 0; k < 4; k++)
            FVT_CHECK(m1.omega[k] == m2.omega[k]);
        FVT_REL(hz(&m0, 0), 5.5756, 2e-4);
        /* Coarse 2 x 10 mesh: the first mode only (see test_linear). */
        double mk = modal_mass(&p, xyz, shape(&m1, 0), shape(&m1, 0));
        printf("loaded mode 1: phi^T M(deformed) phi = %.6f\n", mk);
        FVT_NEAR(mk, 1.0, 5e-3);
        fvccx_stats st;
        FVT_CHECK(fvccx_structure_stats(&s, &st, &err) == FV_OK && st.mode_runs == 3 && st.runs == 1);
        fv_modes_free(&m0);
        fv_modes_free(&m1);
        fv_modes_free(&m2);
    }
    /* Bad requests name the field. */
    FVT_CHECK(fvccx_structure_modes(&s, NULL, 0, &m0, NULL, &err) == FV_ERR_INVALID && strstr(err.msg, "modes"));
    FVT_CHECK(fvccx_structure_modes(&s, NULL, FVCCX_MAX_MODES + 1, &m0, NULL, &err) == FV_ERR_INVALID);
    free(dps);
    free(xyz);
    free(xyz_m);
    s.destroy(s.ctx);
    /* Modes need a mass. */
    p.section.density = 0.0;
    if (create(&p, &s) == FV_OK) {
        FVT_CHECK(fvccx_structure_modes(&s, NULL, 2, &m0, NULL, &err) == FV_ERR_INVALID &&
                  strstr(err.msg, "density"));
        s.destroy(s.ctx);
    }
    plate_free(&p);
}

int main(void)
{
    test_linear();
    test_tip_load_regression();
    test_solver_state();
    return fvt_finish("test_ccx_modes");
}
