/* MAC tracking of modes between states (fv_modes_track, fv_modes_select):
 * - a shuffled, sign-flipped copy of the Goland modes is put back in order
 *   exactly (MAC 1, shapes equal to round-off);
 * - the flexible AE-249/B beam (examples/ae249_flexible.json, with its tip
 *   ballast) loaded by a tip force in 16 steps (quadratic) up to 1 N (tip
 *   w/L ~ 0.3): every mode followed from step to step keeps a MAC above 0.85 with its
 *   predecessor although the modes reorder (the curved beam's lateral-twist
 *   mode comes down through the flap modes; printed); tracking from the
 *   unloaded state straight to the last one is much less certain (its lowest
 *   MAC must be lower);
 * - errors: fewer current than reference modes, a bad permutation. */
#include "fvtest.h"

#include <flexvlm/beam.h>
#include <flexvlm/mesh.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NM 6
#define STEPS 16

int main(void)
{
    char path[1024];
    fvt_source_path("examples/goland.json", path, sizeof path);
    fv_case c;
    fv_mesh m;
    fv_structure_solver s;
    fv_error err;
    if (fv_case_load_file(path, &c, &err) || fv_mesh_build(&c, &m, &err) ||
        fv_beam_structure_create(&c, &m, NULL, &s, &err)) {
        printf("%s\n", err.msg);
        FVT_CHECK(0);
        return fvt_finish("test_modes_track");
    }
    fv_modes ref, shuf, back;
    FVT_CHECK(fv_beam_structure_modes(&s, NM, &ref, &err) == FV_OK);

    /* shuffled copy with flipped signs */
    static const int order[NM] = {3, 0, 5, 1, 4, 2};
    FVT_CHECK(fv_modes_alloc(&shuf, NM, ref.n_nodes, &err) == FV_OK);
    size_t len = 3 * (size_t)ref.n_nodes;
    for (int j = 0; j < NM; j++) {
        double sg = j % 2 ? -1.0 : 1.0;
        shuf.omega[j] = ref.omega[order[j]];
        shuf.gen_mass[j] = 1.0;
        for (size_t k = 0; k < len; k++)
            shuf.shape[len * j + k] = sg * ref.shape[len * order[j] + k];
    }
    int perm[NM];
    double mac[NM];
    FVT_CHECK(fv_modes_track(&ref, &shuf, perm, mac, &err) == FV_OK);
    for (int i = 0; i < NM; i++) {
        FVT_CHECK(order[perm[i]] == i);
        FVT_NEAR(mac[i], 1.0, 1e-12);
    }
    FVT_CHECK(fv_modes_select(&ref, &shuf, perm, &back, &err) == FV_OK);
    double worst = 0;
    for (int i = 0; i < NM; i++) {
        FVT_CHECK(back.omega[i] == ref.omega[i]);
        for (size_t k = 0; k < len; k++)
            worst = fmax(worst, fabs(back.shape[len * i + k] - ref.shape[len * i + k]));
    }
    printf("shuffled and flipped: back in order, largest shape difference %.1e\n", worst);
    FVT_NEAR(worst, 0.0, 1e-15);
    fv_modes_free(&back);

    /* errors */
    int bad[NM] = {0, 1, 2, 3, 4, 9};
    FVT_CHECK(fv_modes_select(&ref, &shuf, bad, &back, &err) == FV_ERR_INVALID && strstr(err.msg, "perm[5]"));
    fv_modes few;
    FVT_CHECK(fv_modes_alloc(&few, 2, ref.n_nodes, &err) == FV_OK);
    FVT_CHECK(fv_modes_track(&ref, &few, perm, mac, &err) == FV_ERR_INVALID && strstr(err.msg, "2 modes"));
    fv_modes_free(&few);
    fv_modes_free(&shuf);

    fv_modes_free(&ref);
    s.destroy(s.ctx);
    fv_mesh_free(&m);
    fv_case_free(&c);

    /* load steps: follow each mode from the previous state */
    fvt_source_path("examples/ae249_flexible.json", path, sizeof path);
    if (fv_case_load_file(path, &c, &err) || fv_mesh_build(&c, &m, &err) ||
        fv_beam_structure_create(&c, &m, NULL, &s, &err)) {
        printf("%s\n", err.msg);
        FVT_CHECK(0);
        return fvt_finish("test_modes_track");
    }
    FVT_CHECK(fv_beam_structure_modes(&s, NM, &ref, &err) == FV_OK);
    fv_beam *b = fv_beam_structure_beam(&s);
    int n = fv_beam_n_nodes(b);
    double *bf = calloc(3 * (size_t)n, sizeof(double)), *xyz = malloc(sizeof(double) * 3 * m.n_nodes);
    fv_modes prev, cur, tracked;
    FVT_CHECK(fv_modes_copy(&prev, &ref, &err) == FV_OK);
    double min_step_mac = 1.0;
    int reordered = 0;
    for (int st = 1; st <= STEPS; st++) {
        bf[3 * (n - 1) + 2] = 1.0 * st * st / (STEPS * STEPS); /* finer where the modes veer */
        FVT_CHECK(fv_beam_structure_solve_extra(&s, NULL, bf, NULL, xyz, &err) == FV_OK);
        FVT_CHECK(fv_beam_structure_modes(&s, NM + 2, &cur, &err) == FV_OK);
        FVT_CHECK(fv_modes_track(&prev, &cur, perm, mac, &err) == FV_OK);
        double u[3];
        fv_beam_structure_tip_displacement(&s, u);
        printf("tip w %.4f m: previous mode -> current index (MAC):", u[2]);
        for (int i = 0; i < NM; i++) {
            printf(" %d->%d (%.3f)", i + 1, perm[i] + 1, mac[i]);
            min_step_mac = fmin(min_step_mac, mac[i]);
            reordered |= perm[i] != i;
        }
        printf("\n");
        FVT_CHECK(fv_modes_select(&prev, &cur, perm, &tracked, &err) == FV_OK);
        fv_modes_free(&prev);
        prev = tracked;
        fv_modes_free(&cur);
    }
    printf("unloaded / tracked at the last step [Hz]:");
    for (int i = 0; i < NM; i++)
        printf(" %.3f/%.3f", ref.omega[i] / 6.283185307179586, prev.omega[i] / 6.283185307179586);
    printf("\nlowest step-to-step MAC %.4f, modes reordered: %s\n", min_step_mac, reordered ? "yes" : "no");
    FVT_CHECK(min_step_mac > 0.85); /* measured 0.887 at the veering near w = 0.045 m */
    FVT_CHECK(reordered);
    /* straight from the unloaded modes: a weaker match */
    FVT_CHECK(fv_modes_track(&ref, &prev, perm, mac, &err) == FV_OK);
    double lo = 1.0;
    for (int i = 0; i < NM; i++)
        lo = fmin(lo, mac[i]);
    printf("unloaded vs last tracked: lowest MAC %.4f\n", lo);
    FVT_CHECK(lo < min_step_mac);
    fv_modes_free(&prev);
    fv_modes_free(&ref);
    free(bf);
    free(xyz);
    s.destroy(s.ctx);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return fvt_finish("test_modes_track");
}
