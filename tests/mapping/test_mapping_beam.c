/* The mapping's beam method against the built-in beam's own rigid link
 * (src/beam/structure_beam.c) on a beam with one node per aerodynamic
 * station: the same aero forces give the same beam-node forces and moments
 * (fv_beam_structure_nodal_loads) to round-off, on a swept, tapered,
 * dihedral, twisted wing whose aero nodes are the mesh nodes; the mapping's
 * displacement of a 6-dof field then is its exact transpose (virtual work). */
#include "fvtest.h"
#include "map_sets.h"

#include <flexvlm/beam.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define NB 6
#define NPC 4
#define NN ((NB + 1) * (NPC + 1))

int main(void)
{
    static fv_case c;
    static fv_region reg[1];
    static fv_section sec[1];
    static double xyz[3 * NN];
    static int root[NPC + 1], strip[NB];
    for (int i = 0; i <= NB; i++) {
        double y = 0.1 * i, ch = 0.2 - 0.01 * i;
        double le[3] = {0.05 * y, y, 0.02 * y}, te[3] = {le[0] + ch, y, le[2] - 0.005 * i};
        for (int j = 0; j <= NPC; j++)
            for (int k = 0; k < 3; k++)
                xyz[3 * (i + j * (NB + 1)) + k] = le[k] + (double)j / NPC * (te[k] - le[k]);
    }
    for (int j = 0; j <= NPC; j++)
        root[j] = j * (NB + 1);
    fv_mesh mesh = {.nb = NB, .npc = NPC, .n_nodes = NN, .n_panels = NB * NPC, .xyz = xyz, .n_root = NPC + 1,
                    .root_nodes = root, .strip_region = strip, .ea_row = -1};
    sec[0] = (fv_section){.EA = 2e7, .GJ = 40.0, .EI_flap = 60.0, .EI_chord = 3000.0, .mass_per_length = 0.8};
    c.n_regions = 1;
    c.regions = reg;
    c.n_chord = NPC;
    c.has_structure = 1;
    c.structure = (fv_structure){.model = FV_STRUCT_BEAM, .elements = NB, .axis_chord_fraction = 0.3,
                                 .gravity = 0.0, .sections = sec};
    fv_structure_solver s;
    fv_error err;
    int rc = fv_beam_structure_create(&c, &mesh, NULL, &s, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc) {
        printf("beam: %s\n", err.msg);
        return fvt_finish("mapping beam");
    }
    fv_beam *b = fv_beam_structure_beam(&s);
    const int nbn = fv_beam_n_nodes(b);
    FVT_CHECK(nbn == NB + 1);
    double xs[3 * (NB + 1)], zero[3] = {0, 0, 0};
    for (int k = 0; k < nbn; k++) {
        fv_beam_point_position(b, k, zero, &xs[3 * k]);
        FVT_CHECK(fv_beam_structure_station_node(&s, k) == k);
    }
    double f[3 * NN];
    unsigned seed = 4242;
    for (int p = 0; p < 3 * NN; p++)
        f[p] = (p % 3 == 2 ? 6.0 : 0.0) + 4.0 * ms_rand(&seed) - 2.0;
    fv_struct_loads l = {.n_nodes = NN, .n_panels = NB * NPC, .xyz = xyz, .node_force = f, .ramp = 1.0};
    double F[3 * (NB + 1)], M[3 * (NB + 1)];
    FVT_CHECK(fv_beam_structure_nodal_loads(&s, &l, F, M, &err) == FV_OK);

    fv_mapping_options o;
    fv_mapping_options_default(&o);
    o.method = FV_MAP_BEAM;
    o.max_distance = -1; /* a 0.6 m span, 0.2 m chord: the trailing edge is beyond the auto 10 % */
    fv_mapping *m;
    rc = fv_mapping_create(&o, nbn, xs, NN, xyz, &m, &err);
    FVT_CHECK(rc == FV_OK);
    if (rc) {
        printf("mapping: %s\n", err.msg);
        s.destroy(s.ctx);
        return fvt_finish("mapping beam");
    }
    double fs[6 * (NB + 1)], worst_f = 0, worst_m = 0, fmag = 0, mmag = 0;
    FVT_CHECK(fv_mapping_forces(m, f, fs, &err) == FV_OK);
    for (int k = 0; k < nbn; k++)
        for (int i = 0; i < 3; i++) {
            worst_f = fmax(worst_f, fabs(fs[6 * k + i] - F[3 * k + i]));
            worst_m = fmax(worst_m, fabs(fs[6 * k + 3 + i] - M[3 * k + i]));
            fmag = fmax(fmag, fabs(F[3 * k + i]));
            mmag = fmax(mmag, fabs(M[3 * k + i]));
        }
    printf("beam link vs mapping: largest force difference %.2e N (of %.3f), moment %.2e N m (of %.3f)\n",
           worst_f, fmag, worst_m, mmag);
    FVT_CHECK(worst_f <= 1e-13 * fmag);
    FVT_CHECK(worst_m <= 1e-13 * mmag);
    /* the displacement is the transpose: virtual work of a random 6-dof field */
    double us[6 * (NB + 1)], ua[3 * NN], wa = 0, ws = 0, sc = 0;
    for (int p = 0; p < 6 * nbn; p++)
        us[p] = 0.1 * (2 * ms_rand(&seed) - 1);
    FVT_CHECK(fv_mapping_displace(m, us, ua, &err) == FV_OK);
    for (int p = 0; p < 3 * NN; p++) {
        wa += f[p] * ua[p];
        sc += fabs(f[p] * ua[p]);
    }
    for (int p = 0; p < 6 * nbn; p++)
        ws += fs[p] * us[p];
    printf("virtual work: aero %.15f structure %.15f\n", wa, ws);
    FVT_NEAR(wa, ws, 1e-14 * sc);
    fv_mapping_destroy(m);
    s.destroy(s.ctx);
    return fvt_finish("mapping beam");
}
