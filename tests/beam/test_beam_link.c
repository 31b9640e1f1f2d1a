/* The beam as a structure solver on an aerodynamic mesh: the rigid link of
 * the aero nodes to the beam sections. Checks that the transfer of forces is
 * exactly conservative in the deformed shape (total force and moment about an
 * arbitrary point), that sections stay rigid and the root clamped, that the
 * displacement map is the finite rotation (a wing twisted by a large couple
 * against the closed-form equilibrium GJ theta / L = c F cos theta), the
 * gravity resultant of the offset mass, the elastic-axis-row variant, the
 * warm start, and that a very stiff beam returns the undeformed mesh; the
 * conservation also for a beam with fewer elements than strips (aero nodes
 * between beam nodes carried by two of them). */
#include "fvtest.h"

#include <flexvlm/beam.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NB 6
#define NPC 4
#define NN ((NB + 1) * (NPC + 1))

typedef struct {
    fv_case c;
    fv_region reg[2];
    fv_section sec[2];
    fv_mesh m;
    double xyz[3 * NN];
    int root[NPC + 1], strip[NB];
} wing;

/* swept, dihedral, tapered and twisted unless plain */
static void make_wing(wing *w, int plain, int ea_row)
{
    memset(w, 0, sizeof *w);
    for (int i = 0; i <= NB; i++) {
        double y = 0.1 * i, c = plain ? 0.2 : 0.2 - 0.01 * i;
        double le[3] = {plain ? 0 : 0.05 * y, y, plain ? 0 : 0.02 * y};
        double te[3] = {le[0] + c, y, le[2] - (plain ? 0 : 0.005 * i)};
        for (int j = 0; j <= NPC; j++)
            for (int k = 0; k < 3; k++)
                w->xyz[3 * (i + j * (NB + 1)) + k] = le[k] + (double)j / NPC * (te[k] - le[k]);
    }
    for (int j = 0; j <= NPC; j++)
        w->root[j] = j * (NB + 1);
    for (int i = 0; i < NB; i++)
        w->strip[i] = i < NB / 2 ? 0 : 1;
    w->m = (fv_mesh){.nb = NB, .npc = NPC, .n_nodes = NN, .n_panels = NB * NPC, .xyz = w->xyz,
                     .n_root = NPC + 1, .root_nodes = w->root, .strip_region = w->strip, .ea_row = ea_row};
    fv_section a = {.EA = 2e7, .GJ = 40.0, .EI_flap = 60.0, .EI_chord = 3000.0, .mass_per_length = 0.8,
                    .mass_offset = 0.02};
    w->sec[0] = a;
    a.GJ = 25.0;
    a.EI_flap = 35.0;
    a.mass_per_length = 0.5;
    w->sec[1] = a;
    w->c.n_regions = 2;
    w->c.regions = w->reg;
    w->c.n_chord = NPC;
    w->c.has_structure = 1;
    w->c.structure = (fv_structure){.model = FV_STRUCT_BEAM, .elements = 2 * NB, .axis_chord_fraction = 0.3,
                                    .gravity = 0.0, .sections = w->sec};
}

