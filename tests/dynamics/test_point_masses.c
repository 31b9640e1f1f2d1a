/* Point masses and point loads of the case on the beam structure solver:
 * - a point load off the elastic axis: the beam-node loads it amounts to in
 *   the deformed shape keep its force and its moment about the origin
 *   (1e-12), it ramps with loads->ramp, and the small-load tip deflection and
 *   twist match P L^3 / 3 EI and P a L / GJ (1e-3, the linear limit);
 * - a point mass with gravity: total weight (m L + M) g and its moment;
 * - a point mass in the modes: a heavy tip mass on the Goland beam lowers
 *   the first frequency towards the massless-beam value sqrt(3 EI / L^3 / M)
 *   corrected by Rayleigh's 33/140 m L (1 %; measured -8e-5). */
#include "fvtest.h"

#include <flexvlm/beam.h>
#include <flexvlm/mesh.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    fv_case c;
    fv_mesh m;
    fv_structure_solver s;
    double *xyz, *zero;
} rig;

static int open_rig(rig *r, const fv_point_mass *pm, const fv_point_load *pl, double gravity)
{
    char path[1024];
    fv_error err;
    memset(r, 0, sizeof *r);
    fvt_source_path("examples/goland.json", path, sizeof path);
    if (fv_case_load_file(path, &r->c, &err) || fv_mesh_build(&r->c, &r->m, &err)) {
        printf("%s\n", err.msg);
        return -1;
    }
    if (pm) {
        r->c.structure.n_point_masses = 1;
        r->c.structure.point_masses = malloc(sizeof *pm);
        *r->c.structure.point_masses = *pm;
    }
    if (pl) {
        r->c.structure.n_point_loads = 1;
        r->c.structure.point_loads = malloc(sizeof *pl);
        *r->c.structure.point_loads = *pl;
    }
    r->c.structure.gravity = gravity;
    if (fv_case_validate(&r->c, &err) || fv_beam_structure_create(&r->c, &r->m, NULL, &r->s, &err)) {
        printf("%s\n", err.msg);
        return -1;
    }
    r->xyz = malloc(sizeof(double) * 3 * r->m.n_nodes);
    r->zero = calloc(3 * (size_t)r->m.n_nodes, sizeof(double));
    return 0;
}

static void close_rig(rig *r)
{
    if (r->s.destroy)
        r->s.destroy(r->s.ctx);
    fv_mesh_free(&r->m);
    fv_case_free(&r->c);
    free(r->xyz);
    free(r->zero);
}

/* resultant force and moment about the origin of beam-node loads */
static void resultant(const fv_structure_solver *s, const double *f, const double *mo, double F[3], double M[3])
{
    fv_beam *b = fv_beam_structure_beam(s);
    F[0] = F[1] = F[2] = M[0] = M[1] = M[2] = 0;
    for (int k = 0; k < fv_beam_n_nodes(b); k++) {
        double x[3], u[3];
        fv_beam_node_position(b, k, x);
        fv_beam_node_displacement(b, k, u);
        for (int i = 0; i < 3; i++) {
            x[i] += u[i];
            F[i] += f[3 * k + i];
            M[i] += mo[3 * k + i];
        }
        M[0] += x[1] * f[3 * k + 2] - x[2] * f[3 * k + 1];
        M[1] += x[2] * f[3 * k] - x[0] * f[3 * k + 2];
        M[2] += x[0] * f[3 * k + 1] - x[1] * f[3 * k];
    }
}

