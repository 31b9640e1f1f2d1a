/* Modes of examples/goland.json through the case reader, the mesh and the
 * beam structure solver (fv_beam_structure_modes):
 * - the first flap-torsion modes against a Rayleigh-Ritz solution of the
 *   same continuous model (Euler-Bernoulli bending + St-Venant torsion,
 *   offset centre of mass, no rotary inertia) with NB cantilever bending
 *   modes and NT torsion modes sin((2j-1) pi y / 2L) as trial functions; the
 *   uncoupled closed forms (bending 1.8751^2 sqrt(EI/m)/L^2, torsion
 *   pi/2 sqrt(GJ/I)/L) bracket the coupled values as coupling must;
 * - the shapes on the aerodynamic nodes: the elastic-axis row carries the
 *   beam translation, every section moves rigidly ((s_p - s_q).(x_p - x_q)
 *   = 0), the root is still, at the undeformed and at a deformed state;
 * - mass normalisation through the case: gen_mass 1. */
#include "fvtest.h"

#include <flexvlm/beam.h>
#include <flexvlm/mesh.h>

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846
#define NB 5
#define NT 5

/* cantilever mode i: cosh - cos - s (sinh - sin) and its second derivative */
static const double BETA_L[NB] = {1.8751040687, 4.6940911330, 7.8547574382, 10.9955407349, 14.1371683910};

static void bend(int i, double y, double L, double *f, double *f2)
{
    double b = BETA_L[i] / L, x = b * y, bl = BETA_L[i];
    double s = (cosh(bl) + cos(bl)) / (sinh(bl) + sin(bl));
    *f = cosh(x) - cos(x) - s * (sinh(x) - sin(x));
    *f2 = b * b * (cosh(x) + cos(x) - s * (sinh(x) + sin(x)));
}

/* Ritz: unknowns (a_1..a_NB bending, b_1..b_NT twist), w = sum a phi, theta =
 * sum b psi; T = 1/2 int m (w' + x_a theta')^2 + (I_a - m x_a^2) theta'^2, i.e.
 * M_bb = m int phi phi, M_bt = m x_a int phi psi, M_tt = I_a int psi psi;
 * U = 1/2 int EI w''^2 + GJ theta'^2. The sign of x_a does not change the
 * frequencies. Composite Gauss quadrature, 400 x 4 points. */
static void ritz(double L, double m, double xa, double Ia, double EI, double GJ, double *omega)
{
    int n = NB + NT;
    double K[(NB + NT) * (NB + NT)] = {0}, M[(NB + NT) * (NB + NT)] = {0};
    static const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
    static const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
    int nint = 400;
    double h = L / nint;
    for (int s = 0; s < nint; s++)
        for (int g = 0; g < 4; g++) {
            double y = (s + 0.5) * h + 0.5 * h * gx[g], wq = 0.5 * h * gw[g];
            double f[NB + NT], d[NB + NT]; /* value and (2nd derivative | 1st derivative) */
            for (int i = 0; i < NB; i++)
                bend(i, y, L, &f[i], &d[i]);
            for (int j = 0; j < NT; j++) {
                double k = (2 * j + 1) * PI / (2 * L);
                f[NB + j] = sin(k * y);
                d[NB + j] = k * cos(k * y);
            }
            for (int i = 0; i < n; i++)
                for (int j = 0; j < n; j++) {
                    int bi = i < NB, bj = j < NB;
                    double mm = bi && bj ? m : (!bi && !bj ? Ia : m * xa);
                    double kk = bi && bj ? EI : (!bi && !bj ? GJ : 0.0);
                    M[j * n + i] += wq * mm * f[i] * f[j];
                    K[j * n + i] += wq * kk * d[i] * d[j];
                }
        }
    double w[NB + NT];
    lapack_int info = LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'N', 'U', n, K, n, M, n, w);
    FVT_CHECK(info == 0);
    for (int i = 0; i < n; i++)
        omega[i] = sqrt(w[i]);
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* Rigid sections, still root, axis row = beam translation; xyz = the
 * current aero nodes. Returns the largest violation relative to the mode's
 * largest displacement. */
static double link_error(const fv_structure_solver *s, const fv_mesh *m, const double *xyz, const fv_modes *md)
{
    fv_beam *b = fv_beam_structure_beam(s);
    int n = fv_beam_n_nodes(b);
    double *phi = malloc(sizeof(double) * 6 * n * md->n_modes), *om = malloc(sizeof(double) * md->n_modes);
    fv_error err;
    FVT_CHECK(fv_beam_modes(b, md->n_modes, om, phi, &err) == FV_OK);
    double worst = 0;
    for (int k = 0; k < md->n_modes; k++) {
        const double *sh = md->shape + 3 * (size_t)k * m->n_nodes;
        double smax = 0;
        for (int p = 0; p < 3 * m->n_nodes; p++)
            smax = fmax(smax, fabs(sh[p]));
        double e = 0;
        for (int i = 0; i <= m->nb; i++) {
            for (int j = 0; j <= m->npc; j++) {
                int p = fv_mesh_node(m, i, j);
                if (i == 0)
                    e = fmax(e, fabs(sh[3 * p]) + fabs(sh[3 * p + 1]) + fabs(sh[3 * p + 2]));
                if (j == m->ea_row) {
                    const double *u = phi + (size_t)k * 6 * n + 6 * fv_beam_structure_station_node(s, i);
                    for (int c = 0; c < 3; c++)
                        e = fmax(e, fabs(sh[3 * p + c] - u[c]));
                }
                for (int q = 0; q < j; q++) {
                    int r = fv_mesh_node(m, i, q);
                    double ds[3], dx[3];
                    for (int c = 0; c < 3; c++) {
                        ds[c] = sh[3 * p + c] - sh[3 * r + c];
                        dx[c] = xyz[3 * p + c] - xyz[3 * r + c];
                    }
                    e = fmax(e, fabs(dot3(ds, dx)) / sqrt(dot3(dx, dx)));
                }
            }
        }
        worst = fmax(worst, e / smax);
    }
    free(phi);
    free(om);
    return worst;
}