static double dist(const double *a, const double *b)
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* elements 2 NB: every strip split in two; 4 (< NB): beam nodes at stations
 * 0, 2, 3, 5, 6 (two elements on each region's three strips), the aero nodes
 * of stations 1 and 4 carried by the two neighbouring beam nodes. */
static void conservation_and_rigidity(int elements)
{
    wing w;
    make_wing(&w, 0, -1);
    w.c.structure.elements = elements;
    const int coarse = elements < NB;
    fv_structure_solver s;
    fv_error err;
    int rc = fv_beam_structure_create(&w.c, &w.m, NULL, &s, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc) {
        printf("create: %s\n", err.msg);
        return;
    }
    FVT_CHECK(strcmp(s.name, "beam") == 0);
    if (coarse) {
        static const int node_of[NB + 1] = {0, -1, 1, 2, -1, 3, 4};
        for (int i = 0; i <= NB; i++)
            FVT_CHECK(fv_beam_structure_station_node(&s, i) == node_of[i]);
        FVT_CHECK(fv_beam_n_nodes(fv_beam_structure_beam(&s)) == 5);
    } else
        FVT_CHECK(fv_beam_structure_station_node(&s, NB) == 2 * NB); /* elements 12 on 6 strips: factor 2 */
    double f[3 * NN], out[3 * NN];
    unsigned seed = 12345;
    for (int p = 0; p < 3 * NN; p++) {
        seed = seed * 1103515245u + 12345u;
        double r = ((seed >> 8) & 0xffff) / 65535.0 - 0.5;
        f[p] = (p % 3 == 2 ? 6.0 + 4.0 * r : 2.0 * r); /* lift-like plus scatter */
    }
    fv_struct_loads l = {.n_nodes = NN, .n_panels = NB * NPC, .xyz = w.xyz, .node_force = f, .ramp = 1.0};
    rc = s.solve(s.ctx, &l, out, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc)
        printf("solve: %s\n", err.msg);
    double tip[3], rot[3];
    fv_beam_structure_tip_displacement(&s, tip);
    fv_beam *b = fv_beam_structure_beam(&s);
    fv_beam_node_rotation(b, fv_beam_n_nodes(b) - 1, rot);
    printf("link: tip displacement %.4f %.4f %.4f m, tip rotation %.4f %.4f %.4f rad\n", tip[0], tip[1], tip[2],
           rot[0], rot[1], rot[2]);
    FVT_CHECK(tip[2] > 0.05 && fabs(rot[1]) > 0.05); /* a large, twisted deformation */
    for (int j = 0; j <= NPC; j++)
        for (int k = 0; k < 3; k++)
            FVT_CHECK(out[3 * w.root[j] + k] == w.xyz[3 * w.root[j] + k]);
    /* rigid sections: distances within each station preserved (between
     * beam nodes, up to the element's own deformation) */
    double worst = 0, worst_between = 0;
    for (int i = 0; i <= NB; i++)
        for (int j1 = 0; j1 <= NPC; j1++)
            for (int j2 = j1 + 1; j2 <= NPC; j2++) {
                int p = i + j1 * (NB + 1), q = i + j2 * (NB + 1);
                double d = fabs(dist(&out[3 * p], &out[3 * q]) - dist(&w.xyz[3 * p], &w.xyz[3 * q]));
                if (fv_beam_structure_station_node(&s, i) >= 0)
                    worst = fmax(worst, d);
                else
                    worst_between = fmax(worst_between, d);
            }
    printf("link (%d elements): worst change of an in-section distance %.2e m at beam nodes, %.2e m between\n",
           elements, worst, worst_between);
    FVT_CHECK(worst < 1e-13);
    FVT_CHECK(worst_between < 1e-3 * tip[2]);
    /* force and moment about an arbitrary point, aero nodes vs beam nodes */
    int nbn = fv_beam_n_nodes(b);
    double *F = malloc(sizeof(double) * 3 * nbn), *M = malloc(sizeof(double) * 3 * nbn);
    FVT_CHECK(fv_beam_structure_nodal_loads(&s, &l, F, M, &err) == FV_OK);
    double P[3] = {0.37, -1.2, 2.5}, fa[3] = {0}, ma[3] = {0}, fb[3] = {0}, mb[3] = {0}, zero[3] = {0};
    for (int p = 0; p < NN; p++) {
        double a[3] = {out[3 * p] - P[0], out[3 * p + 1] - P[1], out[3 * p + 2] - P[2]};
        for (int k = 0; k < 3; k++)
            fa[k] += f[3 * p + k];
        fvt_cross_acc(a, &f[3 * p], ma);
    }
    for (int k = 0; k < nbn; k++) {
        double x[3];
        fv_beam_point_position(b, k, zero, x);
        double a[3] = {x[0] - P[0], x[1] - P[1], x[2] - P[2]};
        for (int i = 0; i < 3; i++) {
            fb[i] += F[3 * k + i];
            mb[i] += M[3 * k + i];
        }
        fvt_cross_acc(a, &F[3 * k], mb);
    }
    for (int i = 0; i < 3; i++) {
        FVT_NEAR(fb[i], fa[i], 1e-12 * (1 + fabs(fa[i])));
        FVT_NEAR(mb[i], ma[i], 1e-12 * (1 + fabs(ma[i])));
    }
    printf("link: total moment about P aero %.12f %.12f %.12f, beam %.12f %.12f %.12f\n", ma[0], ma[1], ma[2],
           mb[0], mb[1], mb[2]);
    /* warm start on unchanged loads: no iteration, same shape */
    double again[3 * NN];
    FVT_CHECK(s.solve(s.ctx, &l, again, &err) == FV_OK);
    FVT_CHECK(fv_beam_last_report(b)->iterations <= 1);
    for (int p = 0; p < 3 * NN; p++)
        FVT_NEAR(again[p], out[p], 1e-12);
    free(F);
    free(M);
    s.destroy(s.ctx);
}

/* A couple F at the leading edge, -F at the trailing edge of the tip, both
 * along z, on a plain wing: a pure torque c F cos(theta) about y once the
 * section has twisted by theta, so GJ theta / L = c F cos(theta). */
static void finite_rotation(void)
{
    wing w;
    make_wing(&w, 1, -1);
    w.sec[1] = w.sec[0];
    fv_structure_solver s;
    fv_error err;
    if (fv_beam_structure_create(&w.c, &w.m, NULL, &s, &err)) {
        printf("create: %s\n", err.msg);
        FVT_CHECK(0);
        return;
    }
    double L = 0.1 * NB, c = 0.2, GJ = w.sec[0].GJ, Fz = 1.2 * GJ / (L * c);
    double f[3 * NN] = {0}, out[3 * NN];
    f[3 * (NB + 0 * (NB + 1)) + 2] = Fz;
    f[3 * (NB + NPC * (NB + 1)) + 2] = -Fz;
    fv_struct_loads l = {.n_nodes = NN, .node_force = f, .ramp = 1.0};
    FVT_CHECK(s.solve(s.ctx, &l, out, &err) == FV_OK);
    double th = 1.0;
    for (int it = 0; it < 50; it++) /* theta = 1.2 cos theta */
        th -= (th - 1.2 * cos(th)) / (1 + 1.2 * sin(th));
    fv_beam *b = fv_beam_structure_beam(&s);
    double r[3], u[3];
    fv_beam_node_rotation(b, fv_beam_n_nodes(b) - 1, r);
    fv_beam_structure_tip_displacement(&s, u);
    printf("finite twist: theta %.9f closed form %.9f (linear link would give %.3f)\n", r[1], th, 1.2);
    FVT_NEAR(r[1], th, 1e-7);
    FVT_NEAR(r[0], 0, 1e-9);
    FVT_NEAR(r[2], 0, 1e-9);
    FVT_NEAR(sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), 0, 1e-9);
    /* the tip leading edge sits at the axis + R_y(theta) arm, arm = (-0.3 c, 0, 0) */
    int le = NB;
    double axis_x = 0.3 * c, arm = -0.3 * c;
    FVT_NEAR(out[3 * le], axis_x + arm * cos(th), 1e-9);
    FVT_NEAR(out[3 * le + 2], -arm * sin(th), 1e-9);
    FVT_NEAR(out[3 * le + 1], w.xyz[3 * le + 1], 1e-9);
    s.destroy(s.ctx);
}