static void point_load(void)
{
    double L = 6.096, a = 0.5, P = 2000.0;
    fv_point_load pl = {.position = {0.603504 + a, L, 0.0}, .force = {0, 0, P}};
    rig r;
    if (open_rig(&r, NULL, &pl, 0.0)) {
        FVT_CHECK(0);
        close_rig(&r);
        return;
    }
    fv_struct_loads ld = {.n_nodes = r.m.n_nodes, .xyz = r.m.xyz, .node_force = r.zero, .ramp = 0.5};
    fv_error err;
    FVT_CHECK(r.s.solve(r.s.ctx, &ld, r.xyz, &err) == FV_OK);
    fv_beam *b = fv_beam_structure_beam(&r.s);
    int n = fv_beam_n_nodes(b);
    double u[3], th[3];
    fv_beam_node_displacement(b, n - 1, u);
    fv_beam_node_rotation(b, n - 1, th);
    const fv_section *x = &r.c.structure.sections[0];
    double w = 0.5 * P * L * L * L / (3 * x->EI_flap), tw = 0.5 * P * a * L / x->GJ;
    printf("point load at half ramp: tip w %.6e (PL^3/3EI %.6e), twist %.6e (P a L/GJ %.6e)\n", u[2], w, th[1], tw);
    FVT_REL(u[2], w, 1e-3);
    FVT_REL(fabs(th[1]), tw, 1e-3);
    /* the loads in the deformed shape at full ramp */
    ld.ramp = 1.0;
    FVT_CHECK(r.s.solve(r.s.ctx, &ld, r.xyz, &err) == FV_OK);
    double *f = malloc(sizeof(double) * 3 * n), *mo = malloc(sizeof(double) * 3 * n), F[3], M[3];
    FVT_CHECK(fv_beam_structure_nodal_loads(&r.s, &ld, f, mo, &err) == FV_OK);
    resultant(&r.s, f, mo, F, M);
    /* where the loaded point is now: x_tip + u + R a */
    double p[3], arm[3] = {a, 0, 0};
    fv_beam_point_position(b, n - 1, arm, p);
    double Mw[3] = {p[1] * P, -p[0] * P, 0};
    printf("point load resultant: F %.12g %.12g %.12g, M %.12g %.12g %.12g (want %.12g %.12g 0)\n", F[0], F[1], F[2],
           M[0], M[1], M[2], Mw[0], Mw[1]);
    FVT_NEAR(F[0], 0, 1e-12 * P);
    FVT_NEAR(F[2], P, 1e-12 * P);
    for (int i = 0; i < 3; i++)
        FVT_NEAR(M[i], Mw[i], 1e-11 * P * L);
    free(f);
    free(mo);
    close_rig(&r);
}

static void point_mass_weight(void)
{
    double L = 6.096, Mp = 150.0, g = 9.81;
    fv_point_mass pm = {.position = {0.603504 + 0.3, L - 0.1, 0.05}, .mass = Mp, .inertia = {1, 2, 3}};
    rig r;
    if (open_rig(&r, &pm, NULL, g)) {
        FVT_CHECK(0);
        close_rig(&r);
        return;
    }
    fv_struct_loads ld = {.n_nodes = r.m.n_nodes, .xyz = r.m.xyz, .node_force = r.zero, .ramp = 1.0};
    fv_error err;
    FVT_CHECK(r.s.solve(r.s.ctx, &ld, r.xyz, &err) == FV_OK);
    fv_beam *b = fv_beam_structure_beam(&r.s);
    int n = fv_beam_n_nodes(b);
    double *f = malloc(sizeof(double) * 3 * n), *mo = malloc(sizeof(double) * 3 * n), F[3], M[3];
    FVT_CHECK(fv_beam_structure_nodal_loads(&r.s, &ld, f, mo, &err) == FV_OK);
    resultant(&r.s, f, mo, F, M);
    double m = r.c.structure.sections[0].mass_per_length, W = (m * L + Mp) * g;
    printf("weight with a %.0f kg point mass: %.9g N (want %.9g)\n", Mp, -F[2], W);
    FVT_REL(-F[2], W, 1e-12);
    close_rig(&r);
    free(f);
    free(mo);
}

static void point_mass_modes(void)
{
    double L = 6.096, Mp = 2000.0;
    fv_point_mass pm = {.position = {0.603504, L, 0.0}, .mass = Mp, .inertia = {0, 0, 0}};
    rig r;
    if (open_rig(&r, &pm, NULL, 0.0)) {
        FVT_CHECK(0);
        close_rig(&r);
        return;
    }
    fv_modes md;
    fv_error err;
    FVT_CHECK(fv_beam_structure_modes(&r.s, 2, &md, &err) == FV_OK);
    const fv_section *x = &r.c.structure.sections[0];
    /* Rayleigh with the static tip-load shape: k = 3 EI / L^3, mass M + 33/140 m L;
     * the c.g. offset of the beam mass couples a little twist in (lower) */
    double k = 3 * x->EI_flap / (L * L * L), want = sqrt(k / (Mp + 33.0 / 140 * x->mass_per_length * L));
    printf("tip mass %.0f kg: omega1 %.4f rad/s, Rayleigh %.4f (%+.2e)\n", Mp, md.omega[0], want,
           md.omega[0] / want - 1);
    FVT_REL(md.omega[0], want, 1e-2);
    FVT_CHECK(md.omega[0] < want);
    fv_modes_free(&md);
    close_rig(&r);
}

int main(void)
{
    point_load();
    point_mass_weight();
    point_mass_modes();
    return fvt_finish("test_point_masses");
}