int main(void)
{
    char path[1024];
    fvt_source_path("examples/goland.json", path, sizeof path);
    fv_case c;
    fv_mesh m;
    fv_error err;
    fv_structure_solver s;
    int rc = fv_case_load_file(path, &c, &err);
    if (rc)
        printf("%s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    if (rc)
        return fvt_finish("test_goland_modes");
    FVT_CHECK(fv_mesh_build(&c, &m, &err) == FV_OK);
    FVT_CHECK(fv_beam_structure_create(&c, &m, NULL, &s, &err) == FV_OK);
    const fv_section *x = &c.structure.sections[0];
    double L = 6.096;
    double wb = BETA_L[0] * BETA_L[0] * sqrt(x->EI_flap / x->mass_per_length) / (L * L);
    double wt = PI / 2 * sqrt(x->GJ / x->torsional_inertia) / L;
    double rz[NB + NT];
    ritz(L, x->mass_per_length, x->mass_offset, x->torsional_inertia, x->EI_flap, x->GJ, rz);

    fv_modes md;
    rc = fv_beam_structure_modes(&s, 6, &md, &err);
    if (rc)
        printf("modes: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    if (!rc) {
        printf("Goland, %d beam elements: uncoupled bending %.4f, torsion %.4f rad/s\n", c.structure.elements, wb, wt);
        for (int k = 0; k < 3; k++)
            printf("  mode %d: beam %.4f rad/s (%.4f Hz), Ritz %dx%d %.4f rad/s, difference %+.2e, gen_mass %g\n",
                   k + 1, md.omega[k], md.omega[k] / (2 * PI), NB, NT, rz[k], md.omega[k] / rz[k] - 1,
                   md.gen_mass[k]);
        /* both are upper bounds; the beam's O(h^2) twist error dominates at
         * 40 elements (measured 4.7e-6, 6.0e-5, 4.2e-4) */
        static const double tol[3] = {1e-4, 2e-4, 1e-3};
        for (int k = 0; k < 3; k++) {
            FVT_REL(md.omega[k], rz[k], tol[k]);
            FVT_NEAR(md.gen_mass[k], 1.0, 0);
        }
        /* coupling separates the uncoupled pair */
        FVT_CHECK(md.omega[0] < wb && md.omega[1] > wt);
        double e0 = link_error(&s, &m, m.xyz, &md);
        printf("  rigid link on the undeformed wing: worst violation %.2e\n", e0);
        FVT_CHECK(e0 < 1e-12);
        fv_modes_free(&md);
    }

    /* deformed by a tip couple and force: modes about it, link still rigid */
    fv_beam *b = fv_beam_structure_beam(&s);
    int n = fv_beam_n_nodes(b);
    double *bf = calloc(3 * (size_t)n, sizeof(double)), *bm = calloc(3 * (size_t)n, sizeof(double));
    double *xyz = malloc(sizeof(double) * 3 * m.n_nodes);
    bf[3 * (n - 1) + 2] = 2e5;
    bm[3 * (n - 1) + 1] = 1e5;
    FVT_CHECK(fv_beam_structure_solve_extra(&s, NULL, bf, bm, xyz, &err) == FV_OK);
    double u[3];
    fv_beam_structure_tip_displacement(&s, u);
    rc = fv_beam_structure_modes(&s, 6, &md, &err);
    FVT_CHECK(rc == FV_OK);
    if (!rc) {
        double e1 = link_error(&s, &m, xyz, &md);
        printf("  deformed (tip w %.3f m): omega %.4f %.4f %.4f rad/s, rigid link worst violation %.2e\n", u[2],
               md.omega[0], md.omega[1], md.omega[2], e1);
        FVT_CHECK(e1 < 1e-12);
        fv_modes_free(&md);
    }
    /* n_modes beyond the dof */
    int nd = fv_beam_n_dof(b);
    rc = fv_beam_structure_modes(&s, nd + 1, &md, &err);
    printf("  %d modes: %s\n", nd + 1, err.msg);
    FVT_CHECK(rc == FV_ERR_INVALID && strstr(err.msg, "n_modes"));
    free(bf);
    free(bm);
    free(xyz);
    s.destroy(s.ctx);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return fvt_finish("test_goland_modes");
}