/* Gravity: weight g sum m l, at the offset mass line, in the undeformed shape;
 * and an elastic-axis row: the beam nodes are the mesh nodes of that row. */
static void gravity_and_ea_row(void)
{
    wing w;
    make_wing(&w, 0, 2);
    w.c.structure.gravity = 9.81;
    w.c.structure.elements = 0; /* one element per strip */
    fv_structure_solver s;
    fv_error err;
    if (fv_beam_structure_create(&w.c, &w.m, NULL, &s, &err)) {
        printf("create: %s\n", err.msg);
        FVT_CHECK(0);
        return;
    }
    FVT_CHECK(fv_beam_structure_station_node(&s, NB) == NB);
    double f[3 * NN] = {0}, out[3 * NN];
    fv_beam *b = fv_beam_structure_beam(&s);
    fv_struct_loads l = {.n_nodes = NN, .node_force = f, .ramp = 0.5};
    double F[3 * (NB + 1)], M[3 * (NB + 1)];
    FVT_CHECK(fv_beam_structure_nodal_loads(&s, &l, F, M, &err) == FV_OK);
    /* closed form: each straight element's weight at its mid-point + offset
     * along its chord direction (made normal to the element) */
    double W = 0, Wm[3] = {0}, fz = 0, mb[3] = {0}, zero[3] = {0};
    for (int i = 0; i < NB; i++) {
        const double *a = &w.xyz[3 * (i + 2 * (NB + 1))], *bb = &w.xyz[3 * (i + 1 + 2 * (NB + 1))];
        double d[3], ch[3], len = dist(a, bb);
        for (int k = 0; k < 3; k++) {
            d[k] = (bb[k] - a[k]) / len;
            ch[k] = w.xyz[3 * (i + NPC * (NB + 1)) + k] - w.xyz[3 * i + k] +
                    w.xyz[3 * (i + 1 + NPC * (NB + 1)) + k] - w.xyz[3 * (i + 1) + k];
        }
        double dc = ch[0] * d[0] + ch[1] * d[1] + ch[2] * d[2], nc = 0;
        for (int k = 0; k < 3; k++)
            ch[k] -= dc * d[k];
        nc = sqrt(ch[0] * ch[0] + ch[1] * ch[1] + ch[2] * ch[2]);
        const fv_section *x = &w.sec[w.strip[i]];
        double wt = 9.81 * 0.5 * x->mass_per_length * len, pt[3], g[3] = {0, 0, -wt};
        for (int k = 0; k < 3; k++)
            pt[k] = 0.5 * (a[k] + bb[k]) + x->mass_offset * ch[k] / nc;
        W += wt;
        fvt_cross_acc(pt, g, Wm);
    }
    for (int k = 0; k <= NB; k++) {
        double x[3];
        fv_beam_point_position(b, k, zero, x);
        FVT_NEAR(x[1], w.xyz[3 * (k + 2 * (NB + 1)) + 1], 1e-15);
        fz += F[3 * k + 2];
        for (int i = 0; i < 3; i++)
            mb[i] += M[3 * k + i];
        fvt_cross_acc(x, &F[3 * k], mb);
    }
    printf("gravity: weight %.12f (closed form %.12f), moment %.9f %.9f %.9f (%.9f %.9f %.9f)\n", -fz, W, mb[0],
           mb[1], mb[2], Wm[0], Wm[1], Wm[2]);
    FVT_NEAR(-fz, W, 1e-12);
    for (int i = 0; i < 3; i++)
        FVT_NEAR(mb[i], Wm[i], 1e-12);
    FVT_CHECK(s.solve(s.ctx, &l, out, &err) == FV_OK);
    double u[3];
    fv_beam_structure_tip_displacement(&s, u);
    int tip = NB + 2 * (NB + 1);
    for (int k = 0; k < 3; k++)
        FVT_NEAR(out[3 * tip + k] - w.xyz[3 * tip + k], u[k], 1e-14);
    printf("gravity: tip displacement %.6e %.6e %.6e m\n", u[0], u[1], u[2]);
    FVT_CHECK(u[2] < 0);
    s.destroy(s.ctx);
}

