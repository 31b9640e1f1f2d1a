/* A beam with fewer elements than aerodynamic strips (structure.elements <
 * nb): beam nodes at every k-th station, the aero nodes between them carried
 * by their two neighbours. On a 48-strip wing under a lift-like load with a
 * leading-edge bias (bending and twist, tip deflection ~0.1 of the span),
 * the coarse beams converge to the beam with a node at every station at the
 * second order of the element length (error ratio ~4 per halving), for the
 * deformed aero nodes and for the first bending mode's shape on the aero
 * nodes; the first bending frequency is the closed form of the uniform
 * cantilever to 1e-5 for every beam; the total force and moment are those
 * of the aero forces for every beam; the own weight as section items is
 * spread over the strips as the one-node-per-station beam has it. */
#include "fvtest.h"

#include <flexvlm/beam.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NB 48
#define NPC 2
#define NN ((NB + 1) * (NPC + 1))
#define SPAN 16.0

typedef struct {
    fv_case c;
    fv_region reg;
    fv_section sec;
    fv_mesh m;
    double xyz[3 * NN];
    int root[NPC + 1], strip[NB];
} wing;

static void make_wing(wing *w, int elements)
{
    memset(w, 0, sizeof *w);
    for (int i = 0; i <= NB; i++)
        for (int j = 0; j <= NPC; j++) {
            double *x = &w->xyz[3 * (i + j * (NB + 1))];
            x[0] = (double)j / NPC;
            x[1] = SPAN * i / NB;
            x[2] = 0.0;
        }
    for (int j = 0; j <= NPC; j++)
        w->root[j] = j * (NB + 1);
    w->m = (fv_mesh){.nb = NB, .npc = NPC, .n_nodes = NN, .n_panels = NB * NPC, .xyz = w->xyz,
                     .n_root = NPC + 1, .root_nodes = w->root, .strip_region = w->strip, .ea_row = -1};
    /* the Patil-Hodges-Cesnik HALE wing's section */
    w->sec = (fv_section){.EA = 1e8, .GJ = 1e4, .EI_flap = 2e4, .EI_chord = 4e6, .mass_per_length = 0.75,
                          .torsional_inertia = 0.1};
    w->c.n_regions = 1;
    w->c.regions = &w->reg;
    w->c.n_chord = NPC;
    w->c.has_structure = 1;
    w->c.structure = (fv_structure){.model = FV_STRUCT_BEAM, .elements = elements, .axis_chord_fraction = 0.5,
                                    .sections = &w->sec};
}

typedef struct {
    int ok;
    double out[3 * NN]; /* deformed aero nodes */
    double omega1;      /* first (flap bending) frequency, unloaded */
    double shape1[3 * NN];
    double force[3], moment[3]; /* beam nodal loads, about the origin */
} run_result;

/* 2 N/m of lift, 80 % of it at the leading edge */
static void lift(double *f)
{
    memset(f, 0, sizeof(double) * 3 * NN);
    static const double share[NPC + 1] = {0.8, 0.2, 0.0};
    for (int i = 1; i <= NB; i++) {
        double dy = SPAN / NB * (i == NB ? 0.5 : 1.0);
        for (int j = 0; j <= NPC; j++)
            f[3 * (i + j * (NB + 1)) + 2] = 2.0 * dy * share[j];
    }
}

static run_result run(int elements)
{
    run_result r;
    memset(&r, 0, sizeof r);
    wing *w = malloc(sizeof *w);
    make_wing(w, elements);
    fv_structure_solver s;
    fv_error err;
    if (fv_beam_structure_create(&w->c, &w->m, NULL, &s, &err)) {
        printf("%d elements: %s\n", elements, err.msg);
        free(w);
        return r;
    }
    fv_beam *b = fv_beam_structure_beam(&s);
    int nbn = fv_beam_n_nodes(b);
    double f[3 * NN];
    lift(f);
    fv_struct_loads l = {.n_nodes = NN, .node_force = f, .ramp = 1.0};
    fv_modes md;
    memset(&md, 0, sizeof md);
    double *F = malloc(sizeof(double) * 3 * nbn), *M = malloc(sizeof(double) * 3 * nbn);
    /* the linear modes (before any solve), then the loaded shape */
    if (!fv_beam_structure_modes(&s, 1, &md, &err) && !s.solve(s.ctx, &l, r.out, &err) &&
        !fv_beam_structure_nodal_loads(&s, &l, F, M, &err)) {
        r.ok = 1;
        r.omega1 = md.omega[0];
        /* the sign of a mode is arbitrary: tip up */
        double sg = md.shape[3 * NB + 2] < 0 ? -1.0 : 1.0;
        for (int p = 0; p < 3 * NN; p++)
            r.shape1[p] = sg * md.shape[p];
        const double zero[3] = {0};
        for (int k = 0; k < nbn; k++) {
            double x[3];
            fv_beam_point_position(b, k, zero, x);
            for (int i = 0; i < 3; i++) {
                r.force[i] += F[3 * k + i];
                r.moment[i] += M[3 * k + i];
            }
            fvt_cross_acc(x, &F[3 * k], r.moment);
        }
    } else
        printf("%d elements: %s\n", elements, err.msg);
    fv_modes_free(&md);
    free(F);
    free(M);
    s.destroy(s.ctx);
    free(w);
    return r;
}

static double max_diff(const double *a, const double *b)
{
    double d = 0;
    for (int p = 0; p < 3 * NN; p++)
        d = fmax(d, fabs(a[p] - b[p]));
    return d;
}

/* Own weight as section items, undeformed: a coarse beam's element weights
 * spread over their strips are the fine beam's per-strip weights. */
static void weight_items(void)
{
    fv_section_item it[2][NB];
    int n[2] = {0, 0};
    const int elements[2] = {NB, 6};
    for (int k = 0; k < 2; k++) {
        wing *w = malloc(sizeof *w);
        make_wing(w, elements[k]);
        w->c.structure.gravity = 9.81;
        fv_structure_solver s;
        fv_error err;
        int rc = fv_beam_structure_create(&w->c, &w->m, NULL, &s, &err);
        FVT_CHECK(rc == FV_OK);
        if (rc == FV_OK) {
            FVT_CHECK(s.section_items(s.ctx, &w->c, &w->m, NULL, 1.0, NULL, 0, &n[k], &err) == FV_OK);
            FVT_CHECK(n[k] == NB);
            if (n[k] == NB)
                FVT_CHECK(s.section_items(s.ctx, &w->c, &w->m, NULL, 1.0, it[k], NB, &n[k], &err) == FV_OK);
            s.destroy(s.ctx);
        }
        free(w);
    }
    double worst_f = 0, worst_x = 0, total = 0;
    for (int i = 0; i < NB && n[0] == NB && n[1] == NB; i++) {
        FVT_CHECK(it[0][i].station == i + 0.5 && it[1][i].station == i + 0.5);
        worst_f = fmax(worst_f, fabs(it[1][i].force[2] - it[0][i].force[2]));
        for (int d = 0; d < 3; d++)
            worst_x = fmax(worst_x, fabs(it[1][i].point[d] - it[0][i].point[d]));
        total += it[1][i].force[2];
    }
    printf("weight items, 6 elements against 48: per-strip force off by %.2e N, points by %.2e m; total %.9f N "
           "(g m L %.9f N)\n", worst_f, worst_x, -total, 9.81 * 0.75 * SPAN);
    FVT_CHECK(worst_f < 1e-12 && worst_x < 1e-12);
    FVT_NEAR(-total, 9.81 * 0.75 * SPAN, 1e-10);
}

int main(void)
{
    weight_items();
    static run_result fine, coarse[3];
    static const int elements[3] = {6, 12, 24};
    fine = run(NB);
    FVT_CHECK(fine.ok);
    int tip_le = NB, tip_te = NB + NPC * (NB + 1);
    double tip_z = fine.out[3 * tip_le + 2], twist = atan2(fine.out[3 * tip_le + 2] - fine.out[3 * tip_te + 2],
                                                           fine.out[3 * tip_te] - fine.out[3 * tip_le]);
    printf("%2d elements: tip LE z %.6f m, tip twist %.6f rad, omega1 %.6f rad/s\n", NB, tip_z, twist,
           fine.omega1);
    FVT_CHECK(tip_z > 0.05 * SPAN && twist > 0.005); /* bent and twisted */
    /* uniform cantilever: omega1 = 1.8751^2 sqrt(EI / (m L^4)) */
    double bl = 1.87510407, w1 = bl * bl * sqrt(2e4 / (0.75 * pow(SPAN, 4)));
    printf("closed-form omega1 %.6f rad/s, %d elements off by %.3e\n", w1, NB, fabs(fine.omega1 - w1) / w1);
    FVT_NEAR(fine.omega1, w1, 1e-5 * w1);
    double e_x[3], e_w[3], e_s[3];
    double f_aero[3] = {0}, m_aero[3] = {0}, f[3 * NN];
    lift(f);
    for (int k = 0; k < 3; k++) {
        run_result *r = &coarse[k];
        *r = run(elements[k]);
        FVT_CHECK(r->ok);
        e_x[k] = max_diff(r->out, fine.out);
        e_w[k] = fabs(r->omega1 - w1) / w1;
        e_s[k] = max_diff(r->shape1, fine.shape1);
        printf("%2d elements: aero nodes off by %.3e m, omega1 by %.3e, mode shape by %.3e\n", elements[k],
               e_x[k], e_w[k], e_s[k]);
        FVT_CHECK(e_w[k] < 1e-5); /* the cubic elements: far below the link's errors */
        /* the nodal loads are those of the aero forces at the deformed nodes */
        memset(f_aero, 0, sizeof f_aero);
        memset(m_aero, 0, sizeof m_aero);
        for (int p = 0; p < NN; p++) {
            for (int i = 0; i < 3; i++)
                f_aero[i] += f[3 * p + i];
            fvt_cross_acc(&r->out[3 * p], &f[3 * p], m_aero);
        }
        for (int i = 0; i < 3; i++) {
            FVT_NEAR(r->force[i], f_aero[i], 1e-12 * (1 + fabs(f_aero[i])));
            FVT_NEAR(r->moment[i], m_aero[i], 1e-11 * (1 + fabs(m_aero[i])));
        }
    }
    /* second order in the element length: each halving divides the error by
     * about 4 (3 to 5 allowed) */
    for (int k = 0; k < 2; k++) {
        printf("halving %d -> %d elements: error ratios nodes %.2f, shape %.2f\n", elements[k], elements[k + 1],
               e_x[k] / e_x[k + 1], e_s[k] / e_s[k + 1]);
        FVT_CHECK(e_x[k] / e_x[k + 1] > 3.0 && e_x[k] / e_x[k + 1] < 5.0);
        FVT_CHECK(e_s[k] / e_s[k + 1] > 3.0 && e_s[k] / e_s[k + 1] < 5.0);
    }
    /* 6 elements for 48 strips already within 2 % of the tip deflection */
    FVT_CHECK(e_x[0] < 0.02 * tip_z);
    return fvt_finish("beam coarse");
}