static void stiff_limit(void)
{
    wing w;
    make_wing(&w, 0, -1);
    fv_section k = {.EA = 1e15, .GJ = 1e13, .EI_flap = 1e13, .EI_chord = 1e13};
    w.sec[0] = w.sec[1] = k;
    fv_structure_solver s;
    fv_error err;
    if (fv_beam_structure_create(&w.c, &w.m, NULL, &s, &err)) {
        FVT_CHECK(0);
        return;
    }
    double f[3 * NN], out[3 * NN], worst = 0;
    for (int p = 0; p < 3 * NN; p++)
        f[p] = (p % 3 == 2) ? 10.0 : 1.0;
    fv_struct_loads l = {.n_nodes = NN, .node_force = f, .ramp = 1.0};
    FVT_CHECK(s.solve(s.ctx, &l, out, &err) == FV_OK);
    for (int p = 0; p < 3 * NN; p++)
        worst = fmax(worst, fabs(out[p] - w.xyz[p]));
    printf("stiff wing: largest node displacement %.2e m\n", worst);
    FVT_CHECK(worst < 1e-10);
    /* wrong sizes are refused, naming the field */
    l.n_nodes = NN - 1;
    FVT_CHECK(s.solve(s.ctx, &l, out, &err) == FV_ERR_INVALID && strstr(err.msg, "node_force"));
    s.destroy(s.ctx);
    w.c.structure.model = FV_STRUCT_CALCULIX;
    FVT_CHECK(fv_beam_structure_create(&w.c, &w.m, NULL, &s, &err) == FV_ERR_INVALID);
}

int main(void)
{
    conservation_and_rigidity(2 * NB);
    conservation_and_rigidity(4);
    finite_rotation();
    gravity_and_ea_row();
    stiff_limit();
    return fvt_finish("beam link");
}
